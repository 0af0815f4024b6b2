//! SVG writer benchmark: `cargo bench --bench svg_writer`.
//!
//! Writes the same 1M random segments with trazo's hand-written writer and with the `svg`
//! crate's document builder, and prints the time, the size and whether the crate kept our
//! precision (it prints every number as `f32` through `to_string()`).

use std::time::Instant;
use trazo::backend::{svg_string, SvgOptions};
use trazo::drawing::{Drawing, Pen, Polyline};
use trazo::geom::Point2;

fn main() {
    let mut state = 0x2545_F491_4F6C_DD1Du64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut drawing = Drawing::new(297.0, 210.0);
    let layer = drawing.layer_mut("lines", Pen::default());
    for _ in 0..1_000_000 {
        let a = Point2::new(next() * 297.0, next() * 210.0);
        let b = a + Point2::new(next() - 0.5, next() - 0.5) * 4.0;
        layer.polylines.push(Polyline::open(vec![a, b]));
    }
    let start = Instant::now();
    let ours = svg_string(&drawing, &SvgOptions::default());
    let t_ours = start.elapsed().as_secs_f64();

    let start = Instant::now();
    let mut group = svg::node::element::Group::new()
        .set("stroke", "#000000")
        .set("fill", "none");
    for line in &drawing.layers[0].polylines {
        let (a, b) = (line.points[0], line.points[1]);
        let data = svg::node::element::path::Data::new()
            .move_to((a.x, 210.0 - a.y))
            .line_to((b.x, 210.0 - b.y));
        group = group.add(svg::node::element::Path::new().set("d", data));
    }
    let doc = svg::Document::new()
        .set("viewBox", (0, 0, 297, 210))
        .add(group);
    let theirs = doc.to_string();
    let t_theirs = start.elapsed().as_secs_f64();
    println!("| writer | time, 1M segments | size |");
    println!("|---|---|---|");
    println!(
        "| trazo (fixed 3 decimals) | {t_ours:.3} s | {:.1} MB |",
        ours.len() as f64 / 1e6
    );
    println!(
        "| svg crate 0.18 (f32 to_string) | {t_theirs:.3} s | {:.1} MB |",
        theirs.len() as f64 / 1e6
    );
    let sample = theirs
        .split("d=\"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .unwrap_or("");
    println!("svg crate path sample: {sample}");
}
