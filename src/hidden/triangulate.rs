//! Polygon triangulation by ear clipping, concave polygons included.
//!
//! The polygon is projected on the coordinate plane most perpendicular to its Newell normal and
//! ears are clipped there. Triangles come back as index triples into the polygon, wound like the
//! polygon. A self-intersecting polygon that has no ear left falls back to a fan of what remains,
//! so every face is always covered.

use crate::geom::{newell_normal, Point2, Point3, Vector3};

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
