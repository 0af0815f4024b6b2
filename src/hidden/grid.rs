//! A multi-level uniform grid over the projected triangles: the spatial index of the splitter.
//!
//! Level 0 is sized from the data (about two cells per triangle over the triangles' screen
//! bounding box, at most 4096 cells a side); every level above has cells twice as wide, up to a
//! single cell covering everything. A triangle is stored once, at the finest level where its
//! bounding box spans at most eight cells each way, so it has at most 64 entries whatever its
//! size and however many triangles overlap it: memory is linear in the number of triangles (a flat
//! grid stores a big triangle in every cell its box covers — quadratic for stacked or identical
//! triangles). Within a crowded cell the triangles are ordered nearest first (smallest depth, then
//! index), so that a segment that a near triangle hides meets that triangle first and can stop
//! there. A query walks exactly the cells a segment passes through, row by row, on every level
//! that holds triangles.

use super::splitter::PreparedTriangle;
use crate::geom::Point2;
use rayon::prelude::*;

/// Most cells a side of the finest level.
const MAX_CELLS_PER_SIDE: usize = 4096;

/// Most cells a side that a triangle's box may span on its level.
const MAX_SPAN: usize = 8;

/// Most triangles indexed with [`MAX_SPAN`]: beyond, a triangle enters one cell, so that the
/// entries (at most `MAX_SPAN²` a triangle) always fit the `u32` offsets.
const MAX_SPANNED_TRIANGLES: usize = u32::MAX as usize / (MAX_SPAN * MAX_SPAN);

/// The level of an empty triangle ([`PreparedTriangle::EMPTY`]), which no cell holds.
const NOT_PLACED: u8 = u8::MAX;

/// Cells with more triangles than this are ordered nearest first (smaller ones are walked whole).
pub const SORTED_FROM: usize = 32;

/// Triangles bucketed by cells, on levels of doubling cell size.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    origin: Point2,
    /// Most cells a side a triangle's box spans on its level: [`MAX_SPAN`], or 1 for more than
    /// [`MAX_SPANNED_TRIANGLES`] triangles.
    span: usize,
    levels: Vec<Level>,
}

/// One level: `nx × ny` square cells of side `cell`, stored compactly (prefix sums of the counts
/// and one flat index array; 32-bit offsets, as compact as the flat grid's).
#[derive(Debug, Clone, PartialEq)]
struct Level {
    cell: f64,
    nx: usize,
    ny: usize,
    start: Vec<u32>,
    items: Vec<u32>,
}

impl Level {
    fn cell_of(&self, origin: Point2, p: Point2) -> (usize, usize) {
        let c = (p - origin) / self.cell;
        let clamp = |v: f64, n: usize| {
            if v.is_nan() || v < 0.0 {
                0
            } else {
                (v as usize).min(n - 1)
            }
        };
        (clamp(c.x, self.nx), clamp(c.y, self.ny))
    }

    fn cell_range(
        &self,
        origin: Point2,
        (lo, hi): (Point2, Point2),
    ) -> (usize, usize, usize, usize) {
        let (x0, y0) = self.cell_of(origin, lo);
        let (x1, y1) = self.cell_of(origin, hi);
        (x0, y0, x1, y1)
    }

    /// Lists the triangles `ids` (in increasing order, the ones `placed` on this level) in its
    /// cells: a counting pass, then the fill, each in bands of rows in parallel — a band reads
    /// every one of the level's triangles in order and writes only its own cells, so each cell
    /// lists its triangles in index order whatever the thread count; crowded cells are then
    /// ordered nearest first (ties by index).
    fn fill(&mut self, ids: &[u32], placed: &[(u8, [u16; 4])], triangles: &[PreparedTriangle]) {
        /// Most bands of a level (each reads all of the level's triangles).
        const MAX_BANDS: usize = 8;
        let nx = self.nx;
        let bands = rayon::current_num_threads().clamp(1, MAX_BANDS);
        let band_rows = self.ny.div_ceil(bands).max(1);
        // The rows of band `band`, and the cells of a placed triangle within them.
        let rows = |band: usize| band * band_rows..((band + 1) * band_rows).min(self.ny);
        let cells_in = |rows: &std::ops::Range<usize>, cells: [u16; 4]| {
            let [x0, y0, x1, y1] = cells.map(usize::from);
            (x0, x1, y0.max(rows.start)..(y1 + 1).min(rows.end))
        };
        let on_this_level = || ids.iter().map(|&id| (id as usize, &placed[id as usize]));
        let mut counts = vec![0u32; nx * self.ny];
        counts
            .par_chunks_mut(band_rows * nx)
            .enumerate()
            .for_each(|(band, counts)| {
                let rows = rows(band);
                for (_, &(_, cells)) in on_this_level() {
                    let (x0, x1, ys) = cells_in(&rows, cells);
                    for y in ys {
                        let row = (y - rows.start) * nx;
                        counts[row + x0..=row + x1].iter_mut().for_each(|c| *c += 1);
                    }
                }
            });
        self.start = Vec::with_capacity(counts.len() + 1);
        let mut acc = 0u32;
        for &c in &counts {
            self.start.push(acc);
            acc += c;
        }
        self.start.push(acc);
        drop(counts);
        self.items = vec![0; acc as usize];
        // The items split at band borders: each band owns its part.
        let start = &self.start;
        let mut parts = Vec::new();
        let mut rest = &mut self.items[..];
        for band in 0..self.ny.div_ceil(band_rows) {
            let r = rows(band);
            let len = (start[r.end * nx] - start[r.start * nx]) as usize;
            let (part, tail) = rest.split_at_mut(len);
            parts.push((band, part));
            rest = tail;
        }
        parts.into_par_iter().for_each(|(band, items)| {
            let rows = rows(band);
            let base = start[rows.start * nx];
            let mut cursor: Vec<u32> = start[rows.start * nx..rows.end * nx]
                .iter()
                .map(|s| s - base)
                .collect();
            for (id, &(_, cells)) in on_this_level() {
                let (x0, x1, ys) = cells_in(&rows, cells);
                for y in ys {
                    let row = (y - rows.start) * nx;
                    for slot in &mut cursor[row + x0..=row + x1] {
                        items[*slot as usize] = id as u32;
                        *slot += 1;
                    }
                }
            }
            for cell in rows.start * nx..rows.end * nx {
                let cell_items =
                    &mut items[(start[cell] - base) as usize..(start[cell + 1] - base) as usize];
                if cell_items.len() > SORTED_FROM {
                    cell_items.sort_unstable_by(|&a, &b| {
                        depth_key(&triangles[a as usize])
                            .total_cmp(&depth_key(&triangles[b as usize]))
                            .then(a.cmp(&b))
                    });
                }
            }
        });
    }

    fn cell_items(&self, cell: usize) -> &[u32] {
        &self.items[self.start[cell] as usize..self.start[cell + 1] as usize]
    }
}

/// The depth by which cells are ordered; a NaN depth sorts first, so it is never skipped.
fn depth_key(t: &PreparedTriangle) -> f64 {
    if t.min_depth.is_nan() {
        f64::NEG_INFINITY
    } else {
        t.min_depth
    }
}

impl Grid {
    /// Builds the grid over `triangles` (ids are their indices, so at most `u32::MAX` of them);
    /// empty ones ([`PreparedTriangle::is_empty`]) are left out.
    pub fn new(triangles: &[PreparedTriangle]) -> Self {
        let (mut lo, mut hi) = (
            Point2::splat(f64::INFINITY),
            Point2::splat(f64::NEG_INFINITY),
        );
        for t in triangles.iter().filter(|t| !t.is_empty()) {
            let (a, b) = t.bounds();
            lo = lo.min(a);
            hi = hi.max(b);
        }
        if triangles.is_empty() || !(lo.is_finite() && hi.is_finite()) {
            lo = Point2::ZERO;
            hi = Point2::ONE;
        }
        let size = (hi - lo).max(Point2::splat(1e-300));
        // Sized by the triangles that are placed (not the empty ones: the grid of a scene does
        // not depend on how many of its triangles are seen edge-on).
        let placeable = triangles.iter().filter(|t| !t.is_empty()).count();
        let target = (2 * placeable).max(1) as f64;
        let mut cell = (size.x * size.y / target).sqrt();
        if cell.is_nan() || cell <= 0.0 || !cell.is_finite() {
            cell = size.x.max(size.y);
        }
        let side = MAX_CELLS_PER_SIDE as f64;
        cell = cell.max(size.x / side).max(size.y / side);
        let nx = ((size.x / cell).ceil() as usize).clamp(1, MAX_CELLS_PER_SIDE);
        let ny = ((size.y / cell).ceil() as usize).clamp(1, MAX_CELLS_PER_SIDE);
        let mut levels = vec![Level {
            cell,
            nx,
            ny,
            start: Vec::new(),
            items: Vec::new(),
        }];
        while let Some(last) = levels.last().filter(|l| l.nx > 1 || l.ny > 1) {
            let next = Level {
                cell: last.cell * 2.0,
                nx: last.nx.div_ceil(2),
                ny: last.ny.div_ceil(2),
                start: Vec::new(),
                items: Vec::new(),
            };
            levels.push(next);
        }
        let span = if placeable <= MAX_SPANNED_TRIANGLES {
            MAX_SPAN
        } else {
            1
        };
        let mut grid = Self {
            origin: lo,
            span,
            levels,
        };
        // Where each triangle goes is found in parallel (in triangle order). At most `span²`
        // entries a triangle and at most `u32::MAX` triangles, so the counts fit `u32`.
        let placed: Vec<(u8, [u16; 4])> = triangles
            .par_iter()
            .map(|t| {
                if t.is_empty() {
                    return (NOT_PLACED, [0; 4]);
                }
                let (level, (x0, y0, x1, y1)) = grid.place(t);
                (level as u8, [x0, y0, x1, y1].map(|c| c as u16))
            })
            .collect();
        // Each level's triangles, in index order.
        let mut on_level: Vec<Vec<u32>> = vec![Vec::new(); grid.levels.len()];
        for (id, &(level, _)) in placed.iter().enumerate() {
            if level != NOT_PLACED {
                on_level[usize::from(level)].push(id as u32);
            }
        }
        for (level, ids) in grid.levels.iter_mut().zip(&on_level) {
            if !ids.is_empty() {
                level.fill(ids, &placed, triangles);
            }
        }
        drop(placed);
        // Queries visit only the levels that hold triangles.
        grid.levels.retain(|l| !l.items.is_empty());
        grid
    }

    /// The finest level where the triangle's box spans at most `span` cells each way, and its
    /// cells.
    #[inline]
    fn place(&self, t: &PreparedTriangle) -> (usize, (usize, usize, usize, usize)) {
        let bounds = t.bounds();
        for (i, level) in self.levels.iter().enumerate() {
            let r = level.cell_range(self.origin, bounds);
            if r.2 - r.0 < self.span && r.3 - r.1 < self.span {
                return (i, r);
            }
        }
        // The top level has one cell: never reached.
        (self.levels.len() - 1, (0, 0, 0, 0))
    }

    /// Calls `visit` with the ids of the triangles in the cells that the segment `a → b` crosses,
    /// one row of cells at a time (a triangle may come more than once; callers de-duplicate),
    /// level by level; crowded cells in a row come nearest first. `visit` returns `true` to end
    /// the query. Cell borders are widened by a billionth of a cell so that rounding never skips
    /// a cell the segment touches. Returns whether `visit` ended the query.
    pub fn visit_segment(
        &self,
        a: Point2,
        b: Point2,
        mut visit: impl FnMut(&[u32]) -> bool,
    ) -> bool {
        let dy = b.y - a.y;
        for level in &self.levels {
            let eps = level.cell * 1e-9;
            let (_, y0) = level.cell_of(self.origin, Point2::new(a.x, a.y.min(b.y) - eps));
            let (_, y1) = level.cell_of(self.origin, Point2::new(a.x, a.y.max(b.y) + eps));
            for y in y0..=y1 {
                // The x extent of the part of the segment inside this row's band.
                let (x_min, x_max) = if y0 == y1 || dy == 0.0 {
                    (a.x.min(b.x), a.x.max(b.x))
                } else {
                    let band_lo = self.origin.y + y as f64 * level.cell - eps;
                    let band_hi = band_lo + level.cell + 2.0 * eps;
                    let t0 = ((band_lo - a.y) / dy).clamp(0.0, 1.0);
                    let t1 = ((band_hi - a.y) / dy).clamp(0.0, 1.0);
                    let (xa, xb) = (a.x + (b.x - a.x) * t0, a.x + (b.x - a.x) * t1);
                    (xa.min(xb), xa.max(xb))
                };
                let (c0, _) = level.cell_of(self.origin, Point2::new(x_min - eps, self.origin.y));
                let (c1, _) = level.cell_of(self.origin, Point2::new(x_max + eps, self.origin.y));
                let row = y * level.nx;
                let ids = &level.items
                    [level.start[row + c0] as usize..level.start[row + c1 + 1] as usize];
                if visit(ids) {
                    return true;
                }
            }
        }
        false
    }

    /// Calls `visit` once with the id of every triangle in a cell overlapping the box `lo..hi`:
    /// a triangle stored in several of those cells is reported only in the cell holding the
    /// lower corner of the overlap of its box (`bounds(id)`) and the query box.
    pub fn visit_box(
        &self,
        lo: Point2,
        hi: Point2,
        bounds: impl Fn(u32) -> (Point2, Point2),
        mut visit: impl FnMut(u32),
    ) {
        for level in &self.levels {
            let (x0, y0, x1, y1) = level.cell_range(self.origin, (lo, hi));
            for y in y0..=y1 {
                for x in x0..=x1 {
                    for &id in level.cell_items(y * level.nx + x) {
                        let corner = lo.max(bounds(id).0);
                        if level.cell_of(self.origin, corner) == (x, y) {
                            visit(id);
                        }
                    }
                }
            }
        }
    }

    /// Number of (triangle, cell) entries, for memory reports: at most `MAX_SPAN²` a triangle.
    #[cfg(test)]
    pub fn entries(&self) -> usize {
        self.levels.iter().map(|l| l.items.len()).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point3;
    use crate::hidden::Tolerance;

    fn triangle(x: f64, y: f64, size: f64, depth: f64, face: u32) -> PreparedTriangle {
        let v = [
            Point3::new(x, y, depth),
            Point3::new(x + size, y, depth),
            Point3::new(x, y + size, depth),
        ];
        PreparedTriangle::new(v, face, &Tolerance::for_scene(100.0, 100.0)).unwrap()
    }

    #[test]
    fn identical_triangles_take_linear_memory() {
        // A flat grid stored each of these in every cell (about 2n² entries).
        let triangles: Vec<_> = (0..20_000)
            .map(|i| triangle(0.0, 0.0, 10.0, 1.0, i))
            .collect();
        let grid = Grid::new(&triangles);
        assert!(
            grid.entries() <= MAX_SPAN * MAX_SPAN * triangles.len(),
            "{}",
            grid.entries()
        );
    }

    #[test]
    fn big_and_small_triangles_each_take_a_bounded_number_of_entries() {
        let mut triangles = vec![triangle(0.0, 0.0, 1000.0, 5.0, 0)];
        for i in 0..10_000 {
            let (x, y) = ((i % 100) as f64 * 10.0, (i / 100) as f64 * 10.0);
            triangles.push(triangle(x, y, 3.0, 1.0, i + 1));
        }
        let grid = Grid::new(&triangles);
        assert!(
            grid.entries() <= MAX_SPAN * MAX_SPAN * triangles.len(),
            "{}",
            grid.entries()
        );
        // The segment crosses the big triangle and two small ones; all are found.
        let mut seen = Vec::new();
        grid.visit_segment(Point2::new(0.5, 1.0), Point2::new(11.0, 1.0), |ids| {
            seen.extend_from_slice(ids);
            false
        });
        seen.sort_unstable();
        seen.dedup();
        for id in [0, 1, 2] {
            assert!(seen.contains(&id), "{id} not visited: {seen:?}");
        }
        let mut boxed = Vec::new();
        let bounds = |id: u32| triangles[id as usize].bounds();
        grid.visit_box(
            Point2::new(990.0, 990.0),
            Point2::new(998.0, 998.0),
            bounds,
            |id| boxed.push(id),
        );
        let mut once = boxed.clone();
        once.sort_unstable();
        once.dedup();
        assert_eq!(once.len(), boxed.len(), "each triangle once: {boxed:?}");
        assert!(boxed.contains(&0) && boxed.contains(&10_000), "{boxed:?}");
    }

    #[test]
    fn triangles_seen_edge_on_do_not_change_the_grid() {
        let real: Vec<_> = (0..2000)
            .map(|i| triangle((i % 50) as f64 * 2.0, (i / 50) as f64 * 2.0, 3.0, 1.0, i))
            .collect();
        // The same triangles with as many empty placeholders between them.
        let with_empties: Vec<_> = real
            .iter()
            .flat_map(|t| [*t, PreparedTriangle::EMPTY])
            .collect();
        let (a, b) = (Grid::new(&real), Grid::new(&with_empties));
        let shape = |g: &Grid| {
            g.levels
                .iter()
                .map(|l| (l.cell, l.nx, l.ny, l.start.clone()))
                .collect::<Vec<_>>()
        };
        assert_eq!(shape(&a), shape(&b));
        // The ids are the placeholders' neighbours' (doubled), in the same cells.
        for (la, lb) in a.levels.iter().zip(&b.levels) {
            let doubled: Vec<u32> = la.items.iter().map(|&id| 2 * id).collect();
            assert_eq!(doubled, lb.items);
        }
    }

    #[test]
    fn the_grid_is_the_same_for_any_thread_count() {
        // Small triangles over a square, some big ones, and a crowded stack (sorted cells).
        let mut triangles: Vec<_> = (0..3000)
            .map(|i| {
                let (x, y) = ((i % 60) as f64 * 1.7, (i / 60) as f64 * 1.3);
                triangle(x, y, 2.5, (i % 7) as f64, i)
            })
            .collect();
        triangles.extend((0..50).map(|i| triangle(10.0, 10.0, 40.0, 60.0 - i as f64, 5000 + i)));
        let with = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| Grid::new(&triangles))
        };
        let one = with(1);
        assert!(one.levels.len() > 1);
        assert_eq!(with(2), one);
        assert_eq!(with(5), one);
    }

    #[test]
    fn cells_are_nearest_first_and_a_query_can_stop() {
        // Stacked copies, farthest first in index order: the nearest (the last) comes first.
        let triangles: Vec<_> = (0..100)
            .map(|i| triangle(0.0, 0.0, 10.0, 100.0 - i as f64, i))
            .collect();
        let grid = Grid::new(&triangles);
        let mut order = Vec::new();
        let stopped = grid.visit_segment(Point2::new(1.0, 1.0), Point2::new(2.0, 2.0), |ids| {
            order.extend_from_slice(&ids[..3]);
            true
        });
        assert!(stopped);
        assert_eq!(order, vec![99, 98, 97]);
    }
}
