//! The plot frame on the page: its rectangle, the data ↔ page map, and the decoration drawn
//! around it (border, tics, zero axes, tick labels, title, axis labels, key).
//!
//! Everything is in page millimetres, y up. Text is laid out with the Hershey stroke font so
//! that a pen plotter can draw it.

use super::axis::Axis;
use crate::error::Result;
use crate::geom::clip::Rect;
use crate::geom::Point2;
use crate::text::{Anchor, HAlign, StrokeFont, VAlign};

/// Sizes of the decoration, in mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameStyle {
    /// Cap height of tick labels, axis labels and key entries.
    pub font_size: f64,
    /// Cap height of the title.
    pub title_size: f64,
    /// Length of the tics, drawn inwards from the border (mirrored on the top and right sides).
    pub tic_length: f64,
    /// Smallest distance between x tics.
    pub x_tic_spacing: f64,
    /// Smallest distance between y tics.
    pub y_tic_spacing: f64,
}

impl Default for FrameStyle {
    /// 3 mm labels, 4.5 mm title, 2 mm tics, x tics at least 25 mm and y tics 15 mm apart.
    fn default() -> Self {
        Self {
            font_size: 3.0,
            title_size: 4.5,
            tic_length: 2.0,
            x_tic_spacing: 25.0,
            y_tic_spacing: 15.0,
        }
    }
}

impl FrameStyle {
    /// Space between a label and what it labels.
    pub(crate) fn gap(&self) -> f64 {
        0.6 * self.font_size
    }
}

/// The frame: where the data window sits on the page.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// The frame rectangle, page mm.
    pub rect: Rect,
    /// The horizontal axis.
    pub x: Axis,
    /// The vertical axis.
    pub y: Axis,
}

/// Polylines of decoration, sorted by the layer they go to.
#[derive(Debug, Default)]
pub(crate) struct Decoration {
    pub border: Vec<Vec<Point2>>,
    pub axes: Vec<Vec<Point2>>,
    pub text: Vec<Vec<Point2>>,
}

/// One key entry: the title's text polylines and the sample line.
pub(crate) type KeyEntry = (Vec<Vec<Point2>>, Vec<Point2>);

/// Texts placed around the frame.
#[derive(Debug, Default)]
pub(crate) struct Labels<'a> {
    pub title: Option<&'a str>,
    pub x_label: Option<&'a str>,
    pub y_label: Option<&'a str>,
}

impl Frame {
    /// The page point of data point `d`.
    pub fn to_page(&self, d: Point2) -> Point2 {
        let (lo, hi) = (self.rect.min, self.rect.max);
        Point2::new(
            lo.x + self.x.fraction(d.x) * (hi.x - lo.x),
            lo.y + self.y.fraction(d.y) * (hi.y - lo.y),
        )
    }

    /// The data point at page point `p` (the inverse of [`to_page`](Self::to_page)).
    pub fn to_data(&self, p: Point2) -> Point2 {
        let (lo, hi) = (self.rect.min, self.rect.max);
        let u = (p.x - lo.x) / (hi.x - lo.x);
        let v = (p.y - lo.y) / (hi.y - lo.y);
        Point2::new(self.x.value_at(u), self.y.value_at(v))
    }

    /// Border, tics, zero axes (when `zero_axes` and 0 is strictly inside a range), tick labels
    /// and the texts around the frame.
    pub(crate) fn decorate(
        &self,
        style: &FrameStyle,
        labels: &Labels<'_>,
        zero_axes: bool,
        border: u32,
    ) -> Result<Decoration> {
        let font = StrokeFont::roman_simplex();
        let (lo, hi) = (self.rect.min, self.rect.max);
        let mut d = Decoration::default();
        if border & 15 == 15 {
            d.border.push(vec![
                lo,
                Point2::new(hi.x, lo.y),
                hi,
                Point2::new(lo.x, hi.y),
                lo,
            ]);
        } else {
            // gnuplot's `set border` bits: 1 bottom, 2 left, 4 top, 8 right.
            let sides = [
                (1, [lo, Point2::new(hi.x, lo.y)]),
                (2, [lo, Point2::new(lo.x, hi.y)]),
                (4, [Point2::new(lo.x, hi.y), hi]),
                (8, [Point2::new(hi.x, lo.y), hi]),
            ];
            for (bit, [a, b]) in sides {
                if border & bit != 0 {
                    d.border.push(vec![a, b]);
                }
            }
        }
        let tic = style.tic_length.min(0.25 * (hi - lo).min_element());
        self.draw_tics(style, tic, font, &mut d)?;
        let gap = style.gap();
        if zero_axes && self.y.strictly_contains(0.0) {
            let y = self.to_page(Point2::ZERO).y;
            d.axes
                .push(vec![Point2::new(lo.x, y), Point2::new(hi.x, y)]);
        }
        if zero_axes && self.x.strictly_contains(0.0) {
            let x = self.to_page(Point2::ZERO).x;
            d.axes
                .push(vec![Point2::new(x, lo.y), Point2::new(x, hi.y)]);
        }
        let centre_x = 0.5 * (lo.x + hi.x);
        if let Some(title) = labels.title {
            let at = Point2::new(centre_x, hi.y + 2.0 * gap);
            let anchor = Anchor::new(HAlign::Centre, VAlign::Baseline);
            d.text
                .extend(font.layout(title, style.title_size, at, anchor, 0.0)?);
        }
        if let Some(label) = labels.x_label {
            let at = Point2::new(
                centre_x,
                lo.y - 3.0 * gap - tic_label_reach(style, &self.x, true),
            );
            d.text
                .extend(font.layout(label, style.font_size, at, Anchor::CENTRE_TOP, 0.0)?);
        }
        if let Some(label) = labels.y_label {
            let widest = self
                .y
                .labels()
                .iter()
                .map(|t| font.width(t, style.font_size))
                .fold(0.0, f64::max);
            let reach = widest + tic_label_reach(style, &self.y, false);
            let at = Point2::new(lo.x - 3.0 * gap - reach, 0.5 * (lo.y + hi.y));
            // Turned a quarter turn counter-clockwise, its top faces left.
            let anchor = Anchor::new(HAlign::Centre, VAlign::Baseline);
            let angle = std::f64::consts::FRAC_PI_2;
            d.text
                .extend(font.layout(label, style.font_size, at, anchor, angle)?);
        }
        Ok(d)
    }

    /// The key inside the corner `place` names: the entries (text right-justified before the
    /// sample line, as gnuplot's) and, for a boxed key, the box.
    pub(crate) fn key_at(
        &self,
        style: &FrameStyle,
        titles: &[&str],
        place: KeyPlace,
    ) -> Result<(Vec<KeyEntry>, Option<Vec<Point2>>)> {
        let font = StrokeFont::roman_simplex();
        let size = style.font_size;
        let pad = style.tic_length + style.gap();
        let sample = 4.0 * size;
        let widest = titles
            .iter()
            .map(|t| font.width(t, size))
            .fold(0.0, f64::max);
        let block = widest + style.gap() + sample;
        let right = if place.left {
            self.rect.min.x + pad + block
        } else {
            self.rect.max.x - pad
        };
        let rows = titles.len() as f64;
        let top = if place.bottom {
            self.rect.min.y + pad + 1.6 * size * rows - 0.6 * size
        } else {
            self.rect.max.y - pad
        };
        let mut out = Vec::new();
        for (i, title) in titles.iter().enumerate() {
            let y = top - 0.5 * size - 1.6 * size * i as f64;
            let at = Point2::new(right - sample - style.gap(), y);
            let text = font.layout(title, size, at, Anchor::RIGHT_MIDDLE, 0.0)?;
            let line = vec![Point2::new(right - sample, y), Point2::new(right, y)];
            out.push((text, line));
        }
        let frame = (place.boxed && !titles.is_empty()).then(|| {
            let g = 0.5 * style.gap();
            let (x0, x1) = (right - block - g, right + g);
            let (y1, y0) = (top + g, top - 1.6 * size * rows + 0.6 * size - g);
            key_box(x0, y0, x1, y1)
        });
        Ok((out, frame))
    }
}

/// The box around a key: the closed outline of the rectangle from `(x0, y0)` to `(x1, y1)`.
pub(super) fn key_box(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<Point2> {
    vec![
        Point2::new(x0, y0),
        Point2::new(x1, y0),
        Point2::new(x1, y1),
        Point2::new(x0, y1),
        Point2::new(x0, y0),
    ]
}

/// Where the key sits inside the frame (gnuplot's `set key left|right top|bottom box`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct KeyPlace {
    /// At the left side instead of the right.
    pub left: bool,
    /// At the bottom instead of the top.
    pub bottom: bool,
    /// With a box around it.
    pub boxed: bool,
}

/// How far beyond their gap the tic labels of `axis` reach out from the frame, mm: the
/// labels' height (x, taller when turned) or nothing (y, whose widths the caller adds), the
/// mark's length when the marks point out, and an offset away from the frame.
pub(crate) fn tic_label_reach(style: &FrameStyle, axis: &Axis, horizontal: bool) -> f64 {
    let font = StrokeFont::roman_simplex();
    let size = style.font_size;
    let out = if axis.look.inward {
        0.0
    } else {
        style.tic_length * axis.look.scale.0.max(0.0)
    };
    if horizontal {
        let widest = axis
            .labels()
            .iter()
            .map(|t| font.width(t, size))
            .fold(0.0, f64::max);
        let turn = axis.look.rotate.to_radians();
        let height = if axis.look.rotate == 0.0 {
            size
        } else {
            widest * turn.sin().abs() + size * turn.cos().abs()
        };
        height + out + (-axis.look.offset.1 * 1.6 * size).max(0.0)
    } else {
        out + (-axis.look.offset.0 * font.width("0", size)).max(0.0)
    }
}

/// The space the decoration needs outside the frame, mm: `(left, bottom, right, top)`.
pub(crate) fn margins(
    style: &FrameStyle,
    labels: &Labels<'_>,
    x: &Axis,
    y: &Axis,
) -> (f64, f64, f64, f64) {
    let font = StrokeFont::roman_simplex();
    let size = style.font_size;
    let gap = style.gap();
    let widest = |a: &Axis| {
        a.labels()
            .iter()
            .map(|t| font.width(t, size))
            .fold(0.0, f64::max)
    };
    let mut left = gap + widest(y) + tic_label_reach(style, y, false);
    if labels.y_label.is_some() {
        left += 2.0 * gap + size;
    }
    let mut bottom = gap + tic_label_reach(style, x, true);
    if labels.x_label.is_some() {
        bottom += 2.0 * gap + size;
    }
    let right = (0.5 * widest(x)).max(0.5 * size);
    let top = match labels.title {
        Some(_) => 3.0 * gap + style.title_size,
        None => 0.5 * size,
    };
    (left, bottom, right, top)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame() -> Frame {
        Frame {
            rect: Rect::new(Point2::new(20.0, 10.0), Point2::new(120.0, 60.0)).unwrap(),
            x: Axis::new("x", Some((-1.0, 3.0)), (0.0, 0.0), 5).unwrap(),
            y: Axis::new("y", Some((10.0, 0.0)), (0.0, 0.0), 3).unwrap(),
        }
    }

    #[test]
    fn page_and_data_maps_are_inverse() {
        let f = frame();
        assert_eq!(f.to_page(Point2::new(-1.0, 10.0)), Point2::new(20.0, 10.0));
        assert_eq!(f.to_page(Point2::new(3.0, 0.0)), Point2::new(120.0, 60.0));
        let d = Point2::new(0.7, 2.5);
        assert!((f.to_data(f.to_page(d)) - d).length() < 1e-12);
    }

    #[test]
    fn border_bits_draw_gnuplots_sides() {
        let f = frame();
        let sides = |border| {
            let d = f
                .decorate(&FrameStyle::default(), &Labels::default(), false, border)
                .unwrap();
            // Tic marks are 2-point lines too; the sides are the ones as long as the frame.
            d.border
                .into_iter()
                .filter(|l| {
                    let len = (l[l.len() - 1] - l[0]).length();
                    len > 10.0 || l.len() == 5
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(sides(15).len(), 1, "the whole frame as one closed line");
        let (lo, hi) = (f.rect.min, f.rect.max);
        assert_eq!(
            sides(3),
            vec![
                vec![lo, Point2::new(hi.x, lo.y)],
                vec![lo, Point2::new(lo.x, hi.y)]
            ]
        );
        assert!(sides(0).is_empty());
    }

    #[test]
    fn decoration_has_border_tics_and_axes() {
        let f = frame();
        let d = f
            .decorate(&FrameStyle::default(), &Labels::default(), true, 15)
            .unwrap();
        // Border + 2 tics for each of the 5 x ticks and 3 y ticks.
        assert_eq!(d.border.len(), 1 + 2 * 5 + 2 * 3);
        // Only x = 0 is strictly inside; y = 0 is the top end of the reversed range.
        assert_eq!(
            d.axes,
            vec![vec![Point2::new(45.0, 10.0), Point2::new(45.0, 60.0)]]
        );
        assert!(!d.text.is_empty());
        let (lo, hi) = (f.rect.min, f.rect.max);
        for p in d.text.iter().flatten() {
            let outside = p.x < lo.x || p.y < lo.y || p.x > hi.x || p.y > hi.y;
            assert!(outside, "tick label inside the frame at {p:?}");
        }
    }
}
