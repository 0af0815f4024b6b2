//! trazo's pages of gnuplot's 2D demos against gnuplot's own: both as SVG, rendered to PNG by
//! rsvg-convert, compared as ink masks inside their plot frames (found as the longest dark rows
//! and columns, then resampled to one grid), so that a curve in the wrong place, a missing
//! curve or a wrong range fails while fonts and key layouts may differ.

mod common;

use std::path::Path;
use std::process::Command;

type Mask = (usize, usize, Vec<bool>);

/// The frame of a plot: the outermost rows and columns that are mostly ink.
fn frame(mask: &Mask) -> Option<(usize, usize, usize, usize)> {
    let (w, h, ink) = mask;
    let row_ink = |y: usize| (0..*w).filter(|&x| ink[y * w + x]).count();
    let col_ink = |x: usize| (0..*h).filter(|&y| ink[y * w + x]).count();
    let cols: Vec<usize> = (0..*w).filter(|&x| col_ink(x) * 2 > *h).collect();
    let (left, right) = (*cols.first()?, *cols.last()?);
    // A border row reaches both side columns (a key box below the frame does not).
    let reaches =
        |y: usize, x: usize| (x.saturating_sub(1)..=(x + 1).min(w - 1)).any(|x| ink[y * w + x]);
    let rows: Vec<usize> = (0..*h)
        .filter(|&y| row_ink(y) * 2 > *w && reaches(y, left) && reaches(y, right))
        .collect();
    let (top, bottom) = (*rows.first()?, *rows.last()?);
    (bottom > top + 20 && right > left + 20).then_some((left, top, right, bottom))
}

/// The ink strictly inside the frame (its lines and tics left out), on a grid of `cells` ×
/// `0.8 cells` (the frame's data window, whatever its size on the page).
fn inside(mask: &Mask, cells: usize) -> Option<Mask> {
    let (l, t, r, b) = frame(mask)?;
    let (w, _, ink) = mask;
    let inset = 6;
    let (x0, x1, y0, y1) = (l + inset, r - inset, t + inset, b - inset);
    // Both frames map the same data window: the same grid for both, whatever their shapes.
    let rows = cells * 4 / 5;
    let mut out = vec![false; cells * rows];
    for y in y0..y1 {
        for x in x0..x1 {
            if ink[y * w + x] {
                let cx = (x - x0) * cells / (x1 - x0);
                let cy = (y - y0) * rows / (y1 - y0);
                out[cy.min(rows - 1) * cells + cx.min(cells - 1)] = true;
            }
        }
    }
    Some((cells, rows, out))
}

fn png_mask(svg: &Path) -> Mask {
    let png = svg.with_extension("png");
    let out = Command::new("rsvg-convert")
        .args(["-b", "white", "-w", "600", "-h", "480", "-o"])
        .arg(&png)
        .arg(svg)
        .output()
        .unwrap();
    assert!(out.status.success(), "rsvg-convert {}", svg.display());
    common::ink_mask(&std::fs::read(&png).unwrap())
}

/// `demo` with `set output "g-NN.svg"` before each plot command, for gnuplot's svg terminal.
fn numbered_for_gnuplot(demo: &str) -> (String, usize) {
    let mut out = String::from("set terminal svg size 600,480\n");
    let mut n = 0;
    let mut continued = false;
    for line in demo.lines() {
        let t = line.trim_start();
        let is_plot = t.starts_with("plot ") || t.starts_with("splot ") || t.starts_with("replot");
        if is_plot && !continued {
            n += 1;
            out.push_str(&format!("set output \"g-{n:02}.svg\"\n"));
        }
        continued = line.ends_with('\\');
        out.push_str(line);
        out.push('\n');
    }
    (out, n)
}

/// The pages whose ink agrees with gnuplot's to 85 % both ways.
const MATCHING: &[(&str, usize)] = &[
    ("simple", 1),
    ("simple", 2),
    ("simple", 6),
    ("simple", 7),
    ("using", 1),
    ("using", 2),
    ("param", 5),
];

#[test]
fn two_d_demo_pages_match_gnuplots_own() {
    let Some(dir) = common::gnuplot_examples("gp-pictures") else {
        return;
    };
    if !common::tool("gnuplot") || !common::tool("rsvg-convert") {
        return;
    }
    // (demo, pages to compare): the 2D pages (param.dem's 8th is a pm3d surface).
    let demos: &[(&str, &[usize])] = &[
        ("simple", &[1, 2, 3, 4, 5, 6, 7, 8]),
        ("using", &[1, 2]),
        ("param", &[1, 2, 3, 4, 5, 6, 7]),
    ];
    let mut compared = 0;
    let mut report = Vec::new();
    let mut failures = Vec::new();
    for (demo, pages) in demos {
        let text = std::fs::read_to_string(dir.join(format!("{demo}.dem"))).unwrap();
        let (script, _) = numbered_for_gnuplot(&text);
        let sub = dir.join(demo);
        std::fs::create_dir_all(&sub).unwrap();
        for entry in std::fs::read_dir(&dir).unwrap() {
            let p = entry.unwrap().path();
            if p.is_file() {
                std::fs::copy(&p, sub.join(p.file_name().unwrap())).unwrap();
            }
        }
        std::fs::write(sub.join("g.gp"), script).unwrap();
        let out = Command::new("gnuplot")
            .current_dir(&sub)
            .arg("g.gp")
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "gnuplot {demo}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
            .current_dir(&sub)
            .args(["gnuplot", &format!("{demo}.dem"), "-o", "t-%02d.svg"])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "trazo {demo}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        for &n in *pages {
            let ours = png_mask(&sub.join(format!("t-{n:02}.svg")));
            let theirs = png_mask(&sub.join(format!("g-{n:02}.svg")));
            let a = inside(&ours, 120).unwrap_or_else(|| panic!("{demo} {n}: no frame in ours"));
            let b =
                inside(&theirs, 120).unwrap_or_else(|| panic!("{demo} {n}: no frame in gnuplot's"));
            let ours_in_theirs = common::ink_agreement(&a, &b);
            let theirs_in_ours = common::ink_agreement(&b, &a);
            report.push(format!(
                "{demo} page {n}: {ours_in_theirs:.3} of ours on gnuplot's ink, {theirs_in_ours:.3} of gnuplot's on ours"
            ));
            // Pages that draw the same must agree closely; the others (key placement, tic
            // steps and autoscale padding not yet as gnuplot's: docs/gnuplot.md) must still
            // put ink where gnuplot does for a good part of the picture.
            let floor = if MATCHING.contains(&(*demo, n)) {
                0.85
            } else {
                0.15
            };
            if !(ours_in_theirs > floor && theirs_in_ours > floor) {
                failures.push(format!(
                    "{demo} page {n} differs from gnuplot's: {ours_in_theirs:.3} / {theirs_in_ours:.3} (pictures in {})",
                    sub.display()
                ));
            }
            compared += 1;
        }
    }
    eprintln!("{}", report.join("\n"));
    // docs/gnuplot-demo-table.py reads this report into the table of docs/gnuplot.md.
    if let Some(path) = std::env::var_os("TRAZO_PICTURE_REPORT") {
        std::fs::write(path, report.join("\n") + "\n").unwrap();
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(compared, 17);
}
