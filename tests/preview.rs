//! The HTML preview page (`-o .html`, `trazo preview`), looked at in headless Chromium: a layer
//! switched off changes the pixels where that layer is and nowhere else, the slider at 0 shows no
//! ink, the travel toggle changes the picture, and the page loads nothing from anywhere.

mod common;

use std::path::Path;
use std::process::{Command, Output};

fn trazo(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .output()
        .unwrap()
}

fn ok(args: &[&str]) -> Output {
    let out = trazo(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// 100 × 50 mm, two Inkscape layers far apart: a square (Left) and a circle (Right).
const TWO_LAYERS: &str = r##"<svg xmlns="http://www.w3.org/2000/svg"
  xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"
  width="100mm" height="50mm" viewBox="0 0 100 50">
  <g inkscape:groupmode="layer" id="l1" inkscape:label="Left">
    <rect x="10" y="10" width="20" height="20" fill="none" stroke="#000"/>
  </g>
  <g inkscape:groupmode="layer" id="l2" inkscape:label="Right">
    <circle cx="70" cy="25" r="10" fill="none" stroke="#c00"/>
  </g>
</svg>"##;

/// The drawing's pixels (the page is drawn 800 px wide: 8 px per mm, top-left corner at 0, 0).
const VIEW: (usize, usize) = (800, 400);
const PX_PER_MM: f64 = 8.0;

type Shot = (usize, usize, Vec<u8>);

/// Pixels of the drawing area that differ between two screenshots.
fn differing(a: &Shot, b: &Shot) -> Vec<(usize, usize)> {
    assert_eq!((a.0, a.1), (b.0, b.1));
    let mut out = Vec::new();
    for y in 0..VIEW.1 {
        for x in 0..VIEW.0 {
            let i = (y * a.0 + x) * 4;
            if a.2[i..i + 3] != b.2[i..i + 3] {
                out.push((x, y));
            }
        }
    }
    out
}

/// The box of an SVG-frame rectangle in mm (x0, y0, x1, y1), in pixels, grown by 3 px.
fn px_box(mm: (f64, f64, f64, f64)) -> (f64, f64, f64, f64) {
    let g = 3.0;
    (
        mm.0 * PX_PER_MM - g,
        mm.1 * PX_PER_MM - g,
        mm.2 * PX_PER_MM + g,
        mm.3 * PX_PER_MM + g,
    )
}

fn inside(p: (usize, usize), b: (f64, f64, f64, f64)) -> bool {
    let (x, y) = (p.0 as f64, p.1 as f64);
    x >= b.0 && x <= b.2 && y >= b.1 && y <= b.3
}

#[test]
fn preview_page_in_chromium_layers_travel_and_slider() {
    let dir = common::scratch("preview-chromium");
    let svg = dir.join("two.svg");
    std::fs::write(&svg, TWO_LAYERS).unwrap();
    let page = dir.join("two.html");
    ok(&["preview", s(&svg), "-o", s(&page)]);
    let text = std::fs::read_to_string(&page).unwrap();
    // Self-contained: the only URL is the SVG namespace; no src, href, url() or @import.
    for (i, _) in text.match_indices("http") {
        assert!(
            text[i..].starts_with("http://www.w3.org/2000/svg\""),
            "external URL: {}",
            &text[i..(i + 60).min(text.len())]
        );
    }
    for needle in ["src=", "href=", "url(", "@import", "//cdn", "https:"] {
        assert!(!text.contains(needle), "{needle} in the page");
    }
    // Deterministic bytes.
    let again = dir.join("again.html");
    ok(&["preview", s(&svg), "-o", s(&again)]);
    assert_eq!(std::fs::read(&again).unwrap(), text.as_bytes());

    let size = (1200, 600);
    let Some(all) = common::chromium_screenshot(&page, "layers=1,1&travel=0&upto=2", size) else {
        return;
    };
    let shot = |fragment: &str| common::chromium_screenshot(&page, fragment, size).unwrap();
    let left = px_box((10.0, 10.0, 30.0, 30.0));
    let right = px_box((60.0, 15.0, 80.0, 35.0));

    // Right off: the pixels change on the circle and nowhere else.
    let no_right = shot("layers=1,0&travel=0&upto=2");
    let d = differing(&all, &no_right);
    assert!(
        d.len() > 300,
        "the circle (~500 px of outline) vanished: {}",
        d.len()
    );
    assert!(
        d.iter().all(|&p| inside(p, right)),
        "outside the circle: {:?}",
        d.iter().find(|&&p| !inside(p, right))
    );
    // Left off: only on the square.
    let no_left = shot("layers=0,1&travel=0&upto=2");
    let d = differing(&all, &no_left);
    assert!(
        d.len() > 300,
        "the square (~640 px of outline): {}",
        d.len()
    );
    assert!(d.iter().all(|&p| inside(p, left)));
    // The slider at 1 draws the first stroke only (the square): the same as Right off.
    let one = shot("layers=1,1&travel=0&upto=1");
    assert!(
        differing(&one, &no_right).is_empty(),
        "upto=1 is the square alone"
    );
    // The slider at 0 draws no ink and no travel: the page is white inside its border.
    let none = shot("layers=1,1&travel=1&upto=0");
    for y in 3..VIEW.1 - 3 {
        for x in 3..VIEW.0 - 3 {
            let i = (y * none.0 + x) * 4;
            assert_eq!(
                &none.2[i..i + 3],
                &[255, 255, 255],
                "ink at {x},{y} with upto=0"
            );
        }
    }
    // Travel on: the pen-up moves appear (from the page origin at the bottom-left to the
    // square, and from the square to the circle), outside both shapes too.
    let travel = shot("layers=1,1&travel=1&upto=2");
    let d = differing(&all, &travel);
    assert!(d.len() > 100, "travel drawn: {}", d.len());
    assert!(d.iter().any(|&p| !inside(p, left) && !inside(p, right)));
    // The default state is everything on.
    let default = shot("");
    assert!(differing(&default, &travel).is_empty(), "default = all on");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn every_command_writes_html_and_preview_reads_every_plotter_format() {
    let dir = common::scratch("preview-every");
    let svg = dir.join("two.svg");
    std::fs::write(&svg, TWO_LAYERS).unwrap();
    let cube = common::fixture("cube.geo");
    let cases: Vec<Vec<&str>> = vec![
        vec!["render", s(&cube)],
        vec!["plot", "sin(x)"],
        vec!["splot", "x*y"],
        vec!["plotter", s(&svg)],
        vec!["gnuplot", "-e", "plot sin(x)"],
        vec!["sheet", s(&cube)],
    ];
    for (k, mut args) in cases.into_iter().enumerate() {
        let out = dir.join(format!("{k}.html"));
        let out_s = out.to_str().unwrap().to_string();
        args.extend(["-o", &out_s]);
        ok(&args);
        let page = std::fs::read_to_string(&out).unwrap();
        assert!(page.starts_with("<!DOCTYPE html>\n"), "{args:?}");
        assert!(
            page.contains("<path data-k=\"0\""),
            "{args:?}: strokes numbered"
        );
        assert!(page.contains("<table id=\"stats\">"), "{args:?}");
    }
    // The plotter formats read back: the same two layers and lengths in every preview.
    let mut pen_downs = Vec::new();
    for ext in ["hpgl", "gcode", "json", "svg"] {
        let file = dir.join(format!("plot.{ext}"));
        if ext != "svg" {
            ok(&[
                "plotter",
                s(&svg),
                "-o",
                s(&file),
                "--device",
                if ext == "gcode" {
                    "grbl-servo"
                } else {
                    "hp7475a"
                },
            ]);
        } else {
            std::fs::copy(&svg, &file).unwrap();
        }
        let page = dir.join(format!("plot-{ext}.html"));
        ok(&["preview", s(&file), "-o", s(&page)]);
        let text = std::fs::read_to_string(&page).unwrap();
        assert_eq!(
            text.matches("class=\"layer\"").count(),
            2,
            "{ext}: two layer toggles"
        );
        let row = text
            .lines()
            .find(|l| l.starts_with("<tr><th>pen-down</th>"))
            .unwrap();
        let mm: f64 = row
            .trim_start_matches("<tr><th>pen-down</th><td>")
            .split(' ')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        pen_downs.push((ext, mm));
    }
    // 80 mm of square and a circle of 62.8 mm; HPGL in the nominal 0.025 mm unit reads 0.5 %
    // long (hp7475a's unit is 0.02488 mm).
    for &(ext, mm) in &pen_downs {
        let expected = 80.0 + 2.0 * std::f64::consts::PI * 10.0;
        let tol = if ext == "hpgl" { 0.006 } else { 0.001 };
        assert!(
            (mm - expected).abs() < tol * expected,
            "{ext}: {mm} vs {expected}"
        );
    }
    // Bad input: a clear error, no page left behind.
    let bad = dir.join("bad.svg");
    std::fs::write(&bad, [0u8; 64]).unwrap();
    let out = trazo(&["preview", s(&bad)]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.svg:1:") && err.contains("NUL"), "{err}");
    assert!(!dir.join("bad.html").exists());
    let out = trazo(&["preview", s(&svg), "-o", s(&dir.join("x.pdf"))]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("expected a .html file"));
    std::fs::remove_dir_all(&dir).unwrap();
}
