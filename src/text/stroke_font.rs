//! [`StrokeFont`]: glyph lookup, measuring and laying out a line of single-stroke text.

use super::anchor::Anchor;
use super::glyph::{Glyph, GlyphTable};
use super::jhf;
use crate::error::{Error, Result};
use crate::geom::Point2;
use std::sync::OnceLock;

/// The Roman Simplex font as shipped by Debian's `hershey-fonts-data` (see `HERSHEY-LICENSE`).
const FUTURAL: &str = include_str!("futural.jhf");

/// A single-stroke (engraving, plotter) font.
#[derive(Debug, Clone, PartialEq)]
pub struct StrokeFont {
    /// The font file's glyphs and metrics.
    table: GlyphTable,
    /// Non-ASCII glyphs composed from the ASCII ones, sorted by character.
    extra: Vec<(char, Glyph)>,
}

/// Characters drawn with another character's glyph.
const ALIASES: &[(char, char)] = &[
    ('\u{2212}', '-'), // minus sign
    ('\u{2010}', '-'), // hyphen
    ('\u{2011}', '-'), // non-breaking hyphen
    ('\u{2013}', '-'), // en dash
    ('\u{2014}', '-'), // em dash
    ('\u{00a0}', ' '), // no-break space
    ('\u{2009}', ' '), // thin space
    ('\u{202f}', ' '), // narrow no-break space
    ('\t', ' '),
    ('\u{2018}', '\''),
    ('\u{2019}', '\''),
    ('\u{2032}', '\''), // prime
    ('\u{201c}', '"'),
    ('\u{201d}', '"'),
    ('\u{2033}', '"'), // double prime
    ('\u{00b7}', '.'), // middle dot (drawn as a full stop)
    ('\u{2217}', '*'), // asterisk operator
];

impl StrokeFont {
    /// The built-in Hershey Roman Simplex font, parsed on first use.
    pub fn roman_simplex() -> &'static StrokeFont {
        static FONT: OnceLock<StrokeFont> = OnceLock::new();
        FONT.get_or_init(|| {
            // The embedded file is fixed at compile time and covered by a unit test.
            StrokeFont::from_jhf(FUTURAL, "futural.jhf", ' ')
                .expect("the embedded futural.jhf parses")
        })
    }

    /// Parses a `.jhf` font whose glyphs are consecutive characters starting at `first`
    /// (`' '` for the usual ASCII fonts). `source` names the text in errors. The cap line and
    /// baseline are taken from the ink of `H` when the font has it, else −12 and 9 (the Hershey
    /// Roman fonts' values).
    ///
    /// # Errors
    /// [`Error::Parse`] with the line of a malformed record; [`Error::Invalid`] for a font with no
    /// glyph.
    pub fn from_jhf(text: &str, source: &str, first: char) -> Result<StrokeFont> {
        let raw = jhf::parse(text, source)?;
        if raw.is_empty() {
            return Err(Error::invalid("font", format!("{source}: no glyph found")));
        }
        let glyphs = raw
            .into_iter()
            .map(|g| Glyph {
                left: f64::from(g.left),
                right: f64::from(g.right),
                strokes: g
                    .strokes
                    .into_iter()
                    .map(|s| {
                        s.into_iter()
                            .map(|(x, y)| Point2::new(f64::from(x), f64::from(y)))
                            .collect()
                    })
                    .collect(),
            })
            .collect();
        let mut table = GlyphTable {
            glyphs,
            first: first as u32,
            baseline: 9.0,
            cap_line: -12.0,
        };
        if let Some(h) = table.direct('H') {
            let ys = h.strokes.iter().flatten().map(|p| p.y);
            let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
                (lo.min(y), hi.max(y))
            });
            if lo < hi {
                table.cap_line = lo;
                table.baseline = hi;
            }
        }
        let extra = super::compose::extras(&table);
        Ok(StrokeFont { table, extra })
    }

    /// The baseline's y in font units (y down).
    pub fn baseline(&self) -> f64 {
        self.table.baseline
    }

    /// The cap line's y (top of capital letters) in font units (y down).
    pub fn cap_line(&self) -> f64 {
        self.table.cap_line
    }

    /// Cap height in font units.
    pub fn cap_height(&self) -> f64 {
        self.table.baseline - self.table.cap_line
    }

    /// Number of glyphs read from the font file.
    pub fn glyph_count(&self) -> usize {
        self.table.glyphs.len()
    }

    pub(super) fn direct(&self, c: char) -> Option<&Glyph> {
        self.table.direct(c)
    }

    /// The glyph drawn for `c`.
    ///
    /// - Characters of the font file (printable ASCII for Roman Simplex) use their own glyph.
    /// - `−` (U+2212), hyphens and en/em dashes draw as `-`; no-break and thin spaces and tab as a
    ///   space; curly single quotes and prime as `'`; curly double quotes and double prime as `"`;
    ///   `·` as `.`; `∗` as `*`.
    /// - Composed here from strokes of the font: `×`, `±`, `°`, `⌀`/`Ø`/`ø` (diameter: O with a
    ///   slash), `¿`, `¡` (the `?` and `!` turned upside down), and the Latin-1 letters with acute,
    ///   grave, circumflex, diaeresis, tilde and cedilla (`á é í ó ú ñ ü ç`… upper and lower case).
    /// - Anything else (control characters included) draws as `?`, or, for a font without `?`,
    ///   as its first glyph.
    pub fn glyph_for(&self, c: char) -> &Glyph {
        self.own_glyph(c)
            .unwrap_or_else(|| self.direct('?').unwrap_or(&self.table.glyphs[0]))
    }

    /// Whether `c` has a glyph of its own (from the file, aliased or composed) rather than the
    /// placeholder of [`StrokeFont::glyph_for`].
    pub fn has_glyph(&self, c: char) -> bool {
        self.own_glyph(c).is_some()
    }

    fn own_glyph(&self, c: char) -> Option<&Glyph> {
        let c = ALIASES
            .iter()
            .find(|(from, _)| *from == c)
            .map_or(c, |(_, to)| *to);
        if let Some(g) = self.direct(c) {
            if !c.is_control() {
                return Some(g);
            }
        }
        self.extra
            .binary_search_by(|(k, _)| k.cmp(&c))
            .ok()
            .map(|i| &self.extra[i].1)
    }

    /// Advance width of `text` drawn with cap height `height`, in the units of `height`.
    pub fn width(&self, text: &str, height: f64) -> f64 {
        let units: f64 = text.chars().map(|c| self.glyph_for(c).advance()).sum();
        units * height / self.cap_height()
    }

    /// Lays out one line of `text` as polylines: cap height `height` (output in the units of
    /// `height`, y up), the point of the line chosen by `anchor` placed at `origin`, the line
    /// turned counter-clockwise by `angle` radians about `origin`. Line breaks are not
    /// interpreted (a `'\n'` draws as the placeholder `?`). Strokes of a single point (none in
    /// Roman Simplex) come out as a zero-length segment so that a plotter still dots them.
    ///
    /// # Errors
    /// [`Error::Invalid`] when `height` is not positive and finite, or `origin` or `angle` is not
    /// finite.
    pub fn layout(
        &self,
        text: &str,
        height: f64,
        origin: Point2,
        anchor: Anchor,
        angle: f64,
    ) -> Result<Vec<Vec<Point2>>> {
        if !(height.is_finite() && height > 0.0) {
            return Err(Error::invalid(
                "text height",
                format!("{height}: expected a positive finite number"),
            ));
        }
        if !origin.is_finite() || !angle.is_finite() {
            return Err(Error::invalid(
                "text placement",
                "the origin and angle must be finite",
            ));
        }
        let scale = height / self.cap_height();
        let total: f64 = text.chars().map(|c| self.glyph_for(c).advance()).sum();
        let (fx, fy) = anchor.fractions();
        // Font units relative to the anchor point, y up.
        let shift_x = -fx * total;
        let shift_y = -fy * self.cap_height();
        let (sin, cos) = angle.sin_cos();
        let place = |x: f64, y: f64| {
            let (u, v) = ((x + shift_x) * scale, (y + shift_y) * scale);
            let p = Point2::new(origin.x + u * cos - v * sin, origin.y + u * sin + v * cos);
            // Keep `-0` out of the output (same bytes for the same picture).
            Point2::new(p.x + 0.0, p.y + 0.0)
        };
        let mut out = Vec::new();
        let mut cursor = 0.0;
        for c in text.chars() {
            let g = self.glyph_for(c);
            for stroke in &g.strokes {
                let mut line: Vec<Point2> = stroke
                    .iter()
                    .map(|p| place(cursor + p.x - g.left, self.table.baseline - p.y))
                    .collect();
                if line.len() == 1 {
                    line.push(line[0]);
                }
                out.push(line);
            }
            cursor += g.advance();
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::text::{HAlign, VAlign};
    use std::f64::consts::FRAC_PI_2;

    fn font() -> &'static StrokeFont {
        StrokeFont::roman_simplex()
    }

    fn bbox(lines: &[Vec<Point2>]) -> (Point2, Point2) {
        let mut it = lines.iter().flatten();
        let first = *it.next().unwrap();
        it.fold((first, first), |(lo, hi), p| (lo.min(*p), hi.max(*p)))
    }

    #[test]
    fn embedded_font_has_ascii_and_metrics() {
        let f = font();
        // 95 printable ASCII characters plus the file's trailing box glyph.
        assert_eq!(f.glyph_count(), 96);
        assert_eq!(
            (f.cap_line(), f.baseline(), f.cap_height()),
            (-12.0, 9.0, 21.0)
        );
        assert_eq!(f.glyph_for(' ').advance(), 16.0);
        assert!(f.glyph_for(' ').strokes.is_empty());
        assert_eq!(f.glyph_for('A').advance(), 18.0);
        assert_eq!(f.glyph_for('A').strokes.len(), 3);
        assert_eq!(f.glyph_for('~').strokes.len(), 2);
        // 'H' has three strokes: two stems and the bar.
        assert_eq!(f.glyph_for('H').strokes.len(), 3);
    }

    #[test]
    fn width_of_a_known_string() {
        // H 22 + e 18 + l 8 + l 8 + o 19 = 75 units; cap height 21 units.
        assert!((font().width("Hello", 21.0) - 75.0).abs() < 1e-12);
        assert!((font().width("Hello", 7.0) - 25.0).abs() < 1e-12);
        assert_eq!(font().width("", 5.0), 0.0);
    }

    #[test]
    fn baseline_and_cap_height_land_where_asked() {
        let lines = font()
            .layout("H", 10.0, Point2::new(5.0, 7.0), Anchor::LEFT, 0.0)
            .unwrap();
        let (lo, hi) = bbox(&lines);
        assert!((lo.y - 7.0).abs() < 1e-12, "baseline at origin: {lo}");
        assert!((hi.y - 17.0).abs() < 1e-12, "cap height 10: {hi}");
        // Left bearing of H is 4 units (K − G) = 40/21 at height 10.
        assert!((lo.x - (5.0 + 40.0 / 21.0)).abs() < 1e-12, "{lo}");
        let top = font()
            .layout(
                "H",
                10.0,
                Point2::ZERO,
                Anchor::new(HAlign::Right, VAlign::Top),
                0.0,
            )
            .unwrap();
        let (_, hi) = bbox(&top);
        assert!(hi.y.abs() < 1e-12);
        assert!(
            (hi.x + 40.0 / 21.0).abs() < 1e-12,
            "right bearing 4 units: {hi}"
        );
    }

    #[test]
    fn centred_text_is_centred_on_the_origin() {
        // H and O are symmetric about their advance centre, so the ink box is exactly centred.
        let origin = Point2::new(30.0, -4.0);
        let lines = font()
            .layout("HOH", 6.0, origin, Anchor::CENTRE, 0.0)
            .unwrap();
        let (lo, hi) = bbox(&lines);
        let centre = (lo + hi) * 0.5;
        assert!((centre - origin).length() < 1e-9, "{centre}");
        assert!((hi.y - lo.y - 6.0).abs() < 1e-9);
        let w = font().width("HOH", 6.0);
        assert!(hi.x - lo.x < w && hi.x - lo.x > 0.8 * w);
    }

    #[test]
    fn rotation_by_ninety_degrees_turns_about_the_origin() {
        let o = Point2::new(2.0, 3.0);
        let flat = font().layout("Ab1", 4.0, o, Anchor::LEFT, 0.0).unwrap();
        let up = font()
            .layout("Ab1", 4.0, o, Anchor::LEFT, FRAC_PI_2)
            .unwrap();
        assert_eq!(flat.len(), up.len());
        for (a, b) in flat.iter().flatten().zip(up.iter().flatten()) {
            let d = *a - o;
            let expect = o + Point2::new(-d.y, d.x);
            assert!((expect - *b).length() < 1e-12, "{expect} vs {b}");
        }
        // Rotated text reads upwards: its extent is vertical.
        let (lo, hi) = bbox(&up);
        assert!(hi.y - lo.y > hi.x - lo.x);
    }

    #[test]
    fn output_is_deterministic_and_finite_for_every_character() {
        let mut all: String = (' '..='~').collect();
        all.push_str("−×±°⌀Øø¿¡áéíóúñÑüÜçÇ\u{263a}\n\u{0}");
        let a = font()
            .layout(&all, 3.0, Point2::new(1.0, 1.0), Anchor::CENTRE, 0.3)
            .unwrap();
        let b = font()
            .layout(&all, 3.0, Point2::new(1.0, 1.0), Anchor::CENTRE, 0.3)
            .unwrap();
        assert_eq!(a, b);
        assert!(a.iter().flatten().all(|p| p.is_finite()));
        assert!(a.iter().all(|l| l.len() >= 2));
        assert!(a
            .iter()
            .flatten()
            .all(|p| p.x.to_bits() != (-0.0f64).to_bits()));
    }

    #[test]
    fn non_ascii_mapping() {
        let f = font();
        assert_eq!(f.glyph_for('−'), f.glyph_for('-'));
        assert_eq!(f.glyph_for('\u{00a0}'), f.glyph_for(' '));
        // Unknown characters and control characters draw the placeholder '?'.
        assert_eq!(f.glyph_for('\u{263a}'), f.glyph_for('?'));
        assert_eq!(f.glyph_for('\n'), f.glyph_for('?'));
        // Accented letters: the base letter plus one mark above it.
        let e = f.glyph_for('e');
        let e_acute = f.glyph_for('é');
        assert_eq!(e_acute.strokes.len(), e.strokes.len() + 1);
        assert_eq!(e_acute.advance(), e.advance());
        let mark = e_acute.strokes.last().unwrap();
        assert!(
            mark.iter().all(|p| p.y < -5.0),
            "above the x-height (y down)"
        );
        // í is dotless: the stem and the accent only.
        assert_eq!(f.glyph_for('í').strokes.len(), 2);
        assert_eq!(
            f.glyph_for('ñ').strokes.len(),
            f.glyph_for('n').strokes.len() + 1
        );
        assert_eq!(f.glyph_for('×').strokes.len(), 2);
        assert_eq!(f.glyph_for('°').strokes.len(), 1);
        // ¿ is ? turned over: same strokes, mirrored about the middle of the cap band.
        let q = f.glyph_for('?');
        let inv = f.glyph_for('¿');
        assert_eq!(q.strokes.len(), inv.strokes.len());
        assert_eq!(
            inv.strokes[0][0],
            Point2::new(-q.strokes[0][0].x, -3.0 - q.strokes[0][0].y)
        );
    }

    #[test]
    fn rejects_bad_numbers() {
        let f = font();
        assert!(f.layout("a", 0.0, Point2::ZERO, Anchor::LEFT, 0.0).is_err());
        assert!(f
            .layout("a", f64::NAN, Point2::ZERO, Anchor::LEFT, 0.0)
            .is_err());
        assert!(f
            .layout("a", 1.0, Point2::new(f64::INFINITY, 0.0), Anchor::LEFT, 0.0)
            .is_err());
        assert!(f
            .layout("a", 1.0, Point2::ZERO, Anchor::LEFT, f64::NAN)
            .is_err());
        assert!(StrokeFont::from_jhf("", "empty", ' ').is_err());
    }
}
