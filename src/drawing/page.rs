//! Page layout: paper sizes, orientation, margins, and the map that fits a picture to a page.

use crate::error::{Error, Result};
use crate::geom::{Point2, Transform2};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Paper sizes (portrait width × height in mm).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum PaperSize {
    /// 841 × 1189 mm.
    A0,
    /// 594 × 841 mm.
    A1,
    /// 420 × 594 mm.
    A2,
    /// 297 × 420 mm.
    A3,
    /// 210 × 297 mm.
    A4,
    /// 148 × 210 mm.
    A5,
    /// 8.5 × 11 in.
    Letter,
    /// 8.5 × 14 in.
    Legal,
    /// 11 × 17 in.
    Tabloid,
    /// Any size, width × height in mm.
    Custom {
        /// Width in mm.
        width: f64,
        /// Height in mm.
        height: f64,
    },
}

impl PaperSize {
    /// Portrait `(width, height)` in mm.
    pub fn dimensions(&self) -> (f64, f64) {
        match *self {
            PaperSize::A0 => (841.0, 1189.0),
            PaperSize::A1 => (594.0, 841.0),
            PaperSize::A2 => (420.0, 594.0),
            PaperSize::A3 => (297.0, 420.0),
            PaperSize::A4 => (210.0, 297.0),
            PaperSize::A5 => (148.0, 210.0),
            PaperSize::Letter => (215.9, 279.4),
            PaperSize::Legal => (215.9, 355.6),
            PaperSize::Tabloid => (279.4, 431.8),
            PaperSize::Custom { width, height } => (width, height),
        }
    }
}

impl FromStr for PaperSize {
    type Err = Error;

    /// `A0` … `A5`, `letter`, `legal`, `tabloid` (any case) or `WxH` in mm, e.g. `100x80`.
    fn from_str(s: &str) -> Result<Self> {
        let size = match s.to_ascii_lowercase().as_str() {
            "a0" => PaperSize::A0,
            "a1" => PaperSize::A1,
            "a2" => PaperSize::A2,
            "a3" => PaperSize::A3,
            "a4" => PaperSize::A4,
            "a5" => PaperSize::A5,
            "letter" => PaperSize::Letter,
            "legal" => PaperSize::Legal,
            "tabloid" => PaperSize::Tabloid,
            other => {
                let bad = || {
                    Error::invalid(
                        "page",
                        format!("'{s}': expected A0 to A5, letter, legal, tabloid or WxH in mm"),
                    )
                };
                let (w, h) = other.split_once('x').ok_or_else(bad)?;
                let w: f64 = w.trim().parse().map_err(|_| bad())?;
                let h: f64 = h.trim().parse().map_err(|_| bad())?;
                if !(w.is_finite() && h.is_finite() && w > 0.0 && h > 0.0 && w <= 1e5 && h <= 1e5) {
                    return Err(bad());
                }
                PaperSize::Custom {
                    width: w,
                    height: h,
                }
            }
        };
        Ok(size)
    }
}

impl fmt::Display for PaperSize {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PaperSize::Custom { width, height } => write!(f, "{width}x{height}"),
            other => write!(f, "{other:?}"),
        }
    }
}

/// Page size, orientation and margin: where a picture is fitted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PageSetup {
    /// Paper size.
    pub size: PaperSize,
    /// Swap width and height.
    #[serde(default)]
    pub landscape: bool,
    /// Margin on every side, mm.
    #[serde(default = "default_margin")]
    pub margin: f64,
}

fn default_margin() -> f64 {
    10.0
}

impl Default for PageSetup {
    /// A4 portrait with 10 mm margins.
    fn default() -> Self {
        Self {
            size: PaperSize::A4,
            landscape: false,
            margin: default_margin(),
        }
    }
}

impl PageSetup {
    /// With another paper size.
    #[must_use]
    pub fn with_size(mut self, size: PaperSize) -> Self {
        self.size = size;
        self
    }

    /// Landscape or portrait.
    #[must_use]
    pub fn with_landscape(mut self, landscape: bool) -> Self {
        self.landscape = landscape;
        self
    }

    /// With a margin in mm.
    #[must_use]
    pub fn with_margin(mut self, margin: f64) -> Self {
        self.margin = margin;
        self
    }

    /// `(width, height)` in mm after orientation. Named sizes are portrait unless `landscape`; a
    /// custom `W×H` page is taken as given, and `landscape` turns it so that it is wider than tall.
    pub fn dimensions(&self) -> (f64, f64) {
        let (w, h) = self.size.dimensions();
        match (self.size, self.landscape) {
            (_, true) => (w.max(h), w.min(h)),
            (PaperSize::Custom { .. }, false) => (w, h),
            (_, false) => (w.min(h), w.max(h)),
        }
    }

    /// Checks that the margin leaves a drawable area.
    ///
    /// # Errors
    /// [`Error::Invalid`] when the margin is negative, not finite, or eats the whole page.
    pub fn validate(&self) -> Result<()> {
        let (w, h) = self.dimensions();
        if !self.margin.is_finite() || self.margin < 0.0 || 2.0 * self.margin >= w.min(h) {
            return Err(Error::invalid(
                "margin",
                format!(
                    "{} mm: expected 0 ≤ margin < {} mm for this page",
                    self.margin,
                    w.min(h) / 2.0
                ),
            ));
        }
        Ok(())
    }

    /// The map that fits the box `min..max` (drawing units, y up) into the page inside the
    /// margins, keeping the aspect ratio and centring it — the listings' 4:3 window logic
    /// generalised to any page. A box with no extent is centred at scale 1.
    pub fn fit(&self, min: Point2, max: Point2) -> Transform2 {
        let (w, h) = self.dimensions();
        let avail = Point2::new(w - 2.0 * self.margin, h - 2.0 * self.margin);
        let size = max - min;
        let scale = match (size.x > 0.0, size.y > 0.0) {
            (true, true) => (avail.x / size.x).min(avail.y / size.y),
            (true, false) => avail.x / size.x,
            (false, true) => avail.y / size.y,
            (false, false) => 1.0,
        };
        let centre = (min + max) * 0.5;
        Transform2::translation(-centre.x, -centre.y)
            .then(Transform2::scale(scale, scale))
            .then(Transform2::translation(w / 2.0, h / 2.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_sizes_parse_and_orient() {
        assert_eq!("A4".parse::<PaperSize>().unwrap(), PaperSize::A4);
        assert_eq!(
            "letter".parse::<PaperSize>().unwrap().dimensions(),
            (215.9, 279.4)
        );
        assert_eq!(
            "100x80".parse::<PaperSize>().unwrap(),
            PaperSize::Custom {
                width: 100.0,
                height: 80.0
            }
        );
        assert!("B7".parse::<PaperSize>().is_err());
        assert!("0x10".parse::<PaperSize>().is_err());
        assert!("nanx10".parse::<PaperSize>().is_err());
        let setup = PageSetup::default().with_landscape(true);
        assert_eq!(setup.dimensions(), (297.0, 210.0));
        assert!(PageSetup::default().with_margin(200.0).validate().is_err());
    }

    #[test]
    fn fit_keeps_aspect_and_centres() {
        let setup = PageSetup::default()
            .with_size(PaperSize::Custom {
                width: 200.0,
                height: 100.0,
            })
            .with_margin(10.0);
        // A 4:3 box on a custom page of 200 × 100 mm (taken as given).
        let t = setup.fit(Point2::new(-2.0, -1.5), Point2::new(2.0, 1.5));
        let lo = t.apply(Point2::new(-2.0, -1.5));
        let hi = t.apply(Point2::new(2.0, 1.5));
        let (w, h) = setup.dimensions();
        assert_eq!((w, h), (200.0, 100.0));
        assert!(
            (hi.y - lo.y - 80.0).abs() < 1e-9,
            "height fills the 80 mm available"
        );
        assert!((hi.x - lo.x - 80.0 * 4.0 / 3.0).abs() < 1e-9, "aspect kept");
        assert!(
            ((lo + hi) * 0.5 - Point2::new(100.0, 50.0)).length() < 1e-9,
            "centred"
        );
        let custom = PageSetup::default().with_size(PaperSize::Custom {
            width: 100.0,
            height: 80.0,
        });
        assert_eq!(
            custom.dimensions(),
            (100.0, 80.0),
            "a custom page is as given"
        );
        let tall = PageSetup::default().with_size(PaperSize::Custom {
            width: 80.0,
            height: 100.0,
        });
        assert_eq!(tall.with_landscape(true).dimensions(), (100.0, 80.0));
    }
}
