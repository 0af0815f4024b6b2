//! Back-face culling as the seed describes it (ELIMINACIÓN DE CARAS OCULTAS).
//!
//! The face normal comes from the cross product of the two sides that meet at a **convex**
//! vertex, found as an extreme vertex of the polygon (the seed: "el punto que está más a la
//! derecha o más a la izquierda o más arriba"); when its neighbours are collinear with it the next
//! vertex is tried, and a polygon whose vertices are all collinear is only a line and is dropped.
//! The sign of the dot product of that normal with the direction toward the viewer (the
//! projection direction for parallel views, the face-to-eye vector for perspective) decides.
//!
//! The seed builds its faces clockwise seen from outside, where this cross product points into
//! the material and a negative dot product means visible. trazo states the winding per model
//! ([`Winding`]) and turns the cross product into the outward normal, so a face is front-facing
//! when `outward · toward_viewer > 0` — the same test with the sign made explicit.

use crate::geom::{Point3, Vector3};
use crate::model::Winding;

/// The face's outward normal from the seed's convex-vertex cross product, or `None` when the
/// face is only a line (all vertices collinear).
pub fn outward_normal(face: &[Point3], winding: Winding) -> Option<Vector3> {
    let n = face.len();
    if n < 3 {
        return None;
    }
    // Extreme vertex: the largest x (ties: largest y, then z). It is always convex.
    let start = (0..n)
        .max_by(|&i, &j| {
            let (a, b) = (face[i], face[j]);
            a.x.total_cmp(&b.x)
                .then(a.y.total_cmp(&b.y))
                .then(a.z.total_cmp(&b.z))
        })
        .unwrap_or(0);
    let scale = face
        .iter()
        .map(|p| (*p - face[0]).length())
        .fold(0.0, f64::max);
    for k in 0..n {
        let i = (start + k) % n;
        let (prev, cur, next) = (face[(i + n - 1) % n], face[i], face[(i + 1) % n]);
        // Sides P = cur → next and Q = cur → prev.
        let cross = (next - cur).cross(prev - cur);
        if cross.length() > 1e-12 * scale * scale {
            // P × Q at a convex vertex points toward the side from which the polygon runs
            // counter-clockwise: inward for the seed's clockwise faces (the seed's "hacia afuera
            // desde la cara oculta"), outward for counter-clockwise ones.
            let cross = if k == 0 {
                cross
            } else {
                orient_like_area(face, cross)
            };
            return Some(match winding {
                Winding::Clockwise => -cross,
                Winding::CounterClockwise => cross,
            });
        }
    }
    None
}

/// A vertex reached after skipping collinear neighbours may be reflex; align its cross product
/// with the polygon's own (Newell) orientation so the sign stays right.
fn orient_like_area(face: &[Point3], cross: Vector3) -> Vector3 {
    let newell = crate::geom::newell_normal(face.iter().copied());
    // Newell's normal, like the convex-vertex cross product, points toward the side from which
    // the face runs counter-clockwise.
    if cross.dot(newell) < 0.0 {
        -cross
    } else {
        cross
    }
}

/// Whether a face is seen from its front side. `toward_viewer` points from the face to the viewer.
/// Faces that are only a line are reported as not front-facing (they are dropped).
pub fn is_front_facing(face: &[Point3], winding: Winding, toward_viewer: Vector3) -> bool {
    outward_normal(face, winding).is_some_and(|n| n.dot(toward_viewer) > 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The square z = 0 listed clockwise when seen from +z.
    fn clockwise_from_above() -> Vec<Point3> {
        vec![
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(1.0, 1.0, 0.0),
            Point3::new(1.0, 0.0, 0.0),
        ]
    }

    #[test]
    fn both_windings() {
        let face = clockwise_from_above();
        let up = Vector3::Z;
        assert!(
            is_front_facing(&face, Winding::Clockwise, up),
            "seed convention, seen from above"
        );
        assert!(!is_front_facing(&face, Winding::Clockwise, -up));
        assert!(!is_front_facing(&face, Winding::CounterClockwise, up));
        let mut rev = face.clone();
        rev.reverse();
        assert!(is_front_facing(&rev, Winding::CounterClockwise, up));
    }

    #[test]
    fn concave_face_with_collinear_vertices() {
        // An L seen from above, counter-clockwise, with a collinear vertex at the extreme corner.
        let l: Vec<Point3> = [
            (2.0, 0.0),
            (2.0, 0.5),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, 2.0),
            (0.0, 2.0),
            (0.0, 0.0),
        ]
        .iter()
        .map(|&(x, y)| Point3::new(x, y, 3.0))
        .collect();
        let n = outward_normal(&l, Winding::CounterClockwise).unwrap();
        assert!(n.z > 0.0 && n.x.abs() < 1e-12 && n.y.abs() < 1e-12);
    }

    #[test]
    fn a_face_that_is_only_a_line_is_dropped() {
        let line = [Point3::ZERO, Point3::X, Point3::new(2.0, 0.0, 0.0)];
        assert!(outward_normal(&line, Winding::Clockwise).is_none());
        assert!(!is_front_facing(&line, Winding::Clockwise, Vector3::Z));
    }
}
