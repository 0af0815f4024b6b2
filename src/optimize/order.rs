//! Path ordering to cut pen-up travel: greedy nearest neighbour over a grid of end points,
//! with path reversal, and an optional 2-opt pass with neighbour lists ([`super::two_opt`]).
//!
//! The grid has about one cell per path over the bounding box of the end points. A query scans
//! rings of cells around the pen until the best candidate is closer than the next ring can be;
//! a used path's two ends are removed from their cells at once (cells hold the points, for
//! locality). Ties are broken by end index, so the order depends only on the input.

use crate::drawing::Polyline;
use crate::geom::Point2;

/// Orders `paths` for short pen-up travel starting at `home`; paths may be reversed.
pub fn order(paths: Vec<Polyline>, home: Point2, two_opt: bool) -> Vec<Polyline> {
    let n = paths.len();
    if n <= 1 {
        return paths;
    }
    let ends: Vec<[Point2; 2]> = paths
        .iter()
        .map(|p| {
            [
                p.points[0],
                if p.closed {
                    p.points[0]
                } else {
                    p.points[p.points.len() - 1]
                },
            ]
        })
        .collect();
    let mut seq = nearest_neighbour(&ends, home);
    if two_opt {
        // 2-opt from greedy matching of close ends (chains joined by nearest neighbour): a
        // better start than nearest neighbour, whose late long jumps need long reversals. The
        // improvement minimises the cycle back home, so it is kept only if the plot gains.
        let best = travel(&seq, &ends, home);
        let vertices = super::two_opt::vertices(&ends, home);
        let neighbours = super::two_opt::neighbours(&vertices);
        let chains = super::two_opt::greedy_chains(&ends, &vertices, &neighbours);
        let chain_ends: Vec<[Point2; 2]> = chains
            .iter()
            .map(|c| {
                let (first, last) = (c[0], c[c.len() - 1]);
                [start_end(&ends, first).0, start_end(&ends, last).1]
            })
            .collect();
        let matched: Vec<(u32, bool)> = nearest_neighbour(&chain_ends, home)
            .into_iter()
            .flat_map(|(c, rev)| {
                let chain = &chains[c as usize];
                let steps: Vec<(u32, bool)> = if rev {
                    chain.iter().rev().map(|&(k, r)| (k, !r)).collect()
                } else {
                    chain.clone()
                };
                steps
            })
            .collect();
        let better = super::two_opt::improve(&matched, &ends, home, &neighbours);
        if travel(&better, &ends, home) < best {
            seq = better;
        }
    }
    let mut slots: Vec<Option<Polyline>> = paths.into_iter().map(Some).collect();
    seq.into_iter()
        .filter_map(|(i, rev)| {
            let mut p = slots[i as usize].take()?;
            if rev {
                if p.closed {
                    p.points[1..].reverse();
                } else {
                    p.points.reverse();
                }
            }
            Some(p)
        })
        .collect()
}

/// Greedy nearest neighbour with reversal over the grid of end points.
fn nearest_neighbour(ends: &[[Point2; 2]], home: Point2) -> Vec<(u32, bool)> {
    let n = ends.len();
    let mut grid = Grid::new(ends);
    let mut seq: Vec<(u32, bool)> = Vec::with_capacity(n);
    let mut at = home;
    for _ in 0..n {
        let Some(end_id) = grid.nearest(at) else {
            break;
        };
        let path = (end_id / 2) as usize;
        let reversed = end_id % 2 == 1;
        grid.remove(ends[path][0], path as u32 * 2);
        grid.remove(ends[path][1], path as u32 * 2 + 1);
        seq.push((path as u32, reversed));
        at = ends[path][usize::from(!reversed)];
    }
    seq
}

fn start_end(ends: &[[Point2; 2]], (i, rev): (u32, bool)) -> (Point2, Point2) {
    let e = ends[i as usize];
    if rev {
        (e[1], e[0])
    } else {
        (e[0], e[1])
    }
}

/// Pen-up travel of the order `seq` from `home`.
fn travel(seq: &[(u32, bool)], ends: &[[Point2; 2]], home: Point2) -> f64 {
    let mut at = home;
    let mut total = 0.0;
    for &step in seq {
        let (a, b) = start_end(ends, step);
        total += at.distance(a);
        at = b;
    }
    total
}

struct Grid {
    min: Point2,
    cell: f64,
    nx: i64,
    ny: i64,
    /// Start of each cell's slice in `items`, and its live length.
    offset: Vec<u32>,
    len: Vec<u32>,
    items: Vec<(Point2, u32)>,
}

impl Grid {
    fn new(ends: &[[Point2; 2]]) -> Self {
        let mut min = Point2::splat(f64::INFINITY);
        let mut max = Point2::splat(f64::NEG_INFINITY);
        for e in ends.iter().flatten() {
            min = min.min(*e);
            max = max.max(*e);
        }
        let size = (max - min).max(Point2::splat(1e-9));
        let target = (ends.len() as f64).max(1.0);
        let cell = ((size.x * size.y) / target)
            .sqrt()
            .max(size.x.max(size.y) / 4096.0);
        let nx = ((size.x / cell).floor() as i64 + 1).max(1);
        let ny = ((size.y / cell).floor() as i64 + 1).max(1);
        let mut grid = Self {
            min,
            cell,
            nx,
            ny,
            offset: Vec::new(),
            len: Vec::new(),
            items: Vec::new(),
        };
        let cells = (nx * ny) as usize;
        let mut count = vec![0u32; cells + 1];
        for e in ends.iter().flatten() {
            count[grid.key(*e) + 1] += 1;
        }
        for i in 0..cells {
            count[i + 1] += count[i];
        }
        let mut fill = count[..cells].to_vec();
        let mut items = vec![(Point2::ZERO, 0u32); ends.len() * 2];
        for (i, e) in ends.iter().enumerate() {
            for (k, p) in e.iter().enumerate() {
                let c = grid.key(*p);
                items[fill[c] as usize] = (*p, (i * 2 + k) as u32);
                fill[c] += 1;
            }
        }
        grid.len = (0..cells).map(|c| count[c + 1] - count[c]).collect();
        count.truncate(cells);
        grid.offset = count;
        grid.items = items;
        grid
    }

    fn key(&self, p: Point2) -> usize {
        let cx = (((p.x - self.min.x) / self.cell) as i64).clamp(0, self.nx - 1);
        let cy = (((p.y - self.min.y) / self.cell) as i64).clamp(0, self.ny - 1);
        (cy * self.nx + cx) as usize
    }

    fn remove(&mut self, p: Point2, id: u32) {
        let c = self.key(p);
        let off = self.offset[c] as usize;
        let len = self.len[c] as usize;
        if let Some(k) = self.items[off..off + len].iter().position(|it| it.1 == id) {
            self.items.swap(off + k, off + len - 1);
            self.len[c] -= 1;
        }
    }

    fn scan(&self, c: usize, p: Point2, best: &mut Option<(f64, u32)>) {
        let off = self.offset[c] as usize;
        for &(q, id) in &self.items[off..off + self.len[c] as usize] {
            let d = q.distance_squared(p);
            if best.is_none_or(|(bd, bi)| d < bd || (d == bd && id < bi)) {
                *best = Some((d, id));
            }
        }
    }

    fn nearest(&self, p: Point2) -> Option<u32> {
        let cx = ((p.x - self.min.x) / self.cell).floor().clamp(-1e15, 1e15) as i64;
        let cy = ((p.y - self.min.y) / self.cell).floor().clamp(-1e15, 1e15) as i64;
        let mut best: Option<(f64, u32)> = None;
        // Rings before r_min hold no cell of the grid; after r_max there are none left.
        let r_max = (cx.max(self.nx - 1 - cx).max(cy).max(self.ny - 1 - cy)).max(0);
        let r_min = ((-cx)
            .max(cx - (self.nx - 1))
            .max(-cy)
            .max(cy - (self.ny - 1)))
        .max(0);
        for r in r_min..=r_max {
            let (x0, x1, y0, y1) = (cx - r, cx + r, cy - r, cy + r);
            for y in y0.max(0)..=y1.min(self.ny - 1) {
                if y == y0 || y == y1 {
                    for x in x0.max(0)..=x1.min(self.nx - 1) {
                        self.scan((y * self.nx + x) as usize, p, &mut best);
                    }
                } else {
                    for x in [x0, x1] {
                        if (0..self.nx).contains(&x) {
                            self.scan((y * self.nx + x) as usize, p, &mut best);
                        }
                    }
                }
            }
            if let Some((d, _)) = best {
                let reach = r as f64 * self.cell;
                if d <= reach * reach {
                    break;
                }
            }
        }
        best.map(|(_, id)| id)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seg(a: (f64, f64), b: (f64, f64)) -> Polyline {
        Polyline::open(vec![Point2::new(a.0, a.1), Point2::new(b.0, b.1)])
    }

    #[test]
    fn nearest_first_and_reversed_when_closer() {
        let paths = vec![
            seg((10.0, 0.0), (11.0, 0.0)),
            seg((3.0, 0.0), (1.0, 0.0)),
            seg((50.0, 50.0), (5.0, 0.0)),
        ];
        let out = order(paths, Point2::ZERO, false);
        assert_eq!(
            out[0],
            seg((1.0, 0.0), (3.0, 0.0)),
            "reversed to start near home"
        );
        assert_eq!(out[1], seg((5.0, 0.0), (50.0, 50.0)));
        assert_eq!(
            out[2],
            seg((11.0, 0.0), (10.0, 0.0)),
            "entered from the end nearer (50, 50)"
        );
    }

    #[test]
    fn two_opt_never_lengthens() {
        // A zig-zag the greedy pass handles badly.
        let mut paths = Vec::new();
        for i in 0..40 {
            let x = (i * 7 % 40) as f64;
            paths.push(seg((x, 0.0), (x, 1.0)));
        }
        let travel = |ps: &[Polyline]| {
            let mut at = Point2::ZERO;
            let mut t = 0.0;
            for p in ps {
                t += at.distance(p.points[0]);
                at = *p.points.last().unwrap();
            }
            t
        };
        let greedy = order(paths.clone(), Point2::ZERO, false);
        let opt = order(paths, Point2::ZERO, true);
        assert!(travel(&opt) <= travel(&greedy) + 1e-9);
        assert_eq!(opt.len(), 40);
    }
}
