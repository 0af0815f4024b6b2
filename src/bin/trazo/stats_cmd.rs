//! `trazo stats FILE`: what a plotter would do with an SVG, HPGL, G-code or JSON drawing.

use clap::Args;
use std::path::PathBuf;
use trazo::stats::{stats_from_file_with, StatsOptions};
use trazo::Result;

/// What to do with filled shapes that have no stroke.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum FillArg {
    /// Leave them out (a plotter draws lines), with a count in the warnings.
    Skip,
    /// Count their outlines, as `trazo plotter --fill outline` draws them.
    Outline,
}

/// Speeds, plotter units and reading options of `trazo stats` and `trazo preview`.
#[derive(Args, Debug)]
pub struct SpeedArgs {
    /// Drawing speed with the pen down, mm/s (0.01 to 100000).
    #[arg(long, default_value_t = 40.0)]
    pub pen_down_speed: f64,
    /// Travel speed with the pen up, mm/s (0.01 to 100000).
    #[arg(long, default_value_t = 200.0)]
    pub pen_up_speed: f64,
    /// Time of one pen lift and drop, s (0 to 60).
    #[arg(long, default_value_t = 0.1)]
    pub pen_lift_time: f64,
    /// For HPGL: the plotter whose units the file uses (hp7475a: 0.02488 mm; default: the
    /// nominal 0.025 mm, 40 units per mm), a built-in profile or NAME@FILE.json.
    #[arg(long)]
    pub device: Option<String>,
    /// Largest distance between a curve or arc and its chords, mm (1e-6 to 100).
    #[arg(long, default_value_t = 0.01)]
    pub tolerance: f64,
    /// SVG shapes filled but not stroked.
    #[arg(long, value_enum, default_value_t = FillArg::Skip)]
    pub fill: FillArg,
}

impl SpeedArgs {
    /// The statistics options, checked.
    pub fn options(&self) -> Result<StatsOptions> {
        let hpgl_unit_mm = match self.device.as_deref() {
            None => StatsOptions::default().hpgl_unit_mm,
            Some(d) => trazo::device::resolve(d)?.unit_mm,
        };
        let options = StatsOptions {
            pen_down_speed: self.pen_down_speed,
            pen_up_speed: self.pen_up_speed,
            pen_lift_time: self.pen_lift_time,
            hpgl_unit_mm,
            tolerance: self.tolerance,
            outline_fills: self.fill == FillArg::Outline,
        };
        options.validate()?;
        Ok(options)
    }
}

/// Arguments of `trazo stats`.
#[derive(Args, Debug)]
pub struct StatsArgs {
    /// SVG, HPGL (.hpgl/.plt), G-code (.gcode/.nc) or trazo JSON drawings (ours or anyone's);
    /// one report each, separated by a blank line.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    #[command(flatten)]
    pub speeds: SpeedArgs,
}

/// Runs the command.
pub fn run(args: StatsArgs) -> Result<()> {
    let options = args.speeds.options()?;
    // Every file is read before anything is printed: an error leaves no partial report.
    let mut text = String::new();
    for (i, file) in args.files.iter().enumerate() {
        let s = stats_from_file_with(file, &options)?;
        if i > 0 {
            text.push('\n');
        }
        text.push_str(&format!("{:<12}{}\n", "file", file.display()));
        for (label, value) in s.rows() {
            text.push_str(&format!("{label:<12}{value}\n"));
        }
    }
    crate::stdout::write(text.as_bytes())
}
