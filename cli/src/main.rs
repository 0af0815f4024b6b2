//! The `trazo` command line: one subcommand per job, each a thin layer over the library.

pub(crate) mod choices;
pub(crate) mod gnuplot_cmd;
pub(crate) mod gnuplot_prompt;
pub(crate) mod heap;
pub(crate) mod output;
pub(crate) mod plot_cmd;
pub(crate) mod plotter_cmd;
pub(crate) mod preview_cmd;
pub(crate) mod progress;
pub(crate) mod render_cmd;
pub(crate) mod send_cmd;
pub(crate) mod sheet_cmd;
pub(crate) mod signals;
pub(crate) mod splot_cmd;
pub(crate) mod stats_cmd;
pub(crate) mod stdout;
pub(crate) mod table_cmd;
pub(crate) mod warnings;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Exact vector line drawings from 2D and 3D geometry.
#[derive(Parser)]
#[command(name = "trazo", version, about)]
pub(crate) struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Draw a 3D model (.geo, .obj, .stl or a .json scene) with hidden lines removed or dashed.
    Render(Box<render_cmd::RenderArgs>),
    /// A technical drawing sheet: standard views at a true scale, ISO line types, title block.
    Sheet(Box<sheet_cmd::SheetArgs>),
    /// Plot functions y = f(x) and parametric curves (gnuplot's plot).
    Plot(Box<plot_cmd::PlotArgs>),
    /// Draw a surface (gnuplot's splot) with exact hidden lines, contours and 3D axes.
    Splot(Box<splot_cmd::SplotArgs>),
    /// Run gnuplot scripts: files, -e commands, a pipe, or a prompt with line editing and history
    /// (gnuplot's command language).
    Gnuplot(gnuplot_cmd::GnuplotArgs),
    /// Print sampled values of functions (gnuplot's table terminal).
    Table(table_cmd::TableArgs),
    /// Read SVG files (Inkscape's or anyone's) and write an optimised plot at true size.
    Plotter(Box<plotter_cmd::PlotterArgs>),
    /// Report layers, paths, pen-down and pen-up length and plot time of an SVG, HPGL, G-code or
    /// JSON file.
    Stats(stats_cmd::StatsArgs),
    /// Stream HP-GL or G-code to a plotter on a serial port (buffer handshake, GRBL protocol).
    Send(Box<send_cmd::SendArgs>),
    /// Write a self-contained HTML page previewing an SVG, HPGL, G-code or JSON drawing: layers,
    /// pen-up travel, plot order and statistics.
    Preview(Box<preview_cmd::PreviewArgs>),
}

/// Parses a command line (the program name first) without exiting: the fuzz target
/// `fuzz/fuzz_targets/cli_parse.rs` calls it on arbitrary arguments.
pub(crate) fn parse_args<I, T>(args: I) -> Result<Cli, clap::Error>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    Cli::try_parse_from(args)
}

fn main() -> ExitCode {
    let cli = match parse_args(std::env::args_os()) {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => e.exit(), // --help, --version
        Err(e) => {
            eprintln!("trazo: {}", usage_error_line(&e));
            return ExitCode::from(2);
        }
    };
    signals::install();
    heap::tune();
    let result = stdout::thread_pool().and_then(|()| match cli.command {
        Command::Render(args) => render_cmd::run(*args),
        Command::Sheet(args) => sheet_cmd::run(*args),
        Command::Plot(args) => plot_cmd::run(*args),
        Command::Splot(args) => splot_cmd::run(*args),
        Command::Table(args) => table_cmd::run(args),
        Command::Gnuplot(args) => gnuplot_cmd::run(args),
        Command::Stats(args) => stats_cmd::run(args),
        Command::Plotter(args) => plotter_cmd::run(*args),
        Command::Send(args) => send_cmd::run(*args),
        Command::Preview(args) => preview_cmd::run(*args),
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if stdout::is_broken_pipe(&e) => ExitCode::from(stdout::BROKEN_PIPE_STATUS),
        Err(e) => {
            eprintln!("trazo: {e}");
            ExitCode::FAILURE
        }
    }
}

/// A command-line error in one line, as every other error: clap's first line, the values an
/// option takes when that is what was wrong, and where to read more.
fn usage_error_line(e: &clap::Error) -> String {
    use clap::error::{ContextKind, ContextValue};
    let text = e.render().to_string();
    // clap's message runs until the first blank line; its own value list and tips are dropped.
    let message: Vec<&str> = text
        .lines()
        .take_while(|l| !l.trim().is_empty())
        .map(str::trim)
        .filter(|l| !l.starts_with("[possible values") && !l.starts_with("tip:"))
        .collect();
    let mut line = message.join(" ").trim_start_matches("error: ").to_string();
    if let Some(ContextValue::Strings(values)) = e.get(ContextKind::ValidValue) {
        line.push_str(&format!("; possible values: {}", values.join(", ")));
    }
    line.push_str(" (see --help)");
    line
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_command_definitions_are_consistent() {
        // clap's own checks of the definitions (conflicting names, bad defaults), which would
        // otherwise panic only when a user reaches the faulty option.
        <Cli as clap::CommandFactory>::command().debug_assert();
    }

    #[test]
    fn parse_args_parses_and_refuses_without_exiting() {
        assert!(parse_args(["trazo", "render", "m.geo", "--strict", "-o", "m.svg"]).is_ok());
        let e = parse_args(["trazo", "render", "--weld"]).err().unwrap();
        assert!(e.to_string().contains("--weld"), "{e}");
        assert!(parse_args(["trazo", "\u{0}", "--"]).is_err());
    }
}
