//! gnuplot's key layout (graph3d.c's `do_3dkey_layout`, boundary.c's `do_key_layout`): where
//! the entries, their line samples and texts, the title and the box go, in gnuplot's
//! character units (`h_char`, `v_char`, `h_tic`), with `set key at`, `left|right`,
//! `top|bottom`, `box`, `title`, `samplen`, `spacing`, `width`, `reverse` and `Left|Right`.

use super::frame::{Frame, FrameStyle, KeyEntry};
use crate::error::Result;
use crate::geom::Point2;
use crate::text::{Anchor, HAlign, StrokeFont, VAlign};

/// A position of `set key at`, in one coordinate system for both coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum KeyAt {
    /// `screen`: fractions of the page (x right, y up).
    Screen(f64, f64),
    /// `graph`: fractions of the plot's frame.
    Graph(f64, f64),
    /// `first` (the default): data coordinates.
    First(f64, f64),
}

/// How gnuplot's key is laid out (`set key …`); the default is gnuplot's.
#[derive(Debug, Clone, PartialEq)]
pub struct KeyLayout {
    /// `at …`: the key's corner there, its top and its right side (left with
    /// [`KeyLayout::left`]).
    pub at: Option<KeyAt>,
    /// `left`: at the plot's left (or with its left side at [`KeyLayout::at`]).
    pub left: bool,
    /// `bottom`: at the plot's bottom (ignored with [`KeyLayout::at`], as gnuplot's).
    pub bottom: bool,
    /// `title "…"`: a line centred above the entries.
    pub title: Option<String>,
    /// `samplen N`: the line sample N characters long (plus a tic), default 4.
    pub sample_length: f64,
    /// `spacing N`: entries N lines apart, default 1.
    pub spacing: f64,
    /// `width N`: N more characters for the texts, default 0.
    pub width: f64,
    /// `reverse`: the sample left of the text.
    pub reverse: bool,
    /// `Left`: texts left-justified (default `Right`).
    pub left_justified: bool,
    /// `box`: a box around the key, and a line under its title.
    pub boxed: bool,
}

impl Default for KeyLayout {
    fn default() -> Self {
        Self {
            at: None,
            left: false,
            bottom: false,
            title: None,
            sample_length: 4.0,
            spacing: 1.0,
            width: 0.0,
            reverse: false,
            left_justified: false,
            boxed: false,
        }
    }
}

/// The advance of a space in the svg terminal's 12 px Arial (0.278 em), mm.
pub(crate) const SVG_SPACE_MM: f64 = 12.0 * 0.2778 * 25.4 / 96.0;

/// Where gnuplot's key puts its entries, page mm (y up).
pub(crate) struct Geometry {
    /// The entries' reference x (graph3d.c's `xinkey`) and the first entry's centre y.
    pub x: f64,
    pub y: f64,
    /// One entry's height.
    pub row: f64,
    /// The sample's ends and the texts' left and right anchors, from `x`.
    pub sample: (f64, f64),
    pub text: (f64, f64),
    /// The title's centre, if any.
    pub title: Option<Point2>,
    /// The key's box: left, right, bottom, top; and the line under the title (its y).
    pub outline: [f64; 4],
    pub title_rule: Option<f64>,
}

impl Geometry {
    /// The lines of `set key box`: the outline, and the line under the title if any.
    pub(crate) fn box_lines(&self) -> Vec<Vec<Point2>> {
        let [l, r, b, t] = self.outline;
        let p = Point2::new;
        let mut lines = vec![vec![p(l, b), p(l, t), p(r, t), p(r, b), p(l, b)]];
        lines.extend(self.title_rule.map(|y| vec![p(l, y), p(r, y)]));
        lines
    }
}

/// graph3d.c's (and boundary.c's) key layout for entries of at most `chars` characters, in
/// gnuplot's character units `(h_char, v_char, h_tic)` (mm), inside the plot `bounds` (left,
/// right, bottom, top, mm; y up) or at the page point `at`; the text side of the key is
/// `chars + pad` characters wide (`pad` 2 on 3D pages, 1 on 2D ones, as gnuplot's).
pub(crate) fn geometry(
    layout: &KeyLayout,
    (hc, vc, tic, pad): (f64, f64, f64, f64),
    bounds: [f64; 4],
    at: Option<Point2>,
    (chars, entries): (usize, usize),
) -> Geometry {
    let sample = layout.sample_length.max(0.0) * hc + tic;
    let mut row = tic * 1.25 * layout.spacing;
    if row < vc {
        row = vc * layout.spacing;
    }
    let chars = chars as f64;
    let (sample_at, text, size_left, size_right) = if layout.reverse {
        let right = hc * (chars + pad + layout.width);
        ((-sample, 0.0), (hc, hc * (chars + 1.0)), hc + sample, right)
    } else {
        let left = hc * (chars + pad + layout.width);
        ((0.0, sample), (-hc * (chars + 1.0), -hc), left, hc + sample)
    };
    let title_chars = layout.title.as_ref().map_or(0, |t| t.chars().count()) as f64;
    let title_h = if layout.title.is_some() { vc } else { 0.0 };
    let width = (size_left + size_right).max(title_chars * hc);
    let height = title_h + row * entries as f64;
    let [l, r, b, t] = bounds;
    let (xleft, ytop) = match at {
        Some(c) => (if layout.left { c.x } else { c.x - width }, c.y),
        None => {
            let xleft = if layout.left {
                l + tic
            } else {
                r - tic - width
            };
            let ytop = if layout.bottom {
                b + tic + height
            } else {
                t - tic
            };
            (xleft, ytop)
        }
    };
    Geometry {
        x: xleft + size_left,
        y: ytop - title_h - 0.5 * row,
        row,
        sample: sample_at,
        text,
        title: layout
            .title
            .as_ref()
            .map(|_| Point2::new(xleft + 0.5 * width, ytop - 0.5 * title_h)),
        outline: [xleft, xleft + width, ytop - height, ytop],
        title_rule: layout.title.as_ref().map(|_| ytop - title_h),
    }
}

/// gnuplot's 12 px svg font's character units, mm: `(h_char, v_char, h_tic)`, and the
/// characters boundary.c adds to a 2D key's texts.
const SVG_UNITS: (f64, f64, f64, f64) = (8.4 * PX, 18.0 * PX, 9.0 * PX, 1.0);

/// A 2D key: its entries, the box's lines and the title's strokes.
pub(crate) type Key2d = (Vec<KeyEntry>, Vec<Vec<Point2>>, Vec<Vec<Point2>>);

/// One svg pixel, mm.
const PX: f64 = 25.4 / 96.0;

/// The key of a 2D plot laid out as gnuplot's, in the svg terminal's character units, inside
/// `frame` on a page `page` mm: the entries (text strokes and sample line, in `titles`
/// order), the box's lines (with `box`: the outline and the line under the title) and the
/// title's strokes.
pub(crate) fn key_2d(
    style: &FrameStyle,
    frame: &Frame,
    titles: &[&str],
    layout: &KeyLayout,
    page: (f64, f64),
) -> Result<Key2d> {
    if titles.is_empty() {
        return Ok((Vec::new(), Vec::new(), Vec::new()));
    }
    let font = StrokeFont::roman_simplex();
    let (lo, hi) = (frame.rect.min, frame.rect.max);
    let at = layout.at.map(|at| match at {
        KeyAt::Screen(x, y) => Point2::new(x * page.0, y * page.1),
        KeyAt::Graph(x, y) => Point2::new(lo.x + x * (hi.x - lo.x), lo.y + y * (hi.y - lo.y)),
        KeyAt::First(x, y) => frame.to_page(Point2::new(x, y)),
    });
    let chars = titles.iter().map(|t| t.chars().count()).max().unwrap_or(0);
    let bounds = [lo.x, hi.x, lo.y, hi.y];
    let g = geometry(layout, SVG_UNITS, bounds, at, (chars, titles.len()));
    let size = style.font_size;
    let mut entries = Vec::new();
    for (row, title) in titles.iter().enumerate() {
        let y = g.y - row as f64 * g.row;
        let line = vec![
            Point2::new(g.x + g.sample.0, y),
            Point2::new(g.x + g.sample.1, y),
        ];
        let (x, anchor) = if layout.left_justified {
            (g.x + g.text.0, Anchor::new(HAlign::Left, VAlign::Middle))
        } else {
            (g.x + g.text.1, Anchor::RIGHT_MIDDLE)
        };
        let text = font.layout(title, size, Point2::new(x, y), anchor, 0.0)?;
        entries.push((text, line));
    }
    let title = match (g.title, &layout.title) {
        (Some(at), Some(t)) => font.layout(t, size, at, Anchor::CENTRE, 0.0)?,
        _ => Vec::new(),
    };
    let lines = if layout.boxed {
        g.box_lines()
    } else {
        Vec::new()
    };
    Ok((entries, lines, title))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// contours.dem's key (`set key at screen 1.0, 0.9`) on gnuplot's 600 × 480 svg page: the
    /// samples from 549.04 to 591.60 px, the texts' right ends at 540.65 px, the first entry's
    /// centre 57 px from the top (gnuplot's SVG).
    #[test]
    fn the_key_at_a_screen_position_as_gnuplots() {
        let px = 25.4 / 96.0;
        let units = (8.4 * px, 18.0 * px, 9.0 * px, 2.0);
        let page = (600.0 * px, 480.0 * px);
        let layout = KeyLayout {
            at: Some(KeyAt::Screen(1.0, 0.9)),
            ..KeyLayout::default()
        };
        let at = Point2::new(page.0, 0.9 * page.1);
        let g = geometry(&layout, units, [0.0; 4], Some(at), (8, 20));
        let close = |mm: f64, want_px: f64| (mm / px - want_px).abs() < 0.05;
        assert!(close(g.x + g.sample.0, 549.0) && close(g.x + g.sample.1, 591.6));
        assert!(close(g.x + g.text.1, 540.6));
        assert!(close(page.1 - g.y, 57.0));
        assert!(close(g.row, 18.0));
    }
}
