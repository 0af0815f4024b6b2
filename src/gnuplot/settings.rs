//! [`Settings`]: what `set`, `unset` and `show` change and report, and those three commands.
//!
//! Options that only change decoration trazo does not draw yet (`set style`, margins, …) are accepted with a note on standard error, never silently; an option
//! gnuplot does not have is an error at its word.

mod set_options;

use super::session::Session;
use super::words::Cursor;
use crate::error::Result;
use crate::expr::format_g;
use crate::plot::{AxisTics, CurveStyle, KeyPlace, MAX_SAMPLES};
use crate::surface::{ContourPlace, GnuplotView, Levels, ViewEqual};

/// An axis range; `None` is autoscaled (`*`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Range {
    /// Lower end.
    pub min: Option<f64>,
    /// Upper end.
    pub max: Option<f64>,
}

impl Range {
    /// A fixed range.
    pub fn fixed(min: f64, max: f64) -> Self {
        Self {
            min: Some(min),
            max: Some(max),
        }
    }

    /// Both ends, when both are fixed.
    pub fn both(&self) -> Option<(f64, f64)> {
        Some((self.min?, self.max?))
    }

    /// This range with the ends `other` fixes replacing ours.
    pub fn overlay(&self, other: &Range) -> Range {
        Range {
            min: other.min.or(self.min),
            max: other.max.or(self.max),
        }
    }
}

/// Plot styles (`with …`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Style {
    /// A style the 2D plot draws itself.
    Curve(CurveStyle),
    /// `steps`: horizontal then vertical.
    Steps,
    /// `fsteps`: vertical then horizontal.
    FSteps,
    /// `histeps`: steps centred on the points.
    HiSteps,
    /// `boxes`: a box from y = 0 to each point, as wide as the spacing.
    Boxes,
    /// `filledcurves`: the curve closed on itself (`None`, gnuplot's default) or down to the
    /// line y = value, drawn as its outline.
    FilledCurves(Option<f64>),
    /// `yerrorbars` (`errorbars`): x:y:dy or x:y:ylow:yhigh, a bar and a mark at each point.
    YErrorBars,
    /// `xerrorbars`: x:y:dx or x:y:xlow:xhigh.
    XErrorBars,
    /// `labels`: the text of the last `using` column at each point (contour labels of a
    /// `splot` function: not drawn, with a note).
    Labels,
    /// `vectors`: x:y:dx:dy (splot: x:y:z:dx:dy:dz), an arrow from each point.
    Vectors,
    /// `pm3d`: drawn as the surface's iso lines, with a note.
    Pm3d,
}

/// The style a `with` word names (gnuplot's abbreviations: `l`, `p`, `lp`, `linesp`, `i`, `d`).
pub fn style_from_word(word: &str) -> Option<Style> {
    use super::words::abbreviates as ab;
    let curve = |c| Some(Style::Curve(c));
    if ab(word, "l$ines") {
        curve(CurveStyle::Lines)
    } else if ab(word, "linesp$oints") || word == "lp" {
        curve(CurveStyle::LinesPoints)
    } else if ab(word, "p$oints") {
        curve(CurveStyle::Points)
    } else if ab(word, "i$mpulses") {
        curve(CurveStyle::Impulses)
    } else if ab(word, "d$ots") {
        curve(CurveStyle::Dots)
    } else if ab(word, "st$eps") {
        Some(Style::Steps)
    } else if ab(word, "fs$teps") {
        Some(Style::FSteps)
    } else if ab(word, "his$teps") {
        Some(Style::HiSteps)
    } else if ab(word, "b$oxes") {
        Some(Style::Boxes)
    } else if ab(word, "filledc$urves") {
        Some(Style::FilledCurves(None))
    } else if ab(word, "yerrorb$ars") || ab(word, "e$rrorbars") {
        Some(Style::YErrorBars)
    } else if ab(word, "xerrorb$ars") {
        Some(Style::XErrorBars)
    } else if ab(word, "vec$tors") {
        Some(Style::Vectors)
    } else if ab(word, "lab$els") {
        Some(Style::Labels)
    } else if word == "pm3d" {
        Some(Style::Pm3d)
    } else {
        None
    }
}

/// gnuplot's settings that `reset` restores (the terminal and output are not among them).
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// `set samples` (curves; along iso lines of surfaces without hidden3d).
    pub samples: (usize, usize),
    /// `set isosamples`.
    pub isosamples: (usize, usize),
    /// `set xrange`.
    pub xrange: Range,
    /// `set yrange`.
    pub yrange: Range,
    /// `set zrange`.
    pub zrange: Range,
    /// `set trange` (parametric and polar curves), default −5:5.
    pub trange: Range,
    /// `set urange`, default −5:5.
    pub urange: Range,
    /// `set vrange`, default −5:5.
    pub vrange: Range,
    /// `set title`.
    pub title: Option<String>,
    /// `set xlabel`.
    pub xlabel: Option<String>,
    /// `offset x, y` of `set xlabel`, `ylabel`, `zlabel` (characters).
    pub axis_label_offsets: [(f64, f64); 3],
    /// `set ylabel`.
    pub ylabel: Option<String>,
    /// `set zlabel`.
    pub zlabel: Option<String>,
    /// `set key` / `unset key`.
    pub key: bool,
    /// `set key left|right top|bottom box|nobox`.
    pub key_place: KeyPlace,
    /// `set key below|bmargin|under [horizontal]` or `outside|rmargin` (2D plots).
    pub key_outside: Option<crate::plot::KeyOutside>,
    /// `set key at|title|samplen|spacing|width|reverse|Left` (3D pages, `key_place.rs`).
    pub key_layout: crate::surface::KeyLayout,
    /// `set errorbars SIZE|small|large`: the caps' length in tics (default 1, `small` 0).
    pub errorbar_size: f64,
    /// `set zeroaxis` (both zero axes of a 2D plot).
    pub zero_axes: bool,
    /// `set size ratio -1`: one unit as long on x as on y.
    pub equal_axes: bool,
    /// `set parametric`.
    pub parametric: bool,
    /// `set polar`.
    pub polar: bool,
    /// `set hidden3d`.
    pub hidden3d: bool,
    /// `set hidden3d bentover` (gnuplot's default): the diagonal of a cell whose two triangles
    /// show different sides is drawn; `nobentover` leaves it out.
    pub bentover: bool,
    /// `set surface` / `unset surface`.
    pub surface: bool,
    /// `set contour base|surface|both`.
    pub contour: Option<ContourPlace>,
    /// `set cntrparam levels …`.
    pub levels: Levels,
    /// `set cntrparam bspline|cubicspline` (smoothed base contours) or `linear`.
    pub smooth_contours: bool,
    /// `set view`.
    pub view: GnuplotView,
    /// `set view equal xy|xyz` (`noequal`: [`ViewEqual::Off`]).
    pub view_equal: ViewEqual,
    /// `set border N` (`unset border`: 0).
    pub border: u32,
    /// `set xtics`, `set ytics`, `set ztics` (x, y, z).
    pub tics: [AxisTics; 3],
    /// `set view map`: gnuplot's map view (scale 1.3 times `set view map scale`).
    pub view_map: bool,
    /// `set ticslevel` / `set xyplane relative`.
    pub ticslevel: f64,
    /// `set dummy`: the variables of curves and surfaces.
    pub dummy: [String; 2],
    /// `set zero`.
    pub zero: f64,
    /// `set style function`.
    pub function_style: Style,
    /// `set style data`.
    pub data_style: Style,
    /// `set table ["file"]`: `Some(None)` prints to standard output.
    pub table: Option<Option<String>>,
    /// `set grid`, `set logscale` (`axes_settings.rs`).
    pub axes: super::axes_settings::AxesSettings,
    /// `set style line N …` (`line_props.rs`).
    pub(super) line_styles: std::collections::BTreeMap<usize, super::line_props::LineProps>,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            samples: (100, 100),
            isosamples: (10, 10),
            xrange: Range::default(),
            yrange: Range::default(),
            zrange: Range::default(),
            trange: Range::fixed(-5.0, 5.0),
            urange: Range::fixed(-5.0, 5.0),
            vrange: Range::fixed(-5.0, 5.0),
            title: None,
            xlabel: None,
            axis_label_offsets: [(0.0, 0.0); 3],
            ylabel: None,
            zlabel: None,
            key: true,
            key_place: KeyPlace::default(),
            key_outside: None,
            key_layout: Default::default(),
            errorbar_size: 1.0,
            zero_axes: false,
            equal_axes: false,
            parametric: false,
            polar: false,
            hidden3d: false,
            bentover: true,
            surface: true,
            contour: None,
            levels: Levels::default(),
            smooth_contours: false,
            view: GnuplotView::default(),
            view_equal: ViewEqual::Off,
            view_map: false,
            tics: Default::default(),
            border: 31,
            ticslevel: 0.5,
            dummy: ["x".into(), "y".into()],
            zero: 1e-8,
            function_style: Style::Curve(CurveStyle::Lines),
            data_style: Style::Curve(CurveStyle::Points),
            table: None,
            axes: Default::default(),
            line_styles: Default::default(),
        }
    }
}

impl Settings {
    /// The key's layout with its corner and box from `set key` (kept in `key_place`).
    pub fn key_layout(&self) -> crate::plot::KeyLayout {
        crate::plot::KeyLayout {
            left: self.key_place.left,
            bottom: self.key_place.bottom,
            boxed: self.key_place.boxed,
            ..self.key_layout.clone()
        }
    }

    /// gnuplot's `reset`.
    pub fn reset(&mut self) {
        *self = Settings::default();
    }
}

/// Options trazo accepts without drawing them yet (a note says so).
const NOT_DRAWN: &[&str] = &[
    "x2ti$cs",
    "y2ti$cs",
    "cbti$cs",
    "st$yle",
    "orig$in",
    "ticsc$ale",
    "lmarg$in",
    "rmarg$in",
    "tmarg$in",
    "bmarg$in",
    "mar$gins",
    "enc$oding",
    "ter$mopt$ions",
    "pal$ette",
    "colorb$ox",
    "pm3d",
    "boxw$idth",
    "bars",
    "point$size",
    "clip",
    "dataf$ile",
    "loa$dpath",
    "fit",
    "decimals$ign",
    "fontp$ath",
    "obj$ect",
    "colors$equence",
    "linet$ype",
    "x2la$bel",
    "y2la$bel",
    "cblab$el",
    "cbr$ange",
    "x2r$ange",
    "y2r$ange",
    "rr$ange",
    "rti$cs",
    "ttics",
    "theta",
    "ra$xis",
    "offs$ets",
    "locale",
    "mouse",
    "grid",
    "isosurface",
    "jitter",
    "nonlinear",
    "walls",
    "micro",
    "minus$sign",
    "overflow",
    "histogram",
    "xda$ta",
    "yda$ta",
    "timef$mt",
    "fontpath",
    "psdir",
    "contourfill",
    "pixmap",
    "cntrl$abel",
    "hidden3d_options",
];

impl Session {
    /// `set OPTION …`.
    ///
    /// `set noOPTION` is `unset OPTION`; the tics, axes and format options have their own
    /// parsers; the rest go in groups — the 2D page's, the 3D page's, then (after `set
    /// terminal`) output and annotation options — and an option not drawn yet gets a note.
    pub(super) fn set(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let Some(word) = c.ident().map(str::to_string) else {
            return Err(c.error("expected an option after `set`").into());
        };
        // gnuplot 4's `set noOPTION` is `unset OPTION`.
        if let Some(rest) = word.strip_prefix("no") {
            if !rest.is_empty() && !matches!(word.as_str(), "nonlinear") {
                return self.set_no_option(c, &word, rest);
            }
        }
        c.pos += 1;
        if let Some(axes) = super::tics::tics_axes(&word) {
            return self.set_tics(c, axes);
        }
        if self.set_axes_option(&word, c)? {
            return Ok(());
        }
        if super::words::abbreviates(&word, "form$at") {
            return self.set_format(c);
        }
        if !(self.set_plot_option(&word, c)? || self.set_3d_option(&word, c)?) {
            if super::words::abbreviates(&word, "t$erminal") {
                return self.terminal(c);
            }
            if !self.set_output_option(&word, c)? {
                return self.set_other_option(&word, c);
            }
        }
        c.expect_end()?;
        Ok(())
    }

    /// A style name after `with` or `set style data`, with the style's own options.
    pub(super) fn style_word(&mut self, c: &mut Cursor<'_>) -> Result<Style> {
        let style = c.ident().and_then(style_from_word);
        match style {
            Some(Style::FilledCurves(_)) => {
                c.pos += 1;
                let mut base = None;
                loop {
                    if c.eat("closed") {
                        base = None;
                    } else if c.eat("above") || c.eat("below") {
                        self.note("filledcurves above/below: the whole outline is drawn");
                    } else if c.is("x1") || c.is("x2") || c.is("y") || c.is("y1") || c.is("y2") || c.is("r") || c.is("xy") {
                        let axis = c.ident().unwrap_or_default().to_string();
                        c.pos += 1;
                        let value = if c.eat_op("=") {
                            let v = self.number(c, false)?;
                            if c.eat_op(",") {
                                self.number(c, false)?;
                            }
                            Some(v)
                        } else {
                            None
                        };
                        match (axis.as_str(), value) {
                            ("x1" | "x2", None) => base = Some(0.0),
                            ("y" | "y1" | "y2", Some(v)) => base = Some(v),
                            _ => self.note(&format!(
                                "filledcurves {axis}: not supported; the curve is closed on itself"
                            )),
                        }
                    } else {
                        break;
                    }
                }
                Ok(Style::FilledCurves(base))
            }
            Some(Style::Labels) => {
                c.pos += 1;
                loop {
                    if c.eat("boxed") || c.eat("left") || c.eat("right") || c.eat("center") || c.eat("centre") || c.eat("point") || c.eat("nopoint") || c.eat("hypertext") {
                    } else if c.eat("font") {
                        self.string_value(c);
                    } else {
                        break;
                    }
                }
                Ok(Style::Labels)
            }
            Some(s) => {
                c.pos += 1;
                Ok(s)
            }
            None => Err(c
                .error("expected a plot style: lines, points, linespoints, impulses, dots, steps, fsteps, histeps, boxes, filledcurves")
                .into()),
        }
    }

    pub(super) fn axis_range(&mut self, axis: char) -> &mut Range {
        let s = &mut self.settings;
        match axis {
            'x' => &mut s.xrange,
            'y' => &mut s.yrange,
            'z' => &mut s.zrange,
            't' => &mut s.trange,
            'u' => &mut s.urange,
            _ => &mut s.vrange,
        }
    }

    /// `N` or `N,M`: counts from 2 to [`MAX_SAMPLES`].
    fn count_pair(&mut self, c: &mut Cursor<'_>, what: &str) -> Result<(usize, usize)> {
        let one = |s: &mut Self, c: &mut Cursor<'_>| -> Result<usize> {
            let at = c.offset();
            let v = s.number(c, false)?;
            if !(v >= 2.0 && v <= MAX_SAMPLES as f64) {
                return Err(c
                    .error_at(
                        at,
                        format!(
                            "{what} must be from 2 to {MAX_SAMPLES}; it is {}",
                            format_g(v, 6)
                        ),
                    )
                    .into());
            }
            Ok(v as usize)
        };
        let a = one(self, c)?;
        let b = if c.eat_op(",") { one(self, c)? } else { a };
        Ok((a, b))
    }

    /// `[min:max]`, `[:max]`, `[*:*]`, `[]`; a leading `name =` is allowed and ignored here.
    pub(super) fn range(&mut self, c: &mut Cursor<'_>) -> Result<Range> {
        c.expect_op("[")?;
        if c.ident().is_some()
            && c.peek_at(1)
                .is_some_and(|w| w.kind == super::words::Kind::Op("=".into()))
        {
            c.pos += 2;
        }
        let bound = |s: &mut Self, c: &mut Cursor<'_>| -> Result<Option<f64>> {
            if c.is_op(":") || c.is_op("]") {
                return Ok(None);
            }
            if c.eat_op("*") {
                return Ok(None);
            }
            let at = c.offset();
            let v = s.number(c, true)?;
            if !v.is_finite() {
                return Err(c.error_at(at, "a range end must be a finite number").into());
            }
            Ok(Some(v))
        };
        let min = bound(self, c)?;
        if c.eat_op("]") {
            return Ok(Range { min, max: None });
        }
        c.expect_op(":")?;
        let max = bound(self, c)?;
        c.expect_op("]")?;
        Ok(Range { min, max })
    }

    fn cntrparam(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        while !c.at_end() {
            if c.eat("le$vels") {
                if c.eat("a$uto") {
                    let n = if c.at_end() || c.is_op(",") {
                        5.0
                    } else {
                        self.number(c, false)?
                    };
                    if !(1.0..=1000.0).contains(&n) {
                        return Err(c.error("expected 1 to 1000 levels").into());
                    }
                    self.settings.levels = Levels::Auto(n as usize);
                } else if c.eat("d$iscrete") {
                    let mut v = vec![self.number(c, false)?];
                    while c.eat_op(",") {
                        v.push(self.number(c, false)?);
                    }
                    self.settings.levels = Levels::Discrete(v);
                } else if c.eat("i$ncremental") {
                    let start = self.number(c, false)?;
                    c.expect_op(",")?;
                    let step = self.number(c, false)?;
                    let end = if c.eat_op(",") {
                        self.number(c, false)?
                    } else {
                        start + 10.0 * step
                    };
                    self.settings.levels = Levels::Incremental { start, step, end };
                } else {
                    let n = self.number(c, false)?;
                    if !(1.0..=1000.0).contains(&n) {
                        return Err(c.error("expected 1 to 1000 levels").into());
                    }
                    self.settings.levels = Levels::Auto(n as usize);
                }
            } else if c.eat("li$near") {
                self.settings.smooth_contours = false;
            } else if c.eat("b$spline") {
                self.settings.smooth_contours = true;
            } else if c.eat("c$ubicspline") {
                self.settings.smooth_contours = true;
                self.note("set cntrparam cubicspline: base contours smoothed with cubic B-splines");
            } else if c.eat("o$rder") || c.eat("p$oints") {
                while !c.at_end() && !c.is_op(",") && c.ident().is_none() {
                    c.pos += 1;
                }
                self.note("set cntrparam order/points: trazo's contour B-splines are cubic");
            } else if c.eat_op(",") {
            } else {
                return Err(c
                    .error("expected levels, linear, cubicspline, bspline, points or order")
                    .into());
            }
        }
        Ok(())
    }

    fn view(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        if c.eat("map") {
            let mut scale = 1.0;
            if c.eat("scale") {
                let at = c.offset();
                scale = self.number(c, false)?;
                if !(scale.is_finite() && scale > 0.0) {
                    return Err(c.error_at(at, "expected a positive scale").into());
                }
            }
            // gnuplot keeps the view a map replaces and gives it back at the next `set view`.
            if !self.settings.view_map {
                self.settings.axes.view_before_map = Some(self.settings.view);
            }
            self.settings.view.rot_x = 0.0;
            self.settings.view.rot_z = 0.0;
            self.settings.view.scale = scale;
            self.settings.view_map = true;
            return Ok(());
        }
        if c.eat("eq$ual") {
            self.settings.view_equal = if c.at_end() || c.eat("xy") {
                ViewEqual::Xy
            } else if c.eat("xyz") {
                ViewEqual::Xyz
            } else {
                return Err(c.error("expected xy or xyz").into());
            };
            c.expect_end()?;
            return Ok(());
        }
        if c.eat("noeq$ual") {
            self.settings.view_equal = ViewEqual::Off;
            c.expect_end()?;
            return Ok(());
        }
        if c.eat("az$imuth") {
            c.rest();
            self.note("set view azimuth: not applied");
            return Ok(());
        }
        let mut v = match self.settings.axes.view_before_map.take() {
            Some(before) if self.settings.view_map => before,
            _ => self.settings.view,
        };
        self.settings.view_map = false;
        let at = c.offset();
        for slot in 0..4 {
            if !(c.at_end() || c.is_op(",")) {
                let x = self.number(c, false)?;
                match slot {
                    0 => v.rot_x = x,
                    1 => v.rot_z = x,
                    2 => v.scale = x,
                    _ => v.scale_z = x,
                }
            }
            if !c.eat_op(",") {
                break;
            }
        }
        v.validate()
            .map_err(|e| crate::Error::from(c.error_at(at, e.to_string())))?;
        self.settings.view = v;
        Ok(())
    }

    /// `unset OPTION`.
    pub(super) fn unset(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let Some(word) = c.ident().map(str::to_string) else {
            return Err(c.error("expected an option after `unset`").into());
        };
        c.pos += 1;
        if let Some(axes) = super::tics::tics_axes(&word) {
            c.expect_end()?;
            self.unset_tics(axes);
            return Ok(());
        }
        if self.unset_axes_option(&word, c)? {
            return Ok(());
        }
        let d = Settings::default();
        let s = &mut self.settings;
        let is = |spec: &str| super::words::abbreviates(&word, spec);
        if is("lab$el") || is("ar$row") {
            return self.unset_annotation(c, is("ar$row"));
        } else if is("errorb$ars") || is("bar$s") {
            s.errorbar_size = 0.0;
        } else if is("k$ey") {
            s.key = false;
        } else if is("bor$der") {
            s.border = 0;
        } else if is("form$at") {
            for t in s.tics.iter_mut() {
                t.format = None;
            }
        } else if is("zeroa$xis") || is("xzeroa$xis") || is("yzeroa$xis") {
            s.zero_axes = false;
        } else if is("si$ze") {
            s.equal_axes = false;
        } else if is("par$ametric") {
            s.parametric = false;
            s.dummy = d.dummy;
        } else if is("pol$ar") {
            s.polar = false;
            s.dummy = d.dummy;
        } else if is("hid$den3d") {
            s.hidden3d = false;
        } else if is("su$rface") {
            s.surface = false;
        } else if is("cont$ours") {
            s.contour = None;
        } else if is("tit$le") {
            s.title = None;
        } else if is("xl$abel") {
            s.xlabel = None;
        } else if is("yl$abel") {
            s.ylabel = None;
        } else if is("zl$abel") {
            s.zlabel = None;
        } else if is("tab$le") {
            s.table = None;
        } else if is("pr$int") {
            self.print_to = None;
        } else if is("o$utput") {
            let notes = self.sink.set_output(None)?;
            for n in notes {
                self.note(&n);
            }
        } else if is("t$erminal") {
        } else if is("multi$plot") {
            let notes = self.sink.end_multiplot()?;
            for n in notes {
                self.note(&n);
            }
        } else if let Some(axis) = range_name(&word) {
            *self.axis_range(axis) = match axis {
                't' => d.trange,
                'u' => d.urange,
                'v' => d.vrange,
                _ => Range::default(),
            };
        } else if is("sa$mples") {
            s.samples = d.samples;
        } else if is("isosa$mples") {
            s.isosamples = d.isosamples;
        } else if is("vi$ew") {
            s.view = d.view;
            s.view_equal = d.view_equal;
            s.view_map = false;
        } else if NOT_DRAWN.iter().any(|spec| is(spec)) {
            c.rest();
            return Ok(());
        } else {
            return Err(c
                .error_at(c.words[c.pos - 1].start, format!("unknown option `{word}`"))
                .into());
        }
        c.rest();
        Ok(())
    }

    fn terminal(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let at = c.offset();
        let Some(name) = c.ident().map(str::to_string) else {
            // `set terminal` alone lists terminals in gnuplot.
            self.err_line("\tsvg pdf pdfcairo png pngcairo hpgl table (trazo's terminals)");
            return Ok(());
        };
        c.pos += 1;
        let mut size = None;
        while !c.at_end() {
            if c.eat("si$ze") {
                let w = self.number(c, false)?;
                c.expect_op(",")?;
                let h = self.number(c, false)?;
                let unit = if c.eat("cm") {
                    10.0
                } else if c.eat("in$ches") {
                    25.4
                } else {
                    0.0
                };
                size = Some((w, h, unit));
            } else {
                c.pos += 1;
            }
        }
        let notes = self
            .sink
            .set_terminal(&name, size)
            .map_err(|m| crate::Error::from(c.error_at(at, m)))?;
        if name == "table" {
            self.err_line("Terminal type set to 'table'");
        }
        for n in notes {
            self.note(&n);
        }
        Ok(())
    }
}

/// Whether `unset` has the option `word` (for gnuplot 4's `set noOPTION`).
fn unset_knows(word: &str) -> bool {
    const UNSET: &[&str] = &[
        "k$ey",
        "par$ametric",
        "pol$ar",
        "hid$den3d",
        "su$rface",
        "cont$ours",
        "tit$le",
        "xl$abel",
        "yl$abel",
        "zl$abel",
        "tab$le",
        "pr$int",
        "o$utput",
        "sa$mples",
        "isosa$mples",
        "vi$ew",
        "multi$plot",
        "zeroa$xis",
        "xzeroa$xis",
        "yzeroa$xis",
        "si$ze",
        "lab$el",
        "ar$row",
        "bor$der",
        "form$at",
        "g$rid",
        "log$scale",
        "mxt$ics",
        "myt$ics",
        "mzt$ics",
        "an$gles",
        "map$ping",
    ];
    range_name(word).is_some()
        || super::tics::tics_axes(word).is_some()
        || UNSET
            .iter()
            .chain(NOT_DRAWN)
            .any(|spec| super::words::abbreviates(word, spec))
}

/// The axis a `?range` option names.
pub(super) fn range_name(word: &str) -> Option<char> {
    let mut chars = word.chars();
    let axis = chars.next()?;
    let rest: String = chars.collect();
    (matches!(axis, 'x' | 'y' | 'z' | 't' | 'u' | 'v')
        && super::words::abbreviates(&rest, "r$ange"))
    .then_some(axis)
}
