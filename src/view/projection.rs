//! Projections from view space onto the view plane (PROYECCIÓN PARALELA, EN PERSPECTIVA,
//! PROYECCIONES ESPECIALES).

use super::camera::Camera;
use crate::error::{Error, Result};
use crate::geom::{Point3, Transform3, Vector3};

/// How view space (x right, y up, z toward the viewer) is flattened onto the plane `z = 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Projection {
    /// Along the view-plane normal (front/top/side and the axonometric views).
    Orthographic,
    /// Oblique parallel projection: the receding axis (view z) drawn at `angle` radians from the
    /// horizontal, shortened by `factor` — 1 for cavalier, ½ for cabinet. Points nearer the
    /// viewer move down and to the left, as in the seed.
    Oblique {
        /// Angle of the receding axis, radians (45° by default).
        angle: f64,
        /// Length factor of the receding axis.
        factor: f64,
    },
    /// The seed's general parallel projection along the view-space direction `[xp, yp, zp]`
    /// (`x2 = x1 − z1·xp/zp`, `y2 = y1 − z1·yp/zp`); `zp` must not be zero.
    Parallel {
        /// Projection direction in view space.
        direction: Vector3,
    },
    /// Central projection from the eye at view distance `d`: `x2 = x·d/(d − z)` (the seed's
    /// `x2 = (xc·z1 − x1·zc)/(z1 − zc)` with the centre at `(0, 0, d)`).
    Perspective,
}

impl Projection {
    /// Cavalier oblique projection (receding axis at full length) at `angle` radians.
    pub fn cavalier(angle: f64) -> Self {
        Projection::Oblique { angle, factor: 1.0 }
    }

    /// Cabinet oblique projection (receding axis at half length) at `angle` radians.
    pub fn cabinet(angle: f64) -> Self {
        Projection::Oblique { angle, factor: 0.5 }
    }

    pub(super) fn validate(&self, camera: &Camera) -> Result<()> {
        match *self {
            Projection::Parallel { direction } => {
                if !direction.is_finite()
                    || direction.z.abs() < 1e-12 * direction.length()
                    || direction.z == 0.0
                {
                    return Err(Error::invalid(
                        "projection direction",
                        format!("{direction}: it must not be parallel to the view plane"),
                    ));
                }
            }
            Projection::Oblique { angle, factor } => {
                if !(angle.is_finite() && factor.is_finite() && factor >= 0.0) {
                    return Err(Error::invalid(
                        "oblique projection",
                        "angle and factor must be finite, factor ≥ 0",
                    ));
                }
            }
            Projection::Perspective => {
                if !(camera.distance.is_finite() && camera.distance > 0.0) {
                    return Err(Error::invalid(
                        "view distance",
                        "perspective needs a positive view distance",
                    ));
                }
            }
            Projection::Orthographic => {}
        }
        Ok(())
    }

    /// `(x, y, depth)` of view-space point `v`; `d` is the view distance.
    pub fn apply(&self, v: Point3, d: f64) -> Point3 {
        match *self {
            Projection::Orthographic => Point3::new(v.x, v.y, -v.z),
            Projection::Oblique { angle, factor } => {
                let (s, c) = angle.sin_cos();
                Point3::new(v.x - factor * c * v.z, v.y - factor * s * v.z, -v.z)
            }
            Projection::Parallel { direction } => {
                let (kx, ky) = (direction.x / direction.z, direction.y / direction.z);
                Point3::new(v.x - v.z * kx, v.y - v.z * ky, -v.z)
            }
            Projection::Perspective => {
                let w = d - v.z;
                Point3::new(v.x * d / w, v.y * d / w, -v.z / w)
            }
        }
    }

    /// For parallel projections: the view-space direction pointing from the scene toward the
    /// viewer along the projection lines. (Perspective has no single direction.)
    pub(super) fn toward_viewer_view_space(&self) -> Vector3 {
        match *self {
            Projection::Oblique { angle, factor } => {
                let (s, c) = angle.sin_cos();
                Vector3::new(factor * c, factor * s, 1.0).normalize()
            }
            Projection::Parallel { direction } => {
                let d = if direction.z < 0.0 {
                    -direction
                } else {
                    direction
                };
                d.normalize()
            }
            Projection::Orthographic | Projection::Perspective => Vector3::Z,
        }
    }
}

/// The seed's homogeneous parallel-projection matrix onto `z = 0` along `[xp, yp, zp]`
/// (row-vector form in the text; returned as a [`Transform3`]).
pub fn seed_parallel_matrix(direction: Vector3) -> Transform3 {
    let (xp, yp, zp) = (direction.x, direction.y, direction.z);
    Transform3::from_seed_matrix([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [-xp / zp, -yp / zp, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// The seed's perspective matrix `P` for the centre of projection `(xc, yc, zc)` onto `z = 0`:
/// `[[−zc,0,0,0],[0,−zc,0,0],[xc,yc,0,1],[0,0,0,−zc]]`.
pub fn seed_perspective_matrix(center: Point3) -> Transform3 {
    let (xc, yc, zc) = (center.x, center.y, center.z);
    Transform3::from_seed_matrix([
        [-zc, 0.0, 0.0, 0.0],
        [0.0, -zc, 0.0, 0.0],
        [xc, yc, 0.0, 1.0],
        [0.0, 0.0, 0.0, -zc],
    ])
}
