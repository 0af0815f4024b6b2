//! `trazo plot 'sin(x)' -o sin.svg`: gnuplot's `plot` for functions and parametric curves, a
//! front-end of the gnuplot session (`trazo::gnuplot::Session::plot_items`): the flags are its
//! settings, the page is drawn by the same code as a script's `plot`.

use crate::choices::AspectArg;
use crate::output::OutputArgs;
use clap::Args;
use trazo::drawing::PageSetup;
use trazo::gnuplot::{FrontItem, Layout, Session};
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
    /// A session for these curves: the definitions run, the ranges and samples set.
    pub fn session(&self, page: PageSetup, layout: Layout) -> Result<Session> {
        self.check_not_empty()?;
        let mut session = Session::front_end(page, layout);
        for d in &self.defines {
            session.define_all(d)?;
        }
        if let Some(r) = &self.xrange {
            session.settings_mut().xrange = session.fixed_range("xrange", r)?;
        }
        if let Some(r) = &self.trange {
            session.settings_mut().trange = session.fixed_range("trange", r)?;
        }
        session.settings_mut().samples = (self.samples, self.samples);
        Ok(session)
    }

    /// The curves: functions of x first, then the parametric curves.
    pub fn items(&self) -> Vec<FrontItem> {
        let functions = self.functions.iter().cloned().map(FrontItem::Function);
        let parametric = self
            .parametric
            .chunks_exact(2)
            .map(|p| FrontItem::Parametric(p[0].clone(), p[1].clone()));
        functions.chain(parametric).collect()
    }

    /// Checks that there is something to draw.
    fn check_not_empty(&self) -> Result<()> {
        if self.functions.is_empty() && self.parametric.is_empty() {
            return Err(Error::invalid(
                "arguments",
                "give at least one function of x or --parametric X Y",
            ));
        }
        Ok(())
    }
}

/// Passes the session's notes on to standard error.
pub fn forward_notes(session: &mut Session) {
    let notes = session.take_stderr();
    if !notes.is_empty() {
        eprint!("{notes}");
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
    let page = args.out.page_setup()?;
    let layout = Layout {
        tolerance: Some(args.tolerance),
        nice_tics: true,
        ..Layout::default()
    };
    let mut session = c.session(page, layout)?;
    if let Some(r) = &args.yrange {
        session.settings_mut().yrange = session.fixed_range("yrange", r)?;
    }
    let s = session.settings_mut();
    s.key = !args.no_key;
    // The zero axes are drawn unless asked not to (gnuplot's `set zeroaxis`).
    s.zero_axes = !args.no_zero_axes;
    s.equal_axes = args.aspect == AspectArg::Equal;
    s.title.clone_from(&args.title);
    s.xlabel.clone_from(&args.xlabel);
    s.ylabel.clone_from(&args.ylabel);
    let drawing = session.plot_items(&c.items());
    forward_notes(&mut session);
    args.out.write(&drawing?)
}
