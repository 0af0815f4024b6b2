//! `trazo preview FILE`: the HTML preview page of any SVG, HPGL, G-code or JSON drawing.

use crate::stats_cmd::SpeedArgs;
use clap::Args;
use std::path::PathBuf;
use trazo::output::write_file_atomic;
use trazo::preview::{html_string, HtmlOptions};
use trazo::readback::read_plot_file;
use trazo::stats::measure;
use trazo::{Error, Result};

/// Arguments of `trazo preview`.
#[derive(Args, Debug)]
pub struct PreviewArgs {
    /// An SVG, HPGL (.hpgl/.plt), G-code (.gcode/.nc) or trazo JSON drawing.
    pub file: PathBuf,
    /// The page to write (.html); default: FILE with its extension replaced by .html.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    #[command(flatten)]
    pub speeds: SpeedArgs,
}

/// Runs the command.
pub fn run(args: PreviewArgs) -> Result<()> {
    let stats_options = args.speeds.options()?;
    let output = args
        .output
        .clone()
        .unwrap_or_else(|| args.file.with_extension("html"));
    let is_html = output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("html"));
    if !is_html {
        return Err(Error::invalid(
            "output",
            format!("{}: expected a .html file", output.display()),
        ));
    }
    let plot = read_plot_file(&args.file, &stats_options.read_options())?;
    let stats = measure(&plot, &stats_options);
    for w in &stats.warnings {
        eprintln!("trazo: {}: {w}", args.file.display());
    }
    let name = args
        .file
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let options = HtmlOptions::default()
        .with_stats(stats_options)
        .with_title(format!("trazo preview: {name}"));
    let page = html_string(&plot, &stats, &options);
    write_file_atomic(&output, |out| {
        out.write_all(page.as_bytes())?;
        Ok(())
    })
}
