//! `set label` and `set arrow` on 2D plots: text and arrows at positions in data (`first`),
//! frame (`graph`) or page (`screen`) coordinates, drawn in stroke text and strokes.

use super::session::Session;
use super::words::Cursor;
use crate::drawing::{Color, Drawing, Pen, Polyline};
use crate::error::Result;
use crate::geom::Point2;
use crate::plot::Frame;
use crate::text::{Anchor, HAlign, StrokeFont, VAlign};

/// A coordinate system of a position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Coords {
    /// Data coordinates (gnuplot's default, `first`).
    #[default]
    First,
    /// 0..1 across the frame.
    Graph,
    /// 0..1 across the page.
    Screen,
}

/// A position `[first|graph|screen] x, y[, z]` (z is ignored on 2D plots).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Position {
    /// The system.
    pub coords: Coords,
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z (3D pages only; 0 when not given).
    pub z: f64,
}

impl Position {
    fn to_page(self, frame: &Frame, page: (f64, f64)) -> Point2 {
        match self.coords {
            Coords::First => frame.to_page(Point2::new(self.x, self.y)),
            Coords::Graph => {
                let (lo, hi) = (frame.rect.min, frame.rect.max);
                Point2::new(lo.x + self.x * (hi.x - lo.x), lo.y + self.y * (hi.y - lo.y))
            }
            Coords::Screen => Point2::new(self.x * page.0, self.y * page.1),
        }
    }
}

/// `set label N "text" at POS left|center|right`.
#[derive(Debug, Clone, PartialEq)]
pub struct Label {
    /// The text (`\n` breaks lines).
    pub text: String,
    /// Where.
    pub at: Position,
    /// Which end of the text is at the position.
    pub align: HAlign,
}

/// `set arrow N from POS to POS [nohead]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arrow {
    /// Tail.
    pub from: Position,
    /// Tip.
    pub to: Position,
    /// With an arrow head at the tip.
    pub head: bool,
}

impl Session {
    /// A position, its system word first when given.
    fn position(&mut self, c: &mut Cursor<'_>) -> Result<Position> {
        let mut p = Position::default();
        let system = |c: &mut Cursor<'_>| {
            if c.eat("fir$st") {
                Some(Coords::First)
            } else if c.eat("gr$aph") {
                Some(Coords::Graph)
            } else if c.eat("sc$reen") {
                Some(Coords::Screen)
            } else if c.eat("char$acter") || c.eat("sec$ond") {
                None
            } else {
                Some(Coords::First)
            }
        };
        let Some(cx) = system(c) else {
            return Err(c
                .error_at(
                    c.words[c.pos - 1].start,
                    "character and second coordinates are not supported",
                )
                .into());
        };
        p.coords = cx;
        p.x = self.number(c, false)?;
        c.expect_op(",")?;
        system(c);
        p.y = self.number(c, false)?;
        if c.eat_op(",") {
            system(c);
            p.z = self.number(c, false)?;
        }
        Ok(p)
    }

    /// An optional tag number.
    fn tag(&mut self, c: &mut Cursor<'_>) -> Result<Option<usize>> {
        if matches!(c.peek().map(|w| &w.kind), Some(super::words::Kind::Number)) {
            let v = self.number(c, false)?;
            if !((1.0..=1e6).contains(&v) && v.fract() == 0.0) {
                return Err(c.error("a tag is a whole number from 1").into());
            }
            return Ok(Some(v as usize));
        }
        Ok(None)
    }

    /// `set label …` (the word `label` taken).
    pub(super) fn set_label(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let tag = self.tag(c)?;
        let mut label = Label {
            text: String::new(),
            at: Position::default(),
            align: HAlign::Left,
        };
        if let Some(t) = self.string_value(c) {
            label.text = t;
        }
        while !c.at_end() {
            if c.eat("at") {
                label.at = self.position(c)?;
            } else if c.eat("left") {
                label.align = HAlign::Left;
            } else if c.eat("cent$er") || c.eat("centre") {
                label.align = HAlign::Centre;
            } else if c.eat("right") {
                label.align = HAlign::Right;
            } else {
                // Fonts, colours, offsets, point marks, layers: one face, one pen here.
                c.pos += 1;
            }
        }
        let tag = tag.unwrap_or_else(|| self.labels.keys().max().map_or(1, |k| k + 1));
        self.labels.insert(tag, label);
        Ok(())
    }

    /// `set arrow …` (the word `arrow` taken).
    pub(super) fn set_arrow(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let tag = self.tag(c)?;
        let mut arrow = Arrow {
            from: Position::default(),
            to: Position::default(),
            head: true,
        };
        let mut relative = false;
        while !c.at_end() {
            if c.eat("from") {
                arrow.from = self.position(c)?;
            } else if c.eat("to") {
                arrow.to = self.position(c)?;
            } else if c.eat("rto") {
                arrow.to = self.position(c)?;
                relative = true;
            } else if c.eat("noh$ead") {
                arrow.head = false;
            } else if c.eat("h$ead") || c.eat("heads") || c.eat("backh$ead") {
                arrow.head = true;
            } else {
                c.pos += 1;
            }
        }
        if relative {
            arrow.to.x += arrow.from.x;
            arrow.to.z += arrow.from.z;
            arrow.to.y += arrow.from.y;
            arrow.to.coords = arrow.from.coords;
        }
        let tag = tag.unwrap_or_else(|| self.arrows.keys().max().map_or(1, |k| k + 1));
        self.arrows.insert(tag, arrow);
        Ok(())
    }

    /// `unset label [N]` / `unset arrow [N]`.
    pub(super) fn unset_annotation(&mut self, c: &mut Cursor<'_>, arrows: bool) -> Result<()> {
        match self.tag(c)? {
            Some(t) if arrows => {
                self.arrows.remove(&t);
            }
            Some(t) => {
                self.labels.remove(&t);
            }
            None if arrows => self.arrows.clear(),
            None => self.labels.clear(),
        }
        Ok(())
    }

    /// Draws the labels and arrows on a built 2D plot.
    pub(super) fn annotate(&self, drawing: &mut Drawing, frame: &Frame) -> Result<()> {
        let page = (drawing.page.width, drawing.page.height);
        self.annotate_with(drawing, &|p: Position| Some(p.to_page(frame, page)), 3.0)
    }

    /// The labels and arrows on a 3D page: `first` positions are data points (x, y, z),
    /// `graph` ones fractions of the box's x, y and z ranges, `screen` ones of the page; text
    /// the size of gnuplot's 12 pt svg font.
    pub(super) fn annotate_3d(
        &self,
        drawing: &mut Drawing,
        plot: &crate::surface::Splotted,
    ) -> Result<()> {
        let page = (drawing.page.width, drawing.page.height);
        let (lo, hi) = (plot.map.lo, plot.map.hi);
        self.annotate_with(
            drawing,
            &|p: Position| match p.coords {
                Coords::First => plot.to_page(crate::geom::Point3::new(p.x, p.y, p.z)),
                Coords::Graph => plot.to_page(crate::geom::Point3::new(
                    lo.x + p.x * (hi.x - lo.x),
                    lo.y + p.y * (hi.y - lo.y),
                    lo.z + p.z * (hi.z - lo.z),
                )),
                Coords::Screen => Some(Point2::new(p.x * page.0, p.y * page.1)),
            },
            2.3,
        )
    }

    /// The labels (cap height `size`, mm) and arrows, each position placed on the page by
    /// `to_page` (`None`: left out).
    fn annotate_with(
        &self,
        drawing: &mut Drawing,
        to_page: &dyn Fn(Position) -> Option<Point2>,
        size: f64,
    ) -> Result<()> {
        if self.labels.is_empty() && self.arrows.is_empty() {
            return Ok(());
        }
        let font = StrokeFont::roman_simplex();
        let pen = Pen {
            number: 1,
            color: Color::BLACK,
            width: 0.25,
        };
        let mut strokes: Vec<Vec<Point2>> = Vec::new();
        for label in self.labels.values() {
            let Some(at) = to_page(label.at) else {
                continue;
            };
            for (k, line) in label.text.split('\n').enumerate() {
                let p = Point2::new(at.x, at.y - 1.6 * size * k as f64);
                let anchor = Anchor::new(label.align, VAlign::Middle);
                strokes.extend(font.layout(line, size, p, anchor, 0.0)?);
            }
        }
        for arrow in self.arrows.values() {
            let (Some(a), Some(b)) = (to_page(arrow.from), to_page(arrow.to)) else {
                continue;
            };
            strokes.push(vec![a, b]);
            let d = b - a;
            let len = d.length();
            if arrow.head && len > 1e-9 {
                let u = d / len;
                let n = Point2::new(-u.y, u.x);
                let back = b - u * 2.5;
                strokes.push(vec![back + n * 0.9, b, back - n * 0.9]);
            }
        }
        drawing.layer_mut("annotations", pen).polylines.extend(
            strokes
                .into_iter()
                .filter(|s| s.len() >= 2)
                .map(Polyline::open),
        );
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gnuplot::SessionOptions;

    #[test]
    fn labels_and_arrows_are_kept_by_tag() {
        let mut s = Session::new(SessionOptions::default().with_capture(true));
        s.run_text(
            "t",
            "set label 2 'b' at graph 0.5, 1 right\nset label 'c' at 1,2,3\n\
             set arrow from 1,1 to screen 0.5,0.5 nohead\nset arrow 5 from 0,0 rto 1,2",
        )
        .unwrap();
        assert_eq!(s.labels.len(), 2);
        assert_eq!(s.labels[&2].align, HAlign::Right);
        assert_eq!(
            s.labels[&2].at,
            Position {
                coords: Coords::Graph,
                x: 0.5,
                y: 1.0,
                z: 0.0
            }
        );
        assert_eq!(s.labels[&3].text, "c");
        assert!(!s.arrows[&1].head);
        assert_eq!(s.arrows[&1].to.coords, Coords::Screen);
        assert_eq!((s.arrows[&5].to.x, s.arrows[&5].to.y), (1.0, 2.0));
        s.run_text("t", "unset label 2; unset arrow").unwrap();
        assert_eq!(s.labels.len(), 1);
        assert!(s.arrows.is_empty());
        assert!(s.run_text("t", "set label 'x' at character 1,1").is_err());
    }
}
