//! The title block after ISO 7200: 180 mm wide in the bottom-right corner of the frame, with
//! the title, drawing number, scale, projection-method symbol, sheet size, date, author, units and
//! sheet number, every word in the Hershey stroke font at ISO 3098 heights.
//!
//! ```text
//! ┌──────────────┬──────────┬───────┬───────┬───────┐  10 mm  labels 1.8 mm, values 3.5 mm
//! │ Drawn by     │ Date     │ Scale │ Units │ Size  │
//! ├──────────────┴──────────┴───────┴───┬───┴───────┤
//! │ Title                               │ (symbol)  │  14 mm  title 7 mm
//! ├─────────────────────────────────────┼───────────┤
//! │ Drawing number                      │ Sheet     │  12 mm  number 5 mm
//! └─────────────────────────────────────┴───────────┘
//! ```
//!
//! A value too long for its field is drawn at the next smaller ISO 3098 height (7, 5, 3.5,
//! 2.5 mm) with a note; one that does not fit even at 2.5 mm is an error. Characters the font
//! lacks are drawn as its placeholder `?`, with a note naming them.

use super::views::Method;
use crate::drawing::Polyline;
use crate::error::{Error, Result};
use crate::geom::Point2;
use crate::text::{Anchor, StrokeFont};
use serde::Deserialize;
use std::path::Path;

/// Width of the block, mm.
pub const WIDTH: f64 = 180.0;
/// Height of the block, mm.
pub const HEIGHT: f64 = 36.0;
/// The ISO 3098 lettering heights, mm, largest first.
pub const HEIGHTS: [f64; 4] = [7.0, 5.0, 3.5, 2.5];
/// Height of the field labels, mm (ISO 3098's smallest, 1.8 mm).
const LABEL: f64 = 1.8;
/// Padding of text inside a field, mm.
const PAD: f64 = 1.5;
/// Distance of a label's cap line below its field's top, mm.
const LABEL_TOP: f64 = 1.2;

/// The fields a user fills in (`--title` … or a JSON file with these keys).
#[derive(Debug, Clone, PartialEq, Eq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TitleFields {
    /// The drawing's title.
    #[serde(default)]
    pub title: String,
    /// The drawing (identification) number.
    #[serde(default)]
    pub number: String,
    /// Who drew it.
    #[serde(default)]
    pub author: String,
    /// Date of issue.
    #[serde(default)]
    pub date: String,
    /// Sheet `n/m`.
    #[serde(default)]
    pub sheet: String,
}

impl TitleFields {
    /// Reads the fields from a JSON object (`{"title": …, "number": …, "author": …, "date": …,
    /// "sheet": …}`).
    ///
    /// # Errors
    /// [`Error::Io`] when the file cannot be read, [`Error::Parse`] naming the file and line for
    /// bad JSON or an unknown key.
    pub fn read(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        serde_json::from_str(&text).map_err(|e| {
            Error::parse(
                crate::error::Location::new(path, e.line()),
                format!("{e}; expected an object with title, number, author, date and sheet"),
            )
        })
    }

    /// `other`'s non-empty fields over these.
    #[must_use]
    pub fn overridden_by(mut self, other: &TitleFields) -> Self {
        let pick = |mine: &mut String, theirs: &String| {
            if !theirs.is_empty() {
                mine.clone_from(theirs);
            }
        };
        pick(&mut self.title, &other.title);
        pick(&mut self.number, &other.number);
        pick(&mut self.author, &other.author);
        pick(&mut self.date, &other.date);
        pick(&mut self.sheet, &other.sheet);
        self
    }
}

/// Everything the block shows.
#[derive(Debug, Clone, PartialEq)]
pub struct TitleBlock {
    /// The user's fields.
    pub fields: TitleFields,
    /// The scale, e.g. `1:2`.
    pub scale: String,
    /// The sheet size, e.g. `A3`.
    pub size: String,
    /// The model units, e.g. `mm`.
    pub units: String,
    /// The projection method (its symbol).
    pub method: Method,
}

/// A field: its label, value, rectangle and preferred value height.
struct Field<'a> {
    label: &'static str,
    value: &'a str,
    lo: Point2,
    hi: Point2,
    height: f64,
}

/// The drawn block.
#[derive(Debug, Clone, PartialEq)]
pub struct DrawnBlock {
    /// The outline (a wide line, drawn with the frame).
    pub outline: Polyline,
    /// Field dividers, text strokes and the projection symbol (narrow lines).
    pub lines: Vec<Polyline>,
    /// Notes on shrunk values and missing characters.
    pub notes: Vec<String>,
    /// For each field label, the bounding box of its value's strokes (for tests and checks).
    pub value_boxes: Vec<(&'static str, (Point2, Point2))>,
    /// For each field, the bounding box of its label's strokes.
    pub label_boxes: Vec<(&'static str, (Point2, Point2))>,
}

impl TitleBlock {
    /// The block with its lower-right corner at `corner` (the frame's).
    ///
    /// # Errors
    /// [`Error::Invalid`] for a value that does not fit its field even at 2.5 mm.
    pub fn draw(&self, corner: Point2) -> Result<DrawnBlock> {
        let x0 = corner.x - WIDTH;
        let y0 = corner.y;
        let p = |x: f64, y: f64| Point2::new(x0 + x, y0 + y);
        let mut out = DrawnBlock {
            outline: Polyline::closed(vec![
                p(0.0, 0.0),
                p(WIDTH, 0.0),
                p(WIDTH, HEIGHT),
                p(0.0, HEIGHT),
            ]),
            lines: Vec::new(),
            notes: Vec::new(),
            value_boxes: Vec::new(),
            label_boxes: Vec::new(),
        };
        let seg = |a: Point2, b: Point2| Polyline::open(vec![a, b]);
        out.lines.push(seg(p(0.0, 12.0), p(WIDTH, 12.0)));
        out.lines.push(seg(p(0.0, 26.0), p(WIDTH, 26.0)));
        out.lines.push(seg(p(140.0, 0.0), p(140.0, 26.0)));
        for x in [55.0, 95.0, 125.0, 150.0] {
            out.lines.push(seg(p(x, 26.0), p(x, HEIGHT)));
        }
        let fields = self.placed_fields(p);
        let font = StrokeFont::roman_simplex();
        let mut missing: Vec<char> = Vec::new();
        for f in &fields {
            letter_field(font, f, &mut out)?;
            for c in f.value.chars().filter(|c| !font.has_glyph(*c)) {
                if !missing.contains(&c) {
                    missing.push(c);
                }
            }
        }
        if !missing.is_empty() {
            let list: Vec<String> = missing
                .iter()
                .map(|c| format!("'{c}' (U+{:04X})", *c as u32))
                .collect();
            out.notes.push(format!(
                "the stroke font has no glyph for {}: drawn as '?'",
                list.join(", ")
            ));
        }
        out.lines
            .extend(projection_symbol(self.method, p(160.0, 19.0)));
        Ok(out)
    }

    /// The eight fields, placed by `p` (block coordinates to page ones): the top row of
    /// small fields, then title, drawing number and sheet.
    fn placed_fields(&self, p: impl Fn(f64, f64) -> Point2) -> [Field<'_>; 8] {
        [
            Field {
                label: "Drawn by",
                value: &self.fields.author,
                lo: p(0.0, 26.0),
                hi: p(55.0, HEIGHT),
                height: 3.5,
            },
            Field {
                label: "Date",
                value: &self.fields.date,
                lo: p(55.0, 26.0),
                hi: p(95.0, HEIGHT),
                height: 3.5,
            },
            Field {
                label: "Scale",
                value: &self.scale,
                lo: p(95.0, 26.0),
                hi: p(125.0, HEIGHT),
                height: 3.5,
            },
            Field {
                label: "Units",
                value: &self.units,
                lo: p(125.0, 26.0),
                hi: p(150.0, HEIGHT),
                height: 3.5,
            },
            Field {
                label: "Size",
                value: &self.size,
                lo: p(150.0, 26.0),
                hi: p(WIDTH, HEIGHT),
                height: 3.5,
            },
            Field {
                label: "Title",
                value: &self.fields.title,
                lo: p(0.0, 12.0),
                hi: p(140.0, 26.0),
                height: 7.0,
            },
            Field {
                label: "Drawing number",
                value: &self.fields.number,
                lo: p(0.0, 0.0),
                hi: p(140.0, 12.0),
                height: 5.0,
            },
            Field {
                label: "Sheet",
                value: &self.fields.sheet,
                lo: p(140.0, 0.0),
                hi: p(WIDTH, 12.0),
                height: 3.5,
            },
        ]
    }
}

/// Letters one field into `out`: its label at the top left, then (when set) its value at the
/// largest of [`HEIGHTS`] up to the field's height that fits, with a note when it had to
/// shrink. Errors when the value does not fit even at 2.5 mm.
fn letter_field(font: &StrokeFont, f: &Field, out: &mut DrawnBlock) -> Result<()> {
    let label = font.layout(
        f.label,
        LABEL,
        Point2::new(f.lo.x + PAD, f.hi.y - LABEL_TOP),
        Anchor::new(crate::text::HAlign::Left, crate::text::VAlign::Top),
        0.0,
    )?;
    if let Some(b) = bounds(&label) {
        out.label_boxes.push((f.label, b));
    }
    out.lines.extend(label.into_iter().map(Polyline::open));
    if f.value.is_empty() {
        return Ok(());
    }
    let room = f.hi.x - f.lo.x - 2.0 * PAD;
    let height = HEIGHTS
        .iter()
        .copied()
        .filter(|h| *h <= f.height)
        .find(|h| font.width(f.value, *h) <= room)
        .ok_or_else(|| {
            Error::invalid(
                "title block",
                format!(
                    "the {} '{}' is {:.1} mm long at 2.5 mm, longer than its {:.1} mm field",
                    f.label.to_lowercase(),
                    f.value,
                    font.width(f.value, 2.5),
                    room
                ),
            )
        })?;
    if height < f.height {
        out.notes.push(format!(
            "the {} is lettered {height} mm high instead of {} mm to fit its field",
            f.label.to_lowercase(),
            f.height
        ));
    }
    let strokes = font.layout(
        f.value,
        height,
        Point2::new(f.lo.x + PAD, f.lo.y + PAD),
        Anchor::LEFT,
        0.0,
    )?;
    if let Some(b) = bounds(&strokes) {
        out.value_boxes.push((f.label, b));
    }
    out.lines.extend(strokes.into_iter().map(Polyline::open));
    Ok(())
}

/// The bounding box of a field's strokes, if it has any.
fn bounds(strokes: &[Vec<Point2>]) -> Option<(Point2, Point2)> {
    let mut it = strokes.iter().flatten();
    let first = *it.next()?;
    Some(it.fold((first, first), |(lo, hi), p| (lo.min(*p), hi.max(*p))))
}

/// The ISO 5456-2 projection-method symbol centred on `centre`: a truncated cone (axis
/// horizontal, small end on the left) as a trapezoid, and its view from the small end as two
/// circles — right of the trapezoid in first angle, left of it in third angle.
pub fn projection_symbol(method: Method, centre: Point2) -> Vec<Polyline> {
    const LARGE: f64 = 8.0;
    const SMALL: f64 = 4.0;
    const LENGTH: f64 = 8.0;
    const GAP: f64 = 4.0;
    let total = LENGTH + GAP + LARGE;
    let left = centre.x - total / 2.0;
    let (cone_x, circles_x) = match method {
        Method::First => (left, left + LENGTH + GAP + LARGE / 2.0),
        Method::Third => (left + LARGE + GAP, left + LARGE / 2.0),
    };
    let y = centre.y;
    let p = Point2::new;
    let trapezoid = Polyline::closed(vec![
        p(cone_x, y - SMALL / 2.0),
        p(cone_x + LENGTH, y - LARGE / 2.0),
        p(cone_x + LENGTH, y + LARGE / 2.0),
        p(cone_x, y + SMALL / 2.0),
    ]);
    let circle = |r: f64| {
        Polyline::closed(
            (0..48)
                .map(|k| {
                    let a = k as f64 * std::f64::consts::TAU / 48.0;
                    p(circles_x + r * a.cos() + 0.0, y + r * a.sin() + 0.0)
                })
                .collect(),
        )
    };
    vec![trapezoid, circle(LARGE / 2.0), circle(SMALL / 2.0)]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn block(title: &str) -> TitleBlock {
        TitleBlock {
            fields: TitleFields {
                title: title.into(),
                number: "TRZ-0001".into(),
                author: "Á. Pérez".into(),
                date: "2026-12-16".into(),
                sheet: "1/1".into(),
            },
            scale: "1:2".into(),
            size: "A3".into(),
            units: "mm".into(),
            method: Method::First,
        }
    }

    #[test]
    fn fields_are_lettered_inside_their_cells() {
        let drawn = block("Dibujo en Ingeniería")
            .draw(Point2::new(410.0, 10.0))
            .unwrap();
        assert!(drawn.notes.is_empty(), "{:?}", drawn.notes);
        let title = drawn
            .value_boxes
            .iter()
            .find(|(l, _)| *l == "Title")
            .unwrap()
            .1;
        // 7 mm capitals on a baseline 1.5 mm above the row's foot (y = 10 + 12); the accent of
        // í rises above the cap line but stays inside the 14 mm row.
        assert!(title.1.y >= 10.0 + 12.0 + PAD + 7.0 - 1e-9 && title.1.y < 10.0 + 26.0);
        assert!(title.0.x >= 230.0 + PAD - 0.5 && title.1.x <= 230.0 + 140.0);
        for (label, (lo, hi)) in &drawn.value_boxes {
            assert!(
                lo.x >= 230.0 && hi.x <= 410.0 && lo.y >= 10.0 && hi.y <= 10.0 + HEIGHT,
                "{label}"
            );
        }
        assert_eq!(drawn.value_boxes.len(), 8);
        for (label, value) in drawn.label_boxes.iter().zip(&drawn.value_boxes) {
            assert_eq!(label.0, value.0);
            assert!(
                label.1 .0.y > value.1 .1.y + 0.2,
                "{}: the label's strokes clear the value's (accents included)",
                label.0
            );
        }
    }

    #[test]
    fn long_titles_shrink_then_fail_and_missing_glyphs_are_named() {
        let long = "A rather long title for a bracket drawing";
        let drawn = block(long).draw(Point2::new(410.0, 10.0)).unwrap();
        assert!(
            drawn
                .notes
                .iter()
                .any(|n| n.contains("the title is lettered")),
            "{:?}",
            drawn.notes
        );
        let err = block(&long.repeat(3))
            .draw(Point2::new(410.0, 10.0))
            .unwrap_err()
            .to_string();
        assert!(err.contains("longer than its 137.0 mm field"), "{err}");
        let drawn = block("Maß €").draw(Point2::new(410.0, 10.0)).unwrap();
        assert!(
            drawn
                .notes
                .iter()
                .any(|n| n.contains("'ß' (U+00DF), '€' (U+20AC)")),
            "{:?}",
            drawn.notes
        );
    }

    #[test]
    fn the_symbol_puts_the_circles_by_the_method() {
        let c = Point2::new(100.0, 50.0);
        let first = projection_symbol(Method::First, c);
        let third = projection_symbol(Method::Third, c);
        let cx = |lines: &[Polyline]| lines[1].points.iter().map(|p| p.x).sum::<f64>() / 48.0;
        assert!(cx(&first) > 100.0 && cx(&third) < 100.0);
        assert_eq!(first.len(), 3);
    }
}
