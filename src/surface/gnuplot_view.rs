//! [`GnuplotView`]: gnuplot's `set view rot_x, rot_z, scale, scale_z` as a trazo camera.
//!
//! gnuplot documents the view as rotations of a screen-aligned frame: initially the screen's
//! horizontal axis is x, its vertical axis y and the axis toward the viewer z (a view from the
//! top); first the scene is turned by `rot_x` about the screen's x axis, then by `rot_z` about
//! the new z axis. As a map of world points `(x, y, z)` to screen `(X, Y, toward viewer)`:
//!
//! ```text
//! x1 =  x·cos rz + y·sin rz            X = x1
//! y1 = −x·sin rz + y·cos rz            Y = y1·cos rx + z·sin rx
//!                                      W = −y1·sin rx + z·cos rx
//! ```
//!
//! so the camera's right, up and toward-viewer vectors are the rows of that matrix. At the
//! default 60, 30 the viewer is above the (+x, −y) quadrant, x runs right and slightly down,
//! y right and up, z up.

use crate::error::{Error, Result};
use crate::geom::{Point3, Vector3};
use crate::view::{Camera, Projection, View};
use std::str::FromStr;

/// gnuplot's view angles and scales.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GnuplotView {
    /// Rotation about the screen x axis, degrees, 0 to 180 (0: from the top, 90: from the front).
    pub rot_x: f64,
    /// Rotation about the (new) z axis, degrees (any finite value, taken modulo 360).
    pub rot_z: f64,
    /// Scale of the whole plot (1: fitted to the page).
    pub scale: f64,
    /// Scale of the z axis relative to x and y (1: the box is a cube).
    pub scale_z: f64,
}

impl Default for GnuplotView {
    /// gnuplot's default `60, 30, 1, 1`.
    fn default() -> Self {
        Self {
            rot_x: 60.0,
            rot_z: 30.0,
            scale: 1.0,
            scale_z: 1.0,
        }
    }
}

impl GnuplotView {
    /// Checks the ranges gnuplot accepts.
    ///
    /// # Errors
    /// [`Error::Invalid`] for `rot_x` outside 0..=180, a non-finite `rot_z`, or a scale that is
    /// not positive and finite.
    pub fn validate(&self) -> Result<()> {
        if !(0.0..=180.0).contains(&self.rot_x) {
            return Err(Error::invalid(
                "view",
                format!("rot_x {}: expected 0 to 180 degrees", self.rot_x),
            ));
        }
        if !self.rot_z.is_finite() {
            return Err(Error::invalid("view", "rot_z must be finite"));
        }
        for s in [self.scale, self.scale_z] {
            if !(s.is_finite() && s > 0.0) {
                return Err(Error::invalid(
                    "view",
                    format!("scale {s}: expected a positive number"),
                ));
            }
        }
        Ok(())
    }

    /// World directions of the screen's right, up and toward-the-viewer axes (orthonormal).
    pub fn basis(&self) -> (Vector3, Vector3, Vector3) {
        let (sx, cx) = self.rot_x.to_radians().sin_cos();
        let (sz, cz) = self.rot_z.to_radians().sin_cos();
        (
            Vector3::new(cz, sz, 0.0),
            Vector3::new(-sz * cx, cz * cx, sx),
            Vector3::new(sz * sx, -cz * sx, cx),
        )
    }

    /// The view looking at `reference`: orthographic (gnuplot's only projection), or, with
    /// `perspective = Some(d)`, a central projection from the eye `d` away along the same
    /// direction.
    ///
    /// # Errors
    /// As [`GnuplotView::validate`]; [`Error::Invalid`] for a non-finite reference or a
    /// non-positive distance.
    pub fn view(&self, reference: Point3, perspective: Option<f64>) -> Result<View> {
        self.validate()?;
        let (_, up, toward) = self.basis();
        let distance = perspective.unwrap_or(1.0);
        let camera = Camera::new(reference, toward, distance, up)?;
        let projection = if perspective.is_some() {
            Projection::Perspective
        } else {
            Projection::Orthographic
        };
        View::new(camera, projection)
    }
}

impl FromStr for GnuplotView {
    type Err = Error;

    /// `rot_x[,rot_z[,scale[,scale_z]]]`; an empty field keeps its default (`,,0.5`).
    fn from_str(s: &str) -> Result<Self> {
        let mut v = GnuplotView::default();
        let fields: Vec<&str> = s.split(',').collect();
        if fields.len() > 4 {
            return Err(Error::invalid(
                "view",
                format!("'{s}': expected rot_x,rot_z,scale,scale_z"),
            ));
        }
        let slots = [&mut v.rot_x, &mut v.rot_z, &mut v.scale, &mut v.scale_z];
        for (field, slot) in fields.iter().zip(slots) {
            if field.trim().is_empty() {
                continue;
            }
            *slot = field.trim().parse().map_err(|_| {
                Error::invalid("view", format!("'{field}': expected a number in '{s}'"))
            })?;
        }
        v.validate()?;
        Ok(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// gnuplot's own matrices (graph3d.c's mat_rot_z then mat_rot_x, row vectors).
    fn gnuplot_screen(rx: f64, rz: f64, p: Point3) -> (f64, f64, f64) {
        let (sx, cx) = rx.to_radians().sin_cos();
        let (sz, cz) = rz.to_radians().sin_cos();
        let (x1, y1) = (p.x * cz + p.y * sz, -p.x * sz + p.y * cz);
        (x1, y1 * cx + p.z * sx, -y1 * sx + p.z * cx)
    }

    #[test]
    fn the_camera_reproduces_gnuplots_rotation() {
        for (rx, rz) in [
            (60.0, 30.0),
            (70.0, 45.0),
            (0.0, 0.0),
            (90.0, 0.0),
            (120.0, 250.0),
        ] {
            let gv = GnuplotView {
                rot_x: rx,
                rot_z: rz,
                ..Default::default()
            };
            let view = gv.view(Point3::ZERO, None).unwrap();
            for p in [Point3::X, Point3::Y, Point3::Z, Point3::new(0.3, -2.0, 1.5)] {
                let s = view.project(p).unwrap();
                let (x, y, w) = gnuplot_screen(rx, rz, p);
                assert!(
                    (s.x - x).abs() < 1e-12 && (s.y - y).abs() < 1e-12,
                    "{rx},{rz} {p}"
                );
                assert!((s.z + w).abs() < 1e-12, "depth grows away from the viewer");
            }
        }
        // Default view: x runs right and down, y right and up, z straight up.
        let v = GnuplotView::default().view(Point3::ZERO, None).unwrap();
        let (x, y, z) = (
            v.project(Point3::X).unwrap(),
            v.project(Point3::Y).unwrap(),
            v.project(Point3::Z).unwrap(),
        );
        assert!(x.x > 0.0 && x.y < 0.0 && y.x > 0.0 && y.y > 0.0);
        assert!(z.x.abs() < 1e-15 && z.y > 0.0);
    }

    #[test]
    fn parses_like_set_view() {
        let v: GnuplotView = "70,45".parse().unwrap();
        assert_eq!((v.rot_x, v.rot_z, v.scale), (70.0, 45.0, 1.0));
        let v: GnuplotView = ",,0.5".parse().unwrap();
        assert_eq!((v.rot_x, v.rot_z, v.scale), (60.0, 30.0, 0.5));
        assert!("200,0".parse::<GnuplotView>().is_err());
        assert!("60,x".parse::<GnuplotView>().is_err());
        assert!("60,30,0".parse::<GnuplotView>().is_err());
    }
}
