//! `set key …`: on or off, the corner inside the frame (`left|right|top|bottom`, `box`), and
//! `below|under|bmargin|outside|rmargin|horizontal`, where a 2D plot's key goes outside the
//! frame (`plot::KeyOutside`); and gnuplot's key layout (`plot::KeyLayout`): `at X,Y`
//! (screen, graph or first coordinates), `title`, `samplen`, `spacing`, `width`, `reverse`,
//! `Left|Right`.

use super::session::Session;
use super::words::{abbreviates, Cursor};
use crate::error::Result;
use crate::plot::{KeyAt, KeyOutside, KeyPlace};

impl Session {
    /// `set key [options]`: what trazo applies, and a note naming what it does not.
    pub(super) fn set_key(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        self.settings.key = true;
        let mut ignored = Vec::new();
        while let Some(w) = c.ident().map(str::to_string) {
            c.pos += 1;
            let place = &mut self.settings.key_place;
            let layout = &mut self.settings.key_layout;
            match w.as_str() {
                "off" | "nokey" => self.settings.key = false,
                "on" => self.settings.key = true,
                "left" => place.left = true,
                "right" => place.left = false,
                "top" => place.bottom = false,
                "bottom" => place.bottom = true,
                "box" => place.boxed = true,
                "nobox" => place.boxed = false,
                "default" => {
                    *place = KeyPlace::default();
                    *layout = Default::default();
                    self.settings.key_outside = None;
                }
                "inside" => {
                    self.settings.key_outside = None;
                    layout.at = None;
                }
                "reverse" => layout.reverse = true,
                "noreverse" => layout.reverse = false,
                "Left" => layout.left_justified = true,
                "Right" => layout.left_justified = false,
                "vertical" | "noinvert" | "noopaque" | "noautotitle" | "autotitle" => {}
                "below" | "under" | "bmargin" | "outside" | "rmargin" | "horizontal" => {
                    outside_word(&mut self.settings.key_outside, &w);
                    layout.at = None;
                }
                "at" => {
                    let at = self.key_position(c)?;
                    self.settings.key_layout.at = at;
                    if at.is_none() {
                        ignored.push(w);
                    }
                }
                w if abbreviates(w, "tit$le") => {
                    let text = self.string_value(c);
                    self.settings.key_layout.title = text.filter(|t| !t.is_empty());
                }
                "notitle" => layout.title = None,
                w if abbreviates(w, "samp$len") => {
                    let v = self.key_number(c, "samplen")?;
                    self.settings.key_layout.sample_length = v;
                }
                w if abbreviates(w, "spac$ing") => {
                    let v = self.key_number(c, "spacing")?;
                    self.settings.key_layout.spacing = v;
                }
                "width" => {
                    let at = c.offset();
                    let v = self.number(c, false)?;
                    if !v.is_finite() {
                        return Err(c.error_at(at, "width: expected a number").into());
                    }
                    self.settings.key_layout.width = v;
                }
                "above" | "over" | "tmargin" | "lmargin" => {
                    // Above or left of the plot: not drawn there yet; the key goes back to
                    // the top right corner inside.
                    place.left = false;
                    place.bottom = false;
                    self.settings.key_outside = None;
                    ignored.push(w);
                }
                _ => ignored.push(w),
            }
            // Values of the ignored options (`maxrows 3`, `font ",8"`).
            while !c.at_end() && c.ident().is_none() {
                c.pos += 1;
            }
        }
        if !ignored.is_empty() {
            self.note(&format!("set key {}: not applied", ignored.join(" ")));
        }
        Ok(())
    }

    /// `samplen N` or `spacing N`: a number of 0 or more.
    fn key_number(&mut self, c: &mut Cursor<'_>, word: &str) -> Result<f64> {
        let at = c.offset();
        let v = self.number(c, false)?;
        if !(v.is_finite() && v >= 0.0) {
            return Err(c
                .error_at(at, format!("{word}: expected a number of 0 or more"))
                .into());
        }
        Ok(v)
    }

    /// `at [screen|graph|first|character] X, [system] Y [, Z]`: the position, when both
    /// coordinates are in one of the systems trazo places a key in (`screen`, `graph`,
    /// `first`), else `None` (noted by the caller).
    fn key_position(&mut self, c: &mut Cursor<'_>) -> Result<Option<KeyAt>> {
        let mut system = "first";
        let mut coordinate = |s: &mut Session, c: &mut Cursor<'_>| -> Result<(f64, &str)> {
            for name in ["first", "second", "graph", "screen", "character"] {
                if c.eat(name) {
                    system = name;
                }
            }
            Ok((s.number(c, false)?, system))
        };
        let (x, sx) = coordinate(self, c)?;
        c.expect_op(",")?;
        let (y, sy) = coordinate(self, c)?;
        if c.eat_op(",") {
            coordinate(self, c)?;
        }
        if !(x.is_finite() && y.is_finite()) || sx != sy {
            return Ok(None);
        }
        Ok(match sx {
            "screen" => Some(KeyAt::Screen(x, y)),
            "graph" => Some(KeyAt::Graph(x, y)),
            "first" => Some(KeyAt::First(x, y)),
            _ => None,
        })
    }
}

/// Applies one placement word of `set key` to the outside placement.
pub(super) fn outside_word(place: &mut Option<KeyOutside>, word: &str) {
    let now = *place;
    let horizontal = matches!(now, Some(KeyOutside::Below { horizontal: true }));
    *place = match word {
        "below" | "under" | "bmargin" => Some(KeyOutside::Below { horizontal }),
        "outside" | "rmargin" => match now {
            // `outside` after `below` keeps it below (gnuplot: `set key below` is `outside
            // below`).
            Some(KeyOutside::Below { .. }) => now,
            _ => Some(KeyOutside::Right),
        },
        "horizontal" => match now {
            Some(KeyOutside::Below { .. }) => Some(KeyOutside::Below { horizontal: true }),
            other => other,
        },
        _ => now,
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn placement_words() {
        let mut p = None;
        outside_word(&mut p, "outside");
        assert_eq!(p, Some(KeyOutside::Right));
        outside_word(&mut p, "bmargin");
        outside_word(&mut p, "horizontal");
        assert_eq!(p, Some(KeyOutside::Below { horizontal: true }));
        outside_word(&mut p, "outside");
        assert_eq!(p, Some(KeyOutside::Below { horizontal: true }));
    }
}
