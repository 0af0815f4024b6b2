//! The plotter stage: per layer, remove duplicate and overlapping collinear segments, join
//! pieces into polylines, drop collinear vertices and order the paths to cut pen-up travel.
//!
//! [`optimize`] works on each layer independently (layers in parallel; the result does not
//! depend on the thread count), keeps fills, pens and dashes as they are, and reports the
//! pen-down and pen-up lengths before and after. Pen-up travel is measured from
//! [`OptimizeOptions::home`] to the first path and between consecutive paths (not back home).
//!
//! # Tolerance
//! [`OptimizeOptions::tolerance`] (mm) bounds every change of the ink: merged collinear
//! segments lie within it of the originals, gaps up to it are bridged, ends within it (in one
//! grid cell) are joined, and dropped vertices lie within it of the new line.

pub(crate) mod order;
pub(crate) mod two_opt;

use crate::drawing::{join, merge, Drawing, Layer, Polyline};
use crate::error::{Error, Result};
use crate::geom::Point2;
use rayon::prelude::*;

/// Options of [`optimize`].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct OptimizeOptions {
    /// Geometric tolerance in mm. Default 0.01.
    pub tolerance: f64,
    /// Remove duplicate and overlapping collinear segments. Default true.
    pub merge: bool,
    /// Join pieces whose ends meet into polylines. Default true.
    pub join: bool,
    /// Drop collinear intermediate vertices. Default true.
    pub simplify: bool,
    /// Order paths by greedy nearest neighbour (with reversal). Default true.
    pub sort: bool,
    /// Improve the order with 2-opt over neighbour lists (`two_opt`). Default false.
    pub two_opt: bool,
    /// Where the pen starts, page mm. Default the origin.
    pub home: Point2,
}

impl Default for OptimizeOptions {
    fn default() -> Self {
        Self {
            tolerance: 0.01,
            merge: true,
            join: true,
            simplify: true,
            sort: true,
            two_opt: false,
            home: Point2::ZERO,
        }
    }
}

impl OptimizeOptions {
    /// With another tolerance (mm).
    #[must_use]
    pub fn with_tolerance(mut self, tolerance: f64) -> Self {
        self.tolerance = tolerance;
        self
    }
    /// Merging collinear segments on or off.
    #[must_use]
    pub fn with_merge(mut self, on: bool) -> Self {
        self.merge = on;
        self
    }
    /// Joining on or off.
    #[must_use]
    pub fn with_join(mut self, on: bool) -> Self {
        self.join = on;
        self
    }
    /// Vertex simplification on or off.
    #[must_use]
    pub fn with_simplify(mut self, on: bool) -> Self {
        self.simplify = on;
        self
    }
    /// Ordering on or off.
    #[must_use]
    pub fn with_sort(mut self, on: bool) -> Self {
        self.sort = on;
        self
    }
    /// 2-opt on or off.
    #[must_use]
    pub fn with_two_opt(mut self, on: bool) -> Self {
        self.two_opt = on;
        self
    }
    /// With the pen's home position.
    #[must_use]
    pub fn with_home(mut self, home: Point2) -> Self {
        self.home = home;
        self
    }
}

/// Path figures of one layer or a whole drawing.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PathStats {
    /// Number of polylines.
    pub paths: usize,
    /// Number of segments.
    pub segments: usize,
    /// Drawn length, mm.
    pub pen_down: f64,
    /// Travel with the pen up, mm.
    pub pen_up: f64,
}

impl PathStats {
    /// The figures of `paths` drawn in order from `home`.
    pub fn of(paths: &[Polyline], home: Point2) -> Self {
        let mut s = PathStats::default();
        let mut at = home;
        for p in paths.iter().filter(|p| !p.points.is_empty()) {
            s.paths += 1;
            s.segments += p.segments().count();
            s.pen_down += p.length();
            s.pen_up += at.distance(p.points[0]);
            at = if p.closed {
                p.points[0]
            } else {
                p.points[p.points.len() - 1]
            };
        }
        s
    }

    fn add(&mut self, o: &PathStats) {
        self.paths += o.paths;
        self.segments += o.segments;
        self.pen_down += o.pen_down;
        self.pen_up += o.pen_up;
    }
}

/// What [`optimize`] did to one layer.
#[derive(Debug, Clone, PartialEq)]
pub struct LayerReport {
    /// Layer name.
    pub name: String,
    /// Before.
    pub before: PathStats,
    /// After.
    pub after: PathStats,
}

/// What [`optimize`] did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct OptimizeReport {
    /// Per layer, in drawing order.
    pub layers: Vec<LayerReport>,
    /// Sum over layers, before.
    pub before: PathStats,
    /// Sum over layers, after.
    pub after: PathStats,
}

/// Optimises `drawing` for a pen plotter (see the module docs).
///
/// ```
/// use trazo::prelude::*;
///
/// // Ten 10 mm pieces of one line, shuffled and half of them reversed: one stroke on the plotter.
/// let mut drawing = Drawing::new(297.0, 210.0);
/// let ink = drawing.layer_mut("ink", Pen::default());
/// let at = |i: i32| Point2::new(100.0 + 10.0 * f64::from(i), 100.0);
/// for (k, i) in [3, 7, 1, 9, 0, 5, 2, 8, 4, 6].into_iter().enumerate() {
///     let (a, b) = (at(i), at(i + 1));
///     let piece = if k % 2 == 0 { vec![a, b] } else { vec![b, a] };
///     ink.polylines.push(Polyline::open(piece));
/// }
/// let (plot, report) = optimize(&drawing, &OptimizeOptions::default())?;
/// assert_eq!((report.before.paths, report.after.paths), (10, 1));
/// assert!((plot.total_length() - 100.0).abs() < 1e-9);
/// let mut hpgl = Vec::new();
/// let warnings = write_hpgl(&plot, &HpglOptions::default(), &mut hpgl)?;
/// assert!(warnings.is_empty(), "{warnings:?}");
/// assert_eq!(String::from_utf8(hpgl).unwrap().matches("PD").count(), 1, "one pen-down stroke");
/// # Ok::<(), trazo::Error>(())
/// ```
///
/// # Errors
/// [`Error::Invalid`] for a non-finite or non-positive tolerance or a drawing with non-finite
/// coordinates.
pub fn optimize(drawing: &Drawing, options: &OptimizeOptions) -> Result<(Drawing, OptimizeReport)> {
    if !(options.tolerance.is_finite() && options.tolerance > 0.0 && options.home.is_finite()) {
        return Err(Error::invalid(
            "tolerance",
            format!("{}: expected a positive number of mm", options.tolerance),
        ));
    }
    drawing.validate()?;
    let results: Vec<(Layer, LayerReport)> = drawing
        .layers
        .par_iter()
        .map(|l| optimize_layer(l, options))
        .collect();
    let mut out = Drawing {
        page: drawing.page,
        layers: Vec::with_capacity(results.len()),
    };
    let mut report = OptimizeReport::default();
    for (layer, r) in results {
        report.before.add(&r.before);
        report.after.add(&r.after);
        report.layers.push(r);
        out.layers.push(layer);
    }
    Ok((out, report))
}

fn optimize_layer(layer: &Layer, o: &OptimizeOptions) -> (Layer, LayerReport) {
    let before = PathStats::of(&layer.polylines, o.home);
    let mut paths: Vec<Polyline> = if o.merge || o.join {
        let segs: Vec<merge::Segment> = layer.polylines.iter().flat_map(|p| p.segments()).collect();
        // A single point is not a segment: keep such polylines as they are.
        let singles = layer
            .polylines
            .iter()
            .filter(|p| p.points.len() == 1)
            .cloned();
        let segs = if o.merge {
            merge::merge_collinear(&segs, o.tolerance)
        } else {
            segs
        };
        let mut joined = if o.join {
            join::join(&segs, o.tolerance)
        } else {
            segs.into_iter()
                .map(|(a, b)| Polyline::open(vec![a, b]))
                .collect()
        };
        joined.extend(singles);
        joined
    } else {
        layer
            .polylines
            .iter()
            .filter(|p| !p.points.is_empty())
            .cloned()
            .collect()
    };
    if o.simplify {
        for p in &mut paths {
            join::simplify(p, o.tolerance);
        }
    }
    if o.sort {
        paths = order::order(paths, o.home, o.two_opt);
    }
    let after = PathStats::of(&paths, o.home);
    let mut out = layer.clone();
    out.polylines = paths;
    (
        out,
        LayerReport {
            name: layer.name.clone(),
            before,
            after,
        },
    )
}

#[cfg(test)]
mod tests;
