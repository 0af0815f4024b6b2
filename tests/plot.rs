//! 2D plots end to end: ticks, curves on their functions and inside the frame, breaks at poles
//! and undefined points, refinement, and the `trazo plot` / `trazo table` commands.

use std::f64::consts::{FRAC_PI_2, PI};
use std::process::Command;
use trazo::backend::{svg_string, SvgOptions};
use trazo::drawing::{PageSetup, Polyline};
use trazo::expr::Context;
use trazo::geom::Point2;
use trazo::plot::{Aspect, Plot2d, PlotDrawing, Sampler};

fn plot(text: &str, x: (f64, f64)) -> Plot2d {
    Plot2d::new()
        .with_expression(&Context::new(), text)
        .unwrap()
        .with_x_range(x.0, x.1)
        .with_key(false)
        .with_page(PageSetup::default().with_landscape(true))
}

/// The curve's polylines in data units.
fn curve(p: &PlotDrawing, layer: &str) -> Vec<Vec<Point2>> {
    let l = p.drawing.layer(layer).expect("curve layer");
    l.polylines
        .iter()
        .map(|line: &Polyline| line.points.iter().map(|q| p.frame.to_data(*q)).collect())
        .collect()
}

fn inside_frame(p: &PlotDrawing, layer: &str) {
    let (lo, hi) = (p.frame.rect.min, p.frame.rect.max);
    for q in p
        .drawing
        .layer(layer)
        .unwrap()
        .polylines
        .iter()
        .flat_map(|l| &l.points)
    {
        assert!(
            q.x >= lo.x && q.x <= hi.x && q.y >= lo.y && q.y <= hi.y,
            "{q:?} outside the frame {lo:?}..{hi:?}"
        );
    }
}

#[test]
fn ticks_for_several_ranges() {
    let sin = plot("sin(x)", (-2.0 * PI, 2.0 * PI)).build().unwrap();
    assert_eq!(sin.frame.x.ticks, [-6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0]);
    assert_eq!((sin.frame.y.min, sin.frame.y.max), (-1.0, 1.0));
    assert_eq!(sin.frame.y.ticks.first(), Some(&-1.0));
    assert_eq!(sin.frame.y.ticks.last(), Some(&1.0));

    // Autoscale extends to tick values: x² on [0, 3] peaks at 9, the axis ends on a tick.
    let sq = plot("x**2", (0.0, 3.0)).build().unwrap();
    assert_eq!(sq.frame.y.min, 0.0);
    assert_eq!(Some(&sq.frame.y.max), sq.frame.y.ticks.last());
    assert!(sq.frame.y.max >= 9.0 && sq.frame.y.max <= 10.0);
    assert_eq!(sq.frame.x.ticks, [0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0]);

    // Small decimals: exact tick values and clean labels, no 0.30000000000000004, no -0.
    let small = plot("x", (-0.3, 0.3))
        .with_y_range(-0.3, 0.3)
        .build()
        .unwrap();
    assert_eq!(
        small.frame.x.labels(),
        ["-0.3", "-0.2", "-0.1", "0", "0.1", "0.2", "0.3"]
    );
    let big = plot("1e6*x", (0.0, 1.0)).build().unwrap();
    assert_eq!(big.frame.y.labels().last().unwrap(), "1e+06");
}

#[test]
fn sine_lies_on_sine_inside_the_frame() {
    let p = plot("sin(x)", (-2.0 * PI, 2.0 * PI)).build().unwrap();
    inside_frame(&p, "curve 1: sin(x)");
    let lines = curve(&p, "curve 1: sin(x)");
    assert_eq!(lines.len(), 1);
    let points = &lines[0];
    assert!((points[0].x + 2.0 * PI).abs() < 1e-9);
    assert!((points.last().unwrap().x - 2.0 * PI).abs() < 1e-9);
    for q in points {
        assert!((q.y - q.x.sin()).abs() < 1e-9, "{q:?} is not on sin");
    }
    assert!(points.windows(2).all(|w| w[0].x < w[1].x));
    // The frame and the zero axes are there.
    assert_eq!(p.drawing.layer("axes").unwrap().polylines.len(), 2);
    assert!(p.drawing.layer("text").unwrap().polylines.len() > 20);
}

/// No segment of `lines` spans a pole at `pole(k)`: its x-interval contains none.
fn assert_no_segment_across(lines: &[Vec<Point2>], poles: &[f64]) {
    for line in lines {
        for w in line.windows(2) {
            let (a, b) = (w[0].x.min(w[1].x), w[0].x.max(w[1].x));
            for pole in poles {
                assert!(
                    !(a <= *pole && *pole <= b),
                    "segment {w:?} crosses x = {pole}"
                );
            }
        }
    }
}

#[test]
fn tangent_breaks_at_every_asymptote() {
    let poles: Vec<f64> = (-4..4).map(|k| FRAC_PI_2 + k as f64 * PI).collect();
    for (samples, y) in [
        (100, None),
        (101, Some((-5.0, 5.0))),
        (37, Some((-100.0, 100.0))),
    ] {
        let mut p = plot("tan(x)", (-10.0, 10.0)).with_samples(samples);
        if let Some((a, b)) = y {
            p = p.with_y_range(a, b);
        }
        let p = p.build().unwrap();
        inside_frame(&p, "curve 1: tan(x)");
        let lines = curve(&p, "curve 1: tan(x)");
        assert_no_segment_across(&lines, &poles);
        // Six poles in [-10, 10]: seven branches, each running from frame edge to frame edge.
        assert_eq!(lines.len(), 7, "{samples} samples");
        let (lo, hi) = (p.frame.y.min, p.frame.y.max);
        for line in &lines[1..6] {
            let (first, last) = (line[0].y, line.last().unwrap().y);
            assert!(
                (first - lo).abs() < 1e-9 && (last - hi).abs() < 1e-9,
                "{first} {last}"
            );
        }
    }
}

#[test]
fn reciprocal_breaks_at_zero() {
    for samples in [100, 101, 7] {
        let p = plot("1/x", (-10.0, 10.0))
            .with_samples(samples)
            .build()
            .unwrap();
        let lines = curve(&p, "curve 1: 1/x");
        assert_no_segment_across(&lines, &[0.0]);
        assert_eq!(lines.len(), 2, "{samples} samples");
        for q in lines.iter().flatten() {
            assert!((q.x * q.y - 1.0).abs() < 1e-6 || q.y == p.frame.y.max || q.y == p.frame.y.min);
        }
    }
}

#[test]
fn square_root_draws_nothing_left_of_zero() {
    let p = plot("sqrt(x)", (-1.0, 1.0))
        .with_samples(10)
        .build()
        .unwrap();
    let lines = curve(&p, "curve 1: sqrt(x)");
    assert_eq!(lines.len(), 1);
    // gnuplot's rule draws a complex value whose imaginary part is at most `zero` (1e-8) at its
    // real part: sqrt(x) is drawn (as 0) down to x = -1e-16, which the refinement finds.
    assert!(lines[0].iter().all(|q| q.x >= -1e-15), "{:?}", lines[0][0]);
    assert!(
        lines[0][0].x < 1e-9,
        "starts at the domain edge: {:?}",
        lines[0][0]
    );
    assert!(Plot2d::new()
        .with_expression(&Context::new(), "sqrt(x)")
        .unwrap()
        .with_x_range(-2.0, -1.0)
        .build()
        .is_err());
}

#[test]
fn refinement_adds_points_where_the_curve_bends() {
    let count = |p: &PlotDrawing, lo: f64, hi: f64| {
        curve(p, "curve 1: sin(x)")[0]
            .iter()
            .filter(|q| q.x > lo && q.x < hi)
            .count()
    };
    let coarse = Sampler::default().with_samples(11);
    let refined = plot("sin(x)", (-PI, PI))
        .with_sampler(coarse)
        .build()
        .unwrap();
    let grid = plot("sin(x)", (-PI, PI))
        .with_sampler(coarse.with_max_depth(0))
        .build()
        .unwrap();
    assert_eq!(curve(&grid, "curve 1: sin(x)")[0].len(), 11);
    let peak = count(&refined, FRAC_PI_2 - 0.5, FRAC_PI_2 + 0.5);
    let inflection = count(&refined, -0.5, 0.5);
    assert!(
        peak > 2 * inflection,
        "peak {peak}, inflection {inflection}"
    );
    assert!(peak > count(&grid, FRAC_PI_2 - 0.5, FRAC_PI_2 + 0.5) + 5);
    // Every chord is within the tolerance of the curve at its midpoint.
    // Every chord is within the tolerance (0.05 mm) of the curve at its midpoint.
    let to_page = |d: Point2| refined.frame.to_page(d);
    for w in curve(&refined, "curve 1: sin(x)")[0].windows(2) {
        let xm = 0.5 * (w[0].x + w[1].x);
        let on = to_page(Point2::new(xm, xm.sin()));
        let (a, b) = (to_page(w[0]), to_page(w[1]));
        let normal = (b - a).perp().normalize();
        assert!((on - a).dot(normal).abs() < 0.0501, "{w:?}");
    }
}

#[test]
fn several_functions_and_a_parametric_curve() {
    let mut ctx = Context::new();
    ctx.define_all("w = 2; f(x) = sin(w*x)").unwrap();
    let p = Plot2d::new()
        .with_expression(&ctx, "f(x)")
        .unwrap()
        .with_expression(&ctx, "cos(x)")
        .unwrap()
        .with_x_range(-PI, PI)
        .build()
        .unwrap();
    let a = p.drawing.layer("curve 1: f(x)").unwrap();
    let b = p.drawing.layer("curve 2: cos(x)").unwrap();
    assert_ne!(a.pen.number, b.pen.number);
    assert_ne!(a.pen.color, b.pen.color);
    // The key: one sample line per curve, in its layer, inside the frame's top right.
    let key = a.polylines.last().unwrap();
    assert!(key.points[0].x > 0.5 * (p.frame.rect.min.x + p.frame.rect.max.x));

    let q = Plot2d::new()
        .with_parametric_expressions(&Context::new(), "t*sin(t)", "t*cos(t)")
        .unwrap()
        .with_t_range(-2.0 * PI, 2.0 * PI)
        .with_x_range(-10.0, 10.0)
        .with_y_range(-10.0, 10.0)
        .with_aspect(Aspect::Equal)
        .with_key(false)
        .build()
        .unwrap();
    let r = q.frame.rect;
    assert!(
        ((r.max.x - r.min.x) - (r.max.y - r.min.y)).abs() < 1e-9,
        "square frame"
    );
    for p in curve(&q, "curve 1: t*sin(t), t*cos(t)").iter().flatten() {
        let t = p.length();
        let on = |t: f64| (Point2::new(t * t.sin(), t * t.cos()) - *p).length() < 1e-9;
        assert!(on(t) || on(-t), "{p:?} not on the curve");
    }
}

#[test]
fn output_is_deterministic() {
    let svg = || {
        svg_string(
            &plot("tan(x)", (-5.0, 5.0)).build().unwrap().drawing,
            &SvgOptions::default(),
        )
    };
    assert_eq!(svg(), svg());
}

fn trazo(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .output()
        .expect("run trazo");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn table_prints_the_seeds_table() {
    let (ok, out, err) = trazo(&["table", "sin(x)", "--xrange", "0:pi", "--samples", "10"]);
    assert!(ok, "{err}");
    let seed = "Curve 0, 10 points
i x=0 y=0
i x=0.349066 y=0.34202
i x=0.698132 y=0.642788
i x=1.0472 y=0.866025
i x=1.39626 y=0.984808
i x=1.74533 y=0.984808
i x=2.0944 y=0.866025
i x=2.44346 y=0.642788
i x=2.79253 y=0.34202
i x=3.14159 y=0
";
    assert_eq!(out, seed);
}

#[test]
fn cli_errors_point_at_the_column() {
    let dir = std::env::temp_dir().join(format!("trazo-plot-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("x.svg");
    let svg = svg.to_str().unwrap();
    let (ok, _, err) = trazo(&["plot", "sin(y)", "-o", svg]);
    assert!(!ok);
    assert_eq!(
        err,
        "trazo: unknown variable `y` at column 5\n  sin(y)\n      ^\n"
    );
    let (ok, _, err) = trazo(&["plot", "sin(x)", "--xrange", "-2*pi:2*po", "-o", svg]);
    assert!(!ok);
    assert_eq!(
        err,
        "trazo: unknown variable `po` at column 9\n  -2*pi:2*po\n          ^\n"
    );
    let (ok, _, err) = trazo(&["table", "x", "--define", "w=2; f(x)=sin(w*x"]);
    assert!(!ok);
    assert!(err.lines().nth(2) == Some("                   ^"), "{err}");
    assert!(
        !std::path::Path::new(svg).exists(),
        "no output written on error"
    );

    let (ok, _, err) = trazo(&[
        "plot",
        "--parametric",
        "t*sin(t)",
        "t*cos(t)",
        "--trange",
        "-2*pi:2*pi",
        "--xrange",
        "-10:10",
        "--yrange",
        "-10:10",
        "--aspect",
        "equal",
        "-o",
        svg,
    ]);
    assert!(ok, "{err}");
    // The command draws exactly what the library draws for the same settings.
    let text = std::fs::read_to_string(svg).unwrap();
    let same = Plot2d::new()
        .with_parametric_expressions(&Context::new(), "t*sin(t)", "t*cos(t)")
        .unwrap()
        .with_t_range(-2.0 * PI, 2.0 * PI)
        .with_x_range(-10.0, 10.0)
        .with_y_range(-10.0, 10.0)
        .with_aspect(Aspect::Equal)
        .build()
        .unwrap();
    assert_eq!(text, svg_string(&same.drawing, &SvgOptions::default()));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_parametric_circle_autoscales_without_ranges() {
    let plot =
        trazo::plot::Plot2d::new().with_parametric("circle", |t: f64| t.cos(), |t: f64| t.sin());
    let built = plot.build().expect("autoscaled from the curve");
    assert!(
        built.frame.x.min <= -1.0 && built.frame.x.max >= 1.0,
        "{:?}",
        built.frame.x
    );
}
