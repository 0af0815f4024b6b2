//! `plot`, `splot` and `replot`: the command parsed into ranges and items (functions, data
//! files, datablocks with `using`, `index`, `every`, `title`, `with`), then drawn with
//! [`Plot2d`] or [`splot`], or printed as a table.

use super::data::{read_columns, Column, DataFile, Every};
use super::line_props::LineProps;
use super::script::Script;
use super::session::Session;
use super::settings::{Range, Style};
use super::shapes::{
    approximated, columns_to_params, default_columns, error_bars, grid_from_blocks, matrix_grid,
    runs_2d, shaped, smoothed, split_runs, surface_table, vectors, Smooth,
};
use super::words::{Cursor, Kind};
use crate::error::{Error, Result};
use crate::expr::{sample, table, Compiled};
use crate::geom::{Point2, Point3};
use crate::plot::{linetype_color, CurveStyle, Plot2d, Sampler, DEFAULT_X_RANGE};
use crate::surface::{
    splot, ContourOptions, GnuplotFrame, GnuplotView, IsoLines, SplotOptions, SurfaceGrid,
    SurfacePlot,
};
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
        let mut data: Vec<Option<Vec<Vec<Point2>>>> = Vec::new();
        let mut data_x: Option<(f64, f64)> = None;
        // Error bars and vectors of the items that have them: a run a point, drawn in the
        // style given.
        let mut bars: Vec<Option<(Vec<Vec<Point2>>, CurveStyle)>> = Vec::new();
        // `with labels`: the points and their texts.
        let mut labels: Vec<Option<Vec<(Point2, String)>>> = Vec::new();
        for item in &items {
            let bar_style = matches!(item.style, Some(Style::YErrorBars | Style::XErrorBars));
            let vector_style = item.style == Some(Style::Vectors);
            if item.style == Some(Style::Labels) {
                let (points, texts) = self.label_points(c, item, 2)?;
                for p in &points {
                    data_x = Some(match data_x {
                        None => (p.x, p.x),
                        Some((a, b)) => (a.min(p.x), b.max(p.x)),
                    });
                }
                labels.push(Some(
                    points.iter().map(|p| p.truncate()).zip(texts).collect(),
                ));
                data.push(Some(Vec::new()));
                bars.push(None);
                continue;
            }
            labels.push(None);
            match &item.source {
                Source::Data {
                    file,
                    using,
                    index,
                    every,
                    ..
                } => {
                    // acsplines reads its weights from a third column when the file has one.
                    let weighted = item.smooth == Some(Smooth::ACSplines)
                        && first_row_width(file).is_some_and(|n| n >= 3);
                    let wanted = if vector_style {
                        4
                    } else if bar_style || weighted {
                        3
                    } else {
                        2
                    };
                    let mut cols = using
                        .clone()
                        .unwrap_or_else(|| default_columns(file, wanted));
                    if cols.len() == 1 {
                        cols.insert(0, Column::Field(0));
                    }
                    if cols.len() < 2 {
                        return Err(c
                            .error_at(
                                item.at,
                                "plot needs two columns: using X:Y (or one: using Y)",
                            )
                            .into());
                    }
                    let blocks = read_columns(file, *index, every, &cols)
                        .map_err(|e| c.placed(item.at, e))?;
                    if bar_style {
                        if cols.len() < 3 {
                            return Err(c
                                .error_at(item.at, "error bars need using X:Y:D or X:Y:LOW:HIGH")
                                .into());
                        }
                        let vertical = item.style == Some(Style::YErrorBars);
                        let style = CurveStyle::ErrorBars { vertical };
                        bars.push(Some((error_bars(&blocks, vertical), style)));
                    } else if vector_style {
                        if cols.len() < 4 {
                            return Err(c.error_at(item.at, "vectors need using X:Y:DX:DY").into());
                        }
                        bars.push(Some((vectors(&blocks), CurveStyle::Vectors)));
                    } else {
                        bars.push(None);
                    }
                    let runs = match item.smooth {
                        Some(Smooth::ACSplines) => approximated(&blocks, self.settings.samples.0)
                            .map_err(|e| {
                            Error::from(c.error_at(item.at, format!("smooth acsplines: {e}")))
                        })?,
                        Some(kind) if kind != Smooth::None => {
                            smoothed(kind, &runs_2d(&blocks), self.settings.samples.0)
                                .map_err(|e| Error::from(c.error_at(item.at, e)))?
                        }
                        _ => runs_2d(&blocks),
                    };
                    let extent = bars.last().and_then(|b| b.as_ref()).map(|b| &b.0);
                    for p in extent.unwrap_or(&runs).iter().flatten() {
                        data_x = Some(match data_x {
                            None => (p.x, p.x),
                            Some((a, b)) => (a.min(p.x), b.max(p.x)),
                        });
                    }
                    data.push(Some(runs));
                }
                Source::Functions(_) => {
                    if bar_style || vector_style {
                        return Err(c
                            .error_at(item.at, "error bars and vectors are for data files")
                            .into());
                    }
                    data.push(None);
                    bars.push(None);
                }
            }
        }
        let x_range = match (xr.min, xr.max, data_x) {
            (Some(a), Some(b), _) => (a, b),
            (a, b, Some((lo, hi))) => (a.unwrap_or(lo), b.unwrap_or(hi)),
            (a, b, None) => (
                a.unwrap_or(DEFAULT_X_RANGE.0),
                b.unwrap_or(DEFAULT_X_RANGE.1),
            ),
        };
        let t_range = tr.both().unwrap_or((-5.0, 5.0));
        if self.sink.is_table() || s.table.is_some() {
            return self.plot_table(c, &items, &data, dummy, x_range, t_range);
        }
        let inside_only = crate::plot::KeyLayout {
            left: false,
            bottom: false,
            boxed: false,
            ..s.key_layout.clone()
        };
        if s.key && s.key_outside.is_some() && inside_only != crate::plot::KeyLayout::default() {
            self.note("set key title/samplen/spacing/width/reverse/Left: applied to a key inside the frame; this one outside keeps trazo's layout");
        }
        let page = self.sink.page_setup();
        let sampler = Sampler::default().with_samples(s.samples.0);
        let sampler = self.layout.sampler(sampler);
        let mut plot = Plot2d::new()
            .with_page(page)
            .with_sampler(sampler)
            .with_key(s.key)
            .with_key_place(s.key_place)
            .with_key_outside(s.key_outside)
            // gnuplot's key with gnuplot's tics (`trazo plot` keeps its own, as its tics).
            .with_key_layout((!self.layout.nice_tics).then(|| s.key_layout()))
            .with_error_bar_size(s.errorbar_size)
            .with_border(s.border)
            .with_tics(0, s.tics[0].clone())
            .with_tics(1, s.tics[1].clone())
            .with_gnuplot_tics(!self.layout.nice_tics)
            .with_grid(s.axes.grid.clone())
            .with_log(0, s.axes.log[0])
            .with_log(1, s.axes.log[1])
            .with_zero_axes(s.zero_axes)
            .with_aspect(if s.equal_axes {
                crate::plot::Aspect::Equal
            } else {
                crate::plot::Aspect::Fill
            })
            .with_t_range(t_range.0, t_range.1);
        if !self.layout.nice_tics {
            // gnuplot's mark size (`trazo plot` keeps its own, tied to its font).
            plot = plot.with_mark_size(GNUPLOT_MARK_MM);
        }
        if !curve_param || xr.both().is_some() {
            plot = plot.with_x_range(x_range.0, x_range.1);
        }
        if let Some((a, b)) = yr.both() {
            plot = plot.with_y_range(a, b);
        } else if yr.min.is_some() || yr.max.is_some() {
            self.note("a half-open y range is autoscaled at both ends");
        }
        let rows = items.iter().zip(data).zip(bars).zip(labels).enumerate();
        for (number, (((item, points), bar), labelled)) in rows {
            let dummy = item.dummy.as_ref().unwrap_or(dummy);
            let title = match &item.title {
                Some(t) => t.clone(),
                None => default_title(item),
            };
            // The item's own colour and point type, on the series it adds.
            let props = item.props;
            let look = move |plot: Plot2d| {
                let plot = match (props.color, props.linetype) {
                    (None, None) => plot,
                    _ => plot.with_curve_color(props.color_of(number + 1)),
                };
                let plot = match props.point_type {
                    Some(kind) => plot.with_point_type(kind),
                    None => plot,
                };
                plot.with_line_width(props.width_factor())
                    .with_dash(props.dash_mm())
                    .with_point_size(props.point_size.unwrap_or(1.0))
            };
            if let Some(labelled) = labelled {
                plot = plot.with_labels(title, labelled);
                continue;
            }
            if let Some((runs, style)) = bar {
                plot = look(plot.with_data(title, runs).with_curve_style(style));
                continue;
            }
            let default_style = if points.is_some() {
                s.data_style
            } else {
                s.function_style
            };
            let style = item.style.unwrap_or(default_style);
            let curve_style = match style {
                Style::Curve(cs) => Some(cs),
                Style::Labels | Style::Pm3d => {
                    return Err(c
                        .error_at(item.at, "this style is for splot only in trazo")
                        .into())
                }
                Style::YErrorBars | Style::XErrorBars | Style::Vectors => {
                    unreachable!("error-bar and vector items were drawn above")
                }
                _ => None,
            };
            if curve_style.is_none() {
                // Shaped styles: the points (data, or functions at the sample grid) reshaped
                // into lines.
                let points = match points {
                    Some(runs) => runs,
                    None => {
                        let Source::Functions(exprs) = &item.source else {
                            unreachable!("items without points are functions")
                        };
                        let pts = self.function_points(c, exprs, dummy, x_range, t_range)?;
                        split_runs(&pts)
                    }
                };
                plot = look(
                    plot.with_data(title, shaped(style, &points))
                        .with_curve_style(crate::plot::CurveStyle::Lines),
                );
                continue;
            }
            let curve_style = curve_style.unwrap_or_default();
            match (&item.source, points) {
                (_, Some(runs)) => {
                    plot = look(plot.with_data(title, runs).with_curve_style(curve_style));
                }
                (Source::Functions(exprs), None) => {
                    let names = [dummy[0].as_str()];
                    let compiled: Vec<Compiled> = exprs
                        .iter()
                        .map(|(t, at)| self.compile(c, t, *at, &names))
                        .collect::<Result<_>>()?;
                    // `rand` continues one sequence through the session's samples.
                    let eval = |f: &Compiled| {
                        let (f, rng) = (f.clone(), Rc::clone(&self.rng));
                        move |t: f64| f.eval_with(&[t], &mut rng.borrow_mut())
                    };
                    plot = match (s.polar, compiled.as_slice()) {
                        (true, [r]) => {
                            let (r1, r2) = (eval(r), eval(r));
                            // The angle t in the units of `set angles`.
                            let k = s.axes.radians(1.0);
                            plot.with_parametric(
                                title,
                                move |t| r1(t) * (k * t).cos(),
                                move |t| r2(t) * (k * t).sin(),
                            )
                        }
                        (_, [f]) => plot.with_function(title, eval(f)),
                        (_, [fx, fy]) => plot.with_parametric(title, eval(fx), eval(fy)),
                        _ => unreachable!("one or two expressions per 2D item"),
                    }
                    .with_curve_style(curve_style);
                    plot = look(plot);
                }
                (Source::Data { .. }, None) => unreachable!("data items were read above"),
            }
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
        let ur = Self::effective(ranges, 0, &s.urange);
        let vr = Self::effective(ranges, 1, &s.vrange);
        let x_fun = (
            xr.min.unwrap_or(DEFAULT_X_RANGE.0),
            xr.max.unwrap_or(DEFAULT_X_RANGE.1),
        );
        let y_fun = (
            yr.min.unwrap_or(DEFAULT_X_RANGE.0),
            yr.max.unwrap_or(DEFAULT_X_RANGE.1),
        );
        let (iu, iv) = s.isosamples;
        let (su, sv) = s.samples;
        let contours = s.contour.is_some();
        let mut surfaces = Vec::new();
        let mut any_function = false;
        let mut table_blocks = Vec::new();
        let mut pens = crate::plot::PenBook::default();
        let (mut line_number, mut contour_linetype) = (1, None);
        let mut labels_3d: Vec<(Point3, String)> = Vec::new();
        for (number, item) in items.iter().enumerate() {
            let bad = |e: Error| c.placed(item.at, e);
            let point_labels =
                matches!(&item.source, Source::Data { using: Some(u), .. } if u.len() >= 4);
            if item.style == Some(Style::Labels) && point_labels {
                // Text at data points: the points join the box's autoscaling as a surface
                // that draws nothing; the texts are drawn on the page afterwards.
                let (points, texts) = self.label_points(c, item, 3)?;
                if let Some(holder) = super::labels::label_holder(&points).map_err(bad)? {
                    let title = match &item.title {
                        None => Some(default_title(item)),
                        Some(t) if t.is_empty() => None,
                        Some(t) => Some(t.clone()),
                    };
                    surfaces.push(holder.with_item(number + 1, title.filter(|_| s.key)));
                }
                labels_3d.extend(points.into_iter().zip(texts));
                line_number += 1;
                continue;
            }
            let sampler: Box<dyn Fn(usize, usize) -> Result<SurfaceGrid>> = match &item.source {
                Source::Functions(exprs) if exprs.len() == 1 => {
                    any_function = true;
                    let names = [dummy[0].as_str(), dummy[1].as_str()];
                    let (text, at) = &exprs[0];
                    let f = self.compile(c, text, *at, &names)?;
                    let log = [s.axes.log[0], s.axes.log[1]];
                    Box::new(move |nx, ny| {
                        crate::limits::check_grid(GRID, nx, ny)?;
                        let z = |a: f64, b: f64| f.eval(&[a, b]);
                        if log.iter().any(Option::is_some) {
                            // gnuplot samples a log axis evenly in its logarithm.
                            return super::log3d::log_sampled(&z, x_fun, y_fun, log, (nx, ny));
                        }
                        SurfaceGrid::function(z, x_fun, y_fun, nx, ny)
                    })
                }
                Source::Functions(exprs) => {
                    let names = [dummy[0].as_str(), dummy[1].as_str()];
                    let f = exprs
                        .iter()
                        .map(|(t, at)| self.compile(c, t, *at, &names))
                        .collect::<Result<Vec<_>>>()?;
                    let u = ur.both().unwrap_or((-5.0, 5.0));
                    let v = vr.both().unwrap_or((-5.0, 5.0));
                    Box::new(move |nu, nv| {
                        crate::limits::check_grid(GRID, nu, nv)?;
                        let xyz = |a: f64, b: f64| {
                            let args = [a, b];
                            Point3::new(f[0].eval(&args), f[1].eval(&args), f[2].eval(&args))
                        };
                        SurfaceGrid::parametric(xyz, u, v, nu, nv)
                    })
                }
                Source::Data {
                    file, matrix: true, ..
                } => {
                    let grid = matrix_grid(file).map_err(bad)?;
                    Box::new(move |_, _| Ok(grid.clone()))
                }
                Source::Data {
                    file,
                    using,
                    index,
                    every,
                    ..
                } => {
                    let spherical = s.axes.mapping == super::axes_settings::Mapping::Spherical;
                    let wanted = if spherical && first_row_width(file) == Some(2) {
                        2
                    } else {
                        3
                    };
                    let mut cols = using
                        .clone()
                        .unwrap_or_else(|| default_columns(file, wanted));
                    if cols.len() == 1 {
                        cols.splice(0..0, [Column::Field(0), Column::Block]);
                    }
                    if cols.len() < 3 && !(spherical && cols.len() == 2) {
                        return Err(c
                            .error_at(item.at, "splot of data needs three columns: using X:Y:Z")
                            .into());
                    }
                    let blocks = read_columns(file, *index, every, &cols).map_err(bad)?;
                    let blocks = s.axes.mapped_blocks(blocks);
                    let grid = grid_from_blocks(&blocks).map_err(bad)?;
                    Box::new(move |_, _| Ok(grid.clone()))
                }
            };
            if self.sink.is_table() || s.table.is_some() {
                let grid = sampler(iu, iv).map_err(bad)?;
                table_blocks.push(surface_table(table_blocks.len(), &grid, s.zero));
                continue;
            }
            let is_data = matches!(item.source, Source::Data { .. });
            match item.style {
                Some(Style::Labels) => {
                    self.note("with labels: contour labels are not drawn yet; item left out");
                    continue;
                }
                Some(Style::Pm3d) => {
                    self.note("with pm3d: drawn as the surface's iso lines");
                }
                Some(Style::Curve(_)) | None => {}
                Some(_) => {
                    return Err(c
                        .error_at(
                            item.at,
                            "splot draws lines, points and pm3d; not this style",
                        )
                        .into())
                }
            }
            let titled = match &item.title {
                None => Some(default_title(item)),
                Some(t) if t.is_empty() => None,
                Some(t) => Some(t.clone()),
            };
            let titled = titled.filter(|_| s.key);
            let style = match item.style {
                Some(Style::Curve(cs)) => cs,
                _ => CurveStyle::Lines,
            };
            let first = surfaces.len();
            if !s.surface || item.nosurface {
                if contours {
                    // The grid gnuplot contours: `samples` along x without hidden3d.
                    let nx = if s.hidden3d { iu } else { su };
                    surfaces.push(
                        SurfacePlot::new(sampler(nx, iv).map_err(bad)?)
                            .with_lines(IsoLines::None)
                            .with_hides(false),
                    );
                }
            } else if s.hidden3d
                && !is_data
                && !s.view_map
                && s.contour == Some(crate::surface::ContourPlace::Base)
            {
                // gnuplot traces a function's base contours on its samples-by-isosamples
                // grid under hidden3d too (but on a map on its iso grid); contours on the
                // surface stay on its own cells.
                surfaces.push(SurfacePlot::new(sampler(iu, iv).map_err(bad)?).with_contours(false));
                surfaces.push(
                    SurfacePlot::new(sampler(su, iv).map_err(bad)?)
                        .with_lines(IsoLines::None)
                        .with_hides(false),
                );
            } else if s.hidden3d || is_data {
                surfaces.push(SurfacePlot::new(sampler(iu, iv).map_err(bad)?).with_style(style));
            } else {
                surfaces.push(
                    SurfacePlot::new(sampler(su, iv).map_err(bad)?)
                        .with_lines(IsoLines::AlongU)
                        .with_contours(false)
                        .with_style(style),
                );
                surfaces.push(
                    SurfacePlot::new(sampler(iu, sv).map_err(bad)?)
                        .with_lines(IsoLines::AlongV)
                        .with_contours(false)
                        .with_style(style),
                );
                if contours {
                    // gnuplot traces the contours of a function on its first iso-line family:
                    // `samples` points along x on each of the `isosamples` lines of y.
                    surfaces.push(
                        SurfacePlot::new(sampler(su, iv).map_err(bad)?).with_lines(IsoLines::None),
                    );
                }
            }
            // The item's number, pens and point type on each of its surfaces (gnuplot's
            // linetype colours; with hidden3d the underside in the next linetype's, as
            // `set hidden3d offset 1`), its title on the first.
            let own_line = line_number;
            let linetype = item.props.linetype_of(own_line);
            let width = 0.25 * item.props.width_factor();
            let front = pens.pen(item.props.color_of(line_number), width);
            let back = if s.hidden3d {
                pens.pen(linetype_color(linetype + 1), width)
            } else {
                front.clone()
            };
            if contours
                && contour_linetype.is_none()
                && surfaces[first..].iter().any(|s| s.contours)
            {
                contour_linetype = Some(linetype + 1);
            }
            // plot3d.c: the next item's linetype is one on, one more with contours, one more
            // with hidden3d (its underside's).
            line_number += 1 + usize::from(contours) + usize::from(s.hidden3d);
            for (k, surface) in surfaces.iter_mut().enumerate().skip(first) {
                surface.item = number + 1;
                surface.title = if k == first { titled.clone() } else { None };
                surface.pens = (!self.layout.page_pens).then(|| (front.clone(), back.clone()));
                surface.point_type = Some(item.props.point_type.unwrap_or(own_line));
                surface.dash = item.props.dash_mm();
                surface.point_size = item.props.point_size.unwrap_or(1.0);
            }
        }
        self.evaluation_errors(c)?;
        if !table_blocks.is_empty() {
            return self.write_table(&table_blocks.join("\n"));
        }
        if surfaces.is_empty() {
            self.note("nothing left to draw in this splot; no page");
            return Ok(());
        }
        // gnuplot's map view is drawn at 1.425 times `set view map scale`.
        let view = if s.view_map {
            GnuplotView {
                scale: 1.425 * s.view.scale,
                ..s.view
            }
        } else {
            s.view
        };
        let options = SplotOptions {
            view,
            equal: s.view_equal,
            tics: s.tics.clone(),
            border: s.border,
            axis_labels: [&s.xlabel, &s.ylabel, &s.zlabel]
                .into_iter()
                .zip(s.axis_label_offsets)
                .map(|(l, offset)| l.clone().map(|l| (l, offset)))
                .collect::<Vec<_>>()
                .try_into()
                .unwrap_or_default(),
            perspective: None,
            hidden3d: s.hidden3d,
            bentover: s.bentover,
            xrange: xr.both().or(any_function.then_some(x_fun)),
            yrange: yr.both().or(any_function.then_some(y_fun)),
            zrange: zr.both(),
            ticslevel: s.ticslevel,
            grid: s.axes.grid.clone(),
            xyplane_at: s.axes.xyplane_at,
            contour: s.contour.map(|place| ContourOptions {
                place,
                levels: s.levels.clone(),
                per_level: true,
                smooth: s.smooth_contours,
            }),
            axes: true,
            page: self.sink.page_setup(),
            frame: Some(GnuplotFrame::svg(usize::from(s.title.is_some()))),
            contour_linetype,
            key_layout: s.key_layout(),
            ..SplotOptions::default()
        };
        if matches!(
            s.key_layout.at,
            Some(crate::plot::KeyAt::Graph(..) | crate::plot::KeyAt::First(..))
        ) {
            self.note("set key at graph|first: placed so on 2D pages; on 3D ones the key keeps its corner");
        }
        let mut options = self.layout.splot_options(options);
        let log = s.axes.log;
        if log.iter().any(Option::is_some) {
            let located = |e: Error| c.placed(c.start, e);
            surfaces = super::log3d::log_surfaces(&surfaces, log).map_err(located)?;
            let names = ["x range", "y range", "z range"];
            for (k, base) in log.iter().enumerate() {
                let Some(base) = *base else { continue };
                let slot = match k {
                    0 => &mut options.xrange,
                    1 => &mut options.yrange,
                    _ => &mut options.zrange,
                };
                let data =
                    super::log3d::extent(&surfaces, k).map(|(a, b)| (base.powf(a), base.powf(b)));
                let range =
                    super::log3d::log_range(names[k], *slot, data, base).map_err(located)?;
                *slot = Some(range);
                options.tics[k] = super::log3d::log_tics(&s.tics[k], range.0, range.1, base);
            }
            if log[2].is_some() && s.contour.is_some() {
                self.note("contours on a log z axis: levels are chosen in log z");
            }
        }
        let plot = splot(&surfaces, &options).map_err(|e| c.placed(c.start, e))?;
        let mut drawing = plot.drawing.clone();
        self.annotate_3d(&mut drawing, &plot)
            .map_err(|e| c.placed(c.start, e))?;
        super::labels::draw_labels_3d(&mut drawing, &plot, &labels_3d)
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
