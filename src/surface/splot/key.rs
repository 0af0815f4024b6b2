//! gnuplot's key on a 3D page placed as gnuplot's (graph3d.c's `do_3dkey_layout`): its
//! entries, their line samples and texts, in gnuplot's character units (`h_char`, `v_char`,
//! `h_tic` of [`GnuplotFrame`]), with `set key at screen X,Y`, `left|right`, `top|bottom`,
//! `box`, `title`, `samplen`, `spacing`, `width`, `reverse` and `Left|Right`.

use super::page::{page_text_to_screen, LABEL_MM};
use super::styles::KeySample;
use super::{GnuplotFrame, AXES, LABELS};
use crate::drawing::Pen;
use crate::error::Result;
use crate::geom::{Point2, Transform2};
use crate::render::ScreenScene;
use crate::text::{Anchor, HAlign, StrokeFont, VAlign};

/// How gnuplot's key is laid out (`set key …`); the default is gnuplot's.
#[derive(Debug, Clone, PartialEq)]
pub struct KeyLayout {
    /// `at screen X,Y`: the key's corner at these fractions of the page (x right, y up); its
    /// top there and its right side (left with [`KeyLayout::left`]).
    pub at: Option<(f64, f64)>,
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
const SVG_SPACE_MM: f64 = 12.0 * 0.2778 * 25.4 / 96.0;

/// Where gnuplot's key puts its entries, page mm (y up).
struct Geometry {
    /// The entries' reference x (graph3d.c's `xinkey`) and the first entry's centre y.
    x: f64,
    y: f64,
    /// One entry's height.
    row: f64,
    /// The sample's ends and the texts' left and right anchors, from `x`.
    sample: (f64, f64),
    text: (f64, f64),
    /// The title's centre, if any.
    title: Option<Point2>,
    /// The key's box: left, right, bottom, top; and the line under the title (its y).
    outline: [f64; 4],
    title_rule: Option<f64>,
}

/// graph3d.c's key layout for entries of at most `chars` characters, inside the plot `bounds`
/// (left, right, bottom, top, mm) of a page `page` mm.
fn geometry(
    layout: &KeyLayout,
    frame: &GnuplotFrame,
    bounds: [f64; 4],
    page: (f64, f64),
    (chars, entries): (usize, usize),
) -> Geometry {
    let (hc, vc, tic) = (frame.char_width, frame.char_height, frame.tic);
    let sample = layout.sample_length.max(0.0) * hc + tic;
    let mut row = tic * 1.25 * layout.spacing;
    if row < vc {
        row = vc * layout.spacing;
    }
    let chars = chars as f64;
    let (sample_at, text, size_left, size_right) = if layout.reverse {
        let right = hc * (chars + 2.0 + layout.width);
        ((-sample, 0.0), (hc, hc * (chars + 1.0)), hc + sample, right)
    } else {
        let left = hc * (chars + 2.0 + layout.width);
        ((0.0, sample), (-hc * (chars + 1.0), -hc), left, hc + sample)
    };
    let title_chars = layout.title.as_ref().map_or(0, |t| t.chars().count()) as f64;
    let title_h = if layout.title.is_some() { vc } else { 0.0 };
    let width = (size_left + size_right).max(title_chars * hc);
    let height = title_h + row * entries as f64;
    let [l, r, b, t] = bounds;
    let (xleft, ytop) = match layout.at {
        Some((fx, fy)) => {
            let (cx, cy) = (fx * page.0, fy * page.1);
            (if layout.left { cx } else { cx - width }, cy)
        }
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

/// gnuplot's key: one entry a line from the top down, its text before its line sample (after
/// it with `reverse`): the `titles` (each with its sample's style), then the contour `levels`
/// (each on its level's layer, from the highest), in the plot area `bounds` (left, right,
/// bottom, top, page mm).
pub(super) fn add_gnuplot_key(
    screen: &mut ScreenScene,
    titles: &[(&str, u32, KeySample)],
    levels: &[(String, u32)],
    (frame, to_page): (GnuplotFrame, Transform2),
    (layout, bounds, page): (&KeyLayout, [f64; 4], (f64, f64)),
) -> Result<()> {
    let font = StrokeFont::roman_simplex();
    let label_style = screen.style(LABELS, &Pen::default());
    // The box in the border's pen (the axes layer's first style, as the frame draws it).
    let border = match screen.styles.find_layer(AXES) {
        Some(style) => style,
        None => screen.style(AXES, &Pen::default()),
    };
    let entries = titles
        .iter()
        .map(|&(t, style, kind)| (t.to_string(), style, kind))
        .chain(
            levels
                .iter()
                .map(|(text, style)| (text.clone(), *style, KeySample::Line)),
        )
        .collect::<Vec<_>>();
    // gnuplot counts the characters of an entry without its leading spaces.
    let chars = entries
        .iter()
        .map(|(t, ..)| t.trim_start().chars().count())
        .max()
        .unwrap_or(0);
    let g = geometry(layout, &frame, bounds, page, (chars, entries.len()));
    let mut put = |strokes: Vec<Vec<Point2>>, style: u32| {
        if !strokes.is_empty() {
            screen
                .texts
                .push((style, page_text_to_screen(strokes, &to_page)));
        }
    };
    if let (Some(at), Some(title)) = (g.title, &layout.title) {
        put(
            font.layout(title, LABEL_MM, at, Anchor::CENTRE, 0.0)?,
            label_style,
        );
    }
    if layout.boxed && !entries.is_empty() {
        let [l, r, b, t] = g.outline;
        let p = Point2::new;
        let mut lines = vec![vec![p(l, b), p(l, t), p(r, t), p(r, b), p(l, b)]];
        lines.extend(g.title_rule.map(|y| vec![p(l, y), p(r, y)]));
        put(lines, border);
    }
    for (row, (text, style, kind)) in entries.into_iter().enumerate() {
        let y = g.y - row as f64 * g.row;
        let line = kind.strokes(
            Point2::new(g.x + g.sample.0, y),
            Point2::new(g.x + g.sample.1, y),
        );
        // Leading spaces (of `%8.3g` labels) as wide as the svg font's, so that left-justified
        // text starts where gnuplot's ink does.
        let spaces = text.len() - text.trim_start().len();
        let (at, anchor) = if layout.left_justified {
            let at = g.x + g.text.0 + spaces as f64 * SVG_SPACE_MM;
            (at, Anchor::new(HAlign::Left, VAlign::Middle))
        } else {
            (g.x + g.text.1, Anchor::RIGHT_MIDDLE)
        };
        let text = text.trim_start();
        let strokes = font.layout(text, LABEL_MM, Point2::new(at, y), anchor, 0.0)?;
        put(line, style);
        put(strokes, label_style);
    }
    Ok(())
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
        let frame = GnuplotFrame::svg(1);
        let page = (600.0 * px, 480.0 * px);
        let layout = KeyLayout {
            at: Some((1.0, 0.9)),
            ..KeyLayout::default()
        };
        let g = geometry(&layout, &frame, [0.0; 4], page, (8, 20));
        let close = |mm: f64, want_px: f64| (mm / px - want_px).abs() < 0.05;
        assert!(close(g.x + g.sample.0, 549.0) && close(g.x + g.sample.1, 591.6));
        assert!(close(g.x + g.text.1, 540.6));
        assert!(close(page.1 - g.y, 57.0));
        assert!(close(g.row, 18.0));
    }
}
