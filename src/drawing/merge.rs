//! Removal of duplicate and overlapping collinear segments.
//!
//! Each segment is given a canonical direction (from its lexicographically smaller end), then a
//! line key: its direction angle quantised to `tolerance / 1000` rad and its signed distance from
//! the origin quantised to `tolerance`. Segments with the same key lie on one line (within the
//! tolerance); their intervals along the line are sorted and overlapping or touching ones
//! (gaps up to `tolerance`) are merged. A merged segment keeps the original end points that
//! bound it, so exact corners stay exact. Lines that straddle a quantisation step are left
//! unmerged: the cost is a duplicate stroke, never lost ink.

use crate::geom::Point2;

/// A segment.
pub type Segment = (Point2, Point2);

/// Merges duplicate, reversed-duplicate and overlapping collinear segments. Zero-length segments
/// (dots) are returned unchanged at the end. Output order depends only on the input.
pub fn merge_collinear(segments: &[Segment], tolerance: f64) -> Vec<Segment> {
    let tol = tolerance.max(1e-12);
    let angle_step = tol / 1000.0;
    let mut dots = Vec::new();
    // (angle key, distance key, index) with the canonical segment.
    let mut keyed: Vec<(i64, i64, u32)> = Vec::with_capacity(segments.len());
    let mut canon: Vec<Segment> = Vec::with_capacity(segments.len());
    for &(a, b) in segments {
        let (a, b) = if (b.x, b.y) < (a.x, a.y) {
            (b, a)
        } else {
            (a, b)
        };
        let d = b - a;
        let len = d.length();
        if len <= 1e-12 {
            dots.push((a, b));
            continue;
        }
        let u = d / len;
        let theta = u.y.atan2(u.x);
        let dist = u.x * a.y - u.y * a.x;
        let i = canon.len() as u32;
        keyed.push((
            (theta / angle_step).round() as i64,
            (dist / tol).round() as i64,
            i,
        ));
        canon.push((a, b));
    }
    keyed.sort_unstable();
    let mut out = Vec::with_capacity(canon.len() + dots.len());
    let mut intervals: Vec<(f64, f64, u32)> = Vec::new();
    let mut start = 0;
    while start < keyed.len() {
        let key = (keyed[start].0, keyed[start].1);
        let mut end = start + 1;
        while end < keyed.len() && (keyed[end].0, keyed[end].1) == key {
            end += 1;
        }
        if end - start == 1 {
            out.push(canon[keyed[start].2 as usize]);
        } else {
            let (o, rb) = canon[keyed[start].2 as usize];
            let u = (rb - o).normalize();
            intervals.clear();
            intervals.extend(keyed[start..end].iter().map(|k| {
                let (a, b) = canon[k.2 as usize];
                (u.dot(a - o), u.dot(b - o), k.2)
            }));
            intervals.sort_unstable_by(|x, y| {
                x.0.total_cmp(&y.0)
                    .then(x.1.total_cmp(&y.1))
                    .then(x.2.cmp(&y.2))
            });
            let (mut s, mut e, first) = intervals[0];
            let mut from = canon[first as usize].0;
            let mut to = canon[first as usize].1;
            for &(t0, t1, i) in &intervals[1..] {
                if t0 <= e + tol {
                    if t1 > e {
                        e = t1;
                        to = canon[i as usize].1;
                    }
                } else {
                    out.push((from, to));
                    (s, e) = (t0, t1);
                    from = canon[i as usize].0;
                    to = canon[i as usize].1;
                }
            }
            let _ = s;
            out.push((from, to));
        }
        start = end;
    }
    out.extend(dots);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point2 {
        Point2::new(x, y)
    }

    #[test]
    fn reversed_duplicate_and_overlap_merge() {
        let segs = [
            (p(0.0, 0.0), p(2.0, 0.0)),
            (p(2.0, 0.0), p(0.0, 0.0)), // reversed duplicate
            (p(1.0, 0.0), p(3.0, 0.0)), // overlaps
            (p(5.0, 0.0), p(6.0, 0.0)), // same line, separate
            (p(0.0, 1.0), p(2.0, 1.0)), // parallel line
        ];
        let mut out = merge_collinear(&segs, 1e-6);
        out.sort_by(|a, b| a.0.x.total_cmp(&b.0.x).then(a.0.y.total_cmp(&b.0.y)));
        assert_eq!(
            out,
            vec![
                (p(0.0, 0.0), p(3.0, 0.0)),
                (p(0.0, 1.0), p(2.0, 1.0)),
                (p(5.0, 0.0), p(6.0, 0.0)),
            ]
        );
    }

    #[test]
    fn diagonal_pieces_and_dots() {
        let segs = [
            (p(0.0, 0.0), p(1.0, 1.0)),
            (p(3.0, 3.0), p(0.5, 0.5)),
            (p(4.0, 4.0), p(4.0, 4.0)),
        ];
        let out = merge_collinear(&segs, 1e-6);
        assert_eq!(
            out,
            vec![(p(0.0, 0.0), p(3.0, 3.0)), (p(4.0, 4.0), p(4.0, 4.0))]
        );
    }
}
