//! Segment–rectangle clipping (Liang–Barsky), exact up to floating-point rounding.

use crate::geom::Point2;

/// An axis-aligned rectangle `min..=max`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClipRect {
    /// Lower-left corner.
    pub min: Point2,
    /// Upper-right corner.
    pub max: Point2,
}

impl ClipRect {
    /// Whether `p` lies inside or on the border.
    pub fn contains(&self, p: Point2) -> bool {
        p.x >= self.min.x && p.x <= self.max.x && p.y >= self.min.y && p.y <= self.max.y
    }

    /// The part of segment `a`–`b` inside the rectangle, as parameters `(t0, t1)` with
    /// `0 ≤ t0 ≤ t1 ≤ 1` along `a + t (b − a)`, or `None` when nothing is inside.
    pub fn clip_params(&self, a: Point2, b: Point2) -> Option<(f64, f64)> {
        let d = b - a;
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        let checks = [
            (-d.x, a.x - self.min.x),
            (d.x, self.max.x - a.x),
            (-d.y, a.y - self.min.y),
            (d.y, self.max.y - a.y),
        ];
        for (p, q) in checks {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let r = q / p;
                if p < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
                if t0 > t1 {
                    return None;
                }
            }
        }
        Some((t0, t1))
    }

    /// The clipped segment, its end points clamped onto the rectangle (to absorb rounding).
    pub fn clip(&self, a: Point2, b: Point2) -> Option<(Point2, Point2)> {
        let (t0, t1) = self.clip_params(a, b)?;
        let at = |t: f64| {
            let p = if t == 0.0 {
                a
            } else if t == 1.0 {
                b
            } else {
                a + (b - a) * t
            };
            p.clamp(self.min, self.max)
        };
        Some((at(t0), at(t1)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const R: ClipRect = ClipRect {
        min: Point2::new(0.0, 0.0),
        max: Point2::new(10.0, 10.0),
    };

    #[test]
    fn inside_crossing_and_outside() {
        let p = Point2::new;
        assert_eq!(
            R.clip(p(1.0, 1.0), p(2.0, 3.0)),
            Some((p(1.0, 1.0), p(2.0, 3.0)))
        );
        assert_eq!(
            R.clip(p(-5.0, 5.0), p(15.0, 5.0)),
            Some((p(0.0, 5.0), p(10.0, 5.0)))
        );
        assert_eq!(
            R.clip(p(-2.0, -2.0), p(4.0, 4.0)),
            Some((p(0.0, 0.0), p(4.0, 4.0)))
        );
        assert_eq!(R.clip(p(-1.0, 5.0), p(-1.0, 8.0)), None, "parallel outside");
        assert_eq!(
            R.clip(p(-1.0, 9.5), p(3.0, 13.5)),
            None,
            "misses the corner"
        );
        assert_eq!(
            R.clip(p(5.0, 12.0), p(12.0, 5.0)),
            Some((p(7.0, 10.0), p(10.0, 7.0)))
        );
        assert_eq!(R.clip(p(5.0, 16.0), p(16.0, 5.0)), None);
        // Touching the corner exactly gives a degenerate piece.
        assert_eq!(
            R.clip(p(8.0, 12.0), p(12.0, 8.0)),
            Some((p(10.0, 10.0), p(10.0, 10.0)))
        );
    }
}
