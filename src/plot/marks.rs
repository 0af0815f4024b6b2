//! Curve styles of a 2D plot (gnuplot's `with lines|points|linespoints|impulses|dots`,
//! `yerrorbars|xerrorbars`, `vectors`), the point marks, error-bar caps and arrow heads, drawn
//! with strokes so that a pen plotter draws them too.

use crate::geom::Point2;

/// How a curve is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CurveStyle {
    /// Straight lines between points (functions: refined where they bend).
    #[default]
    Lines,
    /// A mark at every point.
    Points,
    /// Lines and marks.
    LinesPoints,
    /// A vertical line from y = 0 to every point.
    Impulses,
    /// A tiny cross at every point.
    Dots,
    /// Error bars: every run is `[point, low end, high end]`; a bar from end to end with
    /// gnuplot's caps (a tic long, across the bar) and the point's mark. `vertical`: bars
    /// along y (`yerrorbars`), otherwise along x.
    ErrorBars {
        /// Along y.
        vertical: bool,
    },
    /// Arrows: every run is `[tail, tip]`, a line with gnuplot's default open arrow head.
    Vectors,
}

impl CurveStyle {
    /// Whether the style joins the points with lines.
    pub fn has_lines(&self) -> bool {
        matches!(self, CurveStyle::Lines | CurveStyle::LinesPoints)
    }

    /// Whether the style puts a mark on every point.
    pub fn has_marks(&self) -> bool {
        matches!(
            self,
            CurveStyle::Points | CurveStyle::LinesPoints | CurveStyle::Dots
        )
    }
}

/// The caps of an error bar from `low` to `high` (page points): a stroke across each end,
/// `width` long (gnuplot's `set errorbars` size 1: a tic, `h_tic`).
pub fn error_bar_caps(low: Point2, high: Point2, width: f64) -> Vec<Vec<Point2>> {
    let d = high - low;
    let len = d.length();
    if len <= 0.0 || width <= 0.0 {
        return Vec::new();
    }
    let across = Point2::new(-d.y, d.x) * (0.5 * width / len);
    vec![
        vec![low - across, low + across],
        vec![high - across, high + across],
    ]
}

/// gnuplot's default arrow head at `tip` of an arrow from `tail` (page points): two limbs at
/// 15° to the shaft, 0.3 of its length but at least 0.3 and at most 2 tics (`tic` long; term.c's
/// `HEAD_COEFF`, `HEAD_SHORT_LIMIT`, `HEAD_LONG_LIMIT`), open as `set style arrow` draws by
/// default (`nofilled`). One stroke; none for an arrow of no length.
pub fn arrow_head(tail: Point2, tip: Point2, tic: f64) -> Option<Vec<Point2>> {
    let back = tail - tip;
    let len = back.length();
    if len <= f64::EPSILON {
        return None;
    }
    let coeff = (0.3f64).min(2.0 * tic / len).max(0.3 * tic / len);
    let (sin, cos) = 15f64.to_radians().sin_cos();
    let turn = |s: f64| Point2::new(cos * back.x - s * back.y, s * back.x + cos * back.y) * coeff;
    Some(vec![tip + turn(sin), tip, tip + turn(-sin)])
}

/// The strokes of point type `kind` (gnuplot's numbering, from 1: `+`, `×`, `*`, square,
/// filled square drawn as a square with a cross, circle, …, cycling after 8) centred on `at`,
/// `size` mm across.
pub fn mark(kind: usize, at: Point2, size: f64) -> Vec<Vec<Point2>> {
    let h = size / 2.0;
    let p = |x: f64, y: f64| at + Point2::new(x * h, y * h);
    let plus = || {
        vec![
            vec![p(-1.0, 0.0), p(1.0, 0.0)],
            vec![p(0.0, -1.0), p(0.0, 1.0)],
        ]
    };
    let cross = || {
        vec![
            vec![p(-1.0, -1.0), p(1.0, 1.0)],
            vec![p(-1.0, 1.0), p(1.0, -1.0)],
        ]
    };
    let square = || {
        vec![vec![
            p(-1.0, -1.0),
            p(1.0, -1.0),
            p(1.0, 1.0),
            p(-1.0, 1.0),
            p(-1.0, -1.0),
        ]]
    };
    let polygon = |n: usize, turn: f64| {
        vec![(0..=n)
            .map(|i| {
                let a = turn + std::f64::consts::TAU * i as f64 / n as f64;
                p(a.cos(), a.sin())
            })
            .collect::<Vec<_>>()]
    };
    match (kind.max(1) - 1) % 8 {
        0 => plus(),
        1 => cross(),
        2 => {
            let mut s = plus();
            s.extend(cross());
            s
        }
        3 => square(),
        4 => {
            let mut s = square();
            s.extend(cross());
            s
        }
        5 => polygon(24, 0.0),
        6 => {
            let mut s = polygon(24, 0.0);
            s.extend(plus());
            s
        }
        _ => polygon(3, std::f64::consts::FRAC_PI_2),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn marks_are_centred_and_sized() {
        for kind in 1..=9 {
            let strokes = mark(kind, Point2::new(10.0, 20.0), 2.0);
            assert!(!strokes.is_empty());
            for s in &strokes {
                assert!(s.len() >= 2);
                for q in s {
                    assert!((q.x - 10.0).abs() <= 1.0 + 1e-12 && (q.y - 20.0).abs() <= 1.0 + 1e-12);
                }
            }
        }
        assert_eq!(mark(1, Point2::ZERO, 2.0), mark(9, Point2::ZERO, 2.0));
    }

    #[test]
    fn caps_cross_the_bar_ends() {
        let caps = error_bar_caps(Point2::new(1.0, 0.0), Point2::new(1.0, 4.0), 2.0);
        assert_eq!(caps[0], vec![Point2::new(2.0, 0.0), Point2::new(0.0, 0.0)]);
        assert_eq!(caps[1], vec![Point2::new(2.0, 4.0), Point2::new(0.0, 4.0)]);
        assert!(error_bar_caps(Point2::ZERO, Point2::ZERO, 2.0).is_empty());
    }

    #[test]
    fn arrow_heads_as_gnuplots_default() {
        // A long arrow: the limbs are 2 tics long (the upper limit), at 15° to the shaft.
        let head = arrow_head(Point2::new(0.0, 0.0), Point2::new(100.0, 0.0), 2.0).unwrap();
        assert_eq!(head[1], Point2::new(100.0, 0.0));
        for limb in [head[0], head[2]] {
            let d = limb - head[1];
            assert!((d.length() - 4.0).abs() < 1e-12);
            assert!((d.y.abs().atan2(-d.x).to_degrees() - 15.0).abs() < 1e-9);
        }
        // A middling one: 0.3 of its length; a short one: 0.3 tics.
        let mid = arrow_head(Point2::ZERO, Point2::new(10.0, 0.0), 2.0).unwrap();
        assert!(((mid[0] - mid[1]).length() - 3.0).abs() < 1e-12);
        let short = arrow_head(Point2::ZERO, Point2::new(1.0, 0.0), 2.0).unwrap();
        assert!(((short[0] - short[1]).length() - 0.6).abs() < 1e-12);
        assert!(arrow_head(Point2::ZERO, Point2::ZERO, 2.0).is_none());
    }
}
