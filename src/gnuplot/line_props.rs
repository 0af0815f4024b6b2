//! A plot item's line and point properties: `lt N`, `lc rgb "name|#rrggbb"`, `lc N`,
//! `lt rgb …`, `pt N`, `lw N`, `ps N`, `dt N|"-."|(a,b,…)|solid` and `ls N` (the line style
//! of `set style line N …`, or linetype N where there is none), each applied: an item's pen
//! colour and width, its dash pattern and its marks' type and size; `fs` and `axes` are read
//! and not applied.

use super::color_names::COLOR_NAMES;
use super::dash::DashType;
use super::session::Session;
use super::words::{abbreviates, Cursor, Kind};
use crate::drawing::Color;
use crate::error::Result;
use crate::plot::linetype_color;

/// What an item's properties say about its pen and marks (`None`: gnuplot's default, from
/// the item's number).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct LineProps {
    /// `lt N`: the colour of linetype N (and the base of hidden3d's underside colour).
    pub linetype: Option<usize>,
    /// `lc …` or `lt rgb …`: the colour.
    pub color: Option<Color>,
    /// `pt N`.
    pub point_type: Option<usize>,
    /// `lw N`: the pen's width as a multiple of the default line's (gnuplot's `lw 1`).
    pub width: Option<f64>,
    /// `dt …`.
    pub dash: Option<DashType>,
    /// `ps N`: the marks' size as a multiple of the default.
    pub point_size: Option<f64>,
}

impl LineProps {
    /// The colour of the `number`-th item (from 1).
    pub fn color_of(&self, number: usize) -> Color {
        self.color
            .unwrap_or_else(|| linetype_color(self.linetype.unwrap_or(number)))
    }

    /// The linetype of the `number`-th item.
    pub fn linetype_of(&self, number: usize) -> usize {
        self.linetype.unwrap_or(number)
    }

    /// The width as a multiple of the default line's.
    pub fn width_factor(&self) -> f64 {
        self.width.unwrap_or(1.0)
    }

    /// The dash pattern in page mm (empty: solid), scaled by the width as gnuplot's.
    pub fn dash_mm(&self) -> Vec<f64> {
        self.dash
            .map_or_else(Vec::new, |d| d.mm(self.width_factor()))
    }

    /// `other`'s properties where it has them, these elsewhere.
    fn overlaid(self, other: LineProps) -> LineProps {
        // A linetype given without a colour gives its own colour.
        let color = match other.linetype {
            Some(_) => other.color,
            None => other.color.or(self.color),
        };
        LineProps {
            linetype: other.linetype.or(self.linetype),
            color,
            point_type: other.point_type.or(self.point_type),
            width: other.width.or(self.width),
            dash: other.dash.or(self.dash),
            point_size: other.point_size.or(self.point_size),
        }
    }
}

/// gnuplot 5.4's svg terminal's own line colours (`red`, `green`, `blue`, `cyan` as SVG
/// names them, then its 9 hex colours), which a new line style takes.
const SVG_NATIVE_COLORS: [Color; 13] = [
    Color::rgb(255, 0, 0),
    Color::rgb(0, 128, 0),
    Color::rgb(0, 0, 255),
    Color::rgb(0, 255, 255),
    Color::rgb(0x15, 0x75, 0x45),
    Color::rgb(0x00, 0x00, 0x94),
    Color::rgb(0xff, 0x99, 0x00),
    Color::rgb(0x00, 0x99, 0xa1),
    Color::rgb(0xd6, 0xd6, 0x45),
    Color::rgb(0xa3, 0x91, 0xff),
    Color::rgb(0xff, 0xcc, 0x00),
    Color::rgb(0xd6, 0x00, 0x78),
    Color::rgb(0xab, 0xd6, 0x00),
];

/// The head words of `with vectors`.
const HEAD_WORDS: [&str; 11] = [
    "head", "heads", "nohead", "backhead", "filled", "empty", "nofilled", "noborder", "front",
    "back", "fixed",
];

/// Whether `word` is an option of `with vectors` (a head word, `size`, `arrowstyle`, `as`).
pub(super) fn is_vector_option(word: &str) -> bool {
    HEAD_WORDS.contains(&word) || word == "size" || word == "as" || abbreviates(word, "arrows$tyle")
}

/// Whether `word` names a line or point property.
pub(super) fn is_property(word: &str) -> bool {
    let is = |spec: &str| abbreviates(word, spec);
    ["lt", "lw", "lc", "pt", "ps", "dt", "ls", "fs", "axes", "ax"].contains(&word)
        || is("linet$ype")
        || is("linew$idth")
        || is("linec$olor")
        || is("pointt$ype")
        || is("points$ize")
        || is("dasht$ype")
        || is("lines$tyle")
        || is("fill$style")
}

/// `#rrggbb`, `#aarrggbb` (alpha ignored) or one of gnuplot's colour names.
fn parse_color(text: &str) -> Option<Color> {
    let t = text.trim();
    if let Some(hex) = t.strip_prefix('#').or_else(|| t.strip_prefix("0x")) {
        let v = u32::from_str_radix(hex, 16).ok()?;
        if hex.len() == 6 || hex.len() == 8 {
            let [_, r, g, b] = v.to_be_bytes();
            return Some(Color::rgb(r, g, b));
        }
        return None;
    }
    COLOR_NAMES
        .iter()
        .find(|(name, _)| name.eq_ignore_ascii_case(t))
        .map(|(_, [r, g, b])| Color::rgb(*r, *g, *b))
}

impl Session {
    /// `set errorbars [small|large|fullwidth|SIZE] [front|back] [line properties]` (and its
    /// old name `set bars`): the caps' length in tics (`small` 0, `large` and the default 1;
    /// `fullwidth` is noted and kept at 1; line properties are read and not applied).
    pub(super) fn set_errorbars(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let mut size = 1.0;
        while !c.at_end() {
            if c.eat("s$mall") {
                size = 0.0;
            } else if c.eat("l$arge") {
                size = 1.0;
            } else if c.eat("full$width") {
                self.note("set errorbars fullwidth: caps a tic long");
            } else if c.eat("front") || c.eat("back") {
            } else if let Some(w) = c.ident().map(str::to_string) {
                if !is_property(&w) {
                    return Err(c
                        .error(format!(
                            "unknown errorbars option `{w}` (small, large, fullwidth or a size)"
                        ))
                        .into());
                }
                c.pos += 1;
                let mut ignored = LineProps::default();
                self.line_property(c, &w, &mut ignored)?;
            } else {
                let at = c.offset();
                let v = self.number(c, false)?;
                if !(v.is_finite() && v >= 0.0) {
                    return Err(c.error_at(at, "expected a size of 0 or more").into());
                }
                size = v;
            }
        }
        self.settings.errorbar_size = size;
        Ok(())
    }

    /// `with vectors` head options (`head`, `heads`, `nohead`, `backhead`, `filled`,
    /// `empty`, `nofilled`, `noborder`, `front`, `back`, `fixed`, `size L,A[,B]`) and
    /// `arrowstyle N` / `as N`: read, noted, not applied (gnuplot's default head is drawn).
    pub(super) fn vector_options(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let mut seen = Vec::new();
        while let Some(w) = c.ident().map(str::to_string) {
            if HEAD_WORDS.contains(&w.as_str()) {
                c.pos += 1;
            } else if w == "size" {
                c.pos += 1;
                self.number(c, false)?;
                while c.eat_op(",") {
                    self.number(c, false)?;
                }
            } else if w == "as" || abbreviates(&w, "arrows$tyle") {
                c.pos += 1;
                if !c.eat("var$iable") {
                    self.number(c, false)?;
                }
            } else {
                break;
            }
            seen.push(w);
        }
        if !seen.is_empty() {
            self.note(&format!(
                "with vectors {}: not applied; gnuplot's default head is drawn",
                seen.join(" ")
            ));
        }
        Ok(())
    }

    /// The property `word` (already taken) and its value, into `props`.
    pub(super) fn line_property(
        &mut self,
        c: &mut Cursor<'_>,
        word: &str,
        props: &mut LineProps,
    ) -> Result<()> {
        let is = |spec: &str| abbreviates(word, spec);
        let at = c.offset();
        let colour_word = word == "lc" || is("linec$olor");
        let type_word = word == "lt" || is("linet$ype");
        if (colour_word || type_word)
            && (c.eat("rgb$color") || matches!(c.peek().map(|w| &w.kind), Some(Kind::Str(_))))
        {
            let Some(text) = self.string_value(c) else {
                return Err(c.error("expected a colour in quotes").into());
            };
            let color = parse_color(&text).ok_or_else(|| {
                c.error_at(
                    at,
                    format!("unknown colour `{text}` (a gnuplot colour name or \"#rrggbb\")"),
                )
            })?;
            props.color = Some(color);
            return Ok(());
        }
        if colour_word && (c.eat("palette") || c.eat("variable") || c.eat("bgnd")) {
            self.note("lc palette/variable/bgnd: the item keeps its linetype colour");
            let scaled = c.eat("z") || c.eat("cb") || c.eat("frac");
            if scaled && !c.at_end() && !c.is_op(",") && c.ident().is_none() {
                self.number(c, false)?;
            }
            return Ok(());
        }
        if word == "dt" || is("dasht$ype") {
            return self.dash_type(c, props);
        }
        if word == "ls" || is("lines$tyle") {
            let n = self.whole_number(c, 1.0, "a line style number from 1")?;
            *props = match self.settings.line_styles.get(&n) {
                Some(style) => props.overlaid(*style),
                // gnuplot: a style not set is the linetype of that number.
                None => props.overlaid(LineProps {
                    linetype: Some(n),
                    point_type: Some(n),
                    ..LineProps::default()
                }),
            };
            return Ok(());
        }
        let sized = |w: &str| ["lw", "ps"].contains(&w) || is("linew$idth") || is("points$ize");
        if sized(word) && c.eat("var$iable") {
            self.note(&format!(
                "{word} variable: not applied; the default size is drawn"
            ));
            return Ok(());
        }
        if sized(word) && c.eat("def$ault") {
            return Ok(());
        }
        if sized(word) {
            let v = self.number(c, false)?;
            if !(v.is_finite() && v >= 0.0) {
                return Err(c
                    .error_at(at, format!("{word}: expected a size of 0 or more"))
                    .into());
            }
            if word == "ps" || is("points$ize") {
                props.point_size = Some(v);
            } else {
                props.width = Some(v);
            }
            return Ok(());
        }
        if c.string().is_some() {
            return Ok(());
        }
        if c.ident().is_some() {
            // `lt black`, `dt solid`, `axes x1y2`, `fs solid`: read, not applied.
            c.pos += 1;
            return Ok(());
        }
        let v = self.number(c, false)?;
        let whole = (v >= 0.0 && v.fract() == 0.0 && v <= 1e6).then_some(v as usize);
        if colour_word {
            props.color = whole.map(|n| linetype_color(n.max(1)));
        } else if type_word && v == -1.0 {
            // gnuplot's `lt -1`: black.
            props.color = Some(Color::BLACK);
        } else if type_word {
            props.linetype = whole.filter(|n| *n >= 1);
        } else if word == "pt" || is("pointt$ype") {
            props.point_type = whole.filter(|n| *n >= 1);
        }
        Ok(())
    }
}

impl Session {
    /// A whole number of `least` or more (after `ls`, `dt`).
    fn whole_number(&mut self, c: &mut Cursor<'_>, least: f64, what: &str) -> Result<usize> {
        let at = c.offset();
        let v = self.number(c, false)?;
        if v >= least && v.fract() == 0.0 && v <= 1e6 {
            Ok(v as usize)
        } else {
            Err(c.error_at(at, format!("expected {what}")).into())
        }
    }

    /// `dt N`, `dt solid`, `dt "-."` or `dt (a, b, …)`; a pattern gnuplot cannot use draws
    /// the line solid, as gnuplot's, with a note.
    fn dash_type(&mut self, c: &mut Cursor<'_>, props: &mut LineProps) -> Result<()> {
        let dash = if c.eat("solid") {
            Some(DashType::solid())
        } else if c.eat_op("(") {
            let mut lengths = vec![self.number(c, false)?];
            while c.eat_op(",") {
                lengths.push(self.number(c, false)?);
            }
            c.expect_op(")")?;
            DashType::from_lengths(&lengths)
        } else if matches!(c.peek().map(|w| &w.kind), Some(Kind::Str(_))) {
            let text = self.string_value(c).unwrap_or_default();
            DashType::from_string(&text)
        } else {
            Some(DashType::numbered(self.whole_number(
                c,
                0.0,
                "a dash type 0 or more",
            )?))
        };
        if dash.is_none() {
            self.note("dt: not a dash pattern gnuplot draws (it draws the line solid)");
        }
        props.dash = Some(dash.unwrap_or_default());
        Ok(())
    }

    /// `set style line N [default] [properties]`: a line style for `ls N` (one already set
    /// keeps what the new properties do not change; `default` starts it afresh). A new style
    /// without `lt` or `lc` is drawn, as gnuplot 5.4 draws it, in the svg terminal's own
    /// colour N (red, green, blue, cyan, … in 13), with point type N.
    pub(super) fn set_style_line(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let n = self.whole_number(c, 1.0, "a line style number from 1")?;
        let fresh = LineProps {
            linetype: Some(n),
            color: Some(SVG_NATIVE_COLORS[(n.max(1) - 1) % SVG_NATIVE_COLORS.len()]),
            point_type: Some(n),
            ..LineProps::default()
        };
        let mut props = match c.eat("def$ault") {
            true => fresh,
            false => self.settings.line_styles.get(&n).copied().unwrap_or(fresh),
        };
        while let Some(word) = c.ident().map(str::to_string) {
            if !is_property(&word) || word == "ls" || abbreviates(&word, "lines$tyle") {
                return Err(c
                    .error(format!(
                        "unknown line style option `{word}` (lt, lc, lw, dt, pt, ps)"
                    ))
                    .into());
            }
            c.pos += 1;
            let mut own = LineProps::default();
            self.line_property(c, &word, &mut own)?;
            props = props.overlaid(own);
        }
        self.settings.line_styles.insert(n, props);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_by_name_and_hex() {
        assert_eq!(parse_color("red"), Some(Color::rgb(255, 0, 0)));
        assert_eq!(parse_color("#00ff80"), Some(Color::rgb(0, 255, 128)));
        assert_eq!(parse_color("#8000ff80"), Some(Color::rgb(0, 255, 128)));
        assert_eq!(parse_color("dark-grey"), Some(Color::rgb(160, 160, 160)));
        assert_eq!(parse_color("nosuch"), None);
        assert_eq!(parse_color("#12"), None);
        let p = LineProps {
            linetype: Some(7),
            ..LineProps::default()
        };
        assert_eq!(p.color_of(1), linetype_color(7));
        assert_eq!(LineProps::default().color_of(3), linetype_color(3));
    }
}
