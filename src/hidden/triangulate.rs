//! Polygon triangulation by ear clipping, concave polygons included.
//!
//! The polygon is projected on the coordinate plane most perpendicular to its Newell normal and
//! ears are clipped there. Triangles come back as index triples into the polygon, wound like the
//! polygon. A self-intersecting polygon that has no ear left falls back to a fan of what remains,
//! so every face is always covered. A convex polygon (the common big face: a disc, a cylinder's
//! cap) skips the quadratic ear search: ears of every other vertex are cut round after round, in
//! linear time, which also keeps the triangles compact — a fan's long slivers would all cross the
//! middle of the face and crowd the hidden-line index.

use crate::geom::{newell_normal, Point2, Point3, Vector3};

/// Polygons with more vertices take the linear path when convex; smaller ones keep the ear
/// search (cheap for them, and the triangles that existing drawings were made from).
const LARGE_POLYGON: usize = 32;

/// Triangulates a simple polygon (convex or not). Returns index triples into `polygon`.
pub fn triangulate(polygon: &[Point3]) -> Vec<[usize; 3]> {
    let n = polygon.len();
    if n < 3 {
        return Vec::new();
    }
    if n == 3 {
        return vec![[0, 1, 2]];
    }
    let normal = newell_normal(polygon.iter().copied());
    let flat: Vec<Point2> = polygon.iter().map(|p| drop_axis(*p, normal)).collect();
    // Orientation of the flattened polygon: make it counter-clockwise for the ear test.
    let area: f64 = (0..n).map(|i| flat[i].perp_dot(flat[(i + 1) % n])).sum();
    let ccw = area >= 0.0;
    if n > LARGE_POLYGON && is_convex(&flat, ccw) {
        return alternate_ears(n);
    }
    let mut remaining: Vec<usize> = (0..n).collect();
    let mut out = Vec::with_capacity(n - 2);
    let mut guard = 0;
    while remaining.len() > 3 && guard < 2 * n * n {
        guard += 1;
        let m = remaining.len();
        let mut clipped = false;
        for k in 0..m {
            let (ip, ic, inx) = (
                remaining[(k + m - 1) % m],
                remaining[k],
                remaining[(k + 1) % m],
            );
            if is_ear(&flat, &remaining, ip, ic, inx, ccw) {
                out.push([ip, ic, inx]);
                remaining.remove(k);
                clipped = true;
                break;
            }
        }
        if !clipped {
            break;
        }
    }
    // What is left (a triangle, or a degenerate/self-intersecting rest) becomes a fan.
    for k in 1..remaining.len().saturating_sub(1) {
        out.push([remaining[0], remaining[k], remaining[k + 1]]);
    }
    out
}

/// Whether the flattened polygon turns the same way at every vertex and winds once round.
fn is_convex(flat: &[Point2], ccw: bool) -> bool {
    let n = flat.len();
    let mut turning = 0.0;
    for i in 0..n {
        let (a, b, c) = (flat[i], flat[(i + 1) % n], flat[(i + 2) % n]);
        let (u, v) = (b - a, c - b);
        let turn = u.perp_dot(v);
        if (ccw && turn < 0.0) || (!ccw && turn > 0.0) {
            return false;
        }
        turning += turn.atan2(u.dot(v));
    }
    (turning.abs() - std::f64::consts::TAU).abs() < 1e-3
}

/// A convex polygon of `n` vertices cut into `n − 2` triangles: every round cuts the ears at
/// every other vertex of what is left, halving it.
fn alternate_ears(n: usize) -> Vec<[usize; 3]> {
    let mut ring: Vec<usize> = (0..n).collect();
    let mut out = Vec::with_capacity(n - 2);
    while ring.len() > 3 {
        let m = ring.len();
        let mut kept = Vec::with_capacity(m / 2 + 1);
        for i in (0..m).step_by(2) {
            kept.push(ring[i]);
            if i + 1 < m {
                out.push([ring[i], ring[i + 1], ring[(i + 2) % m]]);
            }
        }
        ring = kept;
    }
    if ring.len() == 3 {
        out.push([ring[0], ring[1], ring[2]]);
    }
    out
}

fn is_ear(
    flat: &[Point2],
    remaining: &[usize],
    ip: usize,
    ic: usize,
    inx: usize,
    ccw: bool,
) -> bool {
    let (a, b, c) = (flat[ip], flat[ic], flat[inx]);
    let turn = (b - a).perp_dot(c - b);
    let convex = if ccw { turn > 0.0 } else { turn < 0.0 };
    if !convex {
        return false;
    }
    remaining
        .iter()
        .filter(|&&j| j != ip && j != ic && j != inx)
        .all(|&j| !inside_or_on(flat[j], a, b, c) || flat[j] == a || flat[j] == b || flat[j] == c)
}

fn inside_or_on(p: Point2, a: Point2, b: Point2, c: Point2) -> bool {
    let d1 = (b - a).perp_dot(p - a);
    let d2 = (c - b).perp_dot(p - b);
    let d3 = (a - c).perp_dot(p - c);
    let has_neg = d1 < 0.0 || d2 < 0.0 || d3 < 0.0;
    let has_pos = d1 > 0.0 || d2 > 0.0 || d3 > 0.0;
    !(has_neg && has_pos)
}

fn drop_axis(p: Point3, normal: Vector3) -> Point2 {
    let a = normal.abs();
    if a.z >= a.x && a.z >= a.y {
        Point2::new(p.x, p.y)
    } else if a.x >= a.y {
        Point2::new(p.y, p.z)
    } else {
        Point2::new(p.z, p.x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(poly: &[Point3], tris: &[[usize; 3]]) -> f64 {
        tris.iter()
            .map(|t| {
                (poly[t[1]] - poly[t[0]])
                    .cross(poly[t[2]] - poly[t[0]])
                    .length()
                    / 2.0
            })
            .sum()
    }

    #[test]
    fn concave_l_shape_is_covered_exactly() {
        let l: Vec<Point3> = [
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, 2.0),
            (0.0, 2.0),
        ]
        .iter()
        .map(|&(x, y)| Point3::new(x, y, 0.0))
        .collect();
        let tris = triangulate(&l);
        assert_eq!(tris.len(), 4);
        assert!(
            (area(&l, &tris) - 3.0).abs() < 1e-12,
            "no triangle outside the L"
        );
        let mut rev = l.clone();
        rev.reverse();
        assert!(
            (area(&rev, &triangulate(&rev)) - 3.0).abs() < 1e-12,
            "either winding"
        );
    }

    #[test]
    fn large_convex_polygons_are_cut_in_linear_time_into_compact_triangles() {
        for n in [33, 34, 100, 65_536] {
            let disc: Vec<Point3> = (0..n)
                .map(|k| {
                    let a = k as f64 / n as f64 * std::f64::consts::TAU;
                    Point3::new(a.cos(), a.sin(), 0.0)
                })
                .collect();
            let tris = triangulate(&disc);
            assert_eq!(tris.len(), n - 2);
            let exact = 0.5 * n as f64 * (std::f64::consts::TAU / n as f64).sin();
            assert!(
                (area(&disc, &tris) - exact).abs() < 1e-9,
                "{n}: covered once"
            );
            // Wound like the polygon (counter-clockwise seen from +z).
            assert!(tris
                .iter()
                .all(|t| { (disc[t[1]] - disc[t[0]]).cross(disc[t[2]] - disc[t[0]]).z > 0.0 }));
        }
        // A star is not convex: the ear search handles it.
        let star: Vec<Point3> = (0..40)
            .map(|k| {
                let a = k as f64 / 40.0 * std::f64::consts::TAU;
                let r = if k % 2 == 0 { 1.0 } else { 0.5 };
                Point3::new(r * a.cos(), r * a.sin(), 0.0)
            })
            .collect();
        let tris = triangulate(&star);
        assert_eq!(tris.len(), 38);
        let exact: f64 = (0..40)
            .map(|k| {
                let (p, q) = (star[k], star[(k + 1) % 40]);
                0.5 * (p.x * q.y - q.x * p.y)
            })
            .sum();
        assert!((area(&star, &tris) - exact).abs() < 1e-9);
    }

    #[test]
    fn vertical_polygons_and_triangles() {
        let quad = [
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
            Point3::new(0.0, 1.0, 1.0),
            Point3::new(0.0, 0.0, 1.0),
        ];
        assert!((area(&quad, &triangulate(&quad)) - 1.0).abs() < 1e-12);
        assert_eq!(triangulate(&quad[..3]), vec![[0, 1, 2]]);
        assert!(triangulate(&quad[..2]).is_empty());
    }
}
