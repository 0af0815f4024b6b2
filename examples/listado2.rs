//! The seed's LISTADO 2: `y = sin x` for x in [−2π, 2π], y in [−2, 2], drawn with 100 segments
//! inside its frame with the axes through the centre, at equal scale on both axes (the
//! listing's 4:3 window logic, generalised to an A4 landscape page).
//!
//! ```text
//! cargo run --example listado2 [out.svg]      # default target/listado2.svg
//! ```
//!
//! The function goes through the expression path (`expr::Context::compile`), as `trazo plot`
//! does. Refinement is off so that the drawing has the listing's 100 segments exactly; drop
//! `with_max_depth(0)` to let the sampler refine where the curve bends.

use std::f64::consts::PI;
use trazo::backend::{write_svg, SvgOptions};
use trazo::drawing::PageSetup;
use trazo::expr::Context;
use trazo::output::write_file_atomic;
use trazo::plot::{Aspect, Plot2d, Sampler};

fn main() -> trazo::Result<()> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/listado2.svg".to_string());
    let mut ctx = Context::new();
    ctx.define("f(x) = sin(x)")?;
    // NP = 100 segments: 101 samples from XMIN to XMAX.
    let sampler = Sampler::default().with_samples(101).with_max_depth(0);
    let plot = Plot2d::new()
        .with_expression(&ctx, "f(x)")?
        .with_x_range(-2.0 * PI, 2.0 * PI)
        .with_y_range(-2.0, 2.0)
        .with_sampler(sampler)
        .with_aspect(Aspect::Equal)
        .with_page(PageSetup::default().with_landscape(true))
        .with_title("LISTADO 2: y = sin x")
        .with_key(false)
        .build()?;
    let svg = SvgOptions::default();
    write_file_atomic(out.as_ref(), |w| write_svg(&plot.drawing, &svg, w))?;
    println!("wrote {out}");
    Ok(())
}
