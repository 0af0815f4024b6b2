//! Plotter files read back into a [`Plot`]: what a pen plotter does with a drawing, in order.
//!
//! One reader per format, chosen by extension ([`read_plot_file`]):
//!
//! - **SVG** through the same `usvg` reader `trazo plotter` uses ([`crate::input::read_svg`]): units,
//!   `viewBox`, nested transforms, `<use>`, CSS, every shape; curves flattened within
//!   [`ReadOptions::tolerance`] (mm on paper). Stroked paths only (fill-only shapes are skipped
//!   and counted in a note), in document order, one layer per Inkscape layer. usvg keeps
//!   coordinates as 32-bit floats; where the drawing lies so far from the origin that their
//!   resolution is coarser than [`ReadOptions::resolution`], a note gives the figure (see
//!   [`read_svg_plot`]).
//! - **HP-GL** ([`read_hpgl`]): `IN PU PD PA PR SP LT` and the arcs `CI AA AR` (flattened within the
//!   tolerance); every other instruction is counted in a note.
//! - **G-code** ([`read_gcode`]): `G0 G1 G2 G3` (arcs flattened), pen state from the pen commands the
//!   file's header names, feeds and dwells for the plot time.
//! - **trazo JSON**: a [`Drawing`] written by [`crate::backend::write_json`].
//!
//! A [`Plot`] keeps the page frame of a [`Drawing`] (mm, origin bottom-left, y up; the SVG's
//! y-down frame is flipped) and lists [`Run`]s in plot order: pen-down strokes and the pen-up
//! travel between them, exactly as the file moves the pen. [`crate::stats`] measures it and
//! [`crate::preview::write_html`] previews it. [`Plot::from_drawing`] gives the plot of a drawing
//! trazo has made, drawn layer by layer in order (what every backend writes).

pub(crate) mod gcode;
pub(crate) mod hpgl;
pub(crate) mod svg;

pub use gcode::read_gcode;
pub use hpgl::read_hpgl;
pub use svg::read_svg_plot;

use crate::drawing::{Color, Drawing, Pen, Polyline};
use crate::error::{Error, Location, Result};
use crate::geom::Point2;
use std::path::Path;

/// Most points a read plot may hold (arcs included): a bound on memory for hostile input.
pub const MAX_PLOT_POINTS: usize = 20_000_000;

/// Options of the readers.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct ReadOptions {
    /// Largest distance between a curve or arc and its chords, mm. Default 0.01.
    pub tolerance: f64,
    /// Length of one HP-GL plotter unit, mm. Default 0.025 (40 units per mm).
    pub hpgl_unit_mm: f64,
    /// G-code feeds used before the file sets one: drawing and travel, mm/min. Default 2400
    /// and 12000 (40 and 200 mm/s).
    pub gcode_feeds: (f64, f64),
    /// The finest detail that must survive reading, mm: a note is given where the SVG reader's
    /// 32-bit floats are coarser. Default 0.0005 (half the printed 0.001 mm).
    pub resolution: f64,
    /// SVG: draw the outlines of fill-only shapes (else they are skipped and counted).
    /// Default false.
    pub outline_fills: bool,
    /// G-code: the machine's pen lift, for files without trazo's header (see [`read_gcode`]).
    /// Default none.
    pub gcode_pen: Option<crate::device::gcode::PenLift>,
}

/// One builder a field, for the fields no other method sets.
impl ReadOptions {
    /// With [`ReadOptions::tolerance`].
    #[must_use]
    pub fn with_tolerance(mut self, tolerance: f64) -> Self {
        self.tolerance = tolerance;
        self
    }

    /// With [`ReadOptions::hpgl_unit_mm`].
    #[must_use]
    pub fn with_hpgl_unit_mm(mut self, hpgl_unit_mm: f64) -> Self {
        self.hpgl_unit_mm = hpgl_unit_mm;
        self
    }

    /// With [`ReadOptions::gcode_feeds`].
    #[must_use]
    pub fn with_gcode_feeds(mut self, gcode_feeds: (f64, f64)) -> Self {
        self.gcode_feeds = gcode_feeds;
        self
    }

    /// With [`ReadOptions::resolution`].
    #[must_use]
    pub fn with_resolution(mut self, resolution: f64) -> Self {
        self.resolution = resolution;
        self
    }

    /// With [`ReadOptions::outline_fills`].
    #[must_use]
    pub fn with_outline_fills(mut self, outline_fills: bool) -> Self {
        self.outline_fills = outline_fills;
        self
    }

    /// With [`ReadOptions::gcode_pen`].
    #[must_use]
    pub fn with_gcode_pen(mut self, gcode_pen: Option<crate::device::gcode::PenLift>) -> Self {
        self.gcode_pen = gcode_pen;
        self
    }
}

impl Default for ReadOptions {
    fn default() -> Self {
        Self {
            tolerance: 0.01,
            hpgl_unit_mm: 0.025,
            gcode_feeds: (2400.0, 12_000.0),
            resolution: 0.0005,
            outline_fills: false,
            gcode_pen: None,
        }
    }
}

/// One layer (a pen) of a plot.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotLayer {
    /// Layer name: the SVG or JSON layer, `pen N` for HP-GL, `tool N` for G-code.
    pub name: String,
    /// Pen number.
    pub pen: u32,
    /// Colour to preview it with.
    pub color: Color,
}

/// One continuous pen movement: down (ink) or up (travel), through `points` in order.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// Index into [`Plot::layers`] (for travel, the layer of the pen that travels).
    pub layer: usize,
    /// Whether the pen is down.
    pub down: bool,
    /// The points, at least one (a pen-down run of one point is a dot).
    pub points: Vec<Point2>,
}

impl Run {
    /// Length of the run, mm.
    pub fn length(&self) -> f64 {
        self.points.windows(2).map(|w| w[0].distance(w[1])).sum()
    }
}

/// What a plotter does with a drawing, in order (see the module docs).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Plot {
    /// Page width and height, mm, when the file says (SVG, JSON); `None` for HP-GL and G-code.
    pub page: Option<(f64, f64)>,
    /// Layers in order of first use.
    pub layers: Vec<PlotLayer>,
    /// Pen-down and pen-up runs in plot order.
    pub runs: Vec<Run>,
    /// Plot time the file itself determines (G-code feeds and dwells), s; `None` when the
    /// speeds of [`crate::stats::StatsOptions`] apply.
    pub file_time: Option<f64>,
    /// What the reader could not take into account, one sentence each.
    pub notes: Vec<String>,
    /// HP-GL and G-code: how far the plot had got at the start of each command (for the ETA of
    /// [`crate::send`]); empty for SVG and JSON.
    pub marks: Vec<PlotMark>,
}

/// How far a plot had got when the command at `offset` (a byte offset in the file) began:
/// `runs[..run]` done, the last of them through its first `points` points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PlotMark {
    /// Byte offset of the command in the file.
    pub offset: usize,
    /// Runs begun before it.
    pub run: usize,
    /// Points of the last of those runs reached before it.
    pub points: usize,
}

impl Plot {
    /// The plot of `drawing` as trazo's backends write it: layer by layer, outlined fills then
    /// polylines, each layer's items in order, the pen travelling from the origin.
    pub fn from_drawing(drawing: &Drawing) -> Plot {
        let mut builder = Builder::new(Point2::ZERO);
        let mut plot = Plot {
            page: Some((drawing.page.width, drawing.page.height)),
            ..Plot::default()
        };
        for layer in &drawing.layers {
            let index = plot.layers.len();
            let outlines = layer
                .fills
                .iter()
                .filter(|f| f.outline && f.points.len() >= 2)
                .map(|f| Polyline::closed(f.points.clone()));
            let lines = layer
                .polylines
                .iter()
                .filter(|l| !l.points.is_empty())
                .cloned();
            for line in outlines.chain(lines) {
                builder.polyline(index, &line);
            }
            plot.layers.push(PlotLayer {
                name: layer.name.clone(),
                pen: layer.pen.number,
                color: layer.pen.color,
            });
        }
        plot.runs = builder.finish();
        plot
    }

    /// The pen-down strokes as a [`Drawing`], one layer per plot layer (travel left out). The
    /// page is the plot's, or the ink's bounding box from the origin when the file gives none.
    pub fn to_drawing(&self) -> Drawing {
        let (w, h) = self.page.unwrap_or_else(|| match self.bounds(true) {
            Some((_, hi)) => (hi.x.max(1.0), hi.y.max(1.0)),
            None => (1.0, 1.0),
        });
        let mut d = Drawing::new(w, h);
        for l in &self.layers {
            let pen = Pen {
                number: l.pen,
                color: l.color,
                ..Pen::default()
            };
            d.layers
                .push(crate::drawing::Layer::new(l.name.clone(), pen));
        }
        for run in self.runs.iter().filter(|r| r.down) {
            let mut points = run.points.clone();
            if points.len() == 1 {
                points.push(points[0]);
            }
            d.layers[run.layer].polylines.push(Polyline::open(points));
        }
        d
    }

    /// Bounding box of the ink (`ink_only`) or of every point the pen reaches.
    pub fn bounds(&self, ink_only: bool) -> Option<(Point2, Point2)> {
        self.runs
            .iter()
            .filter(|r| r.down || !ink_only)
            .flat_map(|r| &r.points)
            .fold(None, |b, &p| match b {
                None => Some((p, p)),
                Some((lo, hi)) => Some((lo.min(p), hi.max(p))),
            })
    }

    /// Number of pen-down runs (strokes).
    pub fn strokes(&self) -> usize {
        self.runs.iter().filter(|r| r.down).count()
    }
}

/// Reads a plotter file into a [`Plot`]; the format follows the extension (`.svg`,
/// `.hpgl`/`.plt`, `.gcode`/`.nc`, `.json`). The file is read through the bounded reader
/// ([`crate::input_text::SIDE_FILE_LIMIT`]).
///
/// # Errors
/// [`Error::Io`] when it cannot be read, [`Error::Invalid`] for another extension or bad
/// options, [`Error::Parse`] naming the file and line for malformed content (garbage, NUL
/// bytes, truncated files, non-finite numbers).
pub fn read_plot_file(path: &Path, options: &ReadOptions) -> Result<Plot> {
    check_options(options)?;
    use crate::backend::Format;
    let format = Format::from_path(path)?;
    if !matches!(
        format,
        Format::Svg | Format::Hpgl | Format::Json | Format::Gcode
    ) {
        return Err(Error::invalid(
            "input",
            format!(
                "{}: expected an SVG, HPGL (.hpgl, .plt), G-code (.gcode, .nc) or trazo JSON drawing",
                path.display()
            ),
        ));
    }
    // The bounded reader refuses NUL bytes (binary files) with their line.
    let text = crate::input_text::read_text(path, crate::input_text::SIDE_FILE_LIMIT)?;
    match format {
        Format::Svg => svg::read_svg_plot(&text, path, options),
        Format::Hpgl => hpgl::read_hpgl(&text, path, options),
        Format::Gcode => gcode::read_gcode(&text, path, options),
        _ => {
            let d = crate::backend::json::read_json(&text, path)?;
            Ok(Plot::from_drawing(&d))
        }
    }
}

fn check_options(o: &ReadOptions) -> Result<()> {
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if !positive(o.tolerance) {
        return Err(Error::invalid(
            "tolerance",
            format!("{}: expected a positive number of mm", o.tolerance),
        ));
    }
    if !(positive(o.hpgl_unit_mm) && (1e-6..=10.0).contains(&o.hpgl_unit_mm)) {
        return Err(Error::invalid(
            "HPGL unit",
            format!("{} mm: expected 1e-6 to 10 mm", o.hpgl_unit_mm),
        ));
    }
    if !(positive(o.gcode_feeds.0) && positive(o.gcode_feeds.1) && positive(o.resolution)) {
        return Err(Error::invalid(
            "readback",
            "feeds and resolution must be positive",
        ));
    }
    Ok(())
}

/// Builds the runs of a plot as a pen moves: consecutive moves with the same pen state and layer
/// extend one run until [`Builder::lift`]. Counts points against [`MAX_PLOT_POINTS`].
pub(crate) struct Builder {
    runs: Vec<Run>,
    marks: Vec<PlotMark>,
    at: Point2,
    points: usize,
    open: bool,
}

impl Builder {
    pub(crate) fn new(home: Point2) -> Self {
        Self {
            runs: Vec::new(),
            marks: Vec::new(),
            at: home,
            points: 0,
            open: false,
        }
    }

    /// Where the pen is.
    pub(crate) fn at(&self) -> Point2 {
        self.at
    }

    /// Whether `n` more points fit the limit.
    pub(crate) fn room_for(&self, n: usize) -> bool {
        self.points.saturating_add(n) <= MAX_PLOT_POINTS
    }

    /// The error for a plot over [`MAX_PLOT_POINTS`].
    pub(crate) fn too_many(at: Location) -> Error {
        Error::parse(
            at,
            format!("more than {MAX_PLOT_POINTS} points (arcs flattened); the plot is too large"),
        )
    }

    /// Moves the pen to `p`, up or down, with the pen of `layer`.
    pub(crate) fn move_to(&mut self, layer: usize, down: bool, p: Point2) {
        self.points += 1;
        let extend = self.open
            && self
                .runs
                .last()
                .is_some_and(|r| r.down == down && r.layer == layer);
        if extend {
            if let Some(r) = self.runs.last_mut() {
                r.points.push(p);
            }
        } else if down || p != self.at {
            self.runs.push(Run {
                layer,
                down,
                points: vec![self.at, p],
            });
            self.open = true;
        }
        self.at = p;
    }

    /// Lowers the pen where it is: a dot unless a pen-down move follows.
    pub(crate) fn pen_down_here(&mut self, layer: usize) {
        self.points += 1;
        self.runs.push(Run {
            layer,
            down: true,
            points: vec![self.at],
        });
        self.open = true;
    }

    /// Ends the current run: the next move starts a new one.
    pub(crate) fn lift(&mut self) {
        self.open = false;
    }

    /// Draws `line` (travelling to its start first), then lifts.
    pub(crate) fn polyline(&mut self, layer: usize, line: &Polyline) {
        let Some(&first) = line.points.first() else {
            return;
        };
        self.lift();
        self.move_to(layer, false, first);
        self.lift();
        self.pen_down_here(layer);
        for &p in &line.points[1..] {
            self.move_to(layer, true, p);
        }
        if line.closed && line.points.len() > 2 {
            self.move_to(layer, true, first);
        }
        self.lift();
    }

    /// The runs, in order.
    pub(crate) fn finish(self) -> Vec<Run> {
        self.runs
    }

    /// Notes that the command at byte `offset` begins here (see [`PlotMark`]).
    pub(crate) fn mark(&mut self, offset: usize) {
        self.marks.push(PlotMark {
            offset,
            run: self.runs.len(),
            points: self.runs.last().map_or(0, |r| r.points.len()),
        });
    }

    /// The marks so far, taken out.
    pub(crate) fn take_marks(&mut self) -> Vec<PlotMark> {
        std::mem::take(&mut self.marks)
    }
}

#[cfg(test)]
mod tests;
