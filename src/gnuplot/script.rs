//! A gnuplot script as statements: lines continued with `\`, `#` comments outside strings,
//! `;` between commands, `{ … }` blocks of `if`/`do` kept whole, and datablocks
//! (`$name << EOD` … `EOD`) kept as raw lines.
//!
//! The text is first joined (a `\` at the end of a line removes the line break), with a map from
//! every byte of the joined text back to its physical line, so that an error anywhere in a
//! statement names the line the user sees.

use super::GnuplotError;

/// A script's text after joining continued lines, with its name for messages.
#[derive(Debug, Clone)]
pub struct Script {
    /// The file name (or `-e`, `<stdin>`) that messages quote.
    pub name: String,
    /// The joined text.
    pub text: String,
    /// The 1-based physical line of every byte of `text`.
    line_of: Vec<usize>,
    /// A subcommand's flags, not a script ([`Script::flags`]).
    from_flags: bool,
}

/// One unit of work: a command (a byte range of the script's text) or a datablock.
#[derive(Debug, Clone, PartialEq)]
pub enum Statement {
    /// A command, possibly with `{ … }` blocks inside; `start..end` in [`Script::text`].
    Command {
        /// First byte.
        start: usize,
        /// One past the last byte.
        end: usize,
    },
    /// `$name << EOD` followed by raw lines up to the terminator.
    Datablock {
        /// The name with its `$`.
        name: String,
        /// The lines between the header and the terminator.
        lines: Vec<String>,
        /// Where the header starts in [`Script::text`].
        start: usize,
    },
}

impl Script {
    /// Joins continued lines of `text`.
    pub fn new(name: impl Into<String>, text: &str) -> Self {
        let mut joined = String::with_capacity(text.len());
        let mut line_of = Vec::with_capacity(text.len());
        for (i, raw) in text.split('\n').enumerate() {
            let line = raw.strip_suffix('\r').unwrap_or(raw);
            let (body, continued) = match line.strip_suffix('\\') {
                Some(b) => (b, true),
                None => (line, false),
            };
            joined.push_str(body);
            line_of.extend(std::iter::repeat_n(i + 1, body.len()));
            if !continued {
                joined.push('\n');
                line_of.push(i + 1);
            }
        }
        Self {
            name: name.into(),
            text: joined,
            line_of,
            from_flags: false,
        }
    }

    /// No text: the command line flags of a subcommand (`trazo plot`, `splot`, `table`) that
    /// draws through the session. Errors of its commands are not placed in a text: they are
    /// returned as they are, without a quote of the text and a caret.
    pub fn flags(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            text: String::new(),
            line_of: Vec::new(),
            from_flags: true,
        }
    }

    /// Whether this is a subcommand's flags ([`Script::flags`]), not a script.
    pub fn is_flags(&self) -> bool {
        self.from_flags
    }

    /// The same script counted from line `first` (text typed at a prompt, line by line).
    #[must_use]
    pub fn starting_at(mut self, first: usize) -> Self {
        for line in &mut self.line_of {
            *line += first.saturating_sub(1);
        }
        self
    }

    /// The physical line of byte `offset` of [`text`](Self::text).
    pub fn line(&self, offset: usize) -> usize {
        self.line_of
            .get(offset.min(self.line_of.len().saturating_sub(1)))
            .copied()
            .unwrap_or(1)
    }

    /// The whole text split into statements.
    ///
    /// # Errors
    /// An unterminated string, an unbalanced `}` or a `{` never closed, a datablock without
    /// its terminator.
    pub fn statements(&self) -> Result<Vec<Statement>, GnuplotError> {
        self.statements_in(0, self.text.len())
    }

    /// The statements of the byte range `start..end` (a block's body).
    ///
    /// # Errors
    /// As [`statements`](Self::statements).
    pub fn statements_in(&self, start: usize, end: usize) -> Result<Vec<Statement>, GnuplotError> {
        let bytes = self.text.as_bytes();
        let mut out = Vec::new();
        let mut i = start;
        let mut cmd_start = start;
        let mut depth = 0usize;
        let mut open_at = start;
        let push = |out: &mut Vec<Statement>, a: usize, b: usize| {
            let piece = &self.text[a..b];
            let lead = piece.len() - piece.trim_start().len();
            let trail = piece.len() - piece.trim_end().len();
            if a + lead < b - trail {
                out.push(Statement::Command {
                    start: a + lead,
                    end: b - trail,
                });
            }
        };
        while i < end {
            let c = bytes[i];
            if depth == 0 && c == b'$' && self.text[cmd_start..i].trim().is_empty() {
                if let Some((name, terminator)) = datablock_header(&self.text[i..end]) {
                    let at = i;
                    let header_end = self.text[at..end].find('\n').map_or(end, |k| at + k);
                    let mut lines = Vec::new();
                    let mut k = (header_end + 1).min(end);
                    let mut closed = false;
                    while k < end {
                        let line_end = self.text[k..end].find('\n').map_or(end, |n| k + n);
                        let line = &self.text[k..line_end];
                        k = (line_end + 1).min(end);
                        if line.trim() == terminator {
                            closed = true;
                            break;
                        }
                        lines.push(line.to_string());
                    }
                    if !closed {
                        return Err(self.error_at(
                            at,
                            at,
                            header_end,
                            format!("datablock {name}: no line `{terminator}` ends it"),
                        ));
                    }
                    out.push(Statement::Datablock {
                        name,
                        lines,
                        start: at,
                    });
                    i = k;
                    cmd_start = k;
                    continue;
                }
            }
            match c {
                b'"' | b'\'' => {
                    i = self.skip_string(i, end)?;
                    continue;
                }
                b'#' => {
                    // A comment runs to the end of the line; the line break still ends the command.
                    let stop = self.text[i..end].find('\n').map_or(end, |k| i + k);
                    if depth == 0 {
                        push(&mut out, cmd_start, i);
                        cmd_start = stop;
                    } else {
                        // Inside a block the comment is blanked when the body is split again.
                    }
                    i = stop;
                    continue;
                }
                b'{' => {
                    if depth == 0 {
                        open_at = i;
                    }
                    depth += 1;
                }
                b'}' => {
                    if depth == 0 {
                        return Err(self.error_at(i, cmd_start, i + 1, "`}` without `{`".into()));
                    }
                    depth -= 1;
                }
                b';' | b'\n' if depth == 0 => {
                    push(&mut out, cmd_start, i);
                    cmd_start = i + 1;
                }
                _ => {}
            }
            i += 1;
        }
        if depth > 0 {
            return Err(self.error_at(
                open_at,
                cmd_start,
                end,
                "`{` is never closed by `}`".into(),
            ));
        }
        push(&mut out, cmd_start, end);
        Ok(out)
    }

    /// The index just past the string that starts at `i` (a quote); double-quoted strings
    /// take backslash escapes, single-quoted ones double their quote (`'it''s'`).
    fn skip_string(&self, i: usize, end: usize) -> Result<usize, GnuplotError> {
        let bytes = self.text.as_bytes();
        let quote = bytes[i];
        let mut k = i + 1;
        while k < end && bytes[k] != b'\n' {
            if quote == b'"' && bytes[k] == b'\\' {
                k += 2;
                continue;
            }
            if bytes[k] == quote {
                if quote == b'\'' && bytes.get(k + 1) == Some(&b'\'') {
                    k += 2;
                    continue;
                }
                return Ok(k + 1);
            }
            k += 1;
        }
        let line_start = self.text[..i].rfind('\n').map_or(0, |n| n + 1);
        let line_end = self.text[i..].find('\n').map_or(self.text.len(), |n| i + n);
        Err(self.error_at(i, line_start, line_end, "unterminated string".into()))
    }

    /// An error at byte `at` of the statement `start..end`.
    pub fn error_at(&self, at: usize, start: usize, end: usize, message: String) -> GnuplotError {
        let start = start.min(at);
        let end = end.max(start).min(self.text.len());
        // Quote only the physical line of the problem, as gnuplot does.
        let line_start = self.text[..at.min(self.text.len())]
            .rfind('\n')
            .map_or(0, |n| n + 1)
            .max(start.min(at));
        let line_end = self.text[at.min(end)..end]
            .find('\n')
            .map_or(end, |n| at.min(end) + n);
        let command = self.text[line_start..line_end.max(line_start)].to_string();
        let column = self.text[line_start..at.max(line_start).min(self.text.len())]
            .chars()
            .count()
            + 1;
        GnuplotError {
            file: self.name.clone(),
            line: if self.from_flags { 0 } else { self.line(at) },
            command,
            column,
            message,
        }
    }
}

/// `$name << WORD` (with optional blanks): the name and the terminator.
fn datablock_header(text: &str) -> Option<(String, String)> {
    let line = text.lines().next()?;
    let (name, rest) = line.split_once("<<")?;
    let name = name.trim();
    let valid = name.len() > 1
        && name[1..]
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_');
    let word = rest.trim();
    let word_ok = !word.is_empty() && word.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    (valid && word_ok).then(|| (name.to_string(), word.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn texts(s: &Script) -> Vec<String> {
        s.statements()
            .unwrap()
            .into_iter()
            .map(|st| match st {
                Statement::Command { start, end } => s.text[start..end].to_string(),
                Statement::Datablock { name, lines, .. } => format!("{name}:{}", lines.join("|")),
            })
            .collect()
    }

    #[test]
    fn semicolons_comments_and_continuations() {
        let s = Script::new(
            "a.gp",
            "set samples 10; print 1 # a comment; not a command\nplot sin(x),\\\n  cos(x)\nprint \"a;b#c\"\n",
        );
        assert_eq!(
            texts(&s),
            vec![
                "set samples 10",
                "print 1",
                "plot sin(x),  cos(x)",
                "print \"a;b#c\""
            ]
        );
        let st = s.statements().unwrap();
        let Statement::Command { start, .. } = st[2] else {
            panic!()
        };
        assert_eq!(s.line(start), 2);
        let Statement::Command { start, .. } = st[3] else {
            panic!()
        };
        assert_eq!(s.line(start), 4);
    }

    #[test]
    fn blocks_stay_whole_and_datablocks_are_raw() {
        let s = Script::new(
            "b.gp",
            "if (1) {\n print 1; print 2\n} else {\n print 3\n}\n$d << EOD\n1 2 # x; y\n3 4\nEOD\nprint 5",
        );
        let t = texts(&s);
        assert_eq!(t.len(), 3, "{t:?}");
        assert!(t[0].starts_with("if (1) {") && t[0].ends_with('}'));
        assert_eq!(t[1], "$d:1 2 # x; y|3 4");
        assert_eq!(t[2], "print 5");
    }

    #[test]
    fn unbalanced_input_names_its_line() {
        let e = Script::new("c.gp", "print 1\nprint \"abc\n")
            .statements()
            .unwrap_err();
        assert_eq!((e.line, e.column), (2, 7));
        assert!(e.message.contains("unterminated"));
        let e = Script::new("c.gp", "do for [i=1:2] {\nprint i\n")
            .statements()
            .unwrap_err();
        assert_eq!(e.line, 1);
        let e = Script::new("c.gp", "print 1 }").statements().unwrap_err();
        assert_eq!(e.column, 9);
        let e = Script::new("c.gp", "$d << EOD\n1 2\n")
            .statements()
            .unwrap_err();
        assert!(e.message.contains("EOD"));
        let e = Script::new("<stdin>", "print 'x\n")
            .starting_at(7)
            .statements()
            .unwrap_err();
        assert_eq!(e.line, 7);
    }
}
