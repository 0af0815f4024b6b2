//! Tests of cameras and projections against the seed's formulas.

use super::*;
use crate::geom::{Point3, Vector3};

fn unit_cube_foreshortening(view: &View) -> [f64; 3] {
    let o = view.project(Point3::ZERO).unwrap();
    [Vector3::X, Vector3::Y, Vector3::Z].map(|axis| {
        let p = view.project(axis).unwrap();
        (p - o).truncate().length()
    })
}

fn preset(p: ViewPreset) -> View {
    p.view(Point3::ZERO, Point3::ONE).unwrap()
}

#[test]
fn isometric_dimetric_trimetric_foreshortening() {
    let [x, y, z] = unit_cube_foreshortening(&preset(ViewPreset::Isometric));
    assert!(
        (x - y).abs() < 1e-12 && (y - z).abs() < 1e-12,
        "{x} {y} {z}"
    );
    assert!((x - (2.0f64 / 3.0).sqrt()).abs() < 1e-12);
    let [x, y, z] = unit_cube_foreshortening(&preset(ViewPreset::Dimetric));
    assert!((x - z).abs() < 1e-12, "x and z alike");
    assert!((y - x / 2.0).abs() < 1e-12, "y half of them: {x} {y}");
    let [x, y, z] = unit_cube_foreshortening(&preset(ViewPreset::Trimetric));
    assert!(
        (x - y).abs() > 0.02 && (y - z).abs() > 0.02 && (x - z).abs() > 0.02,
        "{x} {y} {z}"
    );
}

#[test]
fn cavalier_and_cabinet_receding_axis() {
    for (p, factor) in [(ViewPreset::Cavalier, 1.0), (ViewPreset::Cabinet, 0.5)] {
        let view = preset(p);
        let [x, y, z] = unit_cube_foreshortening(&view);
        assert!(
            (x - 1.0).abs() < 1e-12 && (z - 1.0).abs() < 1e-12,
            "front face true size"
        );
        assert!((y - factor).abs() < 1e-12, "{p}: receding {y}");
        // Receding (farther, +y world) goes up and to the right at 45°.
        let d = view.project(Vector3::Y).unwrap() - view.project(Point3::ZERO).unwrap();
        assert!(d.x > 0.0 && (d.x - d.y).abs() < 1e-12);
    }
}

#[test]
fn orthographic_views_drop_one_axis() {
    let front = preset(ViewPreset::Front);
    let a = front.project(Point3::new(0.2, 0.0, 0.7)).unwrap();
    let b = front.project(Point3::new(0.2, 5.0, 0.7)).unwrap();
    assert!(
        (a.truncate() - b.truncate()).length() < 1e-12,
        "y is the depth axis"
    );
    assert!(b.z > a.z, "farther has greater depth");
    let top = preset(ViewPreset::Top);
    let d = top.project(Point3::X).unwrap() - top.project(Point3::ZERO).unwrap();
    assert!(
        (d - Vector3::new(1.0, 0.0, 0.0)).length() < 1e-12,
        "top: x to the right"
    );
    let side = preset(ViewPreset::Side);
    let d = side.project(Point3::Y).unwrap() - side.project(Point3::ZERO).unwrap();
    assert!(
        (d.truncate() - glam::DVec2::new(1.0, 0.0)).length() < 1e-12,
        "side: y to the right"
    );
}

#[test]
fn seed_perspective_matrix_equals_the_analytic_formula() {
    let c = Point3::new(1.5, -2.0, 8.0);
    let p = seed_perspective_matrix(c);
    for q in [
        Point3::new(3.0, 1.0, -2.0),
        Point3::new(-1.0, 4.0, 2.5),
        Point3::new(0.0, 0.0, -10.0),
    ] {
        let got = p.apply(q);
        let x2 = (c.x * q.z - q.x * c.z) / (q.z - c.z);
        let y2 = (c.y * q.z - q.y * c.z) / (q.z - c.z);
        assert!(
            (got.x - x2).abs() < 1e-12 && (got.y - y2).abs() < 1e-12,
            "{got} vs {x2},{y2}"
        );
    }
    // Our view-space perspective is the seed's with the centre at (0, 0, d).
    let camera = Camera::new(Point3::ZERO, Vector3::Z, 8.0, Vector3::Y).unwrap();
    let view = View::new(camera, Projection::Perspective).unwrap();
    let seed = seed_perspective_matrix(Point3::new(0.0, 0.0, 8.0));
    let q = Point3::new(3.0, 1.0, -2.0);
    let ours = view.project(q).unwrap();
    assert!((ours.truncate() - seed.apply(q).truncate()).length() < 1e-12);
}

#[test]
fn seed_parallel_matrix_matches_the_projection() {
    let dir = Vector3::new(0.3, -0.4, 1.0);
    let m = seed_parallel_matrix(dir);
    let camera = Camera::new(Point3::ZERO, Vector3::Z, 1.0, Vector3::Y).unwrap();
    let view = View::new(camera, Projection::Parallel { direction: dir }).unwrap();
    let q = Point3::new(2.0, 3.0, -1.5);
    let expected = (q.x - q.z * 0.3, q.y + q.z * 0.4);
    let a = m.apply(q);
    let b = view.project(q).unwrap();
    assert!((a.x - expected.0).abs() < 1e-12 && (a.y - expected.1).abs() < 1e-12);
    assert!((b.x - expected.0).abs() < 1e-12 && (b.y - expected.1).abs() < 1e-12);
    assert!(View::new(
        camera,
        Projection::Parallel {
            direction: Vector3::new(1.0, 0.0, 0.0)
        }
    )
    .is_err());
}

#[test]
fn points_on_the_view_plane_are_fixed() {
    let camera = Camera::new(
        Point3::new(1.0, 2.0, 3.0),
        Vector3::new(1.0, -1.0, 1.0),
        10.0,
        Vector3::Z,
    )
    .unwrap();
    let (right, up, _) = camera.basis();
    for proj in [
        Projection::Orthographic,
        Projection::Perspective,
        Projection::cavalier(0.6),
    ] {
        let view = View::new(camera, proj).unwrap();
        let p = camera.reference + right * 1.5 - up * 0.25;
        let s = view.project(p).unwrap();
        assert!(
            (s.x - 1.5).abs() < 1e-12 && (s.y + 0.25).abs() < 1e-12 && s.z.abs() < 1e-12,
            "{proj:?}"
        );
    }
}

#[test]
fn camera_parameters_are_validated() {
    assert!(Camera::new(Point3::ZERO, Vector3::ZERO, 1.0, Vector3::Z).is_err());
    assert!(
        Camera::new(Point3::ZERO, Vector3::Z, 1.0, Vector3::Z).is_err(),
        "up parallel to normal"
    );
    assert!(Camera::new(Point3::ZERO, Vector3::Z, -1.0, Vector3::Y).is_err());
    assert!(Camera::new(Point3::ZERO, Vector3::Z, f64::NAN, Vector3::Y).is_err());
    let c = Camera::new(Point3::ZERO, Vector3::new(0.0, 0.0, 2.0), 5.0, Vector3::Y).unwrap();
    assert_eq!(c.eye(), Point3::new(0.0, 0.0, 5.0));
    let v = Point3::new(0.3, -0.7, 1.1);
    assert!((c.to_view(c.to_world(v)) - v).length() < 1e-12);
}

#[test]
fn perspective_depth_keeps_lines_straight() {
    let camera = Camera::new(Point3::ZERO, Vector3::Z, 5.0, Vector3::Y).unwrap();
    let view = View::new(camera, Projection::Perspective).unwrap();
    let (a, b) = (Point3::new(-1.0, 0.5, 1.0), Point3::new(2.0, -1.0, -4.0));
    let (sa, sb) = (view.project(a).unwrap(), view.project(b).unwrap());
    for t in [0.1, 0.37, 0.8] {
        let s = view.project(a + (b - a) * t).unwrap();
        // The screen image of the 3D point lies on the screen segment, depth included.
        let u = (s.x - sa.x) / (sb.x - sa.x);
        let lerp = sa + (sb - sa) * u;
        assert!((lerp - s).length() < 1e-12, "t={t}");
    }
    // Farther points are deeper.
    assert!(
        view.project(Point3::new(0.0, 0.0, -3.0)).unwrap().z
            > view.project(Point3::new(0.0, 0.0, 1.0)).unwrap().z
    );
}

#[test]
fn behind_the_eye_is_clipped_not_mirrored() {
    let camera = Camera::new(Point3::ZERO, Vector3::Z, 5.0, Vector3::Y).unwrap();
    let view = View::new(camera, Projection::Perspective).unwrap();
    assert!(
        view.project(Point3::new(1.0, 1.0, 6.0)).is_none(),
        "behind the eye"
    );
    assert!(
        view.project(Point3::new(1.0, 1.0, 5.0)).is_none(),
        "at the eye"
    );
    let a = view.to_view(Point3::new(1.0, 0.0, 0.0));
    let b = view.to_view(Point3::new(1.0, 0.0, 10.0));
    let (p, q) = view.clip_view_segment(a, b).unwrap();
    assert_eq!(p, a);
    assert!(q.z < 5.0 && view.in_front(q));
    let sq = view.view_to_screen(q);
    assert!(
        sq.x > 0.0,
        "the clipped end stays on the same side: no mirroring"
    );
    assert!(view.clip_view_segment(b, b).is_none());
    let poly = view.clip_view_polygon(&[a, b, Point3::new(-1.0, 0.0, 0.0)]);
    assert!(poly.len() == 4 && poly.iter().all(|v| view.in_front(*v)));
}

#[test]
fn perspective_presets_have_their_vanishing_points() {
    // Count the box-edge directions that stay parallel on screen (no vanishing point).
    let count_parallel = |preset: ViewPreset| {
        let view = preset
            .view(Point3::ZERO, Point3::new(2.0, 1.0, 1.5))
            .unwrap();
        [Vector3::X * 2.0, Vector3::Y, Vector3::Z * 1.5]
            .iter()
            .filter(|axis| {
                let e1 = view.project(Point3::ZERO + **axis).unwrap()
                    - view.project(Point3::ZERO).unwrap();
                let far = Point3::new(2.0, 1.0, 1.5) - **axis;
                let e2 = view.project(far + **axis).unwrap() - view.project(far).unwrap();
                e1.truncate().perp_dot(e2.truncate()).abs() < 1e-9 * e1.length() * e2.length()
            })
            .count()
    };
    assert_eq!(
        count_parallel(ViewPreset::Perspective1),
        2,
        "one vanishing point"
    );
    assert_eq!(
        count_parallel(ViewPreset::Perspective2),
        1,
        "two vanishing points"
    );
    assert_eq!(
        count_parallel(ViewPreset::Perspective),
        0,
        "three vanishing points"
    );
}

#[test]
fn preset_names_round_trip() {
    for (name, p) in ViewPreset::ALL {
        assert_eq!(name.parse::<ViewPreset>().unwrap(), *p);
    }
    assert!("sideways".parse::<ViewPreset>().is_err());
}
