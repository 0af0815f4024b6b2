//! Plotter-stage figures: paths, pen-down and pen-up length before and after, and wall time,
//! for random short segments (10k, 100k, 1M) and a 400 × 400 grid of unit squares.
//!
//! Run with `cargo bench --bench optimize`. A plain `main` (no harness): it prints one line per
//! case and asserts nothing about time.

use std::time::Instant;
use trazo::drawing::{Drawing, Pen, Polyline};
use trazo::geom::Point2;
use trazo::optimize::{optimize, OptimizeOptions};

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn random_segments(n: usize) -> Drawing {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let mut d = Drawing::new(420.0, 297.0);
    let layer = d.layer_mut("random", Pen::default());
    for _ in 0..n {
        let a = Point2::new(10.0 + 400.0 * rng.next(), 10.0 + 277.0 * rng.next());
        let t = std::f64::consts::TAU * rng.next();
        let len = 0.5 + 1.5 * rng.next();
        layer.polylines.push(Polyline::open(vec![
            a,
            a + Point2::new(t.cos(), t.sin()) * len,
        ]));
    }
    d
}

fn grid(n: usize) -> Drawing {
    let mut d = Drawing::new(420.0, 420.0);
    let layer = d.layer_mut("grid", Pen::default());
    let s = 400.0 / n as f64;
    for i in 0..n {
        for j in 0..n {
            let (x, y) = (10.0 + i as f64 * s, 10.0 + j as f64 * s);
            layer.polylines.push(Polyline::closed(vec![
                Point2::new(x, y),
                Point2::new(x + s, y),
                Point2::new(x + s, y + s),
                Point2::new(x, y + s),
            ]));
        }
    }
    d
}

fn run(name: &str, d: &Drawing, options: &OptimizeOptions) {
    let start = Instant::now();
    let result = optimize(d, options);
    let secs = start.elapsed().as_secs_f64();
    match result {
        Ok((_, r)) => println!(
            "{name:<28} segments {:>8} → {:>8}  paths {:>8} → {:>8}  pen-down {:>10.0} → {:>10.0} mm  pen-up {:>11.0} → {:>9.0} mm  {:>7.3} s",
            r.before.segments, r.after.segments, r.before.paths, r.after.paths,
            r.before.pen_down, r.after.pen_down, r.before.pen_up, r.after.pen_up, secs
        ),
        Err(e) => println!("{name}: error {e}"),
    }
}

fn main() {
    println!("threads: {}", rayon::current_num_threads());
    let default = OptimizeOptions::default();
    for n in [10_000, 100_000, 1_000_000] {
        let d = random_segments(n);
        run(&format!("random {n}"), &d, &default);
    }
    let big = random_segments(1_000_000);
    let none = default
        .clone()
        .with_merge(false)
        .with_join(false)
        .with_simplify(false)
        .with_sort(false);
    run("1M: copy only", &big, &none);
    run("1M: merge", &big, &none.clone().with_merge(true));
    run(
        "1M: merge+join",
        &big,
        &none.clone().with_merge(true).with_join(true),
    );
    run("1M: sort only", &big, &none.clone().with_sort(true));
    run(
        "random 100000 + 2-opt",
        &random_segments(100_000),
        &default.clone().with_two_opt(true),
    );
    run("grid 400x400 squares", &grid(400), &default);
    // PDF writing time and size by zlib level (printpdf's own `optimize` uses level 9).
    for level in [None, Some(1), Some(6), Some(9)] {
        let options = trazo::backend::PdfOptions::default().with_compression(level);
        let start = Instant::now();
        let mut out = Vec::new();
        let ok = trazo::backend::write_pdf(&big, &options, &mut out).is_ok();
        println!(
            "pdf 1M segments, zlib {level:?}: {:.3} s, {} bytes, ok {ok}",
            start.elapsed().as_secs_f64(),
            out.len()
        );
    }
}
