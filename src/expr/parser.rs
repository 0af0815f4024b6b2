//! The parser: tokens to an [`Expr`] tree, by precedence climbing.
//!
//! Precedence, lowest first (gnuplot's, from its `parse.c` grammar):
//!
//! | level | operators | associativity |
//! | --- | --- | --- |
//! | 1 | `a ? b : c` | right |
//! | 2 | `\|\|` | left, short-circuit |
//! | 3 | `&&` | left, short-circuit |
//! | 4 | `==` `!=` | left |
//! | 5 | `<` `<=` `>` `>=` | left |
//! | 6 | `+` `-` | left |
//! | 7 | `*` `/` `%` | left |
//! | 8 | unary `-` `+` `!` | prefix |
//! | 9 | `**` | right; its right operand may be unary (`2**-1`) |
//! | 10 | postfix `!` (factorial) | postfix |
//!
//! So `-2**2` is `-(2**2) = -4`, `2**3**2 = 2**9`, `-3!` is `-(3!)`, `2**3!` is `2**6`.
//!
//! Depth is bounded: the parser's recursion (parentheses, calls, unary chains, `**` chains)
//! counts against `max_depth`, so that `((((…` ten thousand deep is an error and never a stack
//! overflow; the depth of the tree (which a flat chain `1+1+…` also makes deep) is bounded by
//! [`CHAIN_FACTOR`] times `max_depth`. One level of parentheses costs about 10 KB of stack in an
//! unoptimised build (five recursive frames), much less optimised.

use super::lexer::{Tok, Token};

/// How many times `max_depth` the tree may be deep: a flat chain `1+1+…+1` is not nesting (it
/// costs no parser recursion) but every later pass walks its tree recursively, so its length is
/// bounded too (1024 operations with the default `max_depth`, which fits a 2 MiB thread stack).
pub(crate) const CHAIN_FACTOR: usize = 16;
use crate::error::{Error, Result};
use std::fmt;

/// A unary operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum UnOp {
    /// `-a`
    Neg,
    /// `!a`, logical not: 1 when `a == 0`, else 0.
    Not,
    /// `a!`, factorial (`gamma(a + 1)`).
    Fact,
}

/// A binary operator (the short-circuit ones are separate [`ExprKind`]s).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Pow,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
}

impl BinOp {
    pub(crate) fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::Rem => "%",
            BinOp::Pow => "**",
            BinOp::Lt => "<",
            BinOp::Le => "<=",
            BinOp::Gt => ">",
            BinOp::Ge => ">=",
            BinOp::Eq => "==",
            BinOp::Ne => "!=",
        }
    }
}

/// The kinds of expression node.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum ExprKind {
    Num(f64),
    Int(i64),
    /// A complex constant `{re, im}`.
    Complex(f64, f64),
    Var(String),
    Unary(UnOp, Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    And(Box<Expr>, Box<Expr>),
    Or(Box<Expr>, Box<Expr>),
    Cond(Box<Expr>, Box<Expr>, Box<Expr>),
    Call(String, Vec<Expr>),
}

/// A parsed expression: a tree whose nodes remember their 1-based column.
///
/// `Display` prints it fully parenthesised, in a form that parses back to the same tree.
#[derive(Debug, Clone, PartialEq)]
pub struct Expr {
    pub(crate) kind: ExprKind,
    pub(crate) column: usize,
    /// Depth of the tree below and including this node.
    pub(crate) depth: usize,
}

impl Expr {
    /// The 1-based column where this expression starts in its text.
    pub fn column(&self) -> usize {
        self.column
    }
}

impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.kind {
            // `{:?}` prints the shortest text that reads back as the same f64.
            ExprKind::Num(v) => write!(f, "{v:?}"),
            ExprKind::Int(n) => write!(f, "{n}"),
            ExprKind::Complex(re, im) => write!(f, "{{{re:?}, {im:?}}}"),
            ExprKind::Var(name) => write!(f, "{name}"),
            ExprKind::Unary(UnOp::Neg, a) => write!(f, "(-{a})"),
            ExprKind::Unary(UnOp::Not, a) => write!(f, "(!{a})"),
            ExprKind::Unary(UnOp::Fact, a) => write!(f, "({a}!)"),
            ExprKind::Binary(op, a, b) => write!(f, "({a} {} {b})", op.symbol()),
            ExprKind::And(a, b) => write!(f, "({a} && {b})"),
            ExprKind::Or(a, b) => write!(f, "({a} || {b})"),
            ExprKind::Cond(c, a, b) => write!(f, "({c} ? {a} : {b})"),
            ExprKind::Call(name, args) => {
                write!(f, "{name}(")?;
                for (i, a) in args.iter().enumerate() {
                    if i > 0 {
                        write!(f, ", ")?;
                    }
                    write!(f, "{a}")?;
                }
                write!(f, ")")
            }
        }
    }
}

/// A recursive-descent parser over a token list.
pub(crate) struct Parser<'a> {
    tokens: &'a [Token],
    pos: usize,
    full: &'a str,
    max_depth: usize,
    recursion: usize,
}

impl<'a> Parser<'a> {
    /// A parser over `tokens` (ending with [`Tok::End`]); errors quote `full`.
    pub(crate) fn new(tokens: &'a [Token], full: &'a str, max_depth: usize) -> Self {
        Parser {
            tokens,
            pos: 0,
            full,
            max_depth,
            recursion: 0,
        }
    }

    /// The current token.
    pub(crate) fn peek(&self) -> &Token {
        &self.tokens[self.pos.min(self.tokens.len() - 1)]
    }

    /// Moves past the current token.
    pub(crate) fn bump(&mut self) {
        if self.pos + 1 < self.tokens.len() {
            self.pos += 1;
        }
    }

    /// An error at `column`.
    pub(crate) fn error(&self, column: usize, message: impl Into<String>) -> Error {
        Error::expression(self.full, column, message)
    }

    fn describe(tok: &Tok) -> String {
        match tok {
            Tok::Num(v) => format!("number `{v}`"),
            Tok::Int(n) => format!("number `{n}`"),
            Tok::Ident(s) => format!("`{s}`"),
            Tok::Op(s) => format!("`{s}`"),
            Tok::End => "end of expression".to_string(),
        }
    }

    /// Consumes `op` or fails with "expected `op`".
    #[inline(never)]
    pub(crate) fn expect(&mut self, op: &'static str, context: &str) -> Result<()> {
        let t = self.peek();
        if t.tok == Tok::Op(op) {
            self.bump();
            Ok(())
        } else {
            Err(self.error(
                t.column,
                format!(
                    "expected `{op}` {context}, found {}",
                    Self::describe(&t.tok)
                ),
            ))
        }
    }

    /// Parses a whole expression and requires the end of the tokens after it.
    pub(crate) fn parse_complete(&mut self) -> Result<Expr> {
        if self.peek().tok == Tok::End {
            return Err(self.error(self.peek().column, "empty expression"));
        }
        let e = self.expression()?;
        let t = self.peek();
        if t.tok != Tok::End {
            return Err(self.error(
                t.column,
                format!("unexpected {} after the expression", Self::describe(&t.tok)),
            ));
        }
        Ok(e)
    }

    #[inline(never)]
    fn enter(&mut self) -> Result<()> {
        self.recursion += 1;
        if self.recursion > self.max_depth {
            Err(self.error(
                self.peek().column,
                format!(
                    "expression nested deeper than {} (parentheses, calls, unary or `**` chains)",
                    self.max_depth
                ),
            ))
        } else {
            Ok(())
        }
    }

    #[inline(never)]
    fn node(&self, kind: ExprKind, column: usize) -> Result<Expr> {
        let depth = 1 + match &kind {
            ExprKind::Num(_) | ExprKind::Int(_) | ExprKind::Complex(..) | ExprKind::Var(_) => 0,
            ExprKind::Unary(_, a) => a.depth,
            ExprKind::Binary(_, a, b) | ExprKind::And(a, b) | ExprKind::Or(a, b) => {
                a.depth.max(b.depth)
            }
            ExprKind::Cond(c, a, b) => c.depth.max(a.depth).max(b.depth),
            ExprKind::Call(_, args) => args.iter().map(|a| a.depth).max().unwrap_or(0),
        };
        let longest = self.max_depth.saturating_mul(CHAIN_FACTOR);
        if depth > longest {
            return Err(self.error(
                column,
                format!(
                    "expression more than {longest} operations deep (a chain that long is refused)"
                ),
            ));
        }
        Ok(Expr {
            kind,
            column,
            depth,
        })
    }

    /// `ternary := binary(1) [ '?' ternary ':' ternary ]`
    pub(crate) fn expression(&mut self) -> Result<Expr> {
        self.enter()?;
        let cond = self.binary(1)?;
        let result = if self.peek().tok == Tok::Op("?") {
            let column = self.peek().column;
            self.bump();
            let a = self.expression()?;
            self.expect(":", "in `?:`")?;
            let b = self.expression()?;
            self.node(
                ExprKind::Cond(Box::new(cond), Box::new(a), Box::new(b)),
                column,
            )?
        } else {
            cond
        };
        self.recursion -= 1;
        Ok(result)
    }

    fn binary_op(tok: &Tok) -> Option<(usize, &'static str)> {
        let Tok::Op(op) = tok else { return None };
        let level = match *op {
            "||" => 1,
            "&&" => 2,
            "==" | "!=" => 3,
            "<" | "<=" | ">" | ">=" => 4,
            "+" | "-" => 5,
            "*" | "/" | "%" => 6,
            _ => return None,
        };
        Some((level, op))
    }

    /// Left-associative binary operators of level `min` and above.
    fn binary(&mut self, min: usize) -> Result<Expr> {
        let mut lhs = self.unary()?;
        while let Some((level, op)) = Self::binary_op(&self.peek().tok) {
            if level < min {
                break;
            }
            let column = self.peek().column;
            self.bump();
            self.enter()?;
            let rhs = self.binary(level + 1)?;
            self.recursion -= 1;
            lhs = self.combine(op, lhs, rhs, column)?;
        }
        Ok(lhs)
    }

    /// Builds the node for binary operator `op` (kept out of the recursive path's frames).
    #[inline(never)]
    fn combine(&self, op: &str, lhs: Expr, rhs: Expr, column: usize) -> Result<Expr> {
        let (a, b) = (Box::new(lhs), Box::new(rhs));
        let kind = match op {
            "||" => ExprKind::Or(a, b),
            "&&" => ExprKind::And(a, b),
            _ => ExprKind::Binary(
                match op {
                    "==" => BinOp::Eq,
                    "!=" => BinOp::Ne,
                    "<" => BinOp::Lt,
                    "<=" => BinOp::Le,
                    ">" => BinOp::Gt,
                    ">=" => BinOp::Ge,
                    "+" => BinOp::Add,
                    "-" => BinOp::Sub,
                    "*" => BinOp::Mul,
                    "/" => BinOp::Div,
                    _ => BinOp::Rem,
                },
                a,
                b,
            ),
        };
        self.node(kind, column)
    }

    /// `unary := ('-' | '+' | '!') unary | power`
    fn unary(&mut self) -> Result<Expr> {
        let t = self.peek().clone();
        let op = match t.tok {
            Tok::Op("-") => Some(UnOp::Neg),
            Tok::Op("!") => Some(UnOp::Not),
            Tok::Op("+") => None,
            _ => return self.power(),
        };
        self.bump();
        self.enter()?;
        let a = self.unary()?;
        self.recursion -= 1;
        match op {
            Some(op) => self.node(ExprKind::Unary(op, Box::new(a)), t.column),
            None => Ok(a),
        }
    }

    /// `power := postfix [ '**' unary ]`, `postfix := primary '!'*`
    fn power(&mut self) -> Result<Expr> {
        let mut base = self.primary()?;
        while self.peek().tok == Tok::Op("!") {
            let column = self.peek().column;
            self.bump();
            base = self.node(ExprKind::Unary(UnOp::Fact, Box::new(base)), column)?;
        }
        if self.peek().tok == Tok::Op("**") {
            let column = self.peek().column;
            self.bump();
            self.enter()?;
            let exponent = self.unary()?;
            self.recursion -= 1;
            base = self.node(
                ExprKind::Binary(BinOp::Pow, Box::new(base), Box::new(exponent)),
                column,
            )?;
        }
        Ok(base)
    }

    /// The arguments of a call after its `(`.
    fn call(&mut self, name: String, column: usize) -> Result<Expr> {
        let mut args = Vec::new();
        if self.peek().tok == Tok::Op(")") {
            self.bump();
        } else {
            loop {
                args.push(self.expression()?);
                if self.peek().tok == Tok::Op(",") {
                    self.bump();
                    continue;
                }
                if self.peek().tok != Tok::Op(")") {
                    return Err(self.unclosed_call(&name));
                }
                self.bump();
                break;
            }
        }
        self.node(ExprKind::Call(name, args), column)
    }

    #[inline(never)]
    #[cold]
    fn unclosed_call(&self, name: &str) -> Error {
        let t = self.peek();
        self.error(
            t.column,
            format!(
                "expected `)` to close the call to `{name}`, found {}",
                Self::describe(&t.tok)
            ),
        )
    }

    /// A complex constant after its `{`: `{re, im}`, each part a number with an optional sign
    /// (gnuplot takes constants only).
    fn complex(&mut self, column: usize) -> Result<Expr> {
        self.bump();
        let re = self.signed_number()?;
        self.expect(",", "between the parts of a complex constant `{re, im}`")?;
        let im = self.signed_number()?;
        self.expect("}", "to close the complex constant `{re, im}`")?;
        self.node(ExprKind::Complex(re, im), column)
    }

    fn signed_number(&mut self) -> Result<f64> {
        let sign = match self.peek().tok {
            Tok::Op("-") => -1.0,
            Tok::Op("+") => 1.0,
            _ => 0.0,
        };
        if sign != 0.0 {
            self.bump();
        }
        let t = self.peek().clone();
        let v = match t.tok {
            Tok::Num(v) => v,
            Tok::Int(n) => n as f64,
            other => {
                return Err(self.error(
                    t.column,
                    format!(
                        "expected a number in the complex constant `{{re, im}}`, found {}",
                        Self::describe(&other)
                    ),
                ))
            }
        };
        self.bump();
        Ok(if sign < 0.0 { -v } else { v })
    }

    /// Numbers, names, calls `f(a, b)` and parentheses.
    fn primary(&mut self) -> Result<Expr> {
        let t = self.peek().clone();
        match t.tok {
            Tok::Num(v) => {
                self.bump();
                self.node(ExprKind::Num(v), t.column)
            }
            Tok::Int(n) => {
                self.bump();
                self.node(ExprKind::Int(n), t.column)
            }
            Tok::Ident(name) => {
                self.bump();
                if self.peek().tok != Tok::Op("(") {
                    return self.node(ExprKind::Var(name), t.column);
                }
                self.bump();
                self.call(name, t.column)
            }
            Tok::Op("{") => self.complex(t.column),
            Tok::Op("(") => {
                self.bump();
                let e = self.expression()?;
                self.expect(")", "to close `(`")?;
                Ok(e)
            }
            Tok::End => Err(self.error(t.column, "expression ends where a value was expected")),
            other => Err(self.error(
                t.column,
                format!("expected a value, found {}", Self::describe(&other)),
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::lexer::tokenize;
    use super::*;

    fn parse(s: &str) -> Result<Expr> {
        let t = tokenize(s, 0, s)?;
        Parser::new(&t, s, 64).parse_complete()
    }

    fn shown(s: &str) -> String {
        parse(s).unwrap().to_string()
    }

    fn column_of(r: Result<Expr>) -> (usize, String) {
        match r {
            Err(Error::Expression {
                column, message, ..
            }) => (column, message),
            other => panic!("expected an expression error, got {other:?}"),
        }
    }

    #[test]
    fn precedence_table() {
        assert_eq!(shown("-2**2"), "(-(2 ** 2))");
        assert_eq!(shown("2**3**2"), "(2 ** (3 ** 2))");
        assert_eq!(shown("2**-1"), "(2 ** (-1))");
        assert_eq!(shown("-3!"), "(-(3!))");
        assert_eq!(shown("2**3!"), "(2 ** (3!))");
        assert_eq!(shown("1+2*3"), "(1 + (2 * 3))");
        assert_eq!(shown("1-2-3"), "((1 - 2) - 3)");
        assert_eq!(shown("8/4/2"), "((8 / 4) / 2)");
        assert_eq!(shown("1<2==1"), "((1 < 2) == 1)");
        assert_eq!(shown("a||b&&c"), "(a || (b && c))");
        assert_eq!(shown("a==b&&c!=d"), "((a == b) && (c != d))");
        assert_eq!(shown("a?b:c?d:e"), "(a ? b : (c ? d : e))");
        assert_eq!(shown("!a+b"), "((!a) + b)");
        assert_eq!(shown("x>0 ? x : 0"), "((x > 0) ? x : 0)");
        assert_eq!(shown("(n-k)!"), "((n - k)!)");
        assert_eq!(shown("f(1, g(2), h())"), "f(1, g(2), h())");
        assert_eq!(shown("+x"), "x");
    }

    #[test]
    fn error_columns() {
        let (c, m) = column_of(parse("sin(x"));
        assert_eq!(c, 6);
        assert!(m.contains("expected `)`"), "{m}");
        let (c, m) = column_of(parse("1 + 2 )"));
        assert_eq!(c, 7);
        assert!(m.contains("unexpected"), "{m}");
        let (c, m) = column_of(parse(""));
        assert_eq!((c, m.as_str()), (1, "empty expression"));
        let (c, _) = column_of(parse("   "));
        assert_eq!(c, 4);
        let (c, _) = column_of(parse("1 +"));
        assert_eq!(c, 4);
        let (c, _) = column_of(parse("a ? b"));
        assert_eq!(c, 6);
        let (c, _) = column_of(parse("2 * * 3"));
        assert_eq!(c, 5);
    }

    #[test]
    fn nesting_limit_is_an_error_not_a_stack_overflow() {
        for text in [
            "(".repeat(10_000) + "1" + &")".repeat(10_000),
            "-".repeat(10_000) + "1",
            "2**".repeat(10_000) + "1",
            "sin(".repeat(10_000) + "1" + &")".repeat(10_000),
            "a?".repeat(10_000) + "1" + &":2".repeat(10_000),
        ] {
            let (_, m) = column_of(parse(&text));
            assert!(m.contains("nested deeper than 64"), "{m}");
        }
        // Just inside the limit parses.
        let ok = "(".repeat(60) + "1" + &")".repeat(60);
        assert!(parse(&ok).is_ok());
        // A flat chain is no nesting: long ones parse, a very long one is refused.
        let ok = "1".to_string() + &"+1".repeat(1000);
        assert!(parse(&ok).is_ok());
        let (_, m) = column_of(parse(&("1".to_string() + &"+1".repeat(10_000))));
        assert!(m.contains("more than 1024 operations deep"), "{m}");
    }

    #[test]
    fn display_round_trips() {
        for s in [
            "-2**2",
            "comb(n,k) + n!/(k!*(n-k)!)",
            "1e-300*x",
            "a?b:c",
            "!(x==0)||y<=3%2",
        ] {
            let a = parse(s).unwrap();
            let b = parse(&a.to_string()).unwrap();
            assert_eq!(a.to_string(), b.to_string());
        }
    }
}
