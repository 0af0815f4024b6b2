//! Contours against gnuplot 5.4 itself: the same script drawn by gnuplot (svg terminal) and by
//! `trazo gnuplot`, each level's lines read back from both SVG files and compared point by
//! point in page pixels (3D pages are placed as gnuplot places them), and the levels the keys
//! list compared entry by entry.

mod common;

use common::svg_paths::{self, paths, samples, share_near, Line};

/// Both pages of `script` (gnuplot's and trazo's SVG text) and their scratch directory.
fn both(name: &str, script: &str) -> Option<(String, String, std::path::PathBuf)> {
    svg_paths::both(env!("CARGO_BIN_EXE_trazo"), name, script)
}

/// gnuplot's contour levels as its key lists them, each with its lines (the key samples
/// left out): the key's text, then the level's path; when that holds the sample alone, the
/// other paths of the level's colour (under hidden3d gnuplot draws a level's lines apart from
/// its sample, one path a segment).
fn gnuplot_levels(svg: &str) -> Vec<(String, Vec<Line>)> {
    let colour = |tag: &str| {
        tag.split("stroke='")
            .nth(1)
            .map(|r| r.split('\'').next().unwrap().to_string())
    };
    let coloured: Vec<(Option<String>, Vec<Line>)> = svg
        .split("<path")
        .skip(1)
        .map(|p| {
            let tag = format!("<path{}", p.split('>').next().unwrap());
            (colour(&tag), paths(&tag, "d="))
        })
        .collect();
    // Each level: its text, colour and path.
    let mut levels = Vec::new();
    let plots = svg
        .split_once("id=\"gnuplot_plot_1\"")
        .map_or("", |(_, r)| r);
    for part in plots.split("<tspan").skip(1) {
        let Some(text) = part
            .split_once('>')
            .and_then(|(_, r)| r.split('<').next())
            .map(str::trim)
        else {
            continue;
        };
        if text.parse::<f64>().is_err() {
            continue;
        }
        let Some(path) = part.split("<path").nth(1) else {
            continue;
        };
        let tag = format!("<path{}", path.split('>').next().unwrap());
        let lines = paths(&tag, "d=");
        // A level's path is coloured (tic marks are black) and starts with its key sample.
        if tag.contains("stroke='rgb(") && lines.first().is_some_and(key_sample) {
            levels.push((text.to_string(), colour(&tag), lines));
        }
    }
    let samples: Vec<&Line> = levels.iter().map(|(_, _, l)| &l[0]).collect();
    levels
        .iter()
        .map(|(text, c, lines)| {
            let own = without_key_sample(lines.clone());
            let apart = coloured
                .iter()
                .filter(|(k, l)| k == c && l.first().is_some_and(|f| !samples.contains(&f)))
                .flat_map(|(_, l)| l.clone())
                .collect();
            (text.clone(), if own.is_empty() { apart } else { own })
        })
        .collect()
}

/// trazo's contour levels (its layers `contour Z`, in page order) with their lines in pixels.
fn trazo_levels(svg: &str) -> Vec<(String, Vec<Line>)> {
    let px = 96.0 / 25.4;
    svg.split("inkscape:label=\"contour ")
        .skip(1)
        .map(|part| {
            let level = part.split('"').next().unwrap().to_string();
            let body = part.split("</g>").next().unwrap();
            let lines = paths(body, "")
                .into_iter()
                .map(|l| l.into_iter().map(|(x, y)| (x * px, y * px)).collect())
                .collect();
            (level, without_key_sample(lines))
        })
        .collect()
}

/// Whether `line` looks like a key's sample: a horizontal two-point stroke.
fn key_sample(line: &Line) -> bool {
    line.len() == 2 && (line[0].1 - line[1].1).abs() < 0.01
}

/// `lines` without the key's sample.
fn without_key_sample(lines: Vec<Line>) -> Vec<Line> {
    lines.into_iter().filter(|l| !key_sample(l)).collect()
}

/// Each level gnuplot draws, trazo draws too, and the lines lie on each other's (every pixel
/// of each within `tol` of the other's); returns the levels of gnuplot's key, in its order.
fn levels_agree(name: &str, script: &str, tol: f64) -> Option<Vec<String>> {
    let (g, t, dir) = both(name, script)?;
    let theirs = gnuplot_levels(&g);
    let mut ours = trazo_levels(&t);
    assert!(!theirs.is_empty(), "{name}: gnuplot's levels");
    // gnuplot lists its levels from the highest down, trazo's layers run up.
    ours.reverse();
    let names = |v: &[(String, Vec<Line>)]| v.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    assert_eq!(
        names(&ours),
        names(&theirs),
        "{name} ({}): the levels of the keys",
        dir.display()
    );
    for ((level, mine), (_, gnuplots)) in ours.iter().zip(&theirs) {
        // A level that only touches the grid at a node draws nothing in either.
        assert_eq!(
            mine.is_empty(),
            gnuplots.is_empty(),
            "{name}: level {level}"
        );
        if mine.is_empty() {
            continue;
        }
        let a = share_near(&samples(mine, 1.0), gnuplots, tol);
        let b = share_near(&samples(gnuplots, 1.0), mine, tol);
        assert!(
            a >= 0.99 && b >= 0.99,
            "{name} ({}): level {level}: {a:.3} / {b:.3}",
            dir.display()
        );
    }
    Some(names(&theirs))
}

/// contours.dem page 3: `splot x*y` with a level every 10 from -100 on a grid whose nodes
/// lie on z = 0 along y = 0 (20 samples of x, 21 iso lines of y). gnuplot passes the crossings
/// of its cells' diagonals without keeping them, so its zero level runs straight along both
/// axes (no zig-zag along x = 0, no step where they meet), and it leaves the level -100 (only
/// corner nodes on it, no edge crossing it) out of its key while it keeps 100 (which only
/// touches the grid at two corners).
#[test]
fn contours_through_grid_nodes_as_gnuplots() {
    let settings = "set samples 20\nset isosamples 21\nset view 60, 30, 0.85, 1.1\nset contour\n\
                    set cntrparam levels incr -100,10,100\n";
    let Some(levels) = levels_agree("contours-nodes", &format!("{settings}splot x*y"), 1.0) else {
        return;
    };
    assert_eq!(levels.first().map(String::as_str), Some("100"));
    assert_eq!(levels.last().map(String::as_str), Some("-90"));
    assert_eq!(levels.len(), 20);
    // The same on a map, where a step or a zig-zag of the zero level would show most.
    let map = format!("{settings}set view map\nunset surface\nsplot x*y");
    levels_agree("contours-nodes-map", &map, 1.0);
}

/// Under hidden3d gnuplot traces a function's contours on the iso grid, whose nodes lie on the
/// zero level of x·y along both axes and of x² − y² along both diagonals: the lines run into
/// the corner nodes as gnuplot's do.
#[test]
fn hidden3d_contours_through_grid_nodes_as_gnuplots() {
    for (name, f) in [
        ("contours-hidden-xy", "x*y"),
        ("contours-hidden-saddle", "x**2-y**2"),
    ] {
        let script = format!(
            "set hidden3d\nunset surface\nset view map\nset contour base\n\
             set cntrparam levels discrete 0, 30\nsplot {f}"
        );
        levels_agree(name, &script, 1.0);
    }
}

/// On a map gnuplot draws the base contours of a hidden3d surface over it (on its iso grid),
/// where elsewhere the surface hides them.
#[test]
fn base_contours_on_a_hidden3d_map_as_gnuplots() {
    for (name, f) in [
        ("contours-map-hidden-xy", "x*y"),
        ("contours-map-hidden-waves", "sin(x/2)*cos(y/3)*10"),
    ] {
        let script = format!(
            "set view map\nset hidden3d\nset contour base\nset cntrparam levels 5\nsplot {f}"
        );
        levels_agree(name, &script, 1.0);
    }
}
