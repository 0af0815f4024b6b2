//! Lines and segments in the plane (PUNTOS Y RECTAS, SEGMENTOS, RECTAS PERPENDICULARES).

use super::{near_zero, Point2, Vector2};

/// An infinite line through two distinct points (the seed's two-point form).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Line2 {
    /// A point on the line.
    pub p1: Point2,
    /// A second, different point on the line.
    pub p2: Point2,
}

impl Line2 {
    /// The line through `p1` and `p2`; `None` when the points coincide (they define no direction).
    pub fn through(p1: Point2, p2: Point2) -> Option<Self> {
        (p1 != p2 && p1.is_finite() && p2.is_finite()).then_some(Self { p1, p2 })
    }

    /// The line `y = m·x + b`.
    pub fn from_slope_intercept(m: f64, b: f64) -> Self {
        Self {
            p1: Point2::new(0.0, b),
            p2: Point2::new(1.0, m + b),
        }
    }

    /// The direction `p2 − p1`.
    pub fn direction(&self) -> Vector2 {
        self.p2 - self.p1
    }

    /// Slope `m = (y2 − y1)/(x2 − x1)` and intercept `b = y1 − m·x1`; `None` for a vertical line.
    pub fn slope_intercept(&self) -> Option<(f64, f64)> {
        let d = self.direction();
        if near_zero(d.x, d.length()) {
            return None;
        }
        let m = d.y / d.x;
        Some((m, self.p1.y - m * self.p1.x))
    }

    /// Whether `p` satisfies the two-point equation `(x − x1)(y2 − y1) = (y − y1)(x2 − x1)`,
    /// up to a tolerance relative to the sizes involved.
    pub fn contains(&self, p: Point2) -> bool {
        let d = self.direction();
        let cross = (p.x - self.p1.x) * d.y - (p.y - self.p1.y) * d.x;
        let scale = d.length() * (p - self.p1).length().max(d.length());
        near_zero(cross, scale) || cross.abs() <= 1e-9 * scale
    }

    /// The common point of two lines; `None` when they are parallel (or the same line) — never a
    /// division by zero.
    pub fn intersection(&self, other: &Line2) -> Option<Point2> {
        let d1 = self.direction();
        let d2 = other.direction();
        let denom = d1.perp_dot(d2);
        if near_zero(denom, d1.length() * d2.length()) {
            return None;
        }
        let t = (other.p1 - self.p1).perp_dot(d2) / denom;
        Some(self.p1 + d1 * t)
    }

    /// Whether the lines meet at a right angle (`d1 · d2 = 0`, which for non-vertical lines is the
    /// seed's `m1 = −1/m2`).
    pub fn is_perpendicular(&self, other: &Line2) -> bool {
        let (d1, d2) = (self.direction(), other.direction());
        near_zero(d1.dot(d2), d1.length() * d2.length())
    }
}

/// The seed's intersection of `y = m1·x + b1` and `y = m2·x + b2`:
/// `((b2 − b1)/(m1 − m2), (b2·m1 − b1·m2)/(m1 − m2))`, or `None` for parallel lines.
pub fn intersect_slope_intercept(m1: f64, b1: f64, m2: f64, b2: f64) -> Option<Point2> {
    let denom = m1 - m2;
    if near_zero(denom, m1.abs().max(m2.abs()).max(1.0)) {
        return None;
    }
    Some(Point2::new((b2 - b1) / denom, (b2 * m1 - b1 * m2) / denom))
}

/// The seed's test for perpendicular slopes, `m1 = −1/m2` (as `m1·m2 = −1`, relative tolerance).
pub fn slopes_perpendicular(m1: f64, m2: f64) -> bool {
    ((m1 * m2) + 1.0).abs() <= 1e-12 * (1.0 + (m1 * m2).abs())
}

/// The part of a line between two end points (SEGMENTOS).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment2 {
    /// First end point.
    pub a: Point2,
    /// Second end point.
    pub b: Point2,
}

impl Segment2 {
    /// The segment from `a` to `b`.
    pub fn new(a: Point2, b: Point2) -> Self {
        Self { a, b }
    }

    /// `L = √((x2 − x1)² + (y2 − y1)²)`.
    pub fn length(&self) -> f64 {
        (self.b - self.a).length()
    }

    /// `((x1 + x2)/2, (y1 + y2)/2)`.
    pub fn midpoint(&self) -> Point2 {
        (self.a + self.b) * 0.5
    }

    /// The point at parameter `u` of the parametric form `x = x1 + (x2 − x1)u`, `y = y1 + (y2 − y1)u`.
    pub fn at(&self, u: f64) -> Point2 {
        self.a + (self.b - self.a) * u
    }

    /// The seed's membership test: `p` is on the segment's line and inside the box spanned by
    /// the end points. A degenerate segment contains only its own point.
    pub fn contains(&self, p: Point2) -> bool {
        let Some(line) = Line2::through(self.a, self.b) else {
            return p == self.a;
        };
        let slack = 1e-12 * self.length();
        line.contains(p)
            && self.a.x.min(self.b.x) - slack <= p.x
            && p.x <= self.a.x.max(self.b.x) + slack
            && self.a.y.min(self.b.y) - slack <= p.y
            && p.y <= self.a.y.max(self.b.y) + slack
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2 {
        Point2::new(x, y)
    }

    #[test]
    fn slope_intercept_from_two_points() {
        let line = Line2::through(p(1.0, 3.0), p(3.0, 7.0)).unwrap();
        assert_eq!(line.slope_intercept(), Some((2.0, 1.0)));
        assert!(line.contains(p(0.0, 1.0)), "(0, b) lies on the line");
        assert!(!line.contains(p(0.0, 1.1)));
        assert_eq!(
            Line2::through(p(2.0, 0.0), p(2.0, 5.0))
                .unwrap()
                .slope_intercept(),
            None
        );
        assert!(Line2::through(p(1.0, 1.0), p(1.0, 1.0)).is_none());
    }

    #[test]
    fn intersections_follow_the_seed_formula() {
        // y = 2x + 1 and y = -x + 4 meet at (1, 3).
        assert_eq!(
            intersect_slope_intercept(2.0, 1.0, -1.0, 4.0),
            Some(p(1.0, 3.0))
        );
        let l1 = Line2::from_slope_intercept(2.0, 1.0);
        let l2 = Line2::from_slope_intercept(-1.0, 4.0);
        let q = l1.intersection(&l2).unwrap();
        assert!((q - p(1.0, 3.0)).length() < 1e-12);
        // Parallel lines: no point, no division by zero.
        assert_eq!(intersect_slope_intercept(2.0, 1.0, 2.0, 5.0), None);
        let l3 = Line2::from_slope_intercept(2.0, 5.0);
        assert_eq!(l1.intersection(&l3), None);
        assert_eq!(l1.intersection(&l1), None);
    }

    #[test]
    fn segment_length_midpoint_membership() {
        let s = Segment2::new(p(0.0, 0.0), p(3.0, 4.0));
        assert_eq!(s.length(), 5.0);
        assert_eq!(s.midpoint(), p(1.5, 2.0));
        assert!(s.contains(p(1.5, 2.0)));
        assert!(s.contains(p(3.0, 4.0)));
        assert!(
            !s.contains(p(6.0, 8.0)),
            "on the line but outside the segment"
        );
        assert!(!s.contains(p(1.5, 2.1)));
        let vertical = Segment2::new(p(1.0, 0.0), p(1.0, 2.0));
        assert!(vertical.contains(p(1.0, 1.0)));
        assert!(!vertical.contains(p(1.0, 3.0)));
    }

    #[test]
    fn perpendicular_lines() {
        assert!(slopes_perpendicular(2.0, -0.5));
        assert!(!slopes_perpendicular(2.0, 0.5));
        let a = Line2::from_slope_intercept(2.0, 0.0);
        let b = Line2::from_slope_intercept(-0.5, 7.0);
        assert!(a.is_perpendicular(&b));
        let vertical = Line2::through(p(0.0, 0.0), p(0.0, 1.0)).unwrap();
        let horizontal = Line2::through(p(0.0, 0.0), p(1.0, 0.0)).unwrap();
        assert!(vertical.is_perpendicular(&horizontal));
        assert!(!a.is_perpendicular(&horizontal));
    }
}
