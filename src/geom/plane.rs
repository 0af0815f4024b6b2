//! Planes `Ax + By + Cz + D = 0` (GEOMETRÍA 3D).

use super::{near_zero, Point3, Vector3};

/// A plane `normal · p + d = 0`, with `normal = [A, B, C]` (not necessarily unit length).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    /// `[A, B, C]`.
    pub normal: Vector3,
    /// `D`.
    pub d: f64,
}

impl Plane {
    /// The plane through `point` perpendicular to `normal`:
    /// `xN(x − xp) + yN(y − yp) + zN(z − zp) = 0`. `None` for a zero normal.
    pub fn from_point_normal(point: Point3, normal: Vector3) -> Option<Self> {
        (normal != Vector3::ZERO && normal.is_finite()).then(|| Self {
            normal,
            d: -normal.dot(point),
        })
    }

    /// The plane through three points; `None` when they are collinear.
    pub fn from_points(p1: Point3, p2: Point3, p3: Point3) -> Option<Self> {
        let normal = (p2 - p1).cross(p3 - p1);
        let scale = (p2 - p1).length() * (p3 - p1).length();
        if near_zero(normal.length(), scale) {
            return None;
        }
        Self::from_point_normal(p1, normal)
    }

    /// `A·x + B·y + C·z + D`: zero on the plane, its sign tells the side.
    pub fn evaluate(&self, p: Point3) -> f64 {
        self.normal.dot(p) + self.d
    }

    /// Signed Euclidean distance from the plane.
    pub fn signed_distance(&self, p: Point3) -> f64 {
        self.evaluate(p) / self.normal.length()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_points_and_point_normal_agree() {
        let a = Point3::new(1.0, 0.0, 0.0);
        let b = Point3::new(0.0, 2.0, 0.0);
        let c = Point3::new(0.0, 0.0, 3.0);
        let plane = Plane::from_points(a, b, c).unwrap();
        for p in [a, b, c] {
            assert!(plane.evaluate(p).abs() < 1e-12);
        }
        // x/1 + y/2 + z/3 = 1 has normal proportional to (6, 3, 2).
        let n = plane.normal.normalize();
        let expected = Vector3::new(6.0, 3.0, 2.0).normalize();
        assert!((n - expected).length() < 1e-12 || (n + expected).length() < 1e-12);
        let other = Plane::from_point_normal(a, Vector3::new(6.0, 3.0, 2.0)).unwrap();
        assert!(other.evaluate(b).abs() < 1e-12 && other.evaluate(c).abs() < 1e-12);
        assert!((other.signed_distance(Point3::ZERO) + 6.0 / 7.0).abs() < 1e-12);
    }

    #[test]
    fn collinear_points_give_no_plane() {
        let p = |x: f64| Point3::new(x, 2.0 * x, 3.0 * x);
        assert!(Plane::from_points(p(0.0), p(1.0), p(2.0)).is_none());
        assert!(Plane::from_point_normal(p(1.0), Vector3::ZERO).is_none());
    }
}
