//! User-typed functions in gnuplot's syntax: parse, compile to a flat stack program, evaluate.
//!
//! The seed's GNUPLOT chapter defines constants and functions of 1 to 5 variables
//! (`w = 2`, `f(x) = sin(w*x)`, `comb(n,k) = n!/(k!*(n-k)!)`) and plots or prints expressions
//! built from them. [`Context`] keeps such definitions; [`Context::compile`] turns an expression
//! into a [`Compiled`] program with the user functions inlined and constants folded.
//!
//! ```
//! # fn main() -> trazo::Result<()> {
//! use trazo::expr::{self, Context};
//! let mut ctx = Context::new();
//! ctx.define_all("w = 2; f(x) = sin(w*x); ramp(t) = (t > 0) ? t : 0")?;
//! let f = ctx.compile("f(x) + ramp(x - 1)", &["x"])?;
//! assert!((f.eval(&[1.5]) - ((3.0f64).sin() + 0.5)).abs() < 1e-15);
//! let points = expr::sample(|x| f.eval(&[x]), 0.0, 1.0, 11)?;
//! assert_eq!(points.len(), 11);
//! assert_eq!(expr::format_g(ctx.eval("cos(pi/4)")?, 6), "0.707107");
//! # Ok(()) }
//! ```
//!
//! # Syntax
//! Numbers (`1`, `1.5`, `1e-3`, `.5`), names, `+ - * / % **`, unary `-` `+` `!`, postfix `!`
//! (factorial), `< <= > >= == !=`, `&&` `||` (short-circuit), `?:`, parentheses, calls,
//! complex constants `{re, im}`. The
//! precedence table is in the parser's docs: `**` is right-associative and binds tighter than
//! unary minus (`-2**2 = -4`). Bitwise operators (`& | ^ ~ << >>`) and strings are not supported.
//!
//! # Values, as in gnuplot
//! - Integers are kept apart from reals as in gnuplot (`1/2 = 0`, `7/2*2 = 6`, `floor(3.5)/2 =
//!   1`; `%` and `!` take integers only), and complex values exist: `{1,2}`, `sqrt(-4) =
//!   {0.0, 2.0}`, `log(-1)`, `(-8)**(1/3.)`, `real imag abs arg` (see [`Value`] and the rules
//!   in its module). [`Context::eval_value`] gives gnuplot's value, [`format_value`] prints it.
//! - Recursive user functions run (`fact(n) = n<=1 ? 1 : n*fact(n-1)`), `?:`, `&&`, `||` being
//!   lazy; limits in [`program`].
//! - A [`Compiled`] expression has two programs: a fast `f64` one (user functions inlined,
//!   constants folded, static types) and the value program; [`Compiled::eval`] gives the real
//!   a plot draws (NaN where gnuplot's value is complex or undefined), running the value
//!   program only where the fast one gives NaN.
//! - Differences: a real is accepted as a condition (`0.5 ? a : b`; gnuplot wants an
//!   integer); a NaN condition (`NaN < 1`, `NaN ? a : b`) gives NaN: an undefined point stays
//!   undefined. Evaluation errors are NaN in [`Compiled::eval`] and errors in
//!   [`Context::eval_value`].
//! - User constants are captured when an expression is compiled.
//!
//! # `rand` and threads
//! The generator state is an [`Rng`] the caller owns, passed to [`Compiled::eval_with`];
//! [`Compiled::eval`] starts from the standard seeds at each call, so it is a pure function and
//! results never depend on the thread count. See [`Rng`] for gnuplot's seeding semantics.

mod angles;
mod builtins;
mod compiled;
mod context;
mod lexer;
mod parser;
pub mod program;
mod range;
mod table;
#[cfg(test)]
mod tests;
mod value;

pub use builtins::Rng;
pub use compiled::Compiled;
pub use context::{Context, Options, MAX_PARAMS};
pub use parser::Expr;
pub use range::parse_range;
pub use table::{format_g, sample, table, DEFAULT_ZERO};
pub use value::{format_value, Value};
