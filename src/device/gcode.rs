//! G-code pen plotter profiles (GRBL and similar controllers), as JSON data.
//!
//! A [`GcodeProfile`] says how the pen is raised and lowered ([`PenLift`]: a servo on the spindle
//! PWM, `M3 S<value>`, or a Z axis), the feed rates, the dwell after each pen move, where the
//! machine's origin lies on the page and which way its axes point, the bed's range (geometry
//! outside it is clipped with a warning) and where to park at the end. The built-ins are
//! embedded from `gcode_profiles.json` (`grbl-servo`, `grbl-z`); users add their own files.

use crate::error::{Error, Result};
use crate::geom::Point2;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// How the pen moves up and down.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PenLift {
    /// A servo driven by the spindle PWM: `M3 S<up>` / `M3 S<down>`.
    Servo {
        /// S value with the pen up.
        up: f64,
        /// S value with the pen down.
        down: f64,
    },
    /// A Z axis: `G0 Z<up>` to raise, `G1 Z<down> F<feed>` to lower.
    Z {
        /// Z with the pen up, mm.
        up: f64,
        /// Z with the pen down, mm.
        down: f64,
        /// Feed for lowering the pen, mm/min.
        feed: f64,
    },
}

/// Where the machine's (0, 0) lies on the page.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GcodeOrigin {
    /// The page's bottom-left corner.
    BottomLeft,
    /// The page's top-left corner.
    TopLeft,
    /// The page's centre.
    Centre,
}

/// A G-code pen plotter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GcodeProfile {
    /// Name used to select it, matched case-insensitively.
    pub name: String,
    /// Human description.
    #[serde(default)]
    pub description: String,
    /// Pen lift.
    pub pen: PenLift,
    /// Drawing feed, mm/min.
    pub draw_feed: f64,
    /// Travel feed with the pen up, mm/min; `None` travels with rapids (`G0`).
    #[serde(default)]
    pub travel_feed: Option<f64>,
    /// Rapid speed assumed for time estimates when `travel_feed` is `None`, mm/min.
    #[serde(default = "default_rapid")]
    pub rapid_feed: f64,
    /// Dwell after each pen move, seconds (`G4 P`).
    #[serde(default)]
    pub pen_dwell: f64,
    /// Where (0, 0) is.
    pub origin: GcodeOrigin,
    /// Machine x grows to the right of the page (false: to the left).
    #[serde(default = "yes")]
    pub x_right: bool,
    /// Machine y grows up the page (false: down the page).
    #[serde(default = "yes")]
    pub y_up: bool,
    /// Admissible machine range, mm: `[x_min, y_min, x_max, y_max]`.
    pub bed: [f64; 4],
    /// Park position at the end, machine mm; `None` is (0, 0).
    #[serde(default)]
    pub park: Option<[f64; 2]>,
    /// Pens the machine holds at once; with fewer than the drawing uses, the program pauses
    /// (`M0`) at the park position for a pen change.
    pub pens: u32,
    /// Decimals of coordinates. Default 3.
    #[serde(default = "three")]
    pub decimals: u32,
}

fn default_rapid() -> f64 {
    3000.0
}
fn yes() -> bool {
    true
}
fn three() -> u32 {
    3
}

const BUILTIN: &str = include_str!("gcode_profiles.json");

/// The built-in G-code profiles (`grbl-servo`, `grbl-z`).
pub fn builtin_profiles() -> Vec<GcodeProfile> {
    // The embedded file is checked by a unit test; an error here is a build defect.
    parse_profiles(BUILTIN, Path::new("gcode_profiles.json")).unwrap_or_default()
}

/// Whether `name` is a built-in G-code profile.
pub fn is_builtin(name: &str) -> bool {
    builtin_profiles()
        .iter()
        .any(|p| p.name.eq_ignore_ascii_case(name))
}

/// The profile named `name` among `profiles` (case-insensitive).
///
/// # Errors
/// [`Error::Invalid`] listing the known names.
pub fn find(profiles: &[GcodeProfile], name: &str) -> Result<GcodeProfile> {
    super::find_named(profiles, name, |p| &p.name)
}

/// The G-code machine a spec names: a built-in profile (`grbl-servo`, `grbl-z`) or
/// `NAME@FILE.json`.
///
/// # Errors
/// [`crate::Error::Invalid`] for an unknown name; the errors of
/// [`load_profiles`] for the file.
pub fn resolve(spec: &str) -> Result<GcodeProfile> {
    match spec.split_once('@') {
        Some((name, file)) => find(&load_profiles(Path::new(file))?, name),
        None => find(&builtin_profiles(), spec),
    }
}

/// Reads a JSON array of G-code profiles from a file.
///
/// # Errors
/// [`Error::Io`] when it cannot be read, [`Error::Parse`] for bad JSON or a bad profile.
pub fn load_profiles(path: &Path) -> Result<Vec<GcodeProfile>> {
    let text = crate::input_text::read_text(path, crate::input_text::SIDE_FILE_LIMIT)?;
    parse_profiles(&text, path)
}

/// Parses a JSON array of G-code profiles; `source` names the text in errors.
///
/// # Errors
/// [`Error::Parse`] for bad JSON or a profile that fails [`GcodeProfile::validate`].
pub fn parse_profiles(text: &str, source: &Path) -> Result<Vec<GcodeProfile>> {
    super::parse_profile_list(text, source, "G-code", GcodeProfile::validate)
}

impl GcodeProfile {
    /// The command that lifts the pen: `M3 S<up>` (servo) or `G0 Z<up>`.
    pub fn pen_up_command(&self) -> String {
        let num = |v| crate::number::fixed(v, self.decimals);
        match self.pen {
            PenLift::Servo { up, .. } => format!("M3 S{}", num(up)),
            PenLift::Z { up, .. } => format!("G0 Z{}", num(up)),
        }
    }

    /// The command that lowers the pen: `M3 S<down>` (servo) or `G1 Z<down> F<feed>`.
    pub fn pen_down_command(&self) -> String {
        let num = |v| crate::number::fixed(v, self.decimals);
        match self.pen {
            PenLift::Servo { down, .. } => format!("M3 S{}", num(down)),
            PenLift::Z { down, feed, .. } => {
                format!("G1 Z{} F{}", num(down), crate::number::fixed(feed, 1))
            }
        }
    }

    /// Checks feeds, pens, bed and numbers.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the profile and the bad field.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(Error::invalid("device", format!("{}: {m}", self.name)));
        let feed_ok = |f: f64| f.is_finite() && f > 0.0;
        if !feed_ok(self.draw_feed) {
            return bad(format!("draw_feed {} must be positive", self.draw_feed));
        }
        if let Some(t) = self.travel_feed.filter(|t| !feed_ok(*t)) {
            return bad(format!("travel_feed {t} must be positive"));
        }
        if !feed_ok(self.rapid_feed) {
            return bad(format!("rapid_feed {} must be positive", self.rapid_feed));
        }
        if !(self.pen_dwell.is_finite() && self.pen_dwell >= 0.0) {
            return bad(format!("pen_dwell {} must be ≥ 0", self.pen_dwell));
        }
        if self.pens == 0 {
            return bad("at least one pen".into());
        }
        if self.decimals > 6 {
            return bad("decimals above 6".into());
        }
        let [x0, y0, x1, y1] = self.bed;
        if !(self.bed.iter().all(|v| v.is_finite()) && x0 < x1 && y0 < y1) {
            return bad("bed [x_min, y_min, x_max, y_max] is empty".into());
        }
        if self
            .park
            .is_some_and(|p| !(p[0].is_finite() && p[1].is_finite()))
        {
            return bad("park is not finite".into());
        }
        let finite_pen = match self.pen {
            PenLift::Servo { up, down } => up.is_finite() && down.is_finite() && up != down,
            PenLift::Z { up, down, feed } => {
                up.is_finite() && down.is_finite() && up > down && feed_ok(feed)
            }
        };
        if !finite_pen {
            return bad(
                "pen: up and down must be finite and differ (Z: up above down, feed > 0)".into(),
            );
        }
        Ok(())
    }

    /// Whether a `width × height` page is turned 90° onto the bed: when it does not fit the bed
    /// as it is but does turned (an A4 portrait page on an A4 landscape bed), as a plotter's
    /// paper is loaded the other way round.
    pub fn turns_page(&self, width: f64, height: f64) -> bool {
        !self.page_fits(width, height) && self.page_fits(height, width)
    }

    /// Whether every corner of a `width × height` page lies on the bed (to 1 µm).
    fn page_fits(&self, width: f64, height: f64) -> bool {
        let [x0, y0, x1, y1] = self.bed;
        let corners = [(0.0, 0.0), (width, 0.0), (0.0, height), (width, height)];
        corners.iter().all(|&(x, y)| {
            let m = self.to_machine(Point2::new(x, y), width, height);
            (x0 - 1e-3..=x1 + 1e-3).contains(&m.x) && (y0 - 1e-3..=y1 + 1e-3).contains(&m.y)
        })
    }

    /// Maps a page point (mm, origin bottom-left, y up) on a `width × height` page to machine mm.
    pub fn to_machine(&self, p: Point2, width: f64, height: f64) -> Point2 {
        let corner = match self.origin {
            GcodeOrigin::BottomLeft => Point2::ZERO,
            GcodeOrigin::TopLeft => Point2::new(0.0, height),
            GcodeOrigin::Centre => Point2::new(width, height) * 0.5,
        };
        let d = p - corner;
        Point2::new(
            if self.x_right { d.x } else { -d.x },
            if self.y_up { d.y } else { -d.y },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtins_parse_and_validate() {
        let all = parse_profiles(BUILTIN, Path::new("gcode_profiles.json")).unwrap();
        let names: Vec<_> = all.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, vec!["grbl-servo", "grbl-z"]);
        assert!(is_builtin("GRBL-Z") && !is_builtin("hp7475a"));
        assert!(find(&all, "nope")
            .unwrap_err()
            .to_string()
            .contains("grbl-servo"));
    }

    #[test]
    fn bad_profiles_are_refused_with_the_field() {
        let base = r#"{"name":"x","pen":{"servo":{"up":0,"down":90}},"draw_feed":1000,"origin":"bottom_left","bed":[0,0,100,100],"pens":1"#;
        assert!(parse_profiles(&format!("[{base}}}]"), Path::new("u.json")).is_ok());
        for (field, replaced) in [
            ("\"draw_feed\":1000", "\"draw_feed\":0"),
            ("\"pens\":1", "\"pens\":0"),
            ("[0,0,100,100]", "[0,0,0,100]"),
            ("\"down\":90", "\"down\":0"),
        ] {
            let text = format!("[{}}}]", base.replace(field, replaced));
            let err = parse_profiles(&text, Path::new("u.json")).unwrap_err();
            assert!(
                err.to_string().starts_with("u.json: invalid device: x:"),
                "{err}"
            );
        }
        let err =
            parse_profiles("[{\"name\":\"x\",\n\"typo\":1}]", Path::new("u.json")).unwrap_err();
        assert!(err.to_string().starts_with("u.json:2:"), "{err}");
    }

    #[test]
    fn origins_and_directions() {
        let mut p = find(&builtin_profiles(), "grbl-servo").unwrap();
        let q = Point2::new(10.0, 20.0);
        p.origin = GcodeOrigin::BottomLeft;
        assert_eq!(p.to_machine(q, 100.0, 50.0), q);
        p.origin = GcodeOrigin::TopLeft;
        p.y_up = false;
        assert_eq!(p.to_machine(q, 100.0, 50.0), Point2::new(10.0, 30.0));
        p.origin = GcodeOrigin::Centre;
        p.y_up = true;
        p.x_right = false;
        assert_eq!(p.to_machine(q, 100.0, 50.0), Point2::new(40.0, -5.0));
    }
}
