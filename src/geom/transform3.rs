//! 3D transforms in homogeneous coordinates (TRANSFORMACIONES 3D).
//!
//! Stored as a glam column-vector `DMat4` (`p' = M·p`); [`Transform3::seed_matrix`] gives the
//! seed's row-vector layout. The rotations turn counter-clockwise when seen from the positive
//! end of their axis, exactly as the seed's `Rx`, `Ry`, `Rz` do.

use super::{Point3, Vector3};
use glam::{DMat3, DMat4, DVec4};

/// An affine (or projective) map of space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transform3 {
    /// Column-vector homogeneous matrix.
    pub matrix: DMat4,
}

impl Default for Transform3 {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Transform3 {
    /// The identity.
    pub const IDENTITY: Self = Self {
        matrix: DMat4::IDENTITY,
    };

    /// Builds a transform from the seed's row-vector 4×4 matrix (rows as written in the text).
    pub fn from_seed_matrix(rows: [[f64; 4]; 4]) -> Self {
        Self {
            matrix: DMat4::from_cols_array_2d(&rows),
        }
    }

    /// The seed's row-vector matrix.
    pub fn seed_matrix(&self) -> [[f64; 4]; 4] {
        self.matrix.to_cols_array_2d()
    }

    /// Scaling `E` with factors `Ex, Ey, Ez` about the origin.
    pub fn scale(ex: f64, ey: f64, ez: f64) -> Self {
        Self {
            matrix: DMat4::from_scale(Vector3::new(ex, ey, ez)),
        }
    }

    /// Translation by `(tx, ty, tz)`: the seed's bottom row.
    pub fn translation(t: Vector3) -> Self {
        Self {
            matrix: DMat4::from_translation(t),
        }
    }

    /// Rotation about the x axis: the seed's `Rx = [[1,0,0],[0,cos,sin],[0,−sin,cos]]`.
    pub fn rotation_x(angle: f64) -> Self {
        let (s, c) = angle.sin_cos();
        Self::from_seed_matrix([
            [1.0, 0.0, 0.0, 0.0],
            [0.0, c, s, 0.0],
            [0.0, -s, c, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ])
    }

    /// Rotation about the y axis: the seed's `Ry = [[cos,0,−sin],[0,1,0],[sin,0,cos]]`.
    pub fn rotation_y(angle: f64) -> Self {
        let (s, c) = angle.sin_cos();
        Self::from_seed_matrix([
            [c, 0.0, -s, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [s, 0.0, c, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ])
    }

    /// Rotation about the z axis: the seed's `Rz = [[cos,sin,0],[−sin,cos,0],[0,0,1]]`.
    pub fn rotation_z(angle: f64) -> Self {
        let (s, c) = angle.sin_cos();
        Self::from_seed_matrix([
            [c, s, 0.0, 0.0],
            [-s, c, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ])
    }

    /// Rotation by `angle` about the line through `point` with direction `[A, B, C]`, built the
    /// seed's way: `R = T·Rx·Ry·Rz·Ry⁻¹·Rx⁻¹·T⁻¹`, where `Rx` turns the axis into the xz plane
    /// (`sin θ = B/Lp`, `cos θ = C/Lp`, `Lp = √(B² + C²)`) and `Ry` aligns it with z.
    ///
    /// When the axis is parallel to x, `Lp = 0` and the seed's `Rx` is undefined; the axis is
    /// already in the xz plane, so `Rx` is the identity. Returns `None` for a zero direction.
    pub fn rotation_about_axis(point: Point3, direction: Vector3, angle: f64) -> Option<Self> {
        let (a, b, c) = (direction.x, direction.y, direction.z);
        let l = direction.length();
        if l == 0.0 || !l.is_finite() {
            return None;
        }
        let lp = (b * b + c * c).sqrt();
        let (sin_t, cos_t) = if lp > 1e-15 * l {
            (b / lp, c / lp)
        } else {
            (0.0, 1.0)
        };
        let rx = Self::from_seed_matrix([
            [1.0, 0.0, 0.0, 0.0],
            [0.0, cos_t, sin_t, 0.0],
            [0.0, -sin_t, cos_t, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        let rx_inv = Self::from_seed_matrix([
            [1.0, 0.0, 0.0, 0.0],
            [0.0, cos_t, -sin_t, 0.0],
            [0.0, sin_t, cos_t, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        let ry = Self::from_seed_matrix([
            [lp / l, 0.0, a / l, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [-a / l, 0.0, lp / l, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        let ry_inv = Self::from_seed_matrix([
            [lp / l, 0.0, -a / l, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [a / l, 0.0, lp / l, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        Some(
            Self::translation(-point)
                .then(rx)
                .then(ry)
                .then(Self::rotation_z(angle))
                .then(ry_inv)
                .then(rx_inv)
                .then(Self::translation(point)),
        )
    }

    /// `self` followed by `next`.
    #[must_use]
    pub fn then(self, next: Self) -> Self {
        Self {
            matrix: next.matrix * self.matrix,
        }
    }

    /// The inverse map, or `None` when singular.
    pub fn inverse(&self) -> Option<Self> {
        let det = self.matrix.determinant();
        (det != 0.0 && det.is_finite()).then(|| Self {
            matrix: self.matrix.inverse(),
        })
    }

    /// Transforms a point (divides by `w`).
    pub fn apply(&self, p: Point3) -> Point3 {
        let h = self.matrix * DVec4::new(p.x, p.y, p.z, 1.0);
        Point3::new(h.x / h.w, h.y / h.w, h.z / h.w)
    }

    /// Transforms a displacement (the linear part only).
    pub fn apply_vector(&self, v: Vector3) -> Vector3 {
        DMat3::from_mat4(self.matrix) * v
    }
}

/// Rodrigues' rotation formula: `v cos φ + (k × v) sin φ + k (k · v)(1 − cos φ)` about the unit
/// axis `k` through `point`. Used to check [`Transform3::rotation_about_axis`].
pub fn rodrigues(p: Point3, point: Point3, direction: Vector3, angle: f64) -> Point3 {
    let k = direction.normalize();
    let v = p - point;
    let (s, c) = angle.sin_cos();
    point + v * c + k.cross(v) * s + k * k.dot(v) * (1.0 - c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn near(a: Point3, b: Point3) -> bool {
        (a - b).length() < 1e-12 * (1.0 + b.length())
    }

    #[test]
    fn axis_rotations_turn_counter_clockwise() {
        let x = Point3::X;
        let y = Point3::Y;
        let z = Point3::Z;
        assert!(near(Transform3::rotation_z(FRAC_PI_2).apply(x), y));
        assert!(near(Transform3::rotation_x(FRAC_PI_2).apply(y), z));
        // The seed: "rotación alrededor del eje y, de tal forma que el eje z se convierte en el x".
        assert!(near(Transform3::rotation_y(FRAC_PI_2).apply(z), x));
    }

    #[test]
    fn scale_and_translation() {
        let p = Point3::new(1.0, 2.0, 3.0);
        assert_eq!(
            Transform3::scale(2.0, 3.0, 4.0).apply(p),
            Point3::new(2.0, 6.0, 12.0)
        );
        let t = Transform3::translation(Vector3::new(1.0, -1.0, 0.5));
        assert_eq!(t.seed_matrix()[3], [1.0, -1.0, 0.5, 1.0]);
        assert_eq!(t.apply(p), Point3::new(2.0, 1.0, 3.5));
    }

    #[test]
    fn arbitrary_axis_equals_rodrigues() {
        let axes = [
            Vector3::new(1.0, 2.0, 3.0),
            Vector3::new(-0.3, 0.1, 0.9),
            Vector3::X, // Lp = 0: the seed's Rx is undefined here
            Vector3::new(-2.0, 0.0, 0.0),
            Vector3::Y,
            Vector3::Z,
            Vector3::new(0.0, -1.0, 1.0),
        ];
        let point = Point3::new(0.5, -1.0, 2.0);
        let samples = [
            Point3::new(3.0, 1.0, -2.0),
            Point3::new(-1.0, 0.0, 0.25),
            point,
        ];
        for axis in axes {
            for angle in [0.0, 0.4, -1.3, 2.9] {
                let r = Transform3::rotation_about_axis(point, axis, angle).unwrap();
                for p in samples {
                    assert!(
                        near(r.apply(p), rodrigues(p, point, axis, angle)),
                        "axis {axis} angle {angle}"
                    );
                }
            }
        }
        assert!(Transform3::rotation_about_axis(point, Vector3::ZERO, 1.0).is_none());
    }

    #[test]
    fn inverse_undoes() {
        let m = Transform3::rotation_x(0.3)
            .then(Transform3::translation(Vector3::new(1.0, 2.0, 3.0)))
            .then(Transform3::scale(2.0, 1.0, 0.5));
        let p = Point3::new(-3.0, 4.0, 7.0);
        assert!(near(m.inverse().unwrap().apply(m.apply(p)), p));
    }
}
