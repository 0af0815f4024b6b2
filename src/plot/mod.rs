//! 2D plots in the manner of gnuplot's `plot` (the seed's GNUPLOT chapter) and of its
//! LISTADO 2 (`y = f(x)`) and LISTADO 3 (`x = f(t)`, `y = g(t)`).
//!
//! [`Plot2d`] assembles a frame with tics at 1–2–5 × 10^k values and their labels, zero axes,
//! a title, axis labels and a key around one or more curves, all as page-space polylines (text
//! in the Hershey stroke font, so that a pen plotter draws it). [`Sampler`] turns a curve into
//! polylines: a fixed grid of samples, breaks at undefined points and poles (no spike down an
//! asymptote), and refinement on the page where the curve bends.
//!
//! ```
//! use trazo::expr::Context;
//! use trazo::plot::Plot2d;
//! use std::f64::consts::{FRAC_PI_2, PI};
//! let mut ctx = Context::new();
//! ctx.define("f(x) = tan(x)")?;
//! let plot = Plot2d::new()
//!     .with_expression(&ctx, "f(x)")?
//!     .with_y_range(-5.0, 5.0)
//!     .with_key(false)
//!     .build()?;
//! // Every piece of the curve lies between two asymptotes x = π/2 + kπ.
//! let curve = plot.drawing.layer("curve 1: f(x)").unwrap();
//! let pole = |x: f64| ((x - FRAC_PI_2) / PI).floor();
//! for line in &curve.polylines {
//!     let a = plot.frame.to_data(line.points[0]);
//!     let b = plot.frame.to_data(*line.points.last().unwrap());
//!     assert_eq!(pole(a.x), pole(b.x));
//! }
//! # Ok::<(), trazo::Error>(())
//! ```
//!
//! # Differences from gnuplot
//! - Autoscaling leaves out the two samples either side of a pole (their size is an accident of
//!   the grid), so `plot tan(x)` shows the branches at a readable scale.
//! - The edge of an undefined stretch is found by bisection: `sqrt(x)` starts at `x = 0`, not at
//!   the first grid sample right of it.

mod axis;
mod frame;
mod frame_tics;
pub(crate) mod gnuplot_key;
mod gnuplot_tics;
mod grid;
mod key_outside;
mod log_minor;
mod marks;
mod pens;
mod plot2d;
mod sampler;
mod tic_format;

pub(crate) use axis::log_series;
pub use axis::{tick_count, tick_label, Axis};
pub use frame::{Frame, FrameStyle, KeyPlace};
pub use gnuplot_key::{KeyAt, KeyLayout};
pub(crate) use gnuplot_tics::{gnuplot_autoscale, widened, TicStep};
pub use gnuplot_tics::{AxisTics, TicLook, TicSeries};
pub use grid::Grid;
pub use key_outside::KeyOutside;
pub use log_minor::MinorTics;
pub(crate) use log_minor::{log_autoscale, log_major_tics, log_of, minor_tics, power};
pub use marks::{arrow_head, error_bar_caps, mark, CurveStyle};
pub use pens::{compact_pens, linetype_color, PenBook, LINETYPE_COLORS};
pub use plot2d::{Aspect, Plot2d, PlotDrawing, DEFAULT_T_RANGE, DEFAULT_X_RANGE};
pub use sampler::{Sampler, MAX_REFINE_EVALS, MAX_SAMPLES};
pub use tic_format::TicFormat;
