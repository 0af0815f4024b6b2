//! `show OPTION`: the settings trazo keeps, in gnuplot's words, on standard error.

use super::session::Session;
use super::settings::{range_name, Range};
use super::words::Cursor;
use crate::error::Result;
use crate::expr::format_g;
use crate::surface::ContourPlace;

impl Session {
    /// `show OPTION`, in gnuplot's words for the options trazo keeps.
    pub(super) fn show(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let Some(word) = c.ident().map(str::to_string) else {
            return Err(c.error("expected an option after `show`").into());
        };
        c.pos += 1;
        c.rest();
        let s = &self.settings;
        let is = |spec: &str| super::words::abbreviates(&word, spec);
        let on_off = |b: bool| if b { "ON" } else { "OFF" };
        let range_text = |r: &Range| {
            let end = |v: Option<f64>| v.map_or("*".to_string(), |v| format_g(v, 6));
            format!("[ {} : {} ]", end(r.min), end(r.max))
        };
        let text = if is("sa$mples") {
            format!("\tsampling rate is {}, {}", s.samples.0, s.samples.1)
        } else if is("isosa$mples") {
            format!(
                "\tiso sampling rate is {}, {}",
                s.isosamples.0, s.isosamples.1
            )
        } else if is("hid$den3d") {
            format!(
                "\thidden surface is {}",
                if s.hidden3d { "removed" } else { "drawn" }
            )
        } else if is("vi$ew") {
            let v = s.view;
            format!(
                "\tview is {} rot_x, {} rot_z, {} scale, {} scale_z",
                format_g(v.rot_x, 6),
                format_g(v.rot_z, 6),
                format_g(v.scale, 6),
                format_g(v.scale_z, 6)
            )
        } else if is("par$ametric") {
            format!("\tparametric is {}", on_off(s.parametric))
        } else if is("pol$ar") {
            format!("\tpolar is {}", on_off(s.polar))
        } else if is("cont$ours") {
            match s.contour {
                None => "\tcontour for surfaces are not drawn".to_string(),
                Some(p) => format!(
                    "\tcontour for surfaces are drawn on {}",
                    match p {
                        ContourPlace::Base => "grid base",
                        ContourPlace::Surface => "surface",
                        ContourPlace::Both => "grid base and surface",
                    }
                ),
            }
        } else if is("du$mmy") {
            format!("\tdummy variables are {} {} ", s.dummy[0], s.dummy[1])
        } else if is("z$ero") {
            format!("\tzero is {}", format_g(s.zero, 6))
        } else if is("k$ey") {
            format!("\tkey is {}", on_off(s.key))
        } else if is("tit$le") {
            format!("\ttitle is \"{}\"", s.title.clone().unwrap_or_default())
        } else if let Some(axis) = range_name(&word) {
            let r = *self.axis_range(axis);
            format!("\tset {axis}range {}", range_text(&r))
        } else if is("t$erminal") {
            format!("\tterminal type is {}", self.sink.terminal_name())
        } else if is("o$utput") {
            format!("\toutput is {}", self.sink.output_name())
        } else if is("v$ersion") {
            "\ttrazo gnuplot (the command language of gnuplot 5.4)".to_string()
        } else {
            return Err(c
                .error_at(
                    c.words[c.pos - 1].start,
                    format!("show {word}: not supported"),
                )
                .into());
        };
        self.err_line("");
        self.err_line(&text);
        self.err_line("");
        Ok(())
    }
}
