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
    /// Drawing speed with the pen down, mm/s (0.01 to 100000). Default 40, or the G-code
    /// profile's drawing feed.
    #[arg(long)]
    pub pen_down_speed: Option<f64>,
    /// Travel speed with the pen up, mm/s (0.01 to 100000). Default 200, or the G-code
    /// profile's travel feed.
    #[arg(long)]
    pub pen_up_speed: Option<f64>,
    /// Time of one pen lift and drop, s (0 to 60). Default 0.1, or the G-code profile's dwells.
    #[arg(long)]
    pub pen_lift_time: Option<f64>,
    /// The plotter: an HPGL profile gives the units of an HPGL file (hp7475a: 0.02488 mm;
    /// default: the nominal 0.025 mm, 40 units per mm); a G-code profile (grbl-servo, grbl-z)
    /// gives the speeds and, for G-code without trazo's header, the pen commands. A built-in
    /// name or NAME@FILE.json.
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
        let mut options = StatsOptions::default()
            .with_tolerance(self.tolerance)
            .with_outline_fills(self.fill == FillArg::Outline);
        if let Some(spec) = self.device.as_deref() {
            match gcode_profile(spec) {
                Some(p) => options = options.with_gcode_profile(&p),
                None => options.hpgl_unit_mm = trazo::device::resolve(spec)?.unit_mm,
            }
        }
        if let Some(v) = self.pen_down_speed {
            options.pen_down_speed = v;
        }
        if let Some(v) = self.pen_up_speed {
            options.pen_up_speed = v;
        }
        if let Some(v) = self.pen_lift_time {
            options.pen_lift_time = v;
        }
        options.validate()?;
        Ok(options)
    }
}

/// The G-code profile `spec` names (built-in, or NAME@FILE.json holding G-code profiles), if it
/// names one; HPGL profiles and errors are left to the HPGL lookup.
fn gcode_profile(spec: &str) -> Option<trazo::device::gcode::GcodeProfile> {
    trazo::device::gcode::resolve(spec).ok()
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
