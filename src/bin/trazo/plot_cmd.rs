//! `trazo plot 'sin(x)' -o sin.svg`: gnuplot's `plot` for functions and parametric curves.

use crate::choices::AspectArg;
use crate::output::OutputArgs;
use clap::Args;
use trazo::expr::{parse_range, Context};
use trazo::plot::{Aspect, Plot2d, Sampler};
use trazo::{Error, Result};

/// Curve options shared by `trazo plot` and `trazo table`.
#[derive(Args, Debug, Clone)]
pub struct CurveArgs {
    /// Functions of x (gnuplot syntax), one curve each. One that starts with `-` goes after
    /// `--` or in parentheses: `'(-x**2)'`.
    pub functions: Vec<String>,
    /// A parametric curve: x and y as functions of t (repeatable).
    #[arg(long, num_args = 2, value_names = ["X", "Y"], allow_hyphen_values = true)]
    pub parametric: Vec<String>,
    /// x range, `min:max`; the bounds are expressions (`-2*pi:2*pi`). Default -10:10.
    #[arg(long, allow_hyphen_values = true)]
    pub xrange: Option<String>,
    /// t range of parametric curves, `min:max`. Default -5:5.
    #[arg(long, allow_hyphen_values = true)]
    pub trange: Option<String>,
    /// Grid samples per curve (gnuplot's `set samples`).
    #[arg(long, default_value_t = 100)]
    pub samples: usize,
    /// Definitions run before the functions: `f(x)=sin(w*x)`, or several: `w=2; f(x)=sin(w*x)`.
    #[arg(long = "define", short = 'd', allow_hyphen_values = true)]
    pub defines: Vec<String>,
}

impl CurveArgs {
    /// The context with every `--define` run in order.
    pub fn context(&self) -> Result<Context> {
        let mut ctx = Context::new();
        for d in &self.defines {
            ctx.define_all(d)?;
        }
        Ok(ctx)
    }

    /// The `(x, y)` expression pairs of `--parametric`.
    pub fn parametric_pairs(&self) -> impl Iterator<Item = (&str, &str)> {
        self.parametric
            .chunks_exact(2)
            .map(|p| (p[0].as_str(), p[1].as_str()))
    }

    /// Checks that there is something to draw.
    pub fn check_not_empty(&self) -> Result<()> {
        if self.functions.is_empty() && self.parametric.is_empty() {
            return Err(Error::invalid(
                "arguments",
                "give at least one function of x or --parametric X Y",
            ));
        }
        Ok(())
    }
}

/// Arguments of `trazo plot`.
#[derive(Args, Debug)]
pub struct PlotArgs {
    #[command(flatten)]
    pub curves: CurveArgs,
    /// y range, `min:max` (expressions); autoscaled when absent.
    #[arg(long, allow_hyphen_values = true)]
    pub yrange: Option<String>,
    /// Title above the plot.
    #[arg(long)]
    pub title: Option<String>,
    /// Label of the x axis.
    #[arg(long)]
    pub xlabel: Option<String>,
    /// Label of the y axis.
    #[arg(long)]
    pub ylabel: Option<String>,
    /// Leave out the key.
    #[arg(long)]
    pub no_key: bool,
    /// Leave out the zero axes.
    #[arg(long)]
    pub no_zero_axes: bool,
    /// Shape of the frame.
    #[arg(long, value_enum, default_value_t = AspectArg::Fill)]
    pub aspect: AspectArg,
    /// Refinement tolerance on the page, mm.
    #[arg(long, default_value_t = 0.05)]
    pub tolerance: f64,
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Runs the command.
pub fn run(args: PlotArgs) -> Result<()> {
    let c = &args.curves;
    c.check_not_empty()?;
    let mut ctx = c.context()?;
    let page = args.out.page_setup()?;
    let aspect = match args.aspect {
        AspectArg::Fill => Aspect::Fill,
        AspectArg::Equal => Aspect::Equal,
    };
    let sampler = Sampler::default()
        .with_samples(c.samples)
        .with_tolerance(args.tolerance);
    let mut plot = Plot2d::new()
        .with_page(page)
        .with_aspect(aspect)
        .with_sampler(sampler)
        .with_key(!args.no_key)
        .with_zero_axes(!args.no_zero_axes);
    if let Some(r) = &c.xrange {
        let (a, b) = parse_range("xrange", r, &mut ctx)?;
        plot = plot.with_x_range(a, b);
    }
    if let Some(r) = &args.yrange {
        let (a, b) = parse_range("yrange", r, &mut ctx)?;
        plot = plot.with_y_range(a, b);
    }
    if let Some(r) = &c.trange {
        let (a, b) = parse_range("trange", r, &mut ctx)?;
        plot = plot.with_t_range(a, b);
    }
    for f in &c.functions {
        plot = plot.with_expression(&ctx, f)?;
    }
    for (fx, fy) in c.parametric_pairs() {
        plot = plot.with_parametric_expressions(&ctx, fx, fy)?;
    }
    if let Some(t) = &args.title {
        plot = plot.with_title(t);
    }
    if let Some(t) = &args.xlabel {
        plot = plot.with_x_label(t);
    }
    if let Some(t) = &args.ylabel {
        plot = plot.with_y_label(t);
    }
    let built = plot.build()?;
    args.out.write(&built.drawing)
}
