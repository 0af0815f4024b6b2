//! True scale: model units, drawing scales after ISO 5455, and placing a picture on paper at a
//! stated scale instead of fitting it.
//!
//! A [`Scale`] is the ratio *paper length : model length* (`1:2` halves, `2:1` doubles); with
//! the model's [`Units`] it gives the paper millimetres per model unit
//! ([`Scale::mm_per_unit`]). [`standard_scales`] lists the ISO 5455 series (1, 2 and 5 times a
//! power of ten), and [`largest_standard_fitting`] picks the largest of them at which a picture
//! fits an area — what `--scale auto` uses and what the too-big error names.

use crate::error::{Error, Result};
use crate::geom::{Point2, Transform2};
use std::fmt;
use std::str::FromStr;

/// The unit of the model's coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Units {
    /// Millimetres (default).
    #[default]
    Millimetre,
    /// Centimetres.
    Centimetre,
    /// Metres.
    Metre,
    /// Inches (25.4 mm).
    Inch,
}

impl Units {
    /// Millimetres in one unit.
    pub fn mm(self) -> f64 {
        match self {
            Units::Millimetre => 1.0,
            Units::Centimetre => 10.0,
            Units::Metre => 1000.0,
            Units::Inch => 25.4,
        }
    }
}

crate::choice::choices!(Units, "units", [
    Units::Millimetre => "mm": "Millimetres",
    Units::Centimetre => "cm": "Centimetres",
    Units::Metre => "m": "Metres",
    Units::Inch => "in": "Inches",
]);

impl fmt::Display for Units {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A drawing scale `paper:model`, both sides positive whole or decimal numbers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scale {
    paper: f64,
    model: f64,
}

impl Scale {
    /// Full size, 1:1.
    pub const FULL: Scale = Scale {
        paper: 1.0,
        model: 1.0,
    };

    /// `paper:model`.
    ///
    /// # Errors
    /// [`Error::Invalid`] unless both sides are positive and finite.
    ///
    /// # Examples
    ///
    /// ```
    /// use trazo::drawing::scale::Scale;
    ///
    /// assert_eq!(Scale::new(1.0, 2.0)?.ratio(), 0.5);
    /// assert_eq!("2:1".parse::<Scale>()?.ratio(), 2.0);
    /// assert!(Scale::new(0.0, 1.0).is_err());
    /// # Ok::<(), trazo::Error>(())
    /// ```
    pub fn new(paper: f64, model: f64) -> Result<Self> {
        let ok = |v: f64| v.is_finite() && v > 0.0 && v <= 1e9;
        if !(ok(paper) && ok(model)) {
            return Err(Error::invalid(
                "scale",
                format!(
                    "{}:{}: both sides must be positive numbers",
                    fmt_side(paper),
                    fmt_side(model)
                ),
            ));
        }
        Ok(Self { paper, model })
    }

    /// Paper length per model length (0.5 for 1:2).
    pub fn ratio(&self) -> f64 {
        self.paper / self.model
    }

    /// Paper millimetres per model unit.
    pub fn mm_per_unit(&self, units: Units) -> f64 {
        self.ratio() * units.mm()
    }
}

fn fmt_side(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{v}")
    }
}

impl fmt::Display for Scale {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", fmt_side(self.paper), fmt_side(self.model))
    }
}

impl FromStr for Scale {
    type Err = Error;

    /// `A:B` with positive numbers, e.g. `1:2`, `2:1`, `1:2.5`.
    fn from_str(s: &str) -> Result<Self> {
        let bad = || {
            Error::invalid(
                "scale",
                format!("'{s}': expected PAPER:MODEL with positive numbers, e.g. 1:2 or 2:1"),
            )
        };
        let (a, b) = s.split_once(':').ok_or_else(bad)?;
        let side = |t: &str| -> Result<f64> {
            let t = t.trim();
            if t.is_empty() || t.starts_with('+') {
                return Err(bad());
            }
            let v: f64 = t.parse().map_err(|_| bad())?;
            if !(v.is_finite() && v > 0.0 && v <= 1e9) {
                return Err(bad());
            }
            Ok(v)
        };
        Scale::new(side(a)?, side(b)?)
    }
}

/// A scale to draw at: a fixed one or the largest standard one that fits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ScaleChoice {
    /// The largest ISO 5455 scale at which everything fits.
    Auto,
    /// This scale.
    Fixed(Scale),
}

impl FromStr for ScaleChoice {
    type Err = Error;

    /// `auto` or a [`Scale`].
    fn from_str(s: &str) -> Result<Self> {
        if s == "auto" {
            Ok(ScaleChoice::Auto)
        } else {
            s.parse().map(ScaleChoice::Fixed)
        }
    }
}

/// The ISO 5455 scales, smallest first: reductions 1:100000 … 1:5, 1:2, full size 1:1, and
/// enlargements 2:1, 5:1 … 50:1 (the series 1, 2, 5 × 10ⁿ).
pub fn standard_scales() -> Vec<Scale> {
    let mut out = Vec::new();
    for exp in (0..=5).rev() {
        let p = 10f64.powi(exp);
        for m in [5.0, 2.0, 1.0] {
            let model = m * p;
            if model > 1.0 {
                out.push(Scale { paper: 1.0, model });
            }
        }
    }
    out.push(Scale::FULL);
    for paper in [2.0, 5.0, 10.0, 20.0, 50.0] {
        out.push(Scale { paper, model: 1.0 });
    }
    out
}

/// The largest standard scale whose paper-per-model ratio is at most `max_ratio` (with a relative
/// allowance of 1e-9 for rounding), or `None` if even the smallest one is too large.
pub fn largest_standard_fitting(max_ratio: f64) -> Option<Scale> {
    standard_scales()
        .into_iter()
        .rev()
        .find(|s| s.ratio() <= max_ratio * (1.0 + 1e-9))
}

/// The error for a picture that does not fit at `scale`: what it needs, what there is, and the
/// largest standard scale that fits (computed as if the whole picture scaled with the drawing).
pub fn too_big_error(scale: Scale, needed: (f64, f64), available: (f64, f64), area: &str) -> Error {
    let largest =
        max_ratio_for(needed, available, scale.ratio()).and_then(largest_standard_fitting);
    too_big_error_naming(scale, needed, available, area, largest)
}

/// [`too_big_error`] with the largest fitting standard scale given by the caller (for pictures
/// with parts that do not scale, such as the gaps between views).
pub fn too_big_error_naming(
    scale: Scale,
    needed: (f64, f64),
    available: (f64, f64),
    area: &str,
    largest: Option<Scale>,
) -> Error {
    let hint = match largest {
        Some(s) => format!("the largest standard scale that fits is {s}"),
        None => "no standard scale fits".to_string(),
    };
    Error::invalid(
        "scale",
        format!(
            "at {scale} the drawing needs {:.1} × {:.1} mm but {area} is {:.1} × {:.1} mm; {hint}",
            needed.0, needed.1, available.0, available.1
        ),
    )
}

/// The ratio at which `needed` (measured at `ratio`) just fits `available`.
fn max_ratio_for(needed: (f64, f64), available: (f64, f64), ratio: f64) -> Option<f64> {
    let per = |need: f64, avail: f64| {
        if need > 0.0 {
            avail / (need / ratio)
        } else {
            f64::INFINITY
        }
    };
    let r = per(needed.0, available.0).min(per(needed.1, available.1));
    (r.is_finite() && r > 0.0).then_some(r)
}

/// The map that puts the box `min..max` (model units, y up) at `mm_per_unit` paper millimetres per
/// unit, centred in the area `area_min..area_max` (mm).
///
/// # Errors
/// [`Error::Invalid`] (from [`too_big_error`]) when the scaled box is larger than the area; the
/// `scale` is the one named in the message.
pub fn place_at_scale(
    (min, max): (Point2, Point2),
    scale: Scale,
    mm_per_unit: f64,
    (area_min, area_max): (Point2, Point2),
    area_name: &str,
) -> Result<Transform2> {
    let size = (max - min) * mm_per_unit;
    let avail = area_max - area_min;
    let tol = 1e-9 * avail.x.max(avail.y);
    if size.x > avail.x + tol || size.y > avail.y + tol {
        return Err(too_big_error(
            scale,
            (size.x, size.y),
            (avail.x, avail.y),
            area_name,
        ));
    }
    let centre = (min + max) * 0.5;
    let target = (area_min + area_max) * 0.5;
    Ok(Transform2::translation(-centre.x, -centre.y)
        .then(Transform2::scale(mm_per_unit, mm_per_unit))
        .then(Transform2::translation(target.x, target.y)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_parse_and_print() {
        let s: Scale = "1:2".parse().unwrap();
        assert_eq!(s.ratio(), 0.5);
        assert_eq!(s.to_string(), "1:2");
        assert_eq!("2:1".parse::<Scale>().unwrap().ratio(), 2.0);
        assert_eq!("1:2.5".parse::<Scale>().unwrap().to_string(), "1:2.5");
        for bad in [
            "1:0", "0:1", "-1:2", "abc", "1:", ":2", "1:2:3", "1:nan", "1:inf", "+1:2",
        ] {
            let err = bad.parse::<Scale>().unwrap_err().to_string();
            assert!(err.contains("PAPER:MODEL"), "{bad}: {err}");
        }
        assert_eq!("auto".parse::<ScaleChoice>().unwrap(), ScaleChoice::Auto);
        assert_eq!(Scale::FULL.mm_per_unit(Units::Inch), 25.4);
        assert_eq!(
            "1:10".parse::<Scale>().unwrap().mm_per_unit(Units::Metre),
            100.0
        );
    }

    #[test]
    fn units_parse() {
        assert_eq!("cm".parse::<Units>().unwrap().mm(), 10.0);
        assert!("ft"
            .parse::<Units>()
            .unwrap_err()
            .to_string()
            .contains("mm, cm, m or in"));
    }

    #[test]
    fn the_standard_series() {
        let names: Vec<String> = standard_scales().iter().map(|s| s.to_string()).collect();
        let at = |n: &str| names.iter().position(|s| s == n).unwrap();
        assert!(at("1:10") < at("1:5") && at("1:5") < at("1:2") && at("1:2") < at("1:1"));
        assert!(at("1:1") < at("2:1") && at("2:1") < at("5:1") && at("5:1") < at("10:1"));
        assert_eq!(names.first().unwrap(), "1:500000");
        assert_eq!(names.last().unwrap(), "50:1");
        let ratios: Vec<f64> = standard_scales().iter().map(Scale::ratio).collect();
        assert!(ratios.windows(2).all(|w| w[0] < w[1]), "sorted: {names:?}");
        assert_eq!(largest_standard_fitting(0.7).unwrap().to_string(), "1:2");
        assert_eq!(largest_standard_fitting(1.0).unwrap().to_string(), "1:1");
        assert_eq!(largest_standard_fitting(4.99).unwrap().to_string(), "2:1");
        assert_eq!(largest_standard_fitting(1e6).unwrap().to_string(), "50:1");
        assert!(largest_standard_fitting(1e-9).is_none());
    }

    #[test]
    fn placing_at_scale_measures_and_refuses_what_does_not_fit() {
        let half: Scale = "1:2".parse().unwrap();
        let area = (Point2::new(10.0, 10.0), Point2::new(200.0, 287.0));
        let box100 = (Point2::new(0.0, 0.0), Point2::new(100.0, 100.0));
        let t = place_at_scale(
            box100,
            half,
            half.mm_per_unit(Units::Millimetre),
            area,
            "A4",
        )
        .unwrap();
        let (a, b) = (t.apply(box100.0), t.apply(box100.1));
        assert!((b.x - a.x - 50.0).abs() < 1e-12 && (b.y - a.y - 50.0).abs() < 1e-12);
        assert!(((a + b) * 0.5 - Point2::new(105.0, 148.5)).length() < 1e-12);
        let big = (Point2::ZERO, Point2::new(300.0, 100.0));
        let err = place_at_scale(big, Scale::FULL, 1.0, area, "the drawing area of A4")
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("at 1:1 the drawing needs 300.0 × 100.0 mm")
                && err.contains("the largest standard scale that fits is 1:2"),
            "{err}"
        );
    }
}
