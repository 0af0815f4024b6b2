//! G-code read back: pen moves, arcs, pen changes and the plot time the file's feeds give.
//!
//! Words are read per line (`;` and `( … )` comments removed): `G0`/`G1` moves, `G2`/`G3`
//! arcs (centre by `I J`, flattened within 0.01 mm), `G4 P` dwells (seconds, as GRBL), `G20`/
//! `G21` units, `G90`/`G91` absolute and relative, `F` feeds, `M0`/`M1` pen changes (each
//! starts a layer `tool N`). The pen state comes from the header trazo writes (`; trazo pen-up: …`,
//! `; trazo pen-down: …`); for other files the machine profile's pen lift when one is given
//! ([`ReadOptions::gcode_pen`]: a servo's `M3 S` value nearer the pen-down value than the
//! pen-up one lowers the pen, a Z nearer the pen-down height does), else a `Z` at or below 0
//! means the pen is down, and without any `Z`, `G1` draws and `G0` travels. The plot time follows the motion model: each
//! move at its feed (`G0` at the header's `; trazo rapid:` speed, else the travel feed of
//! [`ReadOptions::gcode_feeds`]), plus dwells; it becomes [`Plot::file_time`]. Other commands
//! are counted in a note.

use super::{Builder, Plot, PlotLayer, ReadOptions};
use crate::device::gcode::PenLift;
use crate::error::{Error, Location, Result};
use crate::geom::Point2;
use std::collections::BTreeSet;
use std::path::Path;

/// Reads G-code text into a plot; `source` names it in errors.
///
/// # Errors
/// [`Error::Parse`] with the line of a malformed word, a non-finite number, a feed that is not
/// positive or a plot over [`super::MAX_PLOT_POINTS`].
pub fn read_gcode(text: &str, source: &Path, options: &ReadOptions) -> Result<Plot> {
    let mut pen = Builder::new(Point2::ZERO);
    let mut tool = 0usize;
    let mut tool_drew = false;
    let mut plot = Plot::default();
    let (mut pen_up_cmd, mut pen_down_cmd) = (None::<String>, None::<String>);
    let mut rapid = options.gcode_feeds.1;
    let (mut absolute, mut scale) = (true, 1.0);
    let (mut mode, mut feed) = (0u32, options.gcode_feeds.0);
    let mut z: Option<f64> = None;
    let mut down = false;
    let mut time = 0.0;
    let mut ignored = BTreeSet::new();
    let mut uses_z = false;
    let mut servo = false;
    for (i, raw) in text.lines().enumerate() {
        // The line's byte offset in `text` (`lines` yields subslices of it).
        pen.mark(raw.as_ptr() as usize - text.as_ptr() as usize);
        let at = || Location::new(source, i + 1);
        let trimmed = raw.trim();
        if let Some(c) = trimmed.strip_prefix("; trazo pen-up:") {
            pen_up_cmd = Some(normalise(c));
            continue;
        }
        if let Some(c) = trimmed.strip_prefix("; trazo pen-down:") {
            pen_down_cmd = Some(normalise(c));
            continue;
        }
        if let Some(r) = trimmed.strip_prefix("; trazo rapid:") {
            rapid = number(r.trim()).filter(|v| *v > 0.0).ok_or_else(|| {
                Error::parse(
                    at(),
                    format!("'{}': expected a positive rapid speed", r.trim()),
                )
            })?;
            continue;
        }
        let code = strip_comments(raw);
        let code = normalise(&code);
        if code.is_empty() {
            continue;
        }
        if pen_up_cmd.as_deref() == Some(code.as_str()) {
            down = false;
            pen.lift();
            continue;
        }
        if pen_down_cmd.as_deref() == Some(code.as_str()) {
            down = true;
            continue;
        }
        let words = words(&code).map_err(|m| Error::parse(at(), m))?;
        let (mut x, mut y, mut zw, mut ij) = (None, None, None, (0.0, 0.0));
        let mut motion = None;
        for &(letter, value) in &words {
            match letter {
                'G' => {
                    // Whole numbers only: G17.1 and the like are not taken into account.
                    let whole = (value.fract() == 0.0 && (0.0..1000.0).contains(&value))
                        .then_some(value as u32);
                    match whole {
                        Some(m @ 0..=3) => motion = Some(m),
                        Some(4) => {
                            let p = words.iter().find(|w| w.0 == 'P').map_or(0.0, |w| w.1);
                            time += p.max(0.0);
                        }
                        Some(20) => scale = 25.4,
                        Some(21) => scale = 1.0,
                        Some(90) => absolute = true,
                        Some(91) => absolute = false,
                        Some(17 | 94) => {}
                        _ => {
                            ignored.insert(format!("G{value}"));
                        }
                    }
                }
                'X' => x = Some(value * scale),
                'Y' => y = Some(value * scale),
                'Z' => zw = Some(value * scale),
                'I' => ij.0 = value * scale,
                'J' => ij.1 = value * scale,
                'F' => feed = value * scale,
                'M' if value == 0.0 || value == 1.0 => {
                    if tool_drew {
                        tool += 1;
                        tool_drew = false;
                    }
                    pen.lift();
                }
                'M' if [2.0, 3.0, 4.0, 5.0, 30.0].contains(&value) => {}
                'P' | 'S' | 'N' => {}
                other => {
                    ignored.insert(format!("{other}{value}"));
                }
            }
        }
        if let Some(m) = motion {
            mode = m;
        }
        if let (None, Some(PenLift::Servo { up, down: s_down })) = (&pen_up_cmd, options.gcode_pen)
        {
            let spindle = words
                .iter()
                .any(|w| w.0 == 'M' && (w.1 == 3.0 || w.1 == 4.0));
            if let Some(&(_, sv)) = words.iter().find(|w| w.0 == 'S').filter(|_| spindle) {
                let now_down = (sv - s_down).abs() < (sv - up).abs();
                if now_down != down {
                    pen.lift();
                }
                down = now_down;
                servo = true;
            }
        }
        if let Some(nz) = zw {
            let nz = if absolute { nz } else { z.unwrap_or(0.0) + nz };
            uses_z = true;
            let speed = if mode == 0 { rapid } else { feed };
            time += (nz - z.unwrap_or(nz)).abs() / speed * 60.0;
            z = Some(nz);
            if pen_up_cmd.is_none() && !servo {
                let now_down = match options.gcode_pen {
                    Some(PenLift::Z { up, down, .. }) => (nz - down).abs() < (nz - up).abs(),
                    _ => nz <= 0.0,
                };
                if now_down != down {
                    pen.lift();
                }
                down = now_down;
            }
        }
        if x.is_none() && y.is_none() {
            continue;
        }
        let from = pen.at();
        let to = if absolute {
            Point2::new(x.unwrap_or(from.x), y.unwrap_or(from.y))
        } else {
            from + Point2::new(x.unwrap_or(0.0), y.unwrap_or(0.0))
        };
        let drawing = if pen_up_cmd.is_some() || uses_z || servo {
            down
        } else {
            mode != 0
        };
        let speed = if mode == 0 { rapid } else { feed };
        if !(speed.is_finite() && speed > 0.0) {
            return Err(Error::parse(
                at(),
                format!("feed {speed}: expected a positive feed"),
            ));
        }
        let points = if mode == 2 || mode == 3 {
            arc(
                from,
                to,
                from + Point2::new(ij.0, ij.1),
                mode == 2,
                options.tolerance,
            )
        } else {
            vec![to]
        };
        if !pen.room_for(points.len()) {
            return Err(Builder::too_many(at()));
        }
        if drawing {
            if !tool_drew && plot.layers.len() == tool {
                plot.layers.push(PlotLayer {
                    name: format!("tool {}", tool + 1),
                    pen: tool as u32 + 1,
                    color: super::hpgl::pen_color(tool as u32 + 1),
                });
            }
            tool_drew = true;
        }
        let layer = tool.min(plot.layers.len().saturating_sub(1));
        for p in points {
            time += pen.at().distance(p) / speed * 60.0;
            pen.move_to(layer, drawing, p);
        }
    }
    plot.marks = pen.take_marks();
    plot.runs = pen.finish();
    plot.file_time = Some(time);
    if !ignored.is_empty() {
        let list: Vec<_> = ignored.into_iter().collect();
        plot.notes.push(format!(
            "G-code words not taken into account: {}",
            list.join(" ")
        ));
    }
    Ok(plot)
}

/// Points after `from` along the arc to `to` about `centre` (clockwise for G2), within
/// `tolerance` mm (at most 100,000 chords).
fn arc(from: Point2, to: Point2, centre: Point2, clockwise: bool, tolerance: f64) -> Vec<Point2> {
    let r = from.distance(centre);
    if r.is_nan() || r <= 1e-9 {
        return vec![to];
    }
    let a0 = (from - centre).to_angle();
    let a1 = (to - centre).to_angle();
    let tau = std::f64::consts::TAU;
    let mut sweep = if clockwise { a0 - a1 } else { a1 - a0 };
    sweep = sweep.rem_euclid(tau);
    if sweep < 1e-12 {
        sweep = tau; // a full circle
    }
    let step = 2.0 * (1.0 - (tolerance / r).min(1.0)).acos();
    let n = ((sweep / step.max(1e-6)).ceil() as usize).clamp(1, 100_000);
    let mut out: Vec<Point2> = (1..n)
        .map(|k| {
            let t = sweep * k as f64 / n as f64;
            let a = if clockwise { a0 - t } else { a0 + t };
            centre + Point2::from_angle(a) * r
        })
        .collect();
    out.push(to);
    out
}

/// Largest magnitude of a G-code value (1000 km in mm): lengths stay finite.
const MAX_VALUE: f64 = 1e9;

fn number(s: &str) -> Option<f64> {
    s.parse::<f64>().ok().filter(|v| v.abs() <= MAX_VALUE)
}

/// Upper-case, single spaces.
fn normalise(s: &str) -> String {
    s.split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .to_ascii_uppercase()
}

pub(crate) fn strip_comments(line: &str) -> String {
    let line = line.split(';').next().unwrap_or("");
    let mut out = String::with_capacity(line.len());
    let mut depth = 0;
    for c in line.chars() {
        match c {
            '(' => depth += 1,
            ')' if depth > 0 => depth -= 1,
            _ if depth == 0 => out.push(c),
            _ => {}
        }
    }
    out
}

/// The words of one line: a letter and a finite number each.
pub(crate) fn words(code: &str) -> std::result::Result<Vec<(char, f64)>, String> {
    let mut out = Vec::new();
    let chars: Vec<char> = code.chars().filter(|c| !c.is_whitespace()).collect();
    let mut i = 0;
    while i < chars.len() {
        let letter = chars[i];
        if !letter.is_ascii_alphabetic() {
            return Err(format!(
                "unexpected '{letter}'; expected a G-code word letter"
            ));
        }
        let start = i + 1;
        let mut j = start;
        while j < chars.len() && (chars[j].is_ascii_digit() || "+-.".contains(chars[j])) {
            j += 1;
        }
        let digits: String = chars[start..j].iter().collect();
        let value = number(&digits).ok_or_else(|| {
            format!(
                "{letter}{}: expected a number within ±1e9 after {letter}",
                crate::input_text::quote(&digits)
            )
        })?;
        out.push((letter, value));
        i = j;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::stats::{measure, Stats, StatsOptions};

    fn stats(text: &str) -> Stats {
        let o = StatsOptions::default();
        let plot = read_gcode(text, Path::new("t.gcode"), &o.read_options()).unwrap();
        measure(&plot, &o)
    }

    fn gcode_stats(text: &str, source: &Path, o: &StatsOptions) -> Result<Stats> {
        Ok(measure(&read_gcode(text, source, &o.read_options())?, o))
    }

    #[test]
    fn reads_trazo_output_back() {
        use crate::backend::gcode::{gcode_string, GcodeOptions};
        use crate::drawing::{Drawing, Pen as DrawPen, Polyline};
        let mut d = Drawing::new(100.0, 50.0);
        let l = d.layer_mut("a", DrawPen::default());
        l.polylines.push(Polyline::open(vec![
            Point2::new(10.0, 10.0),
            Point2::new(40.0, 10.0),
            Point2::new(40.0, 50.0),
        ]));
        l.polylines.push(Polyline::closed(vec![
            Point2::new(50.0, 10.0),
            Point2::new(60.0, 10.0),
            Point2::new(60.0, 20.0),
            Point2::new(50.0, 20.0),
        ]));
        let (text, _) = gcode_string(&d, &GcodeOptions::default()).unwrap();
        let s = stats(&text);
        assert_eq!((s.paths, s.pen_lifts, s.layers), (2, 2, 1));
        assert!((s.pen_down - 110.0).abs() < 1e-9, "{}", s.pen_down);
        // Travel: home → (10,10), (40,50) → (50,10), (50,10) → park (0,0).
        let travel = 200f64.sqrt() + 1700f64.sqrt() + 2600f64.sqrt();
        assert!((s.pen_up - travel).abs() < 1e-9, "{} vs {travel}", s.pen_up);
        // Drawing at 2000 mm/min, travel at 5000, four pen moves of 0.15 s plus the first lift.
        let expected = 110.0 / 2000.0 * 60.0 + travel / 5000.0 * 60.0 + 5.0 * 0.15;
        assert!(
            (s.plot_time - expected).abs() < 1e-9,
            "{} vs {expected}",
            s.plot_time
        );
        assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    }

    #[test]
    fn foreign_gcode_with_z_arcs_and_inches() {
        let s = stats(
            "G20 G90 (inches)\nG0 Z0.2\nG0 X1 Y0\nG1 Z-0.01 F10\nG2 X-1 Y0 I-1 J0 F20\nG0 Z0.2\nG28\n",
        );
        // Half a circle of radius 1 in, clockwise (y up): under the bottom.
        assert!(
            (s.pen_down - std::f64::consts::PI * 25.4).abs() < 0.05,
            "{}",
            s.pen_down
        );
        assert_eq!(s.paths, 1);
        let b = s.bounds.unwrap();
        assert!(
            (b.0.y + 25.4).abs() < 0.02 && b.1.y.abs() < 1e-9,
            "clockwise: {b:?}"
        );
        assert!(s.warnings[0].contains("G28"), "{:?}", s.warnings);
        let plain = stats("G0 X10\nG1 X20 F600\nG0 X0\n");
        assert_eq!((plain.pen_down, plain.pen_up), (10.0, 30.0));
    }

    #[test]
    fn foreign_gcode_pen_state_from_the_machine_profile() {
        let text = "G21 G90\nM3 S0\nG0 X10 Y0\nM3 S90\nG0 X20 Y0\nM3 S0\nG0 X0 Y0\n";
        let servo = ReadOptions {
            gcode_pen: Some(PenLift::Servo {
                up: 0.0,
                down: 90.0,
            }),
            ..ReadOptions::default()
        };
        let plot = read_gcode(text, Path::new("s.gcode"), &servo).unwrap();
        let s = measure(&plot, &StatsOptions::default());
        // G0 moves, but the servo is down between the second and the third.
        assert_eq!((s.paths, s.pen_down, s.pen_up), (1, 10.0, 30.0));
        // Without the profile every G0 is travel.
        let none = measure(
            &read_gcode(text, Path::new("s.gcode"), &ReadOptions::default()).unwrap(),
            &StatsOptions::default(),
        );
        assert_eq!((none.paths, none.pen_up), (0, 40.0));
        let z = ReadOptions {
            gcode_pen: Some(PenLift::Z {
                up: 5.0,
                down: 1.0,
                feed: 500.0,
            }),
            ..ReadOptions::default()
        };
        let zt = "G0 Z5\nG0 X10\nG1 Z1\nG1 X20\nG0 Z5\n";
        let s = measure(
            &read_gcode(zt, Path::new("z.gcode"), &z).unwrap(),
            &StatsOptions::default(),
        );
        assert_eq!((s.paths, s.pen_down, s.pen_up), (1, 10.0, 10.0));
    }

    #[test]
    fn malformed_words_name_the_line() {
        for bad in ["G1 X1\nG1 X=3\n", "G1 Xnan\n", "G1 X1.2.3\n", "G1 X\n"] {
            let err = gcode_stats(bad, Path::new("b.gcode"), &StatsOptions::default())
                .unwrap_err()
                .to_string();
            assert!(err.starts_with("b.gcode:"), "{err}");
        }
        let err = gcode_stats(
            "G1 X1\nG1 X=3\n",
            Path::new("b.gcode"),
            &StatsOptions::default(),
        )
        .unwrap_err()
        .to_string();
        assert!(err.starts_with("b.gcode:2:"), "{err}");
    }
}
