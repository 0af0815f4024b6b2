//! LISTADO 5: the surface z = sin((x² + y²)/5) on [−5, 5]², 50 × 50 cells (51 iso lines each
//! way), drawn with the listing's projection `PROYECTA` — Q1 = (y − x)·cos 30°,
//! Q2 = −(x + y)·sin 30° + z — which is [`listing_view`]. The listing draws every grid line (no
//! hidden-line removal); a second file shows the same surface with hidden lines removed.
//!
//! ```text
//! cargo run --example listado5 [out.svg]   # default target/listado5.svg (+ -hidden.svg)
//! ```

use trazo::backend::{write_svg, SvgOptions};
use trazo::output::write_file_atomic;
use trazo::render::{render, HiddenMode, RenderOptions};
use trazo::scene::Scene;
use trazo::surface::{listing_view, SurfaceGrid};

fn main() -> trazo::Result<()> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/listado5.svg".to_string());
    let f = |x: f64, y: f64| ((x * x + y * y) / 5.0).sin();
    let grid = SurfaceGrid::function(f, (-5.0, 5.0), (-5.0, 5.0), 51, 51)?;
    let scene = Scene::new().with_model(grid.to_model("listado5"));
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
