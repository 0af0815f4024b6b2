//! Tests of the whole plotter stage on hand-made drawings, and the ink-preservation property.

use super::*;
use crate::drawing::Pen;
use proptest::prelude::*;

fn p(x: f64, y: f64) -> Point2 {
    Point2::new(x, y)
}

fn drawing(lines: Vec<Polyline>) -> Drawing {
    let mut d = Drawing::new(100.0, 100.0);
    d.layer_mut("a", Pen::default()).polylines = lines;
    d
}

fn square(x: f64, y: f64) -> Polyline {
    Polyline::closed(vec![
        p(x, y),
        p(x + 1.0, y),
        p(x + 1.0, y + 1.0),
        p(x, y + 1.0),
    ])
}

#[test]
fn two_squares_sharing_an_edge_draw_it_once() {
    let d = drawing(vec![square(0.0, 0.0), square(1.0, 0.0)]);
    let (out, report) = optimize(&d, &OptimizeOptions::default()).unwrap();
    assert!((report.before.pen_down - 8.0).abs() < 1e-12);
    assert!((report.after.pen_down - 7.0).abs() < 1e-12, "{report:?}");
    assert_eq!(
        out.layers[0]
            .polylines
            .iter()
            .map(|p| p.segments().count())
            .sum::<usize>(),
        5
    );
    assert!(same_ink(&d, &out, 1e-9));
}

#[test]
fn repeated_grid_lines_are_merged_into_one_per_line() {
    // A 3×3 grid of unit squares: each inner line appears twice, all lines in unit pieces.
    let mut lines = Vec::new();
    for i in 0..3 {
        for j in 0..3 {
            lines.push(square(i as f64, j as f64));
        }
    }
    let d = drawing(lines);
    let (out, report) = optimize(&d, &OptimizeOptions::default()).unwrap();
    assert!((report.before.pen_down - 36.0).abs() < 1e-9);
    assert!(
        (report.after.pen_down - 24.0).abs() < 1e-9,
        "8 lines of 3: {report:?}"
    );
    // Simplified: each of the 8 straight lines is a single segment.
    assert_eq!(report.after.segments, 8, "{:?}", out.layers[0].polylines);
    assert!(same_ink(&d, &out, 1e-9));
}

#[test]
fn reversed_duplicate_disappears_and_travel_shrinks() {
    let a = Polyline::open(vec![p(10.0, 10.0), p(20.0, 10.0), p(20.0, 20.0)]);
    let mut b = a.clone();
    b.points.reverse();
    let far = Polyline::open(vec![p(90.0, 90.0), p(1.0, 1.0)]);
    let d = drawing(vec![a, far, b]);
    let (out, report) = optimize(&d, &OptimizeOptions::default()).unwrap();
    assert_eq!(report.after.paths, 2);
    assert!((report.after.pen_down - (20.0 + 89.0 * 2f64.sqrt())).abs() < 1e-9);
    assert!(report.after.pen_up < report.before.pen_up, "{report:?}");
    assert_eq!(
        out.layers[0].polylines[0].points[0],
        p(1.0, 1.0),
        "starts nearest home"
    );
    // Deterministic.
    let (again, _) = optimize(&d, &OptimizeOptions::default()).unwrap();
    assert_eq!(out, again);
}

#[test]
fn bad_tolerance_is_refused() {
    let d = drawing(vec![square(0.0, 0.0)]);
    assert!(optimize(&d, &OptimizeOptions::default().with_tolerance(f64::NAN)).is_err());
    assert!(optimize(&d, &OptimizeOptions::default().with_tolerance(0.0)).is_err());
}

/// Whether every sampled point of `a`'s ink lies within `tol` of `b`'s ink and vice versa.
fn same_ink(a: &Drawing, b: &Drawing, tol: f64) -> bool {
    let segs = |d: &Drawing| -> Vec<(Point2, Point2)> {
        d.layers
            .iter()
            .flat_map(|l| &l.polylines)
            .flat_map(|p| p.segments())
            .collect()
    };
    let (sa, sb) = (segs(a), segs(b));
    covered(&sa, &sb, tol) && covered(&sb, &sa, tol)
}

fn covered(from: &[(Point2, Point2)], by: &[(Point2, Point2)], tol: f64) -> bool {
    from.iter().all(|&(a, b)| {
        (0..=16).all(|k| {
            let q = a.lerp(b, k as f64 / 16.0);
            by.iter().any(|&(c, d)| dist_to_segment(q, c, d) <= tol)
        })
    })
}

fn dist_to_segment(q: Point2, a: Point2, b: Point2) -> f64 {
    let d = b - a;
    let l2 = d.length_squared();
    let t = if l2 == 0.0 {
        0.0
    } else {
        ((q - a).dot(d) / l2).clamp(0.0, 1.0)
    };
    (a + d * t).distance(q)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// Random segments on a coarse lattice (so that many overlap, repeat and meet): the
    /// optimised drawing has the same ink.
    #[test]
    fn optimisation_neither_loses_nor_adds_ink(
        raw in prop::collection::vec((0i32..6, 0i32..6, 0i32..6, 0i32..6), 1..40),
        two_opt in any::<bool>(),
    ) {
        let lines = raw
            .iter()
            .map(|&(a, b, c, e)| Polyline::open(vec![p(a as f64, b as f64), p(c as f64, e as f64)]))
            .collect();
        let d = drawing(lines);
        let (out, report) = optimize(&d, &OptimizeOptions::default().with_two_opt(two_opt)).unwrap();
        prop_assert!(same_ink(&d, &out, 1e-6));
        prop_assert!(report.after.pen_down <= report.before.pen_down + 1e-9);
    }
}
