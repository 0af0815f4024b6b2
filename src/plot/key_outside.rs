//! gnuplot's key outside the frame (`set key below|bmargin|under`, `set key outside|rmargin`):
//! the room it takes from the plot area, so that the frame shrinks as gnuplot's does, and its
//! entries laid out there — in columns across the page below the plot (filled down each column,
//! or along each row with `horizontal`), or in one column right of it.

use super::frame::{key_box, FrameStyle, KeyEntry};
use crate::error::Result;
use crate::geom::Point2;
use crate::text::{Anchor, StrokeFont};

/// Where a key outside the frame goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KeyOutside {
    /// Below the plot, centred, entries in columns (`below`, `bmargin`, `under`).
    Below {
        /// Fill each row before the next (`horizontal`) instead of each column.
        horizontal: bool,
    },
    /// Right of the plot, at the top, one column (`outside`, `rmargin`).
    Right,
}

/// The sizes of a key's entries, mm.
struct Metrics {
    /// One entry: title, gap, sample, and the space before the next column.
    column: f64,
    /// One line.
    line: f64,
    sample: f64,
    pad: f64,
}

fn metrics(style: &FrameStyle, titles: &[&str]) -> Metrics {
    let font = StrokeFont::roman_simplex();
    let size = style.font_size;
    let widest = titles
        .iter()
        .map(|t| font.width(t, size))
        .fold(0.0, f64::max);
    let sample = 4.0 * size;
    Metrics {
        column: widest + style.gap() + sample + 2.0 * style.gap(),
        line: 1.6 * size,
        sample,
        pad: style.gap(),
    }
}

/// Columns and rows of a key below a plot `width` mm wide: as many columns as fit (at least
/// one), then as few as the rows need.
fn grid(n: usize, column: f64, width: f64) -> (usize, usize) {
    let fit = ((width / column).floor() as usize).clamp(1, n.max(1));
    let rows = n.div_ceil(fit).max(1);
    (n.div_ceil(rows).max(1), rows)
}

/// The room the key takes: `(bottom, right)` mm off a plot area `width` mm wide.
pub(crate) fn room(
    place: KeyOutside,
    style: &FrameStyle,
    titles: &[&str],
    width: f64,
) -> (f64, f64) {
    if titles.is_empty() {
        return (0.0, 0.0);
    }
    let m = metrics(style, titles);
    match place {
        KeyOutside::Below { .. } => {
            let (_, rows) = grid(titles.len(), m.column, width);
            (rows as f64 * m.line + 2.0 * m.pad, 0.0)
        }
        KeyOutside::Right => (0.0, m.column + m.pad),
    }
}

/// The entries (text strokes and sample line each, in `titles` order) of a key in the room
/// [`room`] made for a plot area `area_width` wide: below, in the band from `band_bottom` up,
/// centred on the frame from `frame_left` to `frame_right`; right, from `band_left` at the
/// frame's top `frame_top`. With `boxed`, the box around them.
pub(crate) fn layout(
    place: KeyOutside,
    style: &FrameStyle,
    titles: &[&str],
    (frame_left, frame_right, frame_top, area_width): (f64, f64, f64, f64),
    (band_bottom, band_left): (f64, f64),
    boxed: bool,
) -> Result<(Vec<KeyEntry>, Option<Vec<Point2>>)> {
    if titles.is_empty() {
        return Ok((Vec::new(), None));
    }
    let m = metrics(style, titles);
    let n = titles.len();
    let (cols, rows, horizontal) = match place {
        KeyOutside::Below { horizontal } => {
            let (cols, rows) = grid(n, m.column, area_width);
            (cols, rows, horizontal)
        }
        KeyOutside::Right => (1, n, false),
    };
    let width = cols as f64 * m.column;
    let height = rows as f64 * m.line;
    let (left, top) = match place {
        KeyOutside::Below { .. } => (
            0.5 * (frame_left + frame_right) - 0.5 * width,
            band_bottom + m.pad + height,
        ),
        KeyOutside::Right => (band_left, frame_top),
    };
    let font = StrokeFont::roman_simplex();
    let size = style.font_size;
    let mut out = Vec::with_capacity(n);
    for (k, title) in titles.iter().enumerate() {
        let (col, row) = if horizontal {
            (k % cols, k / cols)
        } else {
            (k / rows, k % rows)
        };
        // Title right-aligned before its sample, as gnuplot's `Right` justification.
        let right = left + (col as f64 + 1.0) * m.column - 2.0 * style.gap();
        let y = top - (row as f64 + 0.5) * m.line;
        let at = Point2::new(right - m.sample - style.gap(), y);
        let text = font.layout(title, size, at, Anchor::RIGHT_MIDDLE, 0.0)?;
        let line = vec![Point2::new(right - m.sample, y), Point2::new(right, y)];
        out.push((text, line));
    }
    let frame = boxed.then(|| {
        let g = 0.5 * m.pad;
        let (x0, x1) = (left - g, left + width - style.gap() + g);
        let (y0, y1) = (top - height - g, top + g);
        key_box(x0, y0, x1, y1)
    });
    Ok((out, frame))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn below_fills_columns_and_right_is_one_column() {
        let style = FrameStyle::default();
        let titles = ["a", "bb", "ccc", "dddd"];
        assert_eq!(grid(4, 30.0, 70.0), (2, 2));
        assert_eq!(grid(4, 30.0, 200.0), (4, 1));
        assert_eq!(grid(5, 30.0, 70.0), (2, 3));
        assert_eq!(grid(3, 300.0, 70.0), (1, 3));
        let below = KeyOutside::Below { horizontal: false };
        let (bottom, right) = room(below, &style, &titles, 1000.0);
        assert!(bottom > 0.0 && right == 0.0);
        let (entries, frame) = layout(
            below,
            &style,
            &titles,
            (10.0, 1000.0, 200.0, 1000.0),
            (5.0, 0.0),
            true,
        )
        .unwrap();
        // One row across a wide page, inside the band, boxed.
        let ys: Vec<f64> = entries.iter().map(|e| e.1[0].y).collect();
        assert!(ys
            .iter()
            .all(|y| (y - ys[0]).abs() < 1e-9 && *y > 5.0 && *y < 5.0 + bottom));
        assert!(entries.windows(2).all(|w| w[1].1[0].x > w[0].1[1].x));
        assert_eq!(frame.unwrap().len(), 5);
        // Down the columns on a narrow one: the second entry under the first.
        let (narrow, _) = layout(
            below,
            &style,
            &titles,
            (0.0, 1.0, 0.0, 1.0),
            (0.0, 0.0),
            false,
        )
        .unwrap();
        assert!(narrow[1].1[0].y < narrow[0].1[0].y);
        let (r_bottom, r_right) = room(KeyOutside::Right, &style, &titles, 100.0);
        assert!(r_bottom == 0.0 && r_right > 0.0);
        assert!(room(below, &style, &[], 100.0) == (0.0, 0.0));
    }
}
