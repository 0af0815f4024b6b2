//! A uniform grid over the projected triangles: the spatial index of the splitter.
//!
//! The grid is sized from the data (about two cells per triangle over the triangles' screen
//! bounding box, at most 4096 × 4096 cells) and stored compactly (counts, prefix sums, one flat
//! index array), so memory stays a few bytes per triangle-cell pair. A query walks exactly the
//! cells a segment passes through, row by row.

use super::splitter::PreparedTriangle;
use crate::geom::Point2;

/// Triangles bucketed by the cells their bounding boxes overlap.
#[derive(Debug, Clone)]
pub struct Grid {
    origin: Point2,
    cell: f64,
    nx: usize,
    ny: usize,
    start: Vec<u32>,
    items: Vec<u32>,
}

impl Grid {
    /// Builds the grid over `triangles`.
    pub fn new(triangles: &[PreparedTriangle]) -> Self {
        let (mut lo, mut hi) = (
            Point2::splat(f64::INFINITY),
            Point2::splat(f64::NEG_INFINITY),
        );
        for t in triangles {
            let (a, b) = t.bounds();
            lo = lo.min(a);
            hi = hi.max(b);
        }
        if triangles.is_empty() {
            lo = Point2::ZERO;
            hi = Point2::ONE;
        }
        let size = (hi - lo).max(Point2::splat(1e-300));
        let target = (2 * triangles.len()).max(1) as f64;
        let mut cell = (size.x * size.y / target).sqrt();
        if cell.is_nan() || cell <= 0.0 || !cell.is_finite() {
            cell = size.x.max(size.y);
        }
        cell = cell.max(size.x / 4096.0).max(size.y / 4096.0);
        let nx = ((size.x / cell).ceil() as usize).clamp(1, 4096);
        let ny = ((size.y / cell).ceil() as usize).clamp(1, 4096);
        let mut grid = Self {
            origin: lo,
            cell,
            nx,
            ny,
            start: vec![0; nx * ny + 1],
            items: Vec::new(),
        };
        // Counting pass, then fill (two passes over the triangles keep it compact).
        let mut counts = vec![0u32; nx * ny];
        for t in triangles {
            let (x0, y0, x1, y1) = grid.cell_range(t.bounds());
            for y in y0..=y1 {
                for x in x0..=x1 {
                    counts[y * nx + x] += 1;
                }
            }
        }
        let mut acc = 0u32;
        for (i, c) in counts.iter().enumerate() {
            grid.start[i] = acc;
            acc += c;
        }
        grid.start[nx * ny] = acc;
        grid.items = vec![0; acc as usize];
        let mut fill = grid.start[..nx * ny].to_vec();
        for (id, t) in triangles.iter().enumerate() {
            let (x0, y0, x1, y1) = grid.cell_range(t.bounds());
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let slot = &mut fill[y * nx + x];
                    grid.items[*slot as usize] = id as u32;
                    *slot += 1;
                }
            }
        }
        grid
    }

    fn cell_of(&self, p: Point2) -> (usize, usize) {
        let c = (p - self.origin) / self.cell;
        let clamp = |v: f64, n: usize| {
            if v.is_nan() || v < 0.0 {
                0
            } else {
                (v as usize).min(n - 1)
            }
        };
        (clamp(c.x, self.nx), clamp(c.y, self.ny))
    }

    fn cell_range(&self, (lo, hi): (Point2, Point2)) -> (usize, usize, usize, usize) {
        let (x0, y0) = self.cell_of(lo);
        let (x1, y1) = self.cell_of(hi);
        (x0, y0, x1, y1)
    }

    /// Calls `visit` with the id of every triangle in a cell that the segment `a → b` crosses
    /// (a triangle may be visited more than once; callers de-duplicate). Cell borders are widened
    /// by a billionth of a cell so that rounding never skips a cell the segment touches.
    pub fn visit_segment(&self, a: Point2, b: Point2, mut visit: impl FnMut(u32)) {
        let eps = self.cell * 1e-9;
        let (_, y0) = self.cell_of(Point2::new(a.x, a.y.min(b.y) - eps));
        let (_, y1) = self.cell_of(Point2::new(a.x, a.y.max(b.y) + eps));
        let dy = b.y - a.y;
        for y in y0..=y1 {
            // The x extent of the part of the segment inside this row's band.
            let (x_min, x_max) = if y0 == y1 || dy == 0.0 {
                (a.x.min(b.x), a.x.max(b.x))
            } else {
                let band_lo = self.origin.y + y as f64 * self.cell - eps;
                let band_hi = band_lo + self.cell + 2.0 * eps;
                let t0 = ((band_lo - a.y) / dy).clamp(0.0, 1.0);
                let t1 = ((band_hi - a.y) / dy).clamp(0.0, 1.0);
                let (xa, xb) = (a.x + (b.x - a.x) * t0, a.x + (b.x - a.x) * t1);
                (xa.min(xb), xa.max(xb))
            };
            let (c0, _) = self.cell_of(Point2::new(x_min - eps, self.origin.y));
            let (c1, _) = self.cell_of(Point2::new(x_max + eps, self.origin.y));
            let row = y * self.nx;
            let (first, last) = (
                self.start[row + c0] as usize,
                self.start[row + c1 + 1] as usize,
            );
            for &id in &self.items[first..last] {
                visit(id);
            }
        }
    }

    /// Calls `visit` with the id of every triangle in a cell overlapping the box `lo..hi`
    /// (possibly more than once).
    pub fn visit_box(&self, lo: Point2, hi: Point2, mut visit: impl FnMut(u32)) {
        let (x0, y0, x1, y1) = self.cell_range((lo, hi));
        for y in y0..=y1 {
            for x in x0..=x1 {
                let cell = y * self.nx + x;
                for &id in &self.items[self.start[cell] as usize..self.start[cell + 1] as usize] {
                    visit(id);
                }
            }
        }
    }

    /// Number of (triangle, cell) entries, for memory reports.
    pub fn entries(&self) -> usize {
        self.items.len()
    }
}
