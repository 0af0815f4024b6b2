//! The options of `set` in groups, for [`Session::set`]: each group's parser takes the option
//! word (already passed) when it is one of its own and says so.

use super::{range_name, unset_knows, Range, NOT_DRAWN};
use crate::error::Result;
use crate::gnuplot::session::Session;
use crate::gnuplot::words::{abbreviates, Cursor, Kind};
use crate::surface::ContourPlace;

impl Session {
    /// gnuplot 4's `set noOPTION` (at `c`, with `OPTION` = `rest`): `unset OPTION`, or an
    /// unknown option.
    pub(super) fn set_no_option(
        &mut self,
        c: &mut Cursor<'_>,
        word: &str,
        rest: &str,
    ) -> Result<()> {
        let mut as_unset = Cursor {
            script: c.script,
            words: c.words.clone(),
            pos: c.pos,
            start: c.start,
            end: c.end,
        };
        if let Some(w) = as_unset.words.get_mut(c.pos) {
            w.start += 2;
            w.kind = Kind::Ident(rest.to_string());
        }
        if unset_knows(rest) {
            return self.unset(&mut as_unset);
        }
        Err(c.error(format!("unknown option `{word}`")).into())
    }

    /// The options of the 2D page: samples, ranges, titles and labels, error bars, key, zero
    /// axes, size, parametric and polar modes, border. False when `word` is none of them.
    pub(super) fn set_plot_option(&mut self, word: &str, c: &mut Cursor<'_>) -> Result<bool> {
        let is = |spec: &str| abbreviates(word, spec);
        if is("sa$mples") {
            let (a, b) = self.count_pair(c, "sampling rate")?;
            self.settings.samples = (a, b);
        } else if is("isosa$mples") {
            let (a, b) = self.count_pair(c, "iso sampling rate")?;
            self.settings.isosamples = (a, b);
        } else if let Some(axis) = range_name(word) {
            let r = self.range(c)?;
            while c.eat("rev$erse")
                || c.eat("norev$erse")
                || c.eat("wr$iteback")
                || c.eat("nowr$iteback")
                || c.eat("ext$end")
                || c.eat("noext$end")
            {}
            let target = self.axis_range(axis);
            *target = target.overlay(&r);
        } else if is("tit$le") || is("xl$abel") || is("yl$abel") || is("zl$abel") {
            self.set_title(word, c)?;
        } else if is("errorb$ars") || is("bar$s") {
            self.set_errorbars(c)?;
        } else if is("k$ey") {
            self.set_key(c)?;
        } else if is("zeroa$xis") || is("xzeroa$xis") || is("yzeroa$xis") {
            self.settings.zero_axes = true;
            c.rest();
        } else if is("si$ze") {
            self.set_size(c)?;
        } else if is("par$ametric") {
            self.settings.parametric = true;
            self.settings.dummy = ["t".into(), "y".into()];
        } else if is("pol$ar") {
            self.settings.polar = true;
            self.settings.dummy = ["t".into(), "y".into()];
        } else if is("bor$der") {
            self.set_border(c)?;
        } else {
            return Ok(false);
        }
        Ok(true)
    }

    /// `set title|xlabel|ylabel|zlabel ["text"] [offset x[,y]] …` (`word` names which): the
    /// text (none when empty) and, for the axis labels, the offset in characters that moves
    /// them on 3D pages. The other placement and font options are ignored: the stroke font has
    /// one face and size.
    fn set_title(&mut self, word: &str, c: &mut Cursor<'_>) -> Result<()> {
        let is = |spec: &str| abbreviates(word, spec);
        let text = if c.at_end() {
            None
        } else {
            Some(self.string_arg(c, "a title in quotes")?)
        };
        let mut offset = (0.0, 0.0);
        while !c.at_end() {
            if c.eat("off$set") {
                while c.eat("ch$aracter") || c.eat("fi$rst") || c.eat("gr$aph") {}
                offset.0 = self.number(c, false)?;
                if c.eat_op(",") {
                    while c.eat("ch$aracter") || c.eat("fi$rst") || c.eat("gr$aph") {}
                    offset.1 = self.number(c, false)?;
                }
            } else {
                c.pos += 1;
            }
        }
        let axis = ["xl$abel", "yl$abel", "zl$abel"].iter().position(|a| is(a));
        if let Some(k) = axis {
            self.settings.axis_label_offsets[k] = offset;
        }
        let s = &mut self.settings;
        let slot = if is("tit$le") {
            &mut s.title
        } else if is("xl$abel") {
            &mut s.xlabel
        } else if is("yl$abel") {
            &mut s.ylabel
        } else {
            &mut s.zlabel
        };
        *slot = text.filter(|t| !t.is_empty());
        Ok(())
    }

    /// `set size …`: `ratio -1` (equal units) is applied; other ratios, `square` and scale
    /// factors get a note.
    fn set_size(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let mut equal = false;
        while !c.at_end() {
            if c.eat("rat$io") {
                let v = self.number(c, false)?;
                equal = v == -1.0;
                if !equal {
                    self.note("set size ratio: only -1 (equal units) is applied");
                }
            } else if c.eat("noratio") || c.eat("nosquare") {
                equal = false;
            } else if c.eat("sq$uare") {
                self.note("set size square: the frame keeps the page's shape");
            } else {
                c.rest();
                self.note("set size: scale factors are not applied");
            }
        }
        self.settings.equal_axes = equal;
        Ok(())
    }

    /// `set border [code] …`: which sides are drawn (a code 0 to 4095, 31 when none); line and
    /// layer options get a note.
    fn set_border(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let mut border = 31;
        if !c.at_end() && c.ident().is_none() {
            let at = c.offset();
            let v = self.number(c, false)?;
            if !((0.0..4096.0).contains(&v) && v.fract() == 0.0) {
                return Err(c.error_at(at, "expected a border code 0 to 4095").into());
            }
            border = v as u32;
        }
        if !c.at_end() {
            c.rest();
            self.note("set border: line and layer options are not applied");
        }
        self.settings.border = border;
        Ok(())
    }

    /// The options of the 3D page: hidden3d, surface, contours, view, ticslevel and xyplane,
    /// and the dummy names and zero threshold. False when `word` is none of them.
    pub(super) fn set_3d_option(&mut self, word: &str, c: &mut Cursor<'_>) -> Result<bool> {
        let is = |spec: &str| abbreviates(word, spec);
        if is("hid$den3d") {
            let s = &mut self.settings;
            s.hidden3d = true;
            let (_, rest) = c.rest();
            for word in rest.split_whitespace() {
                match word {
                    "bentover" => s.bentover = true,
                    "nobentover" => s.bentover = false,
                    _ => {}
                }
            }
        } else if is("su$rface") {
            self.settings.surface = true;
            c.rest();
        } else if is("cont$ours") {
            let place = if c.at_end() || c.eat("ba$se") {
                ContourPlace::Base
            } else if c.eat("s$urface") {
                ContourPlace::Surface
            } else if c.eat("bo$th") {
                ContourPlace::Both
            } else {
                return Err(c.error("expected base, surface or both").into());
            };
            self.settings.contour = Some(place);
        } else if is("cntrp$aram") {
            self.cntrparam(c)?;
        } else if is("vi$ew") {
            self.view(c)?;
        } else if is("ticsl$evel") {
            let v = self.ticslevel(c)?;
            self.settings.ticslevel = v;
            self.settings.axes.xyplane_at = None;
        } else if is("xyp$lane") {
            self.set_xyplane(c)?;
        } else if is("du$mmy") {
            let mut names = self.settings.dummy.clone();
            for slot in names.iter_mut() {
                if let Some(n) = c.ident() {
                    *slot = n.to_string();
                    c.pos += 1;
                }
                if !c.eat_op(",") {
                    break;
                }
            }
            self.settings.dummy = names;
        } else if is("z$ero") {
            let v = self.number(c, false)?;
            self.settings.zero = v.abs();
        } else {
            return Ok(false);
        }
        Ok(true)
    }

    /// `set xyplane at z` (a z value), or `set xyplane [relative] t` (gnuplot's ticslevel).
    fn set_xyplane(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        if c.eat("at") {
            let at = c.offset();
            let z = self.number(c, false)?;
            if !z.is_finite() {
                return Err(c.error_at(at, "expected a finite z").into());
            }
            self.settings.axes.xyplane_at = Some(z);
        } else {
            c.eat("r$elative");
            let v = self.ticslevel(c)?;
            self.settings.ticslevel = v;
            self.settings.axes.xyplane_at = None;
        }
        Ok(())
    }

    /// The options of where output goes and what is drawn besides the plots: output, table,
    /// print, labels, arrows, autoscale, multiplot and styles. False when `word` is none of
    /// them.
    pub(super) fn set_output_option(&mut self, word: &str, c: &mut Cursor<'_>) -> Result<bool> {
        let is = |spec: &str| abbreviates(word, spec);
        if is("o$utput") {
            let file = self.optional_file(c)?;
            c.expect_end()?;
            let notes = self.sink.set_output(file)?;
            for n in notes {
                self.note(&n);
            }
        } else if is("tab$le") {
            let file = self.optional_file(c)?;
            c.rest();
            if let Some(path) = &file {
                // gnuplot starts the file at `set table`; each plot then adds to it.
                std::fs::write(path, "").map_err(|e| crate::Error::io(path, e))?;
            }
            self.settings.table = Some(file);
        } else if is("pr$int") {
            let file = self.optional_file(c)?;
            c.rest();
            self.print_to = file.map(Into::into);
        } else if is("lab$el") {
            self.set_label(c)?;
        } else if is("ar$row") {
            self.set_arrow(c)?;
        } else if is("auto$scale") {
            // `set autoscale [axes]`: the named ranges (all when none) go back to automatic.
            let axes: Vec<char> = if c.at_end() {
                vec!['x', 'y', 'z']
            } else {
                let w = c.ident().unwrap_or_default().to_string();
                c.rest();
                w.chars().filter(|a| matches!(a, 'x' | 'y' | 'z')).collect()
            };
            for a in axes {
                *self.axis_range(a) = Range::default();
            }
        } else if is("multi$plot") {
            self.set_multiplot(c)?;
        } else if is("st$yle") && c.eat("l$ine") {
            self.set_style_line(c)?;
        } else if is("st$yle") && (c.is("f$unction") || c.is("d$ata")) {
            let data = c.is("d$ata");
            c.pos += 1;
            let style = self.style_word(c)?;
            if data {
                self.settings.data_style = style;
            } else {
                self.settings.function_style = style;
            }
        } else {
            return Ok(false);
        }
        Ok(true)
    }

    /// The file name in quotes of `set output`, `table` or `print`; none at the end of the
    /// command.
    fn optional_file(&mut self, c: &mut Cursor<'_>) -> Result<Option<String>> {
        Ok(if c.at_end() {
            None
        } else {
            Some(self.string_arg(c, "a file name in quotes")?)
        })
    }

    /// `set multiplot [layout rows, columns] [title "…"] …`: starts a multiplot page; the
    /// placement options (scale, offset, margins, spacing, order) are passed over.
    fn set_multiplot(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let at = c.words[c.pos - 1].start;
        let mut layout = None;
        while !c.at_end() {
            if c.eat("lay$out") {
                let r = self.number(c, false)?;
                c.expect_op(",")?;
                let k = self.number(c, false)?;
                if !(r >= 1.0 && k >= 1.0 && r * k <= 10_000.0) {
                    return Err(c
                        .error_at(at, "layout needs rows and columns from 1")
                        .into());
                }
                layout = Some((r as usize, k as usize));
            } else if c.eat("tit$le") {
                self.string_value(c);
            } else {
                // Placement options (scale, offset, margins, spacing, order).
                c.pos += 1;
            }
        }
        self.sink
            .begin_multiplot(layout)
            .map_err(|m| crate::Error::from(c.error_at(at, m)))?;
        Ok(())
    }

    /// Any other option: one gnuplot has but trazo does not draw yet is passed over with a
    /// note; else it is an error at its word.
    pub(super) fn set_other_option(&mut self, word: &str, c: &mut Cursor<'_>) -> Result<()> {
        if NOT_DRAWN.iter().any(|spec| abbreviates(word, spec)) {
            c.rest();
            self.note(&format!("set {word}: not drawn by trazo yet; ignored"));
            return Ok(());
        }
        Err(c
            .error_at(c.words[c.pos - 1].start, format!("unknown option `{word}`"))
            .into())
    }
}
