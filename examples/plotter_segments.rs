//! Workflow 2, driving a pen plotter from your own segments:
//! `cargo run --example plotter_segments -- [DEVICE] [OUT_DIR]` (device default `hp7550a`; a
//! built-in name or `NAME@profiles.json`).
//!
//! A program of your own produces line segments — here 288 of them: the edges of a 12 × 6 grid
//! of tilted squares, emitted in a scrambled order, the way a generator or a CAD export often
//! hands them over. They become a [`Drawing`] on an A4 landscape page (one layer per pen), go
//! through [`optimize`] (merge overlaps, join touching pieces into polylines, order the paths
//! nearest-first so the pen travels little while lifted) and are written as HP-GL for the
//! device profile, atomically, as `segments.hpgl` (optimised) and `segments-raw.hpgl` (as given,
//! for comparison).
//!
//! How this example is tested: it is declared with `test = true` in `Cargo.toml`, so
//! `cargo test` (or `cargo test --example plotter_segments`) compiles this very file with its
//! `tests` module, which calls the same [`plot`] that `main` calls, measures the pen-up travel
//! of both HP-GL programs from their own `PU`/`PD` commands and has `hp2xx` read them.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use trazo::backend::{write_hpgl, HpglOptions};
use trazo::device::resolve;
use trazo::drawing::{Color, Drawing, PageSetup, PaperSize, Pen, Polyline};
use trazo::geom::Point2;
use trazo::optimize::{optimize, OptimizeOptions, OptimizeReport};
use trazo::output::write_file_atomic;

/// The user's geometry: the four edges of each tilted square of a 12 × 6 grid on an A4
/// landscape page (mm), in a scrambled but reproducible order, each edge with a random
/// direction. Even rows are pen 1, odd rows pen 2.
pub fn my_segments() -> Vec<(u32, Point2, Point2)> {
    let mut out = Vec::new();
    for row in 0..6 {
        for col in 0..12 {
            let centre = Point2::new(38.0 + 20.0 * col as f64, 45.0 + 24.0 * row as f64);
            let turn = 0.13 * (row * 12 + col) as f64;
            let corner = |k: u32| {
                let a = turn + std::f64::consts::FRAC_PI_2 * k as f64;
                centre + 7.0 * Point2::new(a.cos(), a.sin())
            };
            for k in 0..4 {
                out.push((1 + row % 2, corner(k), corner(k + 1)));
            }
        }
    }
    // A fixed linear congruential shuffle and random directions: reproducible, yet far from
    // drawing order.
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 33) as usize
    };
    for i in (1..out.len()).rev() {
        out.swap(i, next() % (i + 1));
        if next() % 2 == 0 {
            let (pen, a, b) = out[i];
            out[i] = (pen, b, a);
        }
    }
    out
}

/// The segments as a drawing: each a two-point polyline on the layer of its pen.
pub fn to_drawing(segments: &[(u32, Point2, Point2)]) -> Drawing {
    let setup = PageSetup::default()
        .with_size(PaperSize::A4)
        .with_landscape(true);
    let mut drawing = Drawing::for_page(&setup);
    for (number, a, b) in segments {
        let pen = Pen {
            number: *number,
            color: if *number == 1 {
                Color::BLACK
            } else {
                Color::rgb(200, 0, 0)
            },
            width: 0.35,
        };
        drawing
            .layer_mut(&format!("pen {number}"), pen)
            .polylines
            .push(Polyline::open(vec![*a, *b]));
    }
    drawing
}

/// What [`plot`] wrote.
pub struct Plotted {
    /// The optimiser's before/after figures.
    pub report: OptimizeReport,
    /// The optimised HP-GL program.
    pub hpgl: PathBuf,
    /// The same segments as given, unoptimised.
    pub raw_hpgl: PathBuf,
    /// The HP-GL writer's warnings (clipped geometry, pens the device lacks).
    pub warnings: Vec<String>,
}

/// Optimises the user's segments and writes both HP-GL programs for `device` into `out_dir`.
///
/// # Errors
/// An unknown device or profile file, or a write failure (no half-written file is left).
pub fn plot(device: &str, out_dir: &Path) -> trazo::Result<Plotted> {
    let hpgl_options = HpglOptions::default().with_device(resolve(device)?);
    let drawing = to_drawing(&my_segments());
    let (optimised, report) = optimize(&drawing, &OptimizeOptions::default())?;
    let (hpgl, raw_hpgl) = (
        out_dir.join("segments.hpgl"),
        out_dir.join("segments-raw.hpgl"),
    );
    let mut warnings = Vec::new();
    write_file_atomic(&raw_hpgl, |w| {
        write_hpgl(&drawing, &hpgl_options, w).map(|_| ())
    })?;
    write_file_atomic(&hpgl, |w| {
        warnings = write_hpgl(&optimised, &hpgl_options, w)?;
        Ok(())
    })?;
    Ok(Plotted {
        report,
        hpgl,
        raw_hpgl,
        warnings,
    })
}

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let device = args.next().unwrap_or_else(|| "hp7550a".into());
    let out_dir = args
        .next()
        .map_or_else(|| PathBuf::from("."), PathBuf::from);
    match plot(&device, &out_dir) {
        Ok(done) => {
            for w in &done.warnings {
                eprintln!("warning: {w}");
            }
            let (b, a) = (&done.report.before, &done.report.after);
            println!(
                "{}: {} paths (from {}), pen-up travel {:.1} mm (from {:.1}), pen-down {:.1} mm",
                done.hpgl.display(),
                a.paths,
                b.paths,
                a.pen_up,
                b.pen_up,
                a.pen_down
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("plotter_segments: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
#[path = "../tests/common/mod.rs"]
mod common;

#[cfg(test)]
mod tests {
    use super::*;

    /// Pen-up and pen-down travel of an absolute HP-GL program in plotter units, read from its
    /// `PU x,y;` and `PD x,y,…;` commands, starting where `IN` leaves the pen (0, 0).
    fn travel(hpgl: &str) -> (f64, f64) {
        let (mut at, mut up, mut down) = ((0.0f64, 0.0f64), 0.0, 0.0);
        for cmd in hpgl.split(';').map(str::trim) {
            let (lifted, args) = match cmd.get(..2) {
                Some("PU") => (true, &cmd[2..]),
                Some("PD") => (false, &cmd[2..]),
                _ => continue,
            };
            let n: Vec<f64> = args
                .split(',')
                .filter(|t| !t.is_empty())
                .map(|t| t.trim().parse().unwrap())
                .collect();
            for p in n.chunks(2) {
                let d = (p[0] - at.0).hypot(p[1] - at.1);
                if lifted {
                    up += d;
                } else {
                    down += d;
                }
                at = (p[0], p[1]);
            }
        }
        (up, down)
    }

    #[test]
    fn optimising_cuts_pen_up_travel_and_hp2xx_reads_both_programs() {
        let dir = common::scratch("example-plotter-segments");
        let done = plot("hp7550a", &dir).unwrap();
        assert!(done.warnings.is_empty(), "{:?}", done.warnings);
        assert_eq!(done.report.before.segments, 288);
        // Each square's four edges join into one closed path.
        assert_eq!(done.report.after.paths, 72);
        let raw = travel(&std::fs::read_to_string(&done.raw_hpgl).unwrap());
        let opt = travel(&std::fs::read_to_string(&done.hpgl).unwrap());
        eprintln!(
            "pen up {:.0} → {:.0} units, pen down {:.0} → {:.0}",
            raw.0, opt.0, raw.1, opt.1
        );
        assert!(opt.0 < 0.25 * raw.0, "pen-up travel {} → {}", raw.0, opt.0);
        // The same ink: pen-down travel equal within the plotter grid's rounding.
        assert!(
            (opt.1 - raw.1).abs() < 1e-3 * raw.1,
            "{} vs {}",
            raw.1,
            opt.1
        );
        // The optimiser's own figures (page mm) agree with the programs' (0.025 mm a unit).
        let unit = resolve("hp7550a").unwrap().unit_mm;
        assert!(
            (opt.1 * unit - done.report.after.pen_down).abs() < 0.01 * done.report.after.pen_down
        );
        common::check_hpgl(&done.raw_hpgl);
        common::check_hpgl(&done.hpgl);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn an_unknown_device_is_a_clear_error_and_no_file() {
        let dir = common::scratch("example-plotter-segments-bad");
        let e = plot("hp9999", &dir).err().unwrap().to_string();
        assert!(e.contains("hp9999") && !e.contains('\n'), "{e}");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
