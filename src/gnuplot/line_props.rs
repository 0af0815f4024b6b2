//! A plot item's line and point properties: `lt N`, `lc rgb "name|#rrggbb"`, `lc N`,
//! `lt rgb …`, `pt N` (applied: each item its pen and mark), and `lw`, `ps`, `dt`, `ls`, `fs`,
//! `axes` (read and not applied: one pen width, one mark size).

use super::color_names::COLOR_NAMES;
use super::session::Session;
use super::words::{abbreviates, Cursor, Kind};
use crate::drawing::Color;
use crate::error::Result;
use crate::plot::linetype_color;

/// What an item's properties say about its pen and marks (`None`: gnuplot's default, from
/// the item's number).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(super) struct LineProps {
    /// `lt N`: the colour of linetype N (and the base of hidden3d's underside colour).
    pub linetype: Option<usize>,
    /// `lc …` or `lt rgb …`: the colour.
    pub color: Option<Color>,
    /// `pt N`.
    pub point_type: Option<usize>,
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
}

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
