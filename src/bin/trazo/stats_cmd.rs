//! `trazo stats FILE`: what a plotter would do with an SVG, HPGL or JSON drawing.

use clap::Args;
use std::path::PathBuf;
use trazo::stats::{stats_from_file_with, StatsOptions};
use trazo::{Error, Result};

/// Slowest and fastest pen speeds accepted, mm/s, and the longest pen lift, s: bounds that keep
/// the estimated time finite and meaningful.
const MIN_SPEED: f64 = 0.01;
const MAX_SPEED: f64 = 100_000.0;
const MAX_PEN_LIFT_S: f64 = 60.0;

/// Arguments of `trazo stats`.
#[derive(Args, Debug)]
pub struct StatsArgs {
    /// An SVG, HPGL (.hpgl/.plt) or trazo JSON drawing (ours or anyone's).
    pub file: PathBuf,
    /// Drawing speed with the pen down, mm/s.
    #[arg(long, default_value_t = 40.0)]
    pub pen_down_speed: f64,
    /// Travel speed with the pen up, mm/s.
    #[arg(long, default_value_t = 200.0)]
    pub pen_up_speed: f64,
    /// Time of one pen lift and drop, s.
    #[arg(long, default_value_t = 0.1)]
    pub pen_lift_time: f64,
    /// For HPGL: the plotter whose units the file uses (hp7475a: 0.02488 mm; default: the
    /// nominal 0.025 mm, 40 units per mm), a built-in profile or NAME@FILE.json.
    #[arg(long)]
    pub device: Option<String>,
}

/// Runs the command.
pub fn run(args: StatsArgs) -> Result<()> {
    for (name, v) in [
        ("pen-down-speed", args.pen_down_speed),
        ("pen-up-speed", args.pen_up_speed),
    ] {
        if !(v.is_finite() && (MIN_SPEED..=MAX_SPEED).contains(&v)) {
            return Err(Error::invalid(
                "speed",
                format!("--{name}: expected {MIN_SPEED} to {MAX_SPEED} mm/s"),
            ));
        }
    }
    if !(args.pen_lift_time.is_finite() && (0.0..=MAX_PEN_LIFT_S).contains(&args.pen_lift_time)) {
        return Err(Error::invalid(
            "pen lift time",
            format!("--pen-lift-time: expected 0 to {MAX_PEN_LIFT_S} s"),
        ));
    }
    let hpgl_unit_mm = match args.device.as_deref() {
        None => StatsOptions::default().hpgl_unit_mm,
        Some(d) => trazo::device::resolve(d)?.unit_mm,
    };
    let options = StatsOptions {
        pen_down_speed: args.pen_down_speed,
        pen_up_speed: args.pen_up_speed,
        pen_lift_time: args.pen_lift_time,
        hpgl_unit_mm,
    };
    let s = stats_from_file_with(&args.file, &options)?;
    let mut lines = vec![
        format!("file        {}", args.file.display()),
        format!("layers      {}", s.layers),
        format!("paths       {}", s.paths),
        format!("segments    {}", s.segments),
        format!("pen-down    {:.3} mm", s.pen_down),
        format!("pen-up      {:.3} mm", s.pen_up),
        format!("pen lifts   {}", s.pen_lifts),
        match s.bounds {
            Some((lo, hi)) => format!(
                "bounds      {:.3} {:.3} – {:.3} {:.3} mm",
                lo.x, lo.y, hi.x, hi.y
            ),
            None => "bounds      (nothing drawn)".to_string(),
        },
    ];
    let t = s.plot_time.round() as u64;
    lines.push(format!(
        "plot time   {}:{:02}:{:02} (estimated)",
        t / 3600,
        t / 60 % 60,
        t % 60
    ));
    lines.extend(s.warnings.iter().map(|w| format!("warning     {w}")));
    lines.push(String::new());
    crate::stdout::write(lines.join("\n").as_bytes())
}
