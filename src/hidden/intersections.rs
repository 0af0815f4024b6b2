//! Intersection lines of faces that pierce each other (`--intersections`).
//!
//! The seed's method cannot draw where two faces cut through each other. For every pair of
//! occluding triangles that overlap on screen and in depth and share no vertex, the segment common
//! to both is computed in screen space (projective, so it is the true intersection line seen in
//! the view) and returned as an edge belonging to both faces — it then takes part in hidden-line
//! removal like any other edge, and is never hidden by the two faces that make it.

use super::grid::Grid;
use super::{PreparedTriangle, ScreenEdge, ScreenTriangle, Tolerance};
use crate::geom::{Point3, Vector3};
use rayon::prelude::*;

/// The intersection segments of all pairs of triangles, in triangle order.
pub fn intersection_edges(triangles: &[ScreenTriangle], tol: &Tolerance) -> Vec<ScreenEdge> {
    let ids: Vec<u32> = (0..triangles.len() as u32)
        .filter(|&i| PreparedTriangle::new(triangles[i as usize].v, 0, tol).is_some())
        .collect();
    let prepared: Vec<PreparedTriangle> = ids
        .iter()
        .filter_map(|&i| PreparedTriangle::new(triangles[i as usize].v, i, tol))
        .collect();
    let grid = Grid::new(&prepared);
    let per_triangle: Vec<Vec<ScreenEdge>> = (0..prepared.len())
        .into_par_iter()
        .map(|k| {
            let t1 = &triangles[prepared[k].face as usize];
            let (lo, hi) = prepared[k].bounds();
            let mut candidates = Vec::new();
            grid.visit_box(
                lo,
                hi,
                |j| prepared[j as usize].bounds(),
                |j| {
                    if j as usize > k {
                        candidates.push(j);
                    }
                },
            );
            candidates.sort_unstable();
            candidates.dedup();
            candidates
                .into_iter()
                .filter_map(|j| {
                    let t2 = &triangles[prepared[j as usize].face as usize];
                    if t1.face == t2.face || shares_vertex(t1, t2) {
                        return None;
                    }
                    let (a, b) = triangle_intersection(t1, t2, tol)?;
                    Some(ScreenEdge {
                        a,
                        b,
                        faces: [t1.face, t2.face],
                    })
                })
                .collect()
        })
        .collect();
    per_triangle.into_iter().flatten().collect()
}

fn shares_vertex(a: &ScreenTriangle, b: &ScreenTriangle) -> bool {
    a.v.iter().any(|p| b.v.contains(p))
}

/// Where triangle `t` crosses the plane `n · p = d`: the parameter range along `dir` (through
/// `origin`) of the segment, or `None` when it does not cross.
fn crossing(
    t: &ScreenTriangle,
    n: Vector3,
    d: f64,
    origin: Point3,
    dir: Vector3,
    eps: f64,
) -> Option<(f64, f64)> {
    let s = t.v.map(|p| n.dot(p) - d);
    if s.iter().all(|&x| x > eps) || s.iter().all(|&x| x < -eps) {
        return None;
    }
    let mut ts = Vec::with_capacity(3);
    for k in 0..3 {
        let (p, q, sp, sq) = (t.v[k], t.v[(k + 1) % 3], s[k], s[(k + 1) % 3]);
        if (sp <= 0.0 && sq >= 0.0) || (sp >= 0.0 && sq <= 0.0) {
            let point = if sp == sq {
                p
            } else {
                p + (q - p) * (sp / (sp - sq))
            };
            ts.push((point - origin).dot(dir));
        }
    }
    let lo = ts.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ts.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (lo <= hi).then_some((lo, hi))
}

/// The segment common to two triangles, if they cross (coplanar triangles give none).
pub fn triangle_intersection(
    t1: &ScreenTriangle,
    t2: &ScreenTriangle,
    tol: &Tolerance,
) -> Option<(Point3, Point3)> {
    let n1 = (t1.v[1] - t1.v[0]).cross(t1.v[2] - t1.v[0]);
    let n2 = (t2.v[1] - t2.v[0]).cross(t2.v[2] - t2.v[0]);
    let dir = n1.cross(n2);
    let scale = n1.length() * n2.length();
    if dir.length() <= 1e-12 * scale {
        return None; // parallel or coplanar
    }
    let dir = dir.normalize();
    let (d1, d2) = (n1.dot(t1.v[0]), n2.dot(t2.v[0]));
    // A point on the common line: solve n1·p = d1, n2·p = d2 with p in the span of n1, n2.
    let n1xn2 = n1.cross(n2);
    let origin = (n2.cross(n1xn2) * d1 + n1xn2.cross(n1) * d2) / n1xn2.length_squared();
    let eps1 = tol.depth * n2.length();
    let eps2 = tol.depth * n1.length();
    let (a0, a1) = crossing(t1, n2, d2, origin, dir, eps1)?;
    let (b0, b1) = crossing(t2, n1, d1, origin, dir, eps2)?;
    let (lo, hi) = (a0.max(b0), a1.min(b1));
    (hi - lo > tol.merge).then(|| (origin + dir * lo, origin + dir * hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri(a: [f64; 3], b: [f64; 3], c: [f64; 3], face: u32) -> ScreenTriangle {
        ScreenTriangle {
            v: [a, b, c].map(Point3::from_array),
            face,
        }
    }

    #[test]
    fn two_piercing_triangles_meet_along_a_segment() {
        let tol = Tolerance::for_scene(10.0, 10.0);
        // The fixture `piercing.geo` (planes y = 0 and x = 2), seen through an affine map so that
        // neither triangle is edge-on on screen. Affine maps keep the intersection's end points.
        let m = |p: [f64; 3]| [p[0] + 0.3 * p[1], p[1] + 0.2 * p[2], p[2] + 0.1 * p[0]];
        let t1 = tri(
            m([0.0, 0.0, 0.0]),
            m([4.0, 0.0, 0.0]),
            m([2.0, 0.0, 3.0]),
            0,
        );
        let t2 = tri(
            m([2.0, -2.0, 1.0]),
            m([2.0, 2.0, 1.0]),
            m([2.0, 0.0, 4.0]),
            1,
        );
        let (a, b) = triangle_intersection(&t1, &t2, &tol).unwrap();
        let (e1, e2) = (
            Point3::from_array(m([2.0, 0.0, 1.0])),
            Point3::from_array(m([2.0, 0.0, 3.0])),
        );
        let (lo, hi) = if (a - e1).length() < (b - e1).length() {
            (a, b)
        } else {
            (b, a)
        };
        assert!(
            (lo - e1).length() < 1e-12 && (hi - e2).length() < 1e-12,
            "{lo} {hi}"
        );
        let edges = intersection_edges(&[t1, t2], &tol);
        assert_eq!(edges.len(), 1);
        assert_eq!(edges[0].faces, [0, 1]);
    }

    #[test]
    fn separate_and_coplanar_triangles_do_not_meet() {
        let tol = Tolerance::for_scene(10.0, 10.0);
        let t1 = tri([0.0, 0.0, 0.0], [4.0, 0.0, 0.0], [2.0, 3.0, 0.0], 0);
        let t2 = tri([0.0, 0.0, 1.0], [4.0, 0.0, 1.0], [2.0, 3.0, 1.0], 1);
        assert!(triangle_intersection(&t1, &t2, &tol).is_none(), "parallel");
        let t3 = tri([1.0, 0.5, 0.0], [5.0, 0.5, 0.0], [3.0, 3.5, 0.0], 2);
        assert!(triangle_intersection(&t1, &t3, &tol).is_none(), "coplanar");
        let t4 = tri([10.0, -1.0, -1.0], [10.0, 1.0, -1.0], [10.0, 0.0, 1.0], 3);
        assert!(
            triangle_intersection(&t1, &t4, &tol).is_none(),
            "plane crossed outside the triangle"
        );
    }
}
