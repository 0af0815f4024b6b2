//! Plotter device profiles: plotter unit, pens, paper sizes with their plotting range.
//!
//! Profiles are data ([`DeviceProfile`], JSON through serde). The built-in ones are embedded
//! from `profiles.json` ([`builtin_profiles`]); users add their own with
//! [`load_profiles`]. A plotter unit is the model's real step (HP 7475A 0.02488 mm, HP 7550A
//! and Roland DXY 0.025 mm): "40 units per mm" is only nominal, and using it on a 7475A would
//! make a 400 mm line half a millimetre short. The ranges of the built-ins come from the
//! manuals' hard-clip limits as far as we know them; check them against your machine.
//!
//! [`PlotterMap`] maps page millimetres (origin bottom-left, y up) to plotter units, with the
//! paper's origin (lower-left or centre), y-axis direction and an optional 90° rotation.

pub mod gcode;
mod policy;

pub use policy::{pen_on_device, resolve};

use crate::error::{Error, Location, Result};
use crate::geom::clip::Rect;
use crate::geom::Point2;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Where the plotter's (0, 0) lies on the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Origin {
    /// At the lower-left corner of the plotting range (`x_min`, `y_min`).
    LowerLeft,
    /// At the centre of the paper (ranges are then negative to positive).
    Centre,
}

/// One paper size a plotter accepts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaperProfile {
    /// Name used to select it (`A4`, `A3`, `letter`…), matched case-insensitively.
    pub name: String,
    /// Paper width in mm, as it lies in the plotter (x direction).
    pub width_mm: f64,
    /// Paper height in mm (y direction).
    pub height_mm: f64,
    /// Where (0, 0) is.
    pub origin: Origin,
    /// Lowest admissible x, plotter units.
    pub x_min: i64,
    /// Lowest admissible y, plotter units.
    pub y_min: i64,
    /// Highest admissible x, plotter units.
    pub x_max: i64,
    /// Highest admissible y, plotter units.
    pub y_max: i64,
    /// `PS n;` paper-select code sent after `IN;`, if the model has one.
    #[serde(default)]
    pub ps: Option<u32>,
}

/// A plotter model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DeviceProfile {
    /// Name used to select it (`hp7475a`…), matched case-insensitively.
    pub name: String,
    /// Human description.
    #[serde(default)]
    pub description: String,
    /// Length of one plotter unit in mm.
    pub unit_mm: f64,
    /// Number of pen stalls; `SP n` with `n` above it is refused.
    pub pens: u32,
    /// Whether the plotter's y axis points up (true for HP and Roland plotters).
    #[serde(default = "yes")]
    pub y_up: bool,
    /// Papers, the first being the default.
    pub papers: Vec<PaperProfile>,
}

fn yes() -> bool {
    true
}

const BUILTIN: &str = include_str!("profiles.json");

/// The built-in profiles (`hp7475a`, `hp7550a`, `roland-dxy`, `hp7585b`).
pub fn builtin_profiles() -> Vec<DeviceProfile> {
    // The embedded file is checked by a unit test; an error here is a build defect.
    parse_profiles(BUILTIN, Path::new("profiles.json")).unwrap_or_default()
}

/// The built-in profile named `name` (case-insensitive).
///
/// # Errors
/// [`Error::Invalid`] listing the known names.
pub fn builtin(name: &str) -> Result<DeviceProfile> {
    find(&builtin_profiles(), name)
}

/// The profile named `name` among `profiles` (case-insensitive).
///
/// # Errors
/// [`Error::Invalid`] listing the known names.
pub fn find(profiles: &[DeviceProfile], name: &str) -> Result<DeviceProfile> {
    find_named(profiles, name, |p| &p.name)
}

/// The profile of any kind named `name` (case-insensitive), `name_of` giving each one's name.
pub(crate) fn find_named<P: Clone>(
    profiles: &[P],
    name: &str,
    name_of: fn(&P) -> &str,
) -> Result<P> {
    profiles
        .iter()
        .find(|p| name_of(p).eq_ignore_ascii_case(name))
        .cloned()
        .ok_or_else(|| {
            let names: Vec<_> = profiles.iter().map(name_of).collect();
            Error::invalid(
                "device",
                format!("'{name}': expected one of {}", names.join(", ")),
            )
        })
}

/// Reads a JSON array of profiles from a file (user-defined devices).
///
/// # Errors
/// [`Error::Io`] when the file cannot be read, [`Error::Parse`] with the line for bad JSON or
/// an inconsistent profile.
pub fn load_profiles(path: &Path) -> Result<Vec<DeviceProfile>> {
    let text = crate::input_text::read_text(path, crate::input_text::SIDE_FILE_LIMIT)?;
    parse_profiles(&text, path)
}

/// Parses a JSON array of profiles; `source` names the text in errors.
///
/// # Errors
/// [`Error::Parse`] for bad JSON or an inconsistent profile.
pub fn parse_profiles(text: &str, source: &Path) -> Result<Vec<DeviceProfile>> {
    parse_profile_list(text, source, "device", DeviceProfile::validate)
}

/// A JSON array of profiles of any kind (HPGL plotters, G-code machines), each checked by
/// `validate`; `what` names the kind in the error for bad JSON.
pub(crate) fn parse_profile_list<P: serde::de::DeserializeOwned>(
    text: &str,
    source: &Path,
    what: &str,
    validate: fn(&P) -> Result<()>,
) -> Result<Vec<P>> {
    let profiles: Vec<P> = serde_json::from_str(text).map_err(|e| {
        Error::parse(
            Location::new(source, e.line()),
            format!("not a {what} profile list: {e}"),
        )
    })?;
    for p in &profiles {
        validate(p).map_err(|e| Error::parse(Location::new(source, 0), e.to_string()))?;
    }
    Ok(profiles)
}

impl DeviceProfile {
    /// Checks units, pens and ranges.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the profile and the bad field.
    pub fn validate(&self) -> Result<()> {
        let bad = |m: String| Err(Error::invalid("device", format!("{}: {m}", self.name)));
        // Real plotters step 0.001 to 0.1 mm; far outside, the plotting range is nothing or
        // everything and the figures in millimetres (lengths clipped, `stats`) lose their meaning.
        let (fine, coarse) = (1e-6, 10.0);
        if !(self.unit_mm.is_finite() && (fine..=coarse).contains(&self.unit_mm)) {
            return bad(format!(
                "unit_mm {:e}: expected {fine:e} to {coarse} mm",
                self.unit_mm
            ));
        }
        if self.pens == 0 {
            return bad("at least one pen".into());
        }
        if self.papers.is_empty() {
            return bad("at least one paper".into());
        }
        for p in &self.papers {
            let dims = p.width_mm.is_finite()
                && p.height_mm.is_finite()
                && p.width_mm > 0.0
                && p.height_mm > 0.0;
            if !dims || p.x_min >= p.x_max || p.y_min >= p.y_max {
                return bad(format!("paper {}: empty range or size", p.name));
            }
        }
        Ok(())
    }

    /// The paper named `name`, or the first one for `None`.
    ///
    /// # Errors
    /// [`Error::Invalid`] listing the papers of this device.
    pub fn paper(&self, name: Option<&str>) -> Result<&PaperProfile> {
        let found = match name {
            None => self.papers.first(),
            Some(n) => self.papers.iter().find(|p| p.name.eq_ignore_ascii_case(n)),
        };
        found.ok_or_else(|| {
            let names: Vec<_> = self.papers.iter().map(|p| p.name.as_str()).collect();
            Error::invalid(
                "paper",
                format!(
                    "'{}' on {}: expected one of {}",
                    name.unwrap_or(""),
                    self.name,
                    names.join(", ")
                ),
            )
        })
    }
}

/// The map from page millimetres to (unrounded) plotter units for one device and paper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlotterMap {
    unit_mm: f64,
    page_width: f64,
    rotate: bool,
    flip_y: Option<f64>,
    offset: Point2,
    /// The admissible range in plotter units.
    pub range: Rect,
}

impl PlotterMap {
    /// The map for a page of `page_width × page_height` mm on `paper` of `device`; with
    /// `rotate` the page is turned 90° anticlockwise (page x becomes plotter y).
    pub fn new(
        device: &DeviceProfile,
        paper: &PaperProfile,
        page_width: f64,
        page_height: f64,
        rotate: bool,
    ) -> Self {
        let (w, h) = if rotate {
            (page_height, page_width)
        } else {
            (page_width, page_height)
        };
        // The page is centred on the plotting range (a plotter's range sits inside the sheet with
        // a border on every side), so a page the size of the paper loses the same strip all round.
        let offset = match paper.origin {
            Origin::LowerLeft => {
                let centre = Point2::new(
                    (paper.x_min + paper.x_max) as f64,
                    (paper.y_min + paper.y_max) as f64,
                ) * 0.5;
                centre - Point2::new(w / 2.0, h / 2.0) / device.unit_mm
            }
            Origin::Centre => Point2::new(-w / 2.0, -h / 2.0) / device.unit_mm,
        };
        Self {
            unit_mm: device.unit_mm,
            page_width,
            rotate,
            flip_y: (!device.y_up).then_some(h),
            offset,
            range: Rect {
                min: Point2::new(paper.x_min as f64, paper.y_min as f64),
                max: Point2::new(paper.x_max as f64, paper.y_max as f64),
            },
        }
    }

    /// Whether a page of `page_width × page_height` should be rotated to fit `paper` better
    /// (a portrait page on landscape paper or the reverse).
    pub fn auto_rotate(paper: &PaperProfile, page_width: f64, page_height: f64) -> bool {
        (page_width > page_height) != (paper.width_mm > paper.height_mm)
            && page_width != page_height
    }

    /// The smallest uniform page margin (mm) that keeps a drawing fitted inside it — centred on a
    /// `page_width × page_height` page — within the plotter's range; `None` when not even the
    /// page centre is inside the range.
    pub fn margin_to_fit(&self, page_width: f64, page_height: f64) -> Option<f64> {
        let inside = |m: f64| {
            [
                Point2::new(m, m),
                Point2::new(page_width - m, page_height - m),
            ]
            .iter()
            .all(|p| self.range.contains(self.apply(*p)))
        };
        let half = page_width.min(page_height) / 2.0;
        if inside(0.0) {
            return Some(0.0);
        }
        if !inside(half) {
            return None;
        }
        let (mut lo, mut hi) = (0.0, half);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if inside(mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        Some(hi)
    }

    /// Page point (mm) to plotter units, not rounded.
    pub fn apply(&self, p: Point2) -> Point2 {
        let mut q = if self.rotate {
            Point2::new(p.y, self.page_width - p.x)
        } else {
            p
        };
        if let Some(h) = self.flip_y {
            q.y = h - q.y;
        }
        q / self.unit_mm + self.offset
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn margin_to_fit_the_hp7475a_a4_range() {
        let dev = builtin("hp7475a").unwrap();
        let paper = dev.paper(Some("A4")).unwrap().clone();
        // A portrait A4 page turned onto landscape paper and centred on the 274.7 × 192.1 mm range:
        // the page loses half of 297 − 274.7 mm at each end of its long side.
        let map = PlotterMap::new(&dev, &paper, 210.0, 297.0, true);
        let m = map.margin_to_fit(210.0, 297.0).unwrap();
        assert!((m - (297.0 - 11040.0 * 0.02488) / 2.0).abs() < 1e-6, "{m}");
        let small = PlotterMap::new(&dev, &paper, 100.0, 80.0, false);
        assert_eq!(small.margin_to_fit(100.0, 80.0), Some(0.0));
    }

    #[test]
    fn builtins_parse_and_validate() {
        let all = parse_profiles(BUILTIN, Path::new("profiles.json")).unwrap();
        assert_eq!(all.len(), 4);
        let hp = builtin("HP7475A").unwrap();
        assert_eq!(hp.unit_mm, 0.02488);
        assert_eq!(builtin("roland-dxy").unwrap().unit_mm, 0.025);
        assert_eq!(hp.paper(Some("a3")).unwrap().x_max, 16158);
        assert!(hp.paper(Some("A0")).is_err());
        let err = builtin("nope").unwrap_err().to_string();
        assert!(err.contains("hp7550a"), "{err}");
    }

    #[test]
    fn user_profiles_are_checked() {
        let bad = r#"[{"name":"x","unit_mm":0,"pens":1,"papers":[]}]"#;
        assert!(parse_profiles(bad, Path::new("u.json")).is_err());
        let tiny = r#"[{"name":"t","unit_mm":1e-300,"pens":1,
            "papers":[{"name":"A4","width_mm":297,"height_mm":210,"origin":"lower_left","x_min":0,"y_min":0,"x_max":10,"y_max":10}]}]"#;
        let err = parse_profiles(tiny, Path::new("u.json"))
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("unit_mm 1e-300: expected 1e-6 to 10 mm"),
            "{err}"
        );
        let err = parse_profiles("[{\"name\":\n3}]", Path::new("u.json")).unwrap_err();
        assert!(err.to_string().starts_with("u.json:2:"), "{err}");
    }

    #[test]
    fn maps_with_centre_origin_rotation_and_flip() {
        let mut dev = builtin("hp7585b").unwrap();
        let paper = dev.paper(Some("A3")).unwrap().clone();
        let m = PlotterMap::new(&dev, &paper, 420.0, 297.0, false);
        assert_eq!(m.apply(Point2::new(210.0, 148.5)), Point2::ZERO);
        assert_eq!(
            m.apply(Point2::new(420.0, 297.0)),
            Point2::new(16800.0, 11880.0) / 2.0
        );
        dev.unit_mm = 1.0;
        dev.y_up = false;
        let mut p = paper.clone();
        p.origin = Origin::LowerLeft;
        p.x_min = 0;
        p.y_min = 0;
        // A small page is centred on a large range.
        let small = PlotterMap::new(&dev, &p, 100.0, 50.0, false);
        let centre = Point2::new(p.x_max as f64, p.y_max as f64) / 2.0;
        assert_eq!(
            small.apply(Point2::new(50.0, 25.0)),
            Point2::new(centre.x, p.y_max as f64 - centre.y)
        );
        // A range the size of the rotated page: corners map to corners.
        p.x_max = 50;
        p.y_max = 100;
        let m = PlotterMap::new(&dev, &p, 100.0, 50.0, true);
        // Rotated page is 50 wide, 100 high; page (0,0) → (0, 100) → flipped to (0, 0).
        assert_eq!(m.apply(Point2::new(0.0, 0.0)), Point2::new(0.0, 0.0));
        assert_eq!(m.apply(Point2::new(100.0, 0.0)), Point2::new(0.0, 100.0));
        assert_eq!(m.apply(Point2::new(0.0, 50.0)), Point2::new(50.0, 0.0));
        assert!(
            PlotterMap::auto_rotate(&p, 210.0, 297.0) != PlotterMap::auto_rotate(&p, 297.0, 210.0)
        );
    }
}
