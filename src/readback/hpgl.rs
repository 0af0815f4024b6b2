//! HP-GL read back: pen moves, pens, line types and arcs.
//!
//! Instructions taken into account:
//!
//! - `IN` (initialise: absolute, pen up, no pen), `SP n` (select pen; each pen that draws is a
//!   layer `pen n`), `PU`/`PD` with or without coordinates, `PA`/`PR` (absolute/relative);
//! - `LT` (line type): strokes drawn with a dashed type are measured as solid lines, with a
//!   note giving their count;
//! - `CI r[,chord]` (circle about the pen: the pen travels up to `(x + r, y)`, draws the circle
//!   counter-clockwise, lifts and returns to the centre, then takes its former state),
//!   `AA x,y,sweep[,chord]` and `AR dx,dy,sweep[,chord]` (arc about an absolute or relative
//!   centre, from the pen, `sweep` degrees counter-clockwise, drawn if the pen is down). Arcs
//!   are flattened within [`ReadOptions::tolerance`] ([`crate::curve::arc`]), not with
//!   the file's chord angle: the length measured is the arc's (a 5° chord polygon is 0.03 %
//!   shorter).
//!
//! Every other instruction (`VS`, `PS`, `SC`, …) is skipped with its parameters and counted in
//! a note: `SC` and `IP` scaling, for example, are not applied. `LB` labels are refused (their
//! text has no terminator this reader could trust). Coordinates are plotter units, converted
//! with [`ReadOptions::hpgl_unit_mm`]; the pen starts at the origin.

use super::{Builder, Plot, PlotLayer, ReadOptions};
use crate::drawing::Color;
use crate::error::{Error, Location, Result};
use crate::geom::Point2;
use std::collections::BTreeMap;
use std::path::Path;

/// Reads HP-GL text into a plot; `source` names it in errors.
///
/// # Errors
/// [`Error::Parse`] with the line of a bad byte, a bad parameter, an odd coordinate count, a
/// truncated instruction, an `LB` label or a plot over [`super::MAX_PLOT_POINTS`].
pub fn read_hpgl(text: &str, source: &Path, options: &ReadOptions) -> Result<Plot> {
    let mut reader = Reader {
        builder: Builder::new(Point2::ZERO),
        unit: options.hpgl_unit_mm,
        tolerance: options.tolerance,
        relative: false,
        down: false,
        pen: 0,
        dashed: false,
        dashed_strokes: 0,
        layers: BTreeMap::new(),
        order: Vec::new(),
        skipped: BTreeMap::new(),
        last_layer: 0,
    };
    let bytes = text.as_bytes();
    let mut i = 0;
    let mut line = 1;
    while i < bytes.len() {
        let c = bytes[i];
        if c == b'\n' {
            line += 1;
        }
        if !c.is_ascii_alphabetic() {
            if c.is_ascii_whitespace() || c == b';' || c == b',' {
                i += 1;
                continue;
            }
            return Err(Error::parse(
                Location::new(source, line),
                format!("unexpected byte 0x{c:02x} at offset {i}; expected an instruction"),
            ));
        }
        reader.builder.mark(i);
        if i + 1 >= bytes.len() || !bytes[i + 1].is_ascii_alphabetic() {
            return Err(Error::parse(
                Location::new(source, line),
                format!("truncated instruction at offset {i}"),
            ));
        }
        let cmd = [
            bytes[i].to_ascii_uppercase(),
            bytes[i + 1].to_ascii_uppercase(),
        ];
        let name = format!("{}{}", cmd[0] as char, cmd[1] as char);
        i += 2;
        let start = i;
        let known = matches!(
            &cmd,
            b"IN" | b"PU" | b"PD" | b"PA" | b"PR" | b"SP" | b"LT" | b"CI" | b"AA" | b"AR"
        );
        let param_byte = |b: u8| b.is_ascii_digit() || b" ,+-.\t\r\n".contains(&b);
        while i < bytes.len() && param_byte(bytes[i]) {
            i += 1;
        }
        let params_text = &text[start..i];
        let cmd_line = line;
        line += params_text.matches('\n').count();
        let at = Location::new(source, cmd_line);
        if !known {
            if &cmd == b"LB" {
                return Err(Error::parse(at, "LB labels are not supported"));
            }
            // Skip to the terminator: other instructions may take text or other parameters.
            while i < bytes.len() && bytes[i] != b';' && !bytes[i].is_ascii_uppercase() {
                if bytes[i] == b'\n' {
                    line += 1;
                }
                i += 1;
            }
            *reader.skipped.entry(name).or_insert(0usize) += 1;
            continue;
        }
        if i < bytes.len() && bytes[i] != b';' && !bytes[i].is_ascii_uppercase() {
            return Err(Error::parse(
                Location::new(source, line),
                format!(
                    "{name}: unexpected {:?} at offset {i}; expected a number, ',' or ';'",
                    char::from(bytes[i])
                ),
            ));
        }
        let params = parse_params(params_text)
            .map_err(|m| Error::parse(at.clone(), format!("{name}: {m}")))?;
        reader.instruction(cmd, &params).map_err(|m| match m {
            Problem::Message(m) => Error::parse(at.clone(), format!("{name}: {m}")),
            Problem::TooMany => Builder::too_many(at.clone()),
        })?;
    }
    Ok(reader.finish())
}

enum Problem {
    Message(String),
    TooMany,
}

struct Reader {
    builder: Builder,
    unit: f64,
    tolerance: f64,
    relative: bool,
    down: bool,
    pen: u32,
    dashed: bool,
    dashed_strokes: usize,
    /// Pen number → layer index.
    layers: BTreeMap<u32, usize>,
    /// Pen numbers in order of first use.
    order: Vec<u32>,
    /// Skipped instructions and their counts.
    skipped: BTreeMap<String, usize>,
    /// Layer of the last stroke.
    last_layer: usize,
}

impl Reader {
    fn layer(&mut self) -> usize {
        let next = self.order.len();
        let pen = self.pen;
        let layer = *self.layers.entry(pen).or_insert(next);
        if layer == next {
            self.order.push(pen);
        }
        self.last_layer = layer;
        layer
    }

    /// Moves the pen; travel keeps the layer of the last stroke (pens that never draw make no
    /// layer).
    fn go(&mut self, p: Point2, down: bool) {
        let layer = if down { self.layer() } else { self.last_layer };
        self.builder.move_to(layer, down, p);
    }

    fn instruction(&mut self, cmd: [u8; 2], params: &[f64]) -> std::result::Result<(), Problem> {
        let msg = |m: &str| Problem::Message(m.to_string());
        match &cmd {
            b"IN" => {
                self.relative = false;
                self.lift();
                self.pen = 0;
                self.dashed = false;
            }
            b"SP" => {
                self.lift();
                let n = params.first().copied().unwrap_or(0.0);
                if !(n.fract() == 0.0 && (0.0..=1000.0).contains(&n)) {
                    return Err(msg("expected a pen number 0 to 1000"));
                }
                self.pen = n as u32;
            }
            b"LT" => self.dashed = !params.is_empty(),
            b"CI" => {
                let r = params.first().ok_or_else(|| msg("expected a radius"))? * self.unit;
                let centre = self.builder.at();
                let was_down = self.down;
                let circle = self.arc_points(centre, r.abs(), 0.0, 360.0)?;
                self.lift();
                self.go(circle[0], false);
                self.start_stroke();
                for &p in &circle[1..] {
                    self.go(p, true);
                }
                self.lift();
                self.go(centre, false);
                if was_down {
                    self.start_stroke();
                }
            }
            b"AA" | b"AR" => {
                if params.len() < 3 {
                    return Err(msg("expected x, y and a sweep angle"));
                }
                let q = Point2::new(params[0], params[1]) * self.unit;
                let from = self.builder.at();
                let centre = if &cmd == b"AR" { from + q } else { q };
                let r = from.distance(centre);
                let start = (from - centre).to_angle().to_degrees();
                let points = self.arc_points(centre, r, start, params[2])?;
                let down = self.down;
                for &p in &points[1..] {
                    self.go(p, down);
                }
            }
            _ => {
                match &cmd {
                    b"PA" => self.relative = false,
                    b"PR" => self.relative = true,
                    b"PU" => self.lift(),
                    _ => {}
                }
                if params.len() % 2 != 0 {
                    return Err(msg("odd number of coordinates"));
                }
                if &cmd == b"PD" && !self.down {
                    self.start_stroke();
                }
                if !self.builder.room_for(params.len() / 2) {
                    return Err(Problem::TooMany);
                }
                for xy in params.chunks(2) {
                    let q = Point2::new(xy[0], xy[1]) * self.unit;
                    let p = if self.relative {
                        self.builder.at() + q
                    } else {
                        q
                    };
                    let down = self.down;
                    self.go(p, down);
                }
            }
        }
        Ok(())
    }

    /// Lowers the pen where it is (a stroke starts).
    fn start_stroke(&mut self) {
        let layer = self.layer();
        self.down = true;
        if self.dashed {
            self.dashed_strokes += 1;
        }
        self.builder.lift();
        self.builder.pen_down_here(layer);
    }

    fn lift(&mut self) {
        self.down = false;
        self.builder.lift();
    }

    /// Points of the arc about `centre` from angle `start` through `sweep` degrees.
    fn arc_points(
        &self,
        centre: Point2,
        radius: f64,
        start: f64,
        sweep: f64,
    ) -> std::result::Result<Vec<Point2>, Problem> {
        if !radius.is_finite() || radius == 0.0 {
            return Ok(vec![centre + Point2::new(radius, 0.0); 2]);
        }
        // Chord count of `crate::curve::arc`, checked against the limit before allocating.
        let theta = if self.tolerance >= radius {
            std::f64::consts::FRAC_PI_2
        } else {
            2.0 * (1.0 - self.tolerance / radius).acos()
        };
        let steps = sweep.to_radians().abs() / theta.clamp(1e-12, std::f64::consts::FRAC_PI_2);
        if !(steps.is_finite() && self.builder.room_for((steps as usize).saturating_add(2))) {
            return Err(Problem::TooMany);
        }
        crate::curve::arc(
            centre,
            radius,
            start.to_radians(),
            sweep.to_radians(),
            self.tolerance,
        )
        .map_err(|e| Problem::Message(e.to_string()))
    }

    fn finish(mut self) -> Plot {
        let marks = self.builder.take_marks();
        let mut plot = Plot {
            marks,
            layers: self
                .order
                .iter()
                .map(|&pen| PlotLayer {
                    name: format!("pen {pen}"),
                    pen,
                    color: pen_color(pen),
                })
                .collect(),
            runs: self.builder.finish(),
            ..Plot::default()
        };
        if self.dashed_strokes > 0 {
            plot.notes.push(format!(
                "{} stroke(s) drawn with a dashed line type (LT) measured as solid lines",
                self.dashed_strokes
            ));
        }
        if !self.skipped.is_empty() {
            let list: Vec<String> = self
                .skipped
                .iter()
                .map(|(k, n)| format!("{k}×{n}"))
                .collect();
            plot.notes.push(format!(
                "HP-GL instructions not taken into account: {}",
                list.join(" ")
            ));
        }
        plot
    }
}

/// Preview colours of HP-GL pens 1–8 (the usual carousel: black, red, green, blue, …).
pub fn pen_color(pen: u32) -> Color {
    const COLORS: [Color; 8] = [
        Color::rgb(0, 0, 0),
        Color::rgb(200, 30, 30),
        Color::rgb(30, 140, 50),
        Color::rgb(30, 70, 200),
        Color::rgb(200, 120, 0),
        Color::rgb(140, 40, 160),
        Color::rgb(0, 140, 150),
        Color::rgb(110, 110, 110),
    ];
    COLORS[(pen.max(1) as usize - 1) % COLORS.len()]
}

/// Largest parameter magnitude: HP-GL's coordinate range, 2³⁰ − 1 plotter units.
const MAX_PARAMETER: f64 = 1_073_741_823.0;

pub(crate) fn parse_params(s: &str) -> std::result::Result<Vec<f64>, String> {
    s.split(|c: char| c == ',' || c.is_ascii_whitespace())
        .filter(|t| !t.is_empty())
        .map(|t| {
            let ok = t
                .bytes()
                .all(|b| b.is_ascii_digit() || matches!(b, b'-' | b'+' | b'.'));
            match t.parse::<f64>() {
                Ok(v) if ok && v.abs() <= MAX_PARAMETER => Ok(v),
                Ok(v) if ok && v.is_finite() => Err(format!(
                    "'{}' is outside HP-GL's range of ±{MAX_PARAMETER}",
                    crate::input_text::quote(t)
                )),
                _ => Err(format!(
                    "'{}' is not a finite number",
                    crate::input_text::quote(t)
                )),
            }
        })
        .collect()
}
