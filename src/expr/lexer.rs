//! The lexer: gnuplot expression text to tokens, each with its 1-based column (in characters).

use crate::error::{Error, Result};

/// One token of an expression.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Tok {
    /// A real literal (`1.5`, `1e-3`, `.5`, or digits too large for an integer).
    Num(f64),
    /// An integer literal: digits only (`12`), as gnuplot keeps them apart from reals.
    Int(i64),
    /// A name: letters, digits and `_`, not starting with a digit.
    Ident(String),
    /// An operator or punctuation mark, as written.
    Op(&'static str),
    /// The end of the text.
    End,
}

/// A token and the 1-based column where it starts.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Token {
    pub tok: Tok,
    pub column: usize,
}

/// Operators, longest first so that `**` wins over `*`.
const OPS: &[&str] = &[
    "**", "<=", ">=", "==", "!=", "&&", "||", "+", "-", "*", "/", "%", "!", "<", ">", "=", "?",
    ":", "(", ")", ",", ";", "{", "}",
];

/// Splits `text` into tokens; the last one is [`Tok::End`] at one past the last column.
///
/// `column_offset` is added to every column (for pieces of a longer text); `full` is the text
/// that errors quote.
pub(crate) fn tokenize(text: &str, column_offset: usize, full: &str) -> Result<Vec<Token>> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let column = i + 1 + column_offset;
        if c.is_whitespace() {
            i += 1;
            continue;
        }
        if c.is_ascii_digit() || (c == '.' && chars.get(i + 1).is_some_and(|d| d.is_ascii_digit()))
        {
            let start = i;
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
            if i < chars.len() && chars[i] == '.' {
                i += 1;
                while i < chars.len() && chars[i].is_ascii_digit() {
                    i += 1;
                }
            }
            // An exponent only when digits follow `e`, `e+` or `e-`.
            if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                let mut j = i + 1;
                if j < chars.len() && (chars[j] == '+' || chars[j] == '-') {
                    j += 1;
                }
                if j < chars.len() && chars[j].is_ascii_digit() {
                    while j < chars.len() && chars[j].is_ascii_digit() {
                        j += 1;
                    }
                    i = j;
                }
            }
            let literal: String = chars[start..i].iter().collect();
            let value: f64 = literal
                .parse()
                .map_err(|_| Error::expression(full, column, format!("bad number `{literal}`")))?;
            if !value.is_finite() {
                return Err(Error::expression(
                    full,
                    column,
                    format!("number `{literal}` is too large"),
                ));
            }
            let integer = literal.bytes().all(|b| b.is_ascii_digit());
            let tok = match literal.parse::<i64>() {
                Ok(n) if integer => Tok::Int(n),
                _ => Tok::Num(value),
            };
            out.push(Token { tok, column });
            continue;
        }
        if c.is_alphabetic() || c == '_' {
            let start = i;
            while i < chars.len() && (chars[i].is_alphanumeric() || chars[i] == '_') {
                i += 1;
            }
            out.push(Token {
                tok: Tok::Ident(chars[start..i].iter().collect()),
                column,
            });
            continue;
        }
        let op = OPS.iter().find(|op| {
            op.chars()
                .enumerate()
                .all(|(k, oc)| chars.get(i + k) == Some(&oc))
        });
        match op {
            Some(op) => {
                out.push(Token {
                    tok: Tok::Op(op),
                    column,
                });
                i += op.chars().count();
            }
            None => {
                let message = match c {
                    '&' | '|' | '^' | '~' => {
                        format!("bitwise operator `{c}` is not supported")
                    }
                    _ => format!("unexpected character `{c}`"),
                };
                return Err(Error::expression(full, column, message));
            }
        }
    }
    out.push(Token {
        tok: Tok::End,
        column: chars.len() + 1 + column_offset,
    });
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toks(s: &str) -> Vec<Tok> {
        tokenize(s, 0, s)
            .unwrap()
            .into_iter()
            .map(|t| t.tok)
            .collect()
    }

    #[test]
    fn numbers_in_every_form() {
        assert_eq!(toks("1"), vec![Tok::Int(1), Tok::End]);
        assert_eq!(toks("99999999999999999999"), vec![Tok::Num(1e20), Tok::End]);
        assert_eq!(toks("1.5"), vec![Tok::Num(1.5), Tok::End]);
        assert_eq!(toks("1e-3"), vec![Tok::Num(1e-3), Tok::End]);
        assert_eq!(toks(".5"), vec![Tok::Num(0.5), Tok::End]);
        assert_eq!(toks("2."), vec![Tok::Num(2.0), Tok::End]);
        assert_eq!(toks("1E+2"), vec![Tok::Num(100.0), Tok::End]);
        // `e` without digits is not an exponent.
        assert_eq!(
            toks("2e"),
            vec![Tok::Int(2), Tok::Ident("e".into()), Tok::End]
        );
    }

    #[test]
    fn operators_longest_first_with_columns() {
        let t = tokenize("a**-b != 3", 0, "").unwrap();
        let cols: Vec<usize> = t.iter().map(|t| t.column).collect();
        assert_eq!(cols, vec![1, 2, 4, 5, 7, 10, 11]);
        assert_eq!(t[1].tok, Tok::Op("**"));
        assert_eq!(t[4].tok, Tok::Op("!="));
    }

    #[test]
    fn bad_characters_name_their_column() {
        match tokenize("1 & 2", 0, "1 & 2") {
            Err(Error::Expression { column, .. }) => assert_eq!(column, 3),
            other => panic!("{other:?}"),
        }
        assert!(tokenize("1e999", 0, "1e999").is_err());
        assert!(tokenize("x $", 0, "x $").is_err());
    }
}
