//! End-to-end benchmark of the `trazo` command: `cargo bench --bench end_to_end`.
//!
//! Writes the 224 × 224 height field z = sin(x²+y²)/(x²+y²) on [−3, 3]² as a `.geo` file of
//! 100,352 triangles (into `target/bench/`), then times whole `trazo render` runs on it — with
//! `--hidden none` (the floor: read, project, write) and with hidden lines removed — and prints
//! the minimum and median of several runs and the peak resident memory (from `/usr/bin/time`
//! when present) per triangle.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

const CELLS: usize = 224;
const RUNS: usize = 9;

fn height_field(path: &Path) {
    let n = CELLS + 1;
    let mut text = String::new();
    let faces = 2 * CELLS * CELLS;
    writeln!(text, "{} {} {}", n * n, faces, 3 * faces).unwrap();
    for j in 0..n {
        for i in 0..n {
            let x = -3.0 + 6.0 * i as f64 / CELLS as f64;
            let y = -3.0 + 6.0 * j as f64 / CELLS as f64;
            let r2 = x * x + y * y;
            let z = if r2 == 0.0 { 1.0 } else { r2.sin() / r2 };
            writeln!(text, "{x:.6} {y:.6} {z:.6}").unwrap();
        }
    }
    // Clockwise seen from above (the seed's winding), 1-based.
    let id = |i: usize, j: usize| j * n + i + 1;
    for j in 0..CELLS {
        for i in 0..CELLS {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            writeln!(text, "3 {a} {c} {b}").unwrap();
            writeln!(text, "3 {a} {d} {c}").unwrap();
        }
    }
    std::fs::write(path, text).unwrap();
}

fn time_runs(args: &[&str]) -> (f64, f64) {
    let exe = env!("CARGO_BIN_EXE_trazo");
    let mut times: Vec<f64> = (0..RUNS)
        .map(|_| {
            let start = Instant::now();
            let out = Command::new(exe).args(args).output().unwrap();
            assert!(
                out.status.success(),
                "{}",
                String::from_utf8_lossy(&out.stderr)
            );
            start.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    (times[0], times[RUNS / 2])
}

fn peak_kib(args: &[&str]) -> Option<f64> {
    let time = Path::new("/usr/bin/time");
    if !time.exists() {
        return None;
    }
    let out = Command::new(time)
        .arg("-f")
        .arg("%M")
        .arg(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .output()
        .ok()?;
    String::from_utf8_lossy(&out.stderr)
        .lines()
        .last()?
        .trim()
        .parse()
        .ok()
}

fn main() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bench");
    std::fs::create_dir_all(&dir).unwrap();
    let geo = dir.join("heightfield-224.geo");
    if !geo.exists() {
        height_field(&geo);
    }
    let svg = dir.join("heightfield-224.svg");
    let (geo, svg) = (geo.to_str().unwrap(), svg.to_str().unwrap());
    let triangles = (2 * CELLS * CELLS) as f64;
    println!("trazo render heightfield-224.geo ({triangles} triangles), {RUNS} runs each");
    println!("| command                     |  min s | median s | peak MiB | B/triangle |");
    println!("|-----------------------------|--------|----------|----------|------------|");
    for (name, extra) in [
        ("render --hidden none", &["--hidden", "none"][..]),
        ("render (hidden removed)", &[][..]),
    ] {
        let mut args = vec!["render", geo, "-o", svg];
        args.extend_from_slice(extra);
        let (min, median) = time_runs(&args);
        let peak = peak_kib(&args);
        let (mib, per) = peak.map_or(("-".into(), "-".into()), |k| {
            (
                format!("{:.1}", k / 1024.0),
                format!("{:.0}", k * 1024.0 / triangles),
            )
        });
        println!("| {name:<27} | {min:>6.3} | {median:>8.3} | {mib:>8} | {per:>10} |");
    }
}
