//! Circular arcs: the seed's DDA generator and exact flattened arcs (GENERACIÓN DE CURVAS).
//!
//! The seed differentiates `x = R·cos α + x0`, `y = R·sin α + y0` and steps
//!
//! ```text
//! x' = x − (y − y0)·dA
//! y' = y + (x' − x0)·dA        (the new x' — this keeps the circle closed)
//! ```
//!
//! That map has determinant 1: it does not spiral. Its points stay on the ellipse
//! `X² − dA·X·Y + Y² = const` (X, Y relative to the centre), within about `R·dA/2` of the
//! circle, and each step turns by `2·asin(dA/2)`, a little more than `dA`. [`dda_arc`] therefore
//! takes `n = ⌈|angle| / |dA|⌉` steps with `dA = 2·sin(angle / 2n)`, so that after `n` steps it
//! has turned through exactly `angle`: a full turn ends on its start point (to rounding).

use super::{check_tolerance, MAX_POINTS};
use crate::error::{Error, Result};
use crate::geom::Point2;
use std::f64::consts::{FRAC_PI_2, TAU};

/// The seed's recurrence, literally: `steps` steps of size `d_a` from `start` around `center`.
/// Returns `steps + 1` points, `start` first.
///
/// # Errors
/// [`Error::Invalid`] for non-finite input or more than [`MAX_POINTS`] points.
pub fn dda_steps(center: Point2, start: Point2, d_a: f64, steps: usize) -> Result<Vec<Point2>> {
    if !(center.is_finite() && start.is_finite() && d_a.is_finite()) {
        return Err(Error::invalid(
            "arc",
            "centre, start point and dA must be finite",
        ));
    }
    if steps >= MAX_POINTS {
        return Err(Error::invalid(
            "arc",
            format!("{steps} steps: at most {MAX_POINTS}"),
        ));
    }
    let mut out = Vec::with_capacity(steps + 1);
    let (mut x, mut y) = (start.x, start.y);
    out.push(start);
    for _ in 0..steps {
        x -= (y - center.y) * d_a;
        y += (x - center.x) * d_a;
        out.push(Point2::new(x, y));
    }
    Ok(out)
}

/// The seed's DDA arc from `start_point` around `center` through `angle` radians
/// (counter-clockwise when positive), with steps of at most `|d_angle|`.
///
/// The step is rounded down so that a whole number of steps covers `angle` exactly (module
/// docs); the first point is `start_point`. A zero angle gives the start point alone.
///
/// # Errors
/// [`Error::Invalid`] for non-finite input, `d_angle` not in `0 < |d_angle| ≤ 1`, or more than
/// [`MAX_POINTS`] points.
pub fn dda_arc(
    center: Point2,
    start_point: Point2,
    angle: f64,
    d_angle: f64,
) -> Result<Vec<Point2>> {
    if !angle.is_finite() || !d_angle.is_finite() || d_angle == 0.0 || d_angle.abs() > 1.0 {
        return Err(Error::invalid(
            "arc",
            format!("angle {angle}, dA {d_angle}: expected a finite angle and 0 < |dA| ≤ 1"),
        ));
    }
    let steps = (angle.abs() / d_angle.abs()).ceil();
    if steps >= MAX_POINTS as f64 {
        return Err(Error::invalid(
            "arc",
            format!("{steps} steps: at most {MAX_POINTS}"),
        ));
    }
    let n = steps as usize;
    if n == 0 {
        return dda_steps(center, start_point, 0.0, 0);
    }
    let d_a = 2.0 * (angle / (2.0 * steps)).sin();
    dda_steps(center, start_point, d_a, n)
}

/// Largest `|√((1 + d/2)/(1 − d/2))|` factor: the DDA ellipse's greatest radius over `R`.
fn ellipse_stretch(d: f64) -> f64 {
    ((1.0 + d / 2.0) / (1.0 - d / 2.0)).sqrt()
}

/// A DDA step for the raster preview: successive points of a circle of `radius` (pixels) are
/// at most one pixel apart, so the drawn arc has no gaps. Returns a value in `(0, 0.5]`.
///
/// Each step moves a point by `dA·|(−Y, X')| ≤ dA·ρ·(1 + dA)` with `ρ ≤ R·(1 + dA)` on the DDA
/// ellipse; `dA = 1/(R + 2)` keeps that under one pixel.
pub fn dda_step_for_pixels(radius: f64) -> f64 {
    let r = if radius.is_finite() {
        radius.abs()
    } else {
        0.0
    };
    1.0 / (r + 2.0)
}

/// A DDA step for vector output: every point of the DDA polyline is within `tolerance` of the
/// true circle of `radius`, and every circle point within `tolerance` of the polyline.
///
/// # Tolerance
/// Points lie between radii `R/s` and `R·s` with `s = √((1 + dA/2)/(1 − dA/2))`; a chord of
/// length `L` between them dips at most `ρ − √(ρ² − L²/4)` below its ends (`ρ = R/s`), with
/// `L ≤ dA·R·s·(1 + dA)`. The step starts at `tolerance / R` and is halved until the sum of
/// the radial and chord bounds is within `tolerance`.
///
/// # Errors
/// [`Error::Invalid`] for a non-positive or non-finite tolerance or a negative or non-finite
/// radius.
pub fn dda_step_for_tolerance(radius: f64, tolerance: f64) -> Result<f64> {
    check_tolerance(tolerance)?;
    if !radius.is_finite() || radius < 0.0 {
        return Err(Error::invalid(
            "radius",
            format!("{radius}: expected ≥ 0 and finite"),
        ));
    }
    let mut d = if radius > 0.0 {
        (tolerance / radius).min(0.5)
    } else {
        0.5
    };
    for _ in 0..200 {
        let s = ellipse_stretch(d);
        let radial = radius * (s - 1.0);
        let inner = radius / s;
        let chord = d * radius * s * (1.0 + d);
        let dip = inner - (inner * inner - chord * chord / 4.0).max(0.0).sqrt();
        let inside = radius - inner + dip;
        if radial.max(inside) <= tolerance {
            return Ok(d);
        }
        d *= 0.5;
    }
    Ok(d)
}

/// An exact circular arc, flattened: centre, radius, start angle and signed sweep (radians,
/// counter-clockwise when positive). The points lie on the circle; the first is at `start`,
/// the last at `start + sweep`.
///
/// # Tolerance
/// A chord spanning an angle `θ` is at most `r·(1 − cos(θ/2))` from the circle; the sweep is
/// cut into equal steps with `θ ≤ 2·acos(1 − tolerance/r)` (and never more than a quarter turn).
///
/// # Errors
/// [`Error::Invalid`] for non-finite input, a negative radius, a bad tolerance or more than
/// [`MAX_POINTS`] points.
pub fn arc(
    center: Point2,
    radius: f64,
    start: f64,
    sweep: f64,
    tolerance: f64,
) -> Result<Vec<Point2>> {
    check_tolerance(tolerance)?;
    if !(center.is_finite() && radius.is_finite() && start.is_finite() && sweep.is_finite()) {
        return Err(Error::invalid(
            "arc",
            "centre, radius and angles must be finite",
        ));
    }
    if radius < 0.0 {
        return Err(Error::invalid("radius", format!("{radius}: expected ≥ 0")));
    }
    let theta_max = if tolerance >= radius {
        FRAC_PI_2
    } else {
        (2.0 * (1.0 - tolerance / radius).acos()).min(FRAC_PI_2)
    };
    let steps = (sweep.abs() / theta_max).ceil().max(1.0);
    if steps >= MAX_POINTS as f64 {
        return Err(Error::invalid(
            "tolerance",
            format!("{tolerance}: more than {MAX_POINTS} points"),
        ));
    }
    let n = steps as usize;
    Ok((0..=n)
        .map(|k| {
            let a = start + sweep * (k as f64 / steps);
            let (sin, cos) = a.sin_cos();
            center + Point2::new(cos, sin) * radius
        })
        .collect())
}

/// A full circle, flattened (see [`arc`]); the first point, at angle 0, is repeated exactly at
/// the end.
///
/// # Errors
/// As [`arc`].
pub fn circle(center: Point2, radius: f64, tolerance: f64) -> Result<Vec<Point2>> {
    let mut points = arc(center, radius, 0.0, TAU, tolerance)?;
    if let Some(&first) = points.first() {
        if let Some(last) = points.last_mut() {
            *last = first;
        }
    }
    Ok(points)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn max_step(points: &[Point2]) -> f64 {
        points
            .windows(2)
            .map(|w| (w[1] - w[0]).length())
            .fold(0.0, f64::max)
    }

    #[test]
    fn seed_recurrence_uses_the_new_x() {
        let p = dda_steps(Point2::ZERO, Point2::new(10.0, 0.0), 0.1, 1).unwrap();
        // x' = 10 − 0·0.1 = 10; y' = 0 + (10 − 0)·0.1 = 1.
        assert_eq!(p[1], Point2::new(10.0, 1.0));
        let q = dda_steps(Point2::ZERO, p[1], 0.1, 1).unwrap();
        // x'' = 10 − 1·0.1 = 9.9; y'' = 1 + 9.9·0.1 = 1.99.
        assert!((q[1] - Point2::new(9.9, 1.99)).length() < 1e-12);
    }

    #[test]
    fn dda_circle_closes_and_has_no_gaps() {
        for radius in [3.0, 50.0, 240.0] {
            let center = Point2::new(160.0, 100.0);
            let start = center + Point2::new(radius * 0.6, radius * 0.8);
            let d = dda_step_for_pixels(radius);
            let pts = dda_arc(center, start, TAU, d).unwrap();
            let end = *pts.last().unwrap();
            assert!(
                (end - start).length() < 1e-9 * radius,
                "r {radius}: {}",
                (end - start).length()
            );
            assert!(max_step(&pts) <= 1.0, "r {radius}: step {}", max_step(&pts));
            // Stays near the circle: within R·dA of it.
            for p in &pts {
                assert!(((*p - center).length() - radius).abs() <= radius * d);
            }
        }
    }

    #[test]
    fn literal_da_overshoots_and_the_correction_closes() {
        // dA = 2π/63 for 63 steps turns by 63·2·asin(π/63) > 2π: the end misses the start.
        let naive = dda_steps(Point2::ZERO, Point2::X, TAU / 63.0, 63).unwrap();
        let miss = (naive[63] - Point2::X).length();
        assert!(miss > 2e-3 && miss < 4e-3, "{miss}");
        let exact = dda_steps(Point2::ZERO, Point2::X, 2.0 * (TAU / 126.0).sin(), 63).unwrap();
        assert!((exact[63] - Point2::X).length() < 1e-12);
    }

    #[test]
    fn dda_within_tolerance_of_circle() {
        let (center, radius, tol) = (Point2::new(1.0, -2.0), 80.0, 0.01);
        let d = dda_step_for_tolerance(radius, tol).unwrap();
        let start = center
            + Point2::new(radius, 0.0) * std::f64::consts::FRAC_1_SQRT_2
            + Point2::new(0.0, radius) * std::f64::consts::FRAC_1_SQRT_2;
        let pts = dda_arc(center, start, TAU, d).unwrap();
        for w in pts.windows(2) {
            for k in 0..=10 {
                let q = w[0] + (w[1] - w[0]) * (f64::from(k) / 10.0);
                assert!(((q - center).length() - radius).abs() <= tol, "{q}");
            }
        }
    }

    #[test]
    fn exact_arc_chords_within_tolerance() {
        let pts = arc(Point2::new(5.0, 5.0), 10.0, 0.25, 2.0, 0.001).unwrap();
        let n = pts.len() - 1;
        let theta = 2.0 / n as f64;
        assert!(10.0 * (1.0 - (theta / 2.0).cos()) <= 0.001);
        // One step fewer would break the tolerance: the step count is minimal.
        let coarser = 2.0 / (n - 1) as f64;
        assert!(10.0 * (1.0 - (coarser / 2.0).cos()) > 0.001);
        assert!(
            (pts[0] - Point2::new(5.0 + 10.0 * 0.25f64.cos(), 5.0 + 10.0 * 0.25f64.sin())).length()
                < 1e-12
        );
        let c = circle(Point2::ZERO, 1.0, 0.5).unwrap();
        assert_eq!(c.len(), 5);
        assert_eq!(c.first(), c.last());
    }

    #[test]
    fn bad_arguments_are_errors() {
        assert!(dda_arc(Point2::ZERO, Point2::X, TAU, 0.0).is_err());
        assert!(dda_arc(Point2::ZERO, Point2::X, f64::NAN, 0.1).is_err());
        assert!(dda_arc(Point2::ZERO, Point2::X, 1e9, 1e-6).is_err());
        assert!(arc(Point2::ZERO, -1.0, 0.0, 1.0, 0.1).is_err());
        assert!(arc(Point2::ZERO, 1e9, 0.0, TAU, 1e-9).is_err());
        assert!(dda_step_for_tolerance(1.0, 0.0).is_err());
        assert_eq!(
            dda_arc(Point2::ZERO, Point2::X, 0.0, 0.1).unwrap(),
            vec![Point2::X]
        );
    }
}
