//! `plot`, `splot` and `replot`: the command parsed into ranges and items (functions, data
//! files, datablocks with `using`, `index`, `every`, `title`, `with`), then drawn with
//! [`Plot2d`] or [`splot`], or printed as a table.

mod plot_items;
mod splot_items;

use plot_items::{ItemPoints, PlotCommand};
use splot_items::{SplotCommand, SplotScene};

use super::data::{Column, DataFile, Every};
use super::line_props::LineProps;
use super::script::Script;
use super::session::Session;
use super::settings::{Range, Style};
use super::shapes::{columns_to_params, Smooth};
use super::words::{Cursor, Kind};
use crate::error::{Error, Result};
use crate::expr::{sample, table, Compiled};
use crate::geom::Point2;
use crate::plot::DEFAULT_X_RANGE;
use crate::surface::splot;
use std::rc::Rc;

/// What an item draws.
pub(super) enum Source {
    /// One expression (`plot`, `splot`), two (parametric `plot`) or three (parametric `splot`):
    /// their text and byte offset.
    Functions(Vec<(String, usize)>),
    /// A data file or datablock.
    Data {
        file: DataFile,
        using: Option<Vec<Column>>,
        using_text: Option<String>,
        index: Option<(usize, usize, usize)>,
        every: Every,
        /// `matrix`: the numbers are z values on a grid (x the column, y the row).
        matrix: bool,
    },
}

/// One comma-separated item of a plot command.
pub(super) struct Item {
    pub(super) source: Source,
    /// `None`: the default title; `Some("")`: `notitle`.
    title: Option<String>,
    style: Option<Style>,
    /// `nosurface`: only the contours of this surface.
    nosurface: bool,
    /// `smooth …` of a data item.
    smooth: Option<Smooth>,
    /// `lt`, `lc`, `pt`, `lw`, `dt`, `ps`, `ls`.
    props: LineProps,
    /// Where the item starts, for messages.
    pub(super) at: usize,
    /// The item's text as typed (the default title).
    text: String,
    /// The item's own dummy variables (the subcommands mix curves of x and of t in one plot).
    dummy: Option<[String; 2]>,
}

/// Ranges typed before the items: their dummy-variable names and ends.
pub(super) type Ranges = Vec<(Option<String>, Range)>;

/// The width of gnuplot's point marks at `pointsize 1`: its svg terminal draws them ±4.5 px
/// (CSS pixels of 25.4/96 mm) about the point, whatever the terminal's size.
const GNUPLOT_MARK_MM: f64 = 9.0 * 25.4 / 96.0;

/// What a splot grid over the limit is named in the error: the settings that size it.
const GRID: &str = "samples and isosamples";

impl Session {
    /// `plot …` / `splot …` (the command word already taken).
    pub(super) fn plot_command(&mut self, c: &mut Cursor<'_>, splot_3d: bool) -> Result<()> {
        self.plot_expressions.borrow_mut().clear();
        let mut ranges: Ranges = Vec::new();
        while c.is_op("[") {
            ranges.push(self.range_named(c)?);
        }
        let parametric = self.settings.parametric;
        let mut dummy = self.settings.dummy.clone();
        if parametric && splot_3d {
            dummy = ["u".into(), "v".into()];
        }
        for (k, (name, _)) in ranges.iter().enumerate().take(2) {
            if let Some(n) = name {
                dummy[k] = n.clone();
            }
        }
        let per_item = if parametric {
            if splot_3d {
                3
            } else {
                2
            }
        } else {
            1
        };
        let mut items = Vec::new();
        loop {
            if c.at_end() {
                return Err(c.error("expected a function or a data file to plot").into());
            }
            items.push(self.item(c, per_item)?);
            if !c.eat_op(",") {
                break;
            }
        }
        c.expect_end()?;
        if splot_3d {
            self.draw_splot(c, &ranges, &dummy, items)
        } else {
            self.draw_plot(c, &ranges, &dummy, items)
        }
    }

    /// `replot [items]`.
    pub(super) fn replot(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let Some(last) = self.last_plot.clone() else {
            return Err(c.error("no previous plot to replot").into());
        };
        let (at, extra) = c.rest();
        let _ = at;
        let script;
        let (script_ref, start, end) = if extra.trim().is_empty() {
            (&last.script, last.start, last.end)
        } else {
            let text = format!(
                "{}, {}",
                &last.script.text[last.start..last.end],
                extra.trim()
            );
            script = Rc::new(Script::new(last.script.name.clone(), &text));
            let len = script.text.trim_end().len();
            self.last_plot = Some(super::session::LastPlot {
                script: Rc::clone(&script),
                start: 0,
                end: len,
            });
            (&script, 0, len)
        };
        let mut again = Cursor::new(script_ref, start, end)?;
        let splot_3d = again.is("sp$lot");
        again.pos += 1;
        self.plot_command(&mut again, splot_3d)
    }

    /// `[name=min:max]`.
    fn range_named(&mut self, c: &mut Cursor<'_>) -> Result<(Option<String>, Range)> {
        let name = match (c.peek_at(1), c.peek_at(2)) {
            (Some(w), Some(eq))
                if matches!(w.kind, Kind::Ident(_)) && eq.kind == Kind::Op("=".into()) =>
            {
                match &w.kind {
                    Kind::Ident(n) => Some(n.clone()),
                    _ => None,
                }
            }
            _ => None,
        };
        Ok((name, self.range(c)?))
    }

    fn item(&mut self, c: &mut Cursor<'_>, per_item: usize) -> Result<Item> {
        let at = c.offset();
        let first = c.pos;
        let source = if let Some(Kind::Str(_)) | Some(Kind::Dollar(_)) = c.peek().map(|w| &w.kind) {
            Source::data_file(self.data_source(c)?)
        } else {
            let mut exprs = Vec::new();
            for k in 0..per_item {
                if k > 0 {
                    c.expect_op(",").map_err(|_| {
                        Error::from(c.error(format!(
                            "a parametric curve needs {per_item} expressions separated by commas"
                        )))
                    })?;
                }
                let (a, b) = c.expression(false)?;
                exprs.push((c.script.text[a..b].to_string(), a));
            }
            Source::Functions(exprs)
        };
        let head_end = c.words[c.pos - 1].end;
        let mut item =
            Item::from_flags(source, &c.script.text[c.words[first].start..head_end], None);
        item.at = at;
        while let Some(word) = c.ident().map(str::to_string) {
            let is = |spec: &str| super::words::abbreviates(&word, spec);
            c.pos += 1;
            if is("u$sing") {
                self.using(c, &mut item)?;
            } else if is("i$ndex") {
                let a = self.count(c)?;
                let (b, step) = if c.eat_op(":") {
                    let b = self.count(c)?;
                    let s = if c.eat_op(":") { self.count(c)? } else { 1 };
                    (b, s)
                } else {
                    (a, 1)
                };
                match &mut item.source {
                    Source::Data { index, .. } => *index = Some((a, b, step)),
                    Source::Functions(_) => {
                        return Err(c.error("`index` is for data files").into())
                    }
                }
            } else if is("ev$ery") {
                let e = self.every(c)?;
                match &mut item.source {
                    Source::Data { every, .. } => *every = e,
                    Source::Functions(_) => {
                        return Err(c.error("`every` is for data files").into())
                    }
                }
            } else if is("t$itle") {
                item.title = Some(self.string_arg(c, "a title in quotes")?);
            } else if is("not$itle") {
                item.title = Some(String::new());
                // gnuplot 5 allows `notitle "ignored text"`.
                c.string();
            } else if is("w$ith") {
                item.style = Some(self.style_word(c)?);
                if item.style == Some(Style::Vectors) {
                    self.vector_options(c)?;
                }
            } else if item.style == Some(Style::Vectors)
                && super::line_props::is_vector_option(&word)
            {
                c.pos -= 1;
                self.vector_options(c)?;
            } else if is("mat$rix") {
                match &mut item.source {
                    Source::Data { matrix, .. } => *matrix = true,
                    Source::Functions(_) => {
                        return Err(c.error("`matrix` is for data files").into())
                    }
                }
            } else if is("nos$urface") {
                item.nosurface = true;
            } else if is("s$mooth") {
                let Some(kind) = c.ident().map(str::to_string) else {
                    return Err(c
                        .error("expected unique, frequency, cumulative or csplines")
                        .into());
                };
                c.pos += 1;
                item.smooth = Some(match kind.as_str() {
                    "unique" => Smooth::Unique,
                    "frequency" => Smooth::Frequency,
                    "cumulative" => Smooth::Cumulative,
                    "csplines" => Smooth::CSplines,
                    "acsplines" => Smooth::ACSplines,
                    "bezier" => Smooth::Bezier,
                    "sbezier" => Smooth::SBezier,
                    "mcsplines" | "kdensity" | "path" => {
                        self.note(&format!(
                            "smooth {kind}: not applied; the points are drawn as they are"
                        ));
                        Smooth::None
                    }
                    _ => {
                        return Err(c
                            .error_at(
                                c.words[c.pos - 1].start,
                                format!("unknown smooth option `{kind}`"),
                            )
                            .into())
                    }
                });
            } else if super::line_props::is_property(&word) {
                self.line_property(c, &word, &mut item.props)?;
            } else {
                return Err(c
                    .error_at(
                        c.words[c.pos - 1].start,
                        format!("unknown plot option `{word}`"),
                    )
                    .into());
            }
        }
        Ok(item)
    }

    /// `"file"`, `'file'`, a string variable or `$datablock`, read now.
    fn data_source(&mut self, c: &mut Cursor<'_>) -> Result<DataFile> {
        let at = c.offset();
        if let Some(Kind::Dollar(name)) = c.peek().map(|w| w.kind.clone()) {
            c.pos += 1;
            let Some(lines) = self.datablocks.get(&name) else {
                return Err(c.error_at(at, format!("no datablock {name}")).into());
            };
            return Ok(DataFile::parse(&name, lines.iter().cloned()));
        }
        let mut name = self.string_arg(c, "a file name")?;
        if name.is_empty() {
            // gnuplot's `''`: the data file read last.
            name = self
                .last_data_file
                .clone()
                .ok_or_else(|| c.error_at(at, "'' names the previous data file; there is none"))?;
        }
        self.last_data_file = Some(name.clone());
        if let Some(lines) = self.datablocks.get(&name) {
            return Ok(DataFile::parse(&name, lines.iter().cloned()));
        }
        if name == "+" || name == "++" {
            return Ok(self.special_file(&name));
        }
        if name == "-" {
            return Err(c
                .error_at(
                    at,
                    "inline data (`'-'`) is not supported; use a datablock `$d << EOD`",
                )
                .into());
        }
        DataFile::read(&name).map_err(|e| match e {
            Error::Io { source, .. } => {
                Error::from(c.error_at(at, format!("cannot read data file '{name}': {source}")))
            }
            other => c.placed(at, other),
        })
    }

    /// gnuplot's special files: `'+'` the x samples (one column), `'++'` a grid of u, v
    /// samples (`samples` along u, `isosamples` along v, over the u and v ranges).
    fn special_file(&self, name: &str) -> DataFile {
        let s = &self.settings;
        let steps = |r: &Range, d: (f64, f64), n: usize| -> Vec<String> {
            let (a, b) = (r.min.unwrap_or(d.0), r.max.unwrap_or(d.1));
            (0..n)
                .map(|i| format!("{:e}", a + (b - a) * i as f64 / (n - 1).max(1) as f64))
                .collect()
        };
        let lines: Vec<String> = if name == "+" {
            steps(&s.xrange, DEFAULT_X_RANGE, s.samples.0)
        } else {
            let us = steps(&s.urange, (-5.0, 5.0), s.samples.0);
            let vs = steps(&s.vrange, (-5.0, 5.0), s.isosamples.1.max(2));
            vs.iter()
                .flat_map(|v| {
                    us.iter()
                        .map(move |u| format!("{u} {v}"))
                        .chain(std::iter::once(String::new()))
                })
                .collect()
        };
        DataFile::parse(name, lines.into_iter())
    }

    /// A non-negative integer.
    fn count(&mut self, c: &mut Cursor<'_>) -> Result<usize> {
        let at = c.offset();
        let v = self.number(c, true)?;
        if !((0.0..=1e9).contains(&v) && v.fract() == 0.0) {
            return Err(c.error_at(at, "expected a whole number from 0").into());
        }
        Ok(v as usize)
    }

    fn every(&mut self, c: &mut Cursor<'_>) -> Result<Every> {
        let mut e = Every::default();
        for slot in 0..6 {
            if !(c.is_op(":") || c.at_end() || c.ident().is_some() || c.is_op(",")) {
                let v = self.count(c)?;
                match slot {
                    0 => e.point_step = v.max(1),
                    1 => e.block_step = v.max(1),
                    2 => e.first_point = v,
                    3 => e.first_block = v,
                    4 => e.last_point = v,
                    _ => e.last_block = v,
                }
            }
            if !c.eat_op(":") {
                break;
            }
        }
        Ok(e)
    }

    /// `using 1:2`, `using ($1*2):(sqrt($2))`, `using 0:1`.
    fn using(&mut self, c: &mut Cursor<'_>, item: &mut Item) -> Result<()> {
        let start = c.offset();
        let mut columns = Vec::new();
        loop {
            let at = c.offset();
            if c.is_op("(") {
                let (a, b) = c.expression(true)?;
                let text = c.script.text[a..b].to_string();
                if let Some(n) = super::shapes::string_column(&text) {
                    columns.push(Column::Field(n));
                    if !c.eat_op(":") {
                        break;
                    }
                    continue;
                }
                let (expr, used) = columns_to_params(&text);
                let max = used.iter().copied().max().unwrap_or(0);
                let params: Vec<String> = (0..=max).map(|n| format!("_{n}")).collect();
                let names: Vec<&str> = params.iter().map(String::as_str).collect();
                let f: Compiled = self
                    .ctx
                    .compile(&expr, &names)
                    .map_err(|e| self.locate(c, a, &text, e))?;
                self.plot_expressions.borrow_mut().push(f.clone());
                columns.push(Column::Expression(f, used));
            } else if matches!(c.peek().map(|w| &w.kind), Some(Kind::Number)) {
                let n = self.count(c)?;
                columns.push(Column::Field(n));
            } else if let Some(Kind::Dollar(d)) = c.peek().map(|w| w.kind.clone()) {
                let n: usize = d[1..]
                    .parse()
                    .map_err(|_| Error::from(c.error_at(at, "expected a column number")))?;
                c.pos += 1;
                columns.push(Column::Field(n));
            } else {
                return Err(c
                    .error("expected a column number or a (expression) in `using`")
                    .into());
            }
            if !c.eat_op(":") {
                break;
            }
        }
        // A trailing scanf format string (gnuplot 4) changes nothing here.
        c.string();
        let end = c.words[c.pos - 1].end;
        let Source::Data {
            using, using_text, ..
        } = &mut item.source
        else {
            return Err(c.error_at(start, "`using` is for data files").into());
        };
        *using = Some(columns);
        *using_text = Some(c.script.text[start..end].to_string());
        Ok(())
    }

    /// The range of axis `k` of this command over the setting.
    fn effective(ranges: &Ranges, k: usize, setting: &Range) -> Range {
        match ranges.get(k) {
            Some((_, r)) => setting.overlay(r),
            None => *setting,
        }
    }

    fn compile(&self, c: &Cursor<'_>, text: &str, at: usize, params: &[&str]) -> Result<Compiled> {
        let f = self
            .ctx
            .compile(text, params)
            .map_err(|e| self.locate(c, at, text, e))?;
        self.plot_expressions.borrow_mut().push(f.clone());
        Ok(f)
    }

    /// gnuplot stops a plot command at an evaluation error (`non-integer passed to boolean
    /// operator`, …; an undefined value is only an undefined point): the first such error
    /// of the expressions the command compiled, before a page or table is written.
    fn evaluation_errors(&self, c: &Cursor<'_>) -> Result<()> {
        let compiled = std::mem::take(&mut *self.plot_expressions.borrow_mut());
        match compiled.iter().find_map(|f| f.evaluation_error()) {
            Some(e) => Err(c.error_at(c.start, e.to_string()).into()),
            None => Ok(()),
        }
    }

    /// `plot`: reads the data items (their extent gives the x range when it is autoscaled),
    /// then writes a table, or sets up a [`Plot2d`] page from the settings, adds each item as
    /// its series and draws the page with its annotations.
    pub(super) fn draw_plot(
        &mut self,
        c: &Cursor<'_>,
        ranges: &Ranges,
        dummy: &[String; 2],
        items: Vec<Item>,
    ) -> Result<()> {
        let s = self.settings.clone();
        let curve_param = s.parametric || s.polar;
        let (t_axis, x_axis, y_axis) = if curve_param { (0, 1, 2) } else { (0, 0, 1) };
        let xr = Self::effective(ranges, x_axis, &s.xrange);
        let yr = Self::effective(ranges, y_axis, &s.yrange);
        let tr = Self::effective(ranges, t_axis, &s.trange);
        // Data first: its x extent is the sampling range of functions when x is autoscaled.
        let read = self.read_plot_data(c, &items)?;
        let x_range = match (xr.min, xr.max, read.data_x) {
            (Some(a), Some(b), _) => (a, b),
            (a, b, Some((lo, hi))) => (a.unwrap_or(lo), b.unwrap_or(hi)),
            (a, b, None) => (
                a.unwrap_or(DEFAULT_X_RANGE.0),
                b.unwrap_or(DEFAULT_X_RANGE.1),
            ),
        };
        let t_range = tr.both().unwrap_or((-5.0, 5.0));
        if self.sink.is_table() || s.table.is_some() {
            return self.plot_table(c, &items, &read.data, dummy, x_range, t_range);
        }
        let mut plot = self.plot_page(&s, t_range);
        if !curve_param || xr.both().is_some() {
            plot = plot.with_x_range(x_range.0, x_range.1);
        }
        if let Some((a, b)) = yr.both() {
            plot = plot.with_y_range(a, b);
        } else if yr.min.is_some() || yr.max.is_some() {
            self.note("a half-open y range is autoscaled at both ends");
        }
        let command = PlotCommand {
            c,
            s: &s,
            dummy,
            x_range,
            t_range,
        };
        let rows = items
            .iter()
            .zip(read.data)
            .zip(read.bars)
            .zip(read.labels)
            .enumerate();
        for (number, (((item, points), bar), labelled)) in rows {
            let read = ItemPoints {
                points,
                bar,
                labelled,
            };
            plot = self.add_plot_item(&command, plot, number, item, read)?;
        }
        if let Some(t) = &s.title {
            plot = plot.with_title(t);
        }
        if let Some(t) = &s.xlabel {
            plot = plot.with_x_label(t);
        }
        if let Some(t) = &s.ylabel {
            plot = plot.with_y_label(t);
        }
        let built = plot.build();
        self.evaluation_errors(c)?;
        let built = built.map_err(|e| c.placed(c.start, e))?;
        let mut drawing = built.drawing;
        self.annotate(&mut drawing, &built.frame)
            .map_err(|e| c.placed(c.start, e))?;
        let notes = self.sink.page(drawing)?;
        for n in notes {
            self.note(&n);
        }
        Ok(())
    }

    /// The seed's table: one `Curve N, M points` block an item.
    fn plot_table(
        &mut self,
        c: &Cursor<'_>,
        items: &[Item],
        data: &[Option<Vec<Vec<Point2>>>],
        dummy: &[String; 2],
        x_range: (f64, f64),
        t_range: (f64, f64),
    ) -> Result<()> {
        let s = self.settings.clone();
        let mut blocks = Vec::new();
        for (k, (item, points)) in items.iter().zip(data).enumerate() {
            let dummy = item.dummy.as_ref().unwrap_or(dummy);
            let pts: Vec<(f64, f64)> = match (&item.source, points) {
                (_, Some(runs)) => runs.iter().flatten().map(|p| (p.x, p.y)).collect(),
                (Source::Functions(exprs), None) => {
                    self.function_points(c, exprs, dummy, x_range, t_range)?
                }
                (Source::Data { .. }, None) => unreachable!("data items were read above"),
            };
            blocks.push(table(k, &pts, s.zero));
        }
        self.evaluation_errors(c)?;
        let text = blocks.join("\n");
        self.write_table(&text)
    }

    /// A 2D item's functions at the sample grid: `(x, y)` points, undefined ones not finite.
    fn function_points(
        &mut self,
        c: &Cursor<'_>,
        exprs: &[(String, usize)],
        dummy: &[String; 2],
        x_range: (f64, f64),
        t_range: (f64, f64),
    ) -> Result<Vec<(f64, f64)>> {
        let s = &self.settings;
        let (polar, samples) = (s.polar, s.samples.0);
        let names = [dummy[0].as_str()];
        let f: Vec<Compiled> = exprs
            .iter()
            .map(|(t, at)| self.compile(c, t, *at, &names))
            .collect::<Result<_>>()?;
        let bad = |e: Error| c.placed(c.start, e);
        let mut rng = self.rng.borrow_mut();
        Ok(match f.as_slice() {
            [r] if polar => sample(|t| t, t_range.0, t_range.1, samples)
                .map_err(bad)?
                .into_iter()
                .map(|(t, _)| {
                    let rv = r.eval_with(&[t], &mut rng);
                    let a = s.axes.radians(t);
                    (rv * a.cos(), rv * a.sin())
                })
                .collect(),
            [f] => match s.axes.log[0] {
                // A log x is sampled evenly in its logarithm, as gnuplot samples it.
                Some(b) => {
                    let to_log = |x: f64| crate::plot::log_of(x, b);
                    let (Some(u0), Some(u1)) = (to_log(x_range.0), to_log(x_range.1)) else {
                        return Err(bad(Error::invalid(
                            "x range",
                            "logscaled axis must have positive range",
                        )));
                    };
                    sample(|u| u, u0, u1, samples)
                        .map_err(bad)?
                        .into_iter()
                        .map(|(u, _)| {
                            let x = crate::plot::power(b, u);
                            (x, f.eval_with(&[x], &mut rng))
                        })
                        .collect()
                }
                None => sample(
                    |x| f.eval_with(&[x], &mut rng),
                    x_range.0,
                    x_range.1,
                    samples,
                )
                .map_err(bad)?,
            },
            [fx, fy] => sample(|t| t, t_range.0, t_range.1, samples)
                .map_err(bad)?
                .into_iter()
                .map(|(t, _)| (fx.eval_with(&[t], &mut rng), fy.eval_with(&[t], &mut rng)))
                .collect(),
            _ => unreachable!("one or two expressions per 2D item"),
        })
    }

    /// Where a table goes: `set table "file"` (appended), `set output` with the table
    /// terminal, or standard output.
    fn write_table(&mut self, text: &str) -> Result<()> {
        let file = match &self.settings.table {
            Some(Some(f)) => Some(f.clone()),
            Some(None) => None,
            None => self.sink.table_output(),
        };
        match file {
            Some(path) => {
                use std::io::Write;
                let mut f = std::fs::OpenOptions::new()
                    .append(true)
                    .create(true)
                    .open(&path)
                    .map_err(|e| Error::io(&path, e))?;
                f.write_all(text.as_bytes())
                    .map_err(|e| Error::io(&path, e))
            }
            None => self.out(text),
        }
    }

    /// `splot`: each item becomes surfaces (or table blocks, or text at points), then the
    /// page's options come from the settings (log axes remapping the surfaces and ranges) and
    /// the page is drawn with its annotations, labels and title.
    pub(super) fn draw_splot(
        &mut self,
        c: &Cursor<'_>,
        ranges: &Ranges,
        dummy: &[String; 2],
        items: Vec<Item>,
    ) -> Result<()> {
        let s = self.settings.clone();
        let offset = if s.parametric { 2 } else { 0 };
        let xr = Self::effective(ranges, offset, &s.xrange);
        let yr = Self::effective(ranges, offset + 1, &s.yrange);
        let zr = Self::effective(ranges, offset + 2, &s.zrange);
        let command = SplotCommand {
            c,
            s: &s,
            dummy,
            x_fun: (
                xr.min.unwrap_or(DEFAULT_X_RANGE.0),
                xr.max.unwrap_or(DEFAULT_X_RANGE.1),
            ),
            y_fun: (
                yr.min.unwrap_or(DEFAULT_X_RANGE.0),
                yr.max.unwrap_or(DEFAULT_X_RANGE.1),
            ),
            u: Self::effective(ranges, 0, &s.urange),
            v: Self::effective(ranges, 1, &s.vrange),
        };
        let mut scene = SplotScene::default();
        for (number, item) in items.iter().enumerate() {
            self.add_splot_item(&command, &mut scene, number, item)?;
        }
        self.evaluation_errors(c)?;
        if !scene.table_blocks.is_empty() {
            return self.write_table(&scene.table_blocks.join("\n"));
        }
        if scene.surfaces.is_empty() {
            self.note("nothing left to draw in this splot; no page");
            return Ok(());
        }
        let ranges = [
            xr.both().or(scene.any_function.then_some(command.x_fun)),
            yr.both().or(scene.any_function.then_some(command.y_fun)),
            zr.both(),
        ];
        let mut options = self.splot_page(&s, ranges, scene.contour_linetype);
        let mut surfaces = scene.surfaces;
        if s.axes.log.iter().any(Option::is_some) {
            let located = |e: Error| c.placed(c.start, e);
            surfaces = self
                .log_axes(&s, &surfaces, &mut options)
                .map_err(located)?;
        }
        let plot = splot(&surfaces, &options).map_err(|e| c.placed(c.start, e))?;
        let mut drawing = plot.drawing.clone();
        self.annotate_3d(&mut drawing, &plot)
            .map_err(|e| c.placed(c.start, e))?;
        super::labels::draw_labels_3d(&mut drawing, &plot, &scene.labels_3d)
            .map_err(|e| c.placed(c.start, e))?;
        if let (Some(title), Some(frame)) = (&s.title, options.frame) {
            let (w, h) = options.page.dimensions();
            add_title(&mut drawing, title, frame.title_at(w, h))
                .map_err(|e| c.placed(c.start, e))?;
        }
        let notes = self.sink.page(drawing)?;
        for n in notes {
            self.note(&n);
        }
        Ok(())
    }
}

/// Cap height of a 3D page's title, mm (gnuplot writes it in the svg terminal's 12 pt font).
const TITLE_SIZE: f64 = 2.3;

/// Writes `title` centred on `at` (gnuplot's title position), in stroke text.
/// The number of fields on the first data line of `file`.
fn first_row_width(file: &super::data::DataFile) -> Option<usize> {
    let row = file.indexes.first()?.first()?.first()?;
    Some(row.fields.len())
}

fn add_title(drawing: &mut crate::drawing::Drawing, title: &str, at: Point2) -> Result<()> {
    use crate::text::{Anchor, StrokeFont};
    let strokes = StrokeFont::roman_simplex().layout(title, TITLE_SIZE, at, Anchor::CENTRE, 0.0)?;
    let pen = crate::drawing::Pen {
        number: 1,
        color: crate::drawing::Color::BLACK,
        width: 0.25,
    };
    drawing
        .layer_mut("title", pen)
        .polylines
        .extend(strokes.into_iter().map(crate::drawing::Polyline::open));
    Ok(())
}

/// gnuplot's automatic title: the expression, or `"file" using …`.
fn default_title(item: &Item) -> String {
    match &item.source {
        Source::Functions(_) => item.text.clone(),
        Source::Data {
            file, using_text, ..
        } => match using_text {
            Some(u) => format!("\"{}\" using {u}", file.source),
            None => format!("\"{}\"", file.source),
        },
    }
}

impl Source {
    /// Expressions typed on a subcommand's command line (no script text to point into).
    pub(super) fn expressions<S: AsRef<str>>(texts: &[S]) -> Source {
        Source::Functions(texts.iter().map(|t| (t.as_ref().to_string(), 0)).collect())
    }

    /// A whole data file, its default columns.
    pub(super) fn data_file(file: DataFile) -> Source {
        Source::Data {
            file,
            using: None,
            using_text: None,
            index: None,
            every: Every::default(),
            matrix: false,
        }
    }
}

impl Item {
    /// An item with the default style and properties: `source` titled `text` (as typed), with
    /// its own dummy variables (`None`: the command's). The subcommands' flags make these; the
    /// plot parser adds what follows the item's head.
    pub(super) fn from_flags(source: Source, text: &str, dummy: Option<[String; 2]>) -> Item {
        Item {
            source,
            title: None,
            style: None,
            nosurface: false,
            smooth: None,
            props: LineProps::default(),
            at: 0,
            text: text.to_string(),
            dummy,
        }
    }
}
