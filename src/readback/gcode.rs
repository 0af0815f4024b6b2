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
/// Each line is, in turn: a trazo header comment (pen commands, rapid speed), the pen-up or
/// pen-down command the header named, or words — the modal state they set, the pen state a
/// servo or `Z` word gives, then the move or arc an `X`/`Y` word makes.
///
/// # Errors
/// [`Error::Parse`] with the line of a malformed word, a non-finite number, a feed that is not
/// positive or a plot over [`super::MAX_PLOT_POINTS`].
pub fn read_gcode(text: &str, source: &Path, options: &ReadOptions) -> Result<Plot> {
    let mut reader = Reader::new(options);
    for (i, raw) in text.lines().enumerate() {
        // The line's byte offset in `text` (`lines` yields subslices of it).
        reader
            .pen
            .mark(raw.as_ptr() as usize - text.as_ptr() as usize);
        let at = || Location::new(source, i + 1);
        if reader.header_comment(raw.trim(), at)? {
            continue;
        }
        let code = normalise(&strip_comments(raw));
        if code.is_empty() || reader.pen_command(&code) {
            continue;
        }
        let words = words(&code).map_err(|m| Error::parse(at(), m))?;
        let line = reader.modal_words(&words);
        reader.servo_pen(&words);
        if let Some(nz) = line.z {
            reader.move_z(nz);
        }
        if line.x.is_some() || line.y.is_some() {
            reader.move_xy(&line, at)?;
        }
    }
    Ok(reader.finish())
}

/// The position words of one G-code line, in mm.
struct LineWords {
    x: Option<f64>,
    y: Option<f64>,
    z: Option<f64>,
    /// The arc centre offset `I J` from the start point.
    ij: (f64, f64),
}

/// The machine state while [`read_gcode`] goes through the lines: pen, modal settings, the
/// plot so far and its time.
struct Reader<'a> {
    options: &'a ReadOptions,
    pen: Builder,
    /// The current tool (pen change count) and whether it has drawn yet.
    tool: usize,
    tool_drew: bool,
    plot: Plot,
    /// The pen commands a trazo header names, if any.
    pen_up_cmd: Option<String>,
    pen_down_cmd: Option<String>,
    rapid: f64,
    absolute: bool,
    /// mm per unit: 25.4 after `G20`.
    scale: f64,
    /// The modal motion (`G0`–`G3`) and feed.
    mode: u32,
    feed: f64,
    z: Option<f64>,
    down: bool,
    time: f64,
    ignored: BTreeSet<String>,
    /// Whether a `Z` word or a servo `S` word has set the pen state.
    uses_z: bool,
    servo: bool,
}

impl<'a> Reader<'a> {
    fn new(options: &'a ReadOptions) -> Self {
        Reader {
            options,
            pen: Builder::new(Point2::ZERO),
            tool: 0,
            tool_drew: false,
            plot: Plot::default(),
            pen_up_cmd: None,
            pen_down_cmd: None,
            rapid: options.gcode_feeds.1,
            absolute: true,
            scale: 1.0,
            mode: 0,
            feed: options.gcode_feeds.0,
            z: None,
            down: false,
            time: 0.0,
            ignored: BTreeSet::new(),
            uses_z: false,
            servo: false,
        }
    }

    /// Takes a trazo header comment (`; trazo pen-up:`, `pen-down:`, `rapid:`) from the
    /// trimmed line; true when the line was one.
    fn header_comment(&mut self, trimmed: &str, at: impl Fn() -> Location) -> Result<bool> {
        if let Some(c) = trimmed.strip_prefix("; trazo pen-up:") {
            self.pen_up_cmd = Some(normalise(c));
        } else if let Some(c) = trimmed.strip_prefix("; trazo pen-down:") {
            self.pen_down_cmd = Some(normalise(c));
        } else if let Some(r) = trimmed.strip_prefix("; trazo rapid:") {
            self.rapid = number(r.trim()).filter(|v| *v > 0.0).ok_or_else(|| {
                Error::parse(
                    at(),
                    format!("'{}': expected a positive rapid speed", r.trim()),
                )
            })?;
        } else {
            return Ok(false);
        }
        Ok(true)
    }

    /// Applies the line when it is the header's pen-up or pen-down command; true when it was.
    fn pen_command(&mut self, code: &str) -> bool {
        if self.pen_up_cmd.as_deref() == Some(code) {
            self.down = false;
            self.pen.lift();
            true
        } else if self.pen_down_cmd.as_deref() == Some(code) {
            self.down = true;
            true
        } else {
            false
        }
    }

    /// Applies the line's modal words (motion, dwell, units, distance mode, feed, pen change)
    /// and returns its position words; words not taken into account go to the note.
    fn modal_words(&mut self, words: &[(char, f64)]) -> LineWords {
        let mut line = LineWords {
            x: None,
            y: None,
            z: None,
            ij: (0.0, 0.0),
        };
        let mut motion = None;
        for &(letter, value) in words {
            match letter {
                'G' => {
                    // Whole numbers only: G17.1 and the like are not taken into account.
                    let whole = (value.fract() == 0.0 && (0.0..1000.0).contains(&value))
                        .then_some(value as u32);
                    match whole {
                        Some(m @ 0..=3) => motion = Some(m),
                        Some(4) => {
                            let p = words.iter().find(|w| w.0 == 'P').map_or(0.0, |w| w.1);
                            self.time += p.max(0.0);
                        }
                        Some(20) => self.scale = 25.4,
                        Some(21) => self.scale = 1.0,
                        Some(90) => self.absolute = true,
                        Some(91) => self.absolute = false,
                        Some(17 | 94) => {}
                        _ => {
                            self.ignored.insert(format!("G{value}"));
                        }
                    }
                }
                'X' => line.x = Some(value * self.scale),
                'Y' => line.y = Some(value * self.scale),
                'Z' => line.z = Some(value * self.scale),
                'I' => line.ij.0 = value * self.scale,
                'J' => line.ij.1 = value * self.scale,
                'F' => self.feed = value * self.scale,
                'M' if value == 0.0 || value == 1.0 => {
                    if self.tool_drew {
                        self.tool += 1;
                        self.tool_drew = false;
                    }
                    self.pen.lift();
                }
                'M' if [2.0, 3.0, 4.0, 5.0, 30.0].contains(&value) => {}
                'P' | 'S' | 'N' => {}
                other => {
                    self.ignored.insert(format!("{other}{value}"));
                }
            }
        }
        if let Some(m) = motion {
            self.mode = m;
        }
        line
    }

    /// Without a trazo header, a machine profile's servo sets the pen state: an `M3`/`M4 S`
    /// value nearer the pen-down value than the pen-up one lowers the pen.
    fn servo_pen(&mut self, words: &[(char, f64)]) {
        let (None, Some(PenLift::Servo { up, down })) = (&self.pen_up_cmd, self.options.gcode_pen)
        else {
            return;
        };
        let spindle = words
            .iter()
            .any(|w| w.0 == 'M' && (w.1 == 3.0 || w.1 == 4.0));
        if let Some(&(_, sv)) = words.iter().find(|w| w.0 == 'S').filter(|_| spindle) {
            let now_down = (sv - down).abs() < (sv - up).abs();
            if now_down != self.down {
                self.pen.lift();
            }
            self.down = now_down;
            self.servo = true;
        }
    }

    /// A `Z` word: its travel time, and (without a header or servo) the pen state it gives —
    /// nearer the profile's pen-down height than its pen-up one, else at or below 0.
    fn move_z(&mut self, nz: f64) {
        let nz = if self.absolute {
            nz
        } else {
            self.z.unwrap_or(0.0) + nz
        };
        self.uses_z = true;
        let speed = if self.mode == 0 {
            self.rapid
        } else {
            self.feed
        };
        self.time += (nz - self.z.unwrap_or(nz)).abs() / speed * 60.0;
        self.z = Some(nz);
        if self.pen_up_cmd.is_none() && !self.servo {
            let now_down = match self.options.gcode_pen {
                Some(PenLift::Z { up, down, .. }) => (nz - down).abs() < (nz - up).abs(),
                _ => nz <= 0.0,
            };
            if now_down != self.down {
                self.pen.lift();
            }
            self.down = now_down;
        }
    }

    /// An `X`/`Y` move or arc in the modal motion: its points (pen down or up), its time at
    /// the mode's speed, and the tool's layer when it first draws.
    fn move_xy(&mut self, line: &LineWords, at: impl Fn() -> Location) -> Result<()> {
        let from = self.pen.at();
        let to = if self.absolute {
            Point2::new(line.x.unwrap_or(from.x), line.y.unwrap_or(from.y))
        } else {
            from + Point2::new(line.x.unwrap_or(0.0), line.y.unwrap_or(0.0))
        };
        let drawing = if self.pen_up_cmd.is_some() || self.uses_z || self.servo {
            self.down
        } else {
            self.mode != 0
        };
        let speed = if self.mode == 0 {
            self.rapid
        } else {
            self.feed
        };
        if !(speed.is_finite() && speed > 0.0) {
            return Err(Error::parse(
                at(),
                format!("feed {speed}: expected a positive feed"),
            ));
        }
        let points = if self.mode == 2 || self.mode == 3 {
            arc(
                from,
                to,
                from + Point2::new(line.ij.0, line.ij.1),
                self.mode == 2,
                self.options.tolerance,
            )
        } else {
            vec![to]
        };
        if !self.pen.room_for(points.len()) {
            return Err(Builder::too_many(at()));
        }
        if drawing {
            self.start_tool_layer();
        }
        let layer = self.tool.min(self.plot.layers.len().saturating_sub(1));
        for p in points {
            self.time += self.pen.at().distance(p) / speed * 60.0;
            self.pen.move_to(layer, drawing, p);
        }
        Ok(())
    }

    /// Marks the tool as drawing, adding its layer (`tool N`, pen N) the first time.
    fn start_tool_layer(&mut self) {
        if !self.tool_drew && self.plot.layers.len() == self.tool {
            let pen = self.tool as u32 + 1;
            self.plot.layers.push(PlotLayer {
                name: format!("tool {pen}"),
                pen,
                color: super::hpgl::pen_color(pen),
            });
        }
        self.tool_drew = true;
    }

    /// The plot: its runs and marks, the file time, and a note of the words not taken into
    /// account.
    fn finish(mut self) -> Plot {
        let mut plot = self.plot;
        plot.marks = self.pen.take_marks();
        plot.runs = self.pen.finish();
        plot.file_time = Some(self.time);
        if !self.ignored.is_empty() {
            let list: Vec<_> = self.ignored.into_iter().collect();
            plot.notes.push(format!(
                "G-code words not taken into account: {}",
                list.join(" ")
            ));
        }
        plot
    }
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
