//! Hidden-line benchmark: `cargo bench --bench hidden`.
//!
//! Prints, per case: triangles, drawn edges, visible pieces, wall time of the render (and of its
//! phases: projection, hidden-line split, page assembly) and of writing the SVG, and the peak resident memory of a
//! process that ran only that case (each case runs in a child process of this binary).
//! Cases: the height field z = sin(x²+y²)/(x²+y²) on [−3, 3]² seen from 30° above the horizon
//! (gnuplot's `view 60,30`) at 100–700 cells a side (two triangles per cell, grid lines drawn),
//! and icospheres of 82k, 328k and 1.3M triangles in perspective with every edge drawn.

use std::process::Command;
use std::time::Instant;
use trazo::backend::{svg_string, SvgOptions};
use trazo::geom::{Point3, Vector3};

use trazo::model::icosphere;
use trazo::render::{assemble_render, project_scene, split_screen, RenderOptions};
use trazo::scene::{Model, Scene};
use trazo::surface::SurfaceGrid;
use trazo::view::{Camera, Projection, View, ViewPreset};

fn sinc2(x: f64, y: f64) -> f64 {
    let r2 = x * x + y * y;
    if r2 == 0.0 {
        1.0
    } else {
        r2.sin() / r2
    }
}

fn run_case(name: &str) {
    let (scene, options) = if let Some(n) = name.strip_prefix("heightfield-") {
        let n: usize = n.parse().expect("cells");
        let grid = SurfaceGrid::function(sinc2, (-3.0, 3.0), (-3.0, 3.0), n + 1, n + 1).unwrap();
        let scene = Scene::new().with_model(grid.to_model("surface"));
        let (rx, rz) = (60f64.to_radians(), 30f64.to_radians());
        let normal = Vector3::new(rx.sin() * rz.sin(), -rx.sin() * rz.cos(), rx.cos());
        let camera = Camera::new(Point3::new(0.0, 0.0, 0.3), normal, 20.0, Vector3::Z).unwrap();
        (
            scene,
            RenderOptions::default()
                .with_view(View::new(camera, Projection::Orthographic).unwrap()),
        )
    } else if let Some(level) = name.strip_prefix("icosphere-") {
        let mesh = icosphere(level.parse().expect("level"), 1.0);
        let scene = Scene::new().with_model(Model::new("sphere", mesh));
        (
            scene,
            RenderOptions::default().with_preset(ViewPreset::Perspective),
        )
    } else {
        panic!("unknown case {name}");
    };
    let triangles: usize = scene
        .models
        .iter()
        .map(|m| m.mesh.faces().iter().map(|f| f.len() - 2).sum::<usize>())
        .sum();
    let start = Instant::now();
    let screen = project_scene(&scene, &options).unwrap();
    let t_project = start.elapsed().as_secs_f64();
    let visible = split_screen(&screen, &|_, _| {});
    let t_hide = start.elapsed().as_secs_f64() - t_project;
    let rendered = assemble_render(&screen, &visible.into(), &options);
    let render_time = start.elapsed().as_secs_f64();
    let t_assemble = render_time - t_project - t_hide;
    let start = Instant::now();
    let svg = svg_string(&rendered.drawing, &SvgOptions::default());
    let svg_time = start.elapsed().as_secs_f64();
    let peak_kb = std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
        })
        .unwrap_or(f64::NAN);
    println!(
        "| {name:<16} | {triangles:>9} | {:>9} | {:>9} | {render_time:>8.3} | {t_project:>7.3} | {t_hide:>7.3} | {t_assemble:>7.3} | {svg_time:>7.3} | {:>8.1} | {:>7.0} |",
        rendered.stats.edges,
        rendered.stats.visible_pieces,
        peak_kb / 1024.0,
        peak_kb * 1024.0 / triangles as f64,
    );
    std::hint::black_box(svg.len());
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--case") {
        run_case(&args[i + 1]);
        return;
    }
    let filter = args.iter().skip(1).find(|a| !a.starts_with('-')).cloned();
    println!("threads: {}", rayon::current_num_threads());
    println!("| case             | triangles |     edges |   visible | render s | project |    hide | assemble |   svg s | peak MiB | B/tri   |");
    println!("|------------------|-----------|-----------|-----------|----------|---------|---------|----------|---------|----------|---------|");
    let cases = [
        "heightfield-100",
        "heightfield-200",
        "heightfield-400",
        "heightfield-700",
        "icosphere-6",
        "icosphere-7",
        "icosphere-8",
    ];
    let exe = std::env::current_exe().unwrap();
    for case in cases
        .iter()
        .filter(|c| filter.as_ref().is_none_or(|f| c.contains(f.as_str())))
    {
        let status = Command::new(&exe).arg("--case").arg(case).status().unwrap();
        assert!(status.success(), "{case} failed");
    }
}
