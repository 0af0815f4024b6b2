//! LISTADO 7 (OCULTACIÓN DE CARAS EN OBJETOS TRIDIMENSIONALES): an object read from a `.geo`
//! file, turned by the user's angles and seen from above as the listing projects it (x right, y
//! up); first its wire frame, then its faces filled far to near and outlined, as `fillpoly` does
//! with the background colour. The listing asks for the angles X, Y, Z, but its matrix product
//! (`mmat(matr, matp)` with row vectors) turns about z first, then y, then x: this example applies
//! exactly that composite (see `tests/seed_listings.rs`).
//!
//! The listing orders faces by mean depth; this example paints them in trazo's BSP order (always
//! right) and also writes the listing's mean-depth order for comparison.
//!
//! ```text
//! cargo run --example listado7 [model.geo] [angx angy angz] [wire.svg filled.svg mean.svg]
//! # defaults: fixtures/house.geo, -60 0 30, target/listado7-{wire,filled,mean}.svg
//! ```

use std::path::{Path, PathBuf};
use std::time::Instant;
use trazo::backend::{write_svg, SvgOptions};
use trazo::drawing::{Color, Drawing};
use trazo::geom::Transform3;
use trazo::model::{read_geo, GeoLimits};
use trazo::output::write_file_atomic;
use trazo::painter::{render_filled_ordered, PaintOrder};
use trazo::render::{render, HiddenMode, RenderOptions};
use trazo::scene::{Model, Scene};
use trazo::view::ViewPreset;
use trazo::Error;

fn main() -> trazo::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let model = args
        .first()
        .map_or_else(|| PathBuf::from("fixtures/house.geo"), PathBuf::from);
    let angle = |k: usize, default: f64| -> trazo::Result<f64> {
        match args.get(k) {
            None => Ok(default),
            Some(s) => s
                .parse::<f64>()
                .ok()
                .filter(|a| a.is_finite())
                .ok_or_else(|| Error::invalid("angle", format!("'{s}': expected degrees"))),
        }
    };
    // "Ang X: ", "Ang Y: ", "Ang Z: " — the listing asks for them in this order.
    let angles = [angle(1, -60.0)?, angle(2, 0.0)?, angle(3, 30.0)?];
    let out = |k: usize, name: &str| {
        args.get(k).map_or_else(
            || PathBuf::from(format!("target/listado7-{name}.svg")),
            PathBuf::from,
        )
    };

    let mesh = read_geo(&model, &GeoLimits::default())?;
    let [ax, ay, az] = angles.map(f64::to_radians);
    let listing = Transform3::rotation_z(az)
        .then(Transform3::rotation_y(ay))
        .then(Transform3::rotation_x(ax));
    let mut object = Model::new("objeto", mesh).with_transform(listing);
    object.fill = Color::WHITE; // setfillstyle(SOLID_FILL, getbkcolor())
    let scene = Scene::new().with_model(object);
    let options = RenderOptions::default().with_preset(ViewPreset::Top);

    let wire = render(&scene, &options.clone().with_hidden(HiddenMode::None))?;
    save(&wire.drawing, &out(4, "wire"))?;
    for (order, k, name) in [
        (PaintOrder::Bsp, 5, "filled"),
        (PaintOrder::MeanDepth, 6, "mean"),
    ] {
        let start = Instant::now();
        let painted = render_filled_ordered(&scene, &options, None, order)?;
        let elapsed = start.elapsed();
        save(&painted.drawing, &out(k, name))?;
        println!(
            "{order:?}: {} faces, {} polygons, {} splits, {} fragments painted, {:.3} ms",
            painted.stats.faces,
            painted.stats.polygons,
            painted.stats.splits,
            painted.stats.fragments,
            elapsed.as_secs_f64() * 1e3
        );
    }
    Ok(())
}

fn save(drawing: &Drawing, path: &Path) -> trazo::Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    }
    let svg = SvgOptions::default().with_background(Color::WHITE);
    write_file_atomic(path, |w| write_svg(drawing, &svg, w))?;
    println!("wrote {}", path.display());
    Ok(())
}
