//! SVG pages read back as polylines, for tests that compare trazo's pages with gnuplot's own
//! SVG of the same script point by point: the `d` paths of marked elements, both pages of a
//! script drawn by gnuplot and by `trazo gnuplot`, and how much of one set of lines lies near
//! the other.

use std::path::PathBuf;
use std::process::Command;

/// One polyline of an SVG file: its points in SVG units.
pub type Line = Vec<(f64, f64)>;

/// The polylines of the `d` attribute `d` (absolute `M` and `L` commands, numbers separated by
/// spaces or commas, a command letter glued to its first number; other commands end a line).
pub fn parse_d(d: &str) -> Vec<Line> {
    let mut lines: Vec<Line> = Vec::new();
    let spaced: String = d
        .chars()
        .flat_map(|c| match c {
            'M' | 'L' => vec![' ', c, ' '],
            ',' => vec![' '],
            c => vec![c],
        })
        .collect();
    let mut numbers = Vec::new();
    let flush = |numbers: &mut Vec<f64>, lines: &mut Vec<Line>| {
        if let Some(line) = lines.last_mut() {
            line.extend(
                numbers
                    .chunks(2)
                    .filter(|p| p.len() == 2)
                    .map(|p| (p[0], p[1])),
            );
        }
        numbers.clear();
    };
    for word in spaced.split_whitespace() {
        match word {
            "M" => {
                flush(&mut numbers, &mut lines);
                lines.push(Vec::new());
            }
            "L" => flush(&mut numbers, &mut lines),
            // A close (`z`) or another command ends the numbers of this polyline.
            w => match w.parse::<f64>() {
                Ok(v) => numbers.push(v),
                Err(_) => flush(&mut numbers, &mut lines),
            },
        }
    }
    flush(&mut numbers, &mut lines);
    lines.retain(|l| l.len() >= 2);
    lines
}

/// The polylines of the `<path>` elements of `svg` whose tag, or the tag of the `<g>` group
/// around them, contains `mark`.
pub fn paths(svg: &str, mark: &str) -> Vec<Line> {
    let mut out = Vec::new();
    let mut group = "";
    let mut rest = svg;
    while let Some(open) = rest.find('<') {
        rest = &rest[open..];
        let end = rest.find('>').map_or(rest.len(), |e| e + 1);
        let tag = &rest[..end];
        if tag.starts_with("<g") {
            group = tag;
        } else if tag.starts_with("</g") {
            group = "";
        } else if tag.starts_with("<path") && (tag.contains(mark) || group.contains(mark)) {
            for quote in [" d='", " d=\""] {
                if let Some(at) = tag.find(quote) {
                    let body = &tag[at + 4..];
                    let close = body.find(['\'', '"']).unwrap_or(body.len());
                    out.extend(parse_d(&body[..close]));
                }
            }
        }
        rest = &rest[end..];
    }
    out
}

/// The distance from `p` to the polyline `line`.
pub fn distance(p: (f64, f64), line: &Line) -> f64 {
    line.windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let len2 = dx * dx + dy * dy;
            let t = if len2 == 0.0 {
                0.0
            } else {
                (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
            };
            let (x, y) = (a.0 + t * dx - p.0, a.1 + t * dy - p.1);
            (x * x + y * y).sqrt()
        })
        .fold(f64::MAX, f64::min)
}

/// Both pages of `script`, drawn by gnuplot (`g.svg`) and the binary `trazo` (`t.svg`) in a scratch
/// directory named `name`; `None` without gnuplot.
pub fn both(trazo: &str, name: &str, script: &str) -> Option<(String, String, PathBuf)> {
    if !super::tool("gnuplot") {
        return None;
    }
    let dir = super::scratch(name);
    let g = format!("set terminal svg size 600,480\nset output \"g.svg\"\n{script}\n");
    std::fs::write(dir.join("g.gp"), g).unwrap();
    let out = Command::new("gnuplot")
        .current_dir(&dir)
        .arg("g.gp")
        .output()
        .unwrap();
    assert!(out.status.success(), "gnuplot {name}");
    std::fs::write(dir.join("t.gp"), format!("{script}\n")).unwrap();
    let out = Command::new(trazo)
        .current_dir(&dir)
        .args(["gnuplot", "t.gp", "-o", "t.svg"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "trazo {name}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let read = |f: &str| std::fs::read_to_string(dir.join(f)).unwrap();
    for page in ["g.svg", "t.svg"] {
        super::check_svg(&dir.join(page));
    }
    Some((read("g.svg"), read("t.svg"), dir))
}

/// The points every `step` along each polyline of `lines`.
pub fn samples(lines: &[Line], step: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for line in lines {
        for w in line.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
            let n = (len / step).ceil().max(1.0) as usize;
            for i in 0..=n {
                let t = i as f64 / n as f64;
                out.push((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
            }
        }
    }
    out
}

/// The share of `points` within `tol` of a polyline of `lines`.
pub fn share_near(points: &[(f64, f64)], lines: &[Line], tol: f64) -> f64 {
    let near = points
        .iter()
        .filter(|p| lines.iter().any(|l| distance(**p, l) <= tol))
        .count();
    near as f64 / points.len().max(1) as f64
}

/// gnuplot's text anchors on its svg page: `(x, y, anchor, text)` for every `<text>` whose
/// group is translated to `x, y` with `text-anchor` start, middle or end (y the baseline).
pub fn gnuplot_texts(svg: &str) -> Vec<(f64, f64, String, String)> {
    let mut out = Vec::new();
    for part in svg.split("<g transform=\"translate(").skip(1) {
        let Some((xy, rest)) = part.split_once(')') else {
            continue;
        };
        let Some((x, y)) = xy.split_once(',') else {
            continue;
        };
        let anchor = rest
            .split("text-anchor=\"")
            .nth(1)
            .and_then(|r| r.split('"').next())
            .unwrap_or("start");
        let text = tspan_text(rest);
        if let (Ok(x), Ok(y)) = (x.parse(), y.parse()) {
            out.push((x, y, anchor.to_string(), text.to_string()));
        }
    }
    out
}

/// The text of the first `<tspan>` in `svg` (gnuplot's svg terminal puts a label's text there);
/// empty when there is none.
pub fn tspan_text(svg: &str) -> &str {
    svg.split("<tspan")
        .nth(1)
        .and_then(|r| r.split_once('>'))
        .and_then(|(_, r)| r.split('<').next())
        .unwrap_or("")
}

/// The points of trazo's stroke text (its `labels` layer) in px of gnuplot's 96 dpi page.
pub fn label_ink_px(svg: &str) -> Vec<(f64, f64)> {
    let px = 96.0 / 25.4;
    paths(svg, "label=\"labels\"")
        .into_iter()
        .flatten()
        .map(|(x, y)| (x * px, y * px))
        .collect()
}

/// Asserts that trazo's ink stands where gnuplot anchors `text` at `(x, y)`: the ink's edge or
/// centre (as `anchor`) within [`text_slack`] and its bottom within 3 px of the baseline.
/// `what` names the page in the messages.
pub fn assert_text_where_gnuplots(
    what: &str,
    ink: &[(f64, f64)],
    (x, y): (f64, f64),
    anchor: &str,
    text: &str,
) {
    let Some((reference, bottom)) = text_ink_at(ink, (x, y), anchor, text) else {
        panic!("{what}: no text `{text}` at {x}, {y}");
    };
    assert!(
        (reference - x).abs() < text_slack(anchor) && (bottom - y).abs() < 3.0,
        "{what}: `{text}` at {reference:.1}, {bottom:.1}; gnuplot's at {x}, {y} ({anchor})"
    );
}

/// Where trazo's stroke text stands at a text gnuplot anchors at `(x, y)` (`anchor` start,
/// middle or end; `y` the baseline), in `ink` (the points of trazo's text, px): the ink in a
/// window round the anchor as wide as `text`, as its left edge, centre or right edge (as the
/// anchor) and its bottom; `None` when there is no ink there.
pub fn text_ink_at(
    ink: &[(f64, f64)],
    (x, y): (f64, f64),
    anchor: &str,
    text: &str,
) -> Option<(f64, f64)> {
    let width = 7.0 * text.trim().len() as f64 + 4.0;
    let (x0, x1) = match anchor {
        "middle" => (x - width / 2.0, x + width / 2.0),
        "end" => (x - width, x + 4.0),
        _ => (x - 4.0, x + width),
    };
    let inside: Vec<&(f64, f64)> = ink
        .iter()
        .filter(|p| p.0 >= x0 && p.0 <= x1 && p.1 >= y - 11.0 && p.1 <= y + 4.0)
        .collect();
    if inside.is_empty() {
        return None;
    }
    let (l, r) = inside
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.0), b.max(p.0)));
    let bottom = inside.iter().map(|p| p.1).fold(f64::MIN, f64::max);
    let reference = match anchor {
        "middle" => 0.5 * (l + r),
        "end" => r,
        _ => l,
    };
    Some((reference, bottom))
}

/// How far trazo's ink may stand from gnuplot's anchor `anchor`, px: the stroke font's side
/// bearings (about 1 mm at this size) sit between a left or right anchor and the ink.
pub fn text_slack(anchor: &str) -> f64 {
    if anchor == "middle" {
        3.0
    } else {
        5.0
    }
}
