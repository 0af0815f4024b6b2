//! Views: the seed's viewing parameters ([`Camera`]) and projections ([`Projection`]).
//!
//! A [`View`] maps a world point to a **screen point** `(x, y, depth)`: `x, y` on the view plane
//! (in world units, y up) and a depth that grows away from the viewer. For parallel projections
//! the depth is the distance behind the view plane; for perspective it is the projective depth
//! `−z/(d − z)` (view-space `z` toward the eye, eye at `z = d`). Both are chosen so that the map
//! `world → (x, y, depth)` is projective: straight lines stay straight and planes stay planes,
//! so the hidden-line stage can compare depths exactly with a triangle's plane in screen space.
//!
//! World convention: right-handed, z up (the seed's surfaces and gnuplot). `front` looks from −y,
//! `top` from +z (x right, y up — the seed's LISTADO 4 and 7 project this way), `side` from +x.

mod camera;
mod preset;
mod projection;

pub use camera::Camera;
pub use preset::ViewPreset;
pub use projection::{seed_parallel_matrix, seed_perspective_matrix, Projection};

use crate::error::{Error, Result};
use crate::geom::{Point3, Vector3};

/// A camera plus a projection: everything needed to go from world to screen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Where the camera is and how it is turned.
    pub camera: Camera,
    /// How view space is flattened onto the view plane.
    pub projection: Projection,
}

impl View {
    /// A view; checks the projection against the camera.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a parallel direction lying in the view plane or a non-positive
    /// perspective distance.
    pub fn new(camera: Camera, projection: Projection) -> Result<Self> {
        projection.validate(&camera)?;
        Ok(Self { camera, projection })
    }

    /// Distance from the eye within which points are clipped away (perspective only):
    /// a thousandth of the view distance.
    pub fn near(&self) -> f64 {
        self.camera.distance * 1e-3
    }

    /// Whether the projection is a perspective one.
    pub fn is_perspective(&self) -> bool {
        matches!(self.projection, Projection::Perspective)
    }

    /// View-space coordinates of a world point (see [`Camera::to_view`]).
    pub fn to_view(&self, p: Point3) -> Point3 {
        self.camera.to_view(p)
    }

    /// Whether a view-space point lies in front of the near plane (always true for parallel
    /// projections).
    pub fn in_front(&self, v: Point3) -> bool {
        !self.is_perspective() || v.z <= self.camera.distance - self.near()
    }

    /// Screen point `(x, y, depth)` of a view-space point. For perspective the point must be in
    /// front of the near plane ([`View::in_front`]); callers clip first.
    pub fn view_to_screen(&self, v: Point3) -> Point3 {
        self.projection.apply(v, self.camera.distance)
    }

    /// Screen point of a world point, or `None` when it is behind the near plane (a point
    /// behind the eye would otherwise come out mirrored).
    pub fn project(&self, p: Point3) -> Option<Point3> {
        let v = self.to_view(p);
        self.in_front(v).then(|| self.view_to_screen(v))
    }

    /// Clips a view-space segment to the part in front of the near plane.
    pub fn clip_view_segment(&self, a: Point3, b: Point3) -> Option<(Point3, Point3)> {
        if !self.is_perspective() {
            return Some((a, b));
        }
        let limit = self.camera.distance - self.near();
        match (a.z <= limit, b.z <= limit) {
            (true, true) => Some((a, b)),
            (false, false) => None,
            (a_in, _) => {
                let t = (limit - a.z) / (b.z - a.z);
                let cut = a + (b - a) * t;
                let cut = Point3::new(cut.x, cut.y, limit);
                Some(if a_in { (a, cut) } else { (cut, b) })
            }
        }
    }

    /// Clips a view-space polygon to the part in front of the near plane (Sutherland–Hodgman
    /// against one plane). Returns fewer than three points when nothing is left.
    pub fn clip_view_polygon(&self, polygon: &[Point3]) -> Vec<Point3> {
        if !self.is_perspective() || polygon.iter().all(|v| self.in_front(*v)) {
            return polygon.to_vec();
        }
        let limit = self.camera.distance - self.near();
        let mut out = Vec::with_capacity(polygon.len() + 1);
        for (i, &a) in polygon.iter().enumerate() {
            let b = polygon[(i + 1) % polygon.len()];
            let (a_in, b_in) = (a.z <= limit, b.z <= limit);
            if a_in {
                out.push(a);
            }
            if a_in != b_in {
                let t = (limit - a.z) / (b.z - a.z);
                let cut = a + (b - a) * t;
                out.push(Point3::new(cut.x, cut.y, limit));
            }
        }
        out
    }

    /// Unit vector from world point `p` toward the viewer: the projection direction for parallel
    /// views (toward the viewer), the point-to-eye direction for perspective. Used by back-face
    /// culling and by the lighting model.
    pub fn toward_viewer(&self, p: Point3) -> Vector3 {
        match self.projection {
            Projection::Perspective => (self.camera.eye() - p).normalize_or_zero(),
            _ => self
                .camera
                .to_world_vector(self.projection.toward_viewer_view_space()),
        }
    }
}

/// Checks that a vector is finite and not zero.
pub(crate) fn nonzero(v: Vector3, what: &'static str) -> Result<Vector3> {
    if !v.is_finite() || v.length_squared() == 0.0 {
        return Err(Error::invalid(
            what,
            format!("{v}: expected a finite, non-zero vector"),
        ));
    }
    Ok(v)
}

#[cfg(test)]
mod tests;
