//! The SVG reader of [`stats`](super): geometry elements through the `svg` crate's parser.

use super::{Pen, Stats, StatsOptions};
use crate::error::{Error, Location, Result};
use crate::geom::Point2;
use std::path::Path;
use svg::node::element::path::{Command, Data, Position};
use svg::node::element::tag::Type;
use svg::parser::Event;

/// SVG statistics of `text` (see the [`stats`](super) module docs); `source` names it in errors.
///
/// # Errors
/// [`Error::Parse`] with the line and column of an XML or path-data error, or of a
/// non-finite number.
pub fn svg_stats(text: &str, source: &Path, options: &StatsOptions) -> Result<Stats> {
    let mut pen = Pen::default();
    let mut scale = Point2::ONE;
    let mut origin = Point2::ZERO;
    let mut transforms = 0usize;
    let mut arcs = 0usize;
    let mut depth_layers: Vec<bool> = Vec::new();
    let err = |m: String| Error::parse(Location::new(source, 0), m);
    let parser = svg::read(text).map_err(|e| err(e.to_string()))?;
    for event in parser {
        let (name, kind, attrs) = match event {
            Event::Error(e) => return Err(err(format!("XML error at {e}"))),
            Event::Tag(name, kind, attrs) => (name, kind, attrs),
            _ => continue,
        };
        let num = |key: &str| -> Result<f64> {
            match attrs.get(key) {
                None => Ok(0.0),
                Some(v) => parse_number(v).ok_or_else(|| {
                    err(format!("<{name}> {key}=\"{}\": not a finite number", &**v))
                }),
            }
        };
        if name == "g" {
            match kind {
                Type::Start => {
                    let layer = attrs
                        .get("inkscape:groupmode")
                        .is_some_and(|v| &**v == "layer");
                    if layer {
                        pen.end_layer();
                    }
                    depth_layers.push(layer);
                    if attrs.contains_key("transform") {
                        transforms += 1;
                    }
                }
                Type::End => {
                    if depth_layers.pop() == Some(true) {
                        pen.end_layer();
                    }
                }
                Type::Empty => {}
            }
            continue;
        }
        if kind == Type::End {
            continue;
        }
        if attrs.contains_key("transform") {
            transforms += 1;
        }
        let map = |x: f64, y: f64| (Point2::new(x, y) - origin) * scale;
        match name {
            "svg" => {
                if let Some(vb) = attrs.get("viewBox") {
                    let v: Vec<f64> = vb
                        .split([' ', ','])
                        .filter(|t| !t.is_empty())
                        .filter_map(parse_number)
                        .collect();
                    if v.len() != 4 || v[2] <= 0.0 || v[3] <= 0.0 {
                        return Err(err(format!("viewBox=\"{}\": expected four numbers", &**vb)));
                    }
                    origin = Point2::new(v[0], v[1]);
                    let w = attrs
                        .get("width")
                        .and_then(|w| length_mm(w))
                        .unwrap_or(v[2] * PX);
                    let h = attrs
                        .get("height")
                        .and_then(|h| length_mm(h))
                        .unwrap_or(v[3] * PX);
                    scale = Point2::new(w / v[2], h / v[3]);
                } else {
                    scale = Point2::splat(PX);
                }
            }
            "line" => {
                pen.move_to(map(num("x1")?, num("y1")?));
                pen.line_to(map(num("x2")?, num("y2")?));
            }
            "rect" => {
                let (x, y, w, h) = (num("x")?, num("y")?, num("width")?, num("height")?);
                if w > 0.0 && h > 0.0 {
                    pen.move_to(map(x, y));
                    for (px, py) in [(x + w, y), (x + w, y + h), (x, y + h), (x, y)] {
                        pen.line_to(map(px, py));
                    }
                }
            }
            "circle" | "ellipse" => {
                // Counted as a 64-sided polygon: under 0.13 % short of the true perimeter.
                let (cx, cy) = (num("cx").unwrap_or(0.0), num("cy").unwrap_or(0.0));
                let (rx, ry) = if name == "circle" {
                    let r = num("r")?;
                    (r, r)
                } else {
                    (num("rx")?, num("ry")?)
                };
                if rx > 0.0 && ry > 0.0 {
                    let at = |k: usize| {
                        let a = k as f64 * std::f64::consts::TAU / 64.0;
                        map(cx + rx * a.cos(), cy + ry * a.sin())
                    };
                    pen.move_to(at(0));
                    for k in 1..=64 {
                        pen.line_to(at(k));
                    }
                }
            }
            "polyline" | "polygon" => {
                let pts = attrs
                    .get("points")
                    .map(|v| v.to_string())
                    .unwrap_or_default();
                let v: Option<Vec<f64>> = pts
                    .split([' ', ',', '\n', '\t'])
                    .filter(|t| !t.is_empty())
                    .map(parse_number)
                    .collect();
                let v = v.filter(|v| v.len() % 2 == 0).ok_or_else(|| {
                    err(format!("<{name}> points: expected pairs of finite numbers"))
                })?;
                let pts: Vec<Point2> = v.chunks(2).map(|c| map(c[0], c[1])).collect();
                if let Some(first) = pts.first() {
                    pen.move_to(*first);
                    for p in &pts[1..] {
                        pen.line_to(*p);
                    }
                    if name == "polygon" && pts.len() > 2 {
                        pen.line_to(*first);
                    }
                }
            }
            "path" => {
                let d = attrs.get("d").map(|v| v.to_string()).unwrap_or_default();
                let data = Data::parse(&d).map_err(|e| err(format!("<path> d: {e}")))?;
                path_stats(&data, &mut pen, &map, scale, &mut arcs)
                    .map_err(|m| err(format!("<path> d: {m}")))?;
            }
            _ => {}
        }
    }
    let mut stats = pen.finish(options);
    if transforms > 0 {
        stats
            .warnings
            .push(format!("{transforms} transform attribute(s) not applied"));
    }
    if arcs > 0 {
        stats.warnings.push(format!(
            "{arcs} elliptical arc(s) counted as straight chords"
        ));
    }
    Ok(stats)
}

/// CSS pixel in mm.
const PX: f64 = 25.4 / 96.0;

fn parse_number(s: &str) -> Option<f64> {
    s.trim().parse::<f64>().ok().filter(|v| v.is_finite())
}

fn length_mm(s: &str) -> Option<f64> {
    let s = s.trim();
    let (num, factor) = [
        ("mm", 1.0),
        ("cm", 10.0),
        ("in", 25.4),
        ("pt", 25.4 / 72.0),
        ("px", PX),
    ]
    .iter()
    .find_map(|(u, f)| s.strip_suffix(u).map(|n| (n, *f)))
    .unwrap_or((s, PX));
    parse_number(num).map(|v| v * factor).filter(|v| *v > 0.0)
}

fn path_stats(
    data: &Data,
    pen: &mut Pen,
    map: &dyn Fn(f64, f64) -> Point2,
    scale: Point2,
    arcs: &mut usize,
) -> std::result::Result<(), String> {
    // Work in user units (cur, start, control point), emit mapped points.
    let mut cur = Point2::ZERO;
    let mut start = Point2::ZERO;
    let mut last_ctrl: Option<Point2> = None;
    let _ = scale;
    for cmd in data.iter() {
        let (pos, params, letter): (&Position, &[f32], char) = match cmd {
            Command::Move(p, a) => (p, a, 'M'),
            Command::Line(p, a) => (p, a, 'L'),
            Command::HorizontalLine(p, a) => (p, a, 'H'),
            Command::VerticalLine(p, a) => (p, a, 'V'),
            Command::CubicCurve(p, a) => (p, a, 'C'),
            Command::SmoothCubicCurve(p, a) => (p, a, 'S'),
            Command::QuadraticCurve(p, a) => (p, a, 'Q'),
            Command::SmoothQuadraticCurve(p, a) => (p, a, 'T'),
            Command::EllipticalArc(p, a) => (p, a, 'A'),
            Command::Close => {
                if cur != start {
                    pen.line_to(map(start.x, start.y));
                }
                cur = start;
                last_ctrl = None;
                continue;
            }
        };
        if params.iter().any(|v| !v.is_finite()) {
            return Err(format!("{letter}: non-finite number"));
        }
        let v: Vec<f64> = params.iter().map(|x| f64::from(*x)).collect();
        let rel = matches!(pos, Position::Relative);
        let abs = |cur: Point2, x: f64, y: f64| {
            if rel {
                cur + Point2::new(x, y)
            } else {
                Point2::new(x, y)
            }
        };
        let arity = match letter {
            'M' | 'L' | 'T' => 2,
            'H' | 'V' => 1,
            'C' => 6,
            'S' | 'Q' => 4,
            _ => 7,
        };
        if v.is_empty() || v.len() % arity != 0 {
            return Err(format!(
                "{letter}: {} parameters, expected a multiple of {arity}",
                v.len()
            ));
        }
        for (k, a) in v.chunks(arity).enumerate() {
            let mut next_ctrl = None;
            let end = match letter {
                'M' => {
                    let p = abs(cur, a[0], a[1]);
                    if k == 0 {
                        pen.move_to(map(p.x, p.y));
                        start = p;
                        cur = p;
                        continue;
                    }
                    p
                }
                'L' => abs(cur, a[0], a[1]),
                'H' => Point2::new(if rel { cur.x + a[0] } else { a[0] }, cur.y),
                'V' => Point2::new(cur.x, if rel { cur.y + a[0] } else { a[0] }),
                'A' => {
                    *arcs += 1;
                    abs(cur, a[5], a[6])
                }
                _ => {
                    // Curves: control points, then 16 chords.
                    let reflect = last_ctrl.map_or(cur, |c| cur * 2.0 - c);
                    let (c1, c2, e, quad) = match letter {
                        'C' => (
                            abs(cur, a[0], a[1]),
                            abs(cur, a[2], a[3]),
                            abs(cur, a[4], a[5]),
                            false,
                        ),
                        'S' => (reflect, abs(cur, a[0], a[1]), abs(cur, a[2], a[3]), false),
                        'Q' => {
                            let c = abs(cur, a[0], a[1]);
                            (c, c, abs(cur, a[2], a[3]), true)
                        }
                        _ => (reflect, reflect, abs(cur, a[0], a[1]), true),
                    };
                    for i in 1..=16 {
                        let t = i as f64 / 16.0;
                        let u = 1.0 - t;
                        let p = if quad {
                            cur * (u * u) + c1 * (2.0 * u * t) + e * (t * t)
                        } else {
                            cur * (u * u * u)
                                + c1 * (3.0 * u * u * t)
                                + c2 * (3.0 * u * t * t)
                                + e * (t * t * t)
                        };
                        pen.line_to(map(p.x, p.y));
                    }
                    next_ctrl = Some(if quad { c1 } else { c2 });
                    cur = e;
                    last_ctrl = next_ctrl;
                    continue;
                }
            };
            pen.line_to(map(end.x, end.y));
            cur = end;
            last_ctrl = next_ctrl;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stats(text: &str) -> Result<Stats> {
        svg_stats(text, Path::new("t.svg"), &StatsOptions::default())
    }

    #[test]
    fn circles_and_ellipses_count_their_perimeter() {
        let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm" viewBox="0 0 100 100">
<circle cx="50" cy="50" r="10"/><ellipse cx="20" cy="20" rx="5" ry="5"/></svg>"#;
        let s = stats(svg).unwrap();
        let exact = std::f64::consts::TAU * 15.0;
        assert_eq!(s.paths, 2);
        assert!(
            (s.pen_down - exact).abs() < 2e-3 * exact,
            "{} vs {exact}",
            s.pen_down
        );
    }

    #[test]
    fn our_svg_round_trips_through_stats() {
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
        let s = stats(&text).unwrap();
        assert_eq!((s.layers, s.paths, s.segments), (2, 2, 4));
        assert!(
            (s.pen_down - (20.0 + 200f64.sqrt() + 5.0)).abs() < 1e-4,
            "{s:?}"
        );
        // y is flipped in the SVG: bounds in SVG's frame.
        let (lo, hi) = s.bounds.unwrap();
        assert!(
            (lo - Point2::new(0.0, 30.0)).length() < 1e-6
                && (hi - Point2::new(20.0, 50.0)).length() < 1e-6,
            "{lo} {hi}"
        );
    }

    #[test]
    fn relative_commands_curves_and_units() {
        let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="20mm" height="20mm" viewBox="0 0 10 10">
<path d="m1 1 h2 v2 l-2 0 z"/><rect x="0" y="0" width="1" height="1"/>
<path d="M0 5 Q 5 5 10 5"/></svg>"#;
        let s = stats(svg).unwrap();
        // Square of 2 user units = 4 mm sides; rect of 2 mm sides; a straight quadratic 20 mm.
        assert!((s.pen_down - (16.0 + 8.0 + 20.0)).abs() < 1e-9, "{s:?}");
        assert_eq!(s.paths, 3);
        assert_eq!(s.segments, 4 + 4 + 16);
        assert_eq!(s.layers, 1);
    }

    #[test]
    fn malformed_svg_is_an_error_not_a_panic() {
        assert!(stats("<svg><path d=\"M 0 0 L 1\"/></svg>").is_err());
        assert!(stats("<svg><line x1=\"NaN\" y1=\"0\" x2=\"1\" y2=\"1\"/></svg>").is_err());
        assert!(stats("<svg><polyline points=\"0,0 1\"/></svg>").is_err());
        let _ = stats("<svg><path d=\"M 0 0 L 1 1");
        let _ = stats("\u{0}\u{1}garbage<<<");
    }
}
