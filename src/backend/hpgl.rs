//! HP-GL backend for pen plotters.
//!
//! The program is `IN;`, an optional `PS n;` (paper select, from the device profile), then per
//! non-empty layer `SP n;` (the layer's pen number), an optional `VS v;`, `LT2,len;` … `LT;`
//! around a dashed layer, and its polylines as
//! `PU x,y;` followed by `PD x,y,…;` — absolute coordinates, or with
//! [`HpglOptions::relative`] `PR;` and differences. Each point is first rounded to the plotter
//! grid and differences are taken between rounded points, so relative output cannot drift. The
//! program ends with a pen-up move to the park position and `SP0;`. Every command is followed
//! by a newline.
//!
//! Page millimetres are mapped to plotter units by [`PlotterMap`] (device unit length, paper
//! origin, y direction, rotation). Geometry outside the device's admissible range is clipped
//! exactly (Liang–Barsky) and reported in the returned warnings, never silently dropped.
//! Fills are not plotted (a plotter draws lines); a warning says so when a layer has fills.

use crate::device::{self, DeviceProfile, PlotterMap};
use crate::drawing::{Drawing, Polyline};
use crate::error::{Error, Result};
use crate::geom::clip::clip_segment;
use crate::geom::Point2;
use std::fmt::Write as _;
use std::io::Write;

/// Options of the HP-GL writer.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct HpglOptions {
    /// The plotter. Default: the built-in `hp7475a`.
    pub device: DeviceProfile,
    /// Paper name on that device; `None` (default) takes the device's first paper.
    pub paper: Option<String>,
    /// Rotate the page 90°; `None` (default) rotates when page and paper orientation differ.
    pub rotate: Option<bool>,
    /// Relative coordinates (`PR`) instead of absolute. Default false.
    pub relative: bool,
    /// Pen velocities (`VS`, cm/s) by pen number, sent after each `SP`. Default none.
    pub velocities: Vec<(u32, f64)>,
    /// Most coordinate pairs in one `PD` command (old plotters have small buffers); `None`
    /// (default) for no limit.
    pub max_pairs_per_command: Option<usize>,
    /// Where the pen is parked at the end, plotter units; `None` (default) is the paper's
    /// upper-right range corner.
    pub park: Option<(i64, i64)>,
}

/// One builder a field, for the fields no other method sets.
impl HpglOptions {
    /// With [`HpglOptions::velocities`].
    #[must_use]
    pub fn with_velocities(mut self, velocities: Vec<(u32, f64)>) -> Self {
        self.velocities = velocities;
        self
    }

    /// With [`HpglOptions::max_pairs_per_command`].
    #[must_use]
    pub fn with_max_pairs_per_command(mut self, max_pairs_per_command: Option<usize>) -> Self {
        self.max_pairs_per_command = max_pairs_per_command;
        self
    }
}

impl Default for HpglOptions {
    fn default() -> Self {
        Self {
            device: device::builtin("hp7475a").unwrap_or_else(|_| DeviceProfile {
                name: "hp7475a".into(),
                description: String::new(),
                unit_mm: 0.02488,
                pens: 6,
                y_up: true,
                papers: Vec::new(),
            }),
            paper: None,
            rotate: None,
            relative: false,
            velocities: Vec::new(),
            max_pairs_per_command: None,
            park: None,
        }
    }
}

impl HpglOptions {
    /// With another device.
    #[must_use]
    pub fn with_device(mut self, device: DeviceProfile) -> Self {
        self.device = device;
        self
    }
    /// With a paper name.
    #[must_use]
    pub fn with_paper(mut self, paper: impl Into<String>) -> Self {
        self.paper = Some(paper.into());
        self
    }
    /// Forces rotation on or off.
    #[must_use]
    pub fn with_rotate(mut self, rotate: bool) -> Self {
        self.rotate = Some(rotate);
        self
    }
    /// Relative (`PR`) or absolute coordinates.
    #[must_use]
    pub fn with_relative(mut self, relative: bool) -> Self {
        self.relative = relative;
        self
    }
    /// With a velocity (cm/s) for pen `pen`.
    #[must_use]
    pub fn with_velocity(mut self, pen: u32, velocity: f64) -> Self {
        self.velocities.retain(|(p, _)| *p != pen);
        self.velocities.push((pen, velocity));
        self
    }
    /// With a cap on coordinate pairs per `PD`.
    #[must_use]
    pub fn with_max_pairs(mut self, pairs: usize) -> Self {
        self.max_pairs_per_command = Some(pairs);
        self
    }
    /// With a park position (plotter units).
    #[must_use]
    pub fn with_park(mut self, x: i64, y: i64) -> Self {
        self.park = Some((x, y));
        self
    }

    /// Whether a `width × height` page is turned 90° onto `paper`: [`HpglOptions::rotate`], or
    /// when page and paper orientation differ ([`PlotterMap::auto_rotate`]). The writer, the
    /// margin rule and the output's report all ask this.
    pub fn turns_page(&self, paper: &device::PaperProfile, width: f64, height: f64) -> bool {
        self.rotate
            .unwrap_or_else(|| PlotterMap::auto_rotate(paper, width, height))
    }
}

/// Writes `drawing` as HP-GL and returns the warnings (clipped geometry, ignored fills).
///
/// # Errors
/// [`Error::Invalid`] for non-finite coordinates, an unknown paper, a pen number outside
/// `1..=pens`, a bad velocity or a zero pair cap (nothing is written then);
/// [`Error::Write`] when `out` fails.
pub fn write_hpgl(
    drawing: &Drawing,
    options: &HpglOptions,
    mut out: impl Write,
) -> Result<Vec<String>> {
    let (text, warnings) = hpgl_string(drawing, options)?;
    out.write_all(text.as_bytes())?;
    Ok(warnings)
}

/// The HP-GL program as a string with its warnings (see [`write_hpgl`]).
///
/// # Errors
/// As [`write_hpgl`].
pub fn hpgl_string(drawing: &Drawing, options: &HpglOptions) -> Result<(String, Vec<String>)> {
    drawing.validate()?;
    let dev = &options.device;
    dev.validate()?;
    let paper = dev.paper(options.paper.as_deref())?;
    if options.max_pairs_per_command == Some(0) {
        return Err(Error::invalid(
            "hpgl",
            "the cap on pairs per PD must be at least 1",
        ));
    }
    for (pen, v) in &options.velocities {
        if !(v.is_finite() && *v > 0.0 && *v <= 1000.0) {
            return Err(Error::invalid("velocity", format!("pen {pen}: {v} cm/s")));
        }
    }
    let (w, h) = (drawing.page.width, drawing.page.height);
    let map = PlotterMap::new(dev, paper, w, h, options.turns_page(paper, w, h));
    let mut warnings = Vec::new();
    let mut pen = Program::new(options);
    pen.cmd("IN");
    if let Some(ps) = paper.ps {
        pen.cmd(&format!("PS{ps}"));
    }
    if options.relative {
        pen.cmd("PR");
    }
    for layer in &drawing.layers {
        if layer.polylines.iter().all(|p| p.points.is_empty()) {
            if !layer.fills.is_empty() {
                warnings.push(format!("layer '{}': fills are not plotted", layer.name));
            }
            continue;
        }
        let (n, note) = crate::device::pen_on_device(&layer.name, layer.pen.number, dev)?;
        warnings.extend(note);
        if !layer.fills.is_empty() {
            warnings.push(format!("layer '{}': fills are not plotted", layer.name));
        }
        pen.cmd(&format!("SP{n}"));
        if let Some((_, v)) = options.velocities.iter().find(|(p, _)| *p == n) {
            let mut s = String::from("VS");
            crate::number::push_fixed(&mut s, *v, 2);
            pen.cmd(&s);
        }
        // A dashed layer (hidden lines) plots dashed: line type 2, its pattern length given, as
        // HP-GL wants, in percent of the P1–P2 diagonal (the paper's range by default).
        let dashed = !layer.dash.is_empty();
        if dashed {
            let pattern: f64 = layer.dash.iter().sum();
            let (dx, dy) = (
                (paper.x_max - paper.x_min) as f64,
                (paper.y_max - paper.y_min) as f64,
            );
            let diagonal = dx.hypot(dy) * dev.unit_mm;
            let mut s = String::from("LT2,");
            crate::number::push_fixed(&mut s, (100.0 * pattern / diagonal).clamp(0.01, 100.0), 2);
            pen.cmd(&s);
        }
        let mut clipped = Clipped::default();
        for line in &layer.polylines {
            plot_polyline(&mut pen, line, &map, &mut clipped);
        }
        if dashed {
            pen.cmd("LT");
        }
        if clipped.segments > 0 {
            warnings.push(format!(
                "layer '{}': {} segment(s) outside the plotting range of {} {} were clipped ({} mm of line removed)",
                layer.name,
                clipped.segments,
                dev.name,
                paper.name,
                crate::number::fixed(clipped.lost_units * dev.unit_mm, 3)
            ));
        }
    }
    let park = options.park.unwrap_or((paper.x_max, paper.y_max));
    pen.pen_up_to(park);
    pen.cmd("SP0");
    Ok((pen.text, warnings))
}

#[derive(Default)]
struct Clipped {
    segments: usize,
    lost_units: f64,
}

/// Clips `line` to the range and plots each inside run.
fn plot_polyline(pen: &mut Program<'_>, line: &Polyline, map: &PlotterMap, clipped: &mut Clipped) {
    let pts: Vec<Point2> = line.points.iter().map(|p| map.apply(*p)).collect();
    if pts.len() == 1 {
        if map.range.contains(pts[0]) {
            let g = grid(pts[0]);
            pen.pen_up_to(g);
            pen.pen_down(&[g]);
        } else {
            clipped.segments += 1;
        }
        return;
    }
    let mut run: Vec<(i64, i64)> = Vec::new();
    let segs = line.segments().map(|(a, b)| (map.apply(a), map.apply(b)));
    for (a, b) in segs {
        match clip_segment(a, b, &map.range) {
            Some((ca, cb)) => {
                let lost = (b - a).length() - (cb - ca).length();
                if lost > 1e-9 * (1.0 + (b - a).length()) {
                    clipped.segments += 1;
                    clipped.lost_units += lost;
                }
                let (ga, gb) = (grid(ca), grid(cb));
                if run.last() != Some(&ga) {
                    flush(pen, &mut run);
                    run.push(ga);
                }
                run.push(gb);
                if cb != b {
                    flush(pen, &mut run);
                }
            }
            None => {
                clipped.segments += 1;
                clipped.lost_units += (b - a).length();
                flush(pen, &mut run);
            }
        }
    }
    flush(pen, &mut run);
}

fn flush(pen: &mut Program<'_>, run: &mut Vec<(i64, i64)>) {
    if let Some(&first) = run.first() {
        pen.pen_up_to(first);
        run.dedup();
        if run.len() == 1 {
            pen.pen_down(&[first]); // a dot: keep the ink of a segment shorter than one unit
        } else {
            pen.pen_down(&run[1..]);
        }
    }
    run.clear();
}

fn grid(p: Point2) -> (i64, i64) {
    (p.x.round() as i64, p.y.round() as i64)
}

/// The program text and the pen's current (rounded) position.
struct Program<'a> {
    text: String,
    at: (i64, i64),
    options: &'a HpglOptions,
}

impl<'a> Program<'a> {
    fn new(options: &'a HpglOptions) -> Self {
        Self {
            text: String::new(),
            at: (0, 0),
            options,
        }
    }

    fn cmd(&mut self, c: &str) {
        self.text.push_str(c);
        self.text.push_str(";\n");
    }

    fn push_point(&mut self, p: (i64, i64)) {
        let (x, y) = if self.options.relative {
            (p.0 - self.at.0, p.1 - self.at.1)
        } else {
            p
        };
        let _ = write!(self.text, "{x},{y}");
        self.at = p;
    }

    fn pen_up_to(&mut self, p: (i64, i64)) {
        self.text.push_str("PU");
        self.push_point(p);
        self.text.push_str(";\n");
    }

    fn pen_down(&mut self, points: &[(i64, i64)]) {
        let cap = self.options.max_pairs_per_command.unwrap_or(usize::MAX);
        for chunk in points.chunks(cap) {
            self.text.push_str("PD");
            for (k, p) in chunk.iter().enumerate() {
                if k > 0 {
                    self.text.push(',');
                }
                self.push_point(*p);
            }
            self.text.push_str(";\n");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::device::{Origin, PaperProfile};
    use crate::drawing::Pen;

    /// A synthetic plotter with 1 mm units and a 0..100 × 0..50 range.
    fn mm_device() -> DeviceProfile {
        DeviceProfile {
            name: "mm".into(),
            description: String::new(),
            unit_mm: 1.0,
            pens: 2,
            y_up: true,
            papers: vec![PaperProfile {
                name: "test".into(),
                width_mm: 100.0,
                height_mm: 50.0,
                origin: Origin::LowerLeft,
                x_min: 0,
                y_min: 0,
                x_max: 100,
                y_max: 50,
                ps: Some(4),
            }],
        }
    }

    fn drawing() -> Drawing {
        let mut d = Drawing::new(100.0, 50.0);
        let l = d.layer_mut("a", Pen::default());
        l.polylines.push(Polyline::closed(vec![
            Point2::new(10.0, 10.0),
            Point2::new(20.4, 10.0),
            Point2::new(20.4, 20.6),
        ]));
        let l = d.layer_mut(
            "b",
            Pen {
                number: 2,
                ..Pen::default()
            },
        );
        l.polylines.push(Polyline::open(vec![
            Point2::new(0.4, 0.4),
            Point2::new(1.4, 1.6),
        ]));
        d
    }

    fn opts() -> HpglOptions {
        HpglOptions::default()
            .with_device(mm_device())
            .with_park(0, 0)
    }

    #[test]
    fn golden_dashed_layer() {
        let mut d = drawing();
        // Pattern 1.5 + 1.0 mm on a 100 × 50 mm range: 2.5 / 111.80 = 2.24 % of the diagonal.
        d.layers[1].dash = vec![1.5, 1.0];
        let (text, _) = hpgl_string(&d, &opts()).unwrap();
        assert_eq!(
            text,
            "IN;\nPS4;\nSP1;\nPU10,10;\nPD20,10,20,21,10,10;\nSP2;\nLT2,2.24;\nPU0,0;\nPD1,2;\nLT;\nPU0,0;\nSP0;\n"
        );
    }

    #[test]
    fn golden_absolute() {
        let (text, warnings) = hpgl_string(&drawing(), &opts().with_velocity(2, 10.0)).unwrap();
        assert_eq!(
            text,
            "IN;\nPS4;\nSP1;\nPU10,10;\nPD20,10,20,21,10,10;\nSP2;\nVS10;\nPU0,0;\nPD1,2;\nPU0,0;\nSP0;\n"
        );
        assert!(warnings.is_empty());
    }

    #[test]
    fn golden_relative_has_no_drift_and_pairs_are_capped() {
        let mut d = Drawing::new(100.0, 50.0);
        // 0.6 mm steps: rounded points 0,1,1,2,2,3; differences of rounded points, never of
        // the exact ones (which would give 1,1,1,1,1 and end at 5 instead of 3).
        let pts = (0..6).map(|i| Point2::new(0.6 * i as f64, 0.0)).collect();
        d.layer_mut("a", Pen::default())
            .polylines
            .push(Polyline::open(pts));
        let (text, _) = hpgl_string(&d, &opts().with_relative(true).with_max_pairs(2)).unwrap();
        assert_eq!(
            text,
            "IN;\nPS4;\nPR;\nSP1;\nPU0,0;\nPD1,0,1,0;\nPD1,0;\nPU-3,0;\nSP0;\n"
        );
        let (abs, _) = hpgl_string(&d, &opts()).unwrap();
        assert_eq!(
            abs,
            "IN;\nPS4;\nSP1;\nPU0,0;\nPD1,0,2,0,3,0;\nPU0,0;\nSP0;\n"
        );
    }

    #[test]
    fn out_of_range_is_clipped_with_a_warning() {
        let mut d = Drawing::new(100.0, 50.0);
        d.layer_mut("a", Pen::default())
            .polylines
            .push(Polyline::open(vec![
                Point2::new(90.0, 10.0),
                Point2::new(110.0, 10.0),
                Point2::new(110.0, 20.0),
                Point2::new(90.0, 20.0),
            ]));
        let (text, warnings) = hpgl_string(&d, &opts()).unwrap();
        assert_eq!(
            text,
            "IN;\nPS4;\nSP1;\nPU90,10;\nPD100,10;\nPU100,20;\nPD90,20;\nPU0,0;\nSP0;\n"
        );
        assert_eq!(warnings.len(), 1);
        assert!(
            warnings[0].contains("3 segment(s)") && warnings[0].contains("30 mm"),
            "{warnings:?}"
        );
    }

    #[test]
    fn pens_are_cycled_and_pen_zero_and_nan_are_refused() {
        let mut d = drawing();
        d.layers[0].pen.number = 0;
        assert!(hpgl_string(&d, &opts()).is_err());
        let pens = opts().device.pens;
        d.layers[0].pen.number = pens + 1;
        let (text, warnings) = hpgl_string(&d, &opts()).unwrap();
        assert!(text.contains("SP1;") && !text.contains(&format!("SP{};", pens + 1)));
        assert!(warnings[0].contains("plotted with pen 1"), "{warnings:?}");
        let mut d = drawing();
        d.layers[0].polylines[0].points[0].y = f64::NAN;
        assert!(hpgl_string(&d, &opts()).is_err());
        assert!(hpgl_string(&drawing(), &opts().with_max_pairs(0)).is_err());
    }
}
