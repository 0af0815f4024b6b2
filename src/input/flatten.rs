//! Flattening of quadratic and cubic Bézier curves into polylines within a distance bound.
//!
//! # Tolerance
//! A curve `B(t)` on `[0, 1]` is cut into `n` equal parameter steps and its points at the steps
//! are joined by chords. On one step of length `h = 1/n` the chord is the linear interpolant of
//! `B`, and the interpolation error satisfies `|B(t) − L(t)| ≤ h²/8 · max |B''|` (the Peano
//! kernel of linear interpolation is non-negative, so the bound holds for the Euclidean norm,
//! not only per coordinate). `B''` of a cubic is linear in `t` between `6 (P0 − 2P1 + P2)` and
//! `6 (P1 − 2P2 + P3)`, so its largest norm is at an end; for a quadratic it is the constant
//! `2 (P0 − 2P1 + P2)`. Choosing
//!
//! - cubic: `n = ⌈√(3·D / (4·tol))⌉` with `D = max(|P0 − 2P1 + P2|, |P1 − 2P2 + P3|)`,
//! - quadratic: `n = ⌈√(D / (4·tol))⌉` with `D = |P0 − 2P1 + P2|`,
//!
//! keeps every point of the curve within `tol` of the polyline (and every polyline vertex lies
//! on the curve). The bound is applied after the curve's control points are mapped to page
//! millimetres (an affine map keeps a Bézier curve a Bézier curve), so `tol` is in mm on paper.
//! The step count is capped at [`MAX_STEPS`] per curve, which only binds for curves longer than
//! about a kilometre at the default tolerance.

use crate::geom::Point2;

/// Most chords one curve is cut into.
pub const MAX_STEPS: usize = 1 << 16;

fn steps(second_difference: f64, factor: f64, tolerance: f64) -> usize {
    let n = (factor * second_difference / tolerance).sqrt().ceil();
    if n.is_finite() && n >= 1.0 {
        (n as usize).min(MAX_STEPS)
    } else {
        1
    }
}

/// The number of equal parameter steps that flattens the cubic `p` within `tolerance`.
pub fn cubic_steps(p: [Point2; 4], tolerance: f64) -> usize {
    let d = (p[0] - 2.0 * p[1] + p[2])
        .length()
        .max((p[1] - 2.0 * p[2] + p[3]).length());
    steps(d, 0.75, tolerance)
}

/// The number of equal parameter steps that flattens the quadratic `p` within `tolerance`.
pub fn quad_steps(p: [Point2; 3], tolerance: f64) -> usize {
    steps((p[0] - 2.0 * p[1] + p[2]).length(), 0.25, tolerance)
}

/// The cubic's point at `t`.
pub fn cubic_at(p: [Point2; 4], t: f64) -> Point2 {
    let u = 1.0 - t;
    p[0] * (u * u * u) + p[1] * (3.0 * u * u * t) + p[2] * (3.0 * u * t * t) + p[3] * (t * t * t)
}

/// The quadratic's point at `t`.
pub fn quad_at(p: [Point2; 3], t: f64) -> Point2 {
    let u = 1.0 - t;
    p[0] * (u * u) + p[1] * (2.0 * u * t) + p[2] * (t * t)
}

/// Appends the cubic's points after `p[0]` (which the caller has already pushed) to `out`.
pub fn push_cubic(out: &mut Vec<Point2>, p: [Point2; 4], tolerance: f64) {
    let n = cubic_steps(p, tolerance);
    for i in 1..n {
        out.push(cubic_at(p, i as f64 / n as f64));
    }
    out.push(p[3]);
}

/// Appends the quadratic's points after `p[0]` to `out`.
pub fn push_quad(out: &mut Vec<Point2>, p: [Point2; 3], tolerance: f64) {
    let n = quad_steps(p, tolerance);
    for i in 1..n {
        out.push(quad_at(p, i as f64 / n as f64));
    }
    out.push(p[2]);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn distance_to_polyline(q: Point2, line: &[Point2]) -> f64 {
        line.windows(2)
            .map(|w| {
                let d = w[1] - w[0];
                let t = if d.length_squared() > 0.0 {
                    ((q - w[0]).dot(d) / d.length_squared()).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                q.distance(w[0] + d * t)
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// The largest distance from densely sampled curve points to the flattened polyline.
    fn worst(curve: impl Fn(f64) -> Point2, line: &[Point2]) -> f64 {
        (0..=20_000)
            .map(|i| distance_to_polyline(curve(i as f64 / 20_000.0), line))
            .fold(0.0, f64::max)
    }

    #[test]
    fn cubic_error_within_tolerance_and_not_wasteful() {
        let curves = [
            [(0.0, 0.0), (0.0, 100.0), (100.0, 100.0), (100.0, 0.0)],
            [(0.0, 0.0), (300.0, 10.0), (-200.0, 20.0), (100.0, 30.0)],
            [(5.0, 5.0), (5.1, 5.0), (5.2, 5.1), (5.2, 5.3)],
            // A cusp.
            [(0.0, 0.0), (100.0, 100.0), (0.0, 100.0), (100.0, 0.0)],
        ];
        for tol in [0.1, 0.01, 0.001] {
            for c in curves {
                let p = c.map(|(x, y)| Point2::new(x, y));
                let mut line = vec![p[0]];
                push_cubic(&mut line, p, tol);
                let err = worst(|t| cubic_at(p, t), &line);
                assert!(err <= tol, "error {err} > {tol} for {c:?}");
                // The bound is not loose by more than an order of magnitude on big curves.
                if line.len() > 20 {
                    assert!(err > tol / 16.0, "error {err} ≪ {tol}: too many points");
                }
            }
        }
    }

    #[test]
    fn quadratic_error_within_tolerance() {
        let p = [
            Point2::new(0.0, 0.0),
            Point2::new(50.0, 200.0),
            Point2::new(100.0, 0.0),
        ];
        for tol in [0.05, 0.01] {
            let mut line = vec![p[0]];
            push_quad(&mut line, p, tol);
            let err = worst(|t| quad_at(p, t), &line);
            assert!(err <= tol && err > tol / 8.0, "error {err} for {tol}");
        }
    }

    #[test]
    fn a_straight_cubic_is_one_chord_and_nan_is_not_a_loop() {
        let p = [0.0, 1.0, 2.0, 3.0].map(|x| Point2::new(x, 2.0 * x));
        assert_eq!(cubic_steps(p, 0.01), 1);
        let bad = [Point2::new(f64::NAN, 0.0); 4];
        assert_eq!(cubic_steps(bad, 0.01), 1);
        let huge = [
            Point2::ZERO,
            Point2::new(1e12, 0.0),
            Point2::ZERO,
            Point2::ZERO,
        ];
        assert_eq!(cubic_steps(huge, 0.01), MAX_STEPS);
    }
}
