//! Curves of the seed (GENERACIÓN DE CURVAS, INTERPOLACIÓN, POLÍGONOS INTERPOLANTES, B-SPLINES),
//! flattened to polylines with a guaranteed tolerance, and the axis tick helper of the plots.
//!
//! - [`dda_arc`]: the seed's digital differential analyser for circular arcs, with step pickers
//!   for the raster preview ([`dda_step_for_pixels`]) and for vector output
//!   ([`dda_step_for_tolerance`]); [`arc`] and [`circle`] flatten exact circles.
//! - [`InterpolatingCurve`]: the seed's Lagrange blending functions (control at u = −1, 0, 1, 2),
//!   open curves and rounded ("interpolating") polygons.
//! - [`BSpline`]: uniform cubic B-splines with the seed's special end sections, closed B-spline
//!   polygons, repeated control points.
//! - [`nice_ticks`], [`nice_step`], [`nice_range`]: 1–2–5 axis ticks with exact decimal values.
//!
//! Everything except the arcs works in 2D and 3D through [`CurvePoint`], implemented for
//! [`Point2`](crate::geom::Point2) and [`Point3`](crate::geom::Point3).
//!
//! # Tolerance
//! A tolerance is a distance in the same units as the points. Flatten in output units: a curve
//! fitted to the page in mm and flattened with `0.01` is within 0.01 mm of the true curve.
//! Every polynomial section is split adaptively until the bound
//! `h²/8 · max|C''|` on the distance between the section and its chord holds (see
//! [`BSpline::flatten`]); arcs use the exact sagitta `r·(1 − cos(θ/2))`.
//!
//! ```
//! use trazo::curve::{bspline, interpolate, repeat_point, DEFAULT_TOLERANCE};
//! use trazo::geom::Point2;
//!
//! let polygon = [(0.0, 0.0), (20.0, 40.0), (40.0, 10.0), (60.0, 50.0), (80.0, 0.0)]
//!     .map(|(x, y)| Point2::new(x, y));
//! // Tripling the middle point forces the B-spline through it.
//! let controls = repeat_point(&polygon, 2, 3);
//! let smooth = bspline(&controls, DEFAULT_TOLERANCE)?;
//! assert_eq!(smooth.first(), polygon.first());
//! assert_eq!(smooth.last(), polygon.last());
//! assert!(smooth.iter().any(|p| (*p - polygon[2]).length() < 1e-9));
//! // The interpolating curve passes through every point.
//! let through = interpolate(&polygon, DEFAULT_TOLERANCE)?;
//! assert!(polygon.iter().all(|p| through.contains(p)));
//! # Ok::<(), trazo::Error>(())
//! ```

mod arc;
mod bspline;
mod interpolate;
mod poly;
mod section;
mod ticks;

pub use arc::{arc, circle, dda_arc, dda_step_for_pixels, dda_step_for_tolerance, dda_steps};
pub use bspline::{bspline, bspline_closed, repeat_point, BSpline};
pub use interpolate::{interpolate, interpolate_closed, InterpolatingCurve};
pub use poly::Poly3;
pub use ticks::{nice_range, nice_step, nice_ticks};

use crate::error::{Error, Result};
use std::fmt::Debug;

/// Default flattening tolerance: 0.01 in the units of the points (10 µm when the points are
/// page millimetres, finer than any pen line). Flatten after fitting to the page so that the
/// tolerance is in output units.
pub const DEFAULT_TOLERANCE: f64 = 0.01;

/// Most points any single flattening call produces; beyond this an error is returned instead of
/// exhausting memory (a tolerance far too fine for the curve's size).
pub const MAX_POINTS: usize = 10_000_000;

pub use crate::geom::CurvePoint;

/// Checks that a tolerance is positive and finite.
pub(crate) fn check_tolerance(tolerance: f64) -> Result<()> {
    if tolerance.is_finite() && tolerance > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(
            "tolerance",
            format!("{tolerance}: expected a positive finite distance"),
        ))
    }
}

/// The control points of a curve and whether it closes round: what [`BSpline`] and
/// [`InterpolatingCurve`] are made of, every point checked finite.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ControlPolygon<P> {
    pub(crate) points: Vec<P>,
    pub(crate) closed: bool,
}

impl<P: CurvePoint> ControlPolygon<P> {
    /// `points`, checked.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the first point that is not finite.
    pub(crate) fn new(points: Vec<P>, closed: bool) -> Result<Self> {
        match points.iter().position(|p| !p.is_finite()) {
            None => Ok(Self { points, closed }),
            Some(i) => Err(Error::invalid(
                "control points",
                format!("point {} is not finite: {:?}", i + 1, points[i]),
            )),
        }
    }
}
