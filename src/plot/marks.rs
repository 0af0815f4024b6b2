//! Curve styles of a 2D plot (gnuplot's `with lines|points|linespoints|impulses|dots`) and the
//! point marks, drawn with strokes so that a pen plotter draws them too.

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
}
