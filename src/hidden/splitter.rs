//! The exact hidden-line splitter: the part of an edge that one triangle hides, and the union of
//! those parts over every triangle.
//!
//! Everything happens in screen space `(x, y, depth)`, where the projection is projective, so
//! edges are straight and triangles planar there (see [`crate::view`]). For an edge `A + t·(B − A)`
//! and a triangle:
//!
//! 1. the edge is clipped, in 2D, to the **closed** triangle — exactly at each side it crosses; an
//!    edge within [`Tolerance::inside`] of a side's line over its whole length counts as on it —
//!    which gives one interval `[t0, t1]` (the seed's three cases:
//!    both ends inside, one inside, both outside and crossing). The boundary counts, so an edge
//!    lying exactly behind another face's side (the back edges of a cube seen face-on) is hidden;
//!    an edge along a side *in* the triangle's plane is not (step 2);
//! 2. on that interval the depth difference `f(t) = depth_edge(t) − depth_plane(t)` is linear in
//!    `t` (both are affine along a screen-space line), so the hidden part — where the edge lies
//!    behind the triangle's plane by more than [`Tolerance::depth`] — is again one interval, cut at
//!    `f = 0` when the edge pierces the plane.
//!
//! Because the test is made point by point against each triangle's plane, faces that pierce each
//! other and cyclic overlaps (which the seed says its method cannot handle) come out right, and an
//! edge lying in a triangle's plane (`f ≈ 0`: a shared side, a T-junction, a box standing on a
//! floor) is not hidden by it.

use crate::geom::{Point2, Point3};

/// Tolerances of the splitter, scaled to the scene (never absolute epsilons: a fine mesh would
/// lose its lines).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Screen distance by which a triangle is grown for the inside test (its boundary counts).
    pub inside: f64,
    /// Depth difference below which an edge is taken to lie in a triangle's plane.
    pub depth: f64,
    /// Screen length: hidden parts separated by less are merged, visible pieces shorter are dropped.
    pub merge: f64,
}

impl Tolerance {
    /// Tolerances for a scene whose screen extent has diagonal `extent` and whose depths span
    /// `depth_range`.
    pub fn for_scene(extent: f64, depth_range: f64) -> Self {
        let extent = if extent.is_finite() && extent > 0.0 {
            extent
        } else {
            1.0
        };
        let depth_range = if depth_range.is_finite() && depth_range > 0.0 {
            depth_range
        } else {
            extent
        };
        Self {
            inside: 1e-10 * extent,
            depth: 1e-9 * depth_range,
            merge: 1e-7 * extent,
        }
    }
}

/// A projected triangle prepared for the interval test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreparedTriangle {
    /// Screen vertices in counter-clockwise 2D order.
    pub p: [Point2; 3],
    /// Their depths.
    pub depth: [f64; 3],
    /// Twice the 2D area (positive).
    pub area2: f64,
    /// Smallest depth of the three vertices.
    pub min_depth: f64,
    /// The face it comes from (an edge is never hidden by its own faces).
    pub face: u32,
}

impl PreparedTriangle {
    /// A placeholder that hides nothing (no area), for a triangle seen edge-on; the grid leaves
    /// it out.
    pub const EMPTY: Self = Self {
        p: [Point2::ZERO; 3],
        depth: [0.0; 3],
        area2: 0.0,
        min_depth: f64::INFINITY,
        face: u32::MAX,
    };

    /// Whether this is [`PreparedTriangle::EMPTY`] (a real one has a positive area).
    pub fn is_empty(&self) -> bool {
        self.area2 == 0.0
    }

    /// Prepares a screen triangle; `None` when it is seen edge-on (no 2D area: it hides nothing).
    pub fn new(v: [Point3; 3], face: u32, tol: &Tolerance) -> Option<Self> {
        let mut p = [v[0].truncate(), v[1].truncate(), v[2].truncate()];
        let mut depth = [v[0].z, v[1].z, v[2].z];
        let mut area2 = (p[1] - p[0]).perp_dot(p[2] - p[0]);
        if area2 < 0.0 {
            p.swap(1, 2);
            depth.swap(1, 2);
            area2 = -area2;
        }
        let longest = (p[1] - p[0])
            .length()
            .max((p[2] - p[1]).length())
            .max((p[0] - p[2]).length());
        if area2.is_nan() || area2 <= 2.0 * tol.inside * longest || !area2.is_finite() {
            return None;
        }
        let min_depth = depth[0].min(depth[1]).min(depth[2]);
        Some(Self {
            p,
            depth,
            area2,
            min_depth,
            face,
        })
    }

    /// 2D bounding box.
    pub fn bounds(&self) -> (Point2, Point2) {
        (
            self.p[0].min(self.p[1]).min(self.p[2]),
            self.p[0].max(self.p[1]).max(self.p[2]),
        )
    }
}

/// The parameter interval of the edge `a → b` (screen points) that `tri` hides, if any.
pub fn hidden_interval(
    a: Point3,
    b: Point3,
    tri: &PreparedTriangle,
    tol: &Tolerance,
) -> Option<(f64, f64)> {
    let a2 = a.truncate();
    let d2 = b.truncate() - a2;
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    // Signed distances (times side length) of the edge's end points from each side, un-shrunk:
    // g_k(t) = g0[k] + t·gd[k]. Side k runs from p[k] to p[k+1] and is opposite vertex k+2.
    let mut g0 = [0.0; 3];
    let mut gd = [0.0; 3];
    let mut clip_to_side = |k: usize, s: Point2, e: Point2| -> Option<()> {
        let side = e - s;
        g0[k] = side.perp_dot(a2 - s);
        gd[k] = side.perp_dot(d2);
        let need = tol.inside * side.length();
        let (ga, gb) = (g0[k], g0[k] + gd[k]);
        if ga >= -need && gb >= -need {
            return Some(()); // the whole edge is inside this side's half-plane, or on its line
        }
        if ga < -need && gb < -need {
            return None; // wholly outside
        }
        // A real crossing: cut exactly where the edge meets the side's line.
        let t = -g0[k] / gd[k];
        if gd[k] > 0.0 {
            lo = lo.max(t);
        } else {
            hi = hi.min(t);
        }
        if lo >= hi {
            None
        } else {
            Some(())
        }
    };
    // Unrolled by hand: the sides in turn, each able to end the test.
    let [p0, p1, p2] = tri.p;
    clip_to_side(0, p0, p1)?;
    clip_to_side(1, p1, p2)?;
    clip_to_side(2, p2, p0)?;
    // Depth difference at the interval's ends: edge depth minus the triangle's plane depth there.
    // Barycentric weight of vertex k+2 is g_k / area2.
    let weight = |k: usize, t: f64| (g0[k] + t * gd[k]) / tri.area2;
    let f = |t: f64| {
        let [z0, z1, z2] = tri.depth;
        let plane = weight(0, t) * z2 + weight(1, t) * z0 + weight(2, t) * z1;
        (a.z + t * (b.z - a.z)) - plane
    };
    let (f_lo, f_hi) = (f(lo), f(hi));
    let eps = tol.depth;
    match (f_lo > eps, f_hi > eps) {
        (true, true) => Some((lo, hi)),
        (false, false) => None,
        (lo_hidden, _) => {
            // Cut where the edge pierces the plane (f = 0); eps only decides which side is hidden.
            let t = lo + (0.0 - f_lo) / (f_hi - f_lo) * (hi - lo);
            let t = t.clamp(lo, hi);
            if lo_hidden {
                (t > lo).then_some((lo, t))
            } else {
                (t < hi).then_some((t, hi))
            }
        }
    }
}

/// [`append_visible`] into a new vector.
#[cfg(test)]
pub fn visible_from_hidden(mut hidden: Vec<(f64, f64)>, merge_t: f64) -> Vec<(f64, f64)> {
    let mut visible = Vec::new();
    append_visible(&mut hidden, merge_t, &mut visible);
    visible
}

/// The complement in `[0, 1]` of a set of hidden intervals, appended to `visible`: the visible
/// pieces, maximal (pieces that touch are one piece). Hidden intervals closer than `merge_t` are
/// joined first (in place: `hidden` comes back sorted and joined); what is left hidden but
/// shorter than `merge_t` (a sliver where an edge grazes a neighbour's corner) is ignored;
/// visible pieces shorter than `merge_t` are dropped.
pub(crate) fn append_visible(
    hidden: &mut Vec<(f64, f64)>,
    merge_t: f64,
    visible: &mut Vec<(f64, f64)>,
) {
    hidden.sort_unstable_by(|x, y| x.0.total_cmp(&y.0).then(x.1.total_cmp(&y.1)));
    // Join in place: `hidden[..joined]` holds the joined intervals so far.
    let mut joined = 0;
    for k in 0..hidden.len() {
        let (s, e) = hidden[k];
        if joined > 0 && s <= hidden[joined - 1].1 + merge_t {
            let last = &mut hidden[joined - 1];
            last.1 = last.1.max(e);
        } else {
            hidden[joined] = (s, e);
            joined += 1;
        }
    }
    hidden.truncate(joined);
    let mut cursor = 0.0f64;
    for &(s, e) in hidden.iter().filter(|(s, e)| e - s >= merge_t) {
        if s > cursor + merge_t {
            visible.push((cursor, s));
        }
        cursor = cursor.max(e);
    }
    if cursor < 1.0 - merge_t {
        visible.push((cursor, 1.0));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tol() -> Tolerance {
        Tolerance::for_scene(10.0, 10.0)
    }

    fn tri(depth: f64) -> PreparedTriangle {
        let v = [
            Point3::new(0.0, 0.0, depth),
            Point3::new(4.0, 0.0, depth),
            Point3::new(0.0, 4.0, depth),
        ];
        PreparedTriangle::new(v, 0, &tol()).unwrap()
    }

    #[test]
    fn the_seeds_three_cases() {
        let t = tri(0.0);
        // Both ends inside: all hidden.
        let h = hidden_interval(
            Point3::new(0.5, 0.5, 1.0),
            Point3::new(1.5, 1.0, 1.0),
            &t,
            &tol(),
        )
        .unwrap();
        assert_eq!(h, (0.0, 1.0));
        // One end inside: hidden up to the crossing at x + y = 4.
        let (s, e) = hidden_interval(
            Point3::new(1.0, 1.0, 1.0),
            Point3::new(5.0, 1.0, 1.0),
            &t,
            &tol(),
        )
        .unwrap();
        assert!(s == 0.0 && (e - 0.5).abs() < 1e-9, "{e}");
        // Both outside, crossing: the middle piece.
        let (s, e) = hidden_interval(
            Point3::new(-1.0, 1.0, 1.0),
            Point3::new(5.0, 1.0, 1.0),
            &t,
            &tol(),
        )
        .unwrap();
        assert!((s - 1.0 / 6.0).abs() < 1e-9 && (e - 4.0 / 6.0).abs() < 1e-9);
        // Both outside, missing.
        assert!(hidden_interval(
            Point3::new(5.0, 0.0, 1.0),
            Point3::new(0.0, 5.0, 1.0),
            &t,
            &tol()
        )
        .is_none());
    }

    #[test]
    fn in_front_on_the_plane_and_along_a_side() {
        let t = tri(0.0);
        let tol = tol();
        let hid = |a: Point3, b: Point3| hidden_interval(a, b, &t, &tol);
        let p = Point3::new;
        assert!(
            hid(p(0.5, 0.5, -1.0), p(1.5, 1.0, -1.0)).is_none(),
            "in front"
        );
        assert!(
            hid(p(0.5, 0.5, 0.0), p(1.5, 1.0, 0.0)).is_none(),
            "coplanar"
        );
        assert_eq!(
            hid(p(0.0, 0.0, 5.0), p(4.0, 0.0, 5.0)),
            Some((0.0, 1.0)),
            "exactly behind a side"
        );
        assert!(
            hid(p(0.0, 0.0, 0.0), p(4.0, 0.0, 0.0)).is_none(),
            "a side in the plane"
        );
        assert!(
            hid(p(0.0, 0.0, -5.0), p(4.0, 0.0, -5.0)).is_none(),
            "in front of a side"
        );
        let touch = hid(p(0.0, 0.0, 5.0), p(-3.0, -3.0, 5.0));
        assert!(
            touch.is_none_or(|(s, e)| e - s < 1e-9),
            "a vertex touch hides no length: {touch:?}"
        );
    }

    #[test]
    fn piercing_edge_is_cut_at_the_plane() {
        let t = tri(0.0);
        // Goes from in front (depth −1) to behind (depth +1) across the interior.
        let (s, e) = hidden_interval(
            Point3::new(0.5, 1.0, -1.0),
            Point3::new(2.5, 1.0, 1.0),
            &t,
            &tol(),
        )
        .unwrap();
        assert!((s - 0.5).abs() < 1e-6 && e == 1.0, "{s} {e}");
    }

    #[test]
    fn complement_merges_and_drops_slivers() {
        assert_eq!(visible_from_hidden(vec![], 1e-6), vec![(0.0, 1.0)]);
        assert_eq!(
            visible_from_hidden(vec![(0.2, 0.5), (0.4, 0.6)], 1e-6),
            vec![(0.0, 0.2), (0.6, 1.0)]
        );
        assert_eq!(
            visible_from_hidden(vec![(0.2, 0.5), (0.5 + 1e-9, 1.0)], 1e-6),
            vec![(0.0, 0.2)]
        );
        assert_eq!(visible_from_hidden(vec![(0.0, 1.0)], 1e-6), vec![]);
        assert_eq!(
            visible_from_hidden(vec![(0.3, 0.3 + 1e-9), (0.9999999, 1.0)], 1e-6),
            vec![(0.0, 1.0)],
            "slivers ignored"
        );
        assert_eq!(
            visible_from_hidden(vec![(0.0, 0.4), (0.4 + 1e-8, 0.6)], 1e-6),
            vec![(0.6, 1.0)]
        );
    }
}
