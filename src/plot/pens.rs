//! gnuplot 5's default linetype colours and the pens they are drawn with: one pen number a
//! colour on a page, so that a plotter changes pens exactly when the colour changes.

use crate::drawing::{Color, Drawing, Pen};

/// gnuplot 5's default linetypes 1 to 8 (`show linetype`): purple, green, light blue,
/// orange, yellow, dark blue, red, black; linetype 9 is 1 again.
pub const LINETYPE_COLORS: [Color; 8] = [
    Color::rgb(148, 0, 211),
    Color::rgb(0, 158, 115),
    Color::rgb(86, 180, 233),
    Color::rgb(230, 159, 0),
    Color::rgb(240, 228, 66),
    Color::rgb(0, 114, 178),
    Color::rgb(229, 30, 16),
    Color::rgb(0, 0, 0),
];

/// The colour of gnuplot's linetype `lt` (from 1; cycling after 8; 0 and below as 1).
pub fn linetype_color(lt: usize) -> Color {
    LINETYPE_COLORS[(lt.max(1) - 1) % LINETYPE_COLORS.len()]
}

/// Pen numbers by colour: black is pen 1 (the frame's), the other linetype colours pens 2–8
/// in linetype order, and any other colour (`lc rgb "…"`) the next number from 9 in order of
/// first use.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PenBook {
    custom: Vec<Color>,
}

impl PenBook {
    /// The pen number of `color`.
    pub fn number(&mut self, color: Color) -> u32 {
        if color == Color::BLACK {
            return 1;
        }
        if let Some(k) = LINETYPE_COLORS.iter().position(|c| *c == color) {
            return k as u32 + 2;
        }
        let k = match self.custom.iter().position(|c| *c == color) {
            Some(k) => k,
            None => {
                self.custom.push(color);
                self.custom.len() - 1
            }
        };
        k as u32 + 9
    }

    /// A pen of `color` and `width` with its number.
    pub fn pen(&mut self, color: Color, width: f64) -> Pen {
        Pen {
            number: self.number(color),
            color,
            width,
        }
    }
}

/// Renumbers the pens of a finished page so that its pens take the numbers 1, 2, 3, … in
/// order of first use (black first), one number for each colour, width and dash pattern: a
/// plotter with few pens then holds every pen of the page before numbers fold onto each
/// other, and a line drawn wider (`lw`) or dashed (`dt`) keeps a pen of its own.
pub fn compact_pens(drawing: &mut Drawing) {
    let key = |l: &crate::drawing::Layer| (l.pen.color, l.pen.width, l.dash.clone());
    let mut pens = Vec::new();
    let blacks = drawing
        .layers
        .iter()
        .filter(|l| l.pen.color == Color::BLACK);
    let others = drawing
        .layers
        .iter()
        .filter(|l| l.pen.color != Color::BLACK);
    for layer in blacks.chain(others) {
        if !pens.contains(&key(layer)) {
            pens.push(key(layer));
        }
    }
    for layer in &mut drawing.layers {
        let k = pens.iter().position(|p| *p == key(layer)).unwrap_or(0);
        layer.pen.number = k as u32 + 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pages_use_the_lowest_pen_numbers() {
        let mut d = Drawing::new(100.0, 100.0);
        let mut book = PenBook::default();
        let red = Color::rgb(255, 0, 0);
        d.layer_mut("a", book.pen(red, 0.3));
        d.layer_mut("b", book.pen(linetype_color(7), 0.3));
        d.layer_mut("frame", book.pen(Color::BLACK, 0.25));
        d.layer_mut("c", book.pen(red, 0.3));
        compact_pens(&mut d);
        let numbers: Vec<u32> = d.layers.iter().map(|l| l.pen.number).collect();
        assert_eq!(numbers, vec![2, 3, 1, 2]);
    }

    /// A wider or a dashed line of a colour already on the page keeps a pen of its own.
    #[test]
    fn widths_and_dashes_keep_their_own_pens() {
        let mut d = Drawing::new(100.0, 100.0);
        let mut book = PenBook::default();
        let red = Color::rgb(255, 0, 0);
        d.layer_mut("a", book.pen(red, 0.35));
        d.layer_mut("wide", book.pen(red, 0.7));
        d.layer_mut("dashed", book.pen(red, 0.35)).dash = vec![1.0, 2.0];
        d.layer_mut("again", book.pen(red, 0.35));
        d.layer_mut("frame", book.pen(Color::BLACK, 0.25));
        compact_pens(&mut d);
        let numbers: Vec<u32> = d.layers.iter().map(|l| l.pen.number).collect();
        assert_eq!(numbers, vec![2, 3, 4, 2, 1]);
        assert_eq!(d.layers[1].pen.width, 0.7);
    }

    #[test]
    fn one_pen_number_a_colour() {
        let mut book = PenBook::default();
        assert_eq!(linetype_color(1), Color::rgb(148, 0, 211));
        assert_eq!(linetype_color(9), linetype_color(1));
        assert_eq!(book.number(linetype_color(1)), 2);
        assert_eq!(book.number(linetype_color(7)), 8);
        assert_eq!(book.number(linetype_color(8)), 1);
        let red = Color::rgb(255, 0, 0);
        let blue = Color::rgb(0, 0, 255);
        assert_eq!(book.number(red), 9);
        assert_eq!(book.number(blue), 10);
        assert_eq!(book.number(red), 9);
        assert_eq!(book.pen(blue, 0.3).number, 10);
    }
}
