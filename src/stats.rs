//! Statistics of a drawing file: SVG, HP-GL, G-code or trazo JSON.
//!
//! [`stats_from_file`] reports layers, paths, segments, pen-down and pen-up length, pen lifts,
//! bounding box and an estimated plot time ([`StatsOptions`] speeds). Lengths are in mm:
//!
//! - **SVG** (parsed with the `svg` crate): `path` (M/L/H/V/Z absolute and relative; C/S/Q/T
//!   curves flattened into 16 chords each; A arcs counted as their chord, with a warning),
//!   `line`, `polyline`, `polygon` and `rect`. User units are converted to mm through the root
//!   `width`/`height` and `viewBox`; coordinates keep SVG's y-down frame. `transform`
//!   attributes are not applied (a warning says so). Layers are Inkscape layer groups (at
//!   least one when anything is drawn).
//! - **HP-GL**: `IN PU PD PA PR SP` (others such as `VS`, `PS` are skipped); plotter units are
//!   converted with [`StatsOptions::hpgl_unit_mm`]. Layers are the pens that drew.
//! - **G-code**: see [`gcode_stats`] (moves, arcs, dwells, feeds; the motion model's time).
//! - **JSON**: a drawing written by [`write_json`](crate::backend::json::write_json).
//!
//! For SVG and JSON the pen travels from the origin to each path in file order. Malformed
//! input (garbage, truncated files, `NaN`) gives an [`Error::Parse`] naming the file and line;
//! nothing here panics on input.

use crate::drawing::Polyline;
use crate::error::{Error, Location, Result};
use crate::geom::Point2;
use std::path::Path;

/// Speeds and units for [`stats_from_file_with`].
#[derive(Debug, Clone, PartialEq)]
pub struct StatsOptions {
    /// Drawing speed, mm/s. Default 40 (a typical pen plotter with fibre-tip pens).
    pub pen_down_speed: f64,
    /// Travel speed with the pen up, mm/s. Default 200.
    pub pen_up_speed: f64,
    /// Time of one pen lift and drop, s. Default 0.1.
    pub pen_lift_time: f64,
    /// Length of one HP-GL plotter unit, mm. Default 0.025.
    pub hpgl_unit_mm: f64,
}

impl Default for StatsOptions {
    fn default() -> Self {
        Self {
            pen_down_speed: 40.0,
            pen_up_speed: 200.0,
            pen_lift_time: 0.1,
            hpgl_unit_mm: 0.025,
        }
    }
}

/// What a drawing file contains.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Stats {
    /// Layers (SVG layer groups, HP-GL pens, JSON layers) that draw something.
    pub layers: usize,
    /// Pen-down runs.
    pub paths: usize,
    /// Straight segments.
    pub segments: usize,
    /// Drawn length, mm.
    pub pen_down: f64,
    /// Pen-up travel, mm.
    pub pen_up: f64,
    /// Pen lifts (one per path).
    pub pen_lifts: usize,
    /// Bounding box of the ink, mm, or `None` when nothing is drawn.
    pub bounds: Option<(Point2, Point2)>,
    /// Estimated plot time, s.
    pub plot_time: f64,
    /// Things the reader could not take into account.
    pub warnings: Vec<String>,
}

/// Pen tracker shared by the readers.
#[derive(Default)]
struct Pen {
    stats: Stats,
    at: Point2,
    down: bool,
    layer_drew: bool,
}

impl Pen {
    fn move_to(&mut self, p: Point2) {
        self.down = false;
        self.stats.pen_up += self.at.distance(p);
        self.at = p;
    }

    fn line_to(&mut self, p: Point2) {
        if !self.down {
            self.down = true;
            self.stats.paths += 1;
            self.stats.pen_lifts += 1;
            self.grow(self.at);
        }
        self.layer_drew = true;
        self.stats.segments += 1;
        self.stats.pen_down += self.at.distance(p);
        self.grow(p);
        self.at = p;
    }

    fn grow(&mut self, p: Point2) {
        self.stats.bounds = Some(match self.stats.bounds {
            None => (p, p),
            Some((lo, hi)) => (lo.min(p), hi.max(p)),
        });
    }

    fn end_layer(&mut self) {
        if self.layer_drew {
            self.stats.layers += 1;
        }
        self.layer_drew = false;
    }

    /// The plot time of what was drawn so far.
    fn time(&self, o: &StatsOptions) -> f64 {
        let s = &self.stats;
        s.pen_down / o.pen_down_speed
            + s.pen_up / o.pen_up_speed
            + s.pen_lifts as f64 * o.pen_lift_time
    }

    fn finish(mut self, o: &StatsOptions) -> Stats {
        self.end_layer();
        self.stats.plot_time = self.time(o);
        self.stats
    }
}

/// Statistics of `path` with the default [`StatsOptions`]; the format is chosen by extension
/// (`.svg`, `.hpgl`/`.plt`, `.json`).
///
/// # Errors
/// [`Error::Io`] if the file cannot be read, [`Error::Invalid`] for another extension,
/// [`Error::Parse`] with the line for malformed content.
pub fn stats_from_file(path: &Path) -> Result<Stats> {
    stats_from_file_with(path, &StatsOptions::default())
}

/// Statistics of `path` with `options` (see [`stats_from_file`]).
///
/// # Errors
/// As [`stats_from_file`], and [`Error::Invalid`] for non-positive speeds or unit.
pub fn stats_from_file_with(path: &Path, options: &StatsOptions) -> Result<Stats> {
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if !(positive(options.pen_down_speed)
        && positive(options.pen_up_speed)
        && positive(options.hpgl_unit_mm)
        && options.pen_lift_time.is_finite()
        && options.pen_lift_time >= 0.0)
    {
        return Err(Error::invalid("stats", "speeds and unit must be positive"));
    }
    use crate::backend::Format;
    let format = Format::from_path(path)?;
    if !matches!(
        format,
        Format::Svg | Format::Hpgl | Format::Json | Format::Gcode
    ) {
        return Err(Error::invalid(
            "stats",
            format!(
                "{}: stats reads SVG, HPGL (.hpgl, .plt), G-code (.gcode, .nc) and trazo JSON drawings, not this format",
                path.display()
            ),
        ));
    }
    let text = crate::input_text::read_text(path, crate::input_text::SIDE_FILE_LIMIT)?;
    match format {
        Format::Svg => svg_stats(&text, path, options),
        Format::Hpgl => hpgl_stats(&text, path, options),
        Format::Gcode => gcode_stats(&text, path, options),
        Format::Json => {
            let d = crate::backend::json::read_json(&text, path)?;
            let mut pen = Pen::default();
            for layer in &d.layers {
                // Outlined fills are stroked like closed polylines (as the SVG reader counts them).
                let outlines = layer
                    .fills
                    .iter()
                    .filter(|f| f.outline && f.points.len() >= 2)
                    .map(|f| Polyline::closed(f.points.clone()));
                let lines = layer
                    .polylines
                    .iter()
                    .filter(|l| l.points.len() >= 2)
                    .cloned();
                for line in outlines.chain(lines) {
                    pen.move_to(line.points[0]);
                    for (_, b) in line.segments() {
                        pen.line_to(b);
                    }
                }
                pen.end_layer();
            }
            Ok(pen.finish(options))
        }
        _ => Err(Error::invalid(
            "stats",
            format!("{}: no statistics for this format", path.display()),
        )),
    }
}

/// HP-GL statistics of `text` (see the module docs); `source` names it in errors.
///
/// # Errors
/// [`Error::Parse`] with the line of a bad parameter or an odd coordinate count.
pub fn hpgl_stats(text: &str, source: &Path, options: &StatsOptions) -> Result<Stats> {
    hpgl_stats_observed(text, source, options, &mut |_, _| {})
}

/// [`hpgl_stats`], calling `observe(offset, seconds)` at the start of each command with the
/// estimated plot time of everything before that byte offset.
fn hpgl_stats_observed(
    text: &str,
    source: &Path,
    options: &StatsOptions,
    observe: &mut dyn FnMut(usize, f64),
) -> Result<Stats> {
    let mut pen = Pen::default();
    let mut relative = false;
    let mut pen_used = std::collections::BTreeSet::new();
    let mut current_pen = 0u32;
    let bytes = text.as_bytes();
    let mut i = 0;
    let mut line = 1;
    let unit = options.hpgl_unit_mm;
    while i < bytes.len() {
        let c = bytes[i];
        if c == b'\n' {
            line += 1;
        }
        if c.is_ascii_alphabetic() {
            observe(i, pen.time(options));
        }
        if !c.is_ascii_alphabetic() {
            if c.is_ascii_whitespace() || c == b';' || c == b',' {
                i += 1;
                continue;
            }
            return Err(Error::parse(
                Location::new(source, line),
                format!("unexpected byte 0x{c:02x} at offset {i}; expected a command"),
            ));
        }
        if i + 1 >= bytes.len() || !bytes[i + 1].is_ascii_alphabetic() {
            return Err(Error::parse(
                Location::new(source, line),
                format!("truncated command at offset {i}"),
            ));
        }
        let cmd = [
            bytes[i].to_ascii_uppercase(),
            bytes[i + 1].to_ascii_uppercase(),
        ];
        i += 2;
        let start = i;
        let known = matches!(&cmd, b"IN" | b"PU" | b"PD" | b"PA" | b"PR" | b"SP");
        let param_byte = |b: u8| b.is_ascii_digit() || b" ,+-.\t\r\n".contains(&b);
        while i < bytes.len() && param_byte(bytes[i]) {
            i += 1;
        }
        let params_text = &text[start..i];
        let cmd_line = line;
        line += params_text.matches('\n').count();
        if known && i < bytes.len() && bytes[i] != b';' && !bytes[i].is_ascii_uppercase() {
            return Err(Error::parse(
                Location::new(source, line),
                format!(
                    "{}{}: unexpected {:?} at offset {i}; expected a number, ',' or ';'",
                    cmd[0] as char,
                    cmd[1] as char,
                    char::from(bytes[i])
                ),
            ));
        }
        if !known {
            // Skip to the terminator: other commands may take text or other parameters.
            while i < bytes.len() && bytes[i] != b';' && !bytes[i].is_ascii_uppercase() {
                if bytes[i] == b'\n' {
                    line += 1;
                }
                i += 1;
            }
        }
        if !known {
            // Skip other commands with their parameters (labels `LB` are not supported).
            if &cmd == b"LB" {
                return Err(Error::parse(
                    Location::new(source, cmd_line),
                    "LB labels are not supported",
                ));
            }
            continue;
        }
        let params = parse_params(params_text).map_err(|m| {
            Error::parse(
                Location::new(source, cmd_line),
                format!("{}{}: {m}", cmd[0] as char, cmd[1] as char),
            )
        })?;
        match &cmd {
            b"IN" => {
                relative = false;
                pen.move_to(pen.at);
                if current_pen != 0 {
                    pen.end_layer();
                }
                current_pen = 0;
            }
            b"SP" => {
                let n = params.first().copied().unwrap_or(0.0);
                pen.move_to(pen.at);
                current_pen = n as u32;
            }
            _ => {
                match &cmd {
                    b"PA" => relative = false,
                    b"PR" => relative = true,
                    b"PU" => pen.down = false,
                    _ => {}
                }
                if params.len() % 2 != 0 {
                    return Err(Error::parse(
                        Location::new(source, cmd_line),
                        format!(
                            "{}{}: odd number of coordinates",
                            cmd[0] as char, cmd[1] as char
                        ),
                    ));
                }
                let drawing = &cmd == b"PD" || (matches!(&cmd, b"PA" | b"PR") && pen.down);
                if &cmd == b"PD" && params.is_empty() && !pen.down {
                    // Pen down in place: a dot is drawn only by the next move; count the path.
                    pen.down = true;
                    pen.stats.paths += 1;
                    pen.stats.pen_lifts += 1;
                }
                for xy in params.chunks(2) {
                    let q = Point2::new(xy[0], xy[1]) * unit;
                    let p = if relative { pen.at + q } else { q };
                    if drawing {
                        pen.line_to(p);
                        pen_used.insert(current_pen);
                    } else {
                        pen.move_to(p);
                    }
                }
                if &cmd == b"PD" {
                    pen.down = true;
                }
            }
        }
    }
    observe(bytes.len(), pen.time(options));
    let mut stats = pen.finish(options);
    stats.layers = pen_used.len();
    Ok(stats)
}

pub(crate) fn parse_params(s: &str) -> std::result::Result<Vec<f64>, String> {
    s.split(|c: char| c == ',' || c.is_ascii_whitespace())
        .filter(|t| !t.is_empty())
        .map(|t| {
            let ok = t
                .bytes()
                .all(|b| b.is_ascii_digit() || matches!(b, b'-' | b'+' | b'.'));
            match t.parse::<f64>() {
                Ok(v) if ok && v.is_finite() => Ok(v),
                _ => Err(format!(
                    "'{}' is not a finite number",
                    crate::input_text::quote(t)
                )),
            }
        })
        .collect()
}

/// The motion model's time line of an HP-GL (`hpgl`) or G-code file: `(offset, seconds)` pairs
/// in increasing offset, the estimated plot time of everything before each byte offset (one
/// pair at the start of each command, and one at the end of the text). Used for the ETA of
/// [`crate::send`].
///
/// # Errors
/// As [`hpgl_stats`] and [`gcode_stats`].
pub fn plot_timeline(
    text: &str,
    source: &Path,
    hpgl: bool,
    options: &StatsOptions,
) -> Result<Vec<(usize, f64)>> {
    let mut out = Vec::new();
    let mut observe = |offset, time| out.push((offset, time));
    if hpgl {
        hpgl_stats_observed(text, source, options, &mut observe)?;
    } else {
        gcode::gcode_stats_observed(text, source, options, &mut observe)?;
    }
    Ok(out)
}

mod svg;
pub use svg::svg_stats;

pub(crate) mod gcode;
pub use gcode::gcode_stats;

#[cfg(test)]
mod tests {
    use super::*;

    fn hp(text: &str) -> Result<Stats> {
        let o = StatsOptions {
            hpgl_unit_mm: 1.0,
            ..StatsOptions::default()
        };
        hpgl_stats(text, Path::new("t.hpgl"), &o)
    }

    #[test]
    fn hpgl_absolute_and_relative() {
        let s =
            hp("IN;SP1;PU0,0;PD10,0,10,10;PU20,10;PD20,0;SP2;PR;PU0,-0;PD-20,0;PA;PU0,0;SP0;\n")
                .unwrap();
        assert_eq!((s.layers, s.paths, s.segments, s.pen_lifts), (2, 3, 4, 3));
        assert_eq!(s.pen_down, 50.0);
        assert_eq!(s.pen_up, 10.0 + 0.0 + 0.0);
        assert_eq!(
            s.bounds,
            Some((Point2::new(0.0, 0.0), Point2::new(20.0, 10.0)))
        );
        let t = 50.0 / 40.0 + 10.0 / 200.0 + 3.0 * 0.1;
        assert!((s.plot_time - t).abs() < 1e-12);
    }

    #[test]
    fn timeline_adds_up_to_the_plot_time() {
        let o = StatsOptions::default();
        let text = "IN;SP1;PU0,0;PD400,0;\nPU800,0;PD800,400;SP0;";
        let tl = plot_timeline(text, Path::new("t.hpgl"), true, &o).unwrap();
        let total = hpgl_stats(text, Path::new("t.hpgl"), &o).unwrap().plot_time;
        assert_eq!(tl.first(), Some(&(0, 0.0)));
        assert_eq!(tl.last(), Some(&(text.len(), total)));
        assert!(tl.windows(2).all(|w| w[0].0 < w[1].0 && w[0].1 <= w[1].1));
        // Before `PU800,0;` the 10 mm line (0.25 s) and its pen lift (0.1 s) are done.
        let at = text.find("PU800").unwrap();
        let t = tl.iter().find(|(o, _)| *o == at).unwrap().1;
        assert!((t - 0.35).abs() < 1e-12, "{t}");
        let g = "G21\r\nG1 X10 F600\r\nG1 X20\r\n";
        let tl = plot_timeline(g, Path::new("t.gcode"), false, &o).unwrap();
        let offsets: Vec<_> = tl.iter().map(|p| p.0).collect();
        assert_eq!(offsets, [0, 5, 18, g.len()]);
        assert_eq!(tl[2].1, 1.0);
        assert_eq!(tl[3].1, 2.0);
    }

    #[test]
    fn hpgl_errors_name_the_line() {
        let e = hp("IN;\nSP1;\nPDnan,0;\n").unwrap_err().to_string();
        assert!(e.starts_with("t.hpgl:3:") && e.contains("offset 11"), "{e}");
        assert!(hp("IN;PD1,2,3;").is_err(), "odd count");
        assert!(hp("IN;P").is_err(), "truncated");
        assert!(hp("\u{1}\u{2}garbage").is_err());
        assert!(hp("IN;PD1e400,0;").is_err(), "exponent");
        assert!(
            hp(&format!("IN;PD{},0;", "9".repeat(400))).is_err(),
            "overflow"
        );
        // Unknown commands are skipped with their parameters.
        assert_eq!(
            hp("IN;VS10;LBtext;\nSP1;PD3,4;").map(|s| s.pen_down).ok(),
            None,
            "LB refused"
        );
        assert_eq!(hp("IN;VS10;PS4;SP1;PD3,4;").unwrap().pen_down, 5.0);
        // A truncated last command without ';' is still read.
        assert_eq!(hp("IN;SP1;PD3,4").unwrap().pen_down, 5.0);
    }
}
