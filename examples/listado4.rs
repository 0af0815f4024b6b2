//! LISTADO 4 (REPRESENTACIÓN DE OBJETOS TRIDIMENSIONALES): an object read from a `.geo` file,
//! turned "Z 30°, X 30°", projected along z onto the xy plane and fitted to the page.
//!
//! The listing's `PROYECTA` multiplies column vectors by the text's row-vector matrices, so each
//! rotation acts as its inverse: the object turns by −30° about z, then by −30° about x. This
//! example reproduces that exactly (checked in `tests/seed_listings.rs`). The listing draws every
//! edge; a second file shows the same view with hidden lines removed.
//!
//! ```text
//! cargo run --example listado4 [model.geo] [out.svg]   # defaults: fixtures/house.geo, target/listado4.svg
//! ```

use std::path::PathBuf;
use trazo::backend::{write_svg, SvgOptions};
use trazo::geom::Transform3;
use trazo::model::{read_geo, GeoLimits};
use trazo::output::write_file_atomic;
use trazo::render::{render, HiddenMode, RenderOptions};
use trazo::scene::{Model, Scene};
use trazo::view::ViewPreset;

fn main() -> trazo::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let model = args
        .first()
        .map_or_else(|| PathBuf::from("fixtures/house.geo"), PathBuf::from);
    let out = args
        .get(1)
        .map_or_else(|| PathBuf::from("target/listado4.svg"), PathBuf::from);
    let mesh = read_geo(&model, &GeoLimits::default())?;
    let turn = Transform3::rotation_z((-30f64).to_radians())
        .then(Transform3::rotation_x((-30f64).to_radians()));
    let scene = Scene::new().with_model(Model::new("objeto", mesh).with_transform(turn));
    // DIRP 0, 0, 1: parallel projection along z — trazo's top view (x right, y up).
    let options = RenderOptions::default().with_preset(ViewPreset::Top);
    let hidden_path = out.with_file_name(format!(
        "{}-hidden.svg",
        out.file_stem()
            .map_or("listado4".into(), |s| s.to_string_lossy())
    ));
    for (mode, path) in [
        (HiddenMode::None, out.clone()),
        (HiddenMode::Remove, hidden_path),
    ] {
        let drawing = render(&scene, &options.clone().with_hidden(mode))?.drawing;
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| trazo::Error::io(dir, e))?;
        }
        write_file_atomic(&path, |w| write_svg(&drawing, &SvgOptions::default(), w))?;
        println!("{}", path.display());
    }
    Ok(())
}
