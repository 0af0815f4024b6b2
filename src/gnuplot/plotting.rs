//! `plot`, `splot` and `replot`: the command parsed into ranges and items (functions, data
//! files, datablocks with `using`, `index`, `every`, `title`, `with`), then drawn with
//! [`Plot2d`] or [`splot`], or printed as a table.

use super::data::{read_columns, Column, DataFile, Every, Values};
use super::script::Script;
use super::session::Session;
use super::settings::{Range, Style};
use super::words::{Cursor, Kind};
use crate::error::{Error, Result};
use crate::expr::{sample, table, Compiled};
use crate::geom::{Point2, Point3};
use crate::plot::{Plot2d, Sampler, DEFAULT_X_RANGE};
use crate::surface::{splot, ContourOptions, IsoLines, SplotOptions, SurfaceGrid, SurfacePlot};
use std::rc::Rc;

/// What an item draws.
enum Source {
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
struct Item {
    source: Source,
    /// `None`: the default title; `Some("")`: `notitle`.
    title: Option<String>,
    style: Option<Style>,
    /// `nosurface`: only the contours of this surface.
    nosurface: bool,
    /// `smooth …` of a data item.
    smooth: Option<Smooth>,
    /// Where the item starts, for messages.
    at: usize,
    /// The item's text as typed (the default title).
    text: String,
}

/// `smooth unique|frequency|cumulative|csplines` (or one trazo does not apply).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Smooth {
    None,
    Unique,
    Frequency,
    Cumulative,
    CSplines,
}

/// The points of all runs sorted by x, equal x merged (`unique`: mean y; `frequency`: sum;
/// `cumulative`: running sum), or a natural cubic spline through the merged points at
/// `samples` points (`csplines`). One run.
fn smoothed(kind: Smooth, runs: &[Vec<Point2>], samples: usize) -> Vec<Vec<Point2>> {
    let mut pts: Vec<Point2> = runs.iter().flatten().copied().collect();
    pts.sort_by(|a, b| a.x.total_cmp(&b.x));
    let mut merged: Vec<(f64, f64, usize)> = Vec::new();
    for p in pts {
        match merged.last_mut() {
            Some(m) if m.0 == p.x => {
                m.1 += p.y;
                m.2 += 1;
            }
            _ => merged.push((p.x, p.y, 1)),
        }
    }
    let mut out: Vec<Point2> = match kind {
        Smooth::Frequency => merged.iter().map(|m| Point2::new(m.0, m.1)).collect(),
        Smooth::Cumulative => {
            let mut sum = 0.0;
            merged
                .iter()
                .map(|m| {
                    sum += m.1;
                    Point2::new(m.0, sum)
                })
                .collect()
        }
        _ => merged
            .iter()
            .map(|m| Point2::new(m.0, m.1 / m.2 as f64))
            .collect(),
    };
    if kind == Smooth::CSplines && out.len() >= 3 {
        out = natural_spline(&out, samples.max(2));
    }
    vec![out]
}

/// The natural cubic spline through `p` (x increasing), at `n` evenly spaced x.
fn natural_spline(p: &[Point2], n: usize) -> Vec<Point2> {
    let k = p.len();
    let h: Vec<f64> = p.windows(2).map(|w| w[1].x - w[0].x).collect();
    // Second derivatives m[0] = m[k-1] = 0; the tridiagonal system by the Thomas algorithm.
    let mut m = vec![0.0; k];
    let mut diag = vec![0.0; k];
    let mut rhs = vec![0.0; k];
    for i in 1..k - 1 {
        diag[i] = 2.0 * (h[i - 1] + h[i]);
        rhs[i] = 6.0 * ((p[i + 1].y - p[i].y) / h[i] - (p[i].y - p[i - 1].y) / h[i - 1]);
        if i > 1 {
            let f = h[i - 1] / diag[i - 1];
            diag[i] -= f * h[i - 1];
            rhs[i] -= f * rhs[i - 1];
        }
    }
    for i in (1..k - 1).rev() {
        let next = if i + 1 < k - 1 { h[i] * m[i + 1] } else { 0.0 };
        m[i] = (rhs[i] - next) / diag[i];
    }
    let (x0, x1) = (p[0].x, p[k - 1].x);
    let mut seg = 0;
    (0..n)
        .map(|j| {
            let x = x0 + (x1 - x0) * j as f64 / (n - 1) as f64;
            while seg + 2 < k && x > p[seg + 1].x {
                seg += 1;
            }
            let (a, b, hs) = (p[seg], p[seg + 1], h[seg]);
            let (t, u) = (b.x - x, x - a.x);
            let y = m[seg] * t.powi(3) / (6.0 * hs)
                + m[seg + 1] * u.powi(3) / (6.0 * hs)
                + (a.y / hs - m[seg] * hs / 6.0) * t
                + (b.y / hs - m[seg + 1] * hs / 6.0) * u;
            Point2::new(x, y)
        })
        .collect()
}

/// Ranges typed before the items: their dummy-variable names and ends.
type Ranges = Vec<(Option<String>, Range)>;

impl Session {
    /// `plot …` / `splot …` (the command word already taken).
    pub(super) fn plot_command(&mut self, c: &mut Cursor<'_>, splot_3d: bool) -> Result<()> {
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
            let file = self.data_source(c)?;
            Source::Data {
                file,
                using: None,
                using_text: None,
                index: None,
                every: Every::default(),
                matrix: false,
            }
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
        let mut item = Item {
            source,
            title: None,
            style: None,
            nosurface: false,
            smooth: None,
            at,
            text: String::new(),
        };
        let head_end = c.words[c.pos - 1].end;
        item.text = c.script.text[c.words[first].start..head_end].to_string();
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
                    "acsplines" | "bezier" | "sbezier" | "mcsplines" | "kdensity" | "path" => {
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
            } else if ["lt", "lw", "lc", "pt", "ps", "dt", "ls", "fs", "axes", "ax"]
                .contains(&word.as_str())
                || is("linet$ype")
                || is("linew$idth")
                || is("linec$olor")
                || is("pointt$ype")
                || is("points$ize")
                || is("dasht$ype")
                || is("lines$tyle")
                || is("fill$style")
            {
                // Line and point properties: trazo gives each curve its own pen.
                if c.eat("rgb$color") || c.eat("palette") {
                    if self.string_value(c).is_none() {
                        if c.eat("z") || c.eat("cb") || c.eat("frac") {
                            if !c.at_end() && !c.is_op(",") && c.ident().is_none() {
                                self.number(c, false)?;
                            }
                        } else if !c.at_end() && !c.is_op(",") {
                            self.number(c, false)?;
                        }
                    }
                } else if c.string().is_some() {
                } else if c.ident().is_some() {
                    c.pos += 1;
                } else {
                    self.number(c, false)?;
                }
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
        let name = self.string_arg(c, "a file name")?;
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
        let text = std::fs::read(&name).map_err(|e| {
            Error::from(c.error_at(at, format!("cannot read data file '{name}': {e}")))
        })?;
        let text = String::from_utf8_lossy(&text);
        Ok(DataFile::parse(&name, text.lines().map(str::to_string)))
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
                let (expr, used) = columns_to_params(&text);
                let max = used.iter().copied().max().unwrap_or(0);
                let params: Vec<String> = (0..=max).map(|n| format!("_{n}")).collect();
                let names: Vec<&str> = params.iter().map(String::as_str).collect();
                let f: Compiled = self
                    .ctx
                    .compile(&expr, &names)
                    .map_err(|e| self.locate(c, a, &text, e))?;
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
        self.ctx
            .compile(text, params)
            .map_err(|e| self.locate(c, at, text, e))
    }

    fn draw_plot(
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
        // Error bars of the items that have them: one segment a point.
        let mut bars: Vec<Option<Vec<Vec<Point2>>>> = Vec::new();
        for item in &items {
            let bar_style = matches!(item.style, Some(Style::YErrorBars | Style::XErrorBars));
            match &item.source {
                Source::Data {
                    file,
                    using,
                    index,
                    every,
                    ..
                } => {
                    let wanted = if bar_style { 3 } else { 2 };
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
                        .map_err(|e| Error::from(c.error_at(item.at, e.to_string())))?;
                    if bar_style {
                        if cols.len() < 3 {
                            return Err(c
                                .error_at(item.at, "error bars need using X:Y:D or X:Y:LOW:HIGH")
                                .into());
                        }
                        let vertical = item.style == Some(Style::YErrorBars);
                        bars.push(Some(error_bars(&blocks, vertical)));
                    } else {
                        bars.push(None);
                    }
                    let runs = match item.smooth {
                        Some(kind) if kind != Smooth::None => {
                            smoothed(kind, &runs_2d(&blocks), self.settings.samples.0)
                        }
                        _ => runs_2d(&blocks),
                    };
                    for p in runs.iter().flatten() {
                        data_x = Some(match data_x {
                            None => (p.x, p.x),
                            Some((a, b)) => (a.min(p.x), b.max(p.x)),
                        });
                    }
                    data.push(Some(runs));
                }
                Source::Functions(_) => {
                    if bar_style {
                        return Err(c.error_at(item.at, "error bars are for data files").into());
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
        let page = self.sink.page_setup();
        let sampler = Sampler::default().with_samples(s.samples.0);
        let mut plot = Plot2d::new()
            .with_page(page)
            .with_sampler(sampler)
            .with_key(s.key)
            .with_key_place(s.key_place)
            .with_zero_axes(s.zero_axes)
            .with_aspect(if s.equal_axes {
                crate::plot::Aspect::Equal
            } else {
                crate::plot::Aspect::Fill
            })
            .with_t_range(t_range.0, t_range.1);
        if !curve_param || xr.both().is_some() {
            plot = plot.with_x_range(x_range.0, x_range.1);
        }
        if let Some((a, b)) = yr.both() {
            plot = plot.with_y_range(a, b);
        } else if yr.min.is_some() || yr.max.is_some() {
            self.note("a half-open y range is autoscaled at both ends");
        }
        for ((item, points), bar) in items.iter().zip(data).zip(bars) {
            let title = match &item.title {
                Some(t) => t.clone(),
                None => default_title(item),
            };
            if let (Some(bar), Some(points)) = (bar, &points) {
                // The bars carry the key entry; the marks go with them, untitled.
                plot = plot
                    .with_data(title, bar)
                    .with_curve_style(crate::plot::CurveStyle::Lines)
                    .with_data("", points.clone())
                    .with_curve_style(crate::plot::CurveStyle::Points);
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
                Style::YErrorBars | Style::XErrorBars => {
                    unreachable!("error-bar items were drawn above")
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
                plot = plot
                    .with_data(title, shaped(style, &points))
                    .with_curve_style(crate::plot::CurveStyle::Lines);
                continue;
            }
            let curve_style = curve_style.unwrap_or_default();
            match (&item.source, points) {
                (_, Some(runs)) => {
                    plot = plot.with_data(title, runs).with_curve_style(curve_style);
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
                            plot.with_parametric(
                                title,
                                move |t| r1(t) * t.cos(),
                                move |t| r2(t) * t.sin(),
                            )
                        }
                        (_, [f]) => plot.with_function(title, eval(f)),
                        (_, [fx, fy]) => plot.with_parametric(title, eval(fx), eval(fy)),
                        _ => unreachable!("one or two expressions per 2D item"),
                    }
                    .with_curve_style(curve_style);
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
        let built = plot
            .build()
            .map_err(|e| Error::from(c.error_at(c.start, e.to_string())))?;
        let mut drawing = built.drawing;
        self.annotate(&mut drawing, &built.frame)
            .map_err(|e| Error::from(c.error_at(c.start, e.to_string())))?;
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
            let pts: Vec<(f64, f64)> = match (&item.source, points) {
                (_, Some(runs)) => runs.iter().flatten().map(|p| (p.x, p.y)).collect(),
                (Source::Functions(exprs), None) => {
                    self.function_points(c, exprs, dummy, x_range, t_range)?
                }
                (Source::Data { .. }, None) => unreachable!("data items were read above"),
            };
            blocks.push(table(k, &pts, s.zero));
        }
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
        let bad = |e: Error| Error::from(c.error_at(c.start, e.to_string()));
        let mut rng = self.rng.borrow_mut();
        Ok(match f.as_slice() {
            [r] if polar => sample(|t| t, t_range.0, t_range.1, samples)
                .map_err(bad)?
                .into_iter()
                .map(|(t, _)| {
                    let rv = r.eval_with(&[t], &mut rng);
                    (rv * t.cos(), rv * t.sin())
                })
                .collect(),
            [f] => sample(
                |x| f.eval_with(&[x], &mut rng),
                x_range.0,
                x_range.1,
                samples,
            )
            .map_err(bad)?,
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

    fn draw_splot(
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
        for item in &items {
            let bad = |e: Error| Error::from(c.error_at(item.at, e.to_string()));
            let sampler: Box<dyn Fn(usize, usize) -> Result<SurfaceGrid>> = match &item.source {
                Source::Functions(exprs) if exprs.len() == 1 => {
                    any_function = true;
                    let names = [dummy[0].as_str(), dummy[1].as_str()];
                    let (text, at) = &exprs[0];
                    let f = self.compile(c, text, *at, &names)?;
                    Box::new(move |nx, ny| {
                        SurfaceGrid::function(|a, b| f.eval(&[a, b]), x_fun, y_fun, nx, ny)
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
                    let mut cols = using.clone().unwrap_or_else(|| default_columns(file, 3));
                    if cols.len() == 1 {
                        cols.splice(0..0, [Column::Field(0), Column::Block]);
                    }
                    if cols.len() < 3 {
                        return Err(c
                            .error_at(item.at, "splot of data needs three columns: using X:Y:Z")
                            .into());
                    }
                    let blocks = read_columns(file, *index, every, &cols).map_err(bad)?;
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
            if !s.surface || item.nosurface {
                if contours {
                    surfaces.push(
                        SurfacePlot::new(sampler(iu, iv).map_err(bad)?)
                            .with_lines(IsoLines::None)
                            .with_hides(false),
                    );
                }
            } else if s.hidden3d || is_data {
                surfaces.push(SurfacePlot::new(sampler(iu, iv).map_err(bad)?));
            } else {
                surfaces.push(
                    SurfacePlot::new(sampler(su, iv).map_err(bad)?)
                        .with_lines(IsoLines::AlongU)
                        .with_contours(false),
                );
                surfaces.push(
                    SurfacePlot::new(sampler(iu, sv).map_err(bad)?)
                        .with_lines(IsoLines::AlongV)
                        .with_contours(false),
                );
                if contours {
                    surfaces.push(
                        SurfacePlot::new(sampler(iu, iv).map_err(bad)?).with_lines(IsoLines::None),
                    );
                }
            }
        }
        if !table_blocks.is_empty() {
            return self.write_table(&table_blocks.join("\n"));
        }
        if surfaces.is_empty() {
            self.note("nothing left to draw in this splot; no page");
            return Ok(());
        }
        let options = SplotOptions {
            view: s.view,
            perspective: None,
            hidden3d: s.hidden3d,
            xrange: xr.both().or(any_function.then_some(x_fun)),
            yrange: yr.both().or(any_function.then_some(y_fun)),
            zrange: zr.both(),
            ticslevel: s.ticslevel,
            contour: s.contour.map(|place| ContourOptions {
                place,
                levels: s.levels.clone(),
                per_level: true,
                smooth: s.smooth_contours,
            }),
            axes: true,
            page: self.sink.page_setup(),
            ..SplotOptions::default()
        };
        let (options, band) = titled_page(options, s.title.is_some());
        if !self.labels.is_empty() || !self.arrows.is_empty() {
            self.note("set label/arrow: drawn on 2D plots only; not on this splot");
        }
        let plot = splot(&surfaces, &options)
            .map_err(|e| Error::from(c.error_at(c.start, e.to_string())))?;
        let mut drawing = plot.drawing;
        if let Some(title) = &s.title {
            add_title(&mut drawing, title, band)
                .map_err(|e| Error::from(c.error_at(c.start, e.to_string())))?;
        }
        let notes = self.sink.page(drawing)?;
        for n in notes {
            self.note(&n);
        }
        Ok(())
    }
}

/// Cap height of a 3D page's title, mm (the 2D plot's title size).
const TITLE_SIZE: f64 = 4.5;

/// The options with the page shortened by a band for the title at the top (when there is one)
/// and the band's height.
fn titled_page(mut options: SplotOptions, titled: bool) -> (SplotOptions, f64) {
    if !titled {
        return (options, 0.0);
    }
    let (w, h) = options.page.dimensions();
    let band = 2.0 * TITLE_SIZE;
    options.page = options
        .page
        .with_size(crate::drawing::PaperSize::Custom {
            width: w,
            height: (h - band).max(h / 2.0),
        })
        .with_landscape(false);
    (options, band)
}

/// Grows the page by `band` at the top and writes `title` there, centred, in stroke text.
fn add_title(drawing: &mut crate::drawing::Drawing, title: &str, band: f64) -> Result<()> {
    use crate::text::{Anchor, StrokeFont};
    drawing.page.height += band;
    let at = Point2::new(
        drawing.page.width / 2.0,
        drawing.page.height - 0.5 * (band - TITLE_SIZE),
    );
    let strokes =
        StrokeFont::roman_simplex().layout(title, TITLE_SIZE, at, Anchor::CENTRE_TOP, 0.0)?;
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

/// `$3` and `column(3)` as the parameters `_3`; the columns used.
fn columns_to_params(text: &str) -> (String, Vec<usize>) {
    let mut out = String::with_capacity(text.len());
    let mut used = Vec::new();
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let rest = &text[i..];
        let (digits_at, prefix_len, close) = if bytes[i] == b'$' {
            (i + 1, 1, false)
        } else if rest.starts_with("column(") && (i == 0 || !is_name_byte(bytes[i - 1])) {
            (i + 7, 7, true)
        } else {
            out.push(bytes[i] as char);
            i += 1;
            continue;
        };
        let digits: String = text[digits_at..]
            .chars()
            .take_while(|c| c.is_ascii_digit())
            .collect();
        let after = digits_at + digits.len();
        let closes = !close || text[after..].starts_with(')');
        match digits.parse::<usize>() {
            Ok(n) if closes => {
                out.push_str(&format!("_{n}"));
                if !used.contains(&n) {
                    used.push(n);
                }
                i = after + usize::from(close);
            }
            _ => {
                out.push_str(&text[i..i + prefix_len]);
                i += prefix_len;
            }
        }
    }
    (out, used)
}

fn is_name_byte(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

/// Points with undefined ones as breaks: runs of finite points.
fn split_runs(points: &[(f64, f64)]) -> Vec<Vec<Point2>> {
    let mut runs = vec![Vec::new()];
    for &(x, y) in points {
        let p = Point2::new(x, y);
        if p.is_finite() {
            if let Some(r) = runs.last_mut() {
                r.push(p);
            }
        } else if runs.last().is_some_and(|r| !r.is_empty()) {
            runs.push(Vec::new());
        }
    }
    runs.retain(|r| !r.is_empty());
    runs
}

/// Runs reshaped as `steps`, `fsteps`, `histeps`, `boxes` or `filledcurves` draw them.
fn shaped(style: Style, runs: &[Vec<Point2>]) -> Vec<Vec<Point2>> {
    let p = Point2::new;
    let mut out = Vec::new();
    for run in runs {
        match style {
            Style::Steps | Style::FSteps => {
                let mut line = vec![run[0]];
                for w in run.windows(2) {
                    let corner = if style == Style::Steps {
                        p(w[1].x, w[0].y)
                    } else {
                        p(w[0].x, w[1].y)
                    };
                    line.push(corner);
                    line.push(w[1]);
                }
                out.push(line);
            }
            Style::HiSteps | Style::Boxes => {
                // Each point owns the interval half-way to its neighbours.
                let n = run.len();
                let edge = |i: usize| -> (f64, f64) {
                    let left = if i > 0 {
                        (run[i - 1].x + run[i].x) / 2.0
                    } else if n > 1 {
                        run[0].x - (run[1].x - run[0].x) / 2.0
                    } else {
                        run[0].x - 0.5
                    };
                    let right = if i + 1 < n {
                        (run[i].x + run[i + 1].x) / 2.0
                    } else if n > 1 {
                        run[i].x + (run[i].x - run[i - 1].x) / 2.0
                    } else {
                        run[0].x + 0.5
                    };
                    (left, right)
                };
                if style == Style::HiSteps {
                    let mut line = Vec::new();
                    for (i, q) in run.iter().enumerate() {
                        let (l, r) = edge(i);
                        line.push(p(l, q.y));
                        line.push(p(r, q.y));
                    }
                    out.push(line);
                } else {
                    for (i, q) in run.iter().enumerate() {
                        let (l, r) = edge(i);
                        out.push(vec![p(l, 0.0), p(l, q.y), p(r, q.y), p(r, 0.0), p(l, 0.0)]);
                    }
                }
            }
            Style::FilledCurves(base) => {
                let mut line = run.clone();
                let (first, last) = (run[0], run[run.len() - 1]);
                if let Some(y) = base {
                    line.push(p(last.x, y));
                    line.push(p(first.x, y));
                }
                line.push(first);
                out.push(line);
            }
            Style::Curve(_)
            | Style::Labels
            | Style::Pm3d
            | Style::YErrorBars
            | Style::XErrorBars => out.push(run.clone()),
        }
    }
    out
}

/// A `matrix` data file as a grid: the value in column i of row j is z at (i, j).
fn matrix_grid(file: &DataFile) -> Result<SurfaceGrid> {
    let rows: Vec<&super::data::Row> = file.indexes.iter().flatten().flatten().collect();
    let nu = rows.first().map_or(0, |r| r.fields.len());
    let mut points = Vec::with_capacity(nu * rows.len());
    for (j, row) in rows.iter().enumerate() {
        if row.fields.len() != nu {
            return Err(Error::parse(
                crate::Location::new(&file.source, row.line),
                format!(
                    "a matrix row of {} numbers where the first has {nu}",
                    row.fields.len()
                ),
            ));
        }
        for (i, f) in row.fields.iter().enumerate() {
            let z: f64 = f
                .parse()
                .ok()
                .filter(|v: &f64| v.is_finite())
                .ok_or_else(|| {
                    Error::parse(
                        crate::Location::new(&file.source, row.line),
                        format!("matrix value `{f}` is not a number"),
                    )
                })?;
            points.push(Some(Point3::new(i as f64, j as f64, z)));
        }
    }
    SurfaceGrid::new(nu, rows.len(), points)
}

/// gnuplot's default `using`: `1:2` (or `0:1` for one column) for plot, `1:2:3` for splot.
fn default_columns(file: &DataFile, wanted: usize) -> Vec<Column> {
    let width = file
        .indexes
        .first()
        .and_then(|i| i.first())
        .and_then(|b| b.first())
        .map_or(wanted, |r| r.fields.len());
    if width == 1 && wanted == 2 {
        vec![Column::Field(0), Column::Field(1)]
    } else if width == 1 {
        vec![Column::Field(0), Column::Block, Column::Field(1)]
    } else {
        (1..=wanted).map(Column::Field).collect()
    }
}

/// One bar a point: columns x, y, d (y ± d) or x, y, low, high; along y when `vertical`.
fn error_bars(blocks: &[Vec<Values>], vertical: bool) -> Vec<Vec<Point2>> {
    blocks
        .iter()
        .flatten()
        .flatten()
        .filter(|v| v.len() >= 3)
        .map(|v| {
            let (x, y) = (v[0], v[1]);
            let (lo, hi) = if v.len() >= 4 {
                (v[2], v[3])
            } else if vertical {
                (y - v[2], y + v[2])
            } else {
                (x - v[2], x + v[2])
            };
            if vertical {
                vec![Point2::new(x, lo), Point2::new(x, hi)]
            } else {
                vec![Point2::new(lo, y), Point2::new(hi, y)]
            }
        })
        .collect()
}

/// Data blocks as runs of 2D points, broken at missing values.
fn runs_2d(blocks: &[Vec<Values>]) -> Vec<Vec<Point2>> {
    let mut runs = Vec::new();
    for block in blocks {
        let mut run = Vec::new();
        for v in block {
            match v {
                Some(v) => run.push(Point2::new(v[0], v[1])),
                None => {
                    if !run.is_empty() {
                        runs.push(std::mem::take(&mut run));
                    }
                }
            }
        }
        if !run.is_empty() {
            runs.push(run);
        }
    }
    runs
}

/// Data blocks (each one iso line) as a surface grid; missing points leave holes.
fn grid_from_blocks(blocks: &[Vec<Values>]) -> Result<SurfaceGrid> {
    let blocks: Vec<&Vec<Values>> = blocks.iter().filter(|b| !b.is_empty()).collect();
    let nu = blocks.first().map_or(0, |b| b.len());
    if let Some(b) = blocks.iter().find(|b| b.len() != nu) {
        return Err(Error::invalid(
            "data grid",
            format!(
                "blocks of {nu} and {} points: every block (iso line) needs the same number",
                b.len()
            ),
        ));
    }
    let points = blocks
        .iter()
        .flat_map(|b| b.iter())
        .map(|v| v.as_ref().map(|v| Point3::new(v[0], v[1], v[2])))
        .collect();
    SurfaceGrid::new(nu, blocks.len(), points)
}

/// A surface as table text: one `Curve N, M points` block an iso line, `x y z` points.
fn surface_table(first: usize, grid: &SurfaceGrid, zero: f64) -> String {
    let clean = |v: f64| if v.abs() < zero { 0.0 } else { v };
    let g = |v: f64| crate::expr::format_g(clean(v), 6);
    let (nu, nv) = grid.size();
    let mut out = String::new();
    for j in 0..nv {
        if j > 0 {
            out.push('\n');
        }
        out.push_str(&format!("Curve {}, {nu} points\n", first + j));
        for i in 0..nu {
            match grid.point(i, j) {
                Some(p) => out.push_str(&format!("i x={} y={} z={}\n", g(p.x), g(p.y), g(p.z))),
                None => out.push_str("u x=nan y=nan z=nan\n"),
            }
        }
    }
    out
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_bars_from_three_and_four_columns() {
        let blocks = vec![vec![
            Some(vec![1.0, 2.0, 0.5]),
            None,
            Some(vec![3.0, 4.0, 3.5, 5.0]),
        ]];
        let y = error_bars(&blocks, true);
        assert_eq!(y[0], vec![Point2::new(1.0, 1.5), Point2::new(1.0, 2.5)]);
        assert_eq!(y[1], vec![Point2::new(3.0, 3.5), Point2::new(3.0, 5.0)]);
        let x = error_bars(&blocks, false);
        assert_eq!(x[0], vec![Point2::new(0.5, 2.0), Point2::new(1.5, 2.0)]);
    }

    #[test]
    fn smoothing() {
        let runs = vec![vec![
            Point2::new(2.0, 4.0),
            Point2::new(1.0, 1.0),
            Point2::new(2.0, 6.0),
            Point2::new(3.0, 9.0),
        ]];
        let u = smoothed(Smooth::Unique, &runs, 10);
        assert_eq!(
            u[0],
            vec![
                Point2::new(1.0, 1.0),
                Point2::new(2.0, 5.0),
                Point2::new(3.0, 9.0)
            ]
        );
        let f = smoothed(Smooth::Frequency, &runs, 10);
        assert_eq!(f[0][1], Point2::new(2.0, 10.0));
        let c = smoothed(Smooth::Cumulative, &runs, 10);
        assert_eq!(c[0][2], Point2::new(3.0, 20.0));
        // A spline through points of a line is the line; it passes through every point.
        let line: Vec<Point2> = (0..5)
            .map(|i| Point2::new(i as f64, 2.0 * i as f64 + 1.0))
            .collect();
        for q in natural_spline(&line, 9) {
            assert!((q.y - (2.0 * q.x + 1.0)).abs() < 1e-12, "{q}");
        }
        let bumpy =
            [(0.0, 0.0), (1.0, 2.0), (2.5, -1.0), (4.0, 3.0)].map(|(x, y)| Point2::new(x, y));
        let s = natural_spline(&bumpy, 9);
        assert!((s[0].y).abs() < 1e-12 && (s[8].y - 3.0).abs() < 1e-12);
        let at = |x: f64| natural_spline(&bumpy, 2001)[(x / 4.0 * 2000.0).round() as usize].y;
        assert!((at(1.0) - 2.0).abs() < 1e-9 && (at(2.5) + 1.0).abs() < 1e-9);
    }

    #[test]
    fn shaped_styles() {
        let run = vec![vec![
            Point2::new(0.0, 1.0),
            Point2::new(1.0, 2.0),
            Point2::new(2.0, 0.5),
        ]];
        let steps = shaped(Style::Steps, &run);
        assert_eq!(
            steps[0],
            [(0.0, 1.0), (1.0, 1.0), (1.0, 2.0), (2.0, 2.0), (2.0, 0.5)]
                .map(|(x, y)| Point2::new(x, y))
        );
        let f = shaped(Style::FSteps, &run);
        assert_eq!(f[0][1], Point2::new(0.0, 2.0));
        let h = shaped(Style::HiSteps, &run);
        assert_eq!(h[0][0], Point2::new(-0.5, 1.0));
        assert_eq!(h[0][5], Point2::new(2.5, 0.5));
        let b = shaped(Style::Boxes, &run);
        assert_eq!(b.len(), 3);
        assert_eq!(b[1][1], Point2::new(0.5, 2.0));
        let fc = shaped(Style::FilledCurves(Some(0.0)), &run);
        assert_eq!(fc[0].first(), fc[0].last());
        assert_eq!(fc[0].len(), 6);
        assert_eq!(fc[0][3], Point2::new(2.0, 0.0));
        let closed = shaped(Style::FilledCurves(None), &run);
        assert_eq!(closed[0].len(), 4);
    }

    #[test]
    fn column_references_become_parameters() {
        assert_eq!(
            columns_to_params("$1*2+sqrt($12)"),
            ("_1*2+sqrt(_12)".to_string(), vec![1, 12])
        );
        assert_eq!(
            columns_to_params("column(3)/mycolumn(2)"),
            ("_3/mycolumn(2)".to_string(), vec![3])
        );
    }
}
