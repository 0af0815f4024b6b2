//! The seed's viewing parameters (PARÁMETROS DE VISUALIZACIÓN).

use super::nonzero;
use crate::error::{Error, Result};
use crate::geom::{Point3, Vector3};

/// A synthetic camera: reference point, view-plane normal, view distance and up direction.
///
/// The view plane passes through the reference point, perpendicular to the normal; the normal
/// points from the reference point toward the camera (the seed's "string" from the hook to the
/// camera), and the eye — the centre of projection in perspective — sits `distance` along it.
/// View space has its origin at the reference point, x to the right, y up (the projection of the
/// up vector on the view plane), z along the normal, toward the viewer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// The point looked at; origin of view space.
    pub reference: Point3,
    /// Unit normal of the view plane, from the reference point toward the viewer.
    pub normal: Vector3,
    /// View distance: from the reference point to the eye.
    pub distance: f64,
    /// Unit up direction as given (not necessarily perpendicular to the normal).
    pub up: Vector3,
    right: Vector3,
    true_up: Vector3,
}

impl Camera {
    /// A camera from the seed's four viewing parameters.
    ///
    /// # Errors
    /// [`Error::Invalid`] when a vector is zero or non-finite, the distance is not positive and
    /// finite, or the up vector is parallel to the normal (it would not fix the roll).
    pub fn new(reference: Point3, normal: Vector3, distance: f64, up: Vector3) -> Result<Self> {
        if !reference.is_finite() {
            return Err(Error::invalid(
                "reference point",
                format!("{reference}: expected finite coordinates"),
            ));
        }
        let normal = nonzero(normal, "view-plane normal")?.normalize();
        let up = nonzero(up, "up vector")?.normalize();
        if !(distance.is_finite() && distance > 0.0) {
            return Err(Error::invalid(
                "view distance",
                format!("{distance}: expected a positive number"),
            ));
        }
        let right = up.cross(normal);
        if right.length() < 1e-9 {
            return Err(Error::invalid(
                "up vector",
                "it is parallel to the view-plane normal",
            ));
        }
        let right = right.normalize();
        let true_up = normal.cross(right);
        Ok(Self {
            reference,
            normal,
            distance,
            up,
            right,
            true_up,
        })
    }

    /// The eye position (centre of projection for perspective views).
    pub fn eye(&self) -> Point3 {
        self.reference + self.normal * self.distance
    }

    /// Unit vectors of view space in world coordinates: (right, up, toward viewer).
    pub fn basis(&self) -> (Vector3, Vector3, Vector3) {
        (self.right, self.true_up, self.normal)
    }

    /// View-space coordinates of a world point.
    pub fn to_view(&self, p: Point3) -> Point3 {
        let d = p - self.reference;
        Point3::new(d.dot(self.right), d.dot(self.true_up), d.dot(self.normal))
    }

    /// World coordinates of a view-space point.
    pub fn to_world(&self, v: Point3) -> Point3 {
        self.reference + self.to_world_vector(v)
    }

    /// World direction of a view-space direction.
    pub fn to_world_vector(&self, v: Vector3) -> Vector3 {
        self.right * v.x + self.true_up * v.y + self.normal * v.z
    }
}
