//! The painter's algorithm against an independent oracle: a ray cast per pixel.
//!
//! Every face becomes its own model with its own fill colour. For a pixel of the raster preview
//! the oracle projects every face, finds the faces whose projection contains the pixel centre
//! and takes the nearest by its plane's depth there. Where the oracle gives the same face at the
//! centre and at eight points a few pixels around it (so no visible edge is near), the preview
//! (and no edge that could be visible there passes within those pixels) the preview
//! must show exactly that face's colour: a face painted in the wrong order, a hidden outline
//! showing through or a split line stroked as an outline would all change the pixel.

mod common;

use std::path::Path;
use std::process::Command;
use trazo::backend::{rasterise, PngOptions};
use trazo::backend::{write_svg, SvgOptions};
use trazo::drawing::{Color, Drawing};
use trazo::geom::{Point2, Point3, Transform2};
use trazo::model::{read_geo, GeoLimits, Mesh, Winding};
use trazo::painter::shade::{Light, Lighting};
use trazo::painter::{render_filled, render_filled_ordered, PaintOrder, Painted};
use trazo::render::RenderOptions;
use trazo::scene::{Model, Scene};
use trazo::view::{View, ViewPreset};

const DPI: f64 = 72.0;

fn fixture(name: &str) -> Mesh {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures")
        .join(name);
    read_geo(&path, &GeoLimits::default()).unwrap()
}

fn face_color(k: usize) -> Color {
    Color::rgb(
        (60 + (k * 67) % 190) as u8,
        (60 + (k * 131) % 190) as u8,
        (60 + (k * 29 + 90) % 190) as u8,
    )
}

/// One model per face, each with its own colour, open (never culled).
fn scene_of_faces(meshes: &[Mesh]) -> Scene {
    let mut scene = Scene::new();
    for mesh in meshes {
        for face in mesh.faces() {
            let k = scene.models.len();
            let m = Mesh::new(
                mesh.vertices().to_vec(),
                vec![face.to_vec()],
                mesh.winding(),
            )
            .unwrap();
            let mut model = Model::new(format!("f{k}"), m).open();
            model.fill = face_color(k);
            scene.models.push(model);
        }
    }
    let colours: std::collections::HashSet<_> = scene.models.iter().map(|m| m.fill).collect();
    assert_eq!(colours.len(), scene.models.len(), "distinct colours");
    scene
}

struct OracleFace {
    page: Vec<Point2>,
    /// depth = a·X + b·Y + c in page coordinates.
    depth: Option<(f64, f64, f64)>,
    color: Color,
}

struct Oracle {
    faces: Vec<OracleFace>,
}

impl Oracle {
    /// The faces as the painter's page fit places them (no rotation, no near clipping).
    fn new(scene: &Scene, view: &View, options: &RenderOptions) -> Self {
        let screen: Vec<Vec<Point3>> = scene
            .models
            .iter()
            .map(|m| {
                m.mesh.faces()[0]
                    .iter()
                    .map(|&i| {
                        view.project(m.transform.apply(m.mesh.vertices()[i as usize]))
                            .unwrap()
                    })
                    .collect()
            })
            .collect();
        let all = screen.iter().flatten();
        let lo = all
            .clone()
            .fold(Point2::splat(f64::INFINITY), |a, p| a.min(p.truncate()));
        let hi = all.fold(Point2::splat(f64::NEG_INFINITY), |a, p| a.max(p.truncate()));
        let fit: Transform2 = options.page.fit(lo, hi);
        let faces = screen
            .iter()
            .zip(&scene.models)
            .map(|(pts, m)| {
                let page: Vec<Point3> = pts
                    .iter()
                    .map(|p| fit.apply(p.truncate()).extend(p.z))
                    .collect();
                let n = trazo::geom::newell_normal(page.iter().copied());
                let c = page.iter().fold(Point3::ZERO, |a, p| a + *p) / page.len() as f64;
                let depth = (n.z.abs() > 1e-9 * n.length())
                    .then(|| (-n.x / n.z, -n.y / n.z, n.dot(c) / n.z));
                OracleFace {
                    page: page.iter().map(|p| p.truncate()).collect(),
                    depth,
                    color: m.fill,
                }
            })
            .collect();
        Oracle { faces }
    }

    /// Index of the nearest face covering `p`, if any.
    fn top(&self, p: Point2) -> Option<usize> {
        let mut best: Option<(f64, usize)> = None;
        for (k, f) in self.faces.iter().enumerate() {
            let Some((a, b, c)) = f.depth else { continue };
            if !inside(&f.page, p) {
                continue;
            }
            let d = a * p.x + b * p.y + c;
            if best.is_none_or(|(bd, _)| d < bd) {
                best = Some((d, k));
            }
        }
        best.map(|b| b.1)
    }

    /// Whether `p` is within `margin` of an edge that may be visible at `p`: any edge of the
    /// top face or of a face whose plane passes in front of it there (all edges over the
    /// background). Edges of faces behind the top face are hidden: their outline must not show,
    /// so pixels near them are still checked.
    fn near_a_possibly_visible_edge(&self, p: Point2, top: Option<usize>, margin: f64) -> bool {
        let top_depth = top.and_then(|k| self.depth(k, p)).unwrap_or(f64::INFINITY);
        self.faces.iter().enumerate().any(|(k, f)| {
            let maybe_in_front =
                Some(k) == top || self.depth(k, p).is_none_or(|d| d <= top_depth + 1e-9);
            maybe_in_front
                && (0..f.page.len()).any(|e| {
                    let (a, b) = (f.page[e], f.page[(e + 1) % f.page.len()]);
                    let t = ((p - a).dot(b - a) / (b - a).length_squared()).clamp(0.0, 1.0);
                    (a + (b - a) * t - p).length() < margin
                })
        })
    }

    fn depth(&self, k: usize, p: Point2) -> Option<f64> {
        self.faces[k].depth.map(|(a, b, c)| a * p.x + b * p.y + c)
    }

    /// `(checked, wrong)` pixels of `fb` (every `step`-th in each direction).
    fn compare(
        &self,
        pixel: impl Fn(i64, i64) -> Color,
        (w, h): (u32, u32),
        step: usize,
        tol: i32,
    ) -> (usize, usize) {
        let scale = DPI / 25.4;
        let margin = 3.0 / scale;
        let (mut checked, mut wrong) = (0, 0);
        for j in (0..h as i64).step_by(step) {
            for i in (0..w as i64).step_by(step) {
                let p = Point2::new((i as f64 + 0.5) / scale, (j as f64 + 0.5) / scale);
                let t = self.top(p);
                let stable = (0..8).all(|k| {
                    let a = std::f64::consts::TAU * k as f64 / 8.0;
                    self.top(p + Point2::new(a.cos(), a.sin()) * margin) == t
                });
                if !stable || self.near_a_possibly_visible_edge(p, t, margin) {
                    continue;
                }
                checked += 1;
                let expect = t.map_or(Color::WHITE, |k| self.faces[k].color);
                if !close(pixel(i, j), expect, tol) {
                    if std::env::var_os("TRAZO_DEBUG_ORACLE").is_some() {
                        println!(
                            "pixel ({i}, {j}): {:?}, expected {expect:?} (face {t:?})",
                            pixel(i, j)
                        );
                    }
                    wrong += 1;
                }
            }
        }
        (checked, wrong)
    }
}

fn close(a: Color, b: Color, tol: i32) -> bool {
    (i32::from(a.r) - i32::from(b.r)).abs() <= tol
        && (i32::from(a.g) - i32::from(b.g)).abs() <= tol
        && (i32::from(a.b) - i32::from(b.b)).abs() <= tol
}

fn inside(poly: &[Point2], p: Point2) -> bool {
    let mut winding = 0;
    for k in 0..poly.len() {
        let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
        let cross = (b - a).perp_dot(p - a);
        if a.y <= p.y && b.y > p.y && cross > 0.0 {
            winding += 1;
        } else if b.y <= p.y && a.y > p.y && cross < 0.0 {
            winding -= 1;
        }
    }
    winding != 0
}

/// Renders and compares with the oracle; returns `(checked, wrong, painted)`.
fn check(scene: &Scene, options: &RenderOptions, order: PaintOrder) -> (usize, usize, Painted) {
    let painted = render_filled_ordered(scene, options, None, order).unwrap();
    let fb = rasterise(&painted.drawing, &PngOptions::default().with_dpi(DPI)).unwrap();
    let oracle = Oracle::new(scene, &painted.view, options);
    let (checked, wrong) = oracle.compare(
        |i, j| fb.pixel(i, j).unwrap(),
        (fb.width(), fb.height()),
        3,
        2,
    );
    (checked, wrong, painted)
}

fn floor_and_box() -> Mesh {
    // A long floor y ∈ [0, 20] and a unit box standing on its far end (seen from −y, above).
    let mut v = vec![
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(3.0, 0.0, 0.0),
        Point3::new(3.0, 20.0, 0.0),
        Point3::new(0.0, 20.0, 0.0),
    ];
    let mut faces = vec![vec![0, 1, 2, 3]];
    let base = v.len() as u32;
    for k in 0..8 {
        v.push(Point3::new(
            1.0 + (k & 1) as f64,
            18.0 + ((k >> 1) & 1) as f64,
            ((k >> 2) & 1) as f64 * 1.5,
        ));
    }
    for q in [
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
        [4, 5, 7, 6],
    ] {
        faces.push(q.iter().map(|&i| base + i).collect());
    }
    Mesh::new(v, faces, Winding::Clockwise).unwrap()
}

fn front_from_above() -> RenderOptions {
    // Looking from −y and above: depth grows with y, the floor's far end is where the box is.
    let camera = trazo::view::Camera::new(
        Point3::new(1.5, 10.0, 0.0),
        Point3::new(0.0, -1.0, 0.6),
        40.0,
        Point3::Z,
    )
    .unwrap();
    let view = View::new(camera, trazo::view::Projection::Orthographic).unwrap();
    RenderOptions::default().with_view(view)
}

#[test]
fn mean_depth_fails_where_the_bsp_order_is_right() {
    let scene = scene_of_faces(&[floor_and_box()]);
    let options = front_from_above();
    let (checked, wrong_mean, _) = check(&scene, &options, PaintOrder::MeanDepth);
    let (checked_bsp, wrong_bsp, painted) = check(&scene, &options, PaintOrder::Bsp);
    println!("mean depth: {wrong_mean}/{checked} wrong; bsp: {wrong_bsp}/{checked_bsp} wrong");
    assert!(checked > 1000);
    assert!(wrong_mean > 100, "the floor painted over the box");
    assert_eq!(wrong_bsp, 0);
    // One layer: every model draws on `visible`.
    assert_eq!(painted.drawing.layers.len(), 1);
}

#[test]
fn cyclic_bars_and_piercing_faces_in_several_views() {
    for name in [
        "cyclic-bars.geo",
        "piercing.geo",
        "two-boxes.geo",
        "house.geo",
    ] {
        let scene = scene_of_faces(&[fixture(name)]);
        for preset in [
            ViewPreset::Isometric,
            ViewPreset::Perspective,
            ViewPreset::Cavalier,
            ViewPreset::Top,
        ] {
            let options = RenderOptions::default().with_preset(preset);
            let (checked, wrong, painted) = check(&scene, &options, PaintOrder::Bsp);
            println!(
                "{name} {preset:?}: {wrong}/{checked} wrong, {:?}",
                painted.stats
            );
            assert!(checked > 1000, "{name} {preset:?}");
            assert_eq!(wrong, 0, "{name} {preset:?}");
        }
    }
}

fn pinwheel() -> Mesh {
    // Four tilted sheets, each lying over the next at one corner and under the previous at the
    // other: no order of whole faces is right from above.
    let v = vec![
        // A: y ∈ [0, 1], rising with x.
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(3.0, 0.0, 2.0),
        Point3::new(3.0, 1.0, 2.0),
        Point3::new(0.0, 1.0, 0.0),
        // B: x ∈ [2, 3], rising with y.
        Point3::new(2.0, 0.0, 0.0),
        Point3::new(3.0, 0.0, 0.0),
        Point3::new(3.0, 3.0, 2.0),
        Point3::new(2.0, 3.0, 2.0),
        // C: y ∈ [2, 3], rising toward x = 0.
        Point3::new(0.0, 2.0, 2.0),
        Point3::new(3.0, 2.0, 0.0),
        Point3::new(3.0, 3.0, 0.0),
        Point3::new(0.0, 3.0, 2.0),
        // D: x ∈ [0, 1], rising toward y = 0.
        Point3::new(0.0, 0.0, 2.0),
        Point3::new(1.0, 0.0, 2.0),
        Point3::new(1.0, 3.0, 0.0),
        Point3::new(0.0, 3.0, 0.0),
    ];
    let faces: Vec<Vec<u32>> = (0..4)
        .map(|k| (0..4).map(|i| 4 * k + i).collect())
        .collect();
    Mesh::new(v, faces, Winding::CounterClockwise).unwrap()
}

#[test]
fn true_cyclic_overlap_is_split() {
    let scene = scene_of_faces(&[pinwheel()]);
    for preset in [ViewPreset::Top, ViewPreset::Perspective] {
        let options = RenderOptions::default().with_preset(preset);
        let (checked, wrong, painted) = check(&scene, &options, PaintOrder::Bsp);
        println!(
            "pinwheel {preset:?}: {wrong}/{checked} wrong, {:?}",
            painted.stats
        );
        assert!(painted.stats.splits >= 1);
        assert_eq!(wrong, 0, "{preset:?}");
        if preset == ViewPreset::Top {
            let (_, wrong_mean, _) = check(&scene, &options, PaintOrder::MeanDepth);
            assert!(
                wrong_mean > 0,
                "from above no order of whole faces is right"
            );
        }
    }
}

#[test]
fn opacity_lets_the_far_face_show_through() {
    let mut scene = scene_of_faces(&[fixture("piercing.geo")]);
    for m in &mut scene.models {
        m.opacity = 0.5;
        m.fill = if m.name == "f0" {
            Color::rgb(255, 0, 0)
        } else {
            Color::rgb(0, 0, 255)
        };
    }
    let options = RenderOptions::default().with_preset(ViewPreset::Isometric);
    let painted = render_filled(&scene, &options, None).unwrap();
    let fb = rasterise(&painted.drawing, &PngOptions::default().with_dpi(DPI)).unwrap();
    let oracle = Oracle::new(&scene, &painted.view, &options);
    // Where both triangles cover a pixel, the colour is half the near one over half (the far
    // one over white): both red and blue show.
    let scale = DPI / 25.4;
    let mut both = 0;
    for j in 0..fb.height() as i64 {
        for i in 0..fb.width() as i64 {
            let p = Point2::new((i as f64 + 0.5) / scale, (j as f64 + 0.5) / scale);
            if !oracle.faces.iter().all(|f| inside(&f.page, p)) {
                continue;
            }
            let far_is_red = oracle.top(p) == Some(1);
            let c = fb.pixel(i, j).unwrap();
            // Far over white at ½, then near over that at ½.
            let expect = if far_is_red {
                Color::rgb(128, 64, 191)
            } else {
                Color::rgb(191, 64, 128)
            };
            if close(c, expect, 2) {
                both += 1;
            }
        }
    }
    assert!(both > 500, "{both}");
    assert!(painted
        .drawing
        .layers
        .iter()
        .flat_map(|l| &l.fills)
        .any(|f| f.opacity == 0.5));
}

#[test]
fn shaded_render_is_lit_by_the_formula() {
    // The house from the top: the roof slopes face ±x; a light far along +x lights one slope.
    let mesh = fixture("house.geo");
    let scene = Scene::new().with_model(Model::new("house", mesh));
    let lighting = Lighting::default()
        .with_ambient(0.0)
        .with_light(Light::new(Point3::new(1000.0, 3.0, 4.0), 1001.0));
    let options = RenderOptions::default().with_preset(ViewPreset::Top);
    let painted = render_filled(&scene, &options, Some(&lighting)).unwrap();
    let colours: Vec<Color> = painted
        .drawing
        .layers
        .iter()
        .flat_map(|l| &l.fills)
        .map(|f| f.color)
        .collect();
    // Roof slope toward +x: normal (1, 0, 1)/√2, centroid (3, 3, 4), L = (1, 0, 0), D = 997:
    // R·P(L·N)/(C + D) with R = 235/255.
    let lit = (235.0 * 0.5f64.sqrt() * 1001.0 / 998.0).round() as u8;
    assert!(
        colours
            .iter()
            .any(|c| (i32::from(c.r) - i32::from(lit)).abs() <= 2),
        "{colours:?} {lit}"
    );
    assert!(
        colours.contains(&Color::BLACK),
        "the slope facing away gets no light"
    );
}

/// Ours and rsvg's rendering of the same filled SVG agree with the oracle.
#[test]
fn filled_svg_through_rsvg_matches_the_oracle() {
    if !common::tool("rsvg-convert") {
        return;
    }
    let dir = std::env::temp_dir().join(format!("trazo-painter-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = scene_of_faces(&[pinwheel()]);
    let options = RenderOptions::default().with_preset(ViewPreset::Top);
    let mut results = Vec::new();
    for order in [PaintOrder::Bsp, PaintOrder::MeanDepth] {
        let painted = render_filled_ordered(&scene, &options, None, order).unwrap();
        let (w, h, pixels) = through_rsvg(&painted.drawing, &dir);
        let oracle = Oracle::new(&scene, &painted.view, &options);
        let (checked, wrong) = oracle.compare(
            |i, j| {
                let p = pixels[((h as i64 - 1 - j) * w as i64 + i) as usize];
                Color::rgb(p[0], p[1], p[2])
            },
            (w, h),
            2,
            // Antialiasing: where two fragments of a face meet along a cut, each covers part of
            // the boundary pixels and a trace of what lies below blends in (measured: 3 levels).
            6,
        );
        println!("{order:?} through rsvg: {wrong}/{checked} wrong");
        assert!(checked > 1000);
        results.push(wrong);
    }
    assert_eq!(results[0], 0, "BSP order through rsvg");
    assert!(results[1] > 0, "the comparison can fail");
    std::fs::remove_dir_all(&dir).unwrap();
}

fn through_rsvg(d: &Drawing, dir: &Path) -> (u32, u32, Vec<[u8; 3]>) {
    let svg = dir.join("d.svg");
    let mut text = Vec::new();
    write_svg(
        d,
        &SvgOptions::default().with_background(Color::WHITE),
        &mut text,
    )
    .unwrap();
    std::fs::write(&svg, &text).unwrap();
    let fb = rasterise(d, &PngOptions::default().with_dpi(DPI)).unwrap();
    let (w, h) = (fb.width(), fb.height());
    let out = dir.join("rsvg.png");
    let status = Command::new("rsvg-convert")
        .args(["-w", &w.to_string(), "-h", &h.to_string(), "-o"])
        .arg(&out)
        .arg(&svg)
        .status()
        .unwrap();
    assert!(status.success());
    let decoder = png::Decoder::new(std::fs::File::open(&out).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = match info.color_type {
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        other => panic!("unexpected colour type {other:?}"),
    };
    assert_eq!((info.width, info.height), (w, h));
    let pixels = buf[..info.buffer_size()]
        .chunks_exact(channels)
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    (w, h, pixels)
}

#[test]
fn a_filled_triangle_mesh_is_outlined_along_its_features_only() {
    // The STL cube (12 triangles, feature edges) must paint like the .geo cube (6 quads): the
    // diagonals of its square faces are not outlined.
    let dark = |d: &Drawing| {
        let fb = rasterise(d, &PngOptions::default()).unwrap();
        fb.rgb_top_down()
            .chunks(3)
            .filter(|p| p.iter().map(|&v| v as u32).sum::<u32>() < 300)
            .count()
    };
    let options = RenderOptions::default().with_preset(ViewPreset::Isometric);
    let stl = trazo::scene::load(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/cube-ascii.stl"),
        &Default::default(),
    )
    .unwrap();
    let triangles = render_filled(
        &Scene {
            models: stl,
            lines: Vec::new(),
        },
        &options,
        None,
    )
    .unwrap()
    .drawing;
    let quads = render_filled(
        &Scene::new().with_model(Model::new("cube", fixture("cube.geo"))),
        &options,
        None,
    )
    .unwrap()
    .drawing;
    let (t, q) = (dark(&triangles), dark(&quads));
    assert!(q > 500, "the quads' outlines are drawn: {q}");
    assert!(
        (t as f64 - q as f64).abs() < 0.03 * q as f64,
        "outline ink: triangles {t} vs quads {q}"
    );
}
