//! The sheet after ISO 5457: A4 … A0 trimmed sizes, the drawing frame with a 20 mm filing
//! margin on the left and 10 mm on the other sides, and the four centring marks.

use crate::drawing::{PaperSize, Polyline};
use crate::error::{Error, Result};
use crate::geom::Point2;
use std::fmt;
use std::str::FromStr;

/// Filing margin on the left edge, mm.
pub const FILING_MARGIN: f64 = 20.0;
/// Border on the other edges, mm.
pub const BORDER: f64 = 10.0;
/// How far a centring mark reaches past the frame into the drawing space, mm.
pub const CENTRING_MARK_INSIDE: f64 = 5.0;

/// An ISO 216 A-series trimmed sheet.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SheetSize {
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
}

impl SheetSize {
    /// Portrait (width, height) in mm.
    pub fn portrait(self) -> (f64, f64) {
        match self {
            SheetSize::A0 => (841.0, 1189.0),
            SheetSize::A1 => (594.0, 841.0),
            SheetSize::A2 => (420.0, 594.0),
            SheetSize::A3 => (297.0, 420.0),
            SheetSize::A4 => (210.0, 297.0),
        }
    }
}

impl TryFrom<PaperSize> for SheetSize {
    type Error = Error;

    /// The ISO 5457 sheet of a paper size: A0 … A4; any other paper is refused.
    fn try_from(paper: PaperSize) -> Result<Self> {
        match paper {
            PaperSize::A0 => Ok(SheetSize::A0),
            PaperSize::A1 => Ok(SheetSize::A1),
            PaperSize::A2 => Ok(SheetSize::A2),
            PaperSize::A3 => Ok(SheetSize::A3),
            PaperSize::A4 => Ok(SheetSize::A4),
            other => Err(Error::invalid(
                "sheet size",
                format!("'{other}': expected A4, A3, A2, A1 or A0 (ISO 5457)"),
            )),
        }
    }
}

impl FromStr for SheetSize {
    type Err = Error;

    /// `A0` … `A4`, any case: the paper names every command reads ([`PaperSize`]), of which a
    /// sheet takes the ISO 5457 ones.
    fn from_str(s: &str) -> Result<Self> {
        let refused = || {
            Error::invalid(
                "sheet size",
                format!("'{s}': expected A4, A3, A2, A1 or A0 (ISO 5457)"),
            )
        };
        let paper: PaperSize = s.parse().map_err(|_| refused())?;
        SheetSize::try_from(paper).map_err(|_| refused())
    }
}

impl fmt::Display for SheetSize {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{self:?}")
    }
}

/// A sheet size in an orientation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SheetFormat {
    /// The size.
    pub size: SheetSize,
    /// Wider than tall.
    pub landscape: bool,
}

impl SheetFormat {
    /// The ISO 5457 orientation of `size`: A4 portrait, the larger sizes landscape.
    pub fn standard(size: SheetSize) -> Self {
        Self {
            size,
            landscape: size != SheetSize::A4,
        }
    }

    /// (width, height) in mm.
    pub fn dimensions(&self) -> (f64, f64) {
        let (w, h) = self.size.portrait();
        if self.landscape {
            (h, w)
        } else {
            (w, h)
        }
    }

    /// The drawing frame: lower-left and upper-right corners, mm.
    pub fn frame(&self) -> (Point2, Point2) {
        let (w, h) = self.dimensions();
        (
            Point2::new(FILING_MARGIN, BORDER),
            Point2::new(w - BORDER, h - BORDER),
        )
    }

    /// The frame rectangle and the four centring marks (from the trimmed edge, across the
    /// border, to `CENTRING_MARK_INSIDE` inside the frame, at the middle of each side).
    pub fn frame_lines(&self) -> Vec<Polyline> {
        let (w, h) = self.dimensions();
        let (lo, hi) = self.frame();
        let p = Point2::new;
        let inside = CENTRING_MARK_INSIDE;
        vec![
            Polyline::closed(vec![lo, p(hi.x, lo.y), hi, p(lo.x, hi.y)]),
            Polyline::open(vec![p(w / 2.0, 0.0), p(w / 2.0, lo.y + inside)]),
            Polyline::open(vec![p(w / 2.0, h), p(w / 2.0, hi.y - inside)]),
            Polyline::open(vec![p(0.0, h / 2.0), p(lo.x + inside, h / 2.0)]),
            Polyline::open(vec![p(w, h / 2.0), p(hi.x - inside, h / 2.0)]),
        ]
    }
}

impl fmt::Display for SheetFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} {}",
            self.size,
            if self.landscape {
                "landscape"
            } else {
                "portrait"
            }
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_and_frames() {
        let a4 = SheetFormat::standard("a4".parse().unwrap());
        assert_eq!(a4.dimensions(), (210.0, 297.0));
        assert_eq!(
            a4.frame(),
            (Point2::new(20.0, 10.0), Point2::new(200.0, 287.0))
        );
        let a3 = SheetFormat::standard(SheetSize::A3);
        assert_eq!(a3.dimensions(), (420.0, 297.0));
        assert_eq!(a3.to_string(), "A3 landscape");
        let lines = a3.frame_lines();
        assert_eq!(lines.len(), 5);
        assert!((lines[0].length() - 2.0 * (390.0 + 277.0)).abs() < 1e-9);
        assert!(
            (lines[3].length() - 25.0).abs() < 1e-9,
            "left mark crosses the filing margin"
        );
        let err = "B7".parse::<SheetSize>().unwrap_err().to_string();
        assert!(err.contains("'B7'") && err.contains("A4, A3"), "{err}");
    }
}
