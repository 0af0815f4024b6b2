//! The `trazo` command line: one subcommand per job, each a thin layer over the library.

mod output;
mod render_cmd;
mod splot_cmd;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Exact vector line drawings from 2D and 3D geometry.
#[derive(Parser)]
#[command(name = "trazo", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Draw a 3D model (.geo) with hidden lines removed or dashed.
    Render(render_cmd::RenderArgs),
    /// Draw a surface (gnuplot's splot) with exact hidden lines, contours and 3D axes.
    Splot(Box<splot_cmd::SplotArgs>),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Render(args) => render_cmd::run(args),
        Command::Splot(args) => splot_cmd::run(*args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("trazo: {e}");
            ExitCode::FAILURE
        }
    }
}
