//! One polynomial piece of a blended curve and its adaptive flattening.

use super::{CurvePoint, Poly3, MAX_POINTS};
use crate::error::{Error, Result};

/// Deepest halving of one section's parameter interval (2^20 pieces).
pub(crate) const MAX_DEPTH: u32 = 20;

/// `C(u) = Σ_k c[k]·u^k` for `u` in `u0..=u1`, with the exact point the section must end on
/// (a control point the curve is known to pass through), if any.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Section<P> {
    pub c: [P; 4],
    pub u0: f64,
    pub u1: f64,
    pub end: Option<P>,
}

impl<P: CurvePoint> Section<P> {
    /// The section blending `window` with `basis` over `u0..=u1`.
    pub fn blend(window: [P; 4], basis: &[Poly3; 4], u0: f64, u1: f64) -> Self {
        let mut c = [P::ZERO; 4];
        for (p, b) in window.iter().zip(basis) {
            for (ck, bk) in c.iter_mut().zip(b.0) {
                *ck = *ck + *p * bk;
            }
        }
        Self {
            c,
            u0,
            u1,
            end: None,
        }
    }

    /// With an exact end point.
    pub fn ending_at(mut self, end: P) -> Self {
        self.end = Some(end);
        self
    }

    /// The point at `u`.
    pub fn eval(&self, u: f64) -> P {
        let c = &self.c;
        ((c[3] * u + c[2]) * u + c[1]) * u + c[0]
    }

    /// `|C''(u)|`.
    fn curvature_norm(&self, u: f64) -> f64 {
        (self.c[2] * 2.0 + self.c[3] * (6.0 * u)).length()
    }

    /// The bound on the distance between the section over `a..b` and its chord.
    ///
    /// For `e(u) = C(u) − chord(u)`, `e(a) = e(b) = 0`, so `|e(u)| ≤ (b−a)²/8 · max|C''|`
    /// (applied to every unit direction). `C''` is linear in `u`, so its norm — a convex
    /// function — is largest at an end of the interval.
    fn chord_bound(&self, a: f64, b: f64) -> f64 {
        let h = b - a;
        h * h / 8.0 * self.curvature_norm(a).max(self.curvature_norm(b))
    }
}

/// Appends the flattening of every section to `out` (which must already hold the first point
/// of the first section): the points for `u` in `(u0, u1]` of each section.
pub(crate) fn flatten_sections<P: CurvePoint>(
    sections: &[Section<P>],
    tolerance: f64,
    out: &mut Vec<P>,
) -> Result<()> {
    super::check_tolerance(tolerance)?;
    // Size the work first so that a hopeless tolerance fails before allocating.
    let mut total = out.len();
    for s in sections {
        let ratio = s.chord_bound(s.u0, s.u1) / tolerance;
        let depth = if ratio <= 1.0 {
            0.0
        } else {
            (ratio.log2() / 2.0).ceil()
        };
        if !depth.is_finite() || depth > f64::from(MAX_DEPTH) {
            return Err(too_fine(tolerance));
        }
        total = total.saturating_add(1usize << (depth as u32));
    }
    if total > MAX_POINTS {
        return Err(too_fine(tolerance));
    }
    out.reserve(total - out.len());
    for s in sections {
        subdivide(s, s.u0, s.u1, tolerance, 0, out);
        if let (Some(end), Some(last)) = (s.end, out.last_mut()) {
            *last = end;
        }
    }
    Ok(())
}

fn too_fine(tolerance: f64) -> Error {
    Error::invalid(
        "tolerance",
        format!(
            "{tolerance} is too fine for the size of this curve (more than {MAX_POINTS} points)"
        ),
    )
}

fn subdivide<P: CurvePoint>(
    s: &Section<P>,
    a: f64,
    b: f64,
    tol: f64,
    depth: u32,
    out: &mut Vec<P>,
) {
    if depth >= MAX_DEPTH || s.chord_bound(a, b) <= tol {
        out.push(s.eval(b));
    } else {
        let m = 0.5 * (a + b);
        subdivide(s, a, m, tol, depth + 1, out);
        subdivide(s, m, b, tol, depth + 1, out);
    }
}

/// Distance from `p` to the segment `a..b`.
#[cfg(test)]
pub(crate) fn point_segment_distance<P: CurvePoint>(p: P, a: P, b: P) -> f64 {
    let d = b - a;
    let len2 = d.dot(d);
    let t = if len2 > 0.0 {
        ((p - a).dot(d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + d * t)).length()
}

/// Distance from `p` to the polyline.
#[cfg(test)]
pub(crate) fn point_polyline_distance<P: CurvePoint>(p: P, line: &[P]) -> f64 {
    match line {
        [] => f64::INFINITY,
        [q] => (p - *q).length(),
        _ => line
            .windows(2)
            .map(|w| point_segment_distance(p, w[0], w[1]))
            .fold(f64::INFINITY, f64::min),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point2;

    #[test]
    fn parabola_flattening_within_tolerance() {
        // C(u) = (u, u²) on 0..4: C'' = (0, 2), bound h²/4.
        let s = Section {
            c: [Point2::ZERO, Point2::X, Point2::Y, Point2::ZERO],
            u0: 0.0,
            u1: 4.0,
            end: None,
        };
        let mut out = vec![s.eval(0.0)];
        flatten_sections(&[s], 0.01, &mut out).unwrap();
        // h²/4 ≤ 0.01 ⇒ h ≤ 0.2 ⇒ 4/0.2 = 20 ⇒ 32 pieces after halving.
        assert_eq!(out.len(), 33);
        for k in 0..=4000 {
            let p = s.eval(k as f64 / 1000.0);
            assert!(point_polyline_distance(p, &out) <= 0.01);
        }
    }

    #[test]
    fn hopeless_tolerance_is_an_error() {
        let s = Section {
            c: [Point2::ZERO, Point2::X, Point2::Y * 1e6, Point2::ZERO],
            u0: 0.0,
            u1: 1.0,
            end: None,
        };
        let mut out = vec![s.eval(0.0)];
        assert!(flatten_sections(&[s], 1e-9, &mut out).is_err());
        assert!(flatten_sections(&[s], f64::NAN, &mut out).is_err());
        assert!(flatten_sections(&[s], 0.0, &mut out).is_err());
    }
}
