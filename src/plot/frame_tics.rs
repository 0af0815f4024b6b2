//! The tics of a 2D frame as gnuplot draws them: major and minor marks on the border (or on
//! the zero axis with `axis`), into the frame (`in`) or out of it (`out`), as long as `scale`
//! says, mirrored on the opposite side, and the labels (turned by `rotate`, moved by
//! `offset`); and the grid (`set grid`) at the major and minor tics.

use super::axis::Axis;
use super::frame::{Decoration, Frame, FrameStyle};
use super::grid::Grid;
use crate::error::Result;
use crate::geom::Point2;
use crate::text::{Anchor, StrokeFont};

/// Which way an axis runs on the page.
#[derive(Clone, Copy, PartialEq)]
enum Side {
    /// The x axis: marks are vertical, labels below.
    Bottom,
    /// The y axis: marks are horizontal, labels left.
    Left,
}

impl Frame {
    /// The tic marks (to `d.border`) and labels (to `d.text`) of both axes; `tic` is the full
    /// length of a major mark before its scale.
    pub(crate) fn draw_tics(
        &self,
        style: &FrameStyle,
        tic: f64,
        font: &StrokeFont,
        d: &mut Decoration,
    ) -> Result<()> {
        self.axis_tics(&self.x, Side::Bottom, style, tic, font, d)?;
        self.axis_tics(&self.y, Side::Left, style, tic, font, d)
    }

    fn axis_tics(
        &self,
        axis: &Axis,
        side: Side,
        style: &FrameStyle,
        tic: f64,
        font: &StrokeFont,
        d: &mut Decoration,
    ) -> Result<()> {
        let (lo, hi) = (self.rect.min, self.rect.max);
        let look = axis.look;
        let other = match side {
            Side::Bottom => &self.y,
            Side::Left => &self.x,
        };
        // Where the marks stand across the axis: the border, or the zero of the other axis.
        let on_axis = look.on_axis && other.strictly_contains(0.0);
        let (near, far) = match side {
            Side::Bottom => (lo.y, hi.y),
            Side::Left => (lo.x, hi.x),
        };
        let base = if on_axis {
            let zero = self.to_page(Point2::ZERO);
            match side {
                Side::Bottom => zero.y,
                Side::Left => zero.x,
            }
        } else {
            near
        };
        let inward = if look.inward { 1.0 } else { -1.0 };
        let along = |v: f64| match side {
            Side::Bottom => self.to_page(Point2::new(v, other.min)).x,
            Side::Left => self.to_page(Point2::new(other.min, v)).y,
        };
        let point = |a: f64, across: f64| match side {
            Side::Bottom => Point2::new(a, across),
            Side::Left => Point2::new(across, a),
        };
        let mut marks = |values: &[f64], length: f64| {
            for &v in values {
                let a = along(v);
                if !a.is_finite() || length == 0.0 {
                    continue;
                }
                d.border
                    .push(vec![point(a, base), point(a, base + inward * length)]);
                if axis.mirror && !on_axis {
                    d.border
                        .push(vec![point(a, far), point(a, far - inward * length)]);
                }
            }
        };
        marks(&axis.ticks, tic * look.scale.0);
        marks(&axis.minor, tic * look.scale.1);
        // Labels: out past an outward mark, moved by the offset in characters.
        let out = if look.inward {
            0.0
        } else {
            tic * look.scale.0.max(0.0)
        };
        let char_w = font.width("0", style.font_size);
        let char_h = 1.6 * style.font_size;
        let shift = Point2::new(look.offset.0 * char_w, look.offset.1 * char_h);
        let angle = look.rotate.to_radians();
        let anchor = match (side, look.rotate == 0.0) {
            (Side::Bottom, true) => Anchor::CENTRE_TOP,
            // Turned labels end at their tic, as gnuplot right-justifies them.
            _ => Anchor::RIGHT_MIDDLE,
        };
        let gap = style.gap();
        for (v, text) in axis.ticks.iter().zip(axis.labels()) {
            let a = along(*v);
            if !a.is_finite() {
                continue;
            }
            let at = point(a, base - gap - out) + shift;
            d.text
                .extend(font.layout(&text, style.font_size, at, anchor, angle)?);
        }
        Ok(())
    }

    /// The grid's lines: across the whole frame at each major (and, when asked, minor) tic of
    /// the axes the grid names.
    pub(crate) fn grid_lines(&self, grid: &Grid) -> Vec<Vec<Point2>> {
        let (lo, hi) = (self.rect.min, self.rect.max);
        let mut lines = Vec::new();
        let mut add = |values: &[f64], vertical: bool| {
            for &v in values {
                if vertical {
                    let x = self.to_page(Point2::new(v, self.y.min)).x;
                    if x.is_finite() {
                        lines.push(vec![Point2::new(x, lo.y), Point2::new(x, hi.y)]);
                    }
                } else {
                    let y = self.to_page(Point2::new(self.x.min, v)).y;
                    if y.is_finite() {
                        lines.push(vec![Point2::new(lo.x, y), Point2::new(hi.x, y)]);
                    }
                }
            }
        };
        if grid.major[0] {
            add(&self.x.ticks, true);
        }
        if grid.minor[0] {
            add(&self.x.minor, true);
        }
        if grid.major[1] {
            add(&self.y.ticks, false);
        }
        if grid.minor[1] {
            add(&self.y.minor, false);
        }
        lines
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::clip::Rect;
    use crate::plot::{AxisTics, MinorTics, TicLook};

    fn frame(log_y: bool) -> Frame {
        let mut x = Axis::new("x", Some((0.0, 10.0)), (0.0, 0.0), 3).unwrap();
        x.apply_tics(&AxisTics {
            minor: MinorTics::Intervals(2.0),
            look: TicLook {
                inward: false,
                scale: (2.0, 1.0),
                ..TicLook::default()
            },
            mirror: false,
            ..AxisTics::default()
        });
        let y = Axis::new_scaled(
            "y",
            Some((1.0, 100.0)),
            (0.0, 0.0),
            3,
            log_y.then_some(10.0),
        )
        .unwrap();
        Frame {
            rect: Rect::new(Point2::new(0.0, 0.0), Point2::new(100.0, 100.0)).unwrap(),
            x,
            y,
        }
    }

    #[test]
    fn marks_follow_the_look_and_the_log_axis() {
        let f = frame(true);
        assert_eq!(f.x.ticks, [0.0, 5.0, 10.0]);
        assert_eq!(f.x.minor, [2.5, 7.5]);
        assert_eq!(f.y.ticks, [1.0, 10.0, 100.0]);
        assert_eq!(f.y.minor.len(), 16, "2…9 in each of two decades");
        // 10 is half way up a log axis from 1 to 100.
        assert!((f.to_page(Point2::new(0.0, 10.0)).y - 50.0).abs() < 1e-9);
        assert!((f.to_data(Point2::new(0.0, 50.0)).y - 10.0).abs() < 1e-9);
        let mut d = Decoration::default();
        f.draw_tics(
            &FrameStyle::default(),
            2.0,
            StrokeFont::roman_simplex(),
            &mut d,
        )
        .unwrap();
        // x: out (down from the bottom), 4 mm majors and 2 mm minors, not mirrored.
        let x_marks: Vec<_> = d.border.iter().filter(|l| l[0].x == l[1].x).collect();
        assert_eq!(x_marks.len(), 5);
        assert!(x_marks.iter().all(|l| l[0].y == 0.0 && l[1].y < 0.0));
        assert_eq!(x_marks[0][1].y, -4.0);
        // y: in, mirrored, majors 2 mm, minors 1 mm.
        let y_marks = d.border.len() - x_marks.len();
        assert_eq!(y_marks, 2 * (3 + 16));
        let grid = Grid {
            major: [true, true, false],
            minor: [true, false, false],
            ..Grid::default()
        };
        assert_eq!(f.grid_lines(&grid).len(), 3 + 2 + 3);
    }
}
