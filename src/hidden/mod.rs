//! Hidden-line removal: back-face culling, triangulation, and the exact splitter.
//!
//! Occluders are the models' triangles; drawn lines are edges chosen separately (all polygon
//! edges, or feature edges — see [`crate::render`]). [`split_edges`] cuts every drawn edge into
//! the pieces no triangle hides, exactly (see `splitter` for the geometry). A multi-level grid
//! over the projected triangles (`grid`) keeps the work near-linear; edges are processed in parallel
//! with rayon, and the result is collected in edge order, so the output is identical whatever the
//! number of threads.

pub(crate) mod cull;
pub(crate) mod grid;
pub(crate) mod intersections;
mod intervals;
pub(crate) mod splitter;
pub(crate) mod triangulate;

pub use intervals::Intervals;
pub use splitter::Tolerance;
pub(crate) use splitter::{hidden_interval, PreparedTriangle};

use crate::geom::Point3;
use rayon::prelude::*;
use std::borrow::Cow;

/// Marks "no face" in [`ScreenEdge::faces`].
pub const NO_FACE: u32 = u32::MAX;

/// A drawn edge in screen space `(x, y, depth)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScreenEdge {
    /// Start.
    pub a: Point3,
    /// End.
    pub b: Point3,
    /// The (up to two) faces the edge belongs to, which never hide it; [`NO_FACE`] where absent.
    pub faces: [u32; 2],
}

/// An occluding triangle in screen space, tagged with its face.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScreenTriangle {
    /// Vertices `(x, y, depth)`.
    pub v: [Point3; 3],
    /// The face it belongs to.
    pub face: u32,
}

/// The tolerances for a set of edges and triangles, from their screen extent and depth range.
pub fn scene_tolerance(edges: &[ScreenEdge], triangles: &[ScreenTriangle]) -> Tolerance {
    // The bounding box, in parallel (minima and maxima come out the same in any order).
    let empty = || {
        (
            Point3::splat(f64::INFINITY),
            Point3::splat(f64::NEG_INFINITY),
        )
    };
    let join = |(a, b): (Point3, Point3), (c, d): (Point3, Point3)| (a.min(c), b.max(d));
    let of_edges = edges
        .par_iter()
        .map(|e| (e.a.min(e.b), e.a.max(e.b)))
        .reduce(empty, join);
    let of_triangles = triangles
        .par_iter()
        .map(|t| {
            (
                t.v[0].min(t.v[1]).min(t.v[2]),
                t.v[0].max(t.v[1]).max(t.v[2]),
            )
        })
        .reduce(empty, join);
    let (lo, hi) = join(of_edges, of_triangles);
    if lo.x > hi.x {
        return Tolerance::for_scene(1.0, 1.0);
    }
    Tolerance::for_scene((hi - lo).truncate().length(), hi.z - lo.z)
}

/// The visible parameter intervals of every edge (`t` from 0 at `a` to 1 at `b`), in edge order.
///
/// Edges seen end-on (shorter on screen than [`Tolerance::merge`]) have no visible piece.
pub fn split_edges(
    edges: &[ScreenEdge],
    triangles: &[ScreenTriangle],
    tol: &Tolerance,
) -> Intervals {
    split_edges_with_progress(edges, triangles, tol, &|_, _| {})
}

/// [`split_edges`], calling `progress(done, total)` after each block of edges (from the calling
/// thread, in order). The result does not depend on the block size or the thread count.
pub fn split_edges_with_progress(
    edges: &[ScreenEdge],
    triangles: &[ScreenTriangle],
    tol: &Tolerance,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Intervals {
    split_edges_except(edges, &[], Cow::Borrowed(triangles), tol, progress)
}

/// [`split_edges_with_progress`] for the edges not marked in `skip` (which may be shorter than
/// `edges`: unmarked beyond its end); a marked edge gets no visible piece without a test.
/// Triangles passed owned are freed once prepared, so the edges' pieces reuse their memory.
pub(crate) fn split_edges_except(
    edges: &[ScreenEdge],
    skip: &[bool],
    triangles: Cow<[ScreenTriangle]>,
    tol: &Tolerance,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Intervals {
    /// Edges between progress reports.
    const BLOCK: usize = 1 << 16;
    /// Edges per parallel job (each job fills one buffer of pieces).
    const GRAIN: usize = 1024;
    // One entry per triangle, in order (an indexed collect writes in place); those seen edge-on
    // are kept as empty entries, which the grid leaves out.
    let prepared: Vec<PreparedTriangle> = triangles
        .par_iter()
        .map(|t| PreparedTriangle::new(t.v, t.face, tol).unwrap_or(PreparedTriangle::EMPTY))
        .collect();
    drop(triangles);
    let grid = grid::Grid::new(&prepared);
    let skipped = |i: usize| skip.get(i).copied().unwrap_or(false);
    let mut out = Intervals::with_capacity(edges.len());
    for (b, block) in edges.chunks(BLOCK).enumerate() {
        let first = b * BLOCK;
        let parts: Vec<Intervals> = block
            .par_chunks(GRAIN)
            .enumerate()
            .map(|(c, chunk)| {
                let mut part = Intervals::with_capacity(chunk.len());
                SCRATCH.with_borrow_mut(|scratch| {
                    for (k, edge) in chunk.iter().enumerate() {
                        let tested = !skipped(first + c * GRAIN + k);
                        part.push_with(|pieces| {
                            if tested {
                                visible_pieces(edge, &prepared, &grid, scratch, tol, pieces);
                            }
                        });
                    }
                });
                part
            })
            .collect();
        for part in &parts {
            out.append(part);
        }
        progress(out.len(), edges.len());
    }
    out
}

thread_local! {
    /// One set of buffers per worker thread, kept across edges and calls (rayon's `map_init`
    /// would build a fresh one — a triangle-sized array — for every job it splits off).
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::default();
}

/// Per-thread buffers of the splitter, reused from edge to edge.
#[derive(Default)]
struct Scratch {
    /// `seen[t] == generation` marks triangle `t` as already collected for the current edge.
    seen: Vec<u32>,
    generation: u32,
    candidates: Vec<u32>,
    hidden: Vec<(f64, f64)>,
    /// Triangles read so far (each once an edge): how far the walks went, for tests.
    looked_at: usize,
}

/// Appends the visible pieces of `edge` to `out`.
fn visible_pieces(
    edge: &ScreenEdge,
    prepared: &[PreparedTriangle],
    grid: &grid::Grid,
    scratch: &mut Scratch,
    tol: &Tolerance,
    out: &mut Vec<(f64, f64)>,
) {
    let (a2, b2) = (edge.a.truncate(), edge.b.truncate());
    let len = (b2 - a2).length();
    if len.is_nan() || len <= tol.merge {
        return;
    }
    let deepest = edge.a.z.max(edge.b.z) + tol.depth;
    let merge_t = tol.merge / len;
    let (lo, hi) = (a2.min(b2), a2.max(b2));
    if scratch.seen.len() != prepared.len() {
        scratch.seen = vec![0; prepared.len()];
        scratch.generation = 0;
    }
    scratch.generation = scratch.generation.wrapping_add(1);
    if scratch.generation == 0 {
        scratch.seen.fill(0);
        scratch.generation = 1;
    }
    // Candidates: the triangles in the cells the edge crosses whose box meets the edge's box and
    // which are not wholly behind it. Those of ordinary rows are taken in index order after the
    // walk, so the work and the result are the same whatever the thread count; those of crowded
    // rows (stacked or overlapping triangles, nearest first in their cells) are tested at once, so
    // that the walk stops at the first triangle that hides the edge whole instead of collecting
    // them all. The union of the hidden intervals does not depend on the order.
    let Scratch {
        seen,
        generation,
        candidates,
        hidden,
        looked_at,
    } = scratch;
    candidates.clear();
    hidden.clear();
    let covered = |h: (f64, f64), hidden: &mut Vec<(f64, f64)>| {
        hidden.push(h);
        // Checked on every new interval while there are few, then at each doubling, so the check
        // stays cheap.
        let n = hidden.len();
        h == (0.0, 1.0) || ((n <= 8 || n.is_power_of_two()) && covers_all(hidden, merge_t))
    };
    let wholly_hidden = grid.visit_segment(a2, b2, |ids| {
        let crowded = ids.len() > grid::SORTED_FROM;
        for &id in ids {
            // The compact marks first: a triangle lies in several cells; its record is read once.
            let mark = &mut seen[id as usize];
            if *mark == *generation {
                continue;
            }
            *mark = *generation;
            *looked_at += 1;
            let t = &prepared[id as usize];
            if t.min_depth > deepest || t.face == edge.faces[0] || t.face == edge.faces[1] {
                continue;
            }
            let (tlo, thi) = t.bounds();
            if tlo.x > hi.x || tlo.y > hi.y || thi.x < lo.x || thi.y < lo.y {
                continue;
            }
            if !crowded {
                candidates.push(id);
            } else if let Some(h) = hidden_interval(edge.a, edge.b, t, tol) {
                if covered(h, hidden) {
                    return true;
                }
            }
        }
        false
    });
    if wholly_hidden {
        return;
    }
    candidates.sort_unstable();
    for &id in candidates.iter() {
        if let Some(h) = hidden_interval(edge.a, edge.b, &prepared[id as usize], tol) {
            if covered(h, hidden) {
                return;
            }
        }
    }
    splitter::append_visible(hidden, merge_t, out);
}

/// Whether the hidden intervals (sorted here in place) cover all of `[0, 1]` with no gap longer
/// than `merge_t`.
fn covers_all(hidden: &mut [(f64, f64)], merge_t: f64) -> bool {
    hidden.sort_unstable_by(|x, y| x.0.total_cmp(&y.0).then(x.1.total_cmp(&y.1)));
    let mut reach = 0.0f64;
    for &(s, e) in hidden.iter() {
        if s > reach + merge_t {
            return false;
        }
        reach = reach.max(e);
    }
    reach >= 1.0 - merge_t
}

/// The complement of visible intervals in `[0, 1]`: the hidden pieces of an edge.
pub fn hidden_from_visible(visible: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut cursor = 0.0;
    for &(s, e) in visible {
        if s > cursor {
            out.push((cursor, s));
        }
        cursor = e;
    }
    if cursor < 1.0 {
        out.push((cursor, 1.0));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` unit squares stacked in depth (two triangles each, face `k` for square `k`), the
    /// nearest last in index order.
    fn stacked_squares(n: u32) -> Vec<ScreenTriangle> {
        let mut out = Vec::new();
        for k in 0..n {
            let z = f64::from(n - k);
            let p = |x: f64, y: f64| Point3::new(x, y, z);
            out.push(ScreenTriangle {
                v: [p(0.0, 0.0), p(1.0, 0.0), p(1.0, 1.0)],
                face: k,
            });
            out.push(ScreenTriangle {
                v: [p(0.0, 0.0), p(1.0, 1.0), p(0.0, 1.0)],
                face: k,
            });
        }
        out
    }

    #[test]
    fn an_edge_hidden_by_its_first_occluder_stops_there() {
        let n = 2000;
        let triangles = stacked_squares(n);
        let edge = |k: u32| ScreenEdge {
            a: Point3::new(0.1, 0.5, f64::from(n - k)),
            b: Point3::new(0.9, 0.5, f64::from(n - k)),
            faces: [k, NO_FACE],
        };
        let tol = scene_tolerance(&[edge(0)], &triangles);
        let prepared: Vec<PreparedTriangle> = triangles
            .iter()
            .filter_map(|t| PreparedTriangle::new(t.v, t.face, &tol))
            .collect();
        let grid = grid::Grid::new(&prepared);
        let mut scratch = Scratch::default();
        // The farthest square's edge: every other square hides it; the nearest is met first.
        let mut pieces = Vec::new();
        visible_pieces(&edge(0), &prepared, &grid, &mut scratch, &tol, &mut pieces);
        assert!(pieces.is_empty());
        assert!(
            scratch.looked_at <= 4,
            "looked at {} of {} triangles",
            scratch.looked_at,
            prepared.len()
        );
        // The nearest square's edge is visible whole, after looking at what lies in front: its
        // own two triangles and nothing else.
        scratch.looked_at = 0;
        visible_pieces(
            &edge(n - 1),
            &prepared,
            &grid,
            &mut scratch,
            &tol,
            &mut pieces,
        );
        assert_eq!(pieces, vec![(0.0, 1.0)]);
        // Every triangle is read once (each is rejected as lying behind).
        assert!(scratch.looked_at <= prepared.len(), "{}", scratch.looked_at);
    }
}
