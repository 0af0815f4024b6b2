//! The seed's LISTADO 3: the parametric curve `x = t·sin t`, `y = t·cos t` for t in
//! [−2π, 2π], x and y in [−10, 10], drawn with 100 segments inside its frame with the axes
//! through the centre, at equal scale on both axes (a square frame on an A4 landscape page).
//!
//! ```text
//! cargo run --example listado3 [out.svg]      # default target/listado3.svg
//! ```
//!
//! Both coordinates go through the expression path (`expr::Context::compile`), as
//! `trazo plot --parametric` does. Refinement is off so that the drawing has the listing's 100
//! segments exactly.

use std::f64::consts::PI;
use trazo::backend::{write_svg, SvgOptions};
use trazo::drawing::PageSetup;
use trazo::expr::Context;
use trazo::output::write_file_atomic;
use trazo::plot::{Aspect, Plot2d, Sampler};

fn main() -> trazo::Result<()> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/listado3.svg".to_string());
    let mut ctx = Context::new();
    ctx.define_all("fx(t) = t*sin(t); fy(t) = t*cos(t)")?;
    // NP = 100 segments: 101 samples from TMIN to TMAX.
    let sampler = Sampler::default().with_samples(101).with_max_depth(0);
    let plot = Plot2d::new()
        .with_parametric_expressions(&ctx, "fx(t)", "fy(t)")?
        .with_t_range(-2.0 * PI, 2.0 * PI)
        .with_x_range(-10.0, 10.0)
        .with_y_range(-10.0, 10.0)
        .with_sampler(sampler)
        .with_aspect(Aspect::Equal)
        .with_page(PageSetup::default().with_landscape(true))
        .with_title("LISTADO 3: x = t sin t, y = t cos t")
        .with_key(false)
        .build()?;
    let svg = SvgOptions::default();
    write_file_atomic(out.as_ref(), |w| write_svg(&plot.drawing, &svg, w))?;
    println!("wrote {out}");
    Ok(())
}
