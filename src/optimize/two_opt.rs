//! Order improvement of the plotter stage: 2-opt with neighbour lists, then Or-opt, over path
//! end points; and the greedy matching of close ends that gives it a good start.
//!
//! The plot is seen as a cycle over the paths' end points: home, then each path's entry and
//! exit, back to home. Edges alternate between a path (fixed) and a pen-up travel. A 2-opt move
//! removes two travel edges `(t1, t2)`, `(t3, t4)` and adds `(t1, t3)`, `(t2, t4)`; the run
//! between them is reversed, which turns each of its paths around — the fixed path edges stay.
//! Candidates for `t3` are the [`NEIGHBOURS`] nearest end points of `t1` (a uniform grid finds
//! them) closer than the removed edge; a queue of "don't look" bits revisits only the ends of
//! changed edges. The shorter side of the cycle is reversed, and a move whose shorter side is
//! longer than [`MAX_REVERSAL`] end points is skipped, which bounds the time on large inputs.
//! Or-opt then moves runs of one to three paths, either way round, next to a neighbour of one of
//! their ends, on a linked list (each move is local, nothing is shifted).
//!
//! [`greedy_chains`] links ends shortest-first (each end at most once, no loops) into chains —
//! a start with fewer long jumps than nearest neighbour, so fewer long reversals are needed.
//!
//! The cycle's return to home is part of what is minimised (it is not plotted); the caller keeps
//! the result only when the plotted travel falls. The result depends only on the input.

use crate::geom::Point2;
use std::collections::VecDeque;

/// Nearest end points tried for each end.
pub const NEIGHBOURS: usize = 8;

/// Longest run (in end points) that one move may reverse.
pub const MAX_REVERSAL: usize = 20_000;

/// The end points as the cycle's vertices: 2k and 2k + 1 are path k's start and end, 2n and
/// 2n + 1 are home.
pub fn vertices(ends: &[[Point2; 2]], home: Point2) -> Vec<Point2> {
    let mut v: Vec<Point2> = ends.iter().flatten().copied().collect();
    v.extend([home, home]);
    v
}

/// The [`NEIGHBOURS`] nearest vertices of each vertex (see [`vertices`]), flat, nearest first,
/// `u32::MAX` where there are fewer.
pub fn neighbours(vertices: &[Point2]) -> Vec<u32> {
    nearest_neighbours(vertices, NEIGHBOURS)
}

/// Improves the order `seq` (path index, reversed) of paths with end points `ends`, starting
/// from `home`; `neighbours` from [`neighbours`] over [`vertices`]. Returns the improved order.
pub fn improve(
    seq: &[(u32, bool)],
    ends: &[[Point2; 2]],
    home: Point2,
    neighbours: &[u32],
) -> Vec<(u32, bool)> {
    let n = seq.len();
    if n < 3 || neighbours.len() != (2 * n + 2) * NEIGHBOURS {
        return seq.to_vec();
    }
    // Vertex 2k, 2k+1: path k's start and end; vertices 2n, 2n+1: home.
    let point = |v: u32| -> Point2 {
        let (k, e) = ((v / 2) as usize, (v % 2) as usize);
        if k == n {
            home
        } else {
            ends[k][e]
        }
    };
    let mut tour: Vec<u32> = Vec::with_capacity(2 * n + 2);
    tour.extend([2 * n as u32, 2 * n as u32 + 1]);
    for &(k, rev) in seq {
        let (a, b) = if rev {
            (2 * k + 1, 2 * k)
        } else {
            (2 * k, 2 * k + 1)
        };
        tour.extend([a, b]);
    }
    let points: Vec<Point2> = (0..tour.len() as u32).map(point).collect();
    let m = tour.len();
    let mut pos = vec![0u32; m];
    for (i, &v) in tour.iter().enumerate() {
        pos[v as usize] = i as u32;
    }
    let dist = |a: u32, b: u32| points[a as usize].distance(points[b as usize]);
    let succ = |pos: &[u32], tour: &[u32], v: u32| tour[(pos[v as usize] as usize + 1) % m];
    let pred = |pos: &[u32], tour: &[u32], v: u32| tour[(pos[v as usize] as usize + m - 1) % m];
    let mut queued = vec![true; m];
    let mut queue: VecDeque<u32> = tour.iter().copied().collect();
    while let Some(t1) = queue.pop_front() {
        queued[t1 as usize] = false;
        // Each end has one travel edge: to its successor or to its predecessor.
        let forward = succ(&pos, &tour, t1) != (t1 ^ 1);
        let t2 = if forward {
            succ(&pos, &tour, t1)
        } else {
            pred(&pos, &tour, t1)
        };
        let g1 = dist(t1, t2);
        let mut applied = None;
        let k0 = t1 as usize * NEIGHBOURS;
        for &t3 in &neighbours[k0..k0 + NEIGHBOURS] {
            if t3 == u32::MAX {
                break;
            }
            let d13 = dist(t1, t3);
            if d13 >= g1 {
                break;
            }
            if t3 == t2 || t3 == (t1 ^ 1) {
                continue;
            }
            let t4 = if forward {
                succ(&pos, &tour, t3)
            } else {
                pred(&pos, &tour, t3)
            };
            // (t3, t4) must be a travel edge in the same direction for one cycle to remain.
            if t4 == (t3 ^ 1) || t4 == t1 {
                continue;
            }
            let gain = g1 + dist(t3, t4) - d13 - dist(t2, t4);
            if gain > 1e-9 {
                // Reverse t2..t3 (forward) or t3..t2 (backward), whichever side is shorter.
                let (from, to) = if forward { (t2, t3) } else { (t3, t2) };
                let (i, j) = (pos[from as usize] as usize, pos[to as usize] as usize);
                let inside = (j + m - i) % m + 1;
                let (i, j, len) = if inside * 2 <= m {
                    (i, j, inside)
                } else {
                    ((j + 1) % m, (i + m - 1) % m, m - inside)
                };
                if len > MAX_REVERSAL {
                    continue;
                }
                reverse(&mut tour, &mut pos, i, j, len);
                applied = Some([t1, t2, t3, t4]);
                break;
            }
        }
        if let Some(vs) = applied {
            for v in vs {
                if !queued[v as usize] {
                    queued[v as usize] = true;
                    queue.push_back(v);
                }
            }
        }
    }
    // Or-opt on a linked list: its moves are local, so no run is reversed or shifted.
    let mut next = vec![0u32; m];
    let mut prev = vec![0u32; m];
    for i in 0..m {
        next[tour[i] as usize] = tour[(i + 1) % m];
        prev[tour[(i + 1) % m] as usize] = tour[i];
    }
    or_opt(&mut next, &mut prev, &points, neighbours, n);
    // Read the cycle from home: home's two vertices are adjacent; go away from them.
    let h = 2 * n as u32;
    let mut v = if next[h as usize] == h + 1 { h + 1 } else { h };
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        let a = next[v as usize];
        v = next[a as usize];
        out.push((a / 2, a % 2 == 1));
    }
    out
}

/// Or-opt: moves a run of one to three paths (either way round) between two other ends when
/// that shortens the cycle; candidates are the neighbours of the run's two ends.
fn or_opt(next: &mut [u32], prev: &mut [u32], points: &[Point2], neighbours: &[u32], n: usize) {
    let m = next.len();
    let dist = |a: u32, b: u32| points[a as usize].distance(points[b as usize]);
    let home = 2 * n as u32;
    for _pass in 0..4 {
        let mut improved = false;
        for s1 in 0..m as u32 {
            for len in 1..=3 {
                // The run starts at an entry: its path edge goes forward.
                if next[s1 as usize] != (s1 ^ 1) || s1 / 2 == home / 2 {
                    break;
                }
                let mut s2 = s1 ^ 1;
                let mut ok = true;
                for _ in 1..len {
                    let e = next[s2 as usize];
                    if e / 2 == home / 2 || next[e as usize] != (e ^ 1) {
                        ok = false;
                        break;
                    }
                    s2 = e ^ 1;
                }
                if !ok {
                    break;
                }
                let (a, b) = (prev[s1 as usize], next[s2 as usize]);
                if a == s2 || b == s1 {
                    break;
                }
                let removal = dist(a, s1) + dist(s2, b) - dist(a, b);
                if removal <= 1e-9 {
                    continue;
                }
                let inside = |v: u32| {
                    let mut x = s1;
                    loop {
                        if x == v {
                            return true;
                        }
                        if x == s2 {
                            return false;
                        }
                        x = next[x as usize];
                    }
                };
                let mut best: Option<(f64, u32, u32, bool)> = None;
                for &end in &[s1, s2] {
                    let k0 = end as usize * NEIGHBOURS;
                    for &c in &neighbours[k0..k0 + NEIGHBOURS] {
                        if c == u32::MAX || dist(end, c) >= removal {
                            break;
                        }
                        // c's travel edge, as (u → w) in the list's direction.
                        let (u, w) = if next[c as usize] != (c ^ 1) {
                            (c, next[c as usize])
                        } else {
                            (prev[c as usize], c)
                        };
                        if inside(u) || inside(w) || (u == a && w == s1) || (u == s2 && w == b) {
                            continue;
                        }
                        let base = dist(u, w);
                        let forward = dist(u, s1) + dist(s2, w) - base;
                        let backward = dist(u, s2) + dist(s1, w) - base;
                        let (cost, rev) = if backward < forward {
                            (backward, true)
                        } else {
                            (forward, false)
                        };
                        if cost < removal - 1e-9 && best.is_none_or(|b| cost < b.0) {
                            best = Some((cost, u, w, rev));
                        }
                    }
                }
                let Some((_, u, w, rev)) = best else {
                    continue;
                };
                next[a as usize] = b;
                prev[b as usize] = a;
                let (first, last) = if rev {
                    // Turn the run round: swap each vertex's links.
                    let mut x = s1;
                    loop {
                        let after = next[x as usize];
                        let (nx, px) = (next[x as usize], prev[x as usize]);
                        next[x as usize] = px;
                        prev[x as usize] = nx;
                        if x == s2 {
                            break;
                        }
                        x = after;
                    }
                    (s2, s1)
                } else {
                    (s1, s2)
                };
                next[u as usize] = first;
                prev[first as usize] = u;
                next[last as usize] = w;
                prev[w as usize] = last;
                improved = true;
                break;
            }
        }
        if !improved {
            break;
        }
    }
}

/// Chains of paths from greedy matching: candidate links between each end and its
/// [`NEIGHBOURS`] nearest ends of other paths, shortest first, are kept when both ends are still
/// free and the link closes no loop. Each chain is a sequence of (path, reversed); every path
/// is in exactly one chain.
pub fn greedy_chains(
    ends: &[[Point2; 2]],
    vertices: &[Point2],
    neighbours: &[u32],
) -> Vec<Vec<(u32, bool)>> {
    let n = ends.len();
    let points = &vertices[..2 * n];
    let mut links: Vec<(f64, u32, u32)> = Vec::with_capacity(points.len() * NEIGHBOURS / 2);
    for (u, list) in neighbours.chunks(NEIGHBOURS).take(2 * n).enumerate() {
        for &v in list {
            // Home (2n, 2n + 1) is not linked.
            if (u as u32) < v && (v as usize) < 2 * n {
                links.push((points[u].distance(points[v as usize]), u as u32, v));
            }
        }
    }
    links.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    let mut partner = vec![u32::MAX; points.len()];
    let mut parent: Vec<u32> = (0..n as u32).collect();
    fn root(parent: &mut [u32], mut k: u32) -> u32 {
        while parent[k as usize] != k {
            let up = parent[parent[k as usize] as usize];
            parent[k as usize] = up;
            k = up;
        }
        k
    }
    for (_, u, v) in links {
        if partner[u as usize] != u32::MAX || partner[v as usize] != u32::MAX {
            continue;
        }
        let (ru, rv) = (root(&mut parent, u / 2), root(&mut parent, v / 2));
        if ru == rv {
            continue;
        }
        parent[ru as usize] = rv;
        partner[u as usize] = v;
        partner[v as usize] = u;
    }
    let mut seen = vec![false; n];
    let mut chains = Vec::new();
    for start in 0..points.len() as u32 {
        if seen[(start / 2) as usize] || partner[start as usize] != u32::MAX {
            continue;
        }
        let mut chain = Vec::new();
        let mut entry = start;
        loop {
            let k = entry / 2;
            seen[k as usize] = true;
            chain.push((k, entry % 2 == 1));
            let next = partner[(entry ^ 1) as usize];
            if next == u32::MAX {
                break;
            }
            entry = next;
        }
        chains.push(chain);
    }
    chains
}

/// Reverses the cyclic run of `len` vertices from position `i` to `j`.
fn reverse(tour: &mut [u32], pos: &mut [u32], mut i: usize, mut j: usize, len: usize) {
    let m = tour.len();
    for _ in 0..len / 2 {
        tour.swap(i, j);
        pos[tour[i] as usize] = i as u32;
        pos[tour[j] as usize] = j as u32;
        i = (i + 1) % m;
        j = (j + m - 1) % m;
    }
}

/// For each point, up to `k` nearest other points (nearest first; ties by index), excluding
/// its mate (`i ^ 1`, the other end of the same path), flat with `u32::MAX` padding.
fn nearest_neighbours(points: &[Point2], k: usize) -> Vec<u32> {
    let mut lo = Point2::splat(f64::INFINITY);
    let mut hi = Point2::splat(f64::NEG_INFINITY);
    for p in points {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    let size = (hi - lo).max(Point2::splat(1e-9));
    // About k / 2 points per cell: the 3 × 3 block around a point usually holds the k nearest.
    let per_cell = (k as f64 / 2.0).max(1.0);
    let cell = ((size.x * size.y) * per_cell / points.len() as f64)
        .sqrt()
        .max(size.x.max(size.y) / 2048.0);
    let nx = ((size.x / cell) as usize + 1).max(1);
    let ny = ((size.y / cell) as usize + 1).max(1);
    let key = |p: Point2| {
        let cx = (((p.x - lo.x) / cell) as usize).min(nx - 1);
        let cy = (((p.y - lo.y) / cell) as usize).min(ny - 1);
        (cx, cy)
    };
    let mut start = vec![0u32; nx * ny + 1];
    for p in points {
        let (cx, cy) = key(*p);
        start[cy * nx + cx + 1] += 1;
    }
    for c in 0..nx * ny {
        start[c + 1] += start[c];
    }
    let mut fill = start.clone();
    let mut items = vec![0u32; points.len()];
    for (i, p) in points.iter().enumerate() {
        let (cx, cy) = key(*p);
        let c = cy * nx + cx;
        items[fill[c] as usize] = i as u32;
        fill[c] += 1;
    }
    let mut out = vec![u32::MAX; points.len() * k];
    let mut best: Vec<(f64, u32)> = Vec::with_capacity(8 * k);
    let order = |a: &(f64, u32), b: &(f64, u32)| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1));
    for (i, p) in points.iter().enumerate() {
        best.clear();
        let (cx, cy) = key(*p);
        let mut r = 0usize;
        loop {
            let (x0, x1) = (cx.saturating_sub(r), (cx + r).min(nx - 1));
            let (y0, y1) = (cy.saturating_sub(r), (cy + r).min(ny - 1));
            for y in y0..=y1 {
                let edge_row = y + r == cy || y == cy + r;
                // On the ring: every cell of its top and bottom rows, else its two sides.
                let sides = [cx.checked_sub(r), Some(cx + r).filter(|x| *x < nx)];
                let mut scan = |x: usize| {
                    let c = y * nx + x;
                    for &q in &items[start[c] as usize..start[c + 1] as usize] {
                        if q as usize != i && q as usize != (i ^ 1) {
                            best.push((points[q as usize].distance_squared(*p), q));
                        }
                    }
                };
                if edge_row {
                    (x0..=x1).for_each(&mut scan);
                } else {
                    let [a, b] = sides;
                    a.into_iter().for_each(&mut scan);
                    b.filter(|_| r > 0).into_iter().for_each(&mut scan);
                }
            }
            let covered = cx <= r && cy <= r && cx + r >= nx - 1 && cy + r >= ny - 1;
            if best.len() >= k || covered {
                if best.len() > k {
                    best.select_nth_unstable_by(k - 1, order);
                    best.truncate(k);
                }
                // Points in rings not yet scanned are at least r · cell away.
                let reach = r as f64 * cell;
                let kth = best.iter().map(|b| b.0).fold(0.0, f64::max);
                if covered || (best.len() == k && kth <= reach * reach) {
                    break;
                }
            }
            r += 1;
        }
        best.sort_unstable_by(order);
        for (slot, b) in out[i * k..].iter_mut().zip(&best) {
            *slot = b.1;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn travel(seq: &[(u32, bool)], ends: &[[Point2; 2]], home: Point2) -> f64 {
        let mut at = home;
        let mut t = 0.0;
        for &(k, rev) in seq {
            let e = ends[k as usize];
            let (a, b) = if rev { (e[1], e[0]) } else { (e[0], e[1]) };
            t += at.distance(a);
            at = b;
        }
        t
    }

    /// A small deterministic generator (no dependency).
    fn lcg(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*state >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn a_permutation_that_shortens_random_segments() {
        let mut s = 7u64;
        let ends: Vec<[Point2; 2]> = (0..3000)
            .map(|_| {
                let a = Point2::new(lcg(&mut s) * 190.0, lcg(&mut s) * 277.0);
                let t = lcg(&mut s) * std::f64::consts::TAU;
                [a, a + Point2::from_angle(t) * (1.0 + 4.0 * lcg(&mut s))]
            })
            .collect();
        let start: Vec<(u32, bool)> = (0..ends.len() as u32).map(|k| (k, false)).collect();
        let nb = neighbours(&vertices(&ends, Point2::ZERO));
        let better = improve(&start, &ends, Point2::ZERO, &nb);
        let mut seen: Vec<u32> = better.iter().map(|x| x.0).collect();
        seen.sort_unstable();
        assert_eq!(
            seen,
            (0..ends.len() as u32).collect::<Vec<_>>(),
            "a permutation"
        );
        let (before, after) = (
            travel(&start, &ends, Point2::ZERO),
            travel(&better, &ends, Point2::ZERO),
        );
        assert!(after < 0.2 * before, "{before} → {after}");
        assert_eq!(
            improve(&start, &ends, Point2::ZERO, &nb),
            better,
            "deterministic"
        );
    }

    #[test]
    fn greedy_chains_cover_every_path_once_and_link_close_ends() {
        // Unit segments along a line, shuffled: the chains rebuild the line.
        let ends: Vec<[Point2; 2]> = [3, 0, 4, 1, 2]
            .iter()
            .map(|&i| [Point2::new(i as f64, 0.0), Point2::new(i as f64 + 1.0, 0.0)])
            .collect();
        let v = vertices(&ends, Point2::new(-5.0, 0.0));
        let chains = greedy_chains(&ends, &v, &neighbours(&v));
        assert_eq!(chains.len(), 1, "{chains:?}");
        let mut seen: Vec<u32> = chains[0].iter().map(|c| c.0).collect();
        seen.sort_unstable();
        assert_eq!(seen, vec![0, 1, 2, 3, 4]);
    }

    #[test]
    fn neighbours_are_the_nearest_and_skip_the_mate() {
        let pts: Vec<Point2> = (0..40)
            .map(|i| Point2::new((i * 7 % 40) as f64, (i % 3) as f64))
            .collect();
        let nb = nearest_neighbours(&pts, 5);
        for (i, list) in nb.chunks(5).enumerate() {
            let mut brute: Vec<(f64, u32)> = (0..pts.len() as u32)
                .filter(|&q| q as usize != i && q as usize != (i ^ 1))
                .map(|q| (pts[q as usize].distance_squared(pts[i]), q))
                .collect();
            brute.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            let want: Vec<u32> = brute.iter().take(5).map(|b| b.1).collect();
            assert_eq!(list, &want[..], "point {i}");
        }
    }
}
