//! The steps of [`Session::draw_plot`]: the data items read (with their x extent), the
//! [`Plot2d`] page set up from the settings, and each item added to it as its series.

use super::{default_title, first_row_width, Item, Source, GNUPLOT_MARK_MM};
use crate::error::{Error, Result};
use crate::expr::Compiled;
use crate::geom::Point2;
use crate::gnuplot::data::{read_columns, Column, DataFile, Every};
use crate::gnuplot::session::Session;
use crate::gnuplot::settings::{Settings, Style};
use crate::gnuplot::shapes::{
    approximated, default_columns, error_bars, runs_2d, shaped, smoothed, split_runs, vectors,
    Smooth,
};
use crate::gnuplot::words::Cursor;
use crate::plot::{CurveStyle, Plot2d, Sampler};
use std::rc::Rc;

/// Runs of points in data coordinates.
type Runs = Vec<Vec<Point2>>;

/// The points [`Session::read_plot_data`] read, one entry per item of each list.
#[derive(Default)]
pub(super) struct PlotData {
    /// A data item's runs (smoothed when asked); `None` for functions.
    pub(super) data: Vec<Option<Runs>>,
    /// Error bars and vectors of the items that have them: a run a point, drawn in the style
    /// given.
    pub(super) bars: Vec<Option<(Runs, CurveStyle)>>,
    /// `with labels`: the points and their texts.
    pub(super) labels: Vec<Option<Vec<(Point2, String)>>>,
    /// The x extent of all the data.
    pub(super) data_x: Option<(f64, f64)>,
}

impl PlotData {
    /// Widens the data's x extent to `x`.
    fn widen_x(&mut self, x: f64) {
        self.data_x = Some(match self.data_x {
            None => (x, x),
            Some((a, b)) => (a.min(x), b.max(x)),
        });
    }
}

/// One item's entries of [`PlotData`].
pub(super) struct ItemPoints {
    pub(super) points: Option<Runs>,
    pub(super) bar: Option<(Runs, CurveStyle)>,
    pub(super) labelled: Option<Vec<(Point2, String)>>,
}

/// What the items of one `plot` command share: its cursor (for errors), the settings, the
/// dummy names and the x and parameter ranges functions are sampled on.
pub(super) struct PlotCommand<'a, 'c> {
    pub(super) c: &'a Cursor<'c>,
    pub(super) s: &'a Settings,
    pub(super) dummy: &'a [String; 2],
    pub(super) x_range: (f64, f64),
    pub(super) t_range: (f64, f64),
}

impl Session {
    /// Reads the points of every item that has them: data files (with their error bars or
    /// vectors), `with labels` points and texts; functions have none yet.
    pub(super) fn read_plot_data(&mut self, c: &Cursor<'_>, items: &[Item]) -> Result<PlotData> {
        let mut read = PlotData::default();
        for item in items {
            let bar_style = matches!(item.style, Some(Style::YErrorBars | Style::XErrorBars));
            let vector_style = item.style == Some(Style::Vectors);
            if item.style == Some(Style::Labels) {
                let (points, texts) = self.label_points(c, item, 2)?;
                for p in &points {
                    read.widen_x(p.x);
                }
                read.labels.push(Some(
                    points.iter().map(|p| p.truncate()).zip(texts).collect(),
                ));
                read.data.push(Some(Vec::new()));
                read.bars.push(None);
                continue;
            }
            read.labels.push(None);
            match &item.source {
                Source::Data {
                    file,
                    using,
                    index,
                    every,
                    ..
                } => {
                    let (runs, bar) = self.read_data_item(c, item, file, using, *index, every)?;
                    let extent = bar.as_ref().map(|b| &b.0);
                    for p in extent.unwrap_or(&runs).iter().flatten() {
                        read.widen_x(p.x);
                    }
                    read.bars.push(bar);
                    read.data.push(Some(runs));
                }
                Source::Functions(_) => {
                    if bar_style || vector_style {
                        return Err(c
                            .error_at(item.at, "error bars and vectors are for data files")
                            .into());
                    }
                    read.data.push(None);
                    read.bars.push(None);
                }
            }
        }
        Ok(read)
    }

    /// A data item's runs (smoothed as `smooth` says) and, for error bars and vectors, those
    /// in their style: the columns of `using` (else the file's default for the style), checked
    /// against what the style needs.
    fn read_data_item(
        &self,
        c: &Cursor<'_>,
        item: &Item,
        file: &DataFile,
        using: &Option<Vec<Column>>,
        index: Option<(usize, usize, usize)>,
        every: &Every,
    ) -> Result<(Runs, Option<(Runs, CurveStyle)>)> {
        let bar_style = matches!(item.style, Some(Style::YErrorBars | Style::XErrorBars));
        let vector_style = item.style == Some(Style::Vectors);
        // acsplines reads its weights from a third column when the file has one.
        let weighted =
            item.smooth == Some(Smooth::ACSplines) && first_row_width(file).is_some_and(|n| n >= 3);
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
        let blocks = read_columns(file, index, every, &cols).map_err(|e| c.placed(item.at, e))?;
        let bar = if bar_style {
            if cols.len() < 3 {
                return Err(c
                    .error_at(item.at, "error bars need using X:Y:D or X:Y:LOW:HIGH")
                    .into());
            }
            let vertical = item.style == Some(Style::YErrorBars);
            let style = CurveStyle::ErrorBars { vertical };
            Some((error_bars(&blocks, vertical), style))
        } else if vector_style {
            if cols.len() < 4 {
                return Err(c.error_at(item.at, "vectors need using X:Y:DX:DY").into());
            }
            Some((vectors(&blocks), CurveStyle::Vectors))
        } else {
            None
        };
        let runs = match item.smooth {
            Some(Smooth::ACSplines) => approximated(&blocks, self.settings.samples.0)
                .map_err(|e| Error::from(c.error_at(item.at, format!("smooth acsplines: {e}"))))?,
            Some(kind) if kind != Smooth::None => {
                smoothed(kind, &runs_2d(&blocks), self.settings.samples.0)
                    .map_err(|e| Error::from(c.error_at(item.at, e)))?
            }
            _ => runs_2d(&blocks),
        };
        Ok((runs, bar))
    }

    /// The [`Plot2d`] page the settings `s` give, before its ranges and items: page, sampler,
    /// key, tics, grid, log axes, aspect and the parameter range `t_range`. Notes that a key
    /// outside the frame keeps trazo's layout.
    pub(super) fn plot_page(&mut self, s: &Settings, t_range: (f64, f64)) -> Plot2d {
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
        let plot = Plot2d::new()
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
        if self.layout.nice_tics {
            plot
        } else {
            // gnuplot's mark size (`trazo plot` keeps its own, tied to its font).
            plot.with_mark_size(GNUPLOT_MARK_MM)
        }
    }

    /// Adds item `number` (`item`, with the points `read` for it) to `plot` as its series:
    /// labels, error bars or vectors as read; a shaped style's lines; data runs; or the
    /// function (polar, parametric or of x) in its curve style — each with the item's colour,
    /// point type, width, dash and point size.
    pub(super) fn add_plot_item(
        &mut self,
        command: &PlotCommand,
        plot: Plot2d,
        number: usize,
        item: &Item,
        read: ItemPoints,
    ) -> Result<Plot2d> {
        let (c, s) = (command.c, command.s);
        let dummy = item.dummy.as_ref().unwrap_or(command.dummy);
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
        if let Some(labelled) = read.labelled {
            return Ok(plot.with_labels(title, labelled));
        }
        if let Some((runs, style)) = read.bar {
            return Ok(look(plot.with_data(title, runs).with_curve_style(style)));
        }
        let default_style = if read.points.is_some() {
            s.data_style
        } else {
            s.function_style
        };
        let style = item.style.unwrap_or(default_style);
        let curve_style = match style {
            Style::Curve(cs) => cs,
            Style::Labels | Style::Pm3d => {
                return Err(c
                    .error_at(item.at, "this style is for splot only in trazo")
                    .into())
            }
            Style::YErrorBars | Style::XErrorBars | Style::Vectors => {
                unreachable!("error-bar and vector items were drawn above")
            }
            _ => {
                // Shaped styles: the points (data, or functions at the sample grid) reshaped
                // into lines.
                let points = match read.points {
                    Some(runs) => runs,
                    None => {
                        let Source::Functions(exprs) = &item.source else {
                            unreachable!("items without points are functions")
                        };
                        let pts = self.function_points(
                            c,
                            exprs,
                            dummy,
                            command.x_range,
                            command.t_range,
                        )?;
                        split_runs(&pts)
                    }
                };
                return Ok(look(
                    plot.with_data(title, shaped(style, &points))
                        .with_curve_style(CurveStyle::Lines),
                ));
            }
        };
        let plot = match (&item.source, read.points) {
            (_, Some(runs)) => plot.with_data(title, runs),
            (Source::Functions(exprs), None) => {
                let names = [dummy[0].as_str()];
                let compiled: Vec<Compiled> = exprs
                    .iter()
                    .map(|(t, at)| self.compile(c, t, *at, &names))
                    .collect::<Result<_>>()?;
                self.with_functions(s, plot, title, &compiled)
            }
            (Source::Data { .. }, None) => unreachable!("data items were read above"),
        };
        Ok(look(plot.with_curve_style(curve_style)))
    }

    /// `plot` with the curve of one or two compiled expressions: `r(t)` in polar mode, `y(x)`,
    /// or `x(t), y(t)`.
    fn with_functions(
        &self,
        s: &Settings,
        plot: Plot2d,
        title: String,
        compiled: &[Compiled],
    ) -> Plot2d {
        // `rand` continues one sequence through the session's samples.
        let eval = |f: &Compiled| {
            let (f, rng) = (f.clone(), Rc::clone(&self.rng));
            move |t: f64| f.eval_with(&[t], &mut rng.borrow_mut())
        };
        match (s.polar, compiled) {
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
    }
}
