//! trazo's pages of gnuplot's demos against gnuplot's own: both as SVG, rendered to PNG by
//! rsvg-convert, compared as ink masks. 2D pages are compared inside their plot frames (found
//! as the longest dark rows and columns, then resampled to one grid), so that a curve in the
//! wrong place, a missing curve or a wrong range fails while fonts and key layouts may differ.
//! 3D pages are placed on the page as gnuplot places them, so they are compared whole, on a
//! pixel for pixel (a pixel of slack): a surface drawn taller, shifted or at another view fails.

mod common;

use std::path::Path;
use std::process::Command;

use common::gnuplot_words::is_plot_word;
use common::pictures::{covered, inside, only_in, png_mask, Mask};

/// `demo` with `set output "g-NN.svg"` before each plot command, for gnuplot's svg terminal (a
/// whole `set multiplot` … `unset multiplot` is one page, as in trazo).
fn numbered_for_gnuplot(demo: &str) -> (String, usize) {
    let mut out = String::from("set terminal svg size 600,480\n");
    let mut n = 0;
    let mut continued = false;
    let mut in_multiplot = false;
    for line in demo.lines() {
        let t = line.trim_start();
        let mut words = t.split(|c: char| c.is_whitespace() || c == ';');
        let word = words.next();
        let second = words.find(|w| !w.is_empty()).unwrap_or("");
        let multiplot = second.len() >= 5 && "multiplot".starts_with(second);
        let starts_multiplot = word == Some("set") && multiplot;
        if word == Some("unset") && multiplot {
            in_multiplot = false;
        }
        let is_plot = word.is_some_and(is_plot_word) && !in_multiplot || starts_multiplot;
        in_multiplot |= starts_multiplot;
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
    ("simple", 5),
    ("simple", 6),
    ("simple", 7),
    ("simple", 8),
    ("using", 1),
    ("using", 2),
    ("param", 1),
    ("param", 2),
    ("param", 3),
    ("param", 4),
    ("param", 5),
    ("param", 6),
    ("param", 7),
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
        let sub = run_both(&dir, demo);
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
            // Pages that draw the same must agree closely; the others (key placement, point
            // marks, sampling: docs/gnuplot.md) must still put ink where gnuplot does for
            // half the picture (gnuplot's tic steps and autoscaling are trazo's too).
            let floor = if MATCHING.contains(&(*demo, n)) {
                0.85
            } else {
                0.5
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
    write_report("2d", &report);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(compared, 17);
}

/// docs/gnuplot-demo-table.py reads these reports (`TRAZO_PICTURE_REPORT=FILE`: the 2D pages'
/// in FILE, the 3D pages' in FILE.3d) into the table of docs/gnuplot.md.
fn write_report(which: &str, report: &[String]) {
    if let Some(path) = std::env::var_os("TRAZO_PICTURE_REPORT") {
        let mut path = std::path::PathBuf::from(path);
        if which == "3d" {
            path.as_mut_os_string().push(".3d");
        }
        std::fs::write(path, report.join("\n") + "\n").unwrap();
    }
}

/// Runs `demo` (copied with the examples into `dir/demo/`) through gnuplot, one numbered SVG a
/// plot command (`g-NN.svg`), and through `trazo gnuplot -o t-%02d.svg`; both must succeed.
fn run_both(dir: &Path, demo: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(dir.join(format!("{demo}.dem"))).unwrap();
    let (script, _) = numbered_for_gnuplot(&text);
    let sub = dir.join(demo);
    std::fs::create_dir_all(&sub).unwrap();
    for entry in std::fs::read_dir(dir).unwrap() {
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
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "trazo {demo}: {stderr}");
    sub
}

/// Cell size, pixels, of the 3D comparison.
const CELL: usize = 1;

/// The mask on a grid of `cell`-pixel cells (a cell has ink when a pixel in it has).
fn coarse(mask: &Mask, cell: usize) -> Mask {
    let (w, h, ink) = mask;
    let (cw, ch) = (w.div_ceil(cell), h.div_ceil(cell));
    let mut out = vec![false; cw * ch];
    for y in 0..*h {
        for x in 0..*w {
            if ink[y * w + x] {
                out[(y / cell) * cw + x / cell] = true;
            }
        }
    }
    (cw, ch, out)
}

/// The 3D pages whose ink agrees with gnuplot's to 85 % both ways (whole pages, text included;
/// a page not listed to 70 %: none since the key stands `at screen` where gnuplot's does).
const MATCHING_3D: &[(&str, usize)] = &[
    ("hidden", 1),
    ("hidden", 2),
    ("hidden", 3),
    ("hidden", 4),
    ("hidden", 5),
    ("hidden", 6),
    ("hidden", 7),
    ("surface1", 2),
    ("surface1", 3),
    ("surface1", 4),
    ("surface1", 5),
    ("surface1", 6),
    ("surface1", 7),
    ("surface1", 8),
    ("surface1", 9),
    ("surface1", 10),
    ("contours", 1),
    ("contours", 2),
    ("contours", 3),
    ("contours", 4),
    ("contours", 5),
    ("contours", 6),
];

#[test]
fn three_d_demo_pages_overlay_gnuplots_own() {
    let Some(dir) = common::gnuplot_examples("gp-pictures-3d") else {
        return;
    };
    if !common::tool("gnuplot") || !common::tool("rsvg-convert") {
        return;
    }
    // (demo, pages): trazo's page n is gnuplot's page n for these demos.
    let demos: &[(&str, &[usize])] = &[
        ("hidden", &[1, 2, 3, 4, 5, 6, 7]),
        ("surface1", &[2, 3, 4, 5, 6, 7, 8, 9, 10]),
        ("contours", &[1, 2, 3, 4, 5, 6]),
    ];
    let mut compared = 0;
    let mut report = Vec::new();
    let mut failures = Vec::new();
    for (demo, pages) in demos {
        let sub = run_both(&dir, demo);
        for &n in *pages {
            let ours = coarse(&png_mask(&sub.join(format!("t-{n:02}.svg"))), CELL);
            let theirs = coarse(&png_mask(&sub.join(format!("g-{n:02}.svg"))), CELL);
            let ours_in_theirs = common::ink_agreement(&ours, &theirs);
            let theirs_in_ours = common::ink_agreement(&theirs, &ours);
            report.push(format!(
                "{demo} page {n}: {ours_in_theirs:.3} of ours on gnuplot's ink, {theirs_in_ours:.3} of gnuplot's on ours"
            ));
            let floor = if MATCHING_3D.contains(&(*demo, n)) {
                0.85
            } else {
                0.7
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
    // The measure tells pictures apart: our first hidden.dem page against gnuplot's third (the
    // same box and view, another surface), and against its own first page moved by 8 pixels
    // (a third of a character), agree far less than the pages above.
    let hidden = dir.join("hidden");
    let ours = png_mask(&hidden.join("t-01.svg"));
    let shifted = {
        let (w, h, ink) = &ours;
        let moved = (0..w * h)
            .map(|i| i % w >= 8 && ink[i - 8])
            .collect::<Vec<bool>>();
        (*w, *h, moved)
    };
    let theirs = coarse(&png_mask(&hidden.join("g-01.svg")), CELL);
    let other = coarse(&png_mask(&hidden.join("g-03.svg")), CELL);
    let ours = coarse(&ours, CELL);
    for (what, a, b) in [
        ("another surface", &ours, &other),
        ("moved by 8 px", &coarse(&shifted, CELL), &theirs),
    ] {
        let (x, y) = (common::ink_agreement(a, b), common::ink_agreement(b, a));
        eprintln!("control, {what}: {x:.3} / {y:.3}");
        assert!(x.max(y) < 0.6, "{what}: {x:.3} / {y:.3}");
    }
    eprintln!("{}", report.join("\n"));
    write_report("3d", &report);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert_eq!(compared, 22);
}

/// A script drawn by gnuplot (svg, 600 × 480) and by trazo, both rendered by rsvg-convert: the
/// ink agreement of the whole pages, ours on gnuplot's and gnuplot's on ours. `name` names the
/// scratch directory, returned (the pictures `g.svg` and `t.svg` stay there).
fn script_agreement(name: &str, script: &str) -> (f64, f64, std::path::PathBuf) {
    let (_, _, dir) = common::svg_paths::both(env!("CARGO_BIN_EXE_trazo"), name, script)
        .expect("callers check for gnuplot first");
    let ours = coarse(&png_mask(&dir.join("t.svg")), CELL);
    let theirs = coarse(&png_mask(&dir.join("g.svg")), CELL);
    (
        common::ink_agreement(&ours, &theirs),
        common::ink_agreement(&theirs, &ours),
        dir,
    )
}

/// hidden3d's folds: a coarse surface seen from low down has cells whose triangles show both
/// sides; gnuplot draws their diagonals (`bentover`, the default) or not (`nobentover`). The
/// folds are gnuplot's ink of the first page that its second lacks; trazo's `bentover` page
/// must cover them, its `nobentover` page must not, and both pages overlay gnuplot's.
#[test]
fn hidden3d_draws_the_folds_of_cells_that_bend_over() {
    if !common::pictures::gnuplot_and_rsvg() {
        return;
    }
    let script = |option: &str| {
        format!(
            "set isosamples 7\nset hidden3d {option}\nset view 80,20\nset xrange [-2:2]\n\
             set yrange [-2:2]\nsplot sin(x*2)*cos(y*1.5)*2\n"
        )
    };
    let mut pages = Vec::new();
    for option in ["bentover", "nobentover"] {
        let (a, b, dir) = script_agreement(&format!("gp-fold-{option}"), &script(option));
        eprintln!("{option}: {a:.3} / {b:.3}");
        assert!(a > 0.75 && b > 0.85, "{option}: {a:.3} / {b:.3}");
        pages.push((png_mask(&dir.join("g.svg")), png_mask(&dir.join("t.svg"))));
    }
    let [(g_bent, t_bent), (g_flat, t_flat)] = [pages.remove(0), pages.remove(0)];
    // gnuplot's folds: ink of its bentover page farther than a pixel from its nobentover ink.
    let (w, h, _) = g_bent;
    let near = |m: &Mask, x: usize, y: usize| {
        (y.saturating_sub(1)..=(y + 1).min(h - 1))
            .any(|y| (x.saturating_sub(1)..=(x + 1).min(w - 1)).any(|x| m.2[y * w + x]))
    };
    let folds: Vec<(usize, usize)> = (0..w * h)
        .map(|i| (i % w, i / w))
        .filter(|&(x, y)| g_bent.2[y * w + x] && !near(&g_flat, x, y))
        .collect();
    assert!(
        folds.len() > 300,
        "gnuplot draws folds: {} pixels",
        folds.len()
    );
    let covered = |t: &Mask| {
        folds.iter().filter(|&&(x, y)| near(t, x, y)).count() as f64 / folds.len() as f64
    };
    let (with, without) = (covered(&t_bent), covered(&t_flat));
    eprintln!(
        "gnuplot's folds covered by trazo's bentover page {with:.3}, nobentover {without:.3}"
    );
    assert!(with > 0.8 && without < 0.5, "{with:.3} / {without:.3}");
}

/// `set view equal xy|xyz` (the plot area made square, x and y — and z — at one scale) and
/// `set view map` (scale 1.425, the key in the frame's corner, gnuplot's automatic contour
/// levels `5, 0` for this saddle) overlay gnuplot's pages; each page fails against another's.
#[test]
fn view_equal_and_map_overlay_gnuplots_pages() {
    if !common::pictures::gnuplot_and_rsvg() {
        return;
    }
    let scripts = [
        (
            "equal-xyz",
            "set view equal xyz\nset xrange [-3:3]\nset yrange [-1:1]\nsplot x*y/2\n",
        ),
        (
            "equal-xy",
            "set view equal xy\nset xrange [-3:3]\nset yrange [-1:1]\nsplot x*y\n",
        ),
        (
            "map",
            "set view map\nset contour\nunset surface\nset xrange [-3:3]\nset yrange [-2:2]\n\
             splot x**2-y**2\n",
        ),
    ];
    let mut dirs = Vec::new();
    for (name, script) in scripts {
        let (a, b, dir) = script_agreement(&format!("gp-view-{name}"), script);
        eprintln!("{name}: {a:.3} / {b:.3}");
        assert!(a > 0.8 && b > 0.8, "{name}: {a:.3} / {b:.3}");
        dirs.push(dir);
    }
    // The equal-xyz page is flatter than the equal-xy one: each fails against the other.
    let xyz = coarse(&png_mask(&dirs[0].join("t.svg")), CELL);
    let xy = coarse(&png_mask(&dirs[1].join("g.svg")), CELL);
    let (a, b) = (
        common::ink_agreement(&xyz, &xy),
        common::ink_agreement(&xy, &xyz),
    );
    assert!(a.min(b) < 0.7, "xyz against xy: {a:.3} / {b:.3}");
}

/// `set ztics start,incr,end`, a labelled `set xtics` list and `unset ytics` on a 3D page:
/// trazo's page overlays gnuplot's. What the settings change in gnuplot's picture (ink they
/// add: the list's labels, the finer z tics; ink they remove: the y tics) is what they change
/// in trazo's.
#[test]
fn tic_settings_on_a_3d_page_as_gnuplots() {
    if !common::pictures::gnuplot_and_rsvg() {
        return;
    }
    let surface = "set xrange [-3:3]\nset yrange [-3:3]\nsplot sin(x)*cos(y)\n";
    let tics =
        "set ztics -1,0.25,1\nset xtics (\"left\" -3, \"mid\" 0, \"right\" 3)\nunset ytics\n";
    let (a, b, with) = script_agreement("gp-tics-3d", &format!("{tics}{surface}"));
    eprintln!("tics: {a:.3} / {b:.3}");
    assert!(a > 0.8 && b > 0.8, "tics: {a:.3} / {b:.3}");
    let (.., without) = script_agreement("gp-tics-3d-auto", surface);
    let page = |dir: &Path, who: &str| png_mask(&dir.join(format!("{who}.svg")));
    let (g_with, g_without) = (page(&with, "g"), page(&without, "g"));
    let (t_with, t_without) = (page(&with, "t"), page(&without, "t"));
    let added = only_in(&g_with, &g_without);
    let removed = only_in(&g_without, &g_with);
    let (add_with, add_without) = (covered(&added, &t_with), covered(&added, &t_without));
    let (rem_with, rem_without) = (covered(&removed, &t_with), covered(&removed, &t_without));
    eprintln!(
        "ink the settings add ({} px): trazo {add_with:.3} with them, {add_without:.3} without; \
         ink they remove ({} px): {rem_with:.3} with, {rem_without:.3} without",
        added.len(),
        removed.len()
    );
    assert!(added.len() > 200 && removed.len() > 200);
    assert!(
        add_with > add_without + 0.25,
        "{add_with:.3} / {add_without:.3}"
    );
    assert!(
        rem_without > rem_with + 0.25,
        "{rem_with:.3} / {rem_without:.3}"
    );
}

/// `set border 4095` (the whole box) and `set border 1+2+4+8` (the base alone) on a 3D page:
/// trazo's page overlays gnuplot's, and the ink the full box adds to gnuplot's page is on
/// trazo's full-box page and not on its base-only page.
#[test]
fn border_settings_on_a_3d_page_as_gnuplots() {
    if !common::pictures::gnuplot_and_rsvg() {
        return;
    }
    let surface = "set xrange [-3:3]\nset yrange [-3:3]\nsplot sin(x)*cos(y)\n";
    let mut pages = Vec::new();
    for border in [4095, 15] {
        let script = format!("set border {border}\n{surface}");
        let (a, b, dir) = script_agreement(&format!("gp-border-{border}"), &script);
        eprintln!("border {border}: {a:.3} / {b:.3}");
        assert!(a > 0.85 && b > 0.85, "border {border}: {a:.3} / {b:.3}");
        pages.push((png_mask(&dir.join("g.svg")), png_mask(&dir.join("t.svg"))));
    }
    let added = only_in(&pages[0].0, &pages[1].0);
    let (with, without) = (covered(&added, &pages[0].1), covered(&added, &pages[1].1));
    eprintln!(
        "the box's ink ({} px): {with:.3} on trazo's 4095 page, {without:.3} on its 15",
        added.len()
    );
    assert!(
        added.len() > 500 && with > 0.8 && without < 0.4,
        "{with:.3} / {without:.3}"
    );
}

/// `set format` prints tic labels with C's printf: trazo's formats against gnuplot 5.4's
/// printing of the same values (`print sprintf(…)`, C's printf as gnuplot's tic labels use it).
#[test]
fn tic_formats_print_as_gnuplots() {
    if !common::tool("gnuplot") {
        return;
    }
    let formats = [
        "%.1f", "%05.1f", "%+.2e", "%g", "%3.0f", "%.3g", "%-6.2f|", "$%.2f", "%x", "%.0f%%", "%E",
        "%G",
    ];
    let values = [-2.5, -0.001, 0.125, 3.0, 1500.0, 255.0, 1e-5, 123456789.0];
    let mut script = String::new();
    for format in formats {
        for v in values {
            script.push_str(&format!("print sprintf(\"{format}\", {v:e})\n"));
        }
    }
    let dir = common::scratch("gp-formats");
    std::fs::write(dir.join("f.gp"), script).unwrap();
    let out = Command::new("gnuplot")
        .current_dir(&dir)
        .arg("f.gp")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "gnuplot: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed = String::from_utf8_lossy(&out.stderr).to_string();
    let mut theirs = printed.lines();
    for format in formats {
        let f = trazo::plot::TicFormat::parse(format).unwrap();
        for v in values {
            let (ours, t) = (f.apply(v), theirs.next().unwrap_or_default());
            // gnuplot keeps the minus of a value that prints as zero ("-00.0"); trazo never
            // writes -0 ("000.0"): the same otherwise.
            let zero = |t: &str| t.chars().filter(char::is_ascii_digit).all(|c| c == '0');
            let bare = |t: &str| {
                let t = t.replacen('-', "", 1).replace(' ', "");
                t.trim_start_matches('0').to_string()
            };
            let same =
                t == ours || (t.contains('-') && zero(t) && zero(&ours) && bare(t) == bare(&ours));
            assert!(same, "{format} of {v}: trazo {ours:?}, gnuplot {t:?}");
        }
    }
}

/// `set xyplane at z` on a 3D page: the base plane at z = 0 cuts the box as gnuplot's does
/// (the page overlays gnuplot's), and z = −2 below the range −1…1 is gnuplot's default
/// ticslevel 0.5; the page of the default plane does not overlay gnuplot's z = 0 page.
#[test]
fn xyplane_at_overlays_gnuplots_pages() {
    if !common::pictures::gnuplot_and_rsvg() {
        return;
    }
    let surface = "set xrange [-3:3]\nset yrange [-3:3]\nsplot sin(x)*cos(y)\n";
    let mut pages = Vec::new();
    for at in ["0", "-2", "0.5"] {
        let script = format!("set xyplane at {at}\n{surface}");
        let (a, b, dir) = script_agreement(&format!("gp-xyplane-{at}"), &script);
        eprintln!("xyplane at {at}: {a:.3} / {b:.3}");
        assert!(a > 0.85 && b > 0.85, "xyplane at {at}: {a:.3} / {b:.3}");
        pages.push(dir);
    }
    let (.., default) = script_agreement("gp-xyplane-default", surface);
    let ours = coarse(&png_mask(&default.join("t.svg")), CELL);
    let theirs = coarse(&png_mask(&pages[0].join("g.svg")), CELL);
    let (a, b) = (
        common::ink_agreement(&ours, &theirs),
        common::ink_agreement(&theirs, &ours),
    );
    eprintln!("the default plane against gnuplot's z = 0 page: {a:.3} / {b:.3}");
    assert!(a.min(b) < 0.75, "{a:.3} / {b:.3}");
}

/// `set mapping spherical|cylindrical` (with `set angles degrees`): a sphere and a cylinder
/// from two- and three-column data overlay gnuplot's pages; the same data read as Cartesian do
/// not.
#[test]
fn mappings_overlay_gnuplots_pages() {
    if !common::pictures::gnuplot_and_rsvg() {
        return;
    }
    let mut sphere = String::from("$d << EOD\n");
    for lat in (-60..=60).step_by(30) {
        for lon in (0..=360).step_by(30) {
            sphere.push_str(&format!("{lon} {lat}\n"));
        }
        sphere.push('\n');
    }
    sphere.push_str("EOD\n");
    let mut cylinder = String::from("$d << EOD\n");
    for z in 0..=4 {
        for theta in (0..=360).step_by(30) {
            cylinder.push_str(&format!("{theta} {z} 2\n"));
        }
        cylinder.push('\n');
    }
    cylinder.push_str("EOD\n");
    let view = "set angles degrees\nset view equal xyz\nunset key\n";
    for (name, data, mapping) in [
        ("gp-mapping-spherical", &sphere, "spherical"),
        ("gp-mapping-cylindrical", &cylinder, "cylindrical"),
    ] {
        let script = format!("{data}{view}set mapping {mapping}\nsplot $d with lines\n");
        let (a, b, dir) = script_agreement(name, &script);
        eprintln!("{mapping}: {a:.3} / {b:.3}");
        assert!(a > 0.85 && b > 0.85, "{mapping}: {a:.3} / {b:.3}");
        if mapping == "cylindrical" {
            let plain = format!("{data}{view}splot $d with lines\n");
            let (.., flat) = script_agreement("gp-mapping-cartesian", &plain);
            let ours = coarse(&png_mask(&flat.join("t.svg")), CELL);
            let theirs = coarse(&png_mask(&dir.join("g.svg")), CELL);
            let a = common::ink_agreement(&ours, &theirs);
            assert!(a < 0.7, "Cartesian data on gnuplot's cylinder: {a:.3}");
        }
    }
}

/// `set logscale` on 3D pages: a log z (tics at the powers of ten) and log x and y (sampled
/// evenly in their logarithms) overlay gnuplot's pages; the same surface on linear axes does
/// not overlay gnuplot's log z page.
#[test]
fn log_axes_on_3d_pages_overlay_gnuplots() {
    if !common::pictures::gnuplot_and_rsvg() {
        return;
    }
    let log_z = "set logscale z\nsplot [-3:3] [-3:3] x**2*y**2 + 2\n";
    let (a, b, dir) = script_agreement("gp-log-3d-z", log_z);
    eprintln!("log z: {a:.3} / {b:.3}");
    assert!(a > 0.85 && b > 0.85, "log z: {a:.3} / {b:.3}");
    let (a, b, _) = script_agreement(
        "gp-log-3d-xy",
        "set logscale xy\nset zrange [0:10000]\nsplot [1:100] [1:100] x*y\n",
    );
    eprintln!("log x y: {a:.3} / {b:.3}");
    assert!(a > 0.85 && b > 0.85, "log x y: {a:.3} / {b:.3}");
    let (.., linear) = script_agreement("gp-log-3d-linear", "splot [-3:3] [-3:3] x**2*y**2 + 2\n");
    let ours = coarse(&png_mask(&linear.join("t.svg")), CELL);
    let theirs = coarse(&png_mask(&dir.join("g.svg")), CELL);
    let a = common::ink_agreement(&ours, &theirs);
    assert!(a < 0.75, "a linear z on gnuplot's log z page: {a:.3}");
}
