//! `set xtics|ytics|ztics|tics …` and `unset …tics`: the tic settings of each axis
//! ([`AxisTics`]): on or off, `mirror`/`nomirror`, a series `start, incr, end`, a list
//! `("label" pos [level], …)` (level 1: minor tics), `add`, `autofreq`, `format`, and the look
//! ([`TicLook`](crate::plot::TicLook): `in`/`out`, `scale`, `rotate [by]`, `offset`,
//! `axis`/`border`); and `set format` ([`TicFormat`]). `font` is ignored (stroke text);
//! `textcolor` and justification are accepted with a note.

use super::session::Session;
use super::words::{Cursor, Kind};
use crate::error::Result;
use crate::plot::{AxisTics, TicFormat, TicSeries};

/// The axes a tics option names: `xtics` 0, `ytics` 1, `ztics` 2, `tics` all three. `None` for
/// another word (`x2tics`, `cbtics` stay noted options; the minor tics are `axes_settings.rs`).
pub(super) fn tics_axes(word: &str) -> Option<&'static [usize]> {
    let is = |spec: &str| super::words::abbreviates(word, spec);
    if is("xti$cs") {
        Some(&[0])
    } else if is("yti$cs") {
        Some(&[1])
    } else if is("zti$cs") {
        Some(&[2])
    } else if word == "tics" {
        Some(&[0, 1, 2])
    } else {
        None
    }
}

/// A tic list's major entries (position, label) and minor positions.
type TicList = (Vec<(f64, Option<String>)>, Vec<f64>);

impl Session {
    /// `set xtics …` for `axes` (the option word already taken).
    pub(super) fn set_tics(&mut self, c: &mut Cursor<'_>, axes: &[usize]) -> Result<()> {
        let mut t = self.settings.tics[axes[0]].clone();
        t.on = true;
        let mut given = None::<(Option<TicSeries>, Vec<(f64, Option<String>)>)>;
        let mut unapplied = Vec::new();
        while !c.at_end() {
            if c.eat("nomi$rror") {
                t.mirror = false;
            } else if c.eat("mi$rror") {
                t.mirror = true;
            } else if c.eat("add") {
                t.add = true;
            } else if c.eat("autof$req") {
                given = Some((None, Vec::new()));
            } else if c.eat("ax$is") {
                t.look.on_axis = true;
            } else if c.eat("bo$rder") {
                t.look.on_axis = false;
            } else if c.eat("in") {
                t.look.inward = true;
            } else if c.eat("out") {
                t.look.inward = false;
            } else if c.eat("sc$ale") {
                if c.eat("def$ault") {
                    t.look.scale = crate::plot::TicLook::default().scale;
                } else {
                    let at = c.offset();
                    let major = self.number(c, false)?;
                    // gnuplot: minor tics keep half the major length unless given.
                    let minor = if c.eat_op(",") {
                        self.number(c, false)?
                    } else {
                        0.5 * major
                    };
                    if !(major.is_finite() && minor.is_finite()) {
                        return Err(c.error_at(at, "tic scales must be finite numbers").into());
                    }
                    t.look.scale = (major, minor);
                }
            } else if c.eat("rot$ate") {
                t.look.rotate = if c.eat("by") {
                    let at = c.offset();
                    let a = self.number(c, false)?;
                    if !a.is_finite() {
                        return Err(c.error_at(at, "a rotation must be a finite angle").into());
                    }
                    a
                } else {
                    90.0
                };
            } else if c.eat("norot$ate") {
                t.look.rotate = 0.0;
            } else if c.eat("enh$anced") || c.eat("noenh$anced") {
            } else if c.eat("left") || c.eat("right") || c.eat("cen$tre") || c.eat("center") {
                unapplied.push("justification");
            } else if c.eat("autoj$ustify") {
            } else if c.eat("nooff$set") {
                t.look.offset = (0.0, 0.0);
            } else if c.eat("off$set") {
                t.look.offset = self.character_offset(c)?;
            } else if c.eat("font") {
                // Stroke text has one face.
                self.string_arg(c, "a font name in quotes")?;
            } else if c.eat("f$ormat") {
                let at = c.offset();
                let text = self.string_arg(c, "a format in quotes")?;
                t.format = Some(
                    TicFormat::parse(&text)
                        .map_err(|e| crate::Error::from(c.error_at(at, e.to_string())))?,
                );
            } else if c.eat("tc") || c.eat("textc$olor") || c.eat("lt") || c.eat("lc") {
                c.rest();
                unapplied.push("textcolor");
            } else if c.eat("nolog$scale") || c.eat("log$scale") || c.eat("rangel$imited") {
                unapplied.push("logscale/rangelimited");
            } else if c.eat("numeric") || c.eat("timedate") || c.eat("geographic") {
            } else if c.is_op("(") {
                let (list, minor) = self.tic_list(c)?;
                let series = given.and_then(|(s, _)| s);
                given = Some((series, list));
                if t.add {
                    t.minor_list.extend(minor);
                } else {
                    t.minor_list = minor;
                }
            } else {
                let series = self.tic_series(c)?;
                given = Some((Some(series), Vec::new()));
            }
        }
        if let Some((series, list)) = given {
            if t.add {
                t.list.extend(list);
            } else {
                t.series = series;
                t.list = list;
            }
        }
        for &k in axes {
            self.settings.tics[k] = t.clone();
        }
        if !unapplied.is_empty() {
            unapplied.dedup();
            self.note(&format!(
                "set tics {}: not applied by trazo",
                unapplied.join(", ")
            ));
        }
        Ok(())
    }

    /// `start, incr[, end]` or `incr`.
    fn tic_series(&mut self, c: &mut Cursor<'_>) -> Result<TicSeries> {
        let at = c.offset();
        let mut values = vec![self.number(c, false)?];
        while values.len() < 3 && c.eat_op(",") {
            values.push(self.number(c, false)?);
        }
        let bad = |what: &str| -> crate::Error { c.error_at(at, what.to_string()).into() };
        if values.iter().any(|v| !v.is_finite()) {
            return Err(bad("tic positions must be finite numbers"));
        }
        let series = match values[..] {
            [incr] => TicSeries {
                start: None,
                incr,
                end: None,
            },
            [start, incr] => TicSeries {
                start: Some(start),
                incr,
                end: None,
            },
            [start, incr, end] => TicSeries {
                start: Some(start),
                incr,
                end: Some(end),
            },
            _ => return Err(bad("expected start, incr, end")),
        };
        if series.incr == 0.0 {
            return Err(bad("the tic increment must not be zero"));
        }
        Ok(series)
    }

    /// `("label" pos [level], pos, …)`.
    /// The major entries and, apart, the positions of the minor ones (level 1).
    fn tic_list(&mut self, c: &mut Cursor<'_>) -> Result<TicList> {
        let open = c.offset();
        c.eat_op("(");
        let mut list = Vec::new();
        let mut minor = Vec::new();
        loop {
            if c.at_end() {
                return Err(c.error_at(open, "unbalanced `(` in the tic list").into());
            }
            let label = c.string();
            // The position: the words up to a `,` or `)` at this depth; a trailing number
            // after a complete position is the tic level (0 major, 1 minor).
            let first = c.pos;
            let mut depth = 0usize;
            while let Some(w) = c.peek() {
                match &w.kind {
                    Kind::Op(o) if (o == "," || o == ")") && depth == 0 => break,
                    Kind::Op(o) if o == "(" => depth += 1,
                    Kind::Op(o) if o == ")" => depth -= 1,
                    _ => {}
                }
                c.pos += 1;
            }
            let mut last = c.pos;
            let mut level = 0.0;
            if last - first >= 2
                && matches!(c.words[last - 1].kind, Kind::Number)
                && !matches!(c.words[last - 2].kind, Kind::Op(_))
            {
                last -= 1;
                let w = &c.words[last];
                level = c.script.text[w.start..w.end].parse().unwrap_or(0.0);
            }
            if last == first {
                return Err(c.error("expected a tic position").into());
            }
            let (a, b) = (c.words[first].start, c.words[last - 1].end);
            let text = c.script.text[a..b].to_string();
            let value = self
                .ctx
                .eval(&text)
                .map_err(|e| self.locate(c, a, &text, e))?;
            if !value.is_finite() {
                return Err(c
                    .error_at(a, "a tic position must be a finite number")
                    .into());
            }
            if level == 0.0 {
                list.push((value, label));
            } else {
                minor.push(value);
            }
            if c.eat_op(")") {
                break;
            }
            if !c.eat_op(",") {
                return Err(c.error("expected `,` or `)` in the tic list").into());
            }
        }
        Ok((list, minor))
    }

    /// An offset `[character] x, y[, z]` in characters (other coordinate systems are taken
    /// as characters, with a note).
    fn character_offset(&mut self, c: &mut Cursor<'_>) -> Result<(f64, f64)> {
        let mut values = Vec::new();
        loop {
            while c.eat("ch$aracter") {}
            if c.eat("fi$rst") || c.eat("gr$aph") || c.eat("sc$reen") {
                self.note("set tics offset: first/graph/screen taken as characters");
            }
            let at = c.offset();
            let v = self.number(c, false)?;
            if !v.is_finite() {
                return Err(c.error_at(at, "an offset must be a finite number").into());
            }
            values.push(v);
            if !c.eat_op(",") {
                break;
            }
        }
        Ok((values[0], values.get(1).copied().unwrap_or(0.0)))
    }

    /// `unset xtics` (no tics, no labels on that axis; its format stays).
    pub(super) fn unset_tics(&mut self, axes: &[usize]) {
        for &k in axes {
            let format = self.settings.tics[k].format.take();
            let minor = self.settings.tics[k].minor;
            self.settings.tics[k] = AxisTics {
                on: false,
                format,
                minor,
                ..AxisTics::default()
            };
        }
    }

    /// `set format [x|y|z|xy|xyz…] ["fmt"]` (no format: back to gnuplot's `%h`, printed as
    /// `%g`); `unset format` is `set format` for every axis.
    pub(super) fn set_format(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let mut axes = vec![0, 1, 2];
        let mut others = false;
        if let Some(word) = c.ident().map(str::to_string) {
            let letters: Vec<usize> = word.chars().filter_map(|ch| "xyz".find(ch)).collect();
            if word.chars().all(|ch| "xyz2cb".contains(ch)) {
                c.pos += 1;
                others = word.contains('2') || word.contains("cb");
                axes = letters;
            }
        }
        let format = if c.at_end() {
            None
        } else {
            let at = c.offset();
            let text = self.string_arg(c, "a format in quotes")?;
            let parsed = TicFormat::parse(&text)
                .map_err(|e| crate::Error::from(c.error_at(at, e.to_string())))?;
            Some(parsed)
        };
        c.expect_end()?;
        if others {
            self.note("set format x2|y2|cb: trazo draws no such axis; ignored");
        }
        for k in axes {
            self.settings.tics[k].format = format.clone();
        }
        Ok(())
    }
}
