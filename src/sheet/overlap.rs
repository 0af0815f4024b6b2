//! ISO 128 line priority: a hidden piece lying along a visible line is not drawn.
//!
//! Seen face-on, the back edges of a box project onto its front edges: the hidden-line pass
//! rightly reports them hidden, but on paper a dashed line on top of a continuous one is noise
//! (and a plotter would draw it twice). Each hidden segment has the parts covered by collinear
//! visible segments (within a tolerance) cut away; what is left is joined into polylines again
//! so that the dash pattern runs on.

use crate::drawing::join;
use crate::drawing::Polyline;
use crate::geom::Point2;
use std::f64::consts::PI;

/// Angle window for candidate visible segments, radians (the exact test is by distance).
const ANGLE_WINDOW: f64 = 1e-3;

/// Direction angle in [0, π) of the segment `a → b` (the line's, not the segment's).
fn line_angle(a: Point2, b: Point2) -> f64 {
    let d = b - a;
    let t = d.y.atan2(d.x);
    let t = if t < 0.0 { t + PI } else { t };
    if t >= PI {
        0.0
    } else {
        t
    }
}

/// `hidden` without the parts that lie on `visible` segments (within `tolerance`, page mm), and
/// the length removed.
pub fn drop_covered(
    hidden: &[Polyline],
    visible: &[Polyline],
    tolerance: f64,
) -> (Vec<Polyline>, f64) {
    let mut lines: Vec<(f64, Point2, Point2)> = visible
        .iter()
        .flat_map(|l| l.segments())
        .filter(|(a, b)| (*b - *a).length() > 0.0)
        .map(|(a, b)| (line_angle(a, b), a, b))
        .collect();
    lines.sort_by(|x, y| x.0.total_cmp(&y.0));
    let window = |lo: f64, hi: f64| {
        let start = lines.partition_point(|l| l.0 < lo);
        let end = lines.partition_point(|l| l.0 <= hi);
        &lines[start..end]
    };
    let mut kept: Vec<(Point2, Point2)> = Vec::new();
    let mut removed = 0.0;
    for (a, b) in hidden.iter().flat_map(|l| l.segments()) {
        let d = b - a;
        let len2 = d.length_squared();
        if len2 == 0.0 {
            continue;
        }
        let len = len2.sqrt();
        let normal = Point2::new(-d.y, d.x) / len;
        let theta = line_angle(a, b);
        let mut candidates: Vec<&(f64, Point2, Point2)> =
            window(theta - ANGLE_WINDOW, theta + ANGLE_WINDOW)
                .iter()
                .collect();
        if theta < ANGLE_WINDOW {
            candidates.extend(window(PI - ANGLE_WINDOW, PI));
        }
        if theta > PI - ANGLE_WINDOW {
            candidates.extend(window(0.0, ANGLE_WINDOW));
        }
        let mut covered: Vec<(f64, f64)> = candidates
            .into_iter()
            .filter(|(_, p, q)| {
                (*p - a).dot(normal).abs() <= tolerance && (*q - a).dot(normal).abs() <= tolerance
            })
            .map(|(_, p, q)| {
                let (s, t) = ((*p - a).dot(d) / len2, (*q - a).dot(d) / len2);
                (s.min(t).max(0.0), s.max(t).min(1.0))
            })
            .filter(|(s, t)| t > s)
            .collect();
        covered.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut at = 0.0;
        let min_piece = tolerance / len;
        for (s, t) in covered {
            if s > at + min_piece {
                kept.push((a + d * at, a + d * s));
            }
            if t > at {
                removed += (t - at.max(s)) * len;
                at = t;
            }
        }
        if at < 1.0 - min_piece {
            kept.push((a + d * at, b));
        }
    }
    let mut joined = join::join(&kept, tolerance);
    for line in &mut joined {
        join::simplify(line, tolerance);
    }
    (joined, removed)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seg(a: (f64, f64), b: (f64, f64)) -> Polyline {
        Polyline::open(vec![Point2::new(a.0, a.1), Point2::new(b.0, b.1)])
    }

    #[test]
    fn covered_parts_go_and_the_rest_stays() {
        let hidden = vec![seg((0.0, 0.0), (10.0, 0.0)), seg((0.0, 5.0), (10.0, 5.0))];
        let visible = vec![
            seg((8.0, 0.0), (2.0, 0.0)),
            seg((0.0, 5.0005), (10.0, 5.0005)),
        ];
        let (kept, removed) = drop_covered(&hidden, &visible, 1e-3);
        let total: f64 = kept.iter().map(Polyline::length).sum();
        assert!((removed - 16.0).abs() < 1e-9, "{removed}");
        assert!((total - 4.0).abs() < 1e-9, "{total}");
        assert_eq!(kept.len(), 2);
        let (kept, removed) = drop_covered(&hidden, &[seg((0.0, 1.0), (10.0, 1.0))], 1e-3);
        assert_eq!(removed, 0.0);
        assert_eq!(kept.iter().map(Polyline::length).sum::<f64>(), 20.0);
    }

    #[test]
    fn lines_near_the_horizontal_from_either_side_are_one_direction() {
        let hidden = vec![seg((0.0, 0.0), (10.0, 1e-7))];
        let visible = vec![seg((10.0, -1e-7), (0.0, 0.0))];
        let (kept, removed) = drop_covered(&hidden, &visible, 1e-3);
        assert!(kept.is_empty(), "{kept:?}");
        assert!((removed - 10.0).abs() < 1e-6);
    }
}
