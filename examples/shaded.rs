//! A shaded heightfield lit by two lights (FOTOREALISMO): `z = sin(r)/r`-like ripples on an
//! `n × n` grid of quads (non-planar quads are triangulated by the painter), flat-shaded by the
//! seed's model and painted in BSP order. Prints the painter's cost.
//!
//! ```text
//! cargo run --release --example shaded [n] [out.svg] [out.png]
//! # defaults: 40, target/shaded.svg, target/shaded.png
//! ```

use std::path::PathBuf;
use std::time::Instant;
use trazo::backend::{write_png, PngOptions};
use trazo::backend::{write_svg, SvgOptions};
use trazo::drawing::{Color, Pen};
use trazo::geom::Point3;
use trazo::model::{Mesh, Winding};
use trazo::output::write_file_atomic;
use trazo::painter::shade::{Light, Lighting, Material};
use trazo::painter::{render_filled_ordered, PaintOrder};
use trazo::render::RenderOptions;
use trazo::scene::{Model, Scene};
use trazo::view::ViewPreset;
use trazo::Error;

fn main() -> trazo::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = match args.first() {
        None => 40,
        Some(s) => s
            .parse()
            .ok()
            .filter(|&n| (1..=1000).contains(&n))
            .ok_or_else(|| Error::invalid("grid size", format!("'{s}': expected 1 to 1000")))?,
    };
    let out = |k: usize, default: &str| {
        args.get(k)
            .map_or_else(|| PathBuf::from(default), PathBuf::from)
    };
    let (svg_path, png_path) = (out(1, "target/shaded.svg"), out(2, "target/shaded.png"));

    let mesh = heightfield(n)?;
    let mut model = Model::new("surface", mesh).open().with_layer(
        "surface",
        Pen {
            width: 0.1,
            ..Pen::default()
        },
    );
    model.fill = Color::rgb(230, 170, 90);
    let scene = Scene::new().with_model(model);
    // A warm key light high on the left, a weaker one low on the right; a tight highlight.
    let lighting = Lighting::default()
        .with_ambient(0.15)
        .with_light(Light::new(Point3::new(-8.0, -10.0, 12.0), 14.0).with_specular(6.0))
        .with_light(Light::new(Point3::new(12.0, -4.0, 3.0), 6.0).with_specular(2.0))
        .with_material(Material {
            reflectivity: None,
            exponent: 30.0,
        });
    let options = RenderOptions::default().with_preset(ViewPreset::Perspective);

    for order in [PaintOrder::MeanDepth, PaintOrder::Bsp] {
        let start = Instant::now();
        let painted = render_filled_ordered(&scene, &options, Some(&lighting), order)?;
        let s = painted.stats;
        println!(
            "{order:?}: {n}×{n} grid, {} faces, {} planar polygons, {} splits, {} fragments, {:.1} ms",
            s.faces,
            s.polygons,
            s.splits,
            s.fragments,
            start.elapsed().as_secs_f64() * 1e3
        );
        if order == PaintOrder::Bsp {
            for dir in [&svg_path, &png_path].iter().filter_map(|p| p.parent()) {
                if !dir.as_os_str().is_empty() {
                    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
                }
            }
            let svg = SvgOptions::default().with_background(Color::WHITE);
            write_file_atomic(&svg_path, |w| write_svg(&painted.drawing, &svg, w))?;
            let png = PngOptions::default().with_dpi(96.0);
            write_file_atomic(&png_path, |w| write_png(&painted.drawing, &png, w))?;
            println!("wrote {} and {}", svg_path.display(), png_path.display());
        }
    }
    Ok(())
}

/// Ripples over [-6, 6]²: n × n quads.
fn heightfield(n: usize) -> trazo::Result<Mesh> {
    let f = |x: f64, y: f64| {
        let r = (x * x + y * y).sqrt();
        2.0 * (r.cos()) / (1.0 + 0.3 * r * r) + 0.1 * x
    };
    let mut vertices = Vec::with_capacity((n + 1) * (n + 1));
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (
                -6.0 + 12.0 * i as f64 / n as f64,
                -6.0 + 12.0 * j as f64 / n as f64,
            );
            vertices.push(Point3::new(x, y, f(x, y)));
        }
    }
    let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
    let faces: Vec<Vec<u32>> = (0..n)
        .flat_map(|j| {
            (0..n).map(move |i| vec![id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)])
        })
        .collect();
    Mesh::new(vertices, faces, Winding::CounterClockwise)
}
