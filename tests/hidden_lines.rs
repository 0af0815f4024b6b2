//! Hidden-line removal: fixtures with known answers, and agreement with an independent
//! brute-force oracle on random scenes and on every fixture.
//!
//! The oracle is written separately from the fast path (`trazo::hidden::split_edges`): no grid,
//! no per-triangle intervals. For each edge it collects every candidate breakpoint (crossings with
//! every triangle side, the points where the edge pierces every triangle's plane), then classifies
//! the midpoint of each sub-interval against every triangle with a point-in-triangle test and the
//! plane depth computed from the plane's normal. It uses its own tolerances, and for fixtures and
//! the splot demo its own input built from the raw models (`tests/common/raw_scene.rs`: no
//! culling, its own triangulation and edge list), so agreement covers the whole line pipeline —
//! `render::project_scene` and `surface::splot` — not only the splitter.

mod common;

use std::path::Path;
use trazo::drawing::Pen;
use trazo::geom::{Point2, Point3, Transform3, Vector3};
use trazo::hidden::{scene_tolerance, split_edges, ScreenEdge, ScreenTriangle, NO_FACE};
use trazo::model::{read_geo, GeoLimits, Mesh, Winding};
use trazo::render::{
    project_scene, render, scene_view, split_screen, HiddenMode, RenderOptions, ScreenScene,
};
use trazo::scene::{Line3, Model, Scene};
use trazo::view::ViewPreset;

fn fixture(name: &str) -> Mesh {
    read_geo(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("fixtures")
            .join(name),
        &GeoLimits::default(),
    )
    .unwrap()
}

fn scene_of(name: &str) -> Scene {
    Scene::new().with_model(Model::new(name, fixture(name)))
}

// ---------------------------------------------------------------------------------------------
// The oracle.

use common::oracle::{oracle, total_length};
use common::raw_scene::{oracle_tolerances, raw_screen};

fn assert_agree(screen_edges: &[ScreenEdge], triangles: &[ScreenTriangle], what: &str) {
    let tol = scene_tolerance(screen_edges, triangles);
    let fast = split_edges(screen_edges, triangles, &tol).to_vecs();
    let (depth_eps, inside_eps) = oracle_tolerances(screen_edges, triangles);
    let slow = oracle(screen_edges, triangles, depth_eps, inside_eps);
    let (lf, ls) = (
        total_length(screen_edges, &fast),
        total_length(screen_edges, &slow),
    );
    if std::env::var("TRAZO_DEBUG_ORACLE").is_ok() {
        for (i, (f, s)) in fast.iter().zip(&slow).enumerate() {
            if f.len() != s.len()
                || f.iter()
                    .zip(s)
                    .any(|(p, q)| (p.0 - q.0).abs() + (p.1 - q.1).abs() > 1e-12)
            {
                eprintln!(
                    "{what} edge {i} {:?}: fast {f:?} oracle {s:?}",
                    screen_edges[i]
                );
            }
        }
    }
    assert!(
        (lf - ls).abs() <= 1e-9 * ls.max(1e-300),
        "{what}: visible length fast {lf} vs oracle {ls}"
    );
    for (i, (f, s)) in fast.iter().zip(&slow).enumerate() {
        let len = (screen_edges[i].b - screen_edges[i].a).truncate().length();
        let fl: f64 = f.iter().map(|(a, b)| b - a).sum::<f64>() * len;
        let sl: f64 = s.iter().map(|(a, b)| b - a).sum::<f64>() * len;
        assert!(
            (fl - sl).abs() <= 1e-9 * ls.max(1e-300) + 1e-12,
            "{what}: edge {i}: fast {f:?} oracle {s:?}"
        );
        assert_eq!(
            f.len(),
            s.len(),
            "{what}: edge {i}: fast {f:?} oracle {s:?}"
        );
        for (p, q) in f.iter().zip(s) {
            assert!(
                (p.0 - q.0).abs() * len < 1e-7 * lf && (p.1 - q.1).abs() * len < 1e-7 * lf,
                "{what}: edge {i}: {f:?} vs {s:?}"
            );
        }
    }
}

fn screen_of(scene: &Scene, options: &RenderOptions) -> ScreenScene {
    project_scene(scene, options).unwrap()
}

// ---------------------------------------------------------------------------------------------
// Random scenes.

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn point(&mut self) -> Point3 {
        Point3::new(self.next() * 10.0, self.next() * 10.0, self.next() * 10.0)
    }
}

#[test]
fn fast_path_agrees_with_the_oracle_on_random_scenes() {
    for seed in 1..=60u64 {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15 ^ seed.wrapping_mul(0x2545_F491_4F6C_DD1D));
        let n = 5 + (seed as usize % 25);
        let triangles: Vec<ScreenTriangle> = (0..n)
            .map(|i| ScreenTriangle {
                v: [rng.point(), rng.point(), rng.point()],
                face: i as u32,
            })
            .collect();
        let mut edges: Vec<ScreenEdge> = Vec::new();
        for t in &triangles {
            for k in 0..3 {
                edges.push(ScreenEdge {
                    a: t.v[k],
                    b: t.v[(k + 1) % 3],
                    faces: [t.face, NO_FACE],
                });
            }
        }
        for _ in 0..n {
            edges.push(ScreenEdge {
                a: rng.point(),
                b: rng.point(),
                faces: [NO_FACE; 2],
            });
        }
        assert_agree(&edges, &triangles, &format!("random scene {seed}"));
    }
}

#[test]
fn fast_path_agrees_with_the_oracle_on_every_fixture() {
    let names = [
        "cube.geo",
        "house.geo",
        "prism.geo",
        "bracket.geo",
        "tetrahedron.geo",
        "star.geo",
        "two-boxes.geo",
        "piercing.geo",
        "cyclic-bars.geo",
    ];
    let views = [
        ViewPreset::Isometric,
        ViewPreset::Trimetric,
        ViewPreset::Cabinet,
        ViewPreset::Perspective,
        ViewPreset::Perspective2,
    ];
    for name in names {
        for view in views {
            let options = RenderOptions::default()
                .with_preset(view)
                .with_rotation([10.0, -20.0, 35.0]);
            let s = screen_of(&scene_of(name), &options);
            assert_agree(s.edges(), &s.triangles, &format!("{name} {view}"));
        }
    }
    let bars = cyclic_bars();
    for view in views {
        let s = screen_of(&bars, &RenderOptions::default().with_preset(view));
        assert_agree(s.edges(), &s.triangles, &format!("cyclic bars {view}"));
    }
}

// ---------------------------------------------------------------------------------------------
// Known answers.

fn visible_layer_lengths(scene: &Scene, options: &RenderOptions) -> (usize, f64) {
    let s = screen_of(scene, options);
    let tol = scene_tolerance(s.edges(), &s.triangles);
    let pieces = split_edges(s.edges(), &s.triangles, &tol).to_vecs();
    (
        pieces.iter().map(Vec::len).sum(),
        total_length(s.edges(), &pieces),
    )
}

#[test]
fn a_cube_in_isometric_view_shows_nine_edges() {
    let options = RenderOptions::default().with_preset(ViewPreset::Isometric);
    let (count, length) = visible_layer_lengths(&scene_of("cube.geo"), &options);
    assert_eq!(count, 9);
    // Each edge of the 2-unit cube is foreshortened to 2·√(2/3).
    assert!(
        (length - 9.0 * 2.0 * (2.0f64 / 3.0).sqrt()).abs() < 1e-9,
        "{length}"
    );
    let rendered = render(
        &scene_of("cube.geo"),
        &options.clone().with_hidden(HiddenMode::Dashed),
    )
    .unwrap();
    // The three hidden edges meet at the hidden corner: joined for the dash pattern, they are
    // one polyline through two of them plus the third, 3 edges' worth of length in all.
    let hidden = rendered.drawing.layer("hidden").unwrap();
    assert_eq!(hidden.polylines.len(), 2);
    assert_eq!(
        hidden
            .polylines
            .iter()
            .map(|p| p.segments().count())
            .sum::<usize>(),
        3
    );
    assert_eq!(rendered.stats.hidden_pieces, 3);
    assert_eq!(
        rendered.drawing.layer("visible").unwrap().polylines.len(),
        9
    );
}

#[test]
fn a_cube_seen_face_on_shows_four_edges() {
    for view in [ViewPreset::Front, ViewPreset::Top, ViewPreset::Side] {
        let (count, length) = visible_layer_lengths(
            &scene_of("cube.geo"),
            &RenderOptions::default().with_preset(view),
        );
        assert_eq!(count, 4, "{view}");
        assert!((length - 8.0).abs() < 1e-9, "{view}: {length}");
    }
}

#[test]
fn a_box_partly_behind_another() {
    // Front view: box 1 is [0,2]³; box 2 spans x 1..4, z 1..3 farther back. Box 2's outline loses
    // its lower-left corner square [1,2]×[1,2] behind box 1.
    let (count, length) = visible_layer_lengths(
        &scene_of("two-boxes.geo"),
        &RenderOptions::default().with_preset(ViewPreset::Front),
    );
    assert_eq!(count, 8, "4 edges of box 1, 4 (2 cut) of box 2");
    assert!(
        (length - (8.0 + 2.0 + 1.0 + 3.0 + 2.0)).abs() < 1e-8,
        "{length}"
    );
}

#[test]
fn triangles_piercing_each_other_are_cut_at_the_piercing_point() {
    // Triangle 2's lower side runs from (2,−2,1) to (2,2,1) and pierces triangle 1 (in y = 0) at
    // its midpoint. Seen from the front-right, the part beyond y = 0 is behind triangle 1.
    let scene = scene_of("piercing.geo");
    let s = screen_of(
        &scene,
        &RenderOptions::default().with_preset(ViewPreset::Isometric),
    );
    let tol = scene_tolerance(s.edges(), &s.triangles);
    let pieces = split_edges(s.edges(), &s.triangles, &tol).to_vecs();
    let view = s.view;
    let (a, b) = (
        view.project(Point3::new(2.0, -2.0, 1.0)).unwrap(),
        view.project(Point3::new(2.0, 2.0, 1.0)).unwrap(),
    );
    let i = s
        .edges()
        .iter()
        .position(|e| (e.a == a && e.b == b) || (e.a == b && e.b == a))
        .expect("the lower side of triangle 2");
    // In the edge's own direction from (2,−2,1): visible up to the piercing point, then hidden
    // behind triangle 1 until the edge leaves its outline on screen.
    let forward_pieces: Vec<(f64, f64)> = if s.edges()[i].a == a {
        pieces[i].clone()
    } else {
        pieces[i]
            .iter()
            .rev()
            .map(|&(t0, t1)| (1.0 - t1, 1.0 - t0))
            .collect()
    };
    assert_eq!(forward_pieces.len(), 2, "{forward_pieces:?}");
    assert!(
        forward_pieces[0].0 == 0.0 && (forward_pieces[0].1 - 0.5).abs() < 1e-9,
        "cut at the piercing point: {forward_pieces:?}"
    );
    assert!(
        forward_pieces[1].0 > 0.55 && forward_pieces[1].1 == 1.0,
        "{forward_pieces:?}"
    );
}

/// Three tilted bars in cyclic overlap, arranged with exact 120° symmetry about the z axis: at each
/// corner one bar's high end lies over the next bar's low end. No painter's order exists.
fn cyclic_bars() -> Scene {
    let mut scene = Scene::new();
    for k in 0..3 {
        let (p, q) = (
            Point3::new(-4.0, -2.3094, 0.0),
            Point3::new(4.0, -2.3094, 0.0),
        );
        let dir = (q - p).normalize();
        let (p, q) = (p - dir * 1.5, q + dir * 1.5);
        let side = Vector3::new(0.0, 0.5, 0.0);
        let (z0, z1, thick) = (0.0, 2.0, 0.4);
        let v = vec![
            p - side + Vector3::Z * z0,
            p + side + Vector3::Z * z0,
            p + side + Vector3::Z * (z0 + thick),
            p - side + Vector3::Z * (z0 + thick),
            q - side + Vector3::Z * z1,
            q + side + Vector3::Z * z1,
            q + side + Vector3::Z * (z1 + thick),
            q - side + Vector3::Z * (z1 + thick),
        ];
        // Counter-clockwise from outside.
        let faces = vec![
            vec![0, 3, 2, 1],
            vec![4, 5, 6, 7],
            vec![0, 1, 5, 4],
            vec![3, 7, 6, 2],
            vec![0, 4, 7, 3],
            vec![1, 2, 6, 5],
        ];
        let mesh = Mesh::new(v, faces, Winding::CounterClockwise).unwrap();
        let turn = Transform3::rotation_z(k as f64 * 2.0 * std::f64::consts::PI / 3.0);
        scene
            .models
            .push(Model::new(format!("bar{k}"), mesh).with_transform(turn));
    }
    scene
}

#[test]
fn three_bars_in_cyclic_overlap() {
    let scene = cyclic_bars();
    let options = RenderOptions::default().with_preset(ViewPreset::Top);
    let s = screen_of(&scene, &options);
    let tol = scene_tolerance(s.edges(), &s.triangles);
    let pieces = split_edges(s.edges(), &s.triangles, &tol).to_vecs();
    // Visible length per bar: equal by symmetry, and less than the unhidden length (each bar
    // loses a piece under its neighbour).
    let per_model = s.edges().len() / 3;
    let lengths: Vec<f64> = (0..3)
        .map(|k| {
            total_length(
                &s.edges()[k * per_model..(k + 1) * per_model],
                &pieces[k * per_model..(k + 1) * per_model],
            )
        })
        .collect();
    let full: f64 = total_length(&s.edges()[..per_model], &vec![vec![(0.0, 1.0)]; per_model]);
    assert!(
        (lengths[0] - lengths[1]).abs() < 1e-6 * full
            && (lengths[1] - lengths[2]).abs() < 1e-6 * full,
        "{lengths:?}"
    );
    assert!(
        lengths[0] < full - 1.0,
        "each bar is partly hidden: {lengths:?} of {full}"
    );
}

#[test]
fn a_concave_bracket_seen_from_the_front_shows_its_l_outline() {
    let (count, length) = visible_layer_lengths(
        &scene_of("bracket.geo"),
        &RenderOptions::default().with_preset(ViewPreset::Front),
    );
    assert_eq!(count, 6);
    assert!(
        (length - 18.0).abs() < 1e-9,
        "perimeter of the L profile: {length}"
    );
}

#[test]
fn a_fine_dome_seen_from_above_loses_no_line() {
    // z = −0.2(x² + y²) on [−1, 1]²: its steepest slope is under 30°, so seen from 60° above the
    // horizon nothing hides anything. Every grid line must come out whole, even at 300 × 300.
    let n = 300;
    let mut vertices = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (
                -1.0 + 2.0 * i as f64 / n as f64,
                -1.0 + 2.0 * j as f64 / n as f64,
            );
            vertices.push(Point3::new(x, y, -0.2 * (x * x + y * y)));
        }
    }
    let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
    let faces: Vec<Vec<u32>> = (0..n)
        .flat_map(|j| {
            (0..n).map(move |i| vec![id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)])
        })
        .collect();
    let mesh = Mesh::new(vertices, faces, Winding::CounterClockwise).unwrap();
    let scene = Scene::new().with_model(Model::new("dome", mesh).open());
    let camera = trazo::view::Camera::new(
        Point3::ZERO,
        Vector3::new(0.3, -0.5, (0.34f64).sqrt() * 3.0_f64.sqrt()),
        10.0,
        Vector3::Z,
    )
    .unwrap();
    let view = trazo::view::View::new(camera, trazo::view::Projection::Orthographic).unwrap();
    let s = screen_of(&scene, &RenderOptions::default().with_view(view));
    let tol = scene_tolerance(s.edges(), &s.triangles);
    let pieces = split_edges(s.edges(), &s.triangles, &tol).to_vecs();
    let whole = pieces
        .iter()
        .filter(|p| p.as_slice() == [(0.0, 1.0)])
        .count();
    assert_eq!(
        whole,
        s.edges().len(),
        "every one of the {} grid segments is whole",
        s.edges().len()
    );
}

#[test]
fn geometry_that_must_hide_emits_nothing() {
    // A small box inside a closed cube, and a free polyline inside it, drawn on their own layer.
    let must = Pen {
        number: 9,
        color: "red".parse().unwrap(),
        width: 0.5,
    };
    let inner = fixture("cube.geo");
    let inner = Model::new("inner", inner)
        .with_transform(
            Transform3::scale(0.25, 0.25, 0.25)
                .then(Transform3::translation(Vector3::new(0.7, 0.8, 0.6))),
        )
        .with_layer("must-hide", must.clone());
    let line = Line3 {
        points: vec![
            Point3::new(0.2, 0.2, 0.2),
            Point3::new(1.8, 1.5, 1.7),
            Point3::new(0.3, 1.9, 1.0),
        ],
        layer: "must-hide".into(),
        pen: must,
    };
    let mut scene = scene_of("cube.geo");
    scene.models.push(inner);
    scene.lines.push(line);
    for view in [
        ViewPreset::Isometric,
        ViewPreset::Front,
        ViewPreset::Perspective,
        ViewPreset::Perspective1,
        ViewPreset::Cavalier,
    ] {
        for cull in [false, true] {
            let drawing = render(
                &scene,
                &RenderOptions::default().with_preset(view).with_cull(cull),
            )
            .unwrap()
            .drawing;
            let layer = drawing.layer("must-hide").expect("the layer exists");
            assert!(
                layer.polylines.is_empty(),
                "{view} cull={cull}: {} pieces leaked",
                layer.polylines.len()
            );
            assert!(!drawing.layer("visible").unwrap().polylines.is_empty());
        }
    }
}

#[test]
fn culling_keeps_the_visible_answer_of_closed_solids() {
    for name in [
        "cube.geo",
        "house.geo",
        "bracket.geo",
        "star.geo",
        "prism.geo",
    ] {
        for view in [
            ViewPreset::Isometric,
            ViewPreset::Dimetric,
            ViewPreset::Perspective,
        ] {
            let plain =
                visible_layer_lengths(&scene_of(name), &RenderOptions::default().with_preset(view));
            let culled = visible_layer_lengths(
                &scene_of(name),
                &RenderOptions::default().with_preset(view).with_cull(true),
            );
            assert_eq!(plain.0, culled.0, "{name} {view}");
            assert!(
                (plain.1 - culled.1).abs() < 1e-9 * plain.1,
                "{name} {view}: {plain:?} vs {culled:?}"
            );
        }
    }
}

#[test]
fn intersection_lines_of_piercing_faces() {
    let options = RenderOptions::default()
        .with_preset(ViewPreset::Isometric)
        .with_intersections(true);
    let s = screen_of(&scene_of("piercing.geo"), &options);
    let cut = s
        .styles
        .iter()
        .position(|(l, _)| l == "intersections")
        .expect("an intersections style") as u32;
    let cuts: Vec<&ScreenEdge> = s
        .edges()
        .iter()
        .zip(s.edge_styles())
        .filter(|(_, st)| **st == cut)
        .map(|(e, _)| e)
        .collect();
    assert_eq!(cuts.len(), 1);
    // The common segment runs from (2,0,1) to (2,0,3): vertical, 2 long, seen at √(2/3).
    let (a, b) = (
        s.view.project(Point3::new(2.0, 0.0, 1.0)).unwrap(),
        s.view.project(Point3::new(2.0, 0.0, 3.0)).unwrap(),
    );
    let e = cuts[0];
    let matches = |p: Point3, q: Point3| (p - e.a).length() < 1e-9 && (q - e.b).length() < 1e-9;
    assert!(matches(a, b) || matches(b, a), "{e:?}");
    // It takes part in hidden-line removal and agrees with the oracle like every other edge.
    assert_agree(s.edges(), &s.triangles, "piercing with intersections");
    let drawing = render(&scene_of("piercing.geo"), &options).unwrap().drawing;
    assert_eq!(
        drawing.layer("intersections").unwrap().polylines.len(),
        1,
        "wholly visible from this side"
    );
}

#[test]
fn leaving_out_the_back_faces_of_solids_changes_nothing() {
    // Closed solids seen from outside skip their back faces as occluders; marking the models open
    // turns that off. Both must give the same visible pieces.
    for name in [
        "cube.geo",
        "house.geo",
        "bracket.geo",
        "star.geo",
        "two-boxes.geo",
        "cyclic-bars.geo",
        "tetrahedron.geo",
    ] {
        for view in [
            ViewPreset::Isometric,
            ViewPreset::Perspective,
            ViewPreset::Cavalier,
            ViewPreset::Perspective1,
        ] {
            let options = RenderOptions::default()
                .with_preset(view)
                .with_rotation([15.0, -25.0, 40.0]);
            let solid = scene_of(name);
            let mut open = solid.clone();
            open.models[0] = open.models[0].clone().open();
            let (a, b) = (screen_of(&solid, &options), screen_of(&open, &options));
            assert!(
                a.triangles.len() < b.triangles.len(),
                "{name} {view}: back faces left out"
            );
            let pa = trazo::render::split_screen(&a, &|_, _| {}).to_vecs();
            let pb = trazo::render::split_screen(&b, &|_, _| {}).to_vecs();
            assert_eq!(a.edges(), b.edges());
            let (la, lb) = (total_length(a.edges(), &pa), total_length(b.edges(), &pb));
            assert!((la - lb).abs() < 1e-9 * lb, "{name} {view}: {la} vs {lb}");
            assert_eq!(
                pa.iter().map(Vec::len).sum::<usize>(),
                pb.iter().map(Vec::len).sum::<usize>(),
                "{name} {view}"
            );
        }
    }
}

#[test]
fn geometry_running_past_the_eye_is_cut_to_the_field_of_view() {
    // A 200-unit floor runs under and behind a perspective camera looking at a cube.
    let floor = Mesh::new(
        vec![
            Point3::new(-100.0, -100.0, 0.0),
            Point3::new(100.0, -100.0, 0.0),
            Point3::new(100.0, 100.0, 0.0),
            Point3::new(-100.0, 100.0, 0.0),
        ],
        vec![vec![0, 1, 2, 3]],
        Winding::CounterClockwise,
    )
    .unwrap();
    let cube = Model::new("cube", fixture("cube.geo")).with_layer("cube", Pen::default());
    let scene = Scene::new()
        .with_model(Model::new("floor", floor).open())
        .with_model(cube);
    let camera = trazo::view::Camera::new(
        Point3::new(1.0, 1.0, 1.0),
        Vector3::new(0.2, -1.0, 0.4),
        6.0,
        Vector3::Z,
    )
    .unwrap();
    let view = trazo::view::View::new(camera, trazo::view::Projection::Perspective).unwrap();
    let options = RenderOptions::default().with_view(view);
    let s = screen_of(&scene, &options);
    assert!(s.edges().iter().all(|e| [e.a, e.b]
        .iter()
        .all(|p| p.x.abs() <= 12.0 + 1e-9 && p.y.abs() <= 12.0 + 1e-9)));
    let drawing = render(&scene, &options).unwrap().drawing;
    let cube_layer = drawing.layer("cube").unwrap();
    let xs: Vec<f64> = cube_layer
        .polylines
        .iter()
        .flat_map(|p| p.points.iter().map(|q| q.x))
        .collect();
    let width = xs.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
        - xs.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(
        width > 20.0,
        "the cube keeps a usable size on the page: {width} mm"
    );
}

#[test]
fn the_classic_splot_demo_agrees_with_the_oracle() {
    // sin(x²+y²)/(x²+y²) on [−3, 3]² at 20 isosamples (the oracle is quadratic), drawn by
    // `surface::splot` with hidden3d at gnuplot's `view 60,30`; the oracle sees the raw grid.
    use trazo::surface::{splot, SplotOptions, SurfaceGrid, SurfacePlot};
    let f = |x: f64, y: f64| {
        let r2 = x * x + y * y;
        if r2 == 0.0 {
            1.0
        } else {
            r2.sin() / r2
        }
    };
    let grid = SurfaceGrid::function(f, (-3.0, 3.0), (-3.0, 3.0), 20, 20).unwrap();
    let options = SplotOptions::default().with_hidden3d(true).with_axes(false);
    let plot = splot(&[SurfacePlot::new(grid.clone())], &options).unwrap();
    let drawn: f64 = plot
        .drawing
        .layer("surface")
        .unwrap()
        .polylines
        .iter()
        .map(|p| p.length())
        .sum();
    // The oracle's scene: every cell as its two triangles, every grid segment with its cells.
    let screen = |i: usize, j: usize| {
        plot.view
            .project(plot.map.apply(grid.point(i, j).unwrap()))
            .unwrap()
    };
    let (nu, nv) = grid.size();
    let cell = |i: usize, j: usize| (j * (nu - 1) + i) as u32;
    let mut triangles = Vec::new();
    for j in 0..nv - 1 {
        for i in 0..nu - 1 {
            for tri in SurfaceGrid::cell_triangles(i, j) {
                triangles.push(ScreenTriangle {
                    v: tri.map(|(a, b)| screen(a, b)),
                    face: cell(i, j),
                });
            }
        }
    }
    let mut edges = Vec::new();
    for j in 0..nv {
        for i in 0..nu {
            if i + 1 < nu {
                let below = if j > 0 { cell(i, j - 1) } else { NO_FACE };
                let above = if j + 1 < nv { cell(i, j) } else { NO_FACE };
                edges.push(ScreenEdge {
                    a: screen(i, j),
                    b: screen(i + 1, j),
                    faces: [below, above],
                });
            }
            if j + 1 < nv {
                let left = if i > 0 { cell(i - 1, j) } else { NO_FACE };
                let right = if i + 1 < nu { cell(i, j) } else { NO_FACE };
                edges.push(ScreenEdge {
                    a: screen(i, j),
                    b: screen(i, j + 1),
                    faces: [left, right],
                });
            }
        }
    }
    assert!(edges.len() > 700 && triangles.len() > 700);
    let (depth_eps, inside_eps) = oracle_tolerances(&edges, &triangles);
    let expected = total_length(&edges, &oracle(&edges, &triangles, depth_eps, inside_eps));
    // Screen to page is a uniform scale.
    let (p, q) = (plot.fit.apply(Point2::ZERO), plot.fit.apply(Point2::X));
    let scale = (q - p).length();
    assert!(
        (drawn - expected * scale).abs() <= 1e-6 * drawn,
        "splot draws {drawn} mm of surface, the oracle {} mm",
        expected * scale
    );
}

#[test]
fn the_whole_line_pipeline_agrees_with_the_oracle_on_raw_fixtures() {
    // The oracle sees every face and edge of the raw models (no culling, its own triangulation
    // and tolerances); the fast path goes through project_scene and split_screen as render does.
    for name in [
        "cube.geo",
        "house.geo",
        "prism.geo",
        "bracket.geo",
        "star.geo",
        "two-boxes.geo",
        "piercing.geo",
        "cyclic-bars.geo",
    ] {
        for view in [
            ViewPreset::Isometric,
            ViewPreset::Cabinet,
            ViewPreset::Perspective,
        ] {
            let scene = scene_of(name);
            let options = RenderOptions::default()
                .with_preset(view)
                .with_rotation([10.0, -20.0, 35.0]);
            let screen = project_scene(&scene, &options).unwrap();
            let fast = total_length(screen.edges(), &split_screen(&screen, &|_, _| {}).to_vecs());
            let (rotation, v) = scene_view(&scene, &options).unwrap();
            let (edges, triangles) = raw_screen(&scene, rotation, &v);
            let (depth_eps, inside_eps) = oracle_tolerances(&edges, &triangles);
            let slow = total_length(&edges, &oracle(&edges, &triangles, depth_eps, inside_eps));
            assert!(
                (fast - slow).abs() <= 1e-7 * slow,
                "{name} {view}: render draws {fast}, the oracle {slow}"
            );
        }
    }
}
