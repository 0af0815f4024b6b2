//! The `trazo` command line: one subcommand per job, each a thin layer over the library.

pub(crate) mod gnuplot_cmd;
pub(crate) mod output;
pub(crate) mod plot_cmd;
pub(crate) mod plotter_cmd;
pub(crate) mod progress;
pub(crate) mod render_cmd;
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
    /// Run gnuplot scripts: files, -e commands, a pipe or a prompt (gnuplot's command language).
    Gnuplot(gnuplot_cmd::GnuplotArgs),
    /// Print sampled values of functions (gnuplot's table terminal).
    Table(table_cmd::TableArgs),
    /// Read SVG files (Inkscape's or anyone's) and write an optimised plot at true size.
    Plotter(Box<plotter_cmd::PlotterArgs>),
    /// Report layers, paths, pen-down and pen-up length and plot time of an SVG, HPGL or JSON file.
    Stats(stats_cmd::StatsArgs),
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
    let cli = parse_args(std::env::args_os()).unwrap_or_else(|e| e.exit());
    signals::install();
    let result = stdout::thread_pool().and_then(|()| match cli.command {
        Command::Render(args) => render_cmd::run(*args),
        Command::Sheet(args) => sheet_cmd::run(*args),
        Command::Plot(args) => plot_cmd::run(*args),
        Command::Splot(args) => splot_cmd::run(*args),
        Command::Table(args) => table_cmd::run(args),
        Command::Gnuplot(args) => gnuplot_cmd::run(args),
        Command::Stats(args) => stats_cmd::run(args),
        Command::Plotter(args) => plotter_cmd::run(*args),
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
