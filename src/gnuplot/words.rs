//! The tokens of one gnuplot command, each with its byte span in the script text, and a cursor
//! over them with gnuplot's abbreviation rule (`sa$mples`: at least `sa`, at most `samples`).

use super::script::Script;
use super::GnuplotError;

/// What a token is.
#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    /// A name.
    Ident(String),
    /// A number literal.
    Number,
    /// A quoted string, its value with escapes resolved.
    Str(String),
    /// `$name` or `$3` (datablock or column).
    Dollar(String),
    /// Punctuation or an operator, as written.
    Op(String),
}

/// A token and where it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Word {
    /// What it is.
    pub kind: Kind,
    /// First byte in the script's text.
    pub start: usize,
    /// One past the last byte.
    pub end: usize,
}

const OPS: &[&str] = &[
    "**", "<=", ">=", "==", "!=", "&&", "||", "<<", ">>", "=~", "+", "-", "*", "/", "%", "!", "<",
    ">", "=", "?", ":", "(", ")", ",", "[", "]", "{", "}", "&", "|", "^", "~", ".", "@", ";",
];

/// Splits the command `start..end` of `script` into words.
///
/// # Errors
/// A character that starts no token.
pub fn words(script: &Script, start: usize, end: usize) -> Result<Vec<Word>, GnuplotError> {
    let text = &script.text;
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = start;
    while i < end {
        let c = bytes[i];
        if c.is_ascii_whitespace() {
            i += 1;
            continue;
        }
        if c == b'#' {
            // A comment inside a `{ … }` block runs to the end of its line.
            i = text[i..end].find('\n').map_or(end, |k| i + k);
            continue;
        }
        let s = i;
        let kind =
            if c.is_ascii_digit() || (c == b'.' && i + 1 < end && bytes[i + 1].is_ascii_digit()) {
                while i < end && bytes[i].is_ascii_digit() {
                    i += 1;
                }
                if i < end && bytes[i] == b'.' {
                    i += 1;
                    while i < end && bytes[i].is_ascii_digit() {
                        i += 1;
                    }
                }
                if i < end && (bytes[i] == b'e' || bytes[i] == b'E') {
                    let mut j = i + 1;
                    if j < end && (bytes[j] == b'+' || bytes[j] == b'-') {
                        j += 1;
                    }
                    if j < end && bytes[j].is_ascii_digit() {
                        i = j;
                        while i < end && bytes[i].is_ascii_digit() {
                            i += 1;
                        }
                    }
                }
                Kind::Number
            } else if c.is_ascii_alphabetic() || c == b'_' {
                while i < end && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                    i += 1;
                }
                Kind::Ident(text[s..i].to_string())
            } else if c == b'$' {
                i += 1;
                while i < end && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                    i += 1;
                }
                Kind::Dollar(text[s..i].to_string())
            } else if c == b'"' || c == b'\'' {
                let (value, next) = string_at(script, i, end)?;
                i = next;
                Kind::Str(value)
            } else if let Some(op) = OPS.iter().find(|op| text[i..end].starts_with(**op)) {
                i += op.len();
                Kind::Op(op.to_string())
            } else {
                let ch = text[i..].chars().next().unwrap_or('?');
                return Err(script.error_at(i, start, end, format!("unexpected character `{ch}`")));
            };
        out.push(Word {
            kind,
            start: s,
            end: i,
        });
    }
    Ok(out)
}

/// The value of the string starting at `i` and the index after it.
fn string_at(script: &Script, i: usize, end: usize) -> Result<(String, usize), GnuplotError> {
    let text = &script.text;
    let quote = text.as_bytes()[i] as char;
    let mut value = String::new();
    let mut chars = text[i + 1..end].char_indices();
    while let Some((k, c)) = chars.next() {
        if c == quote {
            if quote == '\'' && text[i + 1 + k + 1..end].starts_with('\'') {
                chars.next();
                value.push('\'');
                continue;
            }
            return Ok((value, i + 1 + k + 1));
        }
        if quote == '"' && c == '\\' {
            match chars.next().map(|(_, e)| e) {
                Some('n') => value.push('\n'),
                Some('t') => value.push('\t'),
                Some(other) => value.push(other),
                None => break,
            }
            continue;
        }
        value.push(c);
    }
    Err(script.error_at(i, i, end, "unterminated string".into()))
}

/// Whether `word` is an allowed abbreviation of `spec`, where `$` marks the shortest form
/// (`"sa$mples"` accepts `sa`, `sam`, … `samples`). Without `$` only the whole word matches.
pub fn abbreviates(word: &str, spec: &str) -> bool {
    match spec.split_once('$') {
        Some((head, tail)) => {
            let full = format!("{head}{tail}");
            word.len() >= head.len() && full.starts_with(word)
        }
        None => word == spec,
    }
}

/// A cursor over the words of one command.
#[derive(Debug)]
pub struct Cursor<'a> {
    /// The script the command is in.
    pub script: &'a Script,
    /// The words.
    pub words: Vec<Word>,
    /// The next word.
    pub pos: usize,
    /// The command's span.
    pub start: usize,
    /// One past its end.
    pub end: usize,
}

impl<'a> Cursor<'a> {
    /// The cursor at the first word of `start..end`.
    ///
    /// # Errors
    /// As [`words`].
    pub fn new(script: &'a Script, start: usize, end: usize) -> Result<Self, GnuplotError> {
        Ok(Self {
            script,
            words: words(script, start, end)?,
            pos: 0,
            start,
            end,
        })
    }

    /// The next word, if any.
    pub fn peek(&self) -> Option<&Word> {
        self.words.get(self.pos)
    }

    /// The word `k` ahead.
    pub fn peek_at(&self, k: usize) -> Option<&Word> {
        self.words.get(self.pos + k)
    }

    /// Whether every word has been used.
    pub fn at_end(&self) -> bool {
        self.pos >= self.words.len()
    }

    /// The byte offset of the next word (the command's end when none is left).
    pub fn offset(&self) -> usize {
        self.peek().map_or(self.end, |w| w.start)
    }

    /// The next word as a name.
    pub fn ident(&self) -> Option<&str> {
        match &self.peek()?.kind {
            Kind::Ident(s) => Some(s),
            _ => None,
        }
    }

    /// Whether the next word is the operator `op`.
    pub fn is_op(&self, op: &str) -> bool {
        matches!(self.peek(), Some(Word { kind: Kind::Op(o), .. }) if o == op)
    }

    /// Takes the operator `op` if it is next.
    pub fn eat_op(&mut self, op: &str) -> bool {
        let yes = self.is_op(op);
        if yes {
            self.pos += 1;
        }
        yes
    }

    /// Whether the next word is a name abbreviating `spec`.
    pub fn is(&self, spec: &str) -> bool {
        self.ident().is_some_and(|w| abbreviates(w, spec))
    }

    /// Takes the next word if it abbreviates `spec`.
    pub fn eat(&mut self, spec: &str) -> bool {
        let yes = self.is(spec);
        if yes {
            self.pos += 1;
        }
        yes
    }

    /// Requires the operator `op` next.
    ///
    /// # Errors
    /// Naming what was expected, at the next word.
    pub fn expect_op(&mut self, op: &str) -> Result<(), GnuplotError> {
        if self.eat_op(op) {
            Ok(())
        } else {
            Err(self.error(format!("expected `{op}`")))
        }
    }

    /// Takes a string literal if one is next.
    pub fn string(&mut self) -> Option<String> {
        match &self.peek()?.kind {
            Kind::Str(s) => {
                let s = s.clone();
                self.pos += 1;
                Some(s)
            }
            _ => None,
        }
    }

    /// An error at the next word (or the command's end).
    pub fn error(&self, message: impl Into<String>) -> GnuplotError {
        self.error_at(self.offset(), message)
    }

    /// An error at byte `at`.
    pub fn error_at(&self, at: usize, message: impl Into<String>) -> GnuplotError {
        self.script
            .error_at(at, self.start, self.end, message.into())
    }

    /// `e`, an error of this command's work, placed at byte `at` (its message under the command
    /// with a caret); as it is for a subcommand's flags ([`Script::flags`]), which have no text.
    pub fn placed(&self, at: usize, e: crate::Error) -> crate::Error {
        if self.script.is_flags() {
            e
        } else {
            self.error_at(at, e.to_string()).into()
        }
    }

    /// Requires that the command is over.
    ///
    /// # Errors
    /// At the first extra word.
    pub fn expect_end(&self) -> Result<(), GnuplotError> {
        if self.at_end() {
            Ok(())
        } else {
            Err(self.error("unexpected text at the end of the command"))
        }
    }

    /// The text from the next word to the end of the command, and takes it all.
    pub fn rest(&mut self) -> (usize, &'a str) {
        let at = self.offset();
        self.pos = self.words.len();
        (at, &self.script.text[at..self.end])
    }

    /// Takes the words of one expression and returns its byte span. The expression ends at
    /// the end of the command, at a `,` or `:` (when `stop_at_colon`) or `]` outside brackets,
    /// or where a name, number or string follows a complete operand (`sin(x) title …`).
    ///
    /// # Errors
    /// When no expression is there.
    pub fn expression(&mut self, stop_at_colon: bool) -> Result<(usize, usize), GnuplotError> {
        let first = self.pos;
        let mut depth = 0i32;
        let mut questions = 0usize;
        let mut after_operand = false;
        while let Some(w) = self.words.get(self.pos) {
            let operand = match &w.kind {
                Kind::Op(o) => {
                    match o.as_str() {
                        "(" | "[" | "{" => depth += 1,
                        ")" | "]" | "}" if depth == 0 => break,
                        ")" | "]" | "}" => depth -= 1,
                        "," if depth == 0 => break,
                        "?" if depth == 0 => questions += 1,
                        ":" if depth == 0 && questions > 0 => questions -= 1,
                        ":" if depth == 0 && stop_at_colon => break,
                        _ => {}
                    }
                    matches!(o.as_str(), ")" | "]" | "}") || (o == "!" && after_operand)
                }
                _ => {
                    if depth == 0 && after_operand {
                        break;
                    }
                    true
                }
            };
            // A postfix `!` keeps the operand complete.
            after_operand = operand;
            self.pos += 1;
        }
        if self.pos == first {
            return Err(self.error("expected an expression"));
        }
        Ok((self.words[first].start, self.words[self.pos - 1].end))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cursor(s: &Script) -> Cursor<'_> {
        Cursor::new(s, 0, s.text.trim_end().len()).unwrap()
    }

    #[test]
    fn abbreviations() {
        assert!(abbreviates("sa", "sa$mples"));
        assert!(abbreviates("samples", "sa$mples"));
        assert!(!abbreviates("s", "sa$mples"));
        assert!(!abbreviates("samplesx", "sa$mples"));
        assert!(abbreviates("with", "with"));
        assert!(!abbreviates("wit", "with"));
    }

    #[test]
    fn expressions_end_where_gnuplot_ends_them() {
        let s = Script::new("t", "t**2 with points, sin(x) t 'a b', a ? 1 : 2 :3]\n");
        let mut c = cursor(&s);
        let (a, b) = c.expression(false).unwrap();
        assert_eq!(&s.text[a..b], "t**2");
        assert!(c.eat("w$ith"));
        assert!(c.eat("p$oints"));
        assert!(c.eat_op(","));
        let (a, b) = c.expression(false).unwrap();
        assert_eq!(&s.text[a..b], "sin(x)");
        assert!(c.eat("t$itle"));
        assert_eq!(c.string().as_deref(), Some("a b"));
        assert!(c.eat_op(","));
        let (a, b) = c.expression(true).unwrap();
        assert_eq!(&s.text[a..b], "a ? 1 : 2");
        assert!(c.eat_op(":"));
        let (a, b) = c.expression(true).unwrap();
        assert_eq!(&s.text[a..b], "3");
        assert!(c.eat_op("]"));
        assert!(c.at_end());
    }

    #[test]
    fn strings_and_dollars() {
        let s = Script::new("t", r#"plot "a\"b" u ($1*2):2, 'it''s' , $data"#);
        let c = cursor(&s);
        let kinds: Vec<Kind> = c.words.iter().map(|w| w.kind.clone()).collect();
        assert_eq!(kinds[1], Kind::Str("a\"b".into()));
        assert_eq!(kinds[4], Kind::Dollar("$1".into()));
        assert!(kinds.contains(&Kind::Str("it's".into())));
        assert_eq!(kinds.last(), Some(&Kind::Dollar("$data".into())));
    }
}
