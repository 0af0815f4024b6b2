//! `trazo plot 'sin(x)' -o sin.svg`: gnuplot's `plot` for functions and parametric curves.

use crate::output::OutputArgs;
use clap::Args;
use trazo::expr::Context;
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
    /// fill (the frame fills the page) or equal (same scale on x and y, as LISTADO 2 and 3).
    #[arg(long, default_value = "fill")]
    pub aspect: String,
    /// Refinement tolerance on the page, mm.
    #[arg(long, default_value_t = 0.05)]
    pub tolerance: f64,
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Splits `min:max` at the colon that is not part of a `?:` or inside parentheses, evaluates
/// both bounds in `ctx`. An expression error points at its column in the whole range text.
pub fn parse_range(what: &'static str, text: &str, ctx: &mut Context) -> Result<(f64, f64)> {
    let inner = text
        .trim()
        .strip_prefix('[')
        .and_then(|t| t.strip_suffix(']'))
        .map(|inner| (inner, text.find('[').map_or(0, |i| i + 1)))
        .unwrap_or((text, 0));
    let (body, offset) = inner;
    let (mut depth, mut questions) = (0i32, 0usize);
    let mut split = None;
    for (i, c) in body.char_indices() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            '?' => questions += 1,
            ':' if questions > 0 => questions -= 1,
            ':' if depth == 0 => {
                split = Some(i);
                break;
            }
            _ => {}
        }
    }
    let Some(colon) = split else {
        return Err(Error::invalid(
            what,
            format!("'{text}': expected min:max, for example -2*pi:2*pi"),
        ));
    };
    let eval = |ctx: &mut Context, part: &str, start: usize| -> Result<f64> {
        let value = ctx.eval(part).map_err(|e| match e {
            Error::Expression {
                column, message, ..
            } => {
                let before = text[..offset + start].chars().count();
                Error::expression(text, before + column, message)
            }
            other => other,
        })?;
        if value.is_finite() {
            Ok(value)
        } else {
            Err(Error::invalid(
                what,
                format!("'{}' is {value}, not a finite number", part.trim()),
            ))
        }
    };
    let min = eval(ctx, &body[..colon], 0)?;
    let max = eval(ctx, &body[colon + 1..], colon + 1)?;
    Ok((min, max))
}

/// Runs the command.
pub fn run(args: PlotArgs) -> Result<()> {
    let c = &args.curves;
    c.check_not_empty()?;
    let mut ctx = c.context()?;
    let page = args.out.page_setup()?;
    let aspect = match args.aspect.as_str() {
        "fill" => Aspect::Fill,
        "equal" => Aspect::Equal,
        other => {
            return Err(Error::invalid(
                "aspect",
                format!("'{other}': expected fill or equal"),
            ))
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_split_at_the_right_colon() {
        let mut ctx = Context::new();
        let pi = std::f64::consts::PI;
        assert_eq!(
            parse_range("x", "-2*pi:2*pi", &mut ctx).unwrap(),
            (-2.0 * pi, 2.0 * pi)
        );
        assert_eq!(parse_range("x", "[0:pi]", &mut ctx).unwrap(), (0.0, pi));
        assert_eq!(
            parse_range("x", "pi>3 ? 1 : 2:5", &mut ctx).unwrap(),
            (1.0, 5.0)
        );
        assert_eq!(parse_range("x", "(1?2:3):4", &mut ctx).unwrap(), (2.0, 4.0));
        assert!(parse_range("x", "1", &mut ctx).is_err());
        assert!(parse_range("x", "0:1/0", &mut ctx).is_err());
        match parse_range("x", "[0:pj]", &mut ctx) {
            Err(Error::Expression { column, .. }) => assert_eq!(column, 4),
            other => panic!("{other:?}"),
        }
    }
}
