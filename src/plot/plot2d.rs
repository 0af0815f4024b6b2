//! [`Plot2d`]: the builder of a 2D plot, and [`PlotDrawing`], what it builds.

mod series;

use series::SeriesOut;

use super::axis::{tick_count, Axis};
use super::frame::{margins, Frame, FrameStyle, KeyEntry, KeyPlace, Labels};
use super::gnuplot_tics::AxisTics;
use super::grid::Grid;
use super::key_outside::{self, KeyOutside};
use super::marks::{arrow_head, error_bar_caps, mark, CurveStyle};
use super::pens::PenBook;
use super::sampler::Sampler;
use crate::drawing::{Color, Drawing, PageSetup, Pen, Polyline};
use crate::error::{Error, Result};
use crate::expr::Context;
use crate::geom::clip::Rect;
use crate::geom::Point2;

/// gnuplot's default `xrange` for function plots.
pub const DEFAULT_X_RANGE: (f64, f64) = (-10.0, 10.0);
/// gnuplot's default `trange` for parametric plots.
pub const DEFAULT_T_RANGE: (f64, f64) = (-5.0, 5.0);

/// How the data window is shaped on the page.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Aspect {
    /// The frame fills the page inside the margins and the decoration (gnuplot's default).
    #[default]
    Fill,
    /// One data unit is as long across as up: the listings' window logic (a 4:3 screen around
    /// the data box at equal scale) generalised to the page, the frame centred in the space.
    Equal,
}

type Function = Box<dyn Fn(f64) -> f64>;

/// What one curve of the plot draws.
enum Curve {
    /// `y = f(x)` over the x range.
    Function(Function),
    /// `x = f(t)`, `y = g(t)` over the t range.
    Parametric(Function, Function),
    /// Data points in runs (a run is drawn as one line; the runs are separate).
    Data(Vec<Vec<Point2>>),
    /// Text centred at points (gnuplot's `with labels`), in the text's colour.
    Labels(Vec<(Point2, String)>),
}

struct Series {
    title: String,
    curve: Curve,
    style: CurveStyle,
    /// Its colour (default: gnuplot's linetype of its number).
    color: Option<Color>,
    /// Its point type (default: its number).
    point_type: Option<usize>,
    /// Its pen width as a multiple of the default line's (gnuplot's `lw`).
    width: f64,
    /// Its dash pattern in mm (empty: solid).
    dash: Vec<f64>,
    /// Its marks' size as a multiple of the default (gnuplot's `ps`).
    point_size: f64,
}

impl Series {
    fn new(title: impl Into<String>, curve: Curve, style: CurveStyle) -> Self {
        Self {
            title: title.into(),
            curve,
            style,
            color: None,
            point_type: None,
            width: 1.0,
            dash: Vec::new(),
            point_size: 1.0,
        }
    }

    fn point(&self, t: f64) -> Point2 {
        match &self.curve {
            Curve::Function(f) => Point2::new(t, f(t)),
            Curve::Parametric(fx, fy) => Point2::new(fx(t), fy(t)),
            Curve::Data(_) | Curve::Labels(_) => Point2::new(f64::NAN, f64::NAN),
        }
    }
}

/// A 2D plot in the manner of gnuplot's `plot`: functions `y = f(x)` and parametric curves,
/// a frame with tics and labels, zero axes, a title and a key, built into a [`Drawing`].
///
/// Layers, in order: `frame` (border and tics), `axes` (the zero axes), one `curve N: title`
/// layer per curve (pens 2, 3, … in gnuplot's colours, the key's sample line included) and
/// `text` (every label, as Hershey stroke polylines). Curves are broken at undefined points and
/// poles and refined on the page (see [`Sampler`]), then clipped exactly to the frame.
///
/// ```
/// use trazo::expr::Context;
/// use trazo::plot::Plot2d;
/// let ctx = Context::new();
/// let plot = Plot2d::new()
///     .with_expression(&ctx, "sin(x)")?
///     .with_x_range(-6.0, 6.0)
///     .with_title("y = sin x")
///     .build()?;
/// assert_eq!(plot.frame.y.ticks.first(), Some(&-1.0));
/// assert!(plot.drawing.layer("curve 1: sin(x)").is_some());
/// # Ok::<(), trazo::Error>(())
/// ```
pub struct Plot2d {
    series: Vec<Series>,
    x_range: Option<(f64, f64)>,
    y_range: Option<(f64, f64)>,
    t_range: (f64, f64),
    sampler: Sampler,
    title: Option<String>,
    x_label: Option<String>,
    y_label: Option<String>,
    key: bool,
    key_place: KeyPlace,
    key_outside: Option<KeyOutside>,
    /// gnuplot's key layout for the key inside the frame (`None`: trazo's own).
    key_layout: Option<super::KeyLayout>,
    error_bar_size: f64,
    zero_axes: bool,
    page: PageSetup,
    aspect: Aspect,
    style: FrameStyle,
    tics: [AxisTics; 2],
    border: u32,
    grid: Grid,
    log: [Option<f64>; 2],
    gnuplot_tics: bool,
    /// The width of a point mark at point size 1, mm (`None`: 0.45 of the font size).
    mark_size: Option<f64>,
}

impl Default for Plot2d {
    fn default() -> Self {
        Self::new()
    }
}

impl std::fmt::Debug for Plot2d {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let titles: Vec<&str> = self.series.iter().map(|s| s.title.as_str()).collect();
        f.debug_struct("Plot2d")
            .field("series", &titles)
            .field("x_range", &self.x_range)
            .field("y_range", &self.y_range)
            .field("t_range", &self.t_range)
            .field("sampler", &self.sampler)
            .field("page", &self.page)
            .field("aspect", &self.aspect)
            .finish_non_exhaustive()
    }
}

/// A built plot: the drawing and the frame it was laid out in (for mapping page points back to
/// data).
#[derive(Debug, Clone)]
pub struct PlotDrawing {
    /// The finished drawing.
    pub drawing: Drawing,
    /// The frame: its page rectangle and the axes' ranges and ticks.
    pub frame: Frame,
}

impl Plot2d {
    /// An empty plot: x in [−10, 10], t in [−5, 5], y autoscaled, 100 samples, key and zero
    /// axes on, A4 portrait with 10 mm margins, [`Aspect::Fill`].
    pub fn new() -> Self {
        Self {
            series: Vec::new(),
            x_range: None,
            y_range: None,
            t_range: DEFAULT_T_RANGE,
            sampler: Sampler::default(),
            title: None,
            x_label: None,
            y_label: None,
            key: true,
            key_place: KeyPlace::default(),
            key_outside: None,
            key_layout: None,
            error_bar_size: 1.0,
            zero_axes: true,
            page: PageSetup::default(),
            aspect: Aspect::Fill,
            style: FrameStyle::default(),
            tics: Default::default(),
            border: 15,
            grid: Grid::default(),
            log: [None; 2],
            gnuplot_tics: false,
            mark_size: None,
        }
    }

    /// Point marks `mm` wide at point size 1 (default 0.45 of the font size).
    #[must_use]
    pub fn with_mark_size(mut self, mm: f64) -> Self {
        self.mark_size = Some(mm);
        self
    }

    /// With gnuplot 5.4's automatic tics and autoscaling on linear axes ([`Axis::gnuplot`])
    /// instead of 1–2–5 ticks for the frame's size (default off).
    #[must_use]
    pub fn with_gnuplot_tics(mut self, on: bool) -> Self {
        self.gnuplot_tics = on;
        self
    }

    /// The axis `k` (0 x, 1 y) of `fixed` or `data`: gnuplot's when asked, else `max_ticks`
    /// 1–2–5 ticks; log axes as their base says.
    fn axis(
        &self,
        k: usize,
        fixed: Option<(f64, f64)>,
        data: (f64, f64),
        max_ticks: usize,
    ) -> Result<Axis> {
        let what = ["x range", "y range"][k];
        match self.log[k] {
            None if self.gnuplot_tics => Axis::gnuplot(what, fixed, data),
            log => Axis::new_scaled(what, fixed, data, max_ticks, log),
        }
    }

    /// With gnuplot's `set grid`: dashed grey lines at the tics it names, behind the curves or
    /// in front of them, in the layer `grid`.
    #[must_use]
    pub fn with_grid(mut self, grid: Grid) -> Self {
        self.grid = grid;
        self
    }

    /// With a logarithmic x (`axis` 0) or y (1) axis of `base` (gnuplot's `set logscale`):
    /// ticks at powers of the base with minor ticks between, functions of a log x sampled
    /// evenly in its logarithm, values that are not positive undefined on a log axis.
    #[must_use]
    pub fn with_log(mut self, axis: usize, base: Option<f64>) -> Self {
        if let Some(slot) = self.log.get_mut(axis) {
            *slot = base.filter(|b| *b > 1.0 && b.is_finite());
        }
        self
    }

    /// The point of series `s` at parameter `t` (the logarithm of x for a function on a log
    /// x axis), undefined where a log axis has no place for it.
    fn at(&self, s: &Series, t: f64) -> Point2 {
        let t = match (&s.curve, self.log[0]) {
            (Curve::Function(_), Some(b)) => b.powf(t),
            _ => t,
        };
        self.on_axes(s.point(t))
    }

    /// `p`, or the undefined point when a coordinate on a log axis is not positive.
    fn on_axes(&self, p: Point2) -> Point2 {
        let bad = |v: f64, log: Option<f64>| log.is_some() && (v.is_nan() || v <= 0.0);
        if bad(p.x, self.log[0]) || bad(p.y, self.log[1]) {
            Point2::new(f64::NAN, f64::NAN)
        } else {
            p
        }
    }

    /// With gnuplot's tic settings for x (`axis` 0) or y (1): off, a series, a list,
    /// `nomirror`. Automatic tics stay this plot's 1–2–5 ones.
    #[must_use]
    pub fn with_tics(mut self, axis: usize, tics: AxisTics) -> Self {
        if let Some(slot) = self.tics.get_mut(axis) {
            *slot = tics;
        }
        self
    }

    /// With gnuplot's `set border` bits (1 bottom, 2 left, 4 top, 8 right; default 15, the
    /// whole frame). The tics stay where they are.
    #[must_use]
    pub fn with_border(mut self, border: u32) -> Self {
        self.border = border;
        self
    }

    /// Adds the curve `y = f(x)`, named `title` in the key.
    #[must_use]
    pub fn with_function(
        mut self,
        title: impl Into<String>,
        f: impl Fn(f64) -> f64 + 'static,
    ) -> Self {
        self.series.push(Series::new(
            title,
            Curve::Function(Box::new(f)),
            CurveStyle::Lines,
        ));
        self
    }

    /// Adds the parametric curve `x = fx(t)`, `y = fy(t)`, named `title` in the key.
    #[must_use]
    pub fn with_parametric(
        mut self,
        title: impl Into<String>,
        fx: impl Fn(f64) -> f64 + 'static,
        fy: impl Fn(f64) -> f64 + 'static,
    ) -> Self {
        self.series.push(Series::new(
            title,
            Curve::Parametric(Box::new(fx), Box::new(fy)),
            CurveStyle::Lines,
        ));
        self
    }

    /// Adds data points, named `title` in the key: each run is one line (a blank line in a
    /// data file starts a new run). Non-finite points are left out.
    #[must_use]
    pub fn with_data(mut self, title: impl Into<String>, runs: Vec<Vec<Point2>>) -> Self {
        let runs = runs
            .into_iter()
            .map(|r| r.into_iter().filter(|p| p.is_finite()).collect::<Vec<_>>())
            .filter(|r| !r.is_empty())
            .collect();
        self.series
            .push(Series::new(title, Curve::Data(runs), CurveStyle::Points));
        self
    }

    /// Adds labels, named `title` in the key (without a sample): each text centred at its
    /// point, in the text's pen (gnuplot's `with labels`). Non-finite points are left out.
    #[must_use]
    pub fn with_labels(mut self, title: impl Into<String>, labels: Vec<(Point2, String)>) -> Self {
        let labels = labels.into_iter().filter(|l| l.0.is_finite()).collect();
        self.series.push(Series::new(
            title,
            Curve::Labels(labels),
            CurveStyle::Points,
        ));
        self
    }

    /// Draws the curve added last in `color` (default: gnuplot's linetype colour of its
    /// number, [`linetype_color`]). Pens are numbered by colour ([`PenBook`]).
    #[must_use]
    pub fn with_curve_color(mut self, color: Color) -> Self {
        if let Some(s) = self.series.last_mut() {
            s.color = Some(color);
        }
        self
    }

    /// Marks the points of the curve added last with point type `kind` (default: its number;
    /// [`mark`]).
    #[must_use]
    pub fn with_point_type(mut self, kind: usize) -> Self {
        if let Some(s) = self.series.last_mut() {
            s.point_type = Some(kind);
        }
        self
    }

    /// Draws the curve added last with a pen `factor` times as wide as the default line
    /// (0.35 mm; gnuplot's `lw`).
    #[must_use]
    pub fn with_line_width(mut self, factor: f64) -> Self {
        if let Some(s) = self.series.last_mut() {
            s.width = factor;
        }
        self
    }

    /// Draws the lines of the curve added last dashed: `pattern` in mm (dash, gap, …; empty:
    /// solid). Its marks stay solid (a layer of their own).
    #[must_use]
    pub fn with_dash(mut self, pattern: Vec<f64>) -> Self {
        if let Some(s) = self.series.last_mut() {
            s.dash = pattern;
        }
        self
    }

    /// Draws the marks of the curve added last `factor` times the default size (gnuplot's
    /// `ps`).
    #[must_use]
    pub fn with_point_size(mut self, factor: f64) -> Self {
        if let Some(s) = self.series.last_mut() {
            s.point_size = factor;
        }
        self
    }

    /// Draws the curve added last in `style` (functions default to lines, data to points).
    #[must_use]
    pub fn with_curve_style(mut self, style: CurveStyle) -> Self {
        if let Some(s) = self.series.last_mut() {
            s.style = style;
        }
        self
    }

    /// Adds `y = text` (an expression in `x`, gnuplot syntax, compiled in `ctx`), titled with
    /// its text as gnuplot does.
    ///
    /// # Errors
    /// [`Error::Expression`] with the column of the problem.
    pub fn with_expression(self, ctx: &Context, text: &str) -> Result<Self> {
        let f = ctx.compile(text, &["x"])?;
        Ok(self.with_function(text.trim(), move |x| f.eval(&[x])))
    }

    /// Adds `x = fx`, `y = fy` (expressions in `t`), titled `fx, fy`.
    ///
    /// # Errors
    /// [`Error::Expression`] with the column of the problem in the expression that has it.
    pub fn with_parametric_expressions(self, ctx: &Context, fx: &str, fy: &str) -> Result<Self> {
        let cx = ctx.compile(fx, &["t"])?;
        let cy = ctx.compile(fy, &["t"])?;
        let title = format!("{}, {}", fx.trim(), fy.trim());
        Ok(self.with_parametric(title, move |t| cx.eval(&[t]), move |t| cy.eval(&[t])))
    }

    /// With a fixed x range (function plots sample it; default [−10, 10]). `min > max` reverses
    /// the axis.
    #[must_use]
    pub fn with_x_range(mut self, min: f64, max: f64) -> Self {
        self.x_range = Some((min, max));
        self
    }

    /// With a fixed y range instead of autoscaling.
    #[must_use]
    pub fn with_y_range(mut self, min: f64, max: f64) -> Self {
        self.y_range = Some((min, max));
        self
    }

    /// With the parameter range of parametric curves (default [−5, 5]).
    #[must_use]
    pub fn with_t_range(mut self, min: f64, max: f64) -> Self {
        self.t_range = (min, max);
        self
    }

    /// With `samples` grid points a curve (gnuplot's `set samples`; default 100).
    #[must_use]
    pub fn with_samples(mut self, samples: usize) -> Self {
        self.sampler.samples = samples;
        self
    }

    /// With sampling settings (grid, refinement tolerance in mm, depth).
    #[must_use]
    pub fn with_sampler(mut self, sampler: Sampler) -> Self {
        self.sampler = sampler;
        self
    }

    /// With a title above the frame.
    #[must_use]
    pub fn with_title(mut self, title: impl Into<String>) -> Self {
        self.title = Some(title.into());
        self
    }

    /// With a label under the x axis.
    #[must_use]
    pub fn with_x_label(mut self, label: impl Into<String>) -> Self {
        self.x_label = Some(label.into());
        self
    }

    /// With a label left of the y axis, turned a quarter turn.
    #[must_use]
    pub fn with_y_label(mut self, label: impl Into<String>) -> Self {
        self.y_label = Some(label.into());
        self
    }

    /// With or without the key (default with).
    #[must_use]
    pub fn with_key(mut self, key: bool) -> Self {
        self.key = key;
        self
    }

    /// With the key in another corner of the frame, or boxed (default: top right, no box).
    #[must_use]
    pub fn with_key_place(mut self, place: KeyPlace) -> Self {
        self.key_place = place;
        self
    }

    /// With the key inside the frame laid out as gnuplot's (its character units, `at`,
    /// `title`, `samplen`, `spacing`, `width`, `reverse`, `Left`, `box`); `None` (default):
    /// trazo's own key at [`Plot2d::with_key_place`].
    #[must_use]
    pub fn with_key_layout(mut self, layout: Option<super::KeyLayout>) -> Self {
        self.key_layout = layout;
        self
    }

    /// With the key outside the frame (gnuplot's `set key below|outside`), the frame shrunk
    /// to make room; `None` (default): inside, at [`Plot2d::with_key_place`].
    #[must_use]
    pub fn with_key_outside(mut self, place: Option<KeyOutside>) -> Self {
        self.key_outside = place;
        self
    }

    /// With error-bar caps `size` tics long (gnuplot's `set errorbars SIZE`; default 1, 0 for
    /// none).
    #[must_use]
    pub fn with_error_bar_size(mut self, size: f64) -> Self {
        self.error_bar_size = size;
        self
    }

    /// The key's titles (curves with an empty title have no entry).
    fn key_titles(&self) -> Vec<&str> {
        self.series
            .iter()
            .map(|s| s.title.as_str())
            .filter(|t| !t.is_empty())
            .collect()
    }

    /// With or without the zero axes (default with).
    #[must_use]
    pub fn with_zero_axes(mut self, zero_axes: bool) -> Self {
        self.zero_axes = zero_axes;
        self
    }

    /// With a page, orientation and margin.
    #[must_use]
    pub fn with_page(mut self, page: PageSetup) -> Self {
        self.page = page;
        self
    }

    /// With an aspect rule.
    #[must_use]
    pub fn with_aspect(mut self, aspect: Aspect) -> Self {
        self.aspect = aspect;
        self
    }

    /// With decoration sizes.
    #[must_use]
    pub fn with_style(mut self, style: FrameStyle) -> Self {
        self.style = style;
        self
    }

    /// The parameter range of a series: x for functions, t for parametric curves.
    fn parameter_range(&self, s: &Series) -> (f64, f64) {
        match s.curve {
            Curve::Function(_) => {
                let (a, b) = self.x_range.unwrap_or(DEFAULT_X_RANGE);
                match self.log[0] {
                    // Checked positive by `check_log_ranges`.
                    Some(base) => (a.ln() / base.ln(), b.ln() / base.ln()),
                    None => (a, b),
                }
            }
            Curve::Parametric(..) => self.t_range,
            Curve::Data(_) | Curve::Labels(_) => (0.0, 1.0),
        }
    }

    /// The data extent to autoscale from: `(x, y)` ranges.
    fn data_extent(&self) -> Result<((f64, f64), (f64, f64))> {
        self.check_log_ranges()?;
        let mut bounds: Option<(Point2, Point2)> = None;
        for s in &self.series {
            let (t0, t1) = self.parameter_range(s);
            let b = match &s.curve {
                Curve::Labels(labels) => self.extent_on_axes(labels.iter().map(|l| l.0)),
                Curve::Data(runs) => self.extent_on_axes(runs.iter().flatten().copied()),
                _ => self.sampler.data_bounds(&|t| self.at(s, t), t0, t1)?,
            };
            if let Some((lo, hi)) = b {
                bounds = Some(match bounds {
                    None => (lo, hi),
                    Some((a, b)) => (a.min(lo), b.max(hi)),
                });
            }
        }
        let needs_data = self.y_range.is_none() || self.x_range.is_none();
        match bounds {
            Some((lo, hi)) => Ok(((lo.x, hi.x), (lo.y, hi.y))),
            None if needs_data && !self.series.is_empty() => Err(Error::invalid(
                "plot",
                "all points undefined: no curve has a finite value in its range; give the ranges explicitly",
            )),
            None => Ok(((-1.0, 1.0), (-1.0, 1.0))),
        }
    }

    /// The extent of data points on the axes (in the logarithms of log axes), the points
    /// undefined there left out.
    fn extent_on_axes(&self, points: impl Iterator<Item = Point2>) -> Option<(Point2, Point2)> {
        points
            .map(|p| self.on_axes(p))
            .filter(|p| p.is_finite())
            .fold(None, |acc, p| match acc {
                None => Some((p, p)),
                Some((lo, hi)) => Some((lo.min(p), hi.max(p))),
            })
    }

    /// gnuplot's `logscaled axis must have positive range` for a fixed range on a log axis
    /// with an end that is not positive.
    fn check_log_ranges(&self) -> Result<()> {
        let functions = self
            .series
            .iter()
            .any(|s| matches!(s.curve, Curve::Function(_)));
        let x_range = self.x_range.or(functions.then_some(DEFAULT_X_RANGE));
        for (k, range) in [x_range, self.y_range].into_iter().enumerate() {
            if let (Some(_), Some((a, b))) = (self.log[k], range) {
                if !(a > 0.0 && b > 0.0) {
                    let what = ["x range", "y range"][k];
                    return Err(Error::invalid(
                        what,
                        format!("[{a}:{b}]: logscaled axis must have positive range"),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Lays out the frame: axes from the data, space for the labels, the aspect rule.
    fn layout(&self, labels: &Labels<'_>) -> Result<Frame> {
        self.page.validate()?;
        let ((x0, x1), y_data) = self.data_extent()?;
        let x_fixed = match (
            self.x_range,
            self.series
                .iter()
                .all(|s| matches!(s.curve, Curve::Function(_))),
        ) {
            (Some(r), _) => Some(r),
            (None, true) => Some(DEFAULT_X_RANGE),
            (None, false) => None,
        };
        let st = &self.style;
        let (w, h) = self.page.dimensions();
        let m = self.page.margin;
        let (mut area_lo, mut area_hi) = (Point2::new(m, m), Point2::new(w - m, h - m));
        // A key outside the frame takes its room from the plot area first.
        if let (true, Some(place)) = (self.key, self.key_outside) {
            let titles = self.key_titles();
            let (bottom, right) = key_outside::room(place, st, &titles, area_hi.x - area_lo.x);
            area_lo.y += bottom;
            area_hi.x -= right;
        }
        let mut probe = self.axis(0, x_fixed, (x0, x1), 2)?;
        // The looks take space (turned or outward labels): the margins see them.
        probe.look = self.tics[0].look;
        let (_, bottom, _, top) = margins(st, labels, &probe, &probe);
        let height = (area_hi.y - area_lo.y - bottom - top).max(1.0);
        let y = self.axis(
            1,
            self.y_range,
            y_data,
            tick_count(height, st.y_tic_spacing),
        )?;
        let mut y = y;
        y.look = self.tics[1].look;
        let (left, ..) = margins(st, labels, &probe, &y);
        let first_width = (area_hi.x - area_lo.x - left - 0.5 * st.font_size).max(1.0);
        let mut x = self.axis(
            0,
            x_fixed,
            (x0, x1),
            tick_count(first_width, st.x_tic_spacing),
        )?;
        x.look = self.tics[0].look;
        let (_, _, right, _) = margins(st, labels, &x, &y);
        let width = (area_hi.x - area_lo.x - left - right).max(1.0);
        let mut x = self.axis(0, x_fixed, (x0, x1), tick_count(width, st.x_tic_spacing))?;
        x.look = self.tics[0].look;
        let mut bottom = bottom;
        if x.look.rotate != 0.0 {
            // Turned labels are as tall as the widest is long: the final ones decide.
            bottom = bottom.max(margins(st, labels, &x, &y).1);
        }
        let mut lo = Point2::new(area_lo.x + left, area_lo.y + bottom);
        let mut hi = Point2::new(area_hi.x - right, area_hi.y - top);
        if self.aspect == Aspect::Equal {
            let span = Point2::new((x.max - x.min).abs(), (y.max - y.min).abs());
            let scale = (width / span.x).min(height / span.y);
            let size = span * scale;
            let centre = (lo + hi) * 0.5;
            lo = centre - size * 0.5;
            hi = centre + size * 0.5;
            x.retick(tick_count(size.x, st.x_tic_spacing));
            y.retick(tick_count(size.y, st.y_tic_spacing));
        }
        x.apply_tics(&self.tics[0]);
        y.apply_tics(&self.tics[1]);
        Ok(Frame {
            rect: Rect::new(lo, hi)?,
            x,
            y,
        })
    }

    /// Builds the plot.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a bad page, sample count, tolerance or range, or when every point
    /// is undefined and a range has to be autoscaled.
    pub fn build(&self) -> Result<PlotDrawing> {
        let labels = Labels {
            title: self.title.as_deref(),
            x_label: self.x_label.as_deref(),
            y_label: self.y_label.as_deref(),
        };
        let frame = self.layout(&labels)?;
        let mut drawing = Drawing::for_page(&self.page);
        let deco = frame.decorate(&self.style, &labels, self.zero_axes, self.border)?;
        let mut grid = self.grid.layer();
        grid.polylines
            .extend(frame.grid_lines(&self.grid).into_iter().map(Polyline::open));
        if !self.grid.front {
            drawing.layers.push(grid.clone());
        }
        let border = drawing.layer_mut("frame", thin(0.25));
        border
            .polylines
            .extend(deco.border.into_iter().map(Polyline::open));
        let axes = drawing.layer_mut("axes", thin(0.18));
        axes.polylines
            .extend(deco.axes.into_iter().map(Polyline::open));
        let mut text = deco.text;
        let key = self.key_entries(&frame, &mut drawing, &mut text)?;
        let mut pens = PenBook::default();
        let mut key_slot = 0;
        for (i, s) in self.series.iter().enumerate() {
            // A curve with an empty title has no key entry (gnuplot's `notitle`).
            let entry = if s.title.is_empty() {
                None
            } else {
                key_slot += 1;
                key.get(key_slot - 1)
            };
            let mut out = SeriesOut {
                drawing: &mut drawing,
                text: &mut text,
                pens: &mut pens,
            };
            self.draw_series(i, s, &frame, entry, &mut out)?;
        }
        if self.grid.front {
            drawing.layers.push(grid);
        }
        let layer = drawing.layer_mut("text", thin(0.25));
        layer.polylines.extend(text.into_iter().map(Polyline::open));
        drawing.layers.retain(|l| !l.is_empty());
        Ok(PlotDrawing { drawing, frame })
    }

    /// The key's entries (label strokes and sample line of each titled curve, in order): laid
    /// out outside the frame, as gnuplot's `set key` layout says, or at the key place. Its box
    /// and gnuplot key lines go on the frame layer, a gnuplot key title into `text`.
    fn key_entries(
        &self,
        frame: &Frame,
        drawing: &mut Drawing,
        text: &mut Vec<Vec<Point2>>,
    ) -> Result<Vec<KeyEntry>> {
        let titles: Vec<&str> = self
            .series
            .iter()
            .map(|s| s.title.as_str())
            .filter(|t| !t.is_empty())
            .collect();
        let (key, key_box) = if let (true, Some(place)) = (self.key, self.key_outside) {
            let (w, _) = self.page.dimensions();
            let m = self.page.margin;
            let (_, right) = key_outside::room(place, &self.style, &titles, w - 2.0 * m);
            let r = &frame.rect;
            key_outside::layout(
                place,
                &self.style,
                &titles,
                (r.min.x, r.max.x, r.max.y, w - 2.0 * m),
                (m, w - m - right + self.style.gap()),
                self.key_place.boxed,
            )?
        } else if let (true, Some(layout)) = (self.key, &self.key_layout) {
            let page = self.page.dimensions();
            let (entries, lines, title) =
                super::gnuplot_key::key_2d(&self.style, frame, &titles, layout, page)?;
            text.extend(title);
            let mut lines = lines.into_iter();
            let outline = lines.next();
            drawing
                .layer_mut("frame", thin(0.25))
                .polylines
                .extend(lines.map(Polyline::open));
            (entries, outline)
        } else if self.key {
            frame.key_at(&self.style, &titles, self.key_place)?
        } else {
            (Vec::new(), None)
        };
        if let Some(b) = key_box {
            drawing
                .layer_mut("frame", thin(0.25))
                .polylines
                .push(Polyline::open(b));
        }
        Ok(key)
    }

    /// One error bar (`run`: the point, the low and the high end, on the page): the bar and
    /// its caps clipped to the frame, the point's mark (type `kind`) when inside it.
    fn draw_error_bar(
        &self,
        run: &[Point2],
        kind: usize,
        mark_size: f64,
        rect: &Rect,
        out: &mut Vec<Polyline>,
    ) {
        let [point, low, high] = run else {
            return;
        };
        let caps = error_bar_caps(*low, *high, self.error_bar_size * self.style.tic_length);
        for seg in std::iter::once(vec![*low, *high]).chain(caps) {
            if let Some((a, b)) = crate::geom::clip::clip_segment(seg[0], seg[1], rect) {
                out.push(Polyline::open(vec![a, b]));
            }
        }
        if rect.contains(*point) {
            out.extend(
                mark(kind, *point, mark_size)
                    .into_iter()
                    .map(Polyline::open),
            );
        }
    }

    /// An arrow from `tail` to `tip` (page points): the shaft clipped to the frame, gnuplot's
    /// default head when the tip is inside it.
    fn draw_arrow(&self, tail: Point2, tip: Point2, rect: &Rect, out: &mut Vec<Polyline>) {
        if let Some((a, b)) = crate::geom::clip::clip_segment(tail, tip, rect) {
            out.push(Polyline::open(vec![a, b]));
        }
        if rect.contains(tip) {
            out.extend(arrow_head(tail, tip, self.style.tic_length).map(Polyline::open));
        }
    }

    /// The curve at exactly the sample grid (`samples` points from `t0` to `t1`, as gnuplot
    /// marks them), on the page, in runs broken at undefined points.
    fn grid_runs(
        &self,
        s: &Series,
        t0: f64,
        t1: f64,
        to_page: &dyn Fn(Point2) -> Point2,
    ) -> Result<Vec<Vec<Point2>>> {
        self.sampler.validate(t0, t1)?;
        let n = self.sampler.samples;
        let step = (t1 - t0) / (n - 1) as f64;
        let mut runs = vec![Vec::new()];
        for k in 0..n {
            let p = self.at(s, t0 + k as f64 * step);
            if p.is_finite() {
                if let Some(run) = runs.last_mut() {
                    run.push(to_page(p));
                }
            } else if runs.last().is_some_and(|r| !r.is_empty()) {
                runs.push(Vec::new());
            }
        }
        runs.retain(|r| !r.is_empty());
        Ok(runs)
    }
}

/// A black pen `width` mm wide, pen 1: the frame's, axes' and text's.
fn thin(width: f64) -> Pen {
    Pen {
        number: 1,
        color: Color::BLACK,
        width,
    }
}
