//! gnuplot's key on a 3D page placed as gnuplot's: the layout of
//! [`crate::plot::gnuplot_key`] in the units of [`GnuplotFrame`] (`h_char`, `v_char`,
//! `h_tic`), drawn in stroke text and line samples; `at screen` only (`graph` and `first`
//! positions are 2D ones).

use super::page::{page_text_to_screen, LABEL_MM};
use super::styles::KeySample;
use super::{GnuplotFrame, AXES, LABELS};
use crate::drawing::Pen;
use crate::error::Result;
use crate::geom::{Point2, Transform2};
use crate::plot::gnuplot_key::{geometry, KeyAt, KeyLayout, SVG_SPACE_MM};
use crate::render::ScreenScene;
use crate::text::{Anchor, HAlign, StrokeFont, VAlign};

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
    let at = match layout.at {
        Some(KeyAt::Screen(x, y)) => Some(Point2::new(x * page.0, y * page.1)),
        _ => None,
    };
    let units = (frame.char_width, frame.char_height, frame.tic, 2.0);
    let g = geometry(layout, units, bounds, at, (chars, entries.len()));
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
        put(g.box_lines(), border);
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
