//! `trazo splot --scale/--units` through the binary: equal units on every axis and a true scale
//! on paper, measured from the SVG path data of a face-on view; the too-big error; flags that
//! contradict a true scale refused.

mod common;

use common::{check_svg, scratch, svg_layer_box};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn trazo(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .output()
        .unwrap()
}

/// A data grid x in 0..=100, y in 0..=50 (steps of 10), z = x·y/1000 (0 to 5).
fn grid(dir: &Path) -> PathBuf {
    let mut text = String::new();
    for i in 0..=10 {
        for j in 0..=5 {
            let (x, y) = (10 * i, 10 * j);
            text += &format!("{x} {y} {}\n", f64::from(x * y) / 1000.0);
        }
        text += "\n";
    }
    let path = dir.join("grid.dat");
    std::fs::write(&path, text).unwrap();
    path
}

fn measured(svg: &Path, layer: &str) -> (f64, f64) {
    let ((x0, y0), (x1, y1)) = svg_layer_box(svg, layer);
    (x1 - x0, y1 - y0)
}

fn splot_ok(args: &[&str]) {
    let out = trazo(args);
    assert!(
        out.status.success(),
        "trazo {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_face_on_view_measures_true_at_1_1_and_1_2() {
    let dir = scratch("splot-scale");
    let data = grid(&dir);
    let data = data.to_str().unwrap();
    for (scale, units, mm_per_unit) in [("1:1", "mm", 1.0), ("1:2", "mm", 0.5), ("1:20", "cm", 0.5)]
    {
        let svg = dir.join(format!("grid-{}-{units}.svg", scale.replace(':', "_")));
        let svg_s = svg.to_str().unwrap();
        let args = [
            "splot", "--data", data, "--view", "0,0", "--scale", scale, "--units", units, "-o",
            svg_s,
        ];
        splot_ok(&args);
        let (w, h) = measured(&svg, "surface");
        let want = (100.0 * mm_per_unit, 50.0 * mm_per_unit);
        assert!(
            (w - want.0).abs() < 1e-3 && (h - want.1).abs() < 1e-3,
            "{scale} {units}: {w} × {h} mm, expected {want:?}"
        );
        // The base box of the axes is the data box, at the same scale.
        let (bw, bh) = measured(&svg, "axes");
        assert!(bw >= want.0 - 1e-3 && bh >= want.1 - 1e-3, "{bw} × {bh}");
        check_svg(&svg);
    }
}

#[test]
fn the_box_keeps_equal_units_when_turned() {
    // Seen from the top but turned by 90°, the 100 × 50 box shows its y range across: 50 mm
    // wide and 100 mm high at 1:1 (a fitted cube would be square).
    let dir = scratch("splot-scale-turned");
    let data = grid(&dir);
    let svg = dir.join("turned.svg");
    splot_ok(&[
        "splot",
        "--data",
        data.to_str().unwrap(),
        "--view",
        "0,90",
        "--scale",
        "1:1",
        "--no-axes",
        "-o",
        svg.to_str().unwrap(),
    ]);
    let (w, h) = measured(&svg, "surface");
    assert!(
        (w - 50.0).abs() < 1e-3 && (h - 100.0).abs() < 1e-3,
        "{w} × {h}"
    );
}

#[test]
fn too_big_and_contradicting_flags_are_clear_errors_without_a_file() {
    let dir = scratch("splot-scale-errors");
    let data = grid(&dir);
    let data = data.to_str().unwrap();
    let svg = dir.join("no.svg");
    let svg_s = svg.to_str().unwrap();
    let cases: [(&[&str], &str); 4] = [
        (
            &["--view", "0,0", "--scale", "5:1"],
            "the largest standard scale that fits is 1:1",
        ),
        (&["--view", "0,0,2", "--scale", "1:1"], "view's scale at 1"),
        (&["--units", "cm"], "--units applies to a true --scale"),
        (&["--scale", "1:0"], "PAPER:MODEL"),
    ];
    for (extra, expected) in cases {
        let mut args = vec!["splot", "--data", data, "-o", svg_s];
        args.extend_from_slice(extra);
        let out = trazo(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{extra:?} succeeded");
        assert!(err.contains(expected), "{extra:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
        assert!(!svg.exists(), "{extra:?} left a file");
    }
}
