//! gnuplot's command language: scripts of `set`, `plot`, `splot`, `print`, … run on top of
//! [`crate::expr`], [`crate::plot`] and [`crate::surface`] (the seed's GNUPLOT chapter).
//!
//! A [`Session`] keeps gnuplot's state (settings, user variables and functions, datablocks,
//! the last plot for `replot`) and runs [`Script`]s: text split into statements (`;`, `\`
//! continuation, `#` comments, `{ … }` blocks, datablocks), each command parsed with gnuplot's
//! abbreviations (`set samp`, `sp`, `rep`, `w l`). Every page a `plot`/`splot`/`replot` makes
//! goes to a [`PageSink`]: the `-o` pattern of the command line (`page-%02d.svg`, or one
//! multi-page PDF), or the script's own `set terminal` / `set output`; `set table` and
//! `set terminal table` print the points instead.
//!
//! ```
//! use trazo::gnuplot::{Session, SessionOptions};
//! let mut session = Session::new(SessionOptions::default().with_capture(true));
//! session.run_text("-e", "set samples 10; set term table; plot [0:pi] sin(x)")?;
//! let out = session.take_stdout();
//! assert!(out.starts_with("Curve 0, 10 points\ni x=0 y=0\ni x=0.349066 y=0.34202\n"));
//! # Ok::<(), trazo::Error>(())
//! ```
//!
//! # Errors
//! A command that fails stops the script with a [`GnuplotError`] naming the file, the line,
//! the command and the column of the offending word; pages written before it stay written.

mod annotations;
mod axes_settings;
mod color_names;
mod dash;
mod data;
mod front_end;
mod key_place;
mod labels;
mod line_props;
mod log3d;
mod output;
mod plotting;
mod script;
mod session;
mod settings;
mod shapes;
mod show;
mod splines;
mod tics;
mod words;

pub use front_end::{FrontItem, Layout};
pub use output::{PageSink, Terminal};
pub use script::{Script, Statement};
pub use session::{Session, SessionOptions, MAX_CALL_DEPTH};
pub use settings::{Range, Settings, Style};

use std::fmt;

/// A command that failed: where, what, and a caret under the word.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GnuplotError {
    /// The script's name (a file, `-e` or `<stdin>`).
    pub file: String,
    /// 1-based line.
    pub line: usize,
    /// The command's text on that line.
    pub command: String,
    /// 1-based column (in characters) of the problem within `command`.
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for GnuplotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let caret = " ".repeat(self.column.saturating_sub(1));
        write!(
            f,
            "{}:{}: {}\n  {}\n  {caret}^",
            self.file, self.line, self.message, self.command
        )
    }
}

impl std::error::Error for GnuplotError {}

impl From<GnuplotError> for crate::Error {
    fn from(e: GnuplotError) -> Self {
        if e.command.is_empty() && e.line == 0 {
            // A subcommand's flags (`Script::flags`): nothing to quote.
            return crate::Error::parse(crate::Location::new(&e.file, 0), e.message);
        }
        let caret = " ".repeat(e.column.saturating_sub(1));
        crate::Error::parse(
            crate::Location::new(&e.file, e.line),
            format!("{}\n  {}\n  {caret}^", e.message, e.command),
        )
    }
}
