//! Tests of the B-spline module against the seed's formulas.

use super::super::section::point_polyline_distance;
use super::*;
use crate::geom::{Point2, Point3};
use proptest::prelude::*;

fn samples() -> impl Iterator<Item = f64> {
    (0..=100).map(|k| f64::from(k) / 100.0)
}

type Seed = [fn(f64) -> f64; 4];

const SEED_UNIFORM: Seed = [
    |u| (1.0 - u).powi(3) / 6.0,
    |u| u.powi(3) / 2.0 - u * u + 2.0 / 3.0,
    |u| -u.powi(3) / 2.0 + u * u / 2.0 + u / 2.0 + 1.0 / 6.0,
    |u| u.powi(3) / 6.0,
];
const SEED_FIRST: Seed = [
    |u| (1.0 - u).powi(3),
    |u| 21.0 * u.powi(3) / 12.0 - 9.0 * u * u / 2.0 + 3.0 * u,
    |u| -11.0 * u.powi(3) / 12.0 + 3.0 * u * u / 2.0,
    |u| u.powi(3) / 6.0,
];
const SEED_SECOND: Seed = [
    |u| (1.0 - u).powi(3) / 4.0,
    |u| 7.0 * u.powi(3) / 12.0 - 5.0 * u * u / 4.0 + u / 4.0 + 7.0 / 12.0,
    |u| -u.powi(3) / 2.0 + u * u / 2.0 + u / 2.0 + 1.0 / 6.0,
    |u| u.powi(3) / 6.0,
];

#[test]
fn coefficients_match_the_seed_as_written() {
    for (ours, seed) in [
        (UNIFORM, SEED_UNIFORM),
        (FIRST, SEED_FIRST),
        (SECOND, SEED_SECOND),
    ] {
        for (b, f) in ours.iter().zip(seed) {
            for u in samples() {
                assert!((b.eval(u) - f(u)).abs() < 1e-14);
            }
        }
    }
    let r = mirrored(&FIRST);
    for u in samples() {
        assert!((r[0].eval(u) - SEED_FIRST[3](1.0 - u)).abs() < 1e-14);
        assert!((r[3].eval(u) - SEED_FIRST[0](1.0 - u)).abs() < 1e-14);
    }
}

#[test]
fn every_family_sums_to_one() {
    for family in [UNIFORM, FIRST, SECOND, mirrored(&FIRST), mirrored(&SECOND)] {
        for u in samples() {
            let sum: f64 = family.iter().map(|b| b.eval(u)).sum();
            assert!((sum - 1.0).abs() < 1e-14, "sum {sum} at {u}");
            assert!(family.iter().all(|b| b.eval(u) >= -1e-15));
        }
    }
}

fn polygon(n: usize) -> Vec<Point2> {
    (0..n)
        .map(|i| {
            let x = i as f64;
            Point2::new(x * 2.0, if i % 2 == 0 { 0.0 } else { 3.0 + x * 0.1 })
        })
        .collect()
}

#[test]
fn open_curve_starts_and_ends_on_the_end_points() {
    for n in 1..=11 {
        let pts = polygon(n);
        let line = bspline(&pts, 0.001).unwrap();
        assert_eq!(line.first(), pts.first(), "{n}");
        assert_eq!(line.last(), pts.last(), "{n}");
        // The polynomial itself (not only the exact override) reaches the last point.
        let sections = BSpline::open(pts.clone()).unwrap().sections();
        if let (Some(s), Some(p)) = (sections.last(), pts.last()) {
            assert!((s.eval(1.0) - *p).length() < 1e-12, "{n}");
            assert!((sections[0].eval(0.0) - pts[0]).length() < 1e-12, "{n}");
        }
    }
    assert!(bspline::<Point2>(&[], 0.01).unwrap().is_empty());
}

#[test]
fn sections_join_smoothly() {
    for n in 4..=12 {
        let pts = polygon(n);
        let sections = BSpline::open(pts).unwrap().sections();
        assert_eq!(sections.len(), n - 3);
        for w in sections.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            let slope =
                |s: &Section<Point2>, u: f64| s.c[1] + s.c[2] * (2.0 * u) + s.c[3] * (3.0 * u * u);
            let curv = |s: &Section<Point2>, u: f64| s.c[2] * 2.0 + s.c[3] * (6.0 * u);
            assert!((a.eval(1.0) - b.eval(0.0)).length() < 1e-12, "{n}");
            assert!((slope(a, 1.0) - slope(b, 0.0)).length() < 1e-11, "{n}");
            assert!((curv(a, 1.0) - curv(b, 0.0)).length() < 1e-10, "{n}");
        }
    }
}

#[test]
fn seed_sections_agree_with_de_boor() {
    for n in 7..=10 {
        let pts = polygon(n);
        let seed = seed_sections(&pts);
        let reference = de_boor_sections(&pts);
        for (s, r) in seed.iter().zip(&reference) {
            for u in samples() {
                assert!((s.eval(u) - r.eval(u)).length() < 1e-11, "{n} at {u}");
            }
        }
    }
}

#[test]
fn tripled_point_lies_on_the_curve_and_doubled_is_closer() {
    let base = polygon(8);
    let corner = base[4];
    let distance = |pts: &[Point2]| {
        let line = bspline(pts, 1e-4).unwrap();
        point_polyline_distance(corner, &line)
    };
    let single = distance(&base);
    let double = distance(&repeat_point(&base, 4, 2));
    let triple = distance(&repeat_point(&base, 4, 3));
    assert!(double < single * 0.8, "{double} vs {single}");
    assert!(triple < 1e-9, "{triple}");
    assert_eq!(repeat_point(&base, 4, 3).len(), 10);
    assert_eq!(repeat_point(&base, 99, 3), base);
}

#[test]
fn closed_polygon_curve_is_closed() {
    let square: Vec<Point3> = [
        (0.0, 0.0, 0.0),
        (4.0, 0.0, 0.0),
        (4.0, 4.0, 2.0),
        (0.0, 4.0, 2.0),
    ]
    .map(|(x, y, z)| Point3::new(x, y, z))
    .to_vec();
    let line = bspline_closed(&square, 0.01).unwrap();
    assert_eq!(line.first(), line.last());
    let sections = BSpline::closed(square.clone()).unwrap().sections();
    assert!((sections[3].eval(1.0) - sections[0].eval(0.0)).length() < 1e-12);
    // Starts at (P1 + 4·P2 + P3)/6.
    let want = (square[0] + square[1] * 4.0 + square[2]) * (1.0 / 6.0);
    assert!((line[0] - want).length() < 1e-12);
    for n in 1..=3 {
        let l = bspline_closed(&square[..n], 0.01).unwrap();
        assert_eq!(l.first(), l.last());
    }
}

proptest! {
    #[test]
    fn flattening_is_within_tolerance(
        coords in prop::collection::vec((-100.0f64..100.0, -100.0f64..100.0), 1..12),
        tolerance in 0.001f64..1.0,
        closed in any::<bool>(),
    ) {
        let pts: Vec<Point2> = coords.iter().map(|&(x, y)| Point2::new(x, y)).collect();
        let curve = if closed { BSpline::closed(pts) } else { BSpline::open(pts) }.unwrap();
        let line = curve.flatten(tolerance).unwrap();
        for s in curve.sections() {
            for k in 0..=64 {
                let u = f64::from(k) / 64.0;
                let d = point_polyline_distance(s.eval(u), &line);
                prop_assert!(d <= tolerance * (1.0 + 1e-9), "{} > {}", d, tolerance);
            }
        }
    }

    #[test]
    fn interpolation_flattening_is_within_tolerance(
        coords in prop::collection::vec((-50.0f64..50.0, -50.0f64..50.0, -5.0f64..5.0), 1..9),
        tolerance in 0.001f64..1.0,
    ) {
        let pts: Vec<Point3> = coords.iter().map(|&(x, y, z)| Point3::new(x, y, z)).collect();
        let curve = crate::curve::InterpolatingCurve::open(pts).unwrap();
        let line = curve.flatten(tolerance).unwrap();
        for s in curve.sections() {
            for k in 0..=64 {
                let u = s.u0 + (s.u1 - s.u0) * f64::from(k) / 64.0;
                let d = point_polyline_distance(s.eval(u), &line);
                prop_assert!(d <= tolerance * (1.0 + 1e-9), "{} > {}", d, tolerance);
            }
        }
    }
}
