//! `trazo plotter`: foreign SVG in, plots out — driven through the binary.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn trazo(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .output()
        .unwrap()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn fixture() -> PathBuf {
    common::fixture("plotter/inkscape-layers.svg")
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Total stroked length of a JSON drawing, per layer.
fn layer_lengths(v: &serde_json::Value) -> Vec<(String, u64, f64)> {
    v["layers"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| {
            let len: f64 = l["polylines"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| {
                    let pts: Vec<(f64, f64)> = p["points"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|q| (q[0].as_f64().unwrap(), q[1].as_f64().unwrap()))
                        .collect();
                    let mut len: f64 = pts
                        .windows(2)
                        .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
                        .sum();
                    if p["closed"].as_bool() == Some(true) {
                        let (a, b) = (pts[0], pts[pts.len() - 1]);
                        len += (a.0 - b.0).hypot(a.1 - b.1);
                    }
                    len
                })
                .sum();
            (
                l["name"].as_str().unwrap().to_string(),
                l["pen"]["number"].as_u64().unwrap(),
                len,
            )
        })
        .collect()
}

#[test]
fn inkscape_file_keeps_true_size_layers_and_ink() {
    let dir = common::scratch("plotter-layers");
    let out = dir.join("plot.json");
    // A fine tolerance and no plotter stage (which may drop vertices within its own 0.01 mm).
    let run = trazo(&[
        "plotter",
        s(&fixture()),
        "-o",
        s(&out),
        "--tolerance",
        "0.001",
        "--no-optimize",
        "--precision",
        "6",
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        err.contains("1 filled shape(s) without a stroke skipped"),
        "{err}"
    );
    let v = json(&out);
    assert_eq!(v["page"]["width"].as_f64(), Some(150.0));
    assert_eq!(v["page"]["height"].as_f64(), Some(100.0));
    let layers = layer_lengths(&v);
    assert_eq!(layers.len(), 2, "{layers:?}");
    assert_eq!((layers[0].0.as_str(), layers[0].1), ("Frame", 1));
    assert_eq!((layers[1].0.as_str(), layers[1].1), ("Hatch", 2));
    // Hatch: five 40 mm lines. Frame: rounded rectangle, circle r = 25, four petals.
    assert!((layers[1].2 - 200.0).abs() < 1e-3, "{layers:?}");
    let rect = 2.0 * (130.0 + 80.0) + 10.0 * std::f64::consts::PI;
    let circle = 50.0 * std::f64::consts::PI;
    // One petal: two cubic arcs; its length from a fine independent sampling.
    let cubic = |p: [(f64, f64); 4]| {
        let at = |t: f64| {
            let u = 1.0 - t;
            let c = [u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t];
            (
                (0..4).map(|i| c[i] * p[i].0).sum::<f64>(),
                (0..4).map(|i| c[i] * p[i].1).sum::<f64>(),
            )
        };
        (0..100_000)
            .map(|i| {
                let (a, b) = (at(i as f64 / 1e5), at((i + 1) as f64 / 1e5));
                (b.0 - a.0).hypot(b.1 - a.1)
            })
            .sum::<f64>()
    };
    let petal = 2.0 * cubic([(0.0, 0.0), (5.0, -10.0), (15.0, -10.0), (20.0, 0.0)]);
    let expected = rect + circle + 4.0 * petal;
    // Chords of sagitta ≤ 0.001 mm shorten the circle (r 25) and corners (r 5) by < 0.005 mm,
    // usvg's arc-to-cubic step (< 2.8e-4 × r in radius) by < 0.05 mm.
    assert!(
        (layers[0].2 - expected).abs() < 0.05,
        "frame {} vs {expected}",
        layers[0].2
    );
    // The default run (tolerance 0.01 mm, plotter stage on) stays within 0.01 %.
    let run = trazo(&["plotter", s(&fixture()), "-o", s(&out)]);
    assert!(run.status.success());
    let default = layer_lengths(&json(&out));
    assert!(
        (default[0].2 - expected).abs() < 1e-4 * expected,
        "{default:?}"
    );
}

#[test]
fn hpgl_plot_is_valid_and_pens_follow_layers() {
    let dir = common::scratch("plotter-hpgl");
    let out = dir.join("plot.hpgl");
    let run = trazo(&["plotter", s(&fixture()), "-o", s(&out), "--pen", "Hatch=3"]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let text = std::fs::read_to_string(&out).unwrap();
    let pens: Vec<&str> = text.lines().filter(|l| l.starts_with("SP")).collect();
    assert_eq!(pens, vec!["SP1;", "SP3;", "SP0;"]);
    common::check_hpgl(&out);
    let svg = dir.join("plot.svg");
    let run = trazo(&[
        "plotter",
        s(&fixture()),
        "-o",
        s(&svg),
        "--layers",
        "by-color",
    ]);
    assert!(run.status.success());
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("#000000") && text.contains("#1e46c8"));
    common::check_svg(&svg);
}

#[test]
fn page_layout_options() {
    let dir = common::scratch("plotter-layout");
    let out = dir.join("fit.json");
    let run = trazo(&[
        "plotter",
        s(&fixture()),
        "-o",
        s(&out),
        "--page",
        "A4",
        "--landscape",
        "--fit",
        "--margin",
        "20",
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let v = json(&out);
    assert_eq!(v["page"]["width"].as_f64(), Some(297.0));
    // The ink (the 140 × 90 mm frame) scaled into the 257 × 170 mm box: 257 / 140 binds.
    let hatch = layer_lengths(&v)[1].2;
    assert!((hatch - 200.0 * 257.0 / 140.0).abs() < 0.01, "{hatch}");
    let rotated = dir.join("rot.json");
    let run = trazo(&[
        "plotter",
        s(&fixture()),
        "-o",
        s(&rotated),
        "--rotate",
        "90",
        "--scale",
        "0.5",
    ]);
    assert!(run.status.success());
    let v = json(&rotated);
    assert_eq!(v["page"]["width"].as_f64(), Some(50.0));
    assert_eq!(v["page"]["height"].as_f64(), Some(75.0));
}

#[test]
fn ink_outside_the_page_is_clipped_with_a_warning() {
    let dir = common::scratch("plotter-clip");
    let out = dir.join("small.json");
    let run = trazo(&["plotter", s(&fixture()), "-o", s(&out), "--page", "100x100"]);
    assert!(run.status.success());
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        err.contains("mm of ink outside the 100 × 100 mm page was clipped"),
        "{err}"
    );
}

#[test]
fn several_files_are_several_layers() {
    let dir = common::scratch("plotter-several");
    let second = dir.join("second.svg");
    std::fs::write(
        &second,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="200mm" height="50mm" viewBox="0 0 200 50">
        <path d="M 10 10 H 190" stroke="red"/></svg>"#,
    )
    .unwrap();
    let out = dir.join("both.json");
    let run = trazo(&["plotter", s(&fixture()), s(&second), "-o", s(&out)]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let v = json(&out);
    assert_eq!(v["page"]["width"].as_f64(), Some(200.0));
    let layers = layer_lengths(&v);
    let names: Vec<_> = layers.iter().map(|l| (l.0.as_str(), l.1)).collect();
    assert_eq!(names, vec![("inkscape-layers", 1), ("second", 2)]);
    assert!((layers[1].2 - 180.0).abs() < 1e-6);
}

#[test]
fn bad_input_is_one_line_nonzero_and_writes_nothing() {
    let dir = common::scratch("plotter-bad");
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "broken.svg",
            "<svg xmlns=\"http://www.w3.org/2000/svg\">\n<line x1=\"0\" \n<g/></svg>".into(),
            "broken.svg:3: column 1: malformed XML",
        ),
        (
            "off.svg",
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="10mm" height="10mm" viewBox="0 0 10 10"><line x1="20" y1="1" x2="30" y2="1" stroke="black"/></svg>"#.into(),
            "entirely off the 10 × 10 mm page",
        ),
        (
            "fills.svg",
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="10mm" height="10mm"><rect width="5" height="5"/></svg>"#.into(),
            "nothing to plot",
        ),
        (
            "zero.svg",
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="0" height="10"><line x2="5" stroke="black"/></svg>"#.into(),
            "not a usable SVG document",
        ),
    ];
    for (name, text, expected) in cases {
        let input = dir.join(name);
        std::fs::write(&input, text).unwrap();
        let out = dir.join(format!("{name}.hpgl"));
        let run = trazo(&["plotter", s(&input), "-o", s(&out)]);
        let err = String::from_utf8_lossy(&run.stderr);
        assert!(!run.status.success(), "{name} accepted");
        assert!(err.contains(expected), "{name}: {err}");
        assert_eq!(
            err.trim_end()
                .lines()
                .last()
                .map(|l| l.starts_with("trazo: ")),
            Some(true)
        );
        assert!(!out.exists(), "{name}: output written");
    }
    let input = dir.join("ok.svg");
    std::fs::write(
        &input,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="10mm" height="10mm"><line x2="5" stroke="black"/></svg>"#,
    )
    .unwrap();
    for bad in [
        vec!["--page", "0x10"],
        vec!["--tolerance", "0"],
        vec!["--scale", "-1"],
        vec!["--pen", "nolayer=2"],
        vec!["--pen", "ok=0"],
    ] {
        let out = dir.join("bad-option.svg");
        let mut args = vec!["plotter", s(&input), "-o", s(&out)];
        args.extend(&bad);
        let run = trazo(&args);
        assert!(!run.status.success(), "{bad:?} accepted");
        assert!(!out.exists());
    }
}

/// External references are never read: an `<image>` and a `<use>` naming a FIFO would block
/// the reader forever if it opened them.
#[test]
fn external_references_are_never_opened() {
    let dir = common::scratch("plotter-external");
    let fifo = dir.join("trap");
    let made = Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        assert!(std::env::var_os("CI").is_none(), "mkfifo is needed");
        return;
    }
    let input = dir.join("refs.svg");
    std::fs::write(
        &input,
        format!(
            r#"<?xml version="1.0"?>
<!DOCTYPE svg [ <!ENTITY ext SYSTEM "{f}"> ]>
<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="10mm" height="10mm">
<style>@import url("{f}");</style>
<image xlink:href="{f}" width="5" height="5"/>
<image href="file://{f}" width="5" height="5"/>
<use xlink:href="{f}#a"/>
<line x2="5" stroke="black"/></svg>"#,
            f = fifo.display()
        ),
    )
    .unwrap();
    let out = dir.join("refs.json");
    let mut child = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(["plotter", s(&input), "-o", s(&out)])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            use std::io::Read;
            child
                .stderr
                .take()
                .unwrap()
                .read_to_string(&mut err)
                .unwrap();
            assert!(status.success(), "{err}");
            assert!(err.contains("2 raster image(s) not drawn"), "{err}");
            break;
        }
        if started.elapsed().as_secs() > 30 {
            child.kill().unwrap();
            panic!("the reader blocked on an external reference");
        }
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
}

/// The pen-up travel after the plotter stage, from its report on standard error.
fn pen_up_after(stderr: &str) -> (usize, f64) {
    let line = stderr
        .lines()
        .find(|l| l.contains("plotter stage"))
        .unwrap_or_else(|| panic!("no stage report: {stderr}"));
    let paths = line.split(" → ").nth(1).unwrap().split(' ').next().unwrap();
    let travel = line.rsplit(" → ").next().unwrap().trim_end_matches(" mm");
    (paths.parse().unwrap(), travel.parse().unwrap())
}

/// A deterministic generator, so the inputs are the same on every run.
fn lcg(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*state >> 11) as f64 / (1u64 << 53) as f64
}

#[test]
fn improved_order_beats_greedy_by_15_percent_and_grids_join_to_their_minimum() {
    let dir = common::scratch("plotter-order");
    let mut state = 42u64;
    let mut svg = String::from(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="210mm" height="297mm" viewBox="0 0 210 297"><g stroke="black">"#,
    );
    for _ in 0..5000 {
        let (x, y) = (
            10.0 + 190.0 * lcg(&mut state),
            10.0 + 277.0 * lcg(&mut state),
        );
        let (len, a) = (
            1.0 + 4.0 * lcg(&mut state),
            std::f64::consts::TAU * lcg(&mut state),
        );
        svg.push_str(&format!(
            r#"<line x1="{x:.4}" y1="{y:.4}" x2="{:.4}" y2="{:.4}"/>"#,
            x + len * a.cos(),
            y + len * a.sin()
        ));
    }
    svg.push_str("</g></svg>");
    let input = dir.join("random.svg");
    std::fs::write(&input, &svg).unwrap();
    let out = dir.join("o.json");
    let greedy = trazo(&["plotter", s(&input), "-o", s(&out), "--greedy-order"]);
    let better = trazo(&["plotter", s(&input), "-o", s(&out)]);
    let (_, g) = pen_up_after(&String::from_utf8_lossy(&greedy.stderr));
    let (_, b) = pen_up_after(&String::from_utf8_lossy(&better.stderr));
    assert!(b <= 0.85 * g, "pen-up {b} mm vs greedy {g} mm");

    // A shuffled 60 × 60 grid of unit segments, each in a random direction: the minimum path
    // count is 4 × 58 / 2 = 116 (one path end at each odd-degree border point).
    let mut segs = Vec::new();
    for i in 0..60 {
        for j in 0..59 {
            segs.push(((j, i), (j + 1, i)));
            segs.push(((i, j), (i, j + 1)));
        }
    }
    for k in (1..segs.len()).rev() {
        let r = (lcg(&mut state) * (k + 1) as f64) as usize;
        segs.swap(k, r.min(k));
    }
    let mut svg = String::from(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="80mm" height="80mm" viewBox="0 0 80 80"><g stroke="black">"#,
    );
    for (a, b) in segs {
        let (a, b) = if lcg(&mut state) < 0.5 {
            (a, b)
        } else {
            (b, a)
        };
        svg.push_str(&format!(
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}"/>"#,
            a.0 + 10,
            a.1 + 10,
            b.0 + 10,
            b.1 + 10
        ));
    }
    svg.push_str("</g></svg>");
    let input = dir.join("grid.svg");
    std::fs::write(&input, &svg).unwrap();
    let run = trazo(&["plotter", s(&input), "-o", s(&out)]);
    let (paths, _) = pen_up_after(&String::from_utf8_lossy(&run.stderr));
    assert!(paths as f64 <= 1.05 * 116.0, "{paths} paths");
}

/// Text becomes the outlines of its glyphs when a system font is found (`.ci/run` installs
/// DejaVu); without one it is counted in a note.
#[test]
fn text_is_drawn_as_glyph_outlines() {
    let dir = common::scratch("plotter-text");
    let input = dir.join("text.svg");
    std::fs::write(
        &input,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="30mm" viewBox="0 0 100 30">
        <text x="5" y="20" font-family="DejaVu Sans" font-size="12">trazo</text></svg>"#,
    )
    .unwrap();
    let out = dir.join("text.json");
    let run = trazo(&["plotter", s(&input), "-o", s(&out)]);
    let err = String::from_utf8_lossy(&run.stderr);
    if err.contains("no font found") {
        assert!(
            std::env::var_os("CI").is_none(),
            "a font is required under CI: {err}"
        );
        assert!(
            !run.status.success() && err.contains("1 text element(s) not drawn"),
            "{err}"
        );
        return;
    }
    assert!(run.status.success(), "{err}");
    let v = json(&out);
    let layers = layer_lengths(&v);
    // Five glyphs of 12 user units (mm) in height: a few hundred mm of outline, inside the text's box.
    assert!(layers[0].2 > 100.0 && layers[0].2 < 1000.0, "{layers:?}");
    let paths = v["layers"][0]["polylines"].as_array().unwrap();
    assert!(
        paths.len() >= 5,
        "one outline or more per glyph: {}",
        paths.len()
    );
    for p in paths {
        for q in p["points"].as_array().unwrap() {
            let (x, y) = (q[0].as_f64().unwrap(), q[1].as_f64().unwrap());
            assert!(
                (4.0..60.0).contains(&x) && (7.0..24.0).contains(&y),
                "({x}, {y})"
            );
        }
    }
}
