//! G-code backend for GRBL-style pen plotters.
//!
//! The program, one command per line:
//!
//! ```text
//! ; trazo G-code for grbl-servo
//! ; trazo pen-up: M3 S0
//! ; trazo pen-down: M3 S90
//! G21 G90                 millimetres, absolute
//! M3 S0                   pen up (or G0 Z<up>), then G4 P<dwell> when the profile has one
//! ; layer 'name' pen 1
//! G0 X.. Y..              travel (G1 X.. Y.. F<travel> when the profile has a travel feed)
//! M3 S90                  pen down (or G1 Z<down> F<feed>), G4 P<dwell>
//! G1 X.. Y.. F<draw>      drawing; F only on the first move after a pen-down
//! …
//! M0 ; change to pen 2 …  at the park position, before a layer with another pen
//! G0 X<park> Y<park>
//! M2
//! ```
//!
//! Page millimetres are mapped to machine millimetres by the profile's origin and axis
//! directions ([`GcodeProfile::to_machine`]); geometry outside the profile's bed is clipped
//! exactly and reported in the returned warnings with the length removed. The header comments
//! let [`crate::stats`] read the pen state back. Coordinates have the profile's decimals, never
//! `-0`; the same drawing gives the same bytes.

use crate::device::gcode::{self, GcodeProfile, PenLift};
use crate::drawing::{Drawing, Polyline};
use crate::error::{Error, Result};
use crate::geom::clip::{clip_segment, Rect};
use crate::geom::Point2;
use std::io::Write;

use crate::number::{fixed, push_fixed};

/// Options of the G-code writer.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct GcodeOptions {
    /// The machine. Default: the built-in `grbl-servo`.
    pub device: GcodeProfile,
    /// Turn the page 90° onto the bed; `None` (default) turns it when it fits the bed only
    /// turned ([`GcodeProfile::turns_page`]: a portrait page on a landscape bed).
    pub rotate: Option<bool>,
}

impl Default for GcodeOptions {
    fn default() -> Self {
        let device = gcode::find(&gcode::builtin_profiles(), "grbl-servo").unwrap_or_else(|_| {
            GcodeProfile {
                name: "grbl-servo".into(),
                description: String::new(),
                pen: PenLift::Servo {
                    up: 0.0,
                    down: 90.0,
                },
                draw_feed: 2000.0,
                travel_feed: None,
                rapid_feed: 3000.0,
                pen_dwell: 0.0,
                origin: gcode::GcodeOrigin::BottomLeft,
                x_right: true,
                y_up: true,
                bed: [0.0, 0.0, 297.0, 210.0],
                park: None,
                pens: 1,
                decimals: 3,
            }
        });
        Self {
            device,
            rotate: None,
        }
    }
}

impl GcodeOptions {
    /// With another machine profile.
    #[must_use]
    pub fn with_device(mut self, device: GcodeProfile) -> Self {
        self.device = device;
        self
    }

    /// With the page turned onto the bed or not (`None`: when it fits only turned).
    #[must_use]
    pub fn with_rotate(mut self, rotate: Option<bool>) -> Self {
        self.rotate = rotate;
        self
    }

    /// Whether a `width × height` page is turned 90° onto the bed.
    pub fn turns_page(&self, width: f64, height: f64) -> bool {
        self.rotate
            .unwrap_or_else(|| self.device.turns_page(width, height))
    }
}

/// Writes `drawing` as G-code and returns the warnings (clipped geometry, ignored fills).
///
/// # Errors
/// [`Error::Invalid`] for non-finite coordinates or a bad profile (nothing is written then);
/// [`Error::Write`] when `out` fails.
pub fn write_gcode(
    drawing: &Drawing,
    options: &GcodeOptions,
    mut out: impl Write,
) -> Result<Vec<String>> {
    let (text, warnings) = gcode_string(drawing, options)?;
    out.write_all(text.as_bytes())?;
    Ok(warnings)
}

/// The G-code program as a string with its warnings (see [`write_gcode`]).
///
/// # Errors
/// As [`write_gcode`].
pub fn gcode_string(drawing: &Drawing, options: &GcodeOptions) -> Result<(String, Vec<String>)> {
    drawing.validate()?;
    let dev = &options.device;
    dev.validate()?;
    let (w, h) = (drawing.page.width, drawing.page.height);
    // A turned page: (x, y) on the w × h page is (y, w − x) on the h × w page on the bed.
    let turned = options.turns_page(w, h);
    let (bed_w, bed_h) = if turned { (h, w) } else { (w, h) };
    let onto_bed = |p: Point2| {
        if turned {
            Point2::new(p.y, w - p.x)
        } else {
            p
        }
    };
    let [x0, y0, x1, y1] = dev.bed;
    let bed = Rect {
        min: Point2::new(x0, y0),
        max: Point2::new(x1, y1),
    };
    let mut g = Program::new(dev);
    let mut warnings = Vec::new();
    g.line(&format!("; trazo G-code for {}", dev.name));
    let (up, down) = (g.dev.pen_up_command(), g.dev.pen_down_command());
    g.line(&format!("; trazo pen-up: {up}"));
    g.line(&format!("; trazo pen-down: {down}"));
    if dev.travel_feed.is_none() {
        g.line(&format!("; trazo rapid: {}", fixed(dev.rapid_feed, 1)));
    }
    if turned {
        g.line("; trazo page turned 90° onto the bed");
    }
    g.line("G21 G90");
    g.pen_up();
    let mut pen: Option<u32> = None;
    for layer in &drawing.layers {
        if !layer.fills.is_empty() {
            warnings.push(format!("layer '{}': fills are not plotted", layer.name));
        }
        if layer.polylines.iter().all(|p| p.points.is_empty()) {
            continue;
        }
        let n = layer.pen.number;
        if n == 0 {
            return Err(Error::invalid(
                "pen",
                format!("layer '{}': pen 0; pens start at 1", layer.name),
            ));
        }
        if pen.is_some_and(|p| p != n) {
            g.park();
            g.line(&format!(
                "M0 ; change to pen {n} for layer '{}', then resume",
                sanitize(&layer.name)
            ));
        }
        pen = Some(n);
        g.line(&format!("; layer '{}' pen {n}", sanitize(&layer.name)));
        let (mut segments, mut lost) = (0usize, 0.0f64);
        for line in &layer.polylines {
            let machine: Vec<Point2> = line
                .points
                .iter()
                .map(|p| dev.to_machine(onto_bed(*p), bed_w, bed_h))
                .collect();
            let mline = Polyline {
                points: machine,
                closed: line.closed,
            };
            plot(&mut g, &mline, &bed, &mut segments, &mut lost);
        }
        if segments > 0 {
            warnings.push(format!(
                "layer '{}': {segments} segment(s) outside the bed of {} were clipped ({} mm of line removed)",
                layer.name,
                dev.name,
                fixed(lost, 3)
            ));
        }
    }
    g.park();
    g.line("M2");
    Ok((g.text, warnings))
}

/// A layer name safe inside a G-code comment (no line breaks, no parentheses, ASCII).
fn sanitize(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_graphic() && c != '(' && c != ')' || c == ' ' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// Plots `line` (machine mm), clipped to `bed`.
fn plot(g: &mut Program<'_>, line: &Polyline, bed: &Rect, segments: &mut usize, lost: &mut f64) {
    if line.points.len() == 1 {
        if bed.contains(line.points[0]) {
            g.travel(line.points[0]);
            g.pen_down();
            g.pen_up();
        } else {
            *segments += 1;
        }
        return;
    }
    for (a, b) in line.segments() {
        match clip_segment(a, b, bed) {
            Some((ca, cb)) => {
                let gone = (b - a).length() - (cb - ca).length();
                if gone > 1e-9 * (1.0 + (b - a).length()) {
                    *segments += 1;
                    *lost += gone;
                }
                if !g.down || g.at != ca {
                    g.pen_up();
                    g.travel(ca);
                    g.pen_down();
                }
                g.draw(cb);
                if cb != b {
                    g.pen_up();
                }
            }
            None => {
                *segments += 1;
                *lost += (b - a).length();
                g.pen_up();
            }
        }
    }
    g.pen_up();
}

struct Program<'a> {
    text: String,
    dev: &'a GcodeProfile,
    at: Point2,
    down: bool,
    feed_set: bool,
}

impl<'a> Program<'a> {
    fn new(dev: &'a GcodeProfile) -> Self {
        Self {
            text: String::new(),
            dev,
            at: Point2::ZERO,
            down: true, // so that the first pen_up is written
            feed_set: false,
        }
    }

    fn line(&mut self, s: &str) {
        self.text.push_str(s);
        self.text.push('\n');
    }

    fn dwell(&mut self) {
        if self.dev.pen_dwell > 0.0 {
            let s = format!("G4 P{}", fixed(self.dev.pen_dwell, 3));
            self.line(&s);
        }
    }

    fn pen_up(&mut self) {
        if self.down {
            let s = self.dev.pen_up_command();
            self.line(&s);
            self.dwell();
            self.down = false;
        }
    }

    fn pen_down(&mut self) {
        if !self.down {
            let s = self.dev.pen_down_command();
            self.line(&s);
            self.dwell();
            self.down = true;
            self.feed_set = false;
        }
    }

    fn xy(&mut self, p: Point2) {
        self.text.push_str(" X");
        push_fixed(&mut self.text, p.x, self.dev.decimals);
        self.text.push_str(" Y");
        push_fixed(&mut self.text, p.y, self.dev.decimals);
    }

    fn travel(&mut self, p: Point2) {
        match self.dev.travel_feed {
            Some(f) => {
                self.text.push_str("G1");
                self.xy(p);
                self.text.push_str(" F");
                push_fixed(&mut self.text, f, 1);
            }
            None => {
                self.text.push_str("G0");
                self.xy(p);
            }
        }
        self.text.push('\n');
        self.at = p;
    }

    fn draw(&mut self, p: Point2) {
        self.text.push_str("G1");
        self.xy(p);
        if !self.feed_set {
            self.text.push_str(" F");
            push_fixed(&mut self.text, self.dev.draw_feed, 1);
            self.feed_set = true;
        }
        self.text.push('\n');
        self.at = p;
    }

    fn park(&mut self) {
        self.pen_up();
        let [x, y] = self.dev.park.unwrap_or([0.0, 0.0]);
        self.travel(Point2::new(x, y));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drawing::Pen;

    fn drawing() -> Drawing {
        let mut d = Drawing::new(100.0, 50.0);
        d.layer_mut("outline", Pen::default())
            .polylines
            .push(Polyline::closed(vec![
                Point2::new(10.0, 10.0),
                Point2::new(20.5, 10.0),
                Point2::new(20.5, 20.0),
            ]));
        d.layer_mut(
            "hatch",
            Pen {
                number: 2,
                ..Pen::default()
            },
        )
        .polylines
        .push(Polyline::open(vec![
            Point2::new(1.0 / 3.0, 1.0),
            Point2::new(5.0, 1.0),
        ]));
        d
    }

    fn profile(name: &str) -> GcodeProfile {
        gcode::find(&gcode::builtin_profiles(), name).unwrap()
    }

    #[test]
    fn golden_grbl_servo() {
        let (text, warnings) = gcode_string(&drawing(), &GcodeOptions::default()).unwrap();
        assert!(warnings.is_empty());
        assert_eq!(
            text,
            "; trazo G-code for grbl-servo\n; trazo pen-up: M3 S0\n; trazo pen-down: M3 S90\n\
             G21 G90\nM3 S0\nG4 P0.15\n; layer 'outline' pen 1\nG1 X10 Y10 F5000\nM3 S90\n\
             G4 P0.15\nG1 X20.5 Y10 F2000\nG1 X20.5 Y20\nG1 X10 Y10\nM3 S0\nG4 P0.15\n\
             G1 X0 Y0 F5000\nM0 ; change to pen 2 for layer 'hatch', then resume\n\
             ; layer 'hatch' pen 2\nG1 X0.333 Y1 F5000\nM3 S90\nG4 P0.15\nG1 X5 Y1 F2000\n\
             M3 S0\nG4 P0.15\nG1 X0 Y0 F5000\nM2\n"
        );
    }

    #[test]
    fn golden_grbl_z_top_left_origin_y_down() {
        let mut d = drawing();
        d.layers.truncate(1);
        let opts = GcodeOptions::default().with_device(profile("grbl-z"));
        let (text, _) = gcode_string(&d, &opts).unwrap();
        assert_eq!(
            text,
            "; trazo G-code for grbl-z\n; trazo pen-up: G0 Z5\n; trazo pen-down: G1 Z0 F1000\n\
             ; trazo rapid: 4000\nG21 G90\nG0 Z5\n; layer 'outline' pen 1\nG0 X10 Y40\n\
             G1 Z0 F1000\nG1 X20.5 Y40 F1500\nG1 X20.5 Y30\nG1 X10 Y40\nG0 Z5\nG0 X0 Y0\nM2\n"
        );
    }

    #[test]
    fn outside_the_bed_is_clipped_with_the_length() {
        let mut d = Drawing::new(400.0, 100.0);
        d.layer_mut("a", Pen::default())
            .polylines
            .push(Polyline::open(vec![
                Point2::new(280.0, 10.0),
                Point2::new(320.0, 10.0),
                Point2::new(320.0, 20.0),
                Point2::new(280.0, 20.0),
            ]));
        let (text, warnings) = gcode_string(&d, &GcodeOptions::default()).unwrap();
        assert!(text.contains("G1 X297 Y10 F2000\nM3 S0"), "{text}");
        assert!(
            text.contains("G1 X297 Y20 F5000\nM3 S90\nG4 P0.15\nG1 X280 Y20"),
            "{text}"
        );
        assert_eq!(warnings.len(), 1);
        assert!(
            warnings[0].contains("3 segment(s)") && warnings[0].contains("(56 mm of line removed)"),
            "{warnings:?}"
        );
    }

    #[test]
    fn a_portrait_page_is_turned_onto_a_landscape_bed() {
        // An A4 portrait frame 5 mm inside the page, and a mark near its top-left corner.
        let mut d = Drawing::new(210.0, 297.0);
        let layer = d.layer_mut("frame", Pen::default());
        layer.polylines.push(Polyline::closed(vec![
            Point2::new(5.0, 5.0),
            Point2::new(205.0, 5.0),
            Point2::new(205.0, 292.0),
            Point2::new(5.0, 292.0),
        ]));
        layer.polylines.push(Polyline::open(vec![
            Point2::new(10.0, 280.0),
            Point2::new(20.0, 280.0),
        ]));
        // grbl-servo's bed is A4 landscape: the page is turned; grbl-z's is A3: it fits as is.
        for (name, turned) in [("grbl-servo", true), ("grbl-z", false)] {
            let options = GcodeOptions::default().with_device(profile(name));
            assert_eq!(options.turns_page(210.0, 297.0), turned, "{name}");
            let (text, warnings) = gcode_string(&d, &options).unwrap();
            assert!(warnings.is_empty(), "{name}: nothing clipped: {warnings:?}");
            assert_eq!(
                text.contains("; trazo page turned 90° onto the bed"),
                turned
            );
            // Every coordinate lies on the bed.
            let [x0, y0, x1, y1] = options.device.bed;
            let coord = |word: &str, axis: char| word.strip_prefix(axis)?.parse::<f64>().ok();
            for line in text
                .lines()
                .filter(|l| l.starts_with("G0") || l.starts_with("G1"))
            {
                for word in line.split_whitespace() {
                    if let Some(x) = coord(word, 'X') {
                        assert!((x0 - 1e-9..=x1 + 1e-9).contains(&x), "{name}: {line}");
                    }
                    if let Some(y) = coord(word, 'Y') {
                        assert!((y0 - 1e-9..=y1 + 1e-9).contains(&y), "{name}: {line}");
                    }
                }
            }
        }
        // The page is turned clockwise: the mark at the top left of the portrait page comes to
        // the top right of the landscape bed, running down.
        let (text, _) = gcode_string(&d, &GcodeOptions::default()).unwrap();
        assert!(
            text.contains("X280 Y200") && text.contains("X280 Y190"),
            "{text}"
        );
        // Not turned when told so: the top of the page is clipped, with a warning.
        let flat = GcodeOptions::default().with_rotate(Some(false));
        let (_, warnings) = gcode_string(&d, &flat).unwrap();
        assert_eq!(warnings.len(), 1, "{warnings:?}");
        // A page that fits as it is stays as it is.
        assert!(!GcodeOptions::default().turns_page(200.0, 150.0));
    }

    #[test]
    fn bad_profile_and_nan_write_nothing() {
        let mut dev = profile("grbl-servo");
        dev.draw_feed = 0.0;
        let mut out = Vec::new();
        let err = write_gcode(
            &drawing(),
            &GcodeOptions::default().with_device(dev),
            &mut out,
        );
        assert!(err.unwrap_err().to_string().contains("draw_feed"));
        assert!(out.is_empty());
        let mut d = drawing();
        d.layers[0].polylines[0].points[1].x = f64::INFINITY;
        assert!(write_gcode(&d, &GcodeOptions::default(), &mut out).is_err());
        assert!(out.is_empty());
    }

    #[test]
    fn same_drawing_same_bytes() {
        let a = gcode_string(&drawing(), &GcodeOptions::default()).unwrap();
        let b = gcode_string(&drawing(), &GcodeOptions::default()).unwrap();
        assert_eq!(a, b);
        assert!(!a.0.contains("-0 ") && !a.0.contains("NaN"));
    }
}
