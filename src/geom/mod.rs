//! Geometry of the seed: points, lines, segments, planes and the 2D and 3D transforms.
//!
//! Points are glam's f64 vectors ([`Point2`] = `DVec2`, [`Point3`] = `DVec3`).
//!
//! **Matrix convention.** The seed writes points as row vectors, `p' = p·M`. Inside trazo every
//! matrix is glam's column-vector form, `p' = M·p`, which is the transpose of the seed's matrix.
//! [`Transform2::seed_matrix`] and [`Transform3::seed_matrix`] return the seed's (row-vector)
//! layout so that tests compare against the text's matrices entry by entry. Composition reads in
//! the order the operations happen: `a.then(b)` applies `a` first.

pub mod clip;
mod coords;
mod line2;
mod plane;
mod transform2;
mod transform3;

pub use coords::CurvePoint;
pub use line2::{intersect_slope_intercept, slopes_perpendicular, Line2, Segment2};
pub use plane::Plane;
pub use transform2::{mat_mul, Transform2};
pub use transform3::{rodrigues, Transform3};

/// A point in the plane.
pub type Point2 = glam::DVec2;
/// A point in space.
pub type Point3 = glam::DVec3;
/// A displacement in the plane (the seed's vector `[Dx, Dy]`).
pub type Vector2 = glam::DVec2;
/// A displacement in space.
pub type Vector3 = glam::DVec3;

/// Relative tolerance used for "is this zero?" decisions on values of order `scale`.
pub(crate) fn near_zero(value: f64, scale: f64) -> bool {
    value.abs() <= 1e-12 * scale.abs().max(f64::MIN_POSITIVE)
}

/// The (unnormalised) normal of a polygon by Newell's method: robust for non-planar and
/// non-convex polygons, pointing toward the side from which the polygon runs counter-clockwise;
/// twice the polygon's area long for a planar one. Zero for fewer than three points.
pub fn newell_normal(polygon: impl IntoIterator<Item = Point3>) -> Vector3 {
    let mut points = polygon.into_iter();
    let Some(first) = points.next() else {
        return Vector3::ZERO;
    };
    let mut n = Vector3::ZERO;
    let mut a = first;
    for b in points.chain(std::iter::once(first)) {
        n += Vector3::new(
            (a.y - b.y) * (a.z + b.z),
            (a.z - b.z) * (a.x + b.x),
            (a.x - b.x) * (a.y + b.y),
        );
        a = b;
    }
    n
}
