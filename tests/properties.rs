//! Property tests (proptest, a few hundred cases each) on geometric invariants: transforms and
//! their inverses, projection of the view plane, the hidden-line splitter's output, finiteness,
//! and independence of the thread count.

use proptest::prelude::*;
use std::path::Path;
use trazo::backend::{write_svg, SvgOptions};
use trazo::geom::{Point3, Transform3, Vector3};
use trazo::hidden::{scene_tolerance, split_edges, ScreenEdge, ScreenTriangle, NO_FACE};
use trazo::model::{LoadOptions, Mesh};
use trazo::render::{render, RenderOptions};
use trazo::scene::load;
use trazo::scene::{Model, Scene};
use trazo::view::{Camera, Projection, View, ViewPreset};

fn coord() -> impl Strategy<Value = f64> {
    -100.0..100.0f64
}

fn point() -> impl Strategy<Value = Point3> {
    (coord(), coord(), coord()).prop_map(|(x, y, z)| Point3::new(x, y, z))
}

fn direction() -> impl Strategy<Value = Vector3> {
    point().prop_filter("non-zero", |v| v.length() > 1e-3)
}

/// One step: translation, rotation about an axis, or a scale with factors away from zero.
fn step() -> impl Strategy<Value = Transform3> {
    prop_oneof![
        point().prop_map(Transform3::translation),
        (0..3usize, -7.0..7.0f64).prop_map(|(axis, a)| match axis {
            0 => Transform3::rotation_x(a),
            1 => Transform3::rotation_y(a),
            _ => Transform3::rotation_z(a),
        }),
        (0.1..10.0f64, 0.1..10.0f64, -10.0..-0.1f64)
            .prop_map(|(x, y, z)| Transform3::scale(x, y, z)),
    ]
}

fn close(a: Point3, b: Point3, scale: f64) -> bool {
    (a - b).length() <= 1e-9 * scale.max(1.0)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn a_transform_then_its_inverse_returns_the_points(
        steps in prop::collection::vec(step(), 1..5),
        points in prop::collection::vec(point(), 1..8),
    ) {
        let t = steps.iter().fold(Transform3::IDENTITY, |acc, s| acc.then(*s));
        let inv = t.inverse().expect("invertible");
        let round = t.then(inv);
        for p in points {
            let scale = p.length() + t.apply(p).length();
            prop_assert!(close(round.apply(p), p, scale), "{p} -> {}", round.apply(p));
            prop_assert!(close(inv.apply(t.apply(p)), p, scale));
        }
    }

    #[test]
    fn points_on_the_view_plane_project_to_themselves(
        reference in point(),
        normal in direction(),
        up in direction(),
        distance in 1.0..500.0f64,
        kind in 0..4usize,
        uv in prop::collection::vec((coord(), coord()), 1..8),
    ) {
        prop_assume!(normal.normalize().cross(up.normalize()).length() > 1e-3);
        let camera = Camera::new(reference, normal, distance, up).unwrap();
        let projection = match kind {
            0 => Projection::Orthographic,
            1 => Projection::cavalier(0.7),
            2 => Projection::Parallel { direction: Vector3::new(0.3, -0.2, 1.0) },
            _ => Projection::Perspective,
        };
        let view = View::new(camera, projection).unwrap();
        let (right, true_up, _) = camera.basis();
        for (u, v) in uv {
            let p = reference + right * u + true_up * v;
            let s = view.project(p).expect("in front of the eye");
            let scale = reference.length() + u.abs() + v.abs();
            prop_assert!((s.x - u).abs() <= 1e-9 * scale && (s.y - v).abs() <= 1e-9 * scale,
                "({u}, {v}) -> {s}");
            prop_assert!(s.z.abs() <= 1e-9 * scale);
        }
    }

    #[test]
    fn visible_pieces_are_ordered_disjoint_parts_of_their_edges(
        tris in prop::collection::vec((point(), point(), point()), 0..12),
        edges in prop::collection::vec((point(), point()), 1..12),
    ) {
        let triangles: Vec<ScreenTriangle> = tris
            .iter()
            .enumerate()
            .map(|(i, &(a, b, c))| ScreenTriangle { v: [a, b, c], face: i as u32 })
            .collect();
        let edges: Vec<ScreenEdge> = edges
            .iter()
            .map(|&(a, b)| ScreenEdge { a, b, faces: [NO_FACE; 2] })
            .collect();
        let tol = scene_tolerance(&edges, &triangles);
        let visible = split_edges(&edges, &triangles, &tol);
        prop_assert_eq!(visible.len(), edges.len());
        for pieces in visible.iter() {
            let mut last = 0.0f64;
            let mut total = 0.0;
            for &(s, t) in pieces {
                prop_assert!(s.is_finite() && t.is_finite());
                prop_assert!((0.0..=1.0).contains(&s) && (0.0..=1.0).contains(&t), "{s}..{t}");
                prop_assert!(s < t, "empty or reversed piece {s}..{t}");
                prop_assert!(s >= last, "pieces overlap or are out of order: {pieces:?}");
                last = t;
                total += t - s;
            }
            prop_assert!(total <= 1.0 + 1e-12);
        }
    }

    #[test]
    fn rendered_coordinates_are_finite_and_thread_count_does_not_matter(
        boxes in prop::collection::vec((point(), 0.5..30.0f64), 1..5),
        preset in 0..ViewPreset::ALL.len(),
        rotate in (-180.0..180.0f64, -180.0..180.0f64, -180.0..180.0f64),
    ) {
        let mut scene = Scene::new();
        for (i, &(at, size)) in boxes.iter().enumerate() {
            let model = Model::new(format!("box{i}"), unit_cube())
                .with_transform(Transform3::scale(size, size, size).then(Transform3::translation(at)));
            scene = scene.with_model(model);
        }
        let options = RenderOptions::default()
            .with_preset(ViewPreset::ALL[preset].1)
            .with_rotation([rotate.0, rotate.1, rotate.2]);
        let one = svg_in_pool(&scene, &options, 1);
        for layer in &render(&scene, &options).unwrap().drawing.layers {
            for line in &layer.polylines {
                prop_assert!(line.points.iter().all(|p| p.is_finite()));
            }
        }
        prop_assert_eq!(one, svg_in_pool(&scene, &options, 3));
    }
}

fn unit_cube() -> Mesh {
    trazo::model::unit_cube()
}

fn svg_in_pool(scene: &Scene, options: &RenderOptions, threads: usize) -> Vec<u8> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let rendered = render(scene, options).unwrap();
        let mut out = Vec::new();
        write_svg(&rendered.drawing, &SvgOptions::default(), &mut out).unwrap();
        out
    })
}

/// The teapot (7,456 triangles, feature edges) gives the same bytes on 1 and 4 threads.
#[test]
fn the_teapot_is_the_same_on_one_and_four_threads() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/teapot.stl");
    let models = load(&path, &LoadOptions::default()).unwrap();
    let scene = Scene {
        models,
        lines: Vec::new(),
    };
    let options = RenderOptions::default().with_preset(ViewPreset::Perspective);
    let one = svg_in_pool(&scene, &options, 1);
    assert!(one.len() > 10_000);
    assert_eq!(one, svg_in_pool(&scene, &options, 4));
}
