//! The crate's one error type.
//!
//! Every fallible public function returns [`Result<T>`]. A reader error names the source (a file
//! path, or `<input>` for in-memory text), the 1-based line, and what was expected there, so the
//! message alone lets a user fix the file.

use std::fmt;
use std::path::PathBuf;

/// Where in an input a problem was found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// The file, or `<input>` when the text did not come from a file.
    pub source: PathBuf,
    /// 1-based line number; 0 when the problem concerns the whole input (for example, it is empty).
    pub line: usize,
}

impl Location {
    /// A location in `source` at 1-based `line`.
    pub fn new(source: impl Into<PathBuf>, line: usize) -> Self {
        Self {
            source: source.into(),
            line,
        }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}", self.source.display())
        } else {
            write!(f, "{}:{}", self.source.display(), self.line)
        }
    }
}

/// Everything that can go wrong in trazo.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// Input text that does not have the expected form.
    #[error("{location}: {message}")]
    Parse {
        /// File and line.
        location: Location,
        /// What was found and what was expected.
        message: String,
    },
    /// An argument or option out of its valid range (for example a zero-size page).
    #[error("invalid {what}: {message}")]
    Invalid {
        /// The argument's name.
        what: &'static str,
        /// Why it is invalid.
        message: String,
    },
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file involved.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// A user-typed expression or definition (gnuplot syntax, see [`crate::expr`]) that cannot be
    /// parsed or compiled. `Display` shows the message, the column and the text with a caret.
    #[error("{message} at column {column}\n{}", quoted_with_caret(expression, *column))]
    Expression {
        /// The text as the user typed it.
        expression: String,
        /// 1-based column (in characters) where the problem is; one past the end for a problem
        /// at the end of the text.
        column: usize,
        /// What is wrong there.
        message: String,
    },
    /// Writing to an output stream failed.
    #[error("write failed: {0}")]
    Write(#[from] std::io::Error),
}

impl Error {
    /// A parse error at `location`.
    pub fn parse(location: Location, message: impl Into<String>) -> Self {
        Error::Parse {
            location,
            message: message.into(),
        }
    }

    /// An invalid-argument error.
    pub fn invalid(what: &'static str, message: impl Into<String>) -> Self {
        Error::Invalid {
            what,
            message: message.into(),
        }
    }

    /// An expression error at 1-based `column` of `expression`.
    pub fn expression(
        expression: impl Into<String>,
        column: usize,
        message: impl Into<String>,
    ) -> Self {
        Error::Expression {
            expression: expression.into(),
            column,
            message: message.into(),
        }
    }

    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }
}

/// The expression indented on one line and a caret under 1-based `column` on the next; a long
/// expression (more than 100 characters: 5,000 definitions in one `-d`) is cut to the 80
/// characters around the column, with `…` where it was cut.
fn quoted_with_caret(expression: &str, column: usize) -> String {
    const LONG: usize = 100;
    const HALF: usize = 40;
    let chars: Vec<char> = expression.chars().collect();
    if chars.len() <= LONG {
        return format!("  {expression}\n  {}", caret_line(column));
    }
    let at = column.saturating_sub(1).min(chars.len());
    let start = at.saturating_sub(HALF);
    let end = (at + HALF).min(chars.len());
    let mut line: String = if start > 0 {
        "…".into()
    } else {
        String::new()
    };
    let caret_column = column - start + usize::from(start > 0);
    line.extend(&chars[start..end]);
    if end < chars.len() {
        line.push('…');
    }
    format!("  {line}\n  {}", caret_line(caret_column))
}

/// A line with a caret under 1-based `column`.
fn caret_line(column: usize) -> String {
    let mut s = " ".repeat(column.saturating_sub(1));
    s.push('^');
    s
}

/// `Result` with the crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
