//! The seed's DDA arc generator (GENERACIÓN DE CURVAS).

use crate::geom::Point2;

/// Points of the arc of `radius` about `centre`, starting at angle `start` (radians,
/// counter-clockwise from +x) and turning through `sweep` radians (negative: clockwise), by the
/// seed's incremental equations
///
/// ```text
/// x' = x − (y − y0)·dA
/// y' = y + (x' − x0)·dA      (the new x is used at once)
/// ```
///
/// `dA` is `sweep / n` with `n` the smallest step count making `R·|dA| ≤ 0.9`, so successive
/// points are at most about 0.9 units (pixels) apart, and `n ≥ 8`. Using the new `x` keeps the
/// generator's determinant at 1, so the curve does not spiral outwards; it is the circle to within
/// `R·|dA|/2`. The result has `n + 1` points, the first exactly on the circle; for a full turn
/// the last point falls within a fraction of a unit of the first (the caller closes the ring).
/// A non-finite or non-positive radius, or a non-finite angle, gives just the centre.
/// The step count is capped at 2²⁰: callers bound the radius (a pen tip is a few pixels).
pub fn dda_arc(centre: Point2, radius: f64, start: f64, sweep: f64) -> Vec<Point2> {
    let valid = radius.is_finite() && radius > 0.0 && start.is_finite() && sweep.is_finite();
    if !valid || !centre.is_finite() {
        return vec![centre];
    }
    let n = (sweep.abs() * radius / 0.9)
        .ceil()
        .clamp(8.0, f64::from(1u32 << 20)) as usize;
    let da = sweep / n as f64;
    let (x0, y0) = (centre.x, centre.y);
    let mut x = x0 + radius * start.cos();
    let mut y = y0 + radius * start.sin();
    let mut out = Vec::with_capacity(n + 1);
    out.push(Point2::new(x, y));
    for _ in 0..n {
        x -= (y - y0) * da;
        y += (x - x0) * da;
        out.push(Point2::new(x, y));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend::raster::dda_line;
    use std::collections::BTreeSet;
    use std::f64::consts::TAU;

    #[test]
    fn follows_the_seed_equations() {
        let c = Point2::new(1.0, 2.0);
        let pts = dda_arc(c, 10.0, 0.0, TAU);
        let n = pts.len() - 1;
        assert_eq!(n, (TAU * 10.0 / 0.9).ceil() as usize);
        let da = TAU / n as f64;
        let (x1, y1) = (pts[0].x, pts[0].y);
        let x2 = x1 - (y1 - c.y) * da;
        let y2 = y1 + (x2 - c.x) * da;
        assert_eq!(pts[1], Point2::new(x2, y2));
        for w in pts.windows(2) {
            assert!((w[1] - w[0]).length() <= 1.0, "steps at most one pixel");
        }
        for p in &pts {
            assert!(((*p - c).length() - 10.0).abs() <= 10.0 * da, "{p}");
        }
        // A quarter turn ends near the top of the circle.
        let q = dda_arc(c, 10.0, 0.0, TAU / 4.0);
        assert!((*q.last().unwrap() - Point2::new(1.0, 12.0)).length() < 0.5);
    }

    #[test]
    fn the_circle_closes_without_gaps() {
        for r in [3.0, 17.5, 120.0] {
            let c = Point2::new(200.0, 150.0);
            let pts = dda_arc(c, r, 0.0, TAU);
            assert!(
                (*pts.last().unwrap() - pts[0]).length() < 1.0,
                "radius {r}: end within a pixel of the start"
            );
            // Rasterise as the preview does (points joined by the DDA) and walk the ring.
            let mut ring = Vec::new();
            for w in pts.windows(2) {
                dda_line(w[0].x, w[0].y, w[1].x, w[1].y, |i, j| ring.push((i, j)));
            }
            let (first, last) = (ring[0], *ring.last().unwrap());
            assert!((first.0 - last.0).abs() <= 1 && (first.1 - last.1).abs() <= 1);
            for w in ring.windows(2) {
                assert!((w[1].0 - w[0].0).abs() <= 1 && (w[1].1 - w[0].1).abs() <= 1);
            }
            // Every column across the circle is hit, and every row.
            let cols: BTreeSet<i64> = ring.iter().map(|p| p.0).collect();
            let rows: BTreeSet<i64> = ring.iter().map(|p| p.1).collect();
            let span =
                |v: f64| ((v - r + 0.5).floor() as i64 + 1)..=((v + r + 0.5).floor() as i64 - 1);
            assert!(span(c.x).all(|i| cols.contains(&i)));
            assert!(span(c.y).all(|j| rows.contains(&j)));
        }
    }

    #[test]
    fn degenerate_radius_gives_the_centre() {
        assert_eq!(dda_arc(Point2::ONE, 0.0, 0.0, TAU), vec![Point2::ONE]);
        assert_eq!(dda_arc(Point2::ONE, f64::NAN, 0.0, TAU), vec![Point2::ONE]);
    }
}
