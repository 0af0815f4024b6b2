//! splot end to end — parse, sample, hide, write SVG — for gnuplot's classic
//! `sin(x*x+y*y)/(x*x+y*y)` on [−3, 3]² with hidden lines, at 100 to 1000 isosamples.
//! Prints triangles, drawn edges, visible pieces and wall time per stage.
//!
//! ```text
//! cargo bench --bench splot [-- 100,400]
//! ```

use std::time::Instant;
use trazo::backend::{write_svg, SvgOptions};
use trazo::expr::Context;
use trazo::hidden;
use trazo::surface::{splot, GnuplotView, SplotOptions, SurfaceGrid, SurfacePlot};

fn main() -> trazo::Result<()> {
    let sizes: Vec<usize> = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .map(|a| a.split(',').filter_map(|s| s.parse().ok()).collect())
        .unwrap_or_else(|| vec![100, 200, 400, 1000]);
    println!("threads: {}", rayon::current_num_threads());
    println!(
        "{:>6} {:>10} {:>10} {:>10} {:>9} {:>9} {:>9} {:>9} {:>9}",
        "iso", "triangles", "edges", "visible", "parse", "sample", "splot", "svg", "total"
    );
    for n in sizes {
        let t0 = Instant::now();
        let ctx = Context::new();
        let f = ctx.compile("sin(x*x+y*y)/(x*x+y*y)", &["x", "y"])?;
        let t1 = Instant::now();
        let grid = SurfaceGrid::function(|x, y| f.eval(&[x, y]), (-3.0, 3.0), (-3.0, 3.0), n, n)?;
        let t2 = Instant::now();
        let options = SplotOptions::default()
            .with_view(GnuplotView {
                rot_x: 70.0,
                rot_z: 45.0,
                ..Default::default()
            })
            .with_hidden3d(true)
            .with_xrange(Some((-3.0, 3.0)))
            .with_yrange(Some((-3.0, 3.0)));
        let plot = splot(&[SurfacePlot::new(grid)], &options)?;
        let t3 = Instant::now();
        let mut svg = Vec::with_capacity(64 << 20);
        write_svg(&plot.drawing, &SvgOptions::default(), &mut svg)?;
        let t4 = Instant::now();
        let ms = |a: Instant, b: Instant| format!("{:.0} ms", (b - a).as_secs_f64() * 1e3);
        println!(
            "{:>6} {:>10} {:>10} {:>10} {:>9} {:>9} {:>9} {:>9} {:>9}   ({} MB SVG)",
            n,
            plot.stats.triangles,
            plot.stats.edges,
            plot.stats.visible_pieces,
            ms(t0, t1),
            ms(t1, t2),
            ms(t2, t3),
            ms(t3, t4),
            ms(t0, t4),
            svg.len() >> 20
        );
        if n >= 400 {
            // Where splot's time goes: the splitter alone on the same primitives.
            split_profile(n)?;
        }
    }
    Ok(())
}

/// Times `hidden::split_edges` alone (grid build + per-edge work) for an `n × n` demo, by
/// rebuilding the screen primitives through the scene path (Model + render's projection).
fn split_profile(n: usize) -> trazo::Result<()> {
    use trazo::render::{project_scene, RenderOptions};
    use trazo::scene::Scene;
    let f = |x: f64, y: f64| (x * x + y * y).sin() / (x * x + y * y);
    let grid = SurfaceGrid::function(f, (-3.0, 3.0), (-3.0, 3.0), n, n)?;
    let view = GnuplotView {
        rot_x: 70.0,
        rot_z: 45.0,
        ..Default::default()
    }
    .view(trazo::geom::Point3::ZERO, None)?;
    let scene = Scene::new().with_model(grid.to_model("demo"));
    let t0 = Instant::now();
    let screen = project_scene(&scene, &RenderOptions::default().with_view(view))?;
    let t1 = Instant::now();
    let tol = hidden::scene_tolerance(screen.edges(), &screen.triangles);
    let visible = hidden::split_edges(screen.edges(), &screen.triangles, &tol);
    let t2 = Instant::now();
    let pieces = visible.piece_count();
    println!(
        "       profile (render path, unnormalised z): project {:.0} ms, split_edges {:.0} ms, {} pieces",
        (t1 - t0).as_secs_f64() * 1e3,
        (t2 - t1).as_secs_f64() * 1e3,
        pieces
    );
    Ok(())
}
