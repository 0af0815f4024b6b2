//! Dash patterns along a path, as SVG's `stroke-dasharray` applies them.

use crate::geom::Point2;

/// Most dashes one path is cut into; a finer pattern draws the path solid.
const MAX_DASHES: f64 = 1e7;

/// Splits the path `points` (closed: with the side back to the first point) into its "on"
/// dashes for `pattern` (on, off, on, off, … lengths in the path's units). As in SVG, a pattern
/// of odd length is repeated to make it even, the pattern starts afresh at the path's first
/// point, and a zero-length "on" dash yields a zero-length piece (a dot with round caps).
///
/// The path comes back whole (solid) when the pattern is empty, sums to zero, holds a negative or
/// non-finite value, or would cut the path into more than ten million dashes.
pub fn dash_polyline(points: &[Point2], closed: bool, pattern: &[f64]) -> Vec<Vec<Point2>> {
    let mut path: Vec<Point2> = points.to_vec();
    if closed && path.len() > 2 {
        path.push(path[0]);
    }
    let period: f64 = pattern.iter().sum::<f64>() * if pattern.len() % 2 == 1 { 2.0 } else { 1.0 };
    let length: f64 = path.windows(2).map(|w| (w[1] - w[0]).length()).sum();
    let valid = !pattern.is_empty()
        && pattern.iter().all(|d| d.is_finite() && *d >= 0.0)
        && period > 0.0
        && length.is_finite()
        && length / period <= MAX_DASHES;
    if !valid {
        return vec![path];
    }
    let pattern: Vec<f64> = if pattern.len() % 2 == 1 {
        pattern.iter().chain(pattern).copied().collect()
    } else {
        pattern.to_vec()
    };
    let mut out = Vec::new();
    let mut index = 0; // current pattern entry; even entries are "on"
    let mut left = pattern[0]; // length left in the current entry
    let mut current: Vec<Point2> = vec![path[0]];
    for w in path.windows(2) {
        let (a, b) = (w[0], w[1]);
        let seg = (b - a).length();
        let mut t = 0.0; // distance along this segment done
        while seg - t > left {
            t += left;
            let p = a + (b - a) * (t / seg);
            if index % 2 == 0 {
                current.push(p);
                out.push(std::mem::take(&mut current));
            } else {
                current = vec![p];
            }
            index = (index + 1) % pattern.len();
            left = pattern[index];
        }
        left -= seg - t;
        if index % 2 == 0 {
            current.push(b);
        }
    }
    if index % 2 == 0 && current.len() >= 2 {
        out.push(current);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lengths(pieces: &[Vec<Point2>]) -> Vec<f64> {
        pieces
            .iter()
            .map(|p| p.windows(2).map(|w| (w[1] - w[0]).length()).sum())
            .collect()
    }

    #[test]
    fn dashes_a_line_and_turns_corners() {
        let line = [Point2::ZERO, Point2::new(10.0, 0.0)];
        let d = dash_polyline(&line, false, &[3.0, 1.0]);
        assert_eq!(lengths(&d), vec![3.0, 3.0, 2.0]);
        assert_eq!(d[1][0], Point2::new(4.0, 0.0));
        // A dash running round a corner keeps the corner point.
        let corner = [Point2::ZERO, Point2::new(2.0, 0.0), Point2::new(2.0, 5.0)];
        let d = dash_polyline(&corner, false, &[3.0, 1.0]);
        assert_eq!(
            d[0],
            vec![Point2::ZERO, Point2::new(2.0, 0.0), Point2::new(2.0, 1.0)]
        );
        assert_eq!(
            lengths(&d),
            vec![3.0, 3.0],
            "3 on, 1 off, 3 on over 7 units"
        );
    }

    #[test]
    fn odd_patterns_repeat_and_closed_paths_close() {
        let line = [Point2::ZERO, Point2::new(10.0, 0.0)];
        // [2] means 2 on, 2 off.
        assert_eq!(
            lengths(&dash_polyline(&line, false, &[2.0])),
            vec![2.0, 2.0, 2.0]
        );
        // [1, 2, 3] means 1 on 2 off 3 on 1 off 2 on 3 off.
        assert_eq!(
            lengths(&dash_polyline(&line, false, &[1.0, 2.0, 3.0])),
            vec![1.0, 3.0, 2.0]
        );
        let square = [Point2::ZERO, Point2::X, Point2::ONE, Point2::Y];
        let total: f64 = lengths(&dash_polyline(&square, true, &[0.5, 0.5]))
            .iter()
            .sum();
        assert!((total - 2.0).abs() < 1e-12, "half of the 4-unit outline");
    }

    #[test]
    fn degenerate_patterns_draw_solid() {
        let line = [Point2::ZERO, Point2::new(10.0, 0.0)];
        for p in [
            &[][..],
            &[0.0, 0.0],
            &[1.0, -1.0],
            &[f64::NAN],
            &[1e-9, 1e-9],
        ] {
            assert_eq!(dash_polyline(&line, false, p), vec![line.to_vec()], "{p:?}");
        }
    }
}
