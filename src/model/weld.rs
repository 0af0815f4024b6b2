//! Welding: merging vertices at the same (or nearly the same) position, so that faces which
//! touch share vertex indices and their common edges are found.
//!
//! STL stores every triangle with its own three corners, and OBJ exporters often duplicate
//! vertices along seams. [`weld`] maps every vertex to the first earlier vertex within the
//! tolerance (exact equality for a tolerance of 0, with `-0.0 == 0.0`), keeps the survivors in
//! their original order and rewrites the faces. The result depends only on the input order, so
//! it is deterministic.
//!
//! # Tolerance
//! With a tolerance `tol > 0`, vertex `j` is merged into the first earlier surviving vertex `i`
//! with `|p_i − p_j| ≤ tol` (Euclidean distance). Chains are not followed: a vertex is compared
//! with survivors only, so merging never drifts by more than `tol`. A face that loses vertices
//! by welding (two corners merged) keeps its distinct corners in order; one left with fewer than
//! three is dropped and counted in [`Welded::collapsed`].

use super::identity::{count_distinct, exact_map, key};
use super::mesh::Faces;
use crate::geom::{Point3, Vector3};
use std::collections::HashMap;

/// The result of [`weld`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Welded {
    /// Surviving vertices, in order of first appearance.
    pub vertices: Vec<Point3>,
    /// Faces rewritten to the surviving vertices.
    pub faces: Faces,
    /// For each input face, its index in `faces`, or `None` if it collapsed.
    pub face_map: Vec<Option<u32>>,
    /// Faces dropped because welding left them fewer than three distinct vertices.
    pub collapsed: usize,
}

/// Merges vertices closer than `tolerance` (0: exactly equal) and rewrites `faces`.
///
/// Indices in `faces` must be valid for `vertices` (readers check them first); an invalid index
/// makes the face collapse rather than panic. A negative or non-finite tolerance is treated as 0.
pub fn weld<'a>(
    vertices: &[Point3],
    faces: impl IntoIterator<Item = &'a [u32]>,
    tolerance: f64,
) -> Welded {
    let remap = if tolerance > 0.0 && tolerance.is_finite() {
        near_map(vertices, tolerance)
    } else {
        exact_map(vertices)
    };
    // Survivors in order; new index of each survivor.
    let mut new_index = vec![u32::MAX; vertices.len()];
    let mut out = Welded::default();
    for (i, &r) in remap.iter().enumerate() {
        if r as usize == i {
            new_index[i] = out.vertices.len() as u32;
            out.vertices.push(vertices[i]);
        }
    }
    let mut f: Vec<u32> = Vec::new();
    for face in faces {
        f.clear();
        let mut valid = true;
        for &i in face {
            let Some(&r) = remap.get(i as usize) else {
                valid = false;
                break;
            };
            let n = new_index[r as usize];
            if f.last() != Some(&n) {
                f.push(n);
            }
        }
        while f.len() > 1 && f.first() == f.last() {
            f.pop();
        }
        if valid && count_distinct(&f) >= 3 {
            out.face_map.push(Some(out.faces.len() as u32));
            out.faces.push(&f);
        } else {
            out.face_map.push(None);
            out.collapsed += 1;
        }
    }
    out
}

/// The cell index of the weld grid: cells of side `tol` — or wider, up to 2⁻⁴⁰ of the model's
/// extent, so that the index never saturates `i64` (a tiny tolerance far from the origin put
/// every vertex in one cell and made the weld quadratic) — counted from the bounding box's
/// corner. Cells at least `tol` wide keep the search of the 27 neighbouring cells complete.
fn weld_cells(vertices: &[Point3], tol: f64) -> impl Fn(Point3) -> [i64; 3] {
    let (mut lo, mut hi) = (
        Point3::splat(f64::INFINITY),
        Point3::splat(f64::NEG_INFINITY),
    );
    for &v in vertices {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        lo = Point3::ZERO;
        hi = Point3::ZERO;
    }
    let size = tol.max((hi - lo).max_element() / 2f64.powi(40));
    move |p: Point3| [p.x - lo.x, p.y - lo.y, p.z - lo.z].map(|c| (c / size).floor() as i64)
}

fn near_map(vertices: &[Point3], tol: f64) -> Vec<u32> {
    let cell = weld_cells(vertices, tol);
    let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
    let mut remap = Vec::with_capacity(vertices.len());
    let tol2 = tol * tol;
    for (i, &p) in vertices.iter().enumerate() {
        let c = cell(p);
        let mut found = None;
        'search: for dx in -1i64..=1 {
            for dy in -1i64..=1 {
                for dz in -1i64..=1 {
                    let k = [
                        c[0].saturating_add(dx),
                        c[1].saturating_add(dy),
                        c[2].saturating_add(dz),
                    ];
                    if let Some(list) = grid.get(&k) {
                        for &j in list {
                            if (vertices[j as usize] - p).length_squared() <= tol2 {
                                found = Some(found.map_or(j, |f: u32| f.min(j)));
                            }
                        }
                    }
                    if found == Some(0) {
                        break 'search;
                    }
                }
            }
        }
        match found {
            Some(j) => remap.push(j),
            None => {
                grid.entry(c).or_default().push(i as u32);
                remap.push(i as u32);
            }
        }
    }
    remap
}

/// Faces of at most this many vertices are judged on the stack.
const SMALL_FACE: usize = 8;

/// Why a face is degenerate, or `None` when it is a proper polygon: fewer than three distinct
/// vertices (by index or by position), all vertices collinear, or a self-intersecting polygon
/// whose signed area cancels out (a bow tie). The test is made on the face scaled to unit size,
/// so it means the same for a solid of 1e-150 or 1e154 units (the cross products of the raw
/// coordinates underflow or overflow there); zero area is 1e-12 relative to the face's size.
pub fn degenerate(face: &[u32], vertices: &[Point3]) -> Option<&'static str> {
    let position = |&i: &u32| vertices[i as usize];
    if face.len() <= SMALL_FACE {
        let mut p = [Point3::ZERO; SMALL_FACE];
        for (slot, i) in p.iter_mut().zip(face) {
            *slot = position(i);
        }
        degenerate_polygon(face, &p[..face.len()])
    } else {
        let p: Vec<Point3> = face.iter().map(position).collect();
        degenerate_polygon(face, &p)
    }
}

/// [`degenerate`] of the face `face` whose vertex positions are `p`.
fn degenerate_polygon(face: &[u32], p: &[Point3]) -> Option<&'static str> {
    let distinct_positions = if p.len() <= SMALL_FACE {
        let mut keys = [[0u64; 3]; SMALL_FACE];
        for (slot, v) in keys.iter_mut().zip(p) {
            *slot = key(*v);
        }
        count_distinct(&keys[..p.len()])
    } else {
        count_distinct(&p.iter().map(|v| key(*v)).collect::<Vec<_>>())
    };
    if count_distinct(face) < 3 || distinct_positions < 3 {
        return Some("fewer than 3 distinct vertices");
    }
    let scale = p
        .iter()
        .map(|v| (*v - p[0]).abs().max_element())
        .fold(0.0f64, f64::max);
    if !(scale.is_finite() && scale > 0.0) {
        return Some("fewer than 3 distinct vertices");
    }
    let unit = |v: Point3| -> Vector3 { (v - p[0]) / scale };
    let mut area = Vector3::ZERO;
    let mut largest_part = 0.0f64;
    let mut size = 0.0f64;
    for k in 1..p.len() - 1 {
        let (a, b) = (unit(p[k]), unit(p[k + 1]));
        let part = a.cross(b);
        area += part;
        largest_part = largest_part.max(part.length());
        size = size.max(a.length()).max(b.length());
    }
    let zero = 1e-12 * size * size;
    if area.length() > zero {
        None
    } else if largest_part > zero {
        Some("degenerate, it crosses itself and its area cancels out")
    } else {
        Some("degenerate, its vertices are collinear")
    }
}

/// Whether every edge is shared by exactly two faces that run through it in opposite
/// directions: a closed, consistently oriented surface (back faces may then be culled).
pub fn is_closed<'a>(faces: impl IntoIterator<Item = &'a [u32]> + Clone) -> bool {
    // A closed surface's directed sides are their own reverses, as a set: a sum over the sides
    // then equals the same sum over their reverses. Most open surfaces fail that at once, in one
    // read of the faces; the exact test below decides the rest.
    let (mut forward, mut reverse) = (0u64, 0u64);
    let mut top = None;
    for f in faces.clone() {
        for (a, b) in sides(f) {
            top = top.max(Some(a));
            let (a, b) = (u64::from(a), u64::from(b));
            forward = forward.wrapping_add(mix(a | b << 32));
            reverse = reverse.wrapping_add(mix(b | a << 32));
        }
    }
    if forward != reverse {
        return false;
    }
    match top {
        None => false,
        // Room for the direction in the low bit of a 32-bit entry (every mesh trazo reads).
        Some(top) if top < 1 << 31 => {
            sides_pair_up(faces, top, |upper, down| upper << 1 | u32::from(down))
        }
        Some(top) => sides_pair_up(faces, top, |upper, down| {
            u64::from(upper) << 1 | u64::from(down)
        }),
    }
}

/// The exact test of [`is_closed`]: every undirected side is run through exactly once each
/// way (and a side from a vertex to itself, once).
///
/// The sides are bucketed by their lower vertex (a counting sort, the faces read twice: linear
/// time, and no list of the sides besides the buckets), each entry its upper vertex and
/// whether the side runs down to the lower one, `entry(upper, down)`; a bucket sorted then
/// holds each upper vertex exactly twice, once each way. Every check is within one small
/// bucket, where a search for each side's reverse in another bucket went all over memory.
fn sides_pair_up<'a, K: Ord + Copy + Default + Into<u64>>(
    faces: impl IntoIterator<Item = &'a [u32]> + Clone,
    top: u32,
    entry: impl Fn(u32, bool) -> K,
) -> bool {
    let mut start = vec![0u32; top as usize + 2];
    for f in faces.clone() {
        for (a, b) in sides(f) {
            start[a.min(b) as usize + 1] += 1;
        }
    }
    for v in 0..=top as usize {
        start[v + 1] += start[v];
    }
    let mut entries = vec![K::default(); start[top as usize + 1] as usize];
    let mut fill = start.clone();
    for f in faces {
        for (a, b) in sides(f) {
            let slot = &mut fill[a.min(b) as usize];
            entries[*slot as usize] = entry(a.max(b), a > b);
            *slot += 1;
        }
    }
    drop(fill);
    (0..=top).all(|v| {
        let bucket = &mut entries[start[v as usize] as usize..start[v as usize + 1] as usize];
        bucket.sort_unstable();
        let to_itself = entry(v, false);
        let mut rest = &bucket[..];
        while let [first, ..] = *rest {
            if first == to_itself {
                // A side from `v` to itself: once.
                if rest.get(1) == Some(&first) {
                    return false;
                }
                rest = &rest[1..];
                continue;
            }
            // Up to an upper vertex and back down from it, each once.
            match *rest {
                [up, down, ..] if up.into() & 1 == 0 && down.into() == up.into() + 1 => {
                    rest = &rest[2..];
                }
                _ => return false,
            }
        }
        true
    })
}

/// The sides of face `f`, `(f[k], f[k + 1])` and the closing one (no division a side).
fn sides(f: &[u32]) -> impl Iterator<Item = (u32, u32)> + '_ {
    (0..f.len()).map(move |k| (f[k], f[if k + 1 == f.len() { 0 } else { k + 1 }]))
}

/// A 64-bit mix of `x` (the finaliser of SplitMix64): nearby keys give unrelated values.
fn mix(x: u64) -> u64 {
    let x = (x ^ (x >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    let x = (x ^ (x >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    x ^ (x >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64, z: f64) -> Point3 {
        Point3::new(x, y, z)
    }

    #[test]
    fn degenerate_faces_are_judged_at_any_scale() {
        let square = [
            p(0.0, 0.0, 0.0),
            p(1.0, 0.0, 0.0),
            p(1.0, 1.0, 0.0),
            p(0.0, 1.0, 0.0),
        ];
        let face = [0, 1, 2, 3];
        for scale in [1.0, 1e154, 1e-150, 1e300, 1e-300] {
            let v: Vec<Point3> = square.iter().map(|q| *q * scale).collect();
            assert_eq!(degenerate(&face, &v), None, "a square of side {scale}");
            let line: Vec<Point3> = (0..4).map(|k| p(k as f64 * scale, 0.0, 0.0)).collect();
            assert_eq!(
                degenerate(&face, &line),
                Some("degenerate, its vertices are collinear")
            );
        }
        let bow_tie = [
            p(0.0, 0.0, 0.0),
            p(1.0, 1.0, 0.0),
            p(1.0, 0.0, 0.0),
            p(0.0, 1.0, 0.0),
        ];
        assert_eq!(
            degenerate(&face, &bow_tie),
            Some("degenerate, it crosses itself and its area cancels out")
        );
    }

    #[test]
    fn a_tiny_tolerance_far_from_the_origin_keeps_vertices_in_their_own_cells() {
        // A 50 × 50 grid at x = 10⁶ with a 1e-16 tolerance: the index divided by the tolerance
        // saturated i64, so every vertex shared one cell and the weld was quadratic.
        let vertices: Vec<Point3> = (0..2500)
            .map(|i| {
                p(
                    1e6 + (i % 50) as f64 * 0.01,
                    1e6 + (i / 50) as f64 * 0.01,
                    0.0,
                )
            })
            .collect();
        let cell = weld_cells(&vertices, 1e-16);
        let mut cells: Vec<[i64; 3]> = vertices.iter().map(|&v| cell(v)).collect();
        cells.sort_unstable();
        cells.dedup();
        assert_eq!(cells.len(), vertices.len());
        let w = weld(&vertices, [&[0, 1, 51][..]], 1e-16);
        assert_eq!(
            w.vertices.len(),
            vertices.len(),
            "nothing that close: nothing merged"
        );
        let w = weld(&vertices, [&[0, 1, 51][..]], 0.015);
        assert_eq!(
            w.vertices.len(),
            625,
            "pairs 0.01 apart merged along both axes"
        );
    }

    #[test]
    fn exact_weld_merges_equal_positions_only() {
        let v = vec![
            p(0.0, 0.0, 0.0),
            p(1.0, 0.0, 0.0),
            p(0.0, 1.0, 0.0),
            p(1.0, 0.0, 0.0),
            p(-0.0, 0.0, 0.0),
            p(1.0, 1.0, 1e-9),
        ];
        let w = weld(&v, [&[0, 1, 2][..], &[3, 4, 5]], 0.0);
        assert_eq!(w.vertices.len(), 4);
        assert_eq!(w.faces.to_nested(), vec![vec![0, 1, 2], vec![1, 0, 3]]);
        assert_eq!(w.collapsed, 0);
    }

    #[test]
    fn tolerance_weld_merges_close_points_and_drops_collapsed_faces() {
        let v = vec![
            p(0.0, 0.0, 0.0),
            p(1.0, 0.0, 0.0),
            p(0.0, 1.0, 0.0),
            p(1.0 + 1e-7, 0.0, 0.0),
            p(1e-7, -1e-7, 0.0),
            p(1.0, 1.0, 0.0),
            p(1.0, 2e-7, 0.0),
        ];
        let faces = [vec![0, 1, 2], vec![3, 4, 5], vec![1, 3, 6]];
        let w = weld(&v, faces.iter().map(Vec::as_slice), 1e-6);
        assert_eq!(w.vertices.len(), 4);
        assert_eq!(w.faces.to_nested(), vec![vec![0, 1, 2], vec![1, 0, 3]]);
        assert_eq!(w.face_map, vec![Some(0), Some(1), None]);
        assert_eq!(w.collapsed, 1);
        // With no tolerance nothing merges.
        assert_eq!(
            weld(&v, faces.iter().map(Vec::as_slice), 0.0)
                .vertices
                .len(),
            7
        );
    }

    #[test]
    fn bad_indices_collapse_instead_of_panicking() {
        let w = weld(
            &[p(0.0, 0.0, 0.0)],
            [vec![0, 5, 9]].iter().map(Vec::as_slice),
            0.0,
        );
        assert_eq!(w.collapsed, 1);
        let w = weld(
            &[p(0.0, 0.0, 0.0)],
            [vec![0, 5, 9]].iter().map(Vec::as_slice),
            0.5,
        );
        assert_eq!(w.collapsed, 1);
    }

    #[test]
    fn degenerate_and_closed() {
        let v = vec![
            p(0.0, 0.0, 0.0),
            p(1.0, 0.0, 0.0),
            p(2.0, 0.0, 0.0),
            p(0.0, 1.0, 0.0),
        ];
        assert!(degenerate(&[0, 1, 2], &v).unwrap().contains("collinear"));
        assert!(degenerate(&[0, 1, 1], &v).unwrap().contains("distinct"));
        assert_eq!(degenerate(&[0, 1, 3], &v), None);
        let tetra = vec![vec![0, 2, 1], vec![0, 1, 3], vec![1, 2, 3], vec![2, 0, 3]];
        assert!(is_closed(tetra.iter().map(Vec::as_slice)));
        assert!(!is_closed(tetra[..3].iter().map(Vec::as_slice)));
        let mut flipped = tetra.clone();
        flipped[0].reverse();
        assert!(!is_closed(flipped.iter().map(Vec::as_slice)));
        // Two copies of a closed surface: the sides are still their own reverses as a multiset
        // (the quick sum agrees), but every side comes twice, so the exact test says no.
        let twice: Vec<Vec<u32>> = tetra.iter().chain(&tetra).cloned().collect();
        assert!(!is_closed(twice.iter().map(Vec::as_slice)));
        // A face and its reverse close; a face twice does not.
        assert!(
            is_closed([&[0u32, 1, 2][..], &[0, 2, 1][..]]),
            "a two-sided triangle"
        );
        assert!(
            !is_closed([&[0u32, 1, 2][..], &[1, 2, 0][..]]),
            "one triangle twice"
        );
    }
}
