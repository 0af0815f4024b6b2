//! Glyphs and the table of a font file's glyphs with its metrics: what both the font
//! ([`StrokeFont`](super::StrokeFont)) and the composed glyphs are made of.

use crate::geom::Point2;

/// One glyph in font units: y **down** as in the `.jhf` file, the baseline and cap line at the
/// font's [`baseline`](super::StrokeFont::baseline) and
/// [`cap line`](super::StrokeFont::cap_line).
#[derive(Debug, Clone, PartialEq)]
pub struct Glyph {
    /// Where the advance starts (x).
    pub left: f64,
    /// Where the advance ends (x); the advance width is `right − left`.
    pub right: f64,
    /// Pen-down strokes, each at least one point.
    pub strokes: Vec<Vec<Point2>>,
}

impl Glyph {
    /// The advance width in font units.
    pub fn advance(&self) -> f64 {
        self.right - self.left
    }
}

/// The glyphs of a font file for consecutive characters from `first`, and the font's metrics.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct GlyphTable {
    /// Glyphs for consecutive characters from `first`.
    pub glyphs: Vec<Glyph>,
    /// The first character's code.
    pub first: u32,
    /// The baseline's y in font units (y down).
    pub baseline: f64,
    /// The cap line's y in font units (y down).
    pub cap_line: f64,
}

impl GlyphTable {
    /// The file's own glyph for `c`, if it has one.
    pub fn direct(&self, c: char) -> Option<&Glyph> {
        let i = (c as u32).checked_sub(self.first)?;
        self.glyphs.get(i as usize)
    }

    /// The baseline's y.
    pub fn baseline(&self) -> f64 {
        self.baseline
    }

    /// The cap line's y.
    pub fn cap_line(&self) -> f64 {
        self.cap_line
    }
}
