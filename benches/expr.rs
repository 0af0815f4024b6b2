//! Evaluations per second of `sin(x*x+y*y)/(x*x+y*y)` on a 1000 × 1000 grid: the compiled stack
//! program against the tree-walking interpreter. A plain `main` (`harness = false`).

use std::hint::black_box;
use std::time::Instant;
use trazo::expr::{Context, Rng};

const N: usize = 1000;
const TEXT: &str = "sin(x*x+y*y)/(x*x+y*y)";

fn grid(i: usize) -> (f64, f64) {
    let x = -5.0 + 10.0 * (i % N) as f64 / (N - 1) as f64;
    let y = -5.0 + 10.0 * (i / N) as f64 / (N - 1) as f64;
    (x, y)
}

fn report(name: &str, seconds: f64, sum: f64) {
    let points = (N * N) as f64;
    println!(
        "{name:<28} {:>8.1} ns/point  {:>12.0} evaluations/s  (checksum {sum:.6})",
        seconds * 1e9 / points,
        points / seconds
    );
}

fn main() -> trazo::Result<()> {
    let mut ctx = Context::new();
    let compiled = ctx.compile(TEXT, &["x", "y"])?;
    let start = Instant::now();
    let mut sum = 0.0;
    for i in 0..N * N {
        let (x, y) = grid(i);
        let v = compiled.eval(black_box(&[x, y]));
        if v.is_finite() {
            sum += v;
        }
    }
    report(
        "compiled (stack program)",
        start.elapsed().as_secs_f64(),
        sum,
    );

    ctx.define("f(x, y) = sin(x*x+y*y)/(x*x+y*y)")?;
    let inlined = ctx.compile("f(x, y)", &["x", "y"])?;
    let start = Instant::now();
    let mut sum = 0.0;
    for i in 0..N * N {
        let (x, y) = grid(i);
        let v = inlined.eval(black_box(&[x, y]));
        if v.is_finite() {
            sum += v;
        }
    }
    report(
        "compiled via user function",
        start.elapsed().as_secs_f64(),
        sum,
    );

    let tree = ctx.parse(TEXT)?;
    let mut rng = Rng::default();
    let start = Instant::now();
    let mut sum = 0.0;
    for i in 0..N * N {
        let (x, y) = grid(i);
        let v = ctx.interpret(&tree, &["x", "y"], black_box(&[x, y]), &mut rng)?;
        if v.is_finite() {
            sum += v;
        }
    }
    report("tree walker (baseline)", start.elapsed().as_secs_f64(), sum);

    let start = Instant::now();
    let mut sum = 0.0;
    for i in 0..N * N {
        let (x, y) = black_box(grid(i));
        let r = x * x + y * y;
        let v = r.sin() / r;
        if v.is_finite() {
            sum += v;
        }
    }
    report(
        "native Rust (reference)",
        start.elapsed().as_secs_f64(),
        sum,
    );
    Ok(())
}
