//! gnuplot's axes against gnuplot 5.4 itself: `set grid`, `set logscale`, `set mxtics` and
//! tic looks. Each script is drawn by gnuplot (svg terminal) and by `trazo gnuplot`; the grid
//! lines and curves are read back from both SVG files as paths, placed in their plot frames
//! (the extent of the grid lines, which run from border to border), and compared as fractions
//! of the frame: every grid line of one must have a line of the other at the same place, and
//! every point of trazo's curve must lie on gnuplot's. The pictures are also rendered with
//! rsvg-convert, validated and left in the scratch directory to look at.

mod common;

use common::svg_paths::{
    self, assert_text_where_gnuplots, distance, gnuplot_texts, label_ink_px, paths, samples,
    share_near, tspan_text, Line,
};
use std::path::Path;
use std::process::Command;

/// The plot frame of a page: the box the grid lines span (left, top, right, bottom).
fn grid_frame(grid: &[Line]) -> (f64, f64, f64, f64) {
    let xs = grid.iter().flatten().map(|p| p.0);
    let ys = grid.iter().flatten().map(|p| p.1);
    let (l, r) = xs.fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x), b.max(x)));
    let (t, b) = ys.fold((f64::MAX, f64::MIN), |(a, b), y| (a.min(y), b.max(y)));
    (l, t, r, b)
}

/// The grid of a page as frame fractions: vertical lines' x and horizontal lines' y (up from
/// the bottom), those well inside the frame, sorted.
fn grid_fractions(grid: &[Line]) -> (Vec<f64>, Vec<f64>) {
    let (l, t, r, b) = grid_frame(grid);
    let (mut xs, mut ys) = (Vec::new(), Vec::new());
    for line in grid {
        let (p, q) = (line[0], line[line.len() - 1]);
        if (p.0 - q.0).abs() < 1e-6 {
            xs.push((p.0 - l) / (r - l));
        } else if (p.1 - q.1).abs() < 1e-6 {
            ys.push((b - p.1) / (b - t));
        }
    }
    let inner = |v: &mut Vec<f64>| {
        v.retain(|f| *f > 0.005 && *f < 0.995);
        v.sort_by(f64::total_cmp);
        v.dedup_by(|a, b| (*a - *b).abs() < 1e-4);
    };
    inner(&mut xs);
    inner(&mut ys);
    (xs, ys)
}

/// Whether two sorted sets of fractions hold the same values to `tol`.
fn same_places(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

/// Both pages of `script` (gnuplot's and trazo's SVG text) and their scratch directory.
fn both(name: &str, script: &str) -> Option<(String, String, std::path::PathBuf)> {
    svg_paths::both(env!("CARGO_BIN_EXE_trazo"), name, script)
}

/// The grid lines of gnuplot's page and of trazo's.
fn grids(g: &str, t: &str) -> (Vec<Line>, Vec<Line>) {
    (paths(g, "class=\"gridline\""), paths(t, "label=\"grid\""))
}

/// `script`'s grid on both pages at the same frame fractions (`0.002` of the frame: about a
/// pixel); returns the counts of inner x and y lines.
fn grid_agrees(name: &str, script: &str) -> Option<(usize, usize)> {
    let (g, t, dir) = both(name, script)?;
    let (gg, tg) = grids(&g, &t);
    assert!(
        !gg.is_empty() && !tg.is_empty(),
        "{name}: a grid on both pages"
    );
    let (gx, gy) = grid_fractions(&gg);
    let (tx, ty) = grid_fractions(&tg);
    assert!(
        same_places(&gx, &tx, 0.002) && same_places(&gy, &ty, 0.002),
        "{name} ({}):\n gnuplot x {gx:.4?}\n trazo   x {tx:.4?}\n gnuplot y {gy:.4?}\n trazo   y {ty:.4?}",
        dir.display()
    );
    Some((gx.len(), gy.len()))
}

/// Every point of trazo's first curve (in its frame) within `tol` of the frame of gnuplot's
/// first curve; the key samples (two-point lines) left out on both sides.
fn curve_agrees(name: &str, script: &str, tol: f64) {
    let Some((g, t, dir)) = both(name, script) else {
        return;
    };
    let (gg, tg) = grids(&g, &t);
    let to_frame = |lines: Vec<Line>, grid: &[Line]| -> Vec<Line> {
        let (l, top, r, b) = grid_frame(grid);
        lines
            .into_iter()
            .filter(|line| line.len() > 2)
            .map(|line| {
                line.iter()
                    .map(|p| ((p.0 - l) / (r - l), (b - p.1) / (b - top)))
                    .collect()
            })
            .collect()
    };
    let theirs = to_frame(paths(&g, "stroke='rgb(148,   0, 211)'"), &gg);
    let ours = to_frame(paths(&t, "label=\"curve 1"), &tg);
    assert!(!theirs.is_empty() && !ours.is_empty(), "{name}: curves");
    let worst = ours
        .iter()
        .flatten()
        .map(|p| {
            theirs
                .iter()
                .map(|line| distance(*p, line))
                .fold(f64::MAX, f64::min)
        })
        .fold(0.0, f64::max);
    eprintln!("{name}: trazo's curve at most {worst:.4} of the frame off gnuplot's");
    assert!(worst < tol, "{name} ({}): {worst:.4}", dir.display());
}

#[test]
fn the_grid_stands_at_gnuplots_major_tics() {
    let counts = grid_agrees(
        "axes-grid",
        "set grid\nset xtics 2\nset ytics 0.5\nplot sin(x)",
    );
    if let Some((x, y)) = counts {
        assert_eq!((x, y), (9, 3), "inner lines of -10…10 by 2 and -1…1 by 0.5");
    }
    // gnuplot's own automatic tics (20-tic steps, autoscaled to them): the same grid.
    let counts = grid_agrees("axes-grid-auto", "set grid\nplot sin(x)");
    if let Some((x, y)) = counts {
        assert_eq!((x, y), (3, 9), "-5, 0, 5 and -0.8 … 0.8 by 0.2");
    }
    grid_agrees(
        "axes-grid-auto-data",
        "set grid\nplot [0:7] exp(x/3)*sin(x)",
    );
    // Only the y grid, in front.
    grid_agrees(
        "axes-grid-y",
        "set grid ytics front\nset ytics 0.25\nplot [0:5] exp(-x)",
    );
    // `set grid` then `set grid noxtics`: the y lines alone.
    let counts = grid_agrees(
        "axes-grid-noxtics",
        "set grid\nset grid noxtics\nset ytics 0.5\nplot sin(x)",
    );
    if let Some((x, _)) = counts {
        assert_eq!(x, 0);
    }
}

#[test]
fn minor_tics_and_their_grid_as_gnuplots() {
    let counts = grid_agrees(
        "axes-mxtics",
        "set grid xtics mxtics ytics\nset xtics 5\nset mxtics 4\nset ytics 0.5\nplot sin(x)",
    );
    if let Some((x, _)) = counts {
        assert_eq!(
            x,
            3 + 4 * 3,
            "majors -5, 0, 5 and three minors in each of 4 intervals"
        );
    }
    // `set mxtics` alone: step 5 splits in 5.
    grid_agrees(
        "axes-mxtics-auto",
        "set grid mxtics xtics\nset xtics 5\nset mxtics\nset ytics 0.5\nplot sin(x)",
    );
}

#[test]
fn logscale_tics_grid_and_curves_as_gnuplots() {
    // Log y: major grid at the powers of ten, minor grid at 2…9 of each.
    let counts = grid_agrees(
        "axes-log-y",
        "set logscale y\nset grid ytics mytics\nset xtics 20\nplot [1:100] x**2",
    );
    if let Some((_, y)) = counts {
        assert_eq!(
            y,
            3 + 4 * 8,
            "10 … 1000 and 2…9 of the four decades 1 … 10000"
        );
    }
    curve_agrees(
        "axes-log-y-curve",
        "set logscale y\nset grid\nset xtics 20\nplot [1:100] x**2",
        0.004,
    );
    // Log x: sampled evenly in log x (100 samples from 1 to 1000 follow the curve closely).
    grid_agrees(
        "axes-log-x",
        "set logscale x\nset grid xtics mxtics ytics\nset ytics 0.5\nplot [1:1000] sin(log(x))",
    );
    curve_agrees(
        "axes-log-x-curve",
        "set logscale x\nset grid\nset ytics 0.5\nplot [1:1000] sin(log(x))",
        0.004,
    );
    // Base 2 on both axes: every power of 2, no minor tics.
    grid_agrees(
        "axes-log-2",
        "set logscale xy 2\nset grid\nplot [1:64] x**1.5",
    );
    curve_agrees(
        "axes-log-2-curve",
        "set logscale xy 2\nset grid\nplot [1:64] x**1.5",
        0.004,
    );
}

/// gnuplot's errors for a log axis: a range with an end that is not positive, a base at most
/// 1; and a function with no positive value draws nothing rather than a wrong picture.
#[test]
fn log_axes_reject_what_gnuplot_rejects() {
    let run = |script: &str| {
        let dir = common::scratch("axes-log-errors");
        let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
            .current_dir(&dir)
            .args(["gnuplot", "-e", script, "-o", "t.svg"])
            .output()
            .unwrap();
        let written = Path::new(&dir).join("t.svg").exists();
        (
            out.status.success(),
            String::from_utf8_lossy(&out.stderr).to_string(),
            written,
        )
    };
    let (ok, err, written) = run("set logscale x; plot [-5:10] x");
    assert!(!ok && !written, "{err}");
    assert!(
        err.contains("logscaled axis must have positive range"),
        "{err}"
    );
    assert_eq!(
        err.lines().count(),
        3,
        "one message, the line and a caret: {err}"
    );
    let (ok, err, _) = run("set logscale x 1");
    assert!(!ok && err.contains("log base must be > 1.0"), "{err}");
    let (ok, err, written) = run("set logscale y; plot [-5:-1] x");
    assert!(!ok && !written && err.contains("undefined"), "{err}");
    // Nonpositive values are left out, the rest is drawn.
    let (ok, err, written) = run("set logscale y; plot [-5:5] x");
    assert!(ok && written, "{err}");
    let (ok, err, _) = run("set logscale q");
    assert!(!ok, "{err}");
    let (ok, _, _) = run("set logscale xy; unset logscale; plot [-5:5] x");
    assert!(ok);
}

/// Tic looks on a 2D page: `out` marks below the bottom border, `scale` lengths, minor marks
/// half as long, and the grid with it: trazo's marks read back from its SVG.
#[test]
fn tic_looks_change_the_marks() {
    let dir = common::scratch("axes-looks");
    let script = "set xtics out scale 2,1 nomirror\nset mxtics 2\nset ytics 0.5\nplot sin(x)";
    let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .current_dir(&dir)
        .args(["gnuplot", "-e", script, "-o", "t.svg"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let svg = std::fs::read_to_string(dir.join("t.svg")).unwrap();
    let frame = paths(&svg, "label=\"frame\"");
    let border = frame.iter().find(|l| l.len() == 5).expect("the border");
    let bottom = border.iter().map(|p| p.1).fold(f64::MIN, f64::max);
    let top = border.iter().map(|p| p.1).fold(f64::MAX, f64::min);
    let vertical: Vec<&Line> = frame
        .iter()
        .filter(|l| l.len() == 2 && (l[0].0 - l[1].0).abs() < 1e-9)
        .collect();
    // All x marks hang below the bottom border (out), none at the top (nomirror).
    assert!(vertical
        .iter()
        .all(|l| l.iter().all(|p| p.1 >= bottom - 1e-6)));
    assert!(vertical.iter().all(|l| l.iter().all(|p| p.1 > top + 1.0)));
    let lengths: Vec<f64> = vertical.iter().map(|l| (l[0].1 - l[1].1).abs()).collect();
    let majors = lengths.iter().filter(|v| (**v - 4.0).abs() < 1e-6).count();
    let minors = lengths.iter().filter(|v| (**v - 2.0).abs() < 1e-6).count();
    assert_eq!((majors, minors), (5, 4), "{lengths:?}");
    common::check_svg(&dir.join("t.svg"));
}

/// Turned, moved and outward tic labels stay on the page with the axis label below them.
#[test]
fn turned_tic_labels_and_the_axis_label_stay_on_the_page() {
    let dir = common::scratch("axes-rotate");
    let script = "set xtics rotate by 45 offset 0,-1 out\nset xlabel \"x axis\"\nplot sin(x)";
    let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .current_dir(&dir)
        .args(["gnuplot", "-e", script, "-o", "t.svg"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let svg = std::fs::read_to_string(dir.join("t.svg")).unwrap();
    let text = paths(&svg, "label=\"text\"");
    assert!(!text.is_empty(), "no tic labels or axis label drawn");
    let lowest = text.iter().flatten().map(|p| p.1).fold(0.0, f64::max);
    // The page is 127 mm tall with a 2 mm margin.
    assert!(lowest <= 125.0 + 1e-6, "text down to {lowest} mm");
    let frame = paths(&svg, "label=\"frame\"");
    let border = frame.iter().find(|l| l.len() == 5).expect("the border");
    let bottom = border.iter().map(|p| p.1).fold(f64::MIN, f64::max);
    assert!(
        bottom < 110.0,
        "room made for the turned labels: frame to {bottom}"
    );
    common::check_svg(&dir.join("t.svg"));
}

/// gnuplot's 3D grid: the base lines at the x and y tics and the back-wall lines at the z
/// tics, on trazo's page where gnuplot's page has them (3D pages are placed as gnuplot's, so
/// the pages are compared in page pixels, to 1.5 px).
#[test]
fn the_3d_grid_lies_where_gnuplots_does() {
    for (name, grid) in [
        ("axes-grid-3d", "set grid"),
        ("axes-grid-3d-z", "set grid ztics xtics noytics"),
    ] {
        let script = format!("{grid}\nset xrange [-3:3]\nset yrange [-3:3]\nsplot sin(x)*cos(y)");
        let Some((g, t, dir)) = both(name, &script) else {
            return;
        };
        let theirs = paths(&g, "class=\"gridline\"");
        // trazo's page is in mm on a 600 px wide view box.
        let px = 96.0 / 25.4;
        let ours: Vec<Line> = paths(&t, "label=\"grid\"")
            .into_iter()
            .map(|l| l.into_iter().map(|(x, y)| (x * px, y * px)).collect())
            .collect();
        assert!(!theirs.is_empty() && !ours.is_empty(), "{name}: grids");
        let a = share_near(&samples(&ours, 2.0), &theirs, 1.5);
        let b = share_near(&samples(&theirs, 2.0), &ours, 1.5);
        eprintln!("{name}: {a:.3} of trazo's grid on gnuplot's, {b:.3} of gnuplot's on trazo's");
        assert!(
            a > 0.97 && b > 0.97,
            "{name} ({}): {a:.3} / {b:.3}",
            dir.display()
        );
    }
    // The grid is dashed in its own layer.
    let dir = common::scratch("axes-grid-3d-layer");
    let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .current_dir(&dir)
        .args(["gnuplot", "-e", "set grid; splot x*y", "-o", "t.svg"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let svg = std::fs::read_to_string(dir.join("t.svg")).unwrap();
    let group = svg
        .split("<g ")
        .find(|g| g.contains("label=\"grid\""))
        .expect("a grid layer");
    assert!(group.contains("stroke-dasharray"), "{group:.300}");
}

/// `set angles degrees`: the trigonometric functions print what gnuplot 5.4 prints, and a
/// polar curve in degrees lies on gnuplot's.
#[test]
fn angles_in_degrees_as_gnuplots() {
    if !common::tool("gnuplot") {
        return;
    }
    let script = "set angles degrees\nprint sin(30), cos(120), tan(45), asin(0.5), acos(-1), \
                  atan(1), atan2(1,-1), sin(pi)\nset angles radians\nprint sin(30)\n\
                  set angles degrees\nreset\nprint sin(30)\n";
    let dir = common::scratch("axes-angles");
    std::fs::write(dir.join("a.gp"), script).unwrap();
    let run = |program: &str, args: &[&str]| {
        let out = Command::new(program)
            .current_dir(&dir)
            .args(args)
            .output()
            .unwrap();
        assert!(out.status.success(), "{program}");
        String::from_utf8_lossy(&out.stderr).to_string()
    };
    let theirs = run("gnuplot", &["a.gp"]);
    let ours = run(env!("CARGO_BIN_EXE_trazo"), &["gnuplot", "a.gp"]);
    let numbers = |text: &str| -> Vec<f64> {
        text.split_whitespace()
            .map(|w| w.parse::<f64>().expect("a number"))
            .collect()
    };
    let (t, o) = (numbers(&theirs), numbers(&ours));
    assert_eq!(t.len(), 10, "{theirs}");
    assert_eq!(t.len(), o.len(), "gnuplot {theirs} trazo {ours}");
    for (a, b) in t.iter().zip(&o) {
        assert!(
            (a - b).abs() <= 1e-6 * a.abs().max(1.0),
            "gnuplot {theirs} trazo {ours}"
        );
    }
    curve_agrees(
        "axes-polar-degrees",
        "set angles degrees\nset polar\nset grid\nset trange [0:360]\nset xrange [-1:2]\n\
         set yrange [-1.5:1.5]\nplot 1+cos(t)",
        0.004,
    );
}

/// The length of a polyline.
fn length(line: &Line) -> f64 {
    line.windows(2)
        .map(|w| ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt())
        .sum()
}

/// 3D tic marks as gnuplot draws them (graph3d.c's tic callbacks): lengths from its tic and
/// scalers, mirrored on the far edges of the base, on a map too, out and scaled, minor ones:
/// gnuplot's short black paths (its tic marks) lie on trazo's axes layer and trazo's axes
/// layer on gnuplot's black ink, in page pixels to 1.5 px.
#[test]
fn three_d_tic_marks_lie_where_gnuplots_do() {
    let surface = "set xrange [-3:3]\nset yrange [-3:3]\nsplot sin(x)*cos(y)";
    for (name, settings) in [
        ("axes-3d-tics", ""),
        ("axes-3d-map", "set view map\n"),
        ("axes-3d-out", "set xtics out scale 2\nset ytics nomirror\n"),
        ("axes-3d-minor", "set mxtics 4\nset mztics 2\n"),
        ("axes-3d-logz", "set logscale z\nset zrange [0.01:10]\n"),
        ("axes-3d-axis", "set xtics axis\nset ytics axis nomirror\n"),
        ("axes-3d-ztics-axis", "set ztics axis\n"),
        (
            "axes-3d-logz-series",
            "set logscale z\nset zrange [0.01:100]\nset ztics 0.01, 100\n",
        ),
    ] {
        let Some((g, t, dir)) = both(name, &format!("{settings}{surface}")) else {
            return;
        };
        let black = paths(&g, "stroke='black'");
        let marks: Vec<Line> = black
            .iter()
            .filter(|l| l.len() == 2 && length(l) < 25.0)
            .cloned()
            .collect();
        let px = 96.0 / 25.4;
        let ours: Vec<Line> = paths(&t, "label=\"axes\"")
            .into_iter()
            .map(|l| l.into_iter().map(|(x, y)| (x * px, y * px)).collect())
            .collect();
        assert!(
            marks.len() > 10 && !ours.is_empty(),
            "{name}: {} marks",
            marks.len()
        );
        let a = share_near(&samples(&marks, 1.0), &ours, 1.5);
        let b = share_near(&samples(&ours, 2.0), &black, 1.5);
        eprintln!(
            "{name}: {:.3} of gnuplot's {} marks on trazo's axes, {b:.3} of trazo's axes on gnuplot's",
            a,
            marks.len()
        );
        assert!(
            a > 0.95 && b > 0.95,
            "{name} ({}): {a:.3} / {b:.3}",
            dir.display()
        );
    }
}

/// 3D tic labels where gnuplot writes them: for each of gnuplot's numeric tic labels, trazo's
/// stroke text in a window at gnuplot's anchor has its centre, left or right edge (as the
/// anchor is middle, start or end) within 3 px of it (5 px past the font's side bearing) and
/// its baseline within 3 px.
#[test]
fn three_d_tic_labels_stand_where_gnuplots_do() {
    let surface = "set xrange [-3:3]\nset yrange [-3:3]\nsplot sin(x)*cos(y)";
    for (name, settings) in [
        ("axes-3d-labels", ""),
        ("axes-3d-labels-map", "set view map\n"),
        ("axes-3d-labels-view", "set view 70, 140\n"),
        (
            "axes-3d-labels-out",
            "set xtics out\nset ztics offset -1,0\n",
        ),
        (
            "axes-3d-labels-axis",
            "set xtics axis\nset ytics axis\nset ztics axis\n",
        ),
    ] {
        let Some((g, t, dir)) = both(name, &format!("{settings}{surface}\n")) else {
            return;
        };
        let ink = label_ink_px(&t);
        let mut checked = 0;
        for (x, y, anchor, text) in gnuplot_texts(&g) {
            if text.trim().parse::<f64>().is_err() {
                continue;
            }
            let what = format!("{name} ({})", dir.display());
            assert_text_where_gnuplots(&what, &ink, (x, y), &anchor, &text);
            checked += 1;
        }
        eprintln!("{name}: {checked} tic labels where gnuplot's are");
        assert!(checked >= 10, "{name}: {checked}");
    }
}

/// Contours traced as gnuplot traces them (contour.c): on the grid of `samples` along x by
/// `isosamples` lines of y without hidden3d, the cells split along gnuplot's diagonal, so that
/// the zero level of the saddle x² − y² closes left and right as gnuplot's does (the page is a
/// map placed as gnuplot's: compared in page pixels, to 1.5 px, key samples left out).
#[test]
fn saddle_contours_close_the_way_gnuplots_do() {
    for (name, settings) in [
        ("axes-saddle", "unset surface\n"),
        ("axes-saddle-surface", ""),
        ("axes-saddle-hidden", "set hidden3d\nunset surface\n"),
    ] {
        let script = format!(
            "{settings}set contour base\nset cntrparam levels discrete 0, 30\nset view map\nsplot x**2-y**2"
        );
        let Some((g, t, dir)) = both(name, &script) else {
            return;
        };
        let px = 96.0 / 25.4;
        let long =
            |lines: Vec<Line>| -> Vec<Line> { lines.into_iter().filter(|l| l.len() > 2).collect() };
        // gnuplot colours its levels from the highest down.
        for (ours, theirs) in [
            ("contour 30\"", "rgb(  0, 158, 115)"),
            ("contour 0\"", "rgb( 86, 180, 233)"),
        ] {
            let theirs = long(paths(&g, &format!("stroke='{theirs}'")));
            let ours: Vec<Line> = long(paths(&t, &format!("label=\"{ours}")))
                .into_iter()
                .map(|l| l.into_iter().map(|(x, y)| (x * px, y * px)).collect())
                .collect();
            assert!(!theirs.is_empty() && !ours.is_empty(), "{name}: contours");
            let a = share_near(&samples(&ours, 1.0), &theirs, 1.5);
            let b = share_near(&samples(&theirs, 1.0), &ours, 1.5);
            eprintln!("{name}: {a:.3} / {b:.3}");
            // On the 10 × 10 grid of hidden3d the zero level passes through nodes on the
            // level, and runs on into the box's corner nodes as gnuplot's does.
            assert!(
                a > 0.98 && b > 0.98,
                "{name} ({}): {a:.3} / {b:.3}",
                dir.display()
            );
        }
    }
}

/// `set xtics rotate by 90` on a map: gnuplot turns the labels there (only there, of 3D
/// pages); trazo's stroke labels stand upright-turned where gnuplot's are (the glyphs' centre,
/// half a cap height left of gnuplot's rotated anchor, within 2.5 px), the two-glyph ones
/// taller than wide.
#[test]
fn turned_tic_labels_on_a_map_as_gnuplots() {
    let script = "set view map\nset xtics rotate by 90\nset xrange [-3:3]\nset yrange [-3:3]\n\
                  splot sin(x)*cos(y)\n";
    let Some((g, t, dir)) = both("axes-map-rotate", script) else {
        return;
    };
    let ink = label_ink_px(&t);
    let mut checked = 0;
    for part in g.split("<g transform=\"translate(").skip(1) {
        let Some((xy, rest)) = part.split_once(") rotate(-90)") else {
            continue;
        };
        let Some((x, y)) = xy.split_once(',') else {
            continue;
        };
        let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
        assert!(rest.contains("text-anchor=\"middle\""));
        let cap = 8.6;
        let (cx, cy) = (x - cap / 2.0, y);
        let inside: Vec<&(f64, f64)> = ink
            .iter()
            .filter(|p| (p.0 - cx).abs() < 9.0 && (p.1 - cy).abs() < 16.0)
            .collect();
        assert!(
            !inside.is_empty(),
            "no label at {cx}, {cy} ({})",
            dir.display()
        );
        let (l, r) = inside
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.0), b.max(p.0)));
        let (top, bottom) = inside
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
        let centre = (0.5 * (l + r), 0.5 * (top + bottom));
        assert!(
            (centre.0 - cx).abs() < 2.5 && (centre.1 - cy).abs() < 2.5,
            "label centred at {centre:?}, gnuplot's at {cx}, {cy} ({})",
            dir.display()
        );
        let text = tspan_text(rest);
        if text.trim().len() >= 2 {
            // "-3" turned a quarter: its two glyphs stacked up.
            assert!(
                bottom - top > 1.3 * (r - l),
                "`{text}` turned: {} tall, {} wide",
                bottom - top,
                r - l
            );
        }
        checked += 1;
    }
    assert_eq!(checked, 7, "the x labels -3 … 3");
}

/// `set view map` keeps the view it replaces and the next `set view a, b` gives it back, the
/// numbers given replacing its own (gnuplot's `splot_map_deactivate`): `show view` as
/// gnuplot 5.4 shows it.
#[test]
fn leaving_a_map_gives_the_view_back_as_gnuplot() {
    if !common::tool("gnuplot") {
        return;
    }
    for script in [
        "set view 60,30,2,1.5; set view map; set view 50,20; show view",
        "set view 60,30,2,1.5; set view map scale 3; set view 50; show view",
        "set view map scale 2; set view 50,20; show view",
    ] {
        let first_line = |program: &str, args: &[&str]| {
            let out = Command::new(program).args(args).output().unwrap();
            assert!(out.status.success(), "{program}: {script}");
            String::from_utf8_lossy(&out.stderr)
                .lines()
                .map(str::trim)
                .find(|l| !l.is_empty())
                .unwrap_or_default()
                .to_string()
        };
        let theirs = first_line("gnuplot", &["-e", script]);
        let ours = first_line(env!("CARGO_BIN_EXE_trazo"), &["gnuplot", "-e", script]);
        assert_eq!(ours, theirs, "{script}");
    }
}

/// `set table` on a log x: the samples spread evenly in log x, as gnuplot's table has them
/// (its x values and trazo's, to 6 digits).
#[test]
fn tables_sample_a_log_x_as_gnuplot() {
    if !common::tool("gnuplot") {
        return;
    }
    let script = "set logscale x; set samples 7; set table; plot [0.5:2000] sqrt(x)";
    let out = Command::new("gnuplot")
        .args(["-e", script])
        .output()
        .unwrap();
    let theirs: Vec<(f64, f64)> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .take(2)
                .map(|w| w.parse().unwrap())
                .collect();
            (v[0], v[1])
        })
        .collect();
    let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(["gnuplot", "-e", script])
        .output()
        .unwrap();
    assert!(out.status.success());
    let field = |l: &str, name: &str| -> f64 {
        l.split_whitespace()
            .find_map(|w| w.strip_prefix(name))
            .unwrap()
            .parse()
            .unwrap()
    };
    let ours: Vec<(f64, f64)> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter(|l| l.starts_with("i "))
        .map(|l| (field(l, "x="), field(l, "y=")))
        .collect();
    assert_eq!(theirs.len(), 7);
    assert_eq!(ours.len(), theirs.len());
    for (a, b) in ours.iter().zip(&theirs) {
        let close = |p: f64, q: f64| (p - q).abs() <= 1e-5 * q.abs();
        assert!(
            close(a.0, b.0) && close(a.1, b.1),
            "trazo {a:?}, gnuplot {b:?}"
        );
    }
}

/// Base contours under hidden3d: gnuplot traces a function's on its samples-by-isosamples
/// grid, so the zero level of x·y runs straight along the axes (on the iso grid it zig-zags);
/// trazo's page against gnuplot's, in page pixels to 1.5 px (gnuplot hides a little more of
/// the line under the surface).
#[test]
fn hidden3d_base_contours_run_as_gnuplots() {
    let script = "set hidden3d\nset contour base\nset cntrparam levels discrete 0\nsplot x*y";
    let Some((g, t, dir)) = both("axes-hidden-contour", script) else {
        return;
    };
    let px = 96.0 / 25.4;
    let theirs = paths(&g, "stroke='rgb(  0, 158, 115)'");
    let ours: Vec<Line> = paths(&t, "label=\"contour 0\"")
        .into_iter()
        .map(|l| l.into_iter().map(|(x, y)| (x * px, y * px)).collect())
        .collect();
    assert!(!theirs.is_empty() && !ours.is_empty());
    let a = share_near(&samples(&ours, 1.0), &theirs, 1.5);
    let b = share_near(&samples(&theirs, 1.0), &ours, 1.5);
    eprintln!("x*y zero level under hidden3d: {a:.3} / {b:.3}");
    assert!(a > 0.85 && b > 0.95, "({}): {a:.3} / {b:.3}", dir.display());
}
