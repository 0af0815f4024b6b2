//! Statistics of a drawing file: SVG, HP-GL, G-code or trazo JSON.
//!
//! Every format is first read into a [`Plot`] by [`crate::readback`] (SVG through the same
//! `usvg` reader as `trazo plotter`; HP-GL with its arcs; G-code with its arcs, feeds and
//! dwells; JSON drawings), then [`measure`] — the one measurement for all formats — reports
//! layers, paths, segments, pen-down and pen-up length, pen lifts, bounding box, the figures of
//! each layer and an estimated plot time. Lengths are in mm, in the page frame (origin
//! bottom-left, y up), computed in `f64`.
//!
//! The time is the file's own (G-code: each move at its feed, plus dwells) when it has one,
//! otherwise `pen-down / pen_down_speed + pen-up / pen_up_speed + lifts × pen_lift_time`
//! ([`StatsOptions`]). Malformed input (garbage, NUL bytes, truncated files, `NaN`) gives an
//! [`Error::Parse`] naming the file and line; nothing here panics on input.

use crate::error::{Error, Result};
use crate::geom::Point2;
use crate::readback::{read_plot_file, Plot, ReadOptions};
use std::path::Path;

/// Slowest and fastest pen speeds accepted, mm/s, and the longest pen lift, s: bounds that keep
/// the estimated time finite and meaningful.
pub const SPEED_RANGE: (f64, f64) = (0.01, 100_000.0);
/// Longest pen lift accepted, s.
pub const MAX_PEN_LIFT_S: f64 = 60.0;

/// Speeds and units for [`stats_from_file_with`].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct StatsOptions {
    /// Drawing speed, mm/s. Default 40 (a typical pen plotter with fibre-tip pens).
    pub pen_down_speed: f64,
    /// Travel speed with the pen up, mm/s. Default 200.
    pub pen_up_speed: f64,
    /// Time of one pen lift and drop, s. Default 0.1.
    pub pen_lift_time: f64,
    /// Length of one HP-GL plotter unit, mm. Default 0.025.
    pub hpgl_unit_mm: f64,
    /// Largest distance between a curve or arc and its chords, mm. Default 0.01.
    pub tolerance: f64,
    /// SVG: count the outlines of fill-only shapes as ink (as `trazo plotter --fill outline`
    /// draws them). Default false.
    pub outline_fills: bool,
    /// G-code: the machine's pen lift for files without trazo's header. Default none.
    pub gcode_pen: Option<crate::device::gcode::PenLift>,
}

/// One builder a field, for the fields no other method sets.
impl StatsOptions {
    /// With [`StatsOptions::pen_down_speed`].
    #[must_use]
    pub fn with_pen_down_speed(mut self, pen_down_speed: f64) -> Self {
        self.pen_down_speed = pen_down_speed;
        self
    }

    /// With [`StatsOptions::pen_up_speed`].
    #[must_use]
    pub fn with_pen_up_speed(mut self, pen_up_speed: f64) -> Self {
        self.pen_up_speed = pen_up_speed;
        self
    }

    /// With [`StatsOptions::pen_lift_time`].
    #[must_use]
    pub fn with_pen_lift_time(mut self, pen_lift_time: f64) -> Self {
        self.pen_lift_time = pen_lift_time;
        self
    }

    /// With [`StatsOptions::hpgl_unit_mm`].
    #[must_use]
    pub fn with_hpgl_unit_mm(mut self, hpgl_unit_mm: f64) -> Self {
        self.hpgl_unit_mm = hpgl_unit_mm;
        self
    }

    /// With [`StatsOptions::tolerance`].
    #[must_use]
    pub fn with_tolerance(mut self, tolerance: f64) -> Self {
        self.tolerance = tolerance;
        self
    }

    /// With [`StatsOptions::outline_fills`].
    #[must_use]
    pub fn with_outline_fills(mut self, outline_fills: bool) -> Self {
        self.outline_fills = outline_fills;
        self
    }

    /// With [`StatsOptions::gcode_pen`].
    #[must_use]
    pub fn with_gcode_pen(mut self, gcode_pen: Option<crate::device::gcode::PenLift>) -> Self {
        self.gcode_pen = gcode_pen;
        self
    }
}

impl Default for StatsOptions {
    fn default() -> Self {
        Self {
            pen_down_speed: 40.0,
            pen_up_speed: 200.0,
            pen_lift_time: 0.1,
            hpgl_unit_mm: 0.025,
            tolerance: 0.01,
            outline_fills: false,
            gcode_pen: None,
        }
    }
}

impl StatsOptions {
    /// Speeds from a G-code machine profile: its drawing feed, its travel feed (or rapid speed)
    /// and its pen dwell (one after the lift, one after the drop), with its pen lift for reading
    /// G-code.
    pub fn with_gcode_profile(mut self, p: &crate::device::gcode::GcodeProfile) -> Self {
        self.pen_down_speed = p.draw_feed / 60.0;
        self.pen_up_speed = p.travel_feed.unwrap_or(p.rapid_feed) / 60.0;
        self.pen_lift_time = 2.0 * p.pen_dwell;
        self.gcode_pen = Some(p.pen);
        self
    }

    /// Checks the speeds ([`SPEED_RANGE`]), the pen lift time (0 to [`MAX_PEN_LIFT_S`]) and the
    /// unit.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the option and its accepted range.
    pub fn validate(&self) -> Result<()> {
        let (lo, hi) = SPEED_RANGE;
        for (name, v) in [
            ("pen-down-speed", self.pen_down_speed),
            ("pen-up-speed", self.pen_up_speed),
        ] {
            if !(v.is_finite() && (lo..=hi).contains(&v)) {
                return Err(Error::invalid(
                    "speed",
                    format!("--{name}: expected {lo} to {hi} mm/s"),
                ));
            }
        }
        let t = self.pen_lift_time;
        if !(t.is_finite() && (0.0..=MAX_PEN_LIFT_S).contains(&t)) {
            return Err(Error::invalid(
                "pen lift time",
                format!("--pen-lift-time: expected 0 to {MAX_PEN_LIFT_S} s"),
            ));
        }
        let u = self.hpgl_unit_mm;
        if !(u.is_finite() && (1e-6..=10.0).contains(&u)) {
            return Err(Error::invalid(
                "HPGL unit",
                "plotter unit: expected 1e-6 to 10 mm",
            ));
        }
        let tol = self.tolerance;
        if !(tol.is_finite() && (1e-6..=100.0).contains(&tol)) {
            return Err(Error::invalid(
                "tolerance",
                "--tolerance: expected 1e-6 to 100 mm",
            ));
        }
        Ok(())
    }

    /// The reader options these statistics need.
    pub fn read_options(&self) -> ReadOptions {
        ReadOptions {
            tolerance: self.tolerance,
            hpgl_unit_mm: self.hpgl_unit_mm,
            gcode_feeds: (self.pen_down_speed * 60.0, self.pen_up_speed * 60.0),
            outline_fills: self.outline_fills,
            gcode_pen: self.gcode_pen,
            ..ReadOptions::default()
        }
    }
}

/// The figures of one layer.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LayerStats {
    /// Layer name.
    pub name: String,
    /// Pen number.
    pub pen: u32,
    /// Pen-down runs.
    pub paths: usize,
    /// Straight segments.
    pub segments: usize,
    /// Drawn length, mm.
    pub pen_down: f64,
}

/// What a drawing file contains.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Stats {
    /// Layers that draw something.
    pub layers: usize,
    /// Pen-down runs.
    pub paths: usize,
    /// Straight segments.
    pub segments: usize,
    /// Drawn length, mm.
    pub pen_down: f64,
    /// Pen-up travel, mm.
    pub pen_up: f64,
    /// Pen lifts (one per path).
    pub pen_lifts: usize,
    /// Bounding box of the ink, mm, or `None` when nothing is drawn.
    pub bounds: Option<(Point2, Point2)>,
    /// Estimated plot time, s.
    pub plot_time: f64,
    /// The layers that draw, in plot order of first use.
    pub per_layer: Vec<LayerStats>,
    /// Things the reader could not take into account.
    pub warnings: Vec<String>,
}

impl Stats {
    /// The report `trazo stats` prints (and the HTML preview tabulates): a label and a value
    /// per row, numbers at 0.001 mm.
    pub fn rows(&self) -> Vec<(String, String)> {
        let mut rows = vec![
            ("layers".to_string(), self.layers.to_string()),
            ("paths".to_string(), self.paths.to_string()),
            ("segments".to_string(), self.segments.to_string()),
            ("pen-down".to_string(), format!("{} mm", mm(self.pen_down))),
            ("pen-up".to_string(), format!("{} mm", mm(self.pen_up))),
            ("pen lifts".to_string(), self.pen_lifts.to_string()),
            (
                "bounds".to_string(),
                match self.bounds {
                    Some((lo, hi)) => {
                        format!("{} {} – {} {} mm", mm(lo.x), mm(lo.y), mm(hi.x), mm(hi.y))
                    }
                    None => "(nothing drawn)".to_string(),
                },
            ),
        ];
        let t = self.plot_time.round() as u64;
        rows.push((
            "plot time".to_string(),
            format!("{}:{:02}:{:02} (estimated)", t / 3600, t / 60 % 60, t % 60),
        ));
        for l in &self.per_layer {
            rows.push((
                "layer".to_string(),
                format!(
                    "{} (pen {}): {} paths, {} segments, {} mm",
                    l.name,
                    l.pen,
                    l.paths,
                    l.segments,
                    mm(l.pen_down)
                ),
            ));
        }
        rows.extend(
            self.warnings
                .iter()
                .map(|w| ("warning".to_string(), w.clone())),
        );
        rows
    }
}

/// `v` at 0.001 mm, without `-0.000`.
fn mm(v: f64) -> String {
    crate::number::fixed(v, 3)
}

/// Statistics of `path` with the default [`StatsOptions`]; the format is chosen by extension
/// (`.svg`, `.hpgl`/`.plt`, `.gcode`/`.nc`, `.json`).
///
/// # Errors
/// [`Error::Io`] if the file cannot be read, [`Error::Invalid`] for another extension,
/// [`Error::Parse`] with the line for malformed content.
pub fn stats_from_file(path: &Path) -> Result<Stats> {
    stats_from_file_with(path, &StatsOptions::default())
}

/// Statistics of `path` with `options` (see [`stats_from_file`]).
///
/// # Errors
/// As [`stats_from_file`], and [`Error::Invalid`] for options out of range
/// ([`StatsOptions::validate`]).
pub fn stats_from_file_with(path: &Path, options: &StatsOptions) -> Result<Stats> {
    options.validate()?;
    let plot = read_plot_file(path, &options.read_options())?;
    Ok(measure(&plot, options))
}

/// Measures a plot: the one measurement of every format (see the module docs).
pub fn measure(plot: &Plot, options: &StatsOptions) -> Stats {
    let mut s = Stats::default();
    let mut per_layer: Vec<Option<LayerStats>> = vec![None; plot.layers.len()];
    let mut order = Vec::new();
    for run in &plot.runs {
        let length = run.length();
        if !run.down {
            s.pen_up += length;
            continue;
        }
        let segments = run.points.len() - 1;
        s.paths += 1;
        s.pen_lifts += 1;
        s.segments += segments;
        s.pen_down += length;
        if let Some(slot) = per_layer.get_mut(run.layer) {
            let l = slot.get_or_insert_with(|| {
                order.push(run.layer);
                let layer = &plot.layers[run.layer];
                LayerStats {
                    name: layer.name.clone(),
                    pen: layer.pen,
                    ..LayerStats::default()
                }
            });
            l.paths += 1;
            l.segments += segments;
            l.pen_down += length;
        }
    }
    s.per_layer = order
        .into_iter()
        .filter_map(|i| per_layer[i].take())
        .collect();
    s.layers = s.per_layer.len();
    s.bounds = plot.bounds(true);
    s.plot_time = plot.file_time.unwrap_or(
        s.pen_down / options.pen_down_speed
            + s.pen_up / options.pen_up_speed
            + s.pen_lifts as f64 * options.pen_lift_time,
    );
    s.warnings = plot.notes.clone();
    s
}

/// The motion model's time line of an HP-GL (`hpgl`) or G-code file: `(offset, seconds)` pairs
/// in increasing offset, the estimated plot time of everything before each command's byte
/// offset, and the whole time at the end of the text. Used for the ETA of [`crate::send`].
///
/// Each pen-down run costs its length at the pen-down speed plus one lift, each travel its
/// length at the pen-up speed; for G-code, whose file fixes its own time (feeds, dwells), the
/// line is scaled to end at that time.
///
/// # Errors
/// The errors of the reader ([`crate::readback`]).
pub fn plot_timeline(
    text: &str,
    source: &Path,
    hpgl: bool,
    options: &StatsOptions,
) -> Result<Vec<(usize, f64)>> {
    let read = options.read_options();
    let plot = if hpgl {
        crate::readback::hpgl::read_hpgl(text, source, &read)?
    } else {
        crate::readback::gcode::read_gcode(text, source, &read)?
    };
    let cost = |run: &crate::readback::Run, points: usize| {
        let end = points.min(run.points.len());
        let length: f64 = run.points[..end]
            .windows(2)
            .map(|w| w[0].distance(w[1]))
            .sum();
        if run.down {
            length / options.pen_down_speed + options.pen_lift_time
        } else {
            length / options.pen_up_speed
        }
    };
    // Time when each run is complete, cumulated.
    let mut done = Vec::with_capacity(plot.runs.len() + 1);
    done.push(0.0);
    for run in &plot.runs {
        let before = done.last().copied().unwrap_or(0.0);
        done.push(before + cost(run, run.points.len()));
    }
    let total = done.last().copied().unwrap_or(0.0);
    let scale = match plot.file_time {
        Some(t) if total > 0.0 => t / total,
        _ => 1.0,
    };
    let mut out: Vec<(usize, f64)> = plot
        .marks
        .iter()
        .map(|m| {
            let t = match m.run {
                0 => 0.0,
                r => done[r - 1] + cost(&plot.runs[r - 1], m.points),
            };
            (m.offset, t * scale)
        })
        .collect();
    out.push((text.len(), total * scale));
    out.dedup_by(|b, a| a.0 == b.0);
    Ok(out)
}

#[cfg(test)]
mod tests;
