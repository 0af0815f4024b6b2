//! Line properties (`lw`, `dt`, `ps`, `ls` and `set style line`) in `trazo gnuplot` against
//! gnuplot 5.4's own SVG of the same script: each curve's colour, pen width (gnuplot's
//! `stroke-width` in pixels at `lw 1` is trazo's default 0.35 mm line), dash pattern (gnuplot's
//! `stroke-dasharray` in pixels of 1/96 inch against trazo's in mm) and mark size (gnuplot's
//! point `scale` against the extent of trazo's marks); and the pens of the page (a wider or
//! dashed line of a colour keeps a pen of its own).

mod common;

use std::path::Path;
use std::process::Command;

/// One curve as an SVG page draws it: colour `#rrggbb`, width and dash in pixels.
#[derive(Debug)]
struct Stroke {
    color: String,
    width: f64,
    dash: Vec<f64>,
}

/// `rgb(r, g, b)`, `#rrggbb` or one of the SVG names gnuplot writes, as `#rrggbb`.
fn hex(color: &str) -> String {
    let c = color.trim();
    if let Some(inner) = c.strip_prefix("rgb(").and_then(|r| r.strip_suffix(')')) {
        let v: Vec<u8> = inner
            .split(',')
            .map(|p| p.trim().parse().unwrap())
            .collect();
        return format!("#{:02x}{:02x}{:02x}", v[0], v[1], v[2]);
    }
    match c {
        "red" => "#ff0000".into(),
        "green" => "#008000".into(),
        "blue" => "#0000ff".into(),
        "cyan" => "#00ffff".into(),
        "black" => "#000000".into(),
        other => other.to_lowercase(),
    }
}

fn numbers(list: &str) -> Vec<f64> {
    list.split([',', ' '])
        .filter(|w| !w.is_empty())
        .map(|w| w.parse().unwrap())
        .collect()
}

/// gnuplot's curves in plot order: the coloured paths that start with a key sample, each with
/// the width of the group around it; and the scale of each curve's point marks, in order.
fn gnuplot_strokes(svg: &str) -> (Vec<Stroke>, Vec<f64>) {
    let mut strokes = Vec::new();
    let mut width = 1.0;
    let mut rest = svg;
    while let Some(open) = rest.find('<') {
        rest = &rest[open..];
        let end = rest.find('>').map_or(rest.len(), |e| e + 1);
        let tag = &rest[..end];
        let attr = |name: &str| {
            tag.split(&format!("{name}=")).nth(1).map(|r| {
                let quote = r.chars().next().unwrap();
                r[1..].split(quote).next().unwrap().to_string()
            })
        };
        if tag.starts_with("<g ") {
            if let Some(w) = attr("stroke-width") {
                width = w.parse().unwrap();
            }
        } else if tag.starts_with("<path stroke=") {
            let color = attr("stroke").unwrap();
            let d = attr("d").unwrap_or_default();
            // A curve's path opens with its key sample, right of the frame.
            let key = d.split('M').nth(1).and_then(|p| p.split(',').next());
            if color != "black" && key.is_some_and(|x| x.trim().parse::<f64>().unwrap() > 500.0) {
                strokes.push(Stroke {
                    color: hex(&color),
                    width,
                    dash: attr("stroke-dasharray").map_or(Vec::new(), |l| numbers(&l)),
                });
            }
        }
        rest = &rest[end..];
    }
    let mut scales: Vec<f64> = Vec::new();
    for part in svg.split(") scale(").skip(1) {
        let scale: f64 = part.split(')').next().unwrap().parse().unwrap();
        if scales.last() != Some(&scale) {
            scales.push(scale);
        }
    }
    (strokes, scales)
}

/// trazo's curve layers (`curve N: …`) in order: colour, width and dash in pixels, and the
/// median extent of the layer's polylines (its marks, where it has them), in mm.
fn trazo_strokes(svg: &str) -> Vec<(Stroke, f64)> {
    let px = 96.0 / 25.4;
    svg.split("<g id=\"layer")
        .skip(1)
        .filter(|g| g.contains("inkscape:label=\"curve"))
        .map(|g| {
            let attr = |name: &str| {
                g.split(&format!(" {name}=\""))
                    .nth(1)
                    .map(|r| r.split('"').next().unwrap().to_string())
            };
            let mut extents: Vec<f64> = g
                .split(" d=\"")
                .skip(1)
                .map(|d| {
                    let v = numbers(&d.split('"').next().unwrap().replace(['M', 'L'], " "));
                    let (xs, ys): (Vec<f64>, Vec<f64>) = v.chunks(2).map(|p| (p[0], p[1])).unzip();
                    let span = |a: &[f64]| {
                        a.iter().cloned().fold(f64::MIN, f64::max)
                            - a.iter().cloned().fold(f64::MAX, f64::min)
                    };
                    span(&xs).max(span(&ys))
                })
                .collect();
            extents.sort_by(f64::total_cmp);
            let stroke = Stroke {
                color: attr("stroke").unwrap(),
                width: attr("stroke-width").unwrap().parse::<f64>().unwrap() * px,
                dash: attr("stroke-dasharray").map_or(Vec::new(), |l| {
                    numbers(&l).into_iter().map(|v| v * px).collect()
                }),
            };
            (stroke, extents[extents.len() / 2])
        })
        .collect()
}

fn run(dir: &Path, program: &str, args: &[&str]) {
    let out = Command::new(program)
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{program}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

const SCRIPT: &str = "set style line 5 lw 3 dt 2\n\
set style line 6 lc rgb \"red\" pt 6\n\
set style line 3 lw 3\n\
set style line 3 dt 4\n\
plot [-5:5] x ls 5, 2*x ls 7, 3*x lw 2 dt 3, 4*x dt \"-.\", 5*x dt (10,5,2,5) lw 0.5, \
6*x with linespoints lw 2 ps 2 pt 1, 7*x with points ls 6 ps 3, 8*x with points pt 1, \
9*x with points pt 6, 10*x lc 5 lw 2, 11*x ls 3, 12*x lw 2 dt 3\n";

/// Every curve coloured, as wide and dashed as gnuplot 5.4 draws it (`set style line` with
/// and without a colour, a style changed by a second `set style line`, `ls` of a style not
/// set, `lw`, the numbered, string and length dash types scaled by the width), and marks
/// `ps` times as large, as gnuplot's.
#[test]
fn line_properties_as_gnuplots() {
    if !common::tool("gnuplot") {
        return;
    }
    let dir = common::scratch("gp-line-props");
    draw_both(&dir, SCRIPT);
    common::check_svg(&dir.join("t.svg"));
    let read = |f: &str| std::fs::read_to_string(dir.join(f)).unwrap();
    let (theirs, scales) = gnuplot_strokes(&read("g.svg"));
    let ours = trazo_strokes(&read("t.svg"));
    assert_eq!(ours.len(), 12, "trazo's curves");
    // The curves that draw lines (7, 8 and 9 are points: no line in gnuplot's key).
    let lines = [1, 2, 3, 4, 5, 6, 10, 11, 12];
    assert_eq!(theirs.len(), lines.len(), "gnuplot's curves: {theirs:?}");
    for (curve, gnuplots) in lines.into_iter().zip(&theirs) {
        let mine = &ours[curve - 1].0;
        assert_eq!(mine.color, gnuplots.color, "curve {curve}: colour");
        // gnuplot's lw 1 (1 px) is trazo's default line (0.35 mm).
        let factor = mine.width / (0.35 * 96.0 / 25.4);
        assert!(
            (factor - gnuplots.width).abs() < 1e-3,
            "curve {curve}: width {factor} lines, gnuplot's {}",
            gnuplots.width
        );
        // gnuplot prints its dashes to a tenth of a pixel, trazo to a thousandth of a mm.
        assert_eq!(mine.dash.len(), gnuplots.dash.len(), "curve {curve}: dash");
        for (a, b) in mine.dash.iter().zip(&gnuplots.dash) {
            assert!(
                (a - b).abs() <= 0.06,
                "curve {curve}: dash {:?} / {:?}",
                mine.dash,
                gnuplots.dash
            );
        }
    }
    // Marks, in runs of one scale: linespoints `ps 2`, points `ps 3`, then points `pt 1`
    // and `pt 6` at `ps 1`.
    assert_eq!(scales, vec![9.0, 13.5, 4.5], "gnuplot's point scales");
    let extent = |curve: usize| ours[curve - 1].1;
    let (ps2, ps3) = (scales[0] / scales[2], scales[1] / scales[2]);
    let (a, b) = (extent(6) / extent(8), extent(7) / extent(9));
    assert!((a - ps2).abs() < 0.02, "ps 2: {a}, gnuplot's {ps2}");
    assert!((b - ps3).abs() < 0.03, "ps 3: {b}, gnuplot's {ps3}");
    // And as large as gnuplot's: its marks span two units of its point scale (±4.5 px at
    // `ps 1`); trazo's `pt 1` (a plus) as wide, in the same pixels.
    let plus_px = extent(8) * 96.0 / 25.4;
    assert!(
        (plus_px - 2.0 * scales[2]).abs() < 0.2,
        "pt 1 at ps 1: {plus_px} px, gnuplot's {}",
        2.0 * scales[2]
    );
}

/// A wider or dashed line of a colour already on the page keeps a pen of its own on a plotter
/// page, and the pens keep the lowest numbers: `lw 2`, `lc 1` (the default line) and `lc 1
/// dt 2` of one colour take three pens beside the frame's.
#[test]
fn widths_and_dashes_keep_their_own_pens() {
    let dir = common::scratch("gp-line-pens");
    std::fs::write(
        dir.join("t.gp"),
        "plot x lw 2, x lc 1, x lc 1 dt 2, x lc 1 lw 2\n",
    )
    .unwrap();
    run(
        &dir,
        env!("CARGO_BIN_EXE_trazo"),
        &["gnuplot", "t.gp", "-o", "t.hpgl"],
    );
    common::check_hpgl(&dir.join("t.hpgl"));
    let text = std::fs::read_to_string(dir.join("t.hpgl")).unwrap();
    let pens: Vec<u32> = text
        .split(';')
        .filter_map(|c| c.trim().strip_prefix("SP"))
        .map(|n| n.parse().unwrap())
        .collect();
    // frame, four curves (the last one the first's pen again), text, park.
    assert_eq!(pens, vec![1, 2, 3, 4, 2, 1, 0], "{text}");
    assert_eq!(text.matches("LT2,").count(), 1, "one dashed layer");
}

/// `script` drawn in `dir` by gnuplot's svg terminal (`g.svg`, 600 × 480) and by trazo
/// (`t.svg`).
fn draw_both(dir: &Path, script: &str) {
    std::fs::write(dir.join("t.gp"), script).unwrap();
    let g = format!("set terminal svg size 600,480\nset output \"g.svg\"\n{script}");
    std::fs::write(dir.join("g.gp"), g).unwrap();
    run(dir, "gnuplot", &["g.gp"]);
    run(
        dir,
        env!("CARGO_BIN_EXE_trazo"),
        &["gnuplot", "t.gp", "-o", "t.svg"],
    );
}

/// A surface's `lw` and `dt` on a 3D page as gnuplot's: its pen twice the surface's default
/// width (gnuplot's `stroke-width` 2 against 1) and gnuplot's dash pattern at that width.
#[test]
fn surface_line_properties_as_gnuplots() {
    if !common::tool("gnuplot") {
        return;
    }
    let dir = common::scratch("gp-surface-props");
    draw_both(&dir, "splot x*y with linespoints lw 2 dt 3 ps 2\n");
    let read = |f: &str| std::fs::read_to_string(dir.join(f)).unwrap();
    let g = read("g.svg");
    let theirs = numbers(
        g.split("stroke-dasharray='")
            .nth(1)
            .and_then(|r| r.split('\'').next())
            .expect("gnuplot's dashes"),
    );
    let t = read("t.svg");
    let layer = t
        .split("inkscape:label=\"surface 1\"")
        .nth(1)
        .and_then(|r| r.split('>').next())
        .expect("trazo's surface layer");
    let attr = |name: &str| {
        layer
            .split(&format!(" {name}=\""))
            .nth(1)
            .map(|r| r.split('"').next().unwrap().to_string())
            .unwrap_or_else(|| panic!("{name} of the surface layer"))
    };
    let px = 96.0 / 25.4;
    let ours: Vec<f64> = numbers(&attr("stroke-dasharray"))
        .into_iter()
        .map(|v| v * px)
        .collect();
    assert_eq!(ours.len(), theirs.len(), "{ours:?} / {theirs:?}");
    for (a, b) in ours.iter().zip(&theirs) {
        assert!(
            (a - b).abs() <= 0.06,
            "dashes {ours:?} / gnuplot's {theirs:?}"
        );
    }
    assert!(g.contains("stroke-width=\"2.00\""), "gnuplot's lw 2");
    let width: f64 = attr("stroke-width").parse().unwrap();
    assert!(
        (width / 0.25 - 2.0).abs() < 1e-9,
        "the surface pen {width} mm"
    );
}
