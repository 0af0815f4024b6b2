//! 2D transforms in homogeneous coordinates (TRANSFORMACIONES 2D).
//!
//! Stored as a glam column-vector `DMat3` (`p' = M·p`); [`Transform2::seed_matrix`] gives the
//! seed's row-vector layout (`p' = p·M`, the transpose).

use super::{Point2, Vector2};
use glam::{DMat3, DVec3};

/// The seed's matrix product `C(i,k) = Σj A(i,j)·B(j,k)` for matrices given as rows.
///
/// Returns `None` when the number of columns of `a` differs from the number of rows of `b` (the
/// seed: "no todas las parejas de matrices pueden ser multiplicadas") or a row is ragged.
pub fn mat_mul(a: &[Vec<f64>], b: &[Vec<f64>]) -> Option<Vec<Vec<f64>>> {
    let inner = b.len();
    let cols = b.first().map_or(0, Vec::len);
    if a.iter().any(|row| row.len() != inner) || b.iter().any(|row| row.len() != cols) {
        return None;
    }
    Some(
        a.iter()
            .map(|row| {
                (0..cols)
                    .map(|k| (0..inner).map(|j| row[j] * b[j][k]).sum())
                    .collect()
            })
            .collect(),
    )
}

/// An affine map of the plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transform2 {
    /// Column-vector homogeneous matrix.
    pub matrix: DMat3,
}

impl Default for Transform2 {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Transform2 {
    /// The identity.
    pub const IDENTITY: Self = Self {
        matrix: DMat3::IDENTITY,
    };

    /// Builds a transform from the seed's row-vector 3×3 matrix (rows as written in the text).
    pub fn from_seed_matrix(rows: [[f64; 3]; 3]) -> Self {
        // The seed's row i is our column i.
        Self {
            matrix: DMat3::from_cols_array_2d(&rows),
        }
    }

    /// The seed's row-vector matrix (rows as written in the text).
    pub fn seed_matrix(&self) -> [[f64; 3]; 3] {
        self.matrix.to_cols_array_2d()
    }

    /// Scaling `S = [[Ex, 0], [0, Ey]]` about the origin.
    pub fn scale(ex: f64, ey: f64) -> Self {
        Self::from_seed_matrix([[ex, 0.0, 0.0], [0.0, ey, 0.0], [0.0, 0.0, 1.0]])
    }

    /// Counter-clockwise rotation by `angle` radians: the seed's `[[cos, sin], [−sin, cos]]`.
    pub fn rotation_ccw(angle: f64) -> Self {
        let (s, c) = angle.sin_cos();
        Self::from_seed_matrix([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
    }

    /// Clockwise rotation by `angle` radians: the seed's `[[cos, −sin], [sin, cos]]`.
    pub fn rotation_cw(angle: f64) -> Self {
        let (s, c) = angle.sin_cos();
        Self::from_seed_matrix([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    }

    /// Translation by `(tx, ty)`: the seed's bottom row `[Tx, Ty, 1]`.
    pub fn translation(tx: f64, ty: f64) -> Self {
        Self::from_seed_matrix([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [tx, ty, 1.0]])
    }

    /// Counter-clockwise rotation by `angle` about `center`, built the seed's way as `T1·R·T2`
    /// (move the centre to the origin, rotate, move it back).
    pub fn rotation_about(center: Point2, angle: f64) -> Self {
        Self::translation(-center.x, -center.y)
            .then(Self::rotation_ccw(angle))
            .then(Self::translation(center.x, center.y))
    }

    /// Reflection about the y axis (`x → −x`).
    pub fn reflect_y_axis() -> Self {
        Self::scale(-1.0, 1.0)
    }

    /// Reflection about the x axis (`y → −y`).
    pub fn reflect_x_axis() -> Self {
        Self::scale(1.0, -1.0)
    }

    /// Reflection through the origin.
    pub fn reflect_origin() -> Self {
        Self::scale(-1.0, -1.0)
    }

    /// Reflection about the line `y = x`: the seed's `[[0, 1], [1, 0]]`.
    pub fn reflect_y_equals_x() -> Self {
        Self::from_seed_matrix([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    }

    /// Reflection about the line `y = −x`: the seed's `[[0, −1], [−1, 0]]`.
    pub fn reflect_y_equals_minus_x() -> Self {
        Self::from_seed_matrix([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    }

    /// Shear along y ("deformación en el eje y"), the seed's `[[1, a], [0, 1]]`: `y' = y + a·x`.
    pub fn shear_y(a: f64) -> Self {
        Self::from_seed_matrix([[1.0, a, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    }

    /// Shear along x ("deformación en el eje x"), the seed's `[[1, 0], [b, 1]]`: `x' = x + b·y`.
    pub fn shear_x(b: f64) -> Self {
        Self::from_seed_matrix([[1.0, 0.0, 0.0], [b, 1.0, 0.0], [0.0, 0.0, 1.0]])
    }

    /// `self` followed by `next` (the seed's product `self·next` in row-vector form).
    #[must_use]
    pub fn then(self, next: Self) -> Self {
        Self {
            matrix: next.matrix * self.matrix,
        }
    }

    /// The inverse map, or `None` when the matrix is singular.
    pub fn inverse(&self) -> Option<Self> {
        let det = self.matrix.determinant();
        (det != 0.0 && det.is_finite()).then(|| Self {
            matrix: self.matrix.inverse(),
        })
    }

    /// Transforms a point, dividing by the homogeneous coordinate `w`.
    pub fn apply(&self, p: Point2) -> Point2 {
        let h = self.matrix * DVec3::new(p.x, p.y, 1.0);
        Point2::new(h.x / h.z, h.y / h.z)
    }

    /// Transforms a displacement (no translation).
    pub fn apply_vector(&self, v: Vector2) -> Vector2 {
        let h = self.matrix * DVec3::new(v.x, v.y, 0.0);
        Vector2::new(h.x, h.y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn close(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> bool {
        a.iter()
            .flatten()
            .zip(b.iter().flatten())
            .all(|(x, y)| (x - y).abs() < 1e-12)
    }

    #[test]
    fn the_seed_matrix_product() {
        let a = vec![
            vec![1.0, 2.0, 3.0],
            vec![4.0, 5.0, 6.0],
            vec![7.0, 8.0, 9.0],
        ];
        let b = vec![vec![1.0, 0.0], vec![-1.0, 2.0], vec![0.0, 1.0]];
        let c = mat_mul(&a, &b).unwrap();
        assert_eq!(c, vec![vec![-1.0, 7.0], vec![-1.0, 16.0], vec![-1.0, 25.0]]);
        assert_eq!(mat_mul(&b, &a), None, "3x2 times 3x3 is not defined");
    }

    #[test]
    fn scale_and_rotations() {
        let p = Point2::new(2.0, 3.0);
        assert_eq!(Transform2::scale(2.0, 1.0).apply(p), Point2::new(4.0, 3.0));
        let ccw = Transform2::rotation_ccw(PI / 2.0).apply(Point2::new(1.0, 0.0));
        assert!((ccw - Point2::new(0.0, 1.0)).length() < 1e-12);
        let cw = Transform2::rotation_cw(PI / 2.0).apply(Point2::new(1.0, 0.0));
        assert!((cw - Point2::new(0.0, -1.0)).length() < 1e-12);
        // The seed's homogeneous rotation: (x cos θ − y sin θ, x sin θ + y cos θ).
        let t = 0.3_f64;
        let r = Transform2::rotation_ccw(t).apply(p);
        let expected = Point2::new(2.0 * t.cos() - 3.0 * t.sin(), 2.0 * t.sin() + 3.0 * t.cos());
        assert!((r - expected).length() < 1e-12);
        let (s, c) = t.sin_cos();
        assert_eq!(
            Transform2::rotation_ccw(t).seed_matrix(),
            [[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]]
        );
    }

    #[test]
    fn translation_uses_the_bottom_row() {
        let t = Transform2::translation(5.0, -2.0);
        assert_eq!(t.seed_matrix()[2], [5.0, -2.0, 1.0]);
        assert_eq!(t.apply(Point2::new(1.0, 1.0)), Point2::new(6.0, -1.0));
        assert_eq!(
            t.apply_vector(Vector2::new(1.0, 1.0)),
            Vector2::new(1.0, 1.0)
        );
    }

    #[test]
    fn rotation_about_a_point_matches_the_closed_form() {
        let (xc, yc, t) = (3.0, -1.5, 0.7_f64);
        let (s, c) = t.sin_cos();
        let closed = [
            [c, s, 0.0],
            [-s, c, 0.0],
            [-xc * c + yc * s + xc, -xc * s - yc * c + yc, 1.0],
        ];
        let built = Transform2::rotation_about(Point2::new(xc, yc), t);
        assert!(
            close(built.seed_matrix(), closed),
            "{:?}",
            built.seed_matrix()
        );
        assert!((built.apply(Point2::new(xc, yc)) - Point2::new(xc, yc)).length() < 1e-12);
    }

    #[test]
    fn reflections_and_shears() {
        let p = Point2::new(2.0, 3.0);
        assert_eq!(
            Transform2::reflect_y_axis().apply(p),
            Point2::new(-2.0, 3.0)
        );
        assert_eq!(
            Transform2::reflect_x_axis().apply(p),
            Point2::new(2.0, -3.0)
        );
        assert_eq!(
            Transform2::reflect_origin().apply(p),
            Point2::new(-2.0, -3.0)
        );
        assert_eq!(
            Transform2::reflect_y_equals_x().apply(p),
            Point2::new(3.0, 2.0)
        );
        assert_eq!(
            Transform2::reflect_y_equals_minus_x().apply(p),
            Point2::new(-3.0, -2.0)
        );
        assert_eq!(Transform2::shear_y(0.5).apply(p), Point2::new(2.0, 4.0));
        assert_eq!(Transform2::shear_x(0.5).apply(p), Point2::new(3.5, 3.0));
    }

    #[test]
    fn composition_reads_in_order_and_inverts() {
        let a = Transform2::translation(1.0, 0.0);
        let b = Transform2::scale(2.0, 2.0);
        assert_eq!(a.then(b).apply(Point2::ZERO), Point2::new(2.0, 0.0));
        assert_eq!(b.then(a).apply(Point2::ZERO), Point2::new(1.0, 0.0));
        let m = a
            .then(Transform2::rotation_ccw(1.0))
            .then(Transform2::shear_x(0.3));
        let q = Point2::new(-4.0, 9.0);
        let back = m.inverse().unwrap().apply(m.apply(q));
        assert!((back - q).length() < 1e-12);
        assert!(Transform2::scale(0.0, 1.0).inverse().is_none());
    }
}
