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
//! (factorial), `< <= > >= == !=`, `&&` `||` (short-circuit), `?:`, parentheses, calls. The
//! precedence table is in the parser's docs: `**` is right-associative and binds tighter than
//! unary minus (`-2**2 = -4`). Bitwise operators (`& | ^ ~ << >>`) and strings are not supported.
//!
//! # Differences from gnuplot
//! - Integers are kept apart from reals as in gnuplot (`1/2 = 0`, `7/2*2 = 6`, `floor(3.5)/2 =
//!   1`; `%` and `!` take integers only), but statically: every node of the compiled expression
//!   has a type (parameters are real), see [`Compiled::is_integer`] and docs/gnuplot.md. The
//!   values are `f64`s, integers carried exactly where an `f64` holds them.
//! - No complex numbers: where gnuplot would give one (`sqrt(-1)`, `(-8)**(1/3.)`) the result is
//!   NaN. Out-of-domain and overflowing results are NaN or ±inf, never an error: the caller
//!   (plotting) treats non-finite values as undefined points. A NaN condition (`NaN < 1`,
//!   `NaN ? a : b`, `NaN && x`) gives NaN: an undefined point stays undefined.
//! - Recursive user functions are rejected (gnuplot would run them); the check happens when a
//!   definition would close a cycle, and again when expanding.
//! - User constants are captured when an expression is compiled.
//!
//! # `rand` and threads
//! The generator state is an [`Rng`] the caller owns, passed to [`Compiled::eval_with`];
//! [`Compiled::eval`] starts from the standard seeds at each call, so it is a pure function and
//! results never depend on the thread count. See [`Rng`] for gnuplot's seeding semantics.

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
