//! Tests of [`super::measure`] on every reader of [`crate::readback`].

use super::*;
use crate::readback::{hpgl::read_hpgl, svg::read_svg_plot};
use std::f64::consts::PI;

fn hp(text: &str) -> Result<Stats> {
    let o = StatsOptions {
        hpgl_unit_mm: 1.0,
        ..StatsOptions::default()
    };
    Ok(measure(
        &read_hpgl(text, Path::new("t.hpgl"), &o.read_options())?,
        &o,
    ))
}

fn svg(text: &str) -> Result<Stats> {
    let o = StatsOptions::default();
    Ok(measure(
        &read_svg_plot(text, Path::new("t.svg"), &o.read_options())?,
        &o,
    ))
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn hpgl_absolute_and_relative() {
    let s = hp("IN;SP1;PU0,0;PD10,0,10,10;PU20,10;PD20,0;SP2;PR;PU0,-0;PD-20,0;PA;PU0,0;SP0;\n")
        .unwrap();
    assert_eq!((s.layers, s.paths, s.segments, s.pen_lifts), (2, 3, 4, 3));
    assert_eq!(s.pen_down, 50.0);
    assert_eq!(s.pen_up, 10.0);
    assert_eq!(
        s.bounds,
        Some((Point2::new(0.0, 0.0), Point2::new(20.0, 10.0)))
    );
    let t = 50.0 / 40.0 + 10.0 / 200.0 + 3.0 * 0.1;
    assert!((s.plot_time - t).abs() < 1e-12);
    assert_eq!(s.per_layer.len(), 2);
    assert_eq!(
        (
            s.per_layer[0].pen,
            s.per_layer[0].paths,
            s.per_layer[0].pen_down
        ),
        (1, 2, 30.0)
    );
    assert_eq!(s.per_layer[1].pen_down, 20.0);
    // VS and PS are counted in a note, not dropped silently.
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    let v = hp("IN;VS10;PS4;SP1;PD3,4;VS5;").unwrap();
    assert_eq!(v.pen_down, 5.0);
    assert_eq!(
        v.warnings,
        ["HP-GL instructions not taken into account: PS×1 VS×2"]
    );
}

#[test]
fn hpgl_circles_and_arcs_are_drawn() {
    // A circle of radius 10 about (50, 50): travel out to (60, 50), round, back to the centre.
    let s = hp("IN;SP1;PU50,50;CI10;").unwrap();
    assert_eq!((s.paths, s.layers), (1, 1));
    // Chords within 0.01 mm of a circle of radius 10 are 0.03 % shorter than it.
    assert!(close(s.pen_down, 2.0 * PI * 10.0, 0.025), "{}", s.pen_down);
    let travel = 50.0 * 2f64.sqrt() + 10.0 + 10.0;
    assert!(close(s.pen_up, travel, 1e-9), "{}", s.pen_up);
    let (lo, hi) = s.bounds.unwrap();
    assert!(
        close(lo.x, 40.0, 0.01) && close(hi.y, 60.0, 0.01),
        "{lo} {hi}"
    );
    // A quarter arc about an absolute centre, drawn with the pen down, then one about a
    // relative centre going back clockwise.
    let a = hp("IN;SP1;PU10,0;PD;AA0,0,90;AR0,-10,-90;").unwrap();
    assert_eq!(a.paths, 1);
    assert!(close(a.pen_down, PI * 10.0, 0.0125), "{}", a.pen_down);
    // With the pen up an arc is travel.
    let up = hp("IN;SP1;PU10,0;AA0,0,180;PD0,0;").unwrap();
    assert!(close(up.pen_up, 10.0 + PI * 10.0, 0.0125), "{}", up.pen_up);
    assert_eq!(up.pen_down, 10.0);
    // The arc is within the tolerance of the circle, and never coarser.
    let o = ReadOptions {
        hpgl_unit_mm: 1.0,
        ..ReadOptions::default()
    };
    let plot = read_hpgl("IN;SP1;PU0,0;CI100;", Path::new("c.hpgl"), &o).unwrap();
    let ink = plot.runs.iter().find(|r| r.down).unwrap();
    for w in ink.points.windows(2) {
        let mid = (w[0] + w[1]) * 0.5;
        let sagitta = 100.0 - mid.length();
        assert!((0.0..=o.tolerance + 1e-9).contains(&sagitta), "{sagitta}");
    }
}

#[test]
fn hpgl_dashed_strokes_and_errors() {
    let s = hp("IN;SP1;LT2,4;PD10,0;PU;PD10,10;LT;PU;PD0,0;").unwrap();
    assert_eq!(s.paths, 3);
    assert_eq!(
        s.warnings,
        ["2 stroke(s) drawn with a dashed line type (LT) measured as solid lines"]
    );
    let e = hp("IN;\nSP1;\nPDnan,0;\n").unwrap_err().to_string();
    assert!(e.starts_with("t.hpgl:3:") && e.contains("offset 11"), "{e}");
    assert!(hp("IN;PD1,2,3;").is_err(), "odd count");
    assert!(hp("IN;P").is_err(), "truncated");
    assert!(hp("\u{1}\u{2}garbage").is_err());
    assert!(hp("IN;PD1e400,0;").is_err(), "exponent");
    assert!(hp(&format!("IN;PD{},0;", "9".repeat(400))).is_err());
    assert!(hp("IN;VS10;LBtext;\nSP1;PD3,4;").is_err(), "LB refused");
    assert!(hp("IN;CI;").is_err(), "CI needs a radius");
    assert!(hp("IN;AA1,2;").is_err(), "AA needs a sweep");
    assert!(hp("IN;SP1.5;").is_err(), "pen number");
    // A truncated last instruction without ';' is still read.
    assert_eq!(hp("IN;SP1;PD3,4").unwrap().pen_down, 5.0);
    // A circle too large to flatten within the point limit is refused, not allocated.
    let e = hp("IN;SP1;CI9999999999999;").unwrap_err().to_string();
    assert!(e.contains("outside HP-GL's range"), "{e}");
    // Coordinates beyond HP-GL's range (found by the fuzzer: lengths became infinite).
    let e = hp(&format!("IN;SP1;PD{},0;", "1".repeat(150)))
        .unwrap_err()
        .to_string();
    assert!(e.contains("outside HP-GL's range of ±1073741823"), "{e}");
    // A sweep of 10⁹ degrees: more chords than the point limit (the fuzzer found 6.7e25 degrees
    // overflowing the chord count before the range check).
    let e = hp("IN;SP1;PU100,100;AR50,0,1000000000,90;")
        .unwrap_err()
        .to_string();
    assert!(e.contains("more than"), "{e}");
}

#[test]
fn svg_through_usvg_applies_transforms_use_and_units() {
    // 10 user units = 20 mm. The square is moved by a transform and drawn twice through <use>.
    let s = svg(
        r##"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"
        width="20mm" height="20mm" viewBox="0 0 10 10">
      <defs><path id="sq" d="M0 0 h2 v2 h-2 z" stroke="black" fill="none"/></defs>
      <g transform="translate(1 1)"><use xlink:href="#sq"/><use xlink:href="#sq" x="5"/></g>
      <circle cx="5" cy="5" r="1" stroke="red" fill="none"/>
    </svg>"##,
    )
    .unwrap();
    assert_eq!(s.paths, 3);
    // The circle's chords (within 0.01 mm of a radius of 2 mm) are 0.17 % shorter than it.
    let exact = 2.0 * 16.0 + 2.0 * PI * 2.0;
    assert!(close(s.pen_down, exact, 0.025), "{} vs {exact}", s.pen_down);
    // In the page frame (y up): the squares span y 20-2-4 … 20-2 mm.
    let (lo, hi) = s.bounds.unwrap();
    assert!(
        close(lo.y, 8.0, 1e-4) && close(hi.y, 18.0, 1e-4),
        "{lo} {hi}"
    );
    assert!(
        close(lo.x, 2.0, 1e-4) && close(hi.x, 16.0, 1e-4),
        "{lo} {hi}"
    );
}

#[test]
fn svg_our_own_output_round_trips() {
    use crate::drawing::{Drawing, Pen as DPen, Polyline};
    let mut d = Drawing::new(100.0, 50.0);
    let l = d.layer_mut("a", DPen::default());
    l.polylines.push(Polyline::closed(vec![
        Point2::new(10.0, 10.0),
        Point2::new(20.0, 10.0),
        Point2::new(20.0, 20.0),
    ]));
    d.layer_mut("b", DPen::default())
        .polylines
        .push(Polyline::open(vec![
            Point2::new(0.0, 0.0),
            Point2::new(3.0, 4.0),
        ]));
    let text = crate::backend::svg_string(&d, &crate::backend::SvgOptions::default());
    let s = svg(&text).unwrap();
    let direct = measure(&Plot::from_drawing(&d), &StatsOptions::default());
    assert_eq!((s.layers, s.paths, s.segments), (2, 2, 4));
    assert_eq!(
        (s.layers, s.paths, s.segments),
        (direct.layers, direct.paths, direct.segments)
    );
    assert!(close(s.pen_down, direct.pen_down, 1e-4), "{s:?}");
    assert!(close(s.pen_up, direct.pen_up, 1e-4), "{s:?} {direct:?}");
    let ((a, b), (c, e)) = (s.bounds.unwrap(), direct.bounds.unwrap());
    assert!(
        a.distance(c) < 1e-4 && b.distance(e) < 1e-4,
        "{a} {b} vs {c} {e}"
    );
    assert_eq!(
        s.per_layer.iter().map(|l| &l.name[..]).collect::<Vec<_>>(),
        ["a", "b"]
    );
}

#[test]
fn svg_hostile_cases_of_issue_12() {
    // A tiny viewBox printed "NaN mm": now a finite length.
    let tiny = svg(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="10mm" height="10mm"
        viewBox="0 0 1e-30 1e-30"><line x1="0" y1="0" x2="1e-30" y2="0" stroke="black"/></svg>"#,
    );
    if let Ok(s) = tiny {
        assert!(s.pen_down.is_finite() && s.pen_up.is_finite(), "{s:?}");
        assert!(s.rows().iter().all(|(_, v)| !v.contains("NaN")));
    }
    // Garbage and NUL bytes are errors, not "0 paths".
    assert!(svg("\u{0}\u{0}\u{0}").is_err());
    assert!(svg("garbage<<<").is_err());
    assert!(svg("<svg><path d=\"M 0 0 L 1").is_err());
    // A segment of 0.001 mm at 100 m from the origin: usvg's floats cannot hold it (its two ends
    // become one point and the segment vanishes), and the stats say so with the figure.
    let far = svg(r#"<svg xmlns="http://www.w3.org/2000/svg" width="200000mm" height="10mm"
        viewBox="0 0 200000 10"><line x1="100000" y1="5" x2="100000.001" y2="5" stroke="black"/></svg>"#)
    .unwrap();
    assert!(far.pen_down < 0.001, "{far:?}");
    assert!(
        far.warnings
            .iter()
            .any(|w| w.contains("100000 mm") && w.contains("0.0119 mm")),
        "{:?}",
        far.warnings
    );
    // Near the origin the same segment is exact to the printed precision, with no note.
    let near = svg(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="10mm" height="10mm"
        viewBox="0 0 10 10"><line x1="1" y1="5" x2="1.001" y2="5" stroke="black"/></svg>"#,
    )
    .unwrap();
    assert_eq!(mm(near.pen_down), "0.001");
    assert!(near.warnings.is_empty(), "{:?}", near.warnings);
}

#[test]
fn option_values_out_of_range_are_refused() {
    for o in [
        StatsOptions {
            pen_lift_time: 1e308,
            ..StatsOptions::default()
        },
        StatsOptions {
            pen_down_speed: f64::NAN,
            ..StatsOptions::default()
        },
        StatsOptions {
            pen_up_speed: 0.0,
            ..StatsOptions::default()
        },
        StatsOptions {
            hpgl_unit_mm: 1e-300,
            ..StatsOptions::default()
        },
    ] {
        let e = o.validate().unwrap_err().to_string();
        assert!(e.contains("expected"), "{e}");
    }
    StatsOptions::default().validate().unwrap();
}

#[test]
fn timeline_adds_up_to_the_plot_time() {
    let o = StatsOptions::default();
    let text = "IN;SP1;PU0,0;PD400,0;\nPU800,0;PD800,400;SP0;";
    let tl = plot_timeline(text, Path::new("t.hpgl"), true, &o).unwrap();
    let plot = crate::readback::hpgl::read_hpgl(text, Path::new("t.hpgl"), &o.read_options());
    let total = measure(&plot.unwrap(), &o).plot_time;
    assert_eq!(tl.first(), Some(&(0, 0.0)));
    assert_eq!(tl.last().map(|p| p.0), Some(text.len()));
    assert!(
        (tl.last().unwrap().1 - total).abs() < 1e-12,
        "{tl:?} vs {total}"
    );
    assert!(tl.windows(2).all(|w| w[0].0 < w[1].0 && w[0].1 <= w[1].1));
    // Before `PU800,0;` the 10 mm line (0.25 s) and its pen lift (0.1 s) are done.
    let at = text.find("PU800").unwrap();
    let t = tl.iter().find(|(o, _)| *o == at).unwrap().1;
    assert!((t - 0.35).abs() < 1e-12, "{t}");
    // G-code: the file's own time (feeds, dwells) is where the line ends.
    let g = "; trazo pen-up: M3 S0\n; trazo pen-down: M3 S90\nG21 G90\nG1 X10 F600\nM3 S90\nG1 X20 F600\nM3 S0\n";
    let tl = plot_timeline(g, Path::new("t.gcode"), false, &o).unwrap();
    let plot = crate::readback::gcode::read_gcode(g, Path::new("t.gcode"), &o.read_options());
    let file_time = plot.unwrap().file_time.unwrap();
    assert!(
        (tl.last().unwrap().1 - file_time).abs() < 1e-9,
        "{tl:?} vs {file_time}"
    );
    assert!(tl
        .windows(2)
        .all(|w| w[0].0 < w[1].0 && w[0].1 <= w[1].1 + 1e-12));
    let at = g.rfind("M3 S0\n").unwrap();
    let before_last = tl.iter().find(|(o, _)| *o == at).unwrap().1;
    assert!(before_last > 0.0 && before_last <= file_time, "{tl:?}");
}
