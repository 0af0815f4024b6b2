//! LISTADO 6: the parametric sphere x = 5 cos v cos u, y = 5 cos v sin u, z = 5 sin v,
//! u ∈ [−π, π], v ∈ [−π/2, π/2], 20 × 20 cells, drawn with the listing's projection
//! ([`listing_view`]) and every grid line, as the listing does; a second file removes the
//! hidden lines.
//!
//! ```text
//! cargo run --example listado6 [out.svg]   # default target/listado6.svg (+ -hidden.svg)
//! ```

use std::f64::consts::{FRAC_PI_2, PI};
use trazo::backend::{write_svg, SvgOptions};
use trazo::geom::Point3;
use trazo::output::write_file_atomic;
use trazo::render::{render, HiddenMode, RenderOptions};
use trazo::scene::Scene;
use trazo::surface::{listing_view, SurfaceGrid};

fn main() -> trazo::Result<()> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/listado6.svg".to_string());
    let sphere = |u: f64, v: f64| {
        Point3::new(
            5.0 * v.cos() * u.cos(),
            5.0 * v.cos() * u.sin(),
            5.0 * v.sin(),
        )
    };
    let grid = SurfaceGrid::parametric(sphere, (-PI, PI), (-FRAC_PI_2, FRAC_PI_2), 21, 21)?;
    let scene = Scene::new().with_model(grid.to_model("listado6"));
    for (hidden, path) in [
        (HiddenMode::None, out.clone()),
        (HiddenMode::Remove, out.replace(".svg", "-hidden.svg")),
    ] {
        let options = RenderOptions::default()
            .with_view(listing_view())
            .with_hidden(hidden);
        let drawing = render(&scene, &options)?.drawing;
        write_file_atomic(path.as_ref(), |w| {
            write_svg(&drawing, &SvgOptions::default(), w)
        })?;
        println!("wrote {path}");
    }
    Ok(())
}
