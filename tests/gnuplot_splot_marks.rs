//! `splot … with points|linespoints` under hidden3d against gnuplot 5.4 itself: which marks
//! the surfaces hide. gnuplot draws a point whole or not at all, by its vertex, and only
//! surfaces drawn with lines hide; the marks gnuplot's SVG places (its `<use>` of a point
//! symbol) and those on trazo's page (the centre of each `+`, the default first point type)
//! must be the same, in page pixels (3D pages are placed as gnuplot's).

mod common;

use common::svg_paths::{self, paths};

/// The centres of gnuplot's point symbols, the key's left out (right of the plot).
fn gnuplot_marks(svg: &str) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for part in svg.split("<use xlink:href='#gpPt").skip(1) {
        let Some(xy) = part
            .split_once("translate(")
            .and_then(|(_, r)| r.split_once(')'))
        else {
            continue;
        };
        let (x, y) = xy.0.split_once(',').unwrap();
        let p: (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
        if !out.iter().any(|q| near(p, *q, 0.5)) {
            out.push(p);
        }
    }
    out
}

/// The centres of trazo's `+` marks on its surface layers: a horizontal and a vertical stroke
/// crossing at their middles.
fn trazo_marks(svg: &str) -> Vec<(f64, f64)> {
    let px = 96.0 / 25.4;
    let strokes: Vec<((f64, f64), bool)> = paths(svg, "label=\"surface")
        .into_iter()
        .filter(|l| l.len() == 2)
        .filter_map(|l| {
            let (a, b) = (l[0], l[1]);
            let mid = ((a.0 + b.0) * 0.5 * px, (a.1 + b.1) * 0.5 * px);
            let long = ((a.0 - b.0).hypot(a.1 - b.1)) * px;
            let across = (a.1 - b.1).abs() < 1e-3;
            let up = (a.0 - b.0).abs() < 1e-3;
            (long < 12.0 && (across || up)).then_some((mid, across))
        })
        .collect();
    let mut out: Vec<(f64, f64)> = Vec::new();
    for (p, _) in strokes.iter().filter(|(_, across)| *across) {
        let crossed = strokes
            .iter()
            .any(|(q, across)| !across && near(*p, *q, 0.1));
        if crossed && !out.iter().any(|q| near(*p, *q, 0.5)) {
            out.push(*p);
        }
    }
    out
}

fn near(p: (f64, f64), q: (f64, f64), tol: f64) -> bool {
    (p.0 - q.0).hypot(p.1 - q.1) <= tol
}

/// Marks hidden by another surface, by the surface they sit on (linespoints) and not hidden
/// by a surface of points: on trazo's page exactly where gnuplot's page has them (within
/// 2 px), every one of either but for 2 %.
#[test]
fn hidden3d_hides_marks_as_gnuplots() {
    for (name, plot, at_least) in [
        ("marks-under-bowl", "splot x*y w p, x**2+y**2-60 w l", 50),
        ("marks-alone", "splot x*y w p", 100),
        ("marks-own-saddle", "splot x*y w lp", 80),
        ("marks-own-bowl", "splot x**2+y**2 w lp", 80),
        (
            "marks-waves",
            "set view 70,20; splot sin(x)*cos(y)*10 w l, sin(x)*cos(y)*10+3 w p",
            50,
        ),
    ] {
        let script = format!("set hidden3d\n{plot}");
        let Some((g, t, dir)) = svg_paths::both(env!("CARGO_BIN_EXE_trazo"), name, &script) else {
            return;
        };
        let (theirs, ours) = (gnuplot_marks(&g), trazo_marks(&t));
        let on = |a: &[(f64, f64)], b: &[(f64, f64)]| {
            a.iter()
                .filter(|p| b.iter().any(|q| near(**p, *q, 2.0)))
                .count()
        };
        let (a, b) = (on(&theirs, &ours), on(&ours, &theirs));
        eprintln!(
            "{name}: gnuplot {} marks, trazo {}; {a} of gnuplot's on trazo's, {b} of trazo's on gnuplot's",
            theirs.len(),
            ours.len()
        );
        // Enough of gnuplot's marks left to tell (a grid of 10 × 10 nodes and a key mark).
        assert!(theirs.len() >= at_least, "{name}: gnuplot's marks");
        let most = |n: usize| n * 98 / 100;
        assert!(
            a >= most(theirs.len()) && b >= most(ours.len()),
            "{name} ({}): {a} of {} / {b} of {}",
            dir.display(),
            theirs.len(),
            ours.len()
        );
    }
}
