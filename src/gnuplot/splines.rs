//! gnuplot's `smooth bezier`, `sbezier` and `acsplines`: the Bézier curve with the data as its
//! control points, and the weighted approximation (smoothing) spline, each at `samples`
//! points.
//!
//! The approximation spline is the natural cubic spline `g` minimising
//! `Σ wᵢ (yᵢ − g(xᵢ))² + ∫ g''(x)² dx` (Reinsch's smoothing spline with the smoothing
//! parameter 1, the weights from the third `using` column, 1 without it), found as in Green and
//! Silverman's *Nonparametric Regression and Generalized Linear Models* (§2.3): the second
//! derivatives γ at the inner knots solve `(R + Qᵀ W⁻¹ Q) γ = Qᵀ y`, a symmetric positive
//! definite five-band system, and the values are `g = y − W⁻¹ Q γ`.

use crate::geom::Point2;

/// The Bézier curve whose control points are `p` (in order), at `samples` evenly spaced
/// parameters from 0 to 1 (ends included). The Bernstein weights are computed in logarithms,
/// so that thousands of points neither overflow nor underflow.
pub(super) fn bezier(p: &[Point2], samples: usize) -> Vec<Point2> {
    let n = p.len().saturating_sub(1);
    if p.is_empty() || samples < 2 {
        return p.to_vec();
    }
    // ln C(n, i) by the running sum of ln((n − i + 1) / i).
    let mut ln_binomial = vec![0.0; n + 1];
    for i in 1..=n {
        ln_binomial[i] = ln_binomial[i - 1] + ((n - i + 1) as f64 / i as f64).ln();
    }
    (0..samples)
        .map(|k| {
            let t = k as f64 / (samples - 1) as f64;
            if k == 0 {
                return p[0];
            }
            if k == samples - 1 {
                return p[n];
            }
            let (ln_t, ln_u) = (t.ln(), (1.0 - t).ln());
            p.iter().enumerate().fold(Point2::ZERO, |acc, (i, q)| {
                let w = (ln_binomial[i] + i as f64 * ln_t + (n - i) as f64 * ln_u).exp();
                acc + *q * w
            })
        })
        .collect()
}

/// The cubic spline through `(x[i], y[i])` with second derivatives `m` at the knots (x
/// increasing), at `n` evenly spaced x from the first knot to the last.
pub(super) fn spline_at(x: &[f64], y: &[f64], m: &[f64], n: usize) -> Vec<Point2> {
    let k = x.len();
    let (x0, x1) = (x[0], x[k - 1]);
    let mut seg = 0;
    (0..n)
        .map(|j| {
            let at = x0 + (x1 - x0) * j as f64 / (n - 1).max(1) as f64;
            while seg + 2 < k && at > x[seg + 1] {
                seg += 1;
            }
            let h = x[seg + 1] - x[seg];
            let (t, u) = (x[seg + 1] - at, at - x[seg]);
            let v = m[seg] * t.powi(3) / (6.0 * h)
                + m[seg + 1] * u.powi(3) / (6.0 * h)
                + (y[seg] / h - m[seg] * h / 6.0) * t
                + (y[seg + 1] / h - m[seg + 1] * h / 6.0) * u;
            Point2::new(at, v)
        })
        .collect()
}

/// gnuplot's `smooth acsplines` of points sorted by x with distinct x, each with its weight
/// (> 0), at `samples` points.
///
/// # Errors
/// gnuplot's messages: fewer than 4 points, a weight not above 0.
pub(super) fn approximation_spline(
    points: &[(Point2, f64)],
    samples: usize,
) -> std::result::Result<Vec<Point2>, String> {
    let k = points.len();
    if k < 4 {
        return Err("Can't calculate approximation splines, need at least 4 points".into());
    }
    if points.iter().any(|(_, w)| w.is_nan() || *w <= 0.0) {
        return Err("Can't calculate approximation splines, all weights have to be > 0".into());
    }
    let x: Vec<f64> = points.iter().map(|(p, _)| p.x).collect();
    let y: Vec<f64> = points.iter().map(|(p, _)| p.y).collect();
    let w: Vec<f64> = points.iter().map(|(_, w)| *w).collect();
    let h: Vec<f64> = x.windows(2).map(|s| s[1] - s[0]).collect();
    // Q (k × (k − 2)): column j (inner knot j + 1) has 1/h[j], −1/h[j] − 1/h[j+1], 1/h[j+1]
    // in rows j, j + 1, j + 2.
    let q = |row: usize, col: usize| -> f64 {
        match row.wrapping_sub(col) {
            0 => 1.0 / h[col],
            1 => -1.0 / h[col] - 1.0 / h[col + 1],
            2 => 1.0 / h[col + 1],
            _ => 0.0,
        }
    };
    let inner = k - 2;
    // The band of A = R + Qᵀ W⁻¹ Q: band[d][j] = A[j][j + d], d = 0, 1, 2.
    let mut band = [vec![0.0; inner], vec![0.0; inner], vec![0.0; inner]];
    for j in 0..inner {
        for (d, row) in band.iter_mut().enumerate() {
            let l = j + d;
            if l >= inner {
                continue;
            }
            let r = match d {
                0 => (h[j] + h[j + 1]) / 3.0,
                1 => h[j + 1] / 6.0,
                _ => 0.0,
            };
            let qwq: f64 = (l..=j + 2).map(|s| q(s, j) * q(s, l) / w[s]).sum();
            row[j] = r + qwq;
        }
    }
    let rhs: Vec<f64> = (0..inner)
        .map(|j| (j..=j + 2).map(|s| q(s, j) * y[s]).sum())
        .collect();
    let gamma = solve_five_band(&band, &rhs)
        .ok_or_else(|| "Can't calculate approximation splines".to_string())?;
    let g: Vec<f64> = (0..k)
        .map(|s| {
            let qg: f64 = (s.saturating_sub(2)..inner.min(s + 1))
                .map(|j| q(s, j) * gamma[j])
                .sum();
            y[s] - qg / w[s]
        })
        .collect();
    let mut m = vec![0.0; k];
    m[1..k - 1].copy_from_slice(&gamma);
    Ok(spline_at(&x, &g, &m, samples.max(2)))
}

/// Solves the symmetric positive definite system whose band is `band[d][j] = A[j][j + d]`
/// (d = 0, 1, 2) by the banded Cholesky factorisation; `None` when it is not positive definite.
fn solve_five_band(band: &[Vec<f64>; 3], rhs: &[f64]) -> Option<Vec<f64>> {
    let n = rhs.len();
    // L with diagonal l0 and sub-diagonals l1 (L[j+1][j]) and l2 (L[j+2][j]).
    let (mut l0, mut l1, mut l2) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for j in 0..n {
        let mut d = band[0][j];
        if j >= 1 {
            d -= l1[j - 1] * l1[j - 1];
        }
        if j >= 2 {
            d -= l2[j - 2] * l2[j - 2];
        }
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        l0[j] = d.sqrt();
        if j + 1 < n {
            let mut a = band[1][j];
            if j >= 1 {
                a -= l2[j - 1] * l1[j - 1];
            }
            l1[j] = a / l0[j];
        }
        if j + 2 < n {
            l2[j] = band[2][j] / l0[j];
        }
    }
    let mut z = vec![0.0; n];
    for j in 0..n {
        let mut v = rhs[j];
        if j >= 1 {
            v -= l1[j - 1] * z[j - 1];
        }
        if j >= 2 {
            v -= l2[j - 2] * z[j - 2];
        }
        z[j] = v / l0[j];
    }
    let mut x = vec![0.0; n];
    for j in (0..n).rev() {
        let mut v = z[j];
        if j + 1 < n {
            v -= l1[j] * x[j + 1];
        }
        if j + 2 < n {
            v -= l2[j] * x[j + 2];
        }
        x[j] = v / l0[j];
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bezier_ends_at_its_end_points_and_is_a_line_for_collinear_points() {
        let p: Vec<Point2> = (0..5)
            .map(|i| Point2::new(i as f64, 2.0 * i as f64))
            .collect();
        let b = bezier(&p, 9);
        assert_eq!(b[0], p[0]);
        assert_eq!(b[8], p[4]);
        for q in &b {
            assert!((q.y - 2.0 * q.x).abs() < 1e-12, "{q}");
        }
        // Evenly spaced collinear control points: the curve runs at an even pace.
        assert!((b[4].x - 2.0).abs() < 1e-12);
    }

    #[test]
    fn approximation_spline_tends_to_the_interpolating_and_the_straight_line() {
        let pts = [(0.0, 0.0), (1.0, 2.0), (2.5, -1.0), (4.0, 3.0), (5.0, 1.0)];
        let with = |w: f64| -> Vec<(Point2, f64)> {
            pts.iter().map(|&(x, y)| (Point2::new(x, y), w)).collect()
        };
        // Huge weights: through the points (the natural interpolating spline).
        let tight = approximation_spline(&with(1e9), 6).unwrap();
        assert!((tight[0].y).abs() < 1e-6 && (tight[5].y - 1.0).abs() < 1e-6);
        // Tiny weights: the least-squares line.
        let loose = approximation_spline(&with(1e-9), 6).unwrap();
        let slope = (loose[5].y - loose[0].y) / 5.0;
        for q in &loose {
            assert!((q.y - (loose[0].y + slope * q.x)).abs() < 1e-6, "{q}");
        }
        assert!(approximation_spline(&with(1.0)[..3], 6).is_err());
        assert!(approximation_spline(&with(0.0), 6).is_err());
    }
}
