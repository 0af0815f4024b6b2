//! `trazo splot EXPR -o OUT`: gnuplot's splot — a surface z = f(x, y), a parametric surface or a
//! data grid, drawn as iso lines with exact hidden lines, contours and 3D axes. A front-end of
//! the gnuplot session (`trazo::gnuplot::Session::splot_items`): the flags are its settings,
//! and what gnuplot's pages do not have (the plot fitted to the page, a central projection, a
//! drawing scale, a back pen, no axes) its [`Layout`].

use crate::choices::choice;
use crate::output::OutputArgs;
use crate::plot_cmd::forward_notes;
use clap::Args;
use std::path::PathBuf;
use trazo::drawing::scale::{ScaleChoice, Units};
use trazo::drawing::{Color, Pen};
use trazo::gnuplot::{FrontItem, Layout, Range, Session};
use trazo::surface::{ContourPlace, GnuplotView, Levels};
use trazo::{Error, Result};

/// Arguments of `trazo splot`.
#[derive(Args, Debug)]
pub struct SplotArgs {
    /// z = f(x, y), or with --parametric three expressions x(u,v) y(u,v) z(u,v) (gnuplot syntax).
    pub expressions: Vec<String>,
    /// Plot a data grid instead (rows of `x y z`, one block per iso line, blank lines between).
    #[arg(long)]
    pub data: Option<PathBuf>,
    /// Three expressions in u and v.
    #[arg(long)]
    pub parametric: bool,
    /// Definitions, gnuplot style: 'f(x,y) = ...', 'a = 2' (repeatable; `;` separates). `-d` as
    /// in `plot` and `table`; `-D` is kept as an alias.
    #[arg(long, short = 'd', short_alias = 'D', allow_hyphen_values = true)]
    pub define: Vec<String>,
    /// x range, `min:max` (expressions allowed: -pi:pi). Default -10:10 for functions.
    #[arg(long, allow_hyphen_values = true)]
    pub xrange: Option<String>,
    /// y range.
    #[arg(long, allow_hyphen_values = true)]
    pub yrange: Option<String>,
    /// z range: the surface is cut exactly at these planes. Default: the data's, widened.
    #[arg(long, allow_hyphen_values = true)]
    pub zrange: Option<String>,
    /// u range (parametric), default -5:5.
    #[arg(long, allow_hyphen_values = true)]
    pub urange: Option<String>,
    /// v range (parametric), default -5:5.
    #[arg(long, allow_hyphen_values = true)]
    pub vrange: Option<String>,
    /// Iso lines in u (x) and v (y): `N` or `N,M`.
    #[arg(long, default_value = "10")]
    pub isosamples: String,
    /// Points along each iso line without --hidden3d: `N` or `N,M`.
    #[arg(long, default_value = "100")]
    pub samples: String,
    /// gnuplot's view: rot_x,rot_z[,scale[,scale_z]].
    #[arg(long, default_value = "60,30")]
    pub view: String,
    /// Remove hidden lines (exactly).
    #[arg(long)]
    pub hidden3d: bool,
    /// Central projection instead of gnuplot's parallel one; eye distance in half box widths.
    #[arg(long, num_args = 0..=1, default_missing_value = "5")]
    pub perspective: Option<f64>,
    /// Contours (`--contour` alone: base).
    #[arg(long, value_parser = choice::<ContourPlace>(), num_args = 0..=1, default_missing_value = "base")]
    pub contour: Option<ContourPlace>,
    /// Contour levels: auto:N, discrete:z1,z2,... or incremental:start,step,end.
    #[arg(long, default_value = "auto:5", allow_hyphen_values = true)]
    pub levels: String,
    /// All contours on one layer (no key) instead of one layer per level with a key.
    #[arg(long)]
    pub single_contour_layer: bool,
    /// Smooth base contours with cubic B-splines.
    #[arg(long)]
    pub smooth: bool,
    /// Put iso lines on back-facing cells on their own layer with this pen number.
    #[arg(long)]
    pub back_pen: Option<u32>,
    /// Base plane below the z range, in z ranges (gnuplot's ticslevel).
    #[arg(long, default_value_t = 0.5)]
    pub ticslevel: f64,
    /// No box, axes or tic labels.
    #[arg(long)]
    pub no_axes: bool,
    /// Drawing scale PAPER:MODEL (1:2, 2:1, …), `auto` (the largest ISO 5455 scale that fits)
    /// or `fit` (default: fill the page). A scale gives every axis the same unit (the box
    /// proportional to the data ranges, z times the view's z scale); `--view 0,0` is face-on.
    #[arg(long, default_value = "fit", allow_hyphen_values = true)]
    pub scale: String,
    /// Units of the data for --scale.
    #[arg(long, value_parser = choice::<Units>(), default_value_t = Units::Millimetre)]
    pub units: Units,
    #[command(flatten)]
    pub out: OutputArgs,
}

fn parse_pair(text: &str, what: &'static str) -> Result<(usize, usize)> {
    let one = |s: &str| {
        s.trim()
            .parse::<usize>()
            .ok()
            .filter(|n| (2..=100_000).contains(n))
            .ok_or_else(|| Error::invalid(what, format!("'{text}': expected N or N,M from 2")))
    };
    match text.split_once(',') {
        Some((a, b)) => Ok((one(a)?, one(b)?)),
        None => one(text).map(|n| (n, n)),
    }
}

/// What to draw: the data grid, three expressions in u and v, or one in x and y.
fn items(args: &SplotArgs) -> Result<Vec<FrontItem>> {
    if let Some(path) = &args.data {
        if !args.expressions.is_empty() {
            return Err(Error::invalid(
                "splot",
                "give expressions or --data, not both",
            ));
        }
        return Ok(vec![FrontItem::Data(path.clone())]);
    }
    if args.parametric {
        let [ex, ey, ez] = args.expressions.as_slice() else {
            return Err(Error::invalid(
                "splot",
                "--parametric takes three expressions x(u,v) y(u,v) z(u,v)",
            ));
        };
        return Ok(vec![FrontItem::ParametricSurface([
            ex.clone(),
            ey.clone(),
            ez.clone(),
        ])]);
    }
    let [e] = args.expressions.as_slice() else {
        return Err(Error::invalid(
            "splot",
            "expected one expression in x and y (or --parametric with three)",
        ));
    };
    Ok(vec![FrontItem::Surface(e.clone())])
}

/// The sampling flags as gnuplot's `set samples` and `set isosamples`, every grid they make
/// checked before any is allocated: with hidden3d an iso grid; without, each iso-line family
/// sampled at `samples` points, plus the iso grid for contours.
fn set_sampling(args: &SplotArgs, session: &mut Session) -> Result<()> {
    let (iu, iv) = parse_pair(&args.isosamples, "isosamples")?;
    let (su, sv) = parse_pair(&args.samples, "samples")?;
    if args.data.is_none() {
        if args.hidden3d || args.contour.is_some() {
            trazo::limits::check_grid("isosamples", iu, iv)?;
        }
        if !args.hidden3d {
            trazo::limits::check_grid("samples × isosamples", su, iv)?;
            trazo::limits::check_grid("samples × isosamples", iu, sv)?;
        }
    }
    let s = session.settings_mut();
    s.isosamples = (iu, iv);
    s.samples = (su, sv);
    Ok(())
}

/// The page options gnuplot's pages do not have.
fn layout(args: &SplotArgs) -> Result<Layout> {
    let scale = match args.scale.as_str() {
        "fit" if args.units != Units::Millimetre => {
            return Err(Error::invalid(
                "units",
                "--units applies to a true --scale; add --scale 1:1 (or auto, 1:2, …)",
            ))
        }
        "fit" => None,
        s => Some((s.parse::<ScaleChoice>()?, args.units)),
    };
    Ok(Layout {
        fit_to_page: true,
        perspective: args.perspective,
        no_axes: args.no_axes,
        single_contour_layer: args.single_contour_layer,
        back_pen: args.back_pen.map(|number| Pen {
            number,
            color: Color::rgb(90, 110, 170),
            width: 0.25,
        }),
        scale,
        page_pens: true,
        ..Layout::default()
    })
}

/// Runs the command.
pub fn run(args: SplotArgs) -> Result<()> {
    let page = args.out.page_setup()?;
    let mut session = Session::front_end(page, layout(&args)?);
    for d in &args.define {
        session.define_all(d)?;
    }
    let view: GnuplotView = args.view.parse()?;
    let levels = args.levels.parse::<Levels>()?;
    let items = items(&args)?;
    set_sampling(&args, &mut session)?;
    let mut range = |r: &Option<String>, what| -> Result<Option<Range>> {
        r.as_deref()
            .map(|r| session.fixed_range(what, r))
            .transpose()
    };
    let (x, y, z) = (
        range(&args.xrange, "x range")?,
        range(&args.yrange, "y range")?,
        range(&args.zrange, "z range")?,
    );
    let (u, v) = (
        range(&args.urange, "u range")?,
        range(&args.vrange, "v range")?,
    );
    let s = session.settings_mut();
    // Functions are sampled on -10:10 by default, parametric surfaces on -5:5 in u and v;
    // the ranges of those and of data grids are autoscaled from what is drawn.
    s.xrange = x.unwrap_or_default();
    s.yrange = y.unwrap_or_default();
    s.zrange = z.unwrap_or_default();
    s.urange = u.unwrap_or(s.urange);
    s.vrange = v.unwrap_or(s.vrange);
    s.parametric = args.parametric;
    s.view = view;
    s.hidden3d = args.hidden3d;
    // The cells that bend over keep no diagonal (gnuplot's `set hidden3d nobentover`).
    s.bentover = false;
    s.ticslevel = args.ticslevel;
    s.contour = args.contour;
    s.levels = levels;
    s.smooth_contours = args.smooth;
    // No key of surfaces: the page is the surface (the contour levels keep theirs).
    s.key = false;
    let drawing = session.splot_items(&items);
    forward_notes(&mut session);
    args.out.write(&drawing?)
}
