//! Hand-checked clipping cases.

use super::*;
use crate::geom::{Point2, Point3};

fn p(x: f64, y: f64) -> Point2 {
    Point2::new(x, y)
}

fn frame() -> Rect {
    Rect::new(p(10.0, 0.0), p(0.0, 5.0)).unwrap()
}

#[test]
fn corners_are_ordered() {
    let r = frame();
    assert_eq!((r.min, r.max), (p(0.0, 0.0), p(10.0, 5.0)));
    assert!(Rect::new(p(f64::NAN, 0.0), p(1.0, 1.0)).is_err());
}

#[test]
fn fully_inside_and_fully_outside() {
    let r = frame();
    assert_eq!(
        clip_segment(p(1.0, 1.0), p(9.0, 4.0), &r),
        Some((p(1.0, 1.0), p(9.0, 4.0)))
    );
    assert_eq!(clip_segment(p(-1.0, 1.0), p(-3.0, 4.0), &r), None);
    assert_eq!(clip_segment(p(11.0, -1.0), p(12.0, 6.0), &r), None);
    // Touches only the corner (0, 5) from outside.
    assert_eq!(clip_segment(p(-1.0, 4.0), p(2.0, 7.0), &r), None);
}

#[test]
fn entering_leaving_and_crossing() {
    let r = frame();
    // Entering through x = 0: the line y = 1 + x/2 from x = −2.
    assert_eq!(
        clip_segment(p(-2.0, 0.0), p(2.0, 2.0), &r),
        Some((p(0.0, 1.0), p(2.0, 2.0)))
    );
    // Leaving through y = 5.
    assert_eq!(
        clip_segment(p(4.0, 3.0), p(6.0, 7.0), &r),
        Some((p(4.0, 3.0), p(5.0, 5.0)))
    );
    // Crossing right through, in through the left side and out through the top.
    assert_eq!(
        clip_segment(p(-1.0, 2.0), p(5.0, 8.0), &r),
        Some((p(0.0, 3.0), p(2.0, 5.0)))
    );
    // Diagonal exactly through two opposite corners.
    assert_eq!(
        clip_segment(p(-10.0, -5.0), p(20.0, 10.0), &r),
        Some((p(0.0, 0.0), p(10.0, 5.0)))
    );
}

#[test]
fn touching_an_edge_or_a_corner() {
    let r = frame();
    // Along the top edge: kept whole (closed region), clipped to the box's x range.
    assert_eq!(
        clip_segment(p(-5.0, 5.0), p(5.0, 5.0), &r),
        Some((p(0.0, 5.0), p(5.0, 5.0)))
    );
    // Touching only the corner (10, 0): a single point, dropped.
    assert_eq!(clip_segment(p(9.0, -1.0), p(11.0, 1.0), &r), None);
    // Just outside the bottom edge.
    assert_eq!(clip_segment(p(1.0, -1e-12), p(9.0, -1e-12), &r), None);
}

#[test]
fn degenerate_segments() {
    let r = frame();
    assert_eq!(
        clip_segment(p(3.0, 3.0), p(3.0, 3.0), &r),
        Some((p(3.0, 3.0), p(3.0, 3.0)))
    );
    assert_eq!(
        clip_segment(p(0.0, 5.0), p(0.0, 5.0), &r),
        Some((p(0.0, 5.0), p(0.0, 5.0)))
    );
    assert_eq!(clip_segment(p(-3.0, 3.0), p(-3.0, 3.0), &r), None);
    assert!(clip_polyline(&[p(3.0, 3.0)], &r).is_empty());
    assert!(clip_polyline::<Point2>(&[], &r).is_empty());
}

#[test]
fn exact_boundary_coordinates() {
    let r = Rect::new(p(0.1, 0.1), p(0.7, 0.3)).unwrap();
    for k in 0..200 {
        let a = p(-0.3 + f64::from(k) * 0.0071, -0.2);
        let b = p(1.1 - f64::from(k) * 0.0033, 0.9);
        if let Some((s, e)) = clip_segment(a, b, &r) {
            assert!(r.contains(s) && r.contains(e), "{s} {e}");
            // The entry is on a side exactly.
            assert!(s.x == 0.1 || s.x == 0.7 || s.y == 0.1 || s.y == 0.3, "{s}");
        }
    }
}

#[test]
fn polyline_leaving_and_reentering_splits() {
    let r = frame();
    let line = [
        p(1.0, 1.0),
        p(3.0, 1.0),
        p(3.0, 7.0),
        p(6.0, 7.0),
        p(6.0, 2.0),
        p(8.0, 2.0),
    ];
    let pieces = clip_polyline(&line, &r);
    assert_eq!(
        pieces,
        vec![
            vec![p(1.0, 1.0), p(3.0, 1.0), p(3.0, 5.0)],
            vec![p(6.0, 5.0), p(6.0, 2.0), p(8.0, 2.0)],
        ]
    );
    // Fully inside: one piece, the input itself.
    let inside = [p(1.0, 1.0), p(2.0, 2.0), p(3.0, 1.0)];
    assert_eq!(clip_polyline(&inside, &r), vec![inside.to_vec()]);
    // A vertex on the top edge: the closed region keeps the polyline whole.
    let touch = [p(1.0, 4.0), p(2.0, 5.0), p(3.0, 4.0)];
    assert_eq!(clip_polyline(&touch, &r), vec![touch.to_vec()]);
}

#[test]
fn closed_polyline_joins_through_its_first_vertex() {
    let r = frame();
    // Square around (1, 2.5) sticking out on the left: the visible part runs through the
    // first vertex and must come back as one piece.
    let ring = [p(2.0, 1.0), p(2.0, 4.0), p(-1.0, 4.0), p(-1.0, 1.0)];
    let pieces = clip_closed_polyline(&ring, &r);
    assert_eq!(
        pieces,
        vec![vec![p(0.0, 1.0), p(2.0, 1.0), p(2.0, 4.0), p(0.0, 4.0)]]
    );
    let inside = [p(1.0, 1.0), p(2.0, 1.0), p(2.0, 2.0)];
    assert_eq!(
        clip_closed_polyline(&inside, &r),
        vec![vec![p(1.0, 1.0), p(2.0, 1.0), p(2.0, 2.0), p(1.0, 1.0)]]
    );
}

#[test]
fn z_slabs_cut_polylines_exactly_on_their_planes() {
    // 0 ≤ z ≤ 1, unbounded in x and y.
    let slab = ClipBox::slab_z(1.0, 0.0);
    let line = [
        Point3::new(0.0, 0.0, -1.0),
        Point3::new(0.0, 0.0, 0.5),
        Point3::new(2.0, 0.0, 2.5),
        Point3::new(4.0, 0.0, 0.5),
    ];
    let pieces = clip_polyline(&line, &slab);
    let want = [
        vec![
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(0.0, 0.0, 0.5),
            Point3::new(0.5, 0.0, 1.0),
        ],
        vec![Point3::new(3.5, 0.0, 1.0), Point3::new(4.0, 0.0, 0.5)],
    ];
    assert_eq!(pieces, want, "cut ends lie exactly on z = 0 and z = 1");
    assert_eq!(
        slab.params(Point3::new(5.0, 1e300, 0.5), Point3::new(-5.0, -1e300, 2.0)),
        Some((0.0, 1.0 / 3.0))
    );
}

#[test]
fn polygons_are_cut_to_the_box() {
    let square = [p(-1.0, -1.0), p(3.0, -1.0), p(3.0, 3.0), p(-1.0, 3.0)];
    let b = Rect::new(p(0.0, 0.0), p(2.0, 2.0)).unwrap();
    let got = b.clip_polygon(&square);
    assert_eq!(got.len(), 4);
    for q in [p(0.0, 0.0), p(2.0, 0.0), p(2.0, 2.0), p(0.0, 2.0)] {
        assert!(got.contains(&q), "{q} in {got:?}");
    }
    // A triangle with one corner above z = 1: a quadrilateral, cut exactly at the plane.
    let tri = [
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(2.0, 0.0, 0.0),
        Point3::new(0.0, 0.0, 2.0),
    ];
    let cut = ClipBox::slab_z(0.0, 1.0).clip_polygon(&tri);
    assert_eq!(cut.len(), 4);
    assert_eq!(cut.iter().filter(|q| q.z == 1.0).count(), 2);
    // Wholly outside: nothing; inside: itself.
    assert!(b
        .clip_polygon(&[p(5.0, 5.0), p(6.0, 5.0), p(6.0, 6.0)])
        .is_empty());
    let inner = [p(0.5, 0.5), p(1.5, 0.5), p(1.0, 1.5)];
    assert_eq!(b.clip_polygon(&inner), inner.to_vec());
}

#[test]
fn parameters_of_the_inside_part() {
    let b = frame();
    assert_eq!(
        b.params(p(-10.0, 1.0), p(20.0, 1.0)),
        Some((1.0 / 3.0, 2.0 / 3.0))
    );
    assert_eq!(b.params(p(-10.0, 9.0), p(20.0, 9.0)), None);
    assert_eq!(b.params(p(1.0, 1.0), p(2.0, 2.0)), Some((0.0, 1.0)));
}

#[test]
fn boxes_in_three_dimensions() {
    let b = ClipBox::new(Point3::ZERO, Point3::ONE).unwrap();
    let got = clip_segment(Point3::new(-1.0, 0.5, 0.5), Point3::new(2.0, 0.5, 0.5), &b);
    assert_eq!(
        got,
        Some((Point3::new(0.0, 0.5, 0.5), Point3::new(1.0, 0.5, 0.5)))
    );
    assert_eq!(
        clip_segment(Point3::new(0.5, 0.5, 2.0), Point3::new(0.6, 0.5, 3.0), &b),
        None
    );
}
