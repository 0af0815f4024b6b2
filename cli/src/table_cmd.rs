//! `trazo table 'sin(x)' --xrange 0:pi --samples 10`: gnuplot's `table` terminal, the sampled
//! points printed as text instead of drawn — the gnuplot session's `set table` of the curves
//! (`trazo::gnuplot::Session::table_items`).

use crate::plot_cmd::{forward_notes, CurveArgs};
use clap::Args;
use std::path::PathBuf;
use trazo::drawing::PageSetup;
use trazo::gnuplot::Layout;
use trazo::output::write_file_atomic;
use trazo::Result;

/// Arguments of `trazo table`.
#[derive(Args, Debug)]
pub struct TableArgs {
    #[command(flatten)]
    pub curves: CurveArgs,
    /// Output file; standard output when absent or `-`.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
}

/// The table text: one `Curve N, M points` block a curve (functions first, then parametric
/// curves), blocks separated by an empty line.
pub fn table_text(c: &CurveArgs) -> Result<String> {
    let mut session = c.session(PageSetup::default(), Layout::default())?;
    let text = session.table_items(&c.items());
    forward_notes(&mut session);
    text
}

/// Runs the command.
pub fn run(args: TableArgs) -> Result<()> {
    let text = table_text(&args.curves)?;
    match &args.output {
        Some(path) if path.as_os_str() != "-" => write_file_atomic(path, |w| {
            w.write_all(text.as_bytes())?;
            Ok(())
        }),
        _ => crate::stdout::write(text.as_bytes()),
    }
}
