//! `trazo stats FILE`: what a plotter would do with an SVG, HPGL or JSON drawing.

use clap::Args;
use std::path::PathBuf;
use trazo::stats::{stats_from_file_with, StatsOptions};
use trazo::{Error, Result};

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
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::invalid(
                "speed",
                format!("--{name} {v}: expected a positive number"),
            ));
        }
    }
    if !(args.pen_lift_time.is_finite() && args.pen_lift_time >= 0.0) {
        return Err(Error::invalid("pen lift time", "expected a number ≥ 0"));
    }
    let hpgl_unit_mm = match args.device.as_deref() {
        None => StatsOptions::default().hpgl_unit_mm,
        Some(d) => match d.split_once('@') {
            Some((name, file)) => {
                trazo::device::find(
                    &trazo::device::load_profiles(std::path::Path::new(file))?,
                    name,
                )?
                .unit_mm
            }
            None => trazo::device::builtin(d)?.unit_mm,
        },
    };
    let options = StatsOptions {
        pen_down_speed: args.pen_down_speed,
        pen_up_speed: args.pen_up_speed,
        pen_lift_time: args.pen_lift_time,
        hpgl_unit_mm,
    };
    let s = stats_from_file_with(&args.file, &options)?;
    println!("file        {}", args.file.display());
    println!("layers      {}", s.layers);
    println!("paths       {}", s.paths);
    println!("segments    {}", s.segments);
    println!("pen-down    {:.3} mm", s.pen_down);
    println!("pen-up      {:.3} mm", s.pen_up);
    println!("pen lifts   {}", s.pen_lifts);
    match s.bounds {
        Some((lo, hi)) => println!(
            "bounds      {:.3} {:.3} – {:.3} {:.3} mm",
            lo.x, lo.y, hi.x, hi.y
        ),
        None => println!("bounds      (nothing drawn)"),
    }
    let t = s.plot_time.round() as u64;
    println!(
        "plot time   {}:{:02}:{:02} (estimated)",
        t / 3600,
        t / 60 % 60,
        t % 60
    );
    for w in s.warnings {
        println!("warning     {w}");
    }
    Ok(())
}
