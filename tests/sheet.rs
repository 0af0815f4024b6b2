//! Drawing sheets and true scale, through the `trazo` binary: lengths measured on paper in every
//! format (SVG path data, PDF through mutool, HPGL plotter units, DXF through ezdxf), first- and
//! third-angle placement, the title block read back, DXF validity, the too-big error and every
//! bad input of issue 13; and the bracket's views against the brute-force hidden-line oracle.

mod common;

use common::{
    check_hpgl, check_pdf, check_svg, ezdxf, fixture, golden, python, scratch, svg_layer_box, tool,
};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn trazo(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .output()
        .unwrap()
}

fn run_ok(args: &[&str]) -> String {
    let out = trazo(args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "trazo {args:?}: {err}");
    err
}

/// A .geo cube of edge `edge` with a corner at the origin.
fn cube(dir: &Path, edge: f64) -> PathBuf {
    let path = dir.join(format!("cube{edge}.geo"));
    let e = edge;
    let text = format!(
        "8 6 24\n0 0 0\n{e} 0 0\n{e} {e} 0\n0 {e} 0\n0 0 {e}\n{e} 0 {e}\n{e} {e} {e}\n0 {e} {e}\n\
         4 1 2 3 4\n4 8 7 6 5\n4 1 5 6 2\n4 2 6 7 3\n4 3 7 8 4\n4 4 8 5 1\n"
    );
    std::fs::write(&path, text).unwrap();
    path
}

type Box2 = ((f64, f64), (f64, f64));

fn box_of(points: impl IntoIterator<Item = (f64, f64)>) -> Box2 {
    points.into_iter().fold(
        ((f64::MAX, f64::MAX), (f64::MIN, f64::MIN)),
        |((x0, y0), (x1, y1)), (x, y)| ((x0.min(x), y0.min(y)), (x1.max(x), y1.max(y))),
    )
}

fn size(b: Box2) -> (f64, f64) {
    (b.1 .0 - b.0 .0, b.1 .1 - b.0 .1)
}

/// The visible layer's box in an SVG, from its path data (mm).
fn svg_visible_box(path: &Path) -> Box2 {
    svg_layer_box(path, "visible")
}

/// The visible layer's box in a PDF, read by `mutool draw -F trace` (points, converted to mm).
fn pdf_visible_box(path: &Path) -> Option<Box2> {
    if !tool("mutool") {
        return None;
    }
    let out = Command::new("mutool")
        .args(["draw", "-q", "-F", "trace", "-o", "-"])
        .arg(path)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    let start = text
        .find("<layer name=\"visible\"/>")
        .expect("a visible layer");
    let layer = &text[start..start + text[start..].find("<end_layer/>").unwrap()];
    let attr = |line: &str, name: &str| -> f64 {
        let key = format!("{name}=\"");
        let at = line.find(&key).unwrap() + key.len();
        line[at..at + line[at..].find('"').unwrap()]
            .parse()
            .unwrap()
    };
    let pt = 25.4 / 72.0;
    let points = layer
        .lines()
        .filter(|l| l.contains("<moveto") || l.contains("<lineto"))
        .map(|l| (attr(l, "x") * pt, attr(l, "y") * pt));
    Some(box_of(points))
}

/// The box (plotter units) of what pen `pen` draws in an HPGL file.
fn hpgl_pen_box(path: &Path, pen: u32) -> Box2 {
    let text = std::fs::read_to_string(path).unwrap();
    let mut current = 0;
    let mut last_up: Option<(f64, f64)> = None;
    let mut points = Vec::new();
    for cmd in text.split(';').map(str::trim) {
        let (name, args) = cmd.split_at(cmd.len().min(2));
        let coordinates = if matches!(name, "PU" | "PD") {
            args
        } else {
            ""
        };
        let pairs: Vec<(f64, f64)> = coordinates
            .split(',')
            .filter(|t| !t.is_empty())
            .map(|t| t.parse::<f64>().unwrap())
            .collect::<Vec<_>>()
            .chunks(2)
            .map(|p| (p[0], p[1]))
            .collect();
        match name {
            "SP" => current = args.parse().unwrap_or(0),
            "PU" => last_up = pairs.last().copied(),
            "PD" if current == pen => {
                points.extend(last_up.take());
                points.extend(pairs.iter().copied());
                last_up = pairs.last().copied();
            }
            "PD" => last_up = pairs.last().copied(),
            _ => {}
        }
    }
    assert!(
        !points.is_empty(),
        "pen {pen} draws nothing in {}",
        path.display()
    );
    box_of(points)
}

const DXF_LAYER_BOX: &str = r#"
import sys, ezdxf
doc = ezdxf.readfile(sys.argv[1])
assert not doc.audit().has_errors
pts = [p for e in doc.modelspace().query('LWPOLYLINE[layer=="visible"]') for p in e.get_points('xy')]
print(min(p[0] for p in pts), min(p[1] for p in pts), max(p[0] for p in pts), max(p[1] for p in pts))
"#;

fn dxf_visible_box(path: &Path) -> Option<Box2> {
    if !ezdxf() {
        return None;
    }
    let out = python(DXF_LAYER_BOX, &[path]);
    let v: Vec<f64> = out.split_whitespace().map(|t| t.parse().unwrap()).collect();
    Some(((v[0], v[1]), (v[2], v[3])))
}

/// Checks that the visible lines of the drawing made by `args` (plus `-o FILE`) measure
/// `expected` mm (as a sorted pair, since a plotter may turn the page) in every format.
fn assert_measures(dir: &Path, name: &str, args: &[&str], expected: (f64, f64)) {
    let sorted = |(a, b): (f64, f64)| if a <= b { (a, b) } else { (b, a) };
    let want = sorted(expected);
    let close = |got: (f64, f64), tol: f64, what: &str| {
        let got = sorted(got);
        assert!(
            (got.0 - want.0).abs() <= tol && (got.1 - want.1).abs() <= tol,
            "{name} {what}: measured {got:?}, expected {want:?}"
        );
    };
    let out = |ext: &str| dir.join(format!("{name}.{ext}"));
    let with = |extra: &[&str], file: &Path| {
        let mut a: Vec<&str> = args.to_vec();
        a.extend_from_slice(extra);
        a.push("-o");
        a.push(file.to_str().unwrap());
        run_ok(&a);
    };
    let svg = out("svg");
    with(&[], &svg);
    check_svg(&svg);
    close(size(svg_visible_box(&svg)), 1e-3, "SVG path data (mm)");
    let pdf = out("pdf");
    with(&[], &pdf);
    check_pdf(&pdf);
    if let Some(b) = pdf_visible_box(&pdf) {
        // mutool prints 5 significant decimals of points.
        close(size(b), 2e-4, "PDF through mutool (pt → mm)");
    }
    // HP 7550A: 0.025 mm a unit, hp2xx's 40 units per mm, so the count is exact.
    let hpgl = out("hpgl");
    with(&["--device", "hp7550a", "--paper", "A3"], &hpgl);
    check_hpgl(&hpgl);
    let units = size(hpgl_pen_box(&hpgl, 1));
    close(
        (units.0 * 0.025, units.1 * 0.025),
        0.025 + 1e-9,
        "HPGL hp7550a units",
    );
    // HP 7475A: 0.02488 mm a unit (not the nominal 0.025): still true within one unit.
    with(&["--device", "hp7475a", "--paper", "A3"], &hpgl);
    let units = size(hpgl_pen_box(&hpgl, 1));
    close(
        (units.0 * 0.02488, units.1 * 0.02488),
        0.02488 + 1e-9,
        "HPGL hp7475a units",
    );
    let dxf = out("dxf");
    with(&[], &dxf);
    if let Some(b) = dxf_visible_box(&dxf) {
        close(size(b), 1e-4, "DXF through ezdxf");
    }
}

#[test]
fn a_100_mm_cube_measures_true_on_paper_in_every_format() {
    let dir = scratch("sheet-cube");
    let model = cube(&dir, 100.0);
    let m = model.to_str().unwrap();
    for (scale, mm) in [("1:1", 100.0), ("1:2", 50.0)] {
        let render = [
            "render", m, "--view", "front", "--scale", scale, "--page", "A3",
        ];
        assert_measures(&dir, &format!("render-{}", &scale[2..]), &render, (mm, mm));
        let sheet = [
            "sheet",
            m,
            "--views",
            "front",
            "--scale",
            scale,
            "--date",
            "2026-12-16",
        ];
        assert_measures(&dir, &format!("sheet-{}", &scale[2..]), &sheet, (mm, mm));
    }
    // Filled (painted) output at a true scale too.
    let filled = dir.join("filled.svg");
    run_ok(&[
        "render",
        m,
        "--view",
        "isometric",
        "--fill",
        "--scale",
        "1:2",
        "-o",
        filled.to_str().unwrap(),
    ]);
    let (w, h) = size(svg_visible_box(&filled));
    // The isometric projection of a cube of edge a is a hexagon √2 a wide and 2 √(2/3) a tall.
    let (iso_w, iso_h) = (50.0 * 2f64.sqrt(), 50.0 * 2.0 * (2.0f64 / 3.0).sqrt());
    assert!(
        (w - iso_w).abs() < 2e-3 && (h - iso_h).abs() < 2e-3,
        "filled: {w} × {h}"
    );
    // Model units: the same cube read in cm is ten times larger.
    let cm = [
        "render", m, "--view", "top", "--scale", "1:20", "--units", "cm", "--page", "A3",
    ];
    assert_measures(&dir, "render-cm", &cm, (50.0, 50.0));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_bracket_measures_true_at_1_1_and_1_2() {
    // bracket.geo is 5 × 3 × 4 units: in cm, its front view is 50 × 40 mm, its plan 50 × 30 mm.
    let dir = scratch("sheet-bracket");
    let model = fixture("bracket.geo");
    let m = model.to_str().unwrap();
    for (scale, f) in [("1:1", 1.0), ("1:2", 0.5)] {
        for (view, w, h) in [
            ("front", 50.0, 40.0),
            ("top", 50.0, 30.0),
            ("left", 30.0, 40.0),
        ] {
            let sheet = [
                "sheet",
                m,
                "--units",
                "cm",
                "--views",
                view,
                "--scale",
                scale,
                "--date",
                "2026-12-16",
            ];
            assert_measures(
                &dir,
                &format!("{view}-{}", &scale[2..]),
                &sheet,
                (w * f, h * f),
            );
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The drawing of a JSON output.
fn json_drawing(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn layer_polylines(d: &serde_json::Value, name: &str) -> Vec<Vec<(f64, f64)>> {
    let layer = d["layers"]
        .as_array()
        .unwrap()
        .iter()
        .find(|l| l["name"] == name)
        .unwrap_or_else(|| panic!("no layer {name}"));
    layer["polylines"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            p["points"]
                .as_array()
                .unwrap()
                .iter()
                .map(|q| (q[0].as_f64().unwrap(), q[1].as_f64().unwrap()))
                .collect()
        })
        .collect()
}

/// The boxes of the groups of polylines that are separated by empty bands (one per view).
fn view_boxes(lines: &[Vec<(f64, f64)>]) -> Vec<Box2> {
    let mut boxes: Vec<Box2> = lines.iter().map(|l| box_of(l.iter().copied())).collect();
    // Merge overlapping boxes until none overlap (views are at least 10 mm apart).
    loop {
        let mut merged = false;
        'outer: for i in 0..boxes.len() {
            for j in i + 1..boxes.len() {
                let (a, b) = (boxes[i], boxes[j]);
                let apart = a.1 .0 + 1.0 < b.0 .0
                    || b.1 .0 + 1.0 < a.0 .0
                    || a.1 .1 + 1.0 < b.0 .1
                    || b.1 .1 + 1.0 < a.0 .1;
                if !apart {
                    boxes[i] = box_of([a.0, a.1, b.0, b.1]);
                    boxes.remove(j);
                    merged = true;
                    break 'outer;
                }
            }
        }
        if !merged {
            return boxes;
        }
    }
}

#[test]
fn first_and_third_angle_place_the_views() {
    let dir = scratch("sheet-method");
    let model = fixture("bracket.geo");
    let m = model.to_str().unwrap();
    for method in ["first", "third"] {
        let out = dir.join(format!("{method}.json"));
        run_ok(&[
            "sheet",
            m,
            "--views",
            "front,top,left",
            "--method",
            method,
            "--scale",
            "5:1",
            "--page",
            "A3",
            "--date",
            "2026-12-16",
            "-o",
            out.to_str().unwrap(),
        ]);
        let boxes = view_boxes(&layer_polylines(&json_drawing(&out), "visible"));
        assert_eq!(boxes.len(), 3, "{method}: three separate views: {boxes:?}");
        // At 5:1 the bracket (5 × 3 × 4 mm) is front 25 × 20, top 25 × 15, left 15 × 20 mm.
        let find = |w: f64, h: f64| {
            *boxes
                .iter()
                .find(|b| {
                    let (bw, bh) = size(**b);
                    (bw - w).abs() < 1e-6 && (bh - h).abs() < 1e-6
                })
                .unwrap_or_else(|| panic!("{method}: no {w} × {h} view in {boxes:?}"))
        };
        let (front, top, left) = (find(25.0, 20.0), find(25.0, 15.0), find(15.0, 20.0));
        // Front and top share vertical projection lines, front and side horizontal ones.
        assert!((front.0 .0 - top.0 .0).abs() < 1e-9 && (front.1 .0 - top.1 .0).abs() < 1e-9);
        assert!((front.0 .1 - left.0 .1).abs() < 1e-9 && (front.1 .1 - left.1 .1).abs() < 1e-9);
        if method == "first" {
            assert!(
                top.1 .1 < front.0 .1,
                "first angle: the top view below the front"
            );
            assert!(
                left.0 .0 > front.1 .0,
                "first angle: the left view right of the front"
            );
        } else {
            assert!(
                top.0 .1 > front.1 .1,
                "third angle: the top view above the front"
            );
            assert!(
                left.1 .0 < front.0 .0,
                "third angle: the left view left of the front"
            );
        }
        // Evenly spaced: the gap between front and top equals the gap above the upper view,
        // measured inside the drawing area (frame top at 287 mm on A3 landscape).
        let (upper, lower) = if method == "first" {
            (front, top)
        } else {
            (top, front)
        };
        let between = upper.0 .1 - lower.1 .1;
        let above = 287.0 - upper.1 .1;
        assert!(
            (between - above).abs() < 2e-3,
            "{method}: gaps {between} and {above}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_title_block_reads_back_and_shows_in_the_png() {
    let dir = scratch("sheet-title");
    let model = fixture("bracket.geo");
    let out = dir.join("sheet.json");
    let title = "Dibujo en Ingeniería";
    let args = |file: &Path| -> Vec<String> {
        [
            "sheet",
            model.to_str().unwrap(),
            "--page",
            "A4",
            "--title",
            title,
            "--number",
            "DI-0013",
            "--author",
            "Ñ. Muñoz",
            "--date",
            "2026-12-16",
            "--sheet-number",
            "2/3",
            "-o",
            file.to_str().unwrap(),
        ]
        .iter()
        .map(|s| s.to_string())
        .collect()
    };
    let a = args(&out);
    run_ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let d = json_drawing(&out);
    let title_lines = layer_polylines(&d, "title");
    // A4 portrait: frame 20..200 × 10..287; the block is 180 × 36 in its lower-right corner.
    let (x0, y0) = (200.0 - 180.0, 10.0);
    let strokes_in = |lo: (f64, f64), hi: (f64, f64)| -> Box2 {
        let inside: Vec<(f64, f64)> = title_lines
            .iter()
            .filter(|l| {
                l.iter().all(|p| {
                    p.0 > lo.0 + 0.1 && p.0 < hi.0 - 0.1 && p.1 > lo.1 + 0.1 && p.1 < hi.1 - 0.1
                })
            })
            .flatten()
            .copied()
            .collect();
        assert!(!inside.is_empty(), "nothing lettered in {lo:?}..{hi:?}");
        box_of(inside)
    };
    let font = trazo::text::StrokeFont::roman_simplex();
    // The title row: 14 mm tall above the 12 mm number row; the value sits on a baseline 1.5 mm
    // up, 7 mm capitals, and its width is the font's advance less the side bearings.
    let t = strokes_in((x0, y0 + 12.0), (x0 + 140.0, y0 + 26.0 - 3.0));
    assert!(
        (t.0 .1 - (y0 + 12.0 + 1.5)).abs() < 1.6,
        "baseline (descender of j): {t:?}"
    );
    assert!(
        t.1 .1 >= y0 + 12.0 + 1.5 + 7.0 - 1e-6,
        "7 mm capitals and the accent: {t:?}"
    );
    let advance = font.width(title, 7.0);
    assert!(
        size(t).0 > advance - 3.0 && size(t).0 <= advance,
        "{t:?} vs advance {advance}"
    );
    // The number and sheet fields.
    let n = strokes_in((x0, y0), (x0 + 140.0, y0 + 12.0 - 2.6));
    assert!((size(n).1 - 5.0).abs() < 1e-6, "5 mm number: {n:?}");
    let s = strokes_in((x0 + 140.0, y0), (x0 + 180.0, y0 + 12.0 - 2.6));
    assert!(
        (size(s).0 - (font.width("2/3", 3.5) - 0.0)).abs() < 2.0,
        "sheet 2/3: {s:?}"
    );
    // The projection symbol (first angle: circles right of the cone) in its cell.
    let sym = strokes_in((x0 + 140.0, y0 + 12.0), (x0 + 180.0, y0 + 26.0));
    assert!(
        (size(sym).1 - 8.0).abs() < 1e-3 && (size(sym).0 - 20.0).abs() < 1e-3,
        "{sym:?}"
    );
    // Looked at: the PNG has ink in the title cell and none over the frame's outside.
    let png = dir.join("sheet.png");
    let a = args(&png);
    run_ok(&a.iter().map(String::as_str).collect::<Vec<_>>());
    let mask = common::ink_mask(&std::fs::read(&png).unwrap());
    let (w, h, ink) = &mask;
    let px = |mm: f64| (mm / 25.4 * 96.0) as usize;
    let ink_in = |x_mm: (f64, f64), y_mm: (f64, f64)| {
        let (ya, yb) = (h - px(y_mm.1), h - px(y_mm.0));
        (px(x_mm.0)..px(x_mm.1)).any(|x| (ya..yb).any(|y| ink[y * w + x]))
    };
    assert!(
        ink_in((x0 + 3.0, x0 + 100.0), (y0 + 14.0, y0 + 24.0)),
        "the title is drawn"
    );
    assert!(
        !ink_in((1.0, 15.0), (20.0, 140.0)),
        "nothing in the filing margin but the mark"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_model_too_big_for_the_sheet_names_the_largest_scale_that_fits() {
    let dir = scratch("sheet-big");
    let model = cube(&dir, 400.0);
    let m = model.to_str().unwrap();
    let out = dir.join("big.svg");
    let o = out.to_str().unwrap();
    let r = trazo(&["sheet", m, "--page", "A4", "--scale", "1:1", "-o", o]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(!r.status.success() && !out.exists(), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("cube400.geo") && err.contains("at 1:1 the drawing needs"),
        "{err}"
    );
    let suggested = err
        .split("the largest standard scale that fits is ")
        .nth(1)
        .unwrap_or_else(|| panic!("{err}"))
        .trim();
    run_ok(&[
        "sheet",
        m,
        "--page",
        "A4",
        "--scale",
        suggested,
        "--date",
        "2026-12-16",
        "-o",
        o,
    ]);
    assert!(out.exists());
    // The next larger standard scale does not fit; auto picks the suggested one.
    let series = ["1:10", "1:5", "1:2", "1:1"];
    let next = series[series.iter().position(|s| *s == suggested).unwrap() + 1];
    assert!(
        !trazo(&["sheet", m, "--page", "A4", "--scale", next, "-o", o])
            .status
            .success()
    );
    let json = dir.join("auto.json");
    run_ok(&[
        "sheet",
        m,
        "--page",
        "A4",
        "--date",
        "2026-12-16",
        "-o",
        json.to_str().unwrap(),
    ]);
    // Auto chose the suggested scale: the front view (the lowest-left group) is 400 mm × ratio.
    let ratio = 1.0 / suggested[2..].parse::<f64>().unwrap();
    let boxes = view_boxes(&layer_polylines(&json_drawing(&json), "visible"));
    assert!(
        boxes
            .iter()
            .any(|b| (size(*b).0 - 400.0 * ratio).abs() < 1e-3
                && (size(*b).1 - 400.0 * ratio).abs() < 1e-3),
        "{boxes:?}"
    );
    // And render at a true scale: too big for A4 at 1:1, the same kind of message.
    let r = trazo(&["render", m, "--view", "front", "--scale", "1:1", "-o", o]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(
        !r.status.success() && err.contains("the largest standard scale that fits is 1:5"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_input_gives_one_clear_line_and_no_file() {
    let dir = scratch("sheet-bad");
    let model = fixture("bracket.geo");
    let m = model.to_str().unwrap();
    let point = dir.join("point.obj");
    std::fs::write(&point, "v 1 2 3\nv 1 2 3\nv 1 2 3\nf 1 2 3\n").unwrap();
    let p = point.to_str().unwrap();
    let long = "A title far too long for the title block of any sheet, even when it is lettered at the smallest height";
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["sheet", m, "--scale", "1:0"],
            "'1:0': expected PAPER:MODEL",
        ),
        (
            vec!["sheet", m, "--scale", "0:1"],
            "'0:1': expected PAPER:MODEL",
        ),
        (
            vec!["sheet", m, "--scale", "-1:2"],
            "'-1:2': expected PAPER:MODEL",
        ),
        (
            vec!["sheet", m, "--scale", "abc"],
            "'abc': expected PAPER:MODEL",
        ),
        (
            vec!["render", m, "--scale", "1:0"],
            "'1:0': expected PAPER:MODEL",
        ),
        (
            vec!["sheet", m, "--units", "ft"],
            "invalid value 'ft' for '--units <UNITS>'; possible values: mm, cm, m, in",
        ),
        (
            vec!["sheet", m, "--views", "front,sid"],
            "'sid': unknown view; expected front, top",
        ),
        (
            vec!["sheet", m, "--views", "front,top,front"],
            "the front view is listed twice",
        ),
        (
            vec!["sheet", m, "--method", "second"],
            "invalid value 'second' for '--method <METHOD>'; possible values: first, third",
        ),
        (
            vec!["sheet", m, "--page", "B7"],
            "'B7': expected A4, A3, A2, A1 or A0",
        ),
        (
            vec!["sheet", m, "--page", "letter"],
            "'letter': expected A4, A3, A2, A1 or A0",
        ),
        (
            vec!["sheet", m, "--title", long],
            "the title 'A title far too long",
        ),
        (
            vec!["sheet", p, "--skip-degenerate"],
            "the model has no extent",
        ),
        (
            vec!["sheet", m, "--hidden", "remove"],
            "invalid value 'remove' for '--hidden <HIDDEN>'; possible values: dashed, none",
        ),
    ];
    for (args, expected) in cases {
        let out = dir.join("bad.svg");
        let mut a = args.clone();
        a.extend(["-o", out.to_str().unwrap()]);
        let r = trazo(&a);
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(!r.status.success(), "{args:?} succeeded");
        assert!(err.contains(expected), "{args:?}: {err}");
        assert_eq!(
            err.trim_end().lines().count(),
            1,
            "{args:?}: one line: {err}"
        );
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} left a file");
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            1,
            "{args:?}: no temporary files"
        );
    }
    // Characters the font lacks: drawn as the placeholder, with a note naming them.
    let out = dir.join("note.svg");
    let err = run_ok(&[
        "sheet",
        m,
        "--title",
        "Maß 5 €",
        "--date",
        "2026-12-16",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(
        err.contains("no glyph for 'ß' (U+00DF), '€' (U+20AC): drawn as '?'"),
        "{err}"
    );
    // A long title that fits at a smaller ISO 3098 height: drawn smaller, with a note.
    let err = run_ok(&[
        "sheet",
        m,
        "--title",
        "Soporte en L con taladro pasante, vistas",
        "--date",
        "2026-12-16",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(
        err.contains("the title is lettered 3.5 mm high instead of 7 mm"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

const DXF_READBACK: &str = r#"
import sys, math, ezdxf
doc = ezdxf.readfile(sys.argv[1])
auditor = doc.audit()
assert not auditor.has_errors, [str(e) for e in auditor.errors]
assert doc.dxfversion == 'AC1015', doc.dxfversion
assert doc.header['$INSUNITS'] == 4
msp = doc.modelspace()
for layer in doc.layers:
    name = layer.dxf.name
    if name in ('0', 'Defpoints'):
        continue
    ents = msp.query('*[layer=="%s"]' % name)
    kinds = set(e.dxftype() for e in ents)
    length = 0.0
    for e in ents:
        pts = list(e.get_points('xy'))
        if e.closed:
            pts.append(pts[0])
        length += sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))
    print(name, len(ents), '%.4f' % length, layer.dxf.linetype, layer.dxf.lineweight, ','.join(sorted(kinds)))
for lt in doc.linetypes:
    if lt.dxf.name.startswith('ISO02'):
        print('ltype', lt.dxf.name, ' '.join('%g' % t.value for t in lt.pattern_tags.tags if t.code == 49))
"#;

#[test]
fn dxf_sheets_pass_ezdxf_audit_and_read_back_as_drawn() {
    if !ezdxf() {
        return;
    }
    let dir = scratch("sheet-dxf");
    let model = fixture("bracket.obj");
    let m = model.to_str().unwrap();
    let base = [
        "sheet",
        m,
        "--page",
        "A3",
        "--title",
        "Dibujo en Ingeniería",
        "--date",
        "2026-12-16",
    ];
    let (dxf, json) = (dir.join("s.dxf"), dir.join("s.json"));
    for out in [&dxf, &json] {
        let mut a = base.to_vec();
        a.extend(["--precision", "6", "-o", out.to_str().unwrap()]);
        run_ok(&a);
    }
    let report = python(DXF_READBACK, &[&dxf]);
    let d = json_drawing(&json);
    let expected_weight = [
        ("visible", 50),
        ("hidden", 25),
        ("frame", 70),
        ("title", 35),
    ];
    for (name, weight) in expected_weight {
        let line = report
            .lines()
            .find(|l| l.split(' ').next() == Some(name))
            .unwrap_or_else(|| panic!("no layer {name} in {report}"));
        let f: Vec<&str> = line.split(' ').collect();
        let lines = layer_polylines(&d, name);
        assert_eq!(
            f[1].parse::<usize>().unwrap(),
            lines.len(),
            "{name}: one LWPOLYLINE a polyline"
        );
        let closed: Vec<bool> = d["layers"]
            .as_array()
            .unwrap()
            .iter()
            .find(|l| l["name"] == name)
            .unwrap()["polylines"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p["closed"].as_bool().unwrap_or(false))
            .collect();
        let length: f64 = lines
            .iter()
            .zip(&closed)
            .map(|(l, c)| {
                let mut pts = l.clone();
                if *c {
                    pts.push(pts[0]);
                }
                pts.windows(2)
                    .map(|w| ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt())
                    .sum::<f64>()
            })
            .sum();
        let got: f64 = f[2].parse().unwrap();
        assert!(
            (got - length).abs() < 1e-3,
            "{name}: DXF length {got} vs drawing {length}"
        );
        assert_eq!(f[4].parse::<i32>().unwrap(), weight, "{name} lineweight");
        assert_eq!(f[5], "LWPOLYLINE", "{name}: polylines, not LINEs");
        let ltype = if name == "hidden" {
            "ISO02W025"
        } else {
            "Continuous"
        };
        assert_eq!(f[3], ltype, "{name} line type");
    }
    assert!(
        report.contains("ltype ISO02W025 3 -0.75"),
        "ISO 128 dash 12 d, gap 3 d: {report}"
    );
    // Deterministic bytes.
    let again = dir.join("again.dxf");
    let mut a = base.to_vec();
    a.extend(["--precision", "6", "-o", again.to_str().unwrap()]);
    run_ok(&a);
    assert_eq!(std::fs::read(&dxf).unwrap(), std::fs::read(&again).unwrap());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn dxf_of_a_render_matches_its_golden_file() {
    let dir = scratch("sheet-dxf-golden");
    let out = dir.join("bracket.dxf");
    run_ok(&[
        "render",
        fixture("bracket.geo").to_str().unwrap(),
        "--view",
        "dimetric",
        "--hidden",
        "dashed",
        "-o",
        out.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&out).unwrap();
    golden("bracket-dimetric-dashed.dxf", &text);
    if ezdxf() {
        let report = python(DXF_READBACK, &[&out]);
        assert!(
            report.contains("hidden ") && report.contains("visible "),
            "{report}"
        );
        // Every command writes DXF: plot and splot too, and filled renders as HATCH.
        let (plot, splot, filled) = (
            dir.join("plot.dxf"),
            dir.join("splot.dxf"),
            dir.join("filled.dxf"),
        );
        run_ok(&["plot", "sin(x)", "-o", plot.to_str().unwrap()]);
        run_ok(&["splot", "x*y", "--hidden3d", "-o", splot.to_str().unwrap()]);
        run_ok(&[
            "render",
            fixture("house.geo").to_str().unwrap(),
            "--fill",
            "-o",
            filled.to_str().unwrap(),
        ]);
        for f in [&plot, &splot] {
            let report = python(DXF_READBACK, &[f]);
            assert!(report.lines().count() >= 1, "{report}");
        }
        let count = python(
            "import sys, ezdxf\ndoc = ezdxf.readfile(sys.argv[1])\nassert not doc.audit().has_errors\nprint(len(doc.modelspace().query('HATCH')))",
            &[&filled],
        );
        assert!(
            count.trim().parse::<usize>().unwrap() > 0,
            "filled faces as HATCH: {count}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn hidden_none_drops_the_hidden_layer() {
    let dir = scratch("sheet-nohidden");
    let out = dir.join("s.json");
    run_ok(&[
        "sheet",
        fixture("bracket.obj").to_str().unwrap(),
        "--hidden",
        "none",
        "--date",
        "2026-12-16",
        "-o",
        out.to_str().unwrap(),
    ]);
    let d = json_drawing(&out);
    let names: Vec<&str> = d["layers"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["visible", "frame", "title"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

type Seg = ((f64, f64), (f64, f64));

/// The length of `s` not covered by any of `cover` lying on the same line (within `tol` mm):
/// brute force over every pair, independent of the sheet's own priority code.
fn uncovered_length(s: Seg, cover: &[Seg], tol: f64) -> f64 {
    let (a, b) = s;
    let d = (b.0 - a.0, b.1 - a.1);
    let len2 = d.0 * d.0 + d.1 * d.1;
    if len2 == 0.0 {
        return 0.0;
    }
    let len = len2.sqrt();
    let off = |p: (f64, f64)| ((p.0 - a.0) * d.1 - (p.1 - a.1) * d.0).abs() / len;
    let along = |p: (f64, f64)| ((p.0 - a.0) * d.0 + (p.1 - a.1) * d.1) / len2;
    let mut spans: Vec<(f64, f64)> = cover
        .iter()
        .filter(|(p, q)| off(*p) <= tol && off(*q) <= tol)
        .map(|(p, q)| {
            let (s, t) = (along(*p), along(*q));
            (s.min(t).max(0.0), s.max(t).min(1.0))
        })
        .filter(|(s, t)| t > s)
        .collect();
    spans.sort_by(|x, y| x.0.total_cmp(&y.0));
    let (mut covered, mut at) = (0.0, 0.0f64);
    for (s, t) in spans {
        if t > at {
            covered += t - s.max(at);
            at = t;
        }
    }
    (1.0 - covered) * len
}

#[test]
fn the_bracket_views_agree_with_the_brute_force_oracle() {
    use trazo::model::{read_geo, GeoLimits, LoadOptions};
    use trazo::scene::load;
    use trazo::scene::{Model, Scene};
    // The polygon bracket (every edge drawn) and the CAD-like triangle bracket with its hole
    // (feature edges: creases and the hole's silhouettes, which differ from view to view).
    let mesh = read_geo(&fixture("bracket.geo"), &GeoLimits::default()).unwrap();
    agree_with_oracle(&Scene::new().with_model(Model::new("bracket", mesh)), "5:1");
    let mut scene = Scene::new();
    for m in load(&fixture("bracket.obj"), &LoadOptions::default()).unwrap() {
        scene = scene.with_model(m);
    }
    agree_with_oracle(&scene, "1:1");
}

fn agree_with_oracle(scene: &trazo::scene::Scene, scale: &str) {
    use trazo::drawing::scale::{ScaleChoice, Units};
    use trazo::hidden::scene_tolerance;
    use trazo::render::{project_scene, HiddenMode, RenderOptions};
    use trazo::sheet::{make_sheet, SheetOptions, ViewName};

    let (lo, hi) = scene.models[0].mesh.bounds().unwrap();
    let options = SheetOptions::default()
        .with_views(vec![ViewName::Front, ViewName::Top, ViewName::Left])
        .with_scale(ScaleChoice::Fixed(scale.parse().unwrap()))
        .with_units(Units::Millimetre);
    let sheet = make_sheet(scene, &options).unwrap();
    let layer_segments = |name: &str| -> Vec<Seg> {
        sheet
            .drawing
            .layer(name)
            .unwrap()
            .polylines
            .iter()
            .flat_map(|l| l.segments())
            .map(|(a, b)| ((a.x, a.y), (b.x, b.y)))
            .collect()
    };
    let (sheet_visible, sheet_hidden) = (layer_segments("visible"), layer_segments("hidden"));
    let mut removed_expected = 0.0;
    for placed in &sheet.views {
        let view = placed.name.view(lo, hi).unwrap();
        let render_options = RenderOptions::default()
            .with_view(view)
            .with_hidden(HiddenMode::Dashed);
        let screen = project_scene(scene, &render_options).unwrap();
        let tol = scene_tolerance(screen.edges(), &screen.triangles);
        let pieces =
            common::oracle::oracle(screen.edges(), &screen.triangles, tol.depth, tol.inside);
        let on_paper = |e: &trazo::hidden::ScreenEdge, (s, t): (f64, f64)| -> Seg {
            let (a, b) = (e.a.truncate(), e.b.truncate());
            let p = placed.map.apply(a + (b - a) * s);
            let q = placed.map.apply(a + (b - a) * t);
            ((p.x, p.y), (q.x, q.y))
        };
        let mut visible: Vec<Seg> = Vec::new();
        let mut hidden: Vec<Seg> = Vec::new();
        for (e, vis) in screen.edges().iter().zip(&pieces) {
            let mut at = 0.0;
            for &(s, t) in vis {
                if s > at {
                    hidden.push(on_paper(e, (at, s)));
                }
                visible.push(on_paper(e, (s, t)));
                at = t;
            }
            if at < 1.0 {
                hidden.push(on_paper(e, (at, 1.0)));
            }
        }
        let length = |s: &Seg| ((s.1 .0 - s.0 .0).powi(2) + (s.1 .1 - s.0 .1).powi(2)).sqrt();
        // The sheet's lines inside this view's box.
        let (blo, bhi) = placed.paper_box;
        let inside = |s: &&Seg| {
            [s.0, s.1].iter().all(|p| {
                p.0 >= blo.x - 1e-3
                    && p.0 <= bhi.x + 1e-3
                    && p.1 >= blo.y - 1e-3
                    && p.1 <= bhi.y + 1e-3
            })
        };
        let drawn_visible: f64 = sheet_visible.iter().filter(inside).map(length).sum();
        let drawn_hidden: f64 = sheet_hidden.iter().filter(inside).map(length).sum();
        let oracle_visible: f64 = visible.iter().map(length).sum();
        assert!(
            (drawn_visible - oracle_visible).abs() < 1e-6 * oracle_visible,
            "{}: visible {drawn_visible} mm drawn, oracle {oracle_visible} mm",
            placed.name
        );
        // ISO 128 priority: a hidden piece is drawn where no visible line and no hidden piece
        // listed before it lies on it.
        let mut expected_hidden = 0.0;
        for (i, h) in hidden.iter().enumerate() {
            let mut cover = visible.clone();
            cover.extend_from_slice(&hidden[..i]);
            let drawn = uncovered_length(*h, &cover, 1e-6);
            expected_hidden += drawn;
            // What this piece adds to the hidden lines (beyond earlier hidden pieces on it) and
            // a visible line hides.
            removed_expected += uncovered_length(*h, &hidden[..i], 1e-6) - drawn;
        }
        assert!(
            (drawn_hidden - expected_hidden).abs() < 1e-3,
            "{}: hidden {drawn_hidden} mm drawn, oracle {expected_hidden} mm",
            placed.name
        );
        assert!(oracle_visible > 0.0 && (placed.name != ViewName::Left || expected_hidden > 0.0));
    }
    assert!(
        (sheet.hidden_under_visible - removed_expected).abs() < 1e-3,
        "hidden under visible lines: {} vs {removed_expected}",
        sheet.hidden_under_visible
    );
}

#[test]
fn title_fields_come_from_a_json_file_and_flags_override_them() {
    let dir = scratch("sheet-fields");
    let model = fixture("bracket.geo");
    let m = model.to_str().unwrap();
    let fields = dir.join("fields.json");
    std::fs::write(
        &fields,
        r#"{"title": "Soporte", "number": "S-1", "author": "J. Ruiz", "date": "2026-01-02", "sheet": "1/2"}"#,
    )
    .unwrap();
    let f = fields.to_str().unwrap();
    let title_strokes = |extra: &[&str]| -> usize {
        let out = dir.join("t.json");
        let mut a = vec!["sheet", m, "--fields", f];
        a.extend_from_slice(extra);
        a.extend(["-o", out.to_str().unwrap()]);
        run_ok(&a);
        let n = layer_polylines(&json_drawing(&out), "title").len();
        std::fs::remove_file(&out).unwrap();
        n
    };
    let font = trazo::text::StrokeFont::roman_simplex();
    let strokes = |s: &str| -> usize {
        font.layout(
            s,
            5.0,
            trazo::geom::Point2::ZERO,
            trazo::text::Anchor::LEFT,
            0.0,
        )
        .unwrap()
        .len()
    };
    // Overriding the title with a longer one adds exactly the strokes of the difference.
    let from_file = title_strokes(&[]);
    let overridden = title_strokes(&["--title", "Soporte en L"]);
    assert_eq!(
        overridden - from_file,
        strokes("Soporte en L") - strokes("Soporte")
    );
    // A bad file: one line naming it, the line and what was expected.
    std::fs::write(
        &fields,
        "{\n  \"title\": \"x\",\n  \"colour\": \"red\"\n}\n",
    )
    .unwrap();
    let out = dir.join("bad.svg");
    let r = trazo(&["sheet", m, "--fields", f, "-o", out.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(!r.status.success() && !out.exists(), "{err}");
    assert!(
        err.contains("fields.json:3") && err.contains("unknown field `colour`"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn shared_output_options_work_on_a_sheet_or_are_refused() {
    let dir = scratch("sheet-output-options");
    let model = cube(&dir, 100.0);
    let m = model.to_str().unwrap();
    let file = |name: &str| dir.join(name);
    // --margin: the ISO 5457 frame fixes the margins; refused, no file.
    let svg = file("margin.svg");
    let out = trazo(&["sheet", m, "--margin", "5", "-o", svg.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("ISO 5457"), "{err}");
    assert!(!svg.exists());
    // HPGL: a sheet whose frame lies outside the plotter's range is refused, not clipped...
    let hpgl = file("a4.hpgl");
    let out = trazo(&["sheet", m, "-o", hpgl.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("does not fit the plotting range of hp7475a A4"),
        "{err}"
    );
    assert!(!hpgl.exists());
    // ... and plots unclipped on larger paper (no clipping warning).
    let err = run_ok(&["sheet", m, "--paper", "A3", "-o", hpgl.to_str().unwrap()]);
    assert!(!err.contains("clipped"), "{err}");
    check_hpgl(&hpgl);
    // --precision: SVG coordinates with one decimal at most, the same picture within 0.05 mm.
    let coarse = file("p1.svg");
    let fine = file("p3.svg");
    run_ok(&[
        "sheet",
        m,
        "--precision",
        "1",
        "-o",
        coarse.to_str().unwrap(),
    ]);
    run_ok(&["sheet", m, "-o", fine.to_str().unwrap()]);
    let text = std::fs::read_to_string(&coarse).unwrap();
    for d in text.split("d=\"").skip(1) {
        let d = &d[..d.find('"').unwrap()];
        for t in d.split(|c: char| c.is_ascii_alphabetic() || c == ' ') {
            let decimals = t.split_once('.').map_or(0, |(_, f)| f.len());
            assert!(decimals <= 1, "{t} in {d}");
        }
    }
    let (a, b) = (svg_visible_box(&coarse), svg_visible_box(&fine));
    assert!(
        (a.0 .0 - b.0 .0).abs() <= 0.05 + 1e-9 && (a.1 .1 - b.1 .1).abs() <= 0.05 + 1e-9,
        "{a:?} vs {b:?}"
    );
    // --optimize runs the plotter stage on the sheet's layers and says so.
    let opt = file("opt.svg");
    let err = run_ok(&["sheet", m, "--optimize", "-o", opt.to_str().unwrap()]);
    assert!(err.contains("plotter stage"), "{err}");
    check_svg(&opt);
}

#[test]
fn a_scene_file_gives_its_models_and_refuses_what_a_sheet_cannot_use() {
    let dir = scratch("sheet-scene");
    cube(&dir, 100.0);
    // The scene's own transform applies: the 100 mm cube scaled by 0.5 and by 0.8 along z
    // measures 50 × 40 mm in a front view at 1:1.
    let scene = dir.join("scene.json");
    std::fs::write(
        &scene,
        r#"{"models": [{"file": "cube100.geo", "transform": [{"scale": [0.5, 0.5, 0.4]}]}]}"#,
    )
    .unwrap();
    let s = scene.to_str().unwrap();
    let svg = dir.join("scene.svg");
    run_ok(&[
        "sheet",
        s,
        "--views",
        "front",
        "--scale",
        "1:1",
        "--date",
        "2026-12-16",
        "-o",
        svg.to_str().unwrap(),
    ]);
    let (w, h) = size(svg_visible_box(&svg));
    assert!(
        (w - 50.0).abs() < 1e-3 && (h - 40.0).abs() < 1e-3,
        "{w} × {h}"
    );
    // Settings of the scene that a sheet cannot use are refused, naming the file and the key.
    let refused = [
        (r#""camera": {"preset": "front"}"#, "\"camera\" is set"),
        (r#""rotate": [0, 0, 30]"#, "\"rotate\" is set"),
        (r#""page": {"size": "A3"}"#, "\"page\" is set"),
        (r#""hidden": "dashed""#, "\"hidden\" is set"),
        (r#""cull": true"#, "\"cull\" is set"),
    ];
    let no = dir.join("no.svg");
    for (setting, expected) in refused {
        let bad = dir.join("bad.json");
        std::fs::write(
            &bad,
            format!(r#"{{"models": [{{"file": "cube100.geo"}}], {setting}}}"#),
        )
        .unwrap();
        let out = trazo(&["sheet", bad.to_str().unwrap(), "-o", no.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{setting} accepted");
        assert!(err.contains("bad.json") && err.contains(expected), "{err}");
        assert!(!no.exists());
    }
    let out = trazo(&["sheet", s, "--weld", "0.1", "-o", no.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("--weld does not apply"),
        "{err}"
    );
    assert!(!no.exists());
}

#[test]
fn iso_scale_is_lettered_below_the_view_and_bad_values_are_refused() {
    let dir = scratch("sheet-iso-scale");
    let model = cube(&dir, 100.0);
    let m = model.to_str().unwrap();
    let json = dir.join("iso.json");
    let j = json.to_str().unwrap();
    let base = ["sheet", m, "--views", "front,iso", "--scale", "1:2"];
    let mut args = base.to_vec();
    args.extend_from_slice(&["--iso-scale", "1:5", "--date", "2026-12-16", "-o", j]);
    run_ok(&args);
    let d = json_drawing(&json);
    let visible = layer_polylines(&d, "visible");
    let boxes = view_boxes(&visible);
    assert_eq!(boxes.len(), 2, "two views: {boxes:?}");
    let widths: Vec<f64> = boxes.iter().map(|b| size(*b).0).collect();
    assert!(
        widths.iter().any(|w| (w - 50.0).abs() < 1e-3),
        "the front view at 1:2: {widths:?}"
    );
    // The isometric of a 100 mm cube is 2 · 100 · cos 30° · 0.816 wide at 1:1, so 28.28 mm at 1:5.
    let iso_w = 2.0 * 100.0 * (30f64.to_radians().cos()) * (2.0f64 / 3.0).sqrt() / 5.0;
    assert!(
        widths.iter().any(|w| (w - iso_w).abs() < 1e-3),
        "the isometric at 1:5 ({iso_w}): {widths:?}"
    );
    let no = dir.join("no.svg");
    for (extra, expected) in [
        (&["--iso-scale", "1:0"][..], "PAPER:MODEL"),
        (&["--iso-scale", "abc"][..], "PAPER:MODEL"),
        (
            &["--views", "front,top", "--iso-scale", "1:2"][..],
            "no isometric view",
        ),
    ] {
        let mut args = vec!["sheet", m, "-o", no.to_str().unwrap()];
        args.extend_from_slice(extra);
        let out = trazo(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && err.contains(expected),
            "{extra:?}: {err}"
        );
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(!no.exists());
    }
}
