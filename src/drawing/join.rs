//! Joining segments whose ends meet into polylines, and dropping collinear vertices.
//!
//! End points are snapped to a grid of `tolerance` cells (ends in one cell meet; ends in
//! neighbouring cells are not joined — a pen lift, never lost ink). At each meeting point the
//! ends are paired greedily, straightest continuation first, so a crossing of two lines stays
//! two straight lines. Chains are then walked from their free ends; what remains are cycles,
//! returned as closed polylines.

use super::merge::Segment;
use crate::drawing::Polyline;
use crate::geom::Point2;

const NONE: u32 = u32::MAX;

/// Joins `segments` into polylines (see the module docs). Deterministic.
pub fn join(segments: &[Segment], tolerance: f64) -> Vec<Polyline> {
    let tol = tolerance.max(1e-12);
    let mut out = Vec::new();
    let (segs, dots): (Vec<Segment>, Vec<Segment>) = segments
        .iter()
        .partition(|(a, b)| (*b - *a).length() > 1e-12);
    let end_point = |e: u32| {
        let s = segs[(e / 2) as usize];
        if e % 2 == 0 {
            s.0
        } else {
            s.1
        }
    };
    let mut ends: Vec<(i64, i64, u32)> = (0..segs.len() as u32 * 2)
        .map(|e| {
            let p = end_point(e);
            ((p.x / tol).round() as i64, (p.y / tol).round() as i64, e)
        })
        .collect();
    ends.sort_unstable();
    let mut partner = vec![NONE; segs.len() * 2];
    let mut start = 0;
    let mut pairs: Vec<(f64, u32, u32)> = Vec::new();
    while start < ends.len() {
        let mut end = start + 1;
        while end < ends.len() && ends[end].0 == ends[start].0 && ends[end].1 == ends[start].1 {
            end += 1;
        }
        let group = &ends[start..end];
        if group.len() == 2 {
            partner[group[0].2 as usize] = group[1].2;
            partner[group[1].2 as usize] = group[0].2;
        } else if group.len() > 2 {
            let out_dir = |e: u32| {
                let s = segs[(e / 2) as usize];
                let d = if e % 2 == 0 { s.1 - s.0 } else { s.0 - s.1 };
                d.normalize()
            };
            pairs.clear();
            for (i, x) in group.iter().enumerate().take(64) {
                for y in &group[i + 1..group.len().min(64)] {
                    pairs.push((out_dir(x.2).dot(out_dir(y.2)), x.2, y.2));
                }
            }
            pairs.sort_unstable_by(|a, b| {
                a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2))
            });
            for &(_, x, y) in &pairs {
                if partner[x as usize] == NONE && partner[y as usize] == NONE && x / 2 != y / 2 {
                    partner[x as usize] = y;
                    partner[y as usize] = x;
                }
            }
        }
        start = end;
    }
    let mut used = vec![false; segs.len()];
    let walk = |entry: u32, used: &mut Vec<bool>| -> (Vec<Point2>, bool) {
        let mut points = vec![end_point(entry)];
        let mut e = entry;
        loop {
            let s = e / 2;
            used[s as usize] = true;
            let exit = e ^ 1;
            points.push(end_point(exit));
            let next = partner[exit as usize];
            if next == NONE {
                return (points, false);
            }
            if used[(next / 2) as usize] {
                return (points, next == entry);
            }
            e = next;
        }
    };
    // Open chains from free ends, in end order.
    for e in 0..segs.len() as u32 * 2 {
        if partner[e as usize] == NONE && !used[(e / 2) as usize] {
            let (points, _) = walk(e, &mut used);
            out.push(Polyline::open(points));
        }
    }
    // Cycles.
    for s in 0..segs.len() as u32 {
        if !used[s as usize] {
            let (mut points, closed) = walk(s * 2, &mut used);
            if closed && points.len() > 3 {
                points.pop();
                out.push(Polyline::closed(points));
            } else {
                out.push(Polyline::open(points));
            }
        }
    }
    out.extend(dots.into_iter().map(|(a, b)| Polyline::open(vec![a, b])));
    out
}

/// Drops intermediate vertices that lie within `tolerance` of the chord joining their
/// neighbours (and between them, so that a back-track is kept). Every dropped vertex stays
/// within `tolerance` of the final line.
pub fn simplify(line: &mut Polyline, tolerance: f64) {
    if line.points.len() < 3 {
        return;
    }
    let pts = std::mem::take(&mut line.points);
    let mut kept = vec![pts[0]];
    let mut dropped: Vec<Point2> = Vec::new();
    for i in 1..pts.len() - 1 {
        let a = *kept.last().unwrap_or(&pts[0]);
        let c = pts[i + 1];
        dropped.push(pts[i]);
        let ok = dropped.len() <= 64 && dropped.iter().all(|b| near_chord(a, *b, c, tolerance));
        if !ok {
            kept.push(pts[i]);
            dropped.clear();
        }
    }
    kept.push(pts[pts.len() - 1]);
    line.points = kept;
}

fn near_chord(a: Point2, b: Point2, c: Point2, tol: f64) -> bool {
    let d = c - a;
    let len2 = d.length_squared();
    if len2 == 0.0 {
        return false;
    }
    let t = (b - a).dot(d) / len2;
    if !(0.0..=1.0).contains(&t) {
        return false;
    }
    (a + d * t - b).length() <= tol
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2 {
        Point2::new(x, y)
    }

    #[test]
    fn square_from_pieces_becomes_closed() {
        let segs = [
            (p(0.0, 0.0), p(1.0, 0.0)),
            (p(1.0, 1.0), p(1.0, 0.0)),
            (p(0.0, 1.0), p(1.0, 1.0)),
            (p(0.0, 0.0), p(0.0, 1.0)),
        ];
        let out = join(&segs, 1e-6);
        assert_eq!(out.len(), 1);
        assert!(out[0].closed);
        assert_eq!(out[0].points.len(), 4);
        assert!((out[0].length() - 4.0).abs() < 1e-12);
    }

    #[test]
    fn a_cross_stays_two_straight_lines() {
        let segs = [
            (p(-1.0, 0.0), p(0.0, 0.0)),
            (p(0.0, 0.0), p(0.0, 1.0)),
            (p(0.0, 0.0), p(1.0, 0.0)),
            (p(0.0, -1.0), p(0.0, 0.0)),
        ];
        let out = join(&segs, 1e-6);
        assert_eq!(out.len(), 2);
        for l in &out {
            assert_eq!(l.points.len(), 3);
            let d = l.points[2] - l.points[0];
            assert!((d.length() - 2.0).abs() < 1e-12, "straight through: {l:?}");
        }
    }

    #[test]
    fn simplify_drops_only_collinear_vertices() {
        let mut l = Polyline::open(vec![
            p(0.0, 0.0),
            p(1.0, 0.0),
            p(2.0, 1e-9),
            p(3.0, 0.0),
            p(3.0, 1.0),
        ]);
        simplify(&mut l, 1e-6);
        assert_eq!(l.points, vec![p(0.0, 0.0), p(3.0, 0.0), p(3.0, 1.0)]);
        let mut back = Polyline::open(vec![p(0.0, 0.0), p(2.0, 0.0), p(1.0, 0.0)]);
        simplify(&mut back, 1e-6);
        assert_eq!(back.points.len(), 3, "a back-track is ink");
    }
}
