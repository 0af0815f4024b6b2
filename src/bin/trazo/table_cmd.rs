//! `trazo table 'sin(x)' --xrange 0:pi --samples 10`: gnuplot's `table` terminal, the sampled
//! points printed as text instead of drawn.

use crate::plot_cmd::CurveArgs;
use clap::Args;
use std::path::PathBuf;
use trazo::backend::write_file_atomic;
use trazo::expr::{parse_range, sample, table, DEFAULT_ZERO};
use trazo::plot::{DEFAULT_T_RANGE, DEFAULT_X_RANGE};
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
    c.check_not_empty()?;
    let mut ctx = c.context()?;
    let (x0, x1) = match &c.xrange {
        Some(r) => parse_range("xrange", r, &mut ctx)?,
        None => DEFAULT_X_RANGE,
    };
    let (t0, t1) = match &c.trange {
        Some(r) => parse_range("trange", r, &mut ctx)?,
        None => DEFAULT_T_RANGE,
    };
    let mut blocks = Vec::new();
    for f in &c.functions {
        let compiled = ctx.compile(f, &["x"])?;
        let points = sample(|x| compiled.eval(&[x]), x0, x1, c.samples)?;
        blocks.push(table(blocks.len(), &points, DEFAULT_ZERO));
    }
    for (fx, fy) in c.parametric_pairs() {
        let cx = ctx.compile(fx, &["t"])?;
        let cy = ctx.compile(fy, &["t"])?;
        let ts = sample(|t| t, t0, t1, c.samples)?;
        let points: Vec<(f64, f64)> = ts
            .iter()
            .map(|&(t, _)| (cx.eval(&[t]), cy.eval(&[t])))
            .collect();
        blocks.push(table(blocks.len(), &points, DEFAULT_ZERO));
    }
    Ok(blocks.join("\n"))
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
