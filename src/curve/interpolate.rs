//! The seed's interpolating curves (INTERPOLACIÓN, POLÍGONOS INTERPOLANTES).
//!
//! Four consecutive control points `P1..P4` get the Lagrange blending functions
//! `B1..B4` that give point `i` full control at `u = i − 2` (so at `u = −1, 0, 1, 2`):
//!
//! ```text
//! B1(u) = u(u−1)(u−2) / ((−1)(−2)(−3))      B3(u) = (u+1)u(u−2) / ((2)(1)(−1))
//! B2(u) = (u+1)(u−1)(u−2) / ((1)(−1)(−2))   B4(u) = (u+1)u(u−1) / ((3)(2)(1))
//! ```
//!
//! An open curve steps a window of four along the list and draws the middle section
//! (`u` in 0..1, from the window's second point to its third). The first window also draws
//! `u` in −1..0 (first to second point) and the last window `u` in 1..2 (to the last point).
//! A closed polygon needs no end cases: every side `Pi → Pi+1` is the middle section of the
//! window `(Pi−1, Pi, Pi+1, Pi+2)`, indices wrapping round.
//!
//! Fewer than four points (open curve): three give the parabola through them (Lagrange at
//! `u = −1, 0, 1`), two a straight line, one a single point, none an empty polyline.

use super::section::{flatten_sections, Section};
use super::{ControlPolygon, CurvePoint, Poly3};
use crate::error::Result;

/// The seed's four blending functions `B1..B4` (Lagrange, nodes `u = −1, 0, 1, 2`).
pub fn blending_functions() -> [Poly3; 4] {
    let nodes = [-1.0, 0.0, 1.0, 2.0];
    [0, 1, 2, 3].map(|i| Poly3::lagrange(&nodes, i))
}

/// A curve through every control point, built from the seed's blending functions.
#[derive(Debug, Clone, PartialEq)]
pub struct InterpolatingCurve<P> {
    control: ControlPolygon<P>,
}

impl<P: CurvePoint> InterpolatingCurve<P> {
    /// The open curve from the first control point to the last.
    ///
    /// # Errors
    /// [`Error::Invalid`](crate::Error::Invalid) if a point is not finite.
    pub fn open(points: Vec<P>) -> Result<Self> {
        Ok(Self {
            control: ControlPolygon::new(points, false)?,
        })
    }

    /// The rounded polygon through every point (closed; sides wrap round).
    ///
    /// # Errors
    /// [`Error::Invalid`](crate::Error::Invalid) if a point is not finite.
    pub fn closed(points: Vec<P>) -> Result<Self> {
        Ok(Self {
            control: ControlPolygon::new(points, true)?,
        })
    }

    /// The control points.
    pub fn points(&self) -> &[P] {
        &self.control.points
    }

    /// The polynomial sections, in order.
    pub(crate) fn sections(&self) -> Vec<Section<P>> {
        let p = &self.control.points;
        let n = p.len();
        let basis = blending_functions();
        if self.control.closed {
            return (0..n)
                .map(|i| {
                    let w = [p[(i + n - 1) % n], p[i], p[(i + 1) % n], p[(i + 2) % n]];
                    Section::blend(w, &basis, 0.0, 1.0).ending_at(p[(i + 1) % n])
                })
                .collect();
        }
        match n {
            0 | 1 => Vec::new(),
            2 => {
                let line = [Poly3([1.0, -1.0, 0.0, 0.0]), Poly3([0.0, 1.0, 0.0, 0.0])];
                let w = [p[0], p[1], P::ZERO, P::ZERO];
                let zero = Poly3([0.0; 4]);
                let basis = [line[0], line[1], zero, zero];
                vec![Section::blend(w, &basis, 0.0, 1.0).ending_at(p[1])]
            }
            3 => {
                let nodes = [-1.0, 0.0, 1.0];
                let zero = Poly3([0.0; 4]);
                let basis = [
                    Poly3::lagrange(&nodes, 0),
                    Poly3::lagrange(&nodes, 1),
                    Poly3::lagrange(&nodes, 2),
                    zero,
                ];
                let w = [p[0], p[1], p[2], P::ZERO];
                vec![
                    Section::blend(w, &basis, -1.0, 0.0).ending_at(p[1]),
                    Section::blend(w, &basis, 0.0, 1.0).ending_at(p[2]),
                ]
            }
            _ => {
                let mut out = Vec::with_capacity(n - 1);
                for k in 0..=n - 4 {
                    let w = [p[k], p[k + 1], p[k + 2], p[k + 3]];
                    if k == 0 {
                        out.push(Section::blend(w, &basis, -1.0, 0.0).ending_at(p[1]));
                    }
                    out.push(Section::blend(w, &basis, 0.0, 1.0).ending_at(p[k + 2]));
                    if k == n - 4 {
                        out.push(Section::blend(w, &basis, 1.0, 2.0).ending_at(p[n - 1]));
                    }
                }
                out
            }
        }
    }

    /// The curve as a polyline within `tolerance` of the true curve. It starts on the first
    /// control point and passes exactly through every control point; a closed curve ends on
    /// its first point again (the point is repeated, so draw it as an open polyline).
    ///
    /// # Tolerance
    /// Each cubic section is halved until `h²/8 · max|C''| ≤ tolerance` on every piece, which
    /// bounds the distance between the piece and its chord (see [`BSpline::flatten`](super::BSpline::flatten)).
    ///
    /// # Errors
    /// [`Error::Invalid`](crate::Error::Invalid) for a tolerance that is not positive and finite,
    /// or so fine that more than [`MAX_POINTS`](super::MAX_POINTS) points would be needed.
    pub fn flatten(&self, tolerance: f64) -> Result<Vec<P>> {
        super::check_tolerance(tolerance)?;
        let Some(&first) = self.control.points.first() else {
            return Ok(Vec::new());
        };
        let mut out = vec![first];
        flatten_sections(&self.sections(), tolerance, &mut out)?;
        Ok(out)
    }
}

/// The open interpolating curve through `points`, flattened within `tolerance`
/// ([`InterpolatingCurve::open`] then [`InterpolatingCurve::flatten`]).
///
/// # Errors
/// As [`InterpolatingCurve::flatten`], and for non-finite points.
pub fn interpolate<P: CurvePoint>(points: &[P], tolerance: f64) -> Result<Vec<P>> {
    InterpolatingCurve::open(points.to_vec())?.flatten(tolerance)
}

/// The rounded polygon through `points`, flattened within `tolerance`; the first point is
/// repeated at the end.
///
/// # Errors
/// As [`InterpolatingCurve::flatten`], and for non-finite points.
pub fn interpolate_closed<P: CurvePoint>(points: &[P], tolerance: f64) -> Result<Vec<P>> {
    InterpolatingCurve::closed(points.to_vec())?.flatten(tolerance)
}

#[cfg(test)]
mod tests {
    use super::super::section::point_polyline_distance;
    use super::*;
    use crate::geom::{Point2, Point3};

    #[test]
    #[allow(clippy::neg_multiply, clippy::identity_op)] // the seed's products, as printed
    fn blending_functions_match_seed_and_control_values() {
        let b = blending_functions();
        let seed = [
            |u: f64| u * (u - 1.0) * (u - 2.0) / ((-1.0) * (-2.0) * (-3.0)),
            |u: f64| (u + 1.0) * (u - 1.0) * (u - 2.0) / (1.0 * (-1.0) * (-2.0)),
            |u: f64| (u + 1.0) * u * (u - 2.0) / (2.0 * 1.0 * (-1.0)),
            |u: f64| (u + 1.0) * u * (u - 1.0) / (3.0 * 2.0 * 1.0),
        ];
        for (bi, si) in b.iter().zip(seed) {
            for k in -20..=40 {
                let u = f64::from(k) / 20.0 - 0.5;
                assert!((bi.eval(u) - si(u)).abs() < 1e-12);
            }
        }
        for (i, bi) in b.iter().enumerate() {
            for (j, u) in [-1.0, 0.0, 1.0, 2.0].into_iter().enumerate() {
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((bi.eval(u) - want).abs() < 1e-15, "B{} at {u}", i + 1);
            }
        }
        // Lagrange bases reproduce constants, so the four sum to 1 for every u (the seed's
        // B-SPLINES section says otherwise; its objection holds for slopes, not for the sum).
        for k in -10..=30 {
            let u = f64::from(k) / 10.0;
            let sum: f64 = b.iter().map(|bi| bi.eval(u)).sum();
            assert!((sum - 1.0).abs() < 1e-12, "sum {sum} at {u}");
        }
    }

    fn zigzag() -> Vec<Point2> {
        [
            (0.0, 0.0),
            (1.0, 2.0),
            (3.0, 2.5),
            (4.0, 0.0),
            (6.0, 1.0),
            (7.0, 3.0),
        ]
        .map(|(x, y)| Point2::new(x, y))
        .to_vec()
    }

    #[test]
    fn open_curve_passes_through_every_control_point() {
        for n in 1..=6 {
            let pts = &zigzag()[..n];
            let line = interpolate(pts, 0.001).unwrap();
            assert_eq!(line.first(), pts.first());
            assert_eq!(line.last(), pts.last());
            for p in pts {
                assert!(line.contains(p), "{n} points: {p} missing");
            }
            // Sections agree with each other: control points are at the section ends.
            let curve = InterpolatingCurve::open(pts.to_vec()).unwrap();
            for s in curve.sections() {
                assert!((s.eval(s.u1) - s.end.unwrap()).length() < 1e-12);
            }
        }
        assert!(interpolate::<Point2>(&[], 0.01).unwrap().is_empty());
    }

    #[test]
    fn middle_section_runs_from_second_to_third_point() {
        let pts = zigzag();
        let sections = InterpolatingCurve::open(pts.clone()).unwrap().sections();
        assert_eq!(sections.len(), pts.len() - 1);
        for (k, s) in sections.iter().enumerate() {
            assert!((s.eval(s.u0) - pts[k]).length() < 1e-12);
            assert!((s.eval(s.u1) - pts[k + 1]).length() < 1e-12);
        }
    }

    #[test]
    fn closed_polygon_is_closed_and_interpolates() {
        let pts: Vec<Point3> = [
            (0.0, 0.0, 0.0),
            (4.0, 0.0, 1.0),
            (4.0, 3.0, 0.0),
            (0.0, 3.0, 1.0),
        ]
        .map(|(x, y, z)| Point3::new(x, y, z))
        .to_vec();
        let line = interpolate_closed(&pts, 0.01).unwrap();
        assert_eq!(line.first(), line.last());
        for p in &pts {
            assert!(line.contains(p));
        }
        // Rounded: the side's midpoint bulges out of the square's side.
        let curve = InterpolatingCurve::closed(pts.clone()).unwrap();
        let mid = curve.sections()[0].eval(0.5);
        assert!(mid.y < -0.1, "{mid}");
        for k in 0..=400 {
            let s = &curve.sections()[k % 4];
            let q = s.eval(f64::from((k / 4) as u32) / 100.0);
            assert!(point_polyline_distance(q, &line) <= 0.01);
        }
    }

    #[test]
    fn non_finite_points_are_rejected() {
        assert!(interpolate(&[Point2::ZERO, Point2::new(f64::NAN, 0.0)], 0.1).is_err());
        assert!(interpolate(&[Point2::ZERO, Point2::X], -1.0).is_err());
    }
}
