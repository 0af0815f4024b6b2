//! The standard views of ISO 5456-2 and where first- and third-angle projection puts them.
//!
//! Every orthographic view looks along a model axis (z up, the front seen from −y), so that the
//! front and top views share the model's x and the front and side views its z: placed in one
//! column or one row at one scale, their projection lines line up. The views are the same in
//! both methods; only their places differ:
//!
//! | view   | seen from | first angle (European) | third angle (American) |
//! |--------|-----------|------------------------|------------------------|
//! | front  | −y        | centre                 | centre                 |
//! | top    | +z        | below the front        | above the front        |
//! | bottom | −z        | above                  | below                  |
//! | left   | −x        | right of the front     | left of the front      |
//! | right  | +x        | left                   | right                  |
//! | rear   | +y        | far right              | far right              |
//!
//! The isometric view goes in the free quadrant between the top (or bottom) and the side view.

use crate::error::{Error, Result};
use crate::geom::{Point3, Vector3};
use crate::view::{Camera, Projection, View, ViewPreset};
use std::fmt;

/// One of the views a sheet can show.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ViewName {
    /// From the front (−y), z up.
    Front,
    /// From above (+z), y up on paper.
    Top,
    /// From the left (−x), z up.
    Left,
    /// From the right (+x), z up.
    Right,
    /// From below (−z), y down on paper.
    Bottom,
    /// From the rear (+y), z up.
    Rear,
    /// Isometric, from (1, −1, 1).
    Iso,
}

impl ViewName {
    /// The names accepted by `--views` (`side` is the side view the method puts right of the
    /// front: left in first angle, right in third angle).
    pub const NAMES: &'static str = "front, top, left, right, bottom, rear, side, iso";

    fn parse(s: &str, method: Method) -> Result<Self> {
        Ok(match s.trim().to_ascii_lowercase().as_str() {
            "front" => ViewName::Front,
            "top" => ViewName::Top,
            "left" => ViewName::Left,
            "right" => ViewName::Right,
            "bottom" => ViewName::Bottom,
            "rear" | "back" => ViewName::Rear,
            "side" => match method {
                Method::First => ViewName::Left,
                Method::Third => ViewName::Right,
            },
            "iso" | "isometric" => ViewName::Iso,
            _ => {
                return Err(Error::invalid(
                    "views",
                    format!("'{}': unknown view; expected {}", s.trim(), Self::NAMES),
                ))
            }
        })
    }

    /// The direction toward the viewer and the up vector on paper.
    fn direction_and_up(self) -> (Vector3, Vector3) {
        match self {
            ViewName::Front => (-Vector3::Y, Vector3::Z),
            ViewName::Top => (Vector3::Z, Vector3::Y),
            ViewName::Left => (-Vector3::X, Vector3::Z),
            ViewName::Right => (Vector3::X, Vector3::Z),
            ViewName::Bottom => (-Vector3::Z, -Vector3::Y),
            ViewName::Rear => (Vector3::Y, Vector3::Z),
            ViewName::Iso => (Vector3::new(1.0, -1.0, 1.0), Vector3::Z),
        }
    }

    /// The parallel view of a model whose bounding box is `min..max`.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a non-finite box.
    pub fn view(self, min: Point3, max: Point3) -> Result<View> {
        if self == ViewName::Iso {
            return ViewPreset::Isometric.view(min, max);
        }
        if !(min.is_finite() && max.is_finite()) {
            return Err(Error::invalid("bounding box", "non-finite coordinates"));
        }
        let (dir, up) = self.direction_and_up();
        let radius = ((max - min).length() * 0.5).max(1e-9);
        let camera = Camera::new((min + max) * 0.5, dir, 3.0 * radius, up)?;
        View::new(camera, Projection::Orthographic)
    }

    /// Whether this is the pictorial (isometric) view.
    pub fn is_pictorial(self) -> bool {
        self == ViewName::Iso
    }
}

impl fmt::Display for ViewName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ViewName::Front => "front",
            ViewName::Top => "top",
            ViewName::Left => "left",
            ViewName::Right => "right",
            ViewName::Bottom => "bottom",
            ViewName::Rear => "rear",
            ViewName::Iso => "iso",
        })
    }
}

/// The projection method (ISO 5456-2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// First-angle projection (European default).
    #[default]
    First,
    /// Third-angle projection (American).
    Third,
}

crate::choice::choices!(Method, "method", [
    Method::First => "first": "ISO first-angle projection (European)",
    Method::Third => "third": "third-angle projection (American)",
]);

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Method::First => "first angle",
            Method::Third => "third angle",
        })
    }
}

/// Parses a comma-separated view list (`front,top,side,iso`).
///
/// # Errors
/// [`Error::Invalid`] for an empty list, an unknown name, or a view given twice (`side` counts
/// as the view it stands for).
pub fn parse_views(list: &str, method: Method) -> Result<Vec<ViewName>> {
    let mut out: Vec<ViewName> = Vec::new();
    for part in list.split(',') {
        if part.trim().is_empty() {
            return Err(Error::invalid(
                "views",
                format!(
                    "'{list}': an empty view name; expected a comma-separated list of {}",
                    ViewName::NAMES
                ),
            ));
        }
        let v = ViewName::parse(part, method)?;
        if out.contains(&v) {
            return Err(Error::invalid(
                "views",
                format!("'{list}': the {v} view is listed twice"),
            ));
        }
        out.push(v);
    }
    Ok(out)
}

/// The grid cell `(column, row)` of a view: column 0 and row 0 hold the front view, columns grow
/// to the right and rows downward. `side_column` and `plan_row` locate the free quadrant for
/// the isometric view.
pub fn cell(view: ViewName, method: Method, views: &[ViewName]) -> (i32, i32) {
    let sign = match method {
        Method::First => 1,
        Method::Third => -1,
    };
    let ortho = |v: ViewName| match v {
        ViewName::Front => (0, 0),
        ViewName::Top => (0, sign),
        ViewName::Bottom => (0, -sign),
        ViewName::Left => (sign, 0),
        ViewName::Right => (-sign, 0),
        ViewName::Rear => (2, 0),
        ViewName::Iso => (0, 0),
    };
    if view != ViewName::Iso {
        return ortho(view);
    }
    let side_column = views
        .iter()
        .map(|v| ortho(*v).0)
        .filter(|c| *c == 1 || *c == -1)
        .max()
        .unwrap_or(1);
    let plan_row = views
        .iter()
        .filter(|v| **v != ViewName::Iso)
        .map(|v| ortho(*v).1)
        .find(|r| *r != 0)
        .unwrap_or(1);
    (side_column, plan_row)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Screen (x, y) of a world point relative to the view's reference.
    fn screen(view: ViewName, p: Point3) -> (f64, f64) {
        let v = view.view(Point3::splat(-1.0), Point3::splat(1.0)).unwrap();
        let s = v.project(p).unwrap() - v.project(Point3::ZERO).unwrap();
        (s.x, s.y)
    }

    #[test]
    fn views_look_along_the_axes_the_right_way_round() {
        let (x, y, z) = (Point3::X, Point3::Y, Point3::Z);
        let near =
            |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12;
        assert!(near(screen(ViewName::Front, x), (1.0, 0.0)));
        assert!(near(screen(ViewName::Front, z), (0.0, 1.0)));
        assert!(near(screen(ViewName::Top, x), (1.0, 0.0)));
        assert!(
            near(screen(ViewName::Top, y), (0.0, 1.0)),
            "the rear at the top of the plan"
        );
        assert!(near(screen(ViewName::Bottom, x), (1.0, 0.0)));
        assert!(near(screen(ViewName::Bottom, y), (0.0, -1.0)));
        assert!(
            near(screen(ViewName::Left, y), (-1.0, 0.0)),
            "seen from the left, the front is on the right"
        );
        assert!(near(screen(ViewName::Left, z), (0.0, 1.0)));
        assert!(near(screen(ViewName::Right, y), (1.0, 0.0)));
        assert!(near(screen(ViewName::Rear, x), (-1.0, 0.0)));
    }

    #[test]
    fn first_and_third_angle_places() {
        let all = [
            ViewName::Front,
            ViewName::Top,
            ViewName::Left,
            ViewName::Iso,
        ];
        assert_eq!(cell(ViewName::Top, Method::First, &all), (0, 1), "below");
        assert_eq!(cell(ViewName::Top, Method::Third, &all), (0, -1), "above");
        assert_eq!(
            cell(ViewName::Left, Method::First, &all),
            (1, 0),
            "right of the front"
        );
        assert_eq!(cell(ViewName::Left, Method::Third, &all), (-1, 0));
        assert_eq!(
            cell(ViewName::Iso, Method::First, &all),
            (1, 1),
            "the free quadrant"
        );
        let third = parse_views("front,top,side,iso", Method::Third).unwrap();
        assert_eq!(third[2], ViewName::Right);
        assert_eq!(cell(ViewName::Iso, Method::Third, &third), (1, -1));
    }

    #[test]
    fn bad_view_lists() {
        let err = parse_views("front,toop", Method::First)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("'toop': unknown view") && err.contains("front, top"),
            "{err}"
        );
        let err = parse_views("front,left,side", Method::First)
            .unwrap_err()
            .to_string();
        assert!(err.contains("the left view is listed twice"), "{err}");
        assert!(parse_views("front,,top", Method::First).is_err());
        assert!(parse_views("", Method::First).is_err());
        assert!("second".parse::<Method>().is_err());
    }
}
