//! Named views: orthographic front/top/side, the axonometric and oblique views of technical
//! drawing, and 1-, 2- and 3-point perspective of a box.

use super::{Camera, Projection, View};
use crate::error::{Error, Result};
use crate::geom::{Point3, Vector3};
use std::fmt;
use std::str::FromStr;

/// A named view, fitted to a model's bounding box by [`ViewPreset::view`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ViewPreset {
    /// From −y: x right, z up.
    Front,
    /// From +z: x right, y up.
    Top,
    /// From +x (right side): y right, z up.
    Side,
    /// Axonometric, all three axes foreshortened alike (from (1, −1, 1)).
    Isometric,
    /// Axonometric, x and z foreshortened alike and y to half of them (the DIN/ISO 5456-3
    /// dimetric 1 : ½ : 1), from (1, −√7, 1)/3.
    Dimetric,
    /// Axonometric, the three axes foreshortened differently.
    Trimetric,
    /// Oblique on the front plane, receding axis at full length, 45°.
    Cavalier,
    /// Oblique on the front plane, receding axis at half length, 45°.
    Cabinet,
    /// Three-point perspective (no box edge parallel to the view plane).
    Perspective,
    /// One-point perspective (the front face parallel to the view plane).
    Perspective1,
    /// Two-point perspective (vertical edges parallel to the view plane).
    Perspective2,
}

impl ViewPreset {
    /// All presets with their command-line names.
    pub const ALL: &'static [(&'static str, ViewPreset)] = &[
        ("front", ViewPreset::Front),
        ("top", ViewPreset::Top),
        ("side", ViewPreset::Side),
        ("isometric", ViewPreset::Isometric),
        ("dimetric", ViewPreset::Dimetric),
        ("trimetric", ViewPreset::Trimetric),
        ("cavalier", ViewPreset::Cavalier),
        ("cabinet", ViewPreset::Cabinet),
        ("perspective", ViewPreset::Perspective),
        ("perspective1", ViewPreset::Perspective1),
        ("perspective2", ViewPreset::Perspective2),
        ("perspective3", ViewPreset::Perspective),
    ];

    /// Direction from the scene toward the viewer, and the up vector.
    fn direction_and_up(self) -> (Vector3, Vector3) {
        match self {
            ViewPreset::Front
            | ViewPreset::Cavalier
            | ViewPreset::Cabinet
            | ViewPreset::Perspective1 => (Vector3::new(0.0, -1.0, 0.0), Vector3::Z),
            ViewPreset::Top => (Vector3::Z, Vector3::Y),
            ViewPreset::Side => (Vector3::X, Vector3::Z),
            ViewPreset::Isometric => (Vector3::new(1.0, -1.0, 1.0), Vector3::Z),
            ViewPreset::Dimetric => (Vector3::new(1.0, -(7.0f64).sqrt(), 1.0), Vector3::Z),
            ViewPreset::Trimetric => (Vector3::new(0.55, -0.75, 0.37), Vector3::Z),
            ViewPreset::Perspective2 => (Vector3::new(0.6, -1.0, 0.0), Vector3::Z),
            ViewPreset::Perspective => (Vector3::new(0.8, -1.0, 0.7), Vector3::Z),
        }
    }

    /// The view for a scene whose bounding box is `min..max`: looking at the box centre, and for
    /// perspective from three bounding radii away. The one- and two-point presets shift the
    /// reference point (not the direction) so that the top and a side of a box show.
    pub fn view(self, min: Point3, max: Point3) -> Result<View> {
        if !(min.is_finite() && max.is_finite()) {
            return Err(Error::invalid("bounding box", "non-finite coordinates"));
        }
        let centre = (min + max) * 0.5;
        let radius = ((max - min).length() * 0.5).max(1e-9);
        let (dir, up) = self.direction_and_up();
        let mut reference = centre;
        match self {
            ViewPreset::Perspective1 => reference += Vector3::new(0.3 * radius, 0.0, 0.35 * radius),
            ViewPreset::Perspective2 => reference += Vector3::new(0.0, 0.0, 0.45 * radius),
            _ => {}
        }
        let distance = 3.0 * radius;
        let camera = Camera::new(reference, dir, distance, up)?;
        let projection = match self {
            ViewPreset::Cavalier => Projection::cavalier(std::f64::consts::FRAC_PI_4),
            ViewPreset::Cabinet => Projection::cabinet(std::f64::consts::FRAC_PI_4),
            ViewPreset::Perspective | ViewPreset::Perspective1 | ViewPreset::Perspective2 => {
                Projection::Perspective
            }
            _ => Projection::Orthographic,
        };
        View::new(camera, projection)
    }
}

impl FromStr for ViewPreset {
    type Err = Error;

    fn from_str(s: &str) -> Result<Self> {
        let lower = s.to_ascii_lowercase();
        Self::ALL
            .iter()
            .find(|(n, _)| *n == lower)
            .map(|(_, v)| *v)
            .ok_or_else(|| {
                let names: Vec<&str> = Self::ALL.iter().map(|(n, _)| *n).collect();
                Error::invalid(
                    "view",
                    format!("'{s}': expected one of {}", names.join(", ")),
                )
            })
    }
}

/// A command line lists the presets with their help (`perspective3` is an alias of
/// `perspective`).
impl crate::choice::Choice for ViewPreset {
    fn choices() -> &'static [(Self, &'static str, &'static str)] {
        &[
            (
                ViewPreset::Front,
                "front",
                "Orthographic from -y: x right, z up",
            ),
            (
                ViewPreset::Top,
                "top",
                "Orthographic from +z: x right, y up",
            ),
            (
                ViewPreset::Side,
                "side",
                "Orthographic from +x: y right, z up",
            ),
            (
                ViewPreset::Isometric,
                "isometric",
                "Axonometric, the three axes alike",
            ),
            (
                ViewPreset::Dimetric,
                "dimetric",
                "Axonometric 1 : 1/2 : 1 (ISO 5456-3)",
            ),
            (
                ViewPreset::Trimetric,
                "trimetric",
                "Axonometric, the three axes unlike",
            ),
            (
                ViewPreset::Cavalier,
                "cavalier",
                "Oblique, receding axis full length, 45°",
            ),
            (
                ViewPreset::Cabinet,
                "cabinet",
                "Oblique, receding axis half length, 45°",
            ),
            (
                ViewPreset::Perspective,
                "perspective",
                "Three-point perspective",
            ),
            (
                ViewPreset::Perspective1,
                "perspective1",
                "One-point perspective",
            ),
            (
                ViewPreset::Perspective2,
                "perspective2",
                "Two-point perspective",
            ),
            (
                ViewPreset::Perspective,
                "perspective3",
                "Three-point perspective",
            ),
        ]
    }
}

impl fmt::Display for ViewPreset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = Self::ALL
            .iter()
            .find(|(_, v)| v == self)
            .map_or("?", |(n, _)| n);
        f.write_str(name)
    }
}
