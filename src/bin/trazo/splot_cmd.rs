//! `trazo splot EXPR -o OUT`: gnuplot's splot — a surface z = f(x, y), a parametric surface or a
//! data grid, drawn as iso lines with exact hidden lines, contours and 3D axes.

use crate::output::OutputArgs;
use clap::Args;
use std::path::PathBuf;
use trazo::drawing::scale::{ScaleChoice, Units};
use trazo::drawing::{Color, Pen};
use trazo::expr::{parse_range, Context};
use trazo::geom::Point3;
use trazo::surface::{
    splot, ContourOptions, ContourPlace, GnuplotView, IsoLines, Levels, SplotOptions, SurfaceGrid,
    SurfacePlot,
};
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
    #[arg(long, value_enum, num_args = 0..=1, default_missing_value = "base")]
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
    #[arg(long, value_enum, default_value_t = Units::Millimetre)]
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

/// The surfaces to draw, sampled as gnuplot does: with hidden3d an iso grid; without, each
/// iso-line family sampled at `samples` points, plus an iso grid for contours.
fn surfaces(args: &SplotArgs, ctx: &mut Context, contours: bool) -> Result<Vec<SurfacePlot>> {
    if let Some(path) = &args.data {
        if !args.expressions.is_empty() {
            return Err(Error::invalid(
                "splot",
                "give expressions or --data, not both",
            ));
        }
        let text = trazo::input_text::read_text(path, trazo::input_text::SIDE_FILE_LIMIT)?;
        let grid = SurfaceGrid::from_data(&text, &path.to_string_lossy())?;
        let (nu, nv) = grid.size();
        trazo::limits::check_grid("data", nu, nv)?;
        return Ok(vec![SurfacePlot::new(grid)]);
    }
    let (iu, iv) = parse_pair(&args.isosamples, "isosamples")?;
    let (su, sv) = parse_pair(&args.samples, "samples")?;
    // Every grid to be sampled, checked before any is allocated.
    if args.hidden3d || contours {
        trazo::limits::check_grid("isosamples", iu, iv)?;
    }
    if !args.hidden3d {
        trazo::limits::check_grid("samples × isosamples", su, iv)?;
        trazo::limits::check_grid("samples × isosamples", iu, sv)?;
    }
    let sample: Box<dyn Fn(usize, usize) -> Result<SurfaceGrid>> = if args.parametric {
        let [ex, ey, ez] = args.expressions.as_slice() else {
            return Err(Error::invalid(
                "splot",
                "--parametric takes three expressions x(u,v) y(u,v) z(u,v)",
            ));
        };
        let f = [ex, ey, ez]
            .map(|e| ctx.compile(e, &["u", "v"]))
            .into_iter()
            .collect::<Result<Vec<_>>>()?;
        let u = args
            .urange
            .as_deref()
            .map_or(Ok((-5.0, 5.0)), |r| parse_range("u range", r, ctx))?;
        let v = args
            .vrange
            .as_deref()
            .map_or(Ok((-5.0, 5.0)), |r| parse_range("v range", r, ctx))?;
        Box::new(move |nu, nv| {
            let xyz = |a: f64, b: f64| {
                let args = [a, b];
                Point3::new(f[0].eval(&args), f[1].eval(&args), f[2].eval(&args))
            };
            SurfaceGrid::parametric(xyz, u, v, nu, nv)
        })
    } else {
        let [e] = args.expressions.as_slice() else {
            return Err(Error::invalid(
                "splot",
                "expected one expression in x and y (or --parametric with three)",
            ));
        };
        let f = ctx.compile(e, &["x", "y"])?;
        let x = args
            .xrange
            .as_deref()
            .map_or(Ok((-10.0, 10.0)), |r| parse_range("x range", r, ctx))?;
        let y = args
            .yrange
            .as_deref()
            .map_or(Ok((-10.0, 10.0)), |r| parse_range("y range", r, ctx))?;
        Box::new(move |nx, ny| SurfaceGrid::function(|a, b| f.eval(&[a, b]), x, y, nx, ny))
    };
    if args.hidden3d {
        return Ok(vec![SurfacePlot::new(sample(iu, iv)?)]);
    }
    let mut out = vec![
        SurfacePlot::new(sample(su, iv)?)
            .with_lines(IsoLines::AlongU)
            .with_contours(false),
        SurfacePlot::new(sample(iu, sv)?)
            .with_lines(IsoLines::AlongV)
            .with_contours(false),
    ];
    if contours {
        out.push(SurfacePlot::new(sample(iu, iv)?).with_lines(IsoLines::None));
    }
    Ok(out)
}

/// Runs the command.
pub fn run(args: SplotArgs) -> Result<()> {
    let page = args.out.page_setup()?;
    let mut ctx = Context::new();
    for d in &args.define {
        ctx.define_all(d)?;
    }
    let view: GnuplotView = args.view.parse()?;
    let units = args.units;
    let scale = match args.scale.as_str() {
        "fit" if args.units != Units::Millimetre => {
            return Err(Error::invalid(
                "units",
                "--units applies to a true --scale; add --scale 1:1 (or auto, 1:2, …)",
            ))
        }
        "fit" => None,
        s => Some((s.parse::<ScaleChoice>()?, units)),
    };
    let contour = match args.contour {
        Some(place) => Some(ContourOptions {
            place,
            levels: args.levels.parse::<Levels>()?,
            per_level: !args.single_contour_layer,
            smooth: args.smooth,
        }),
        None => None,
    };
    let surfaces = surfaces(&args, &mut ctx, contour.is_some())?;
    let range = |r: &Option<String>, what, ctx: &mut Context| {
        r.as_deref().map(|r| parse_range(what, r, ctx)).transpose()
    };
    let parametric_or_data = args.parametric || args.data.is_some();
    let options = SplotOptions {
        view,
        perspective: args.perspective,
        hidden3d: args.hidden3d,
        xrange: if parametric_or_data {
            range(&args.xrange, "x range", &mut ctx)?
        } else {
            Some(range(&args.xrange, "x range", &mut ctx)?.unwrap_or((-10.0, 10.0)))
        },
        yrange: if parametric_or_data {
            range(&args.yrange, "y range", &mut ctx)?
        } else {
            Some(range(&args.yrange, "y range", &mut ctx)?.unwrap_or((-10.0, 10.0)))
        },
        zrange: range(&args.zrange, "z range", &mut ctx)?,
        ticslevel: args.ticslevel,
        contour,
        axes: !args.no_axes,
        page,
        pen: Pen::default(),
        back_pen: args.back_pen.map(|number| Pen {
            number,
            color: Color::rgb(90, 110, 170),
            width: 0.25,
        }),
        scale,
        ..SplotOptions::default()
    };
    let plot = splot(&surfaces, &options)?;
    args.out.write(&plot.drawing)
}
