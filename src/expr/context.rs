//! [`Context`]: user constants and functions, definitions, compilation and a tree-walking
//! interpreter (the simple reference the compiled programs are tested and benchmarked against).

use super::builtins::{self, Builtin, Rng};
use super::compiled::{Compiled, Node};
use super::lexer::{tokenize, Tok};
use super::parser::{BinOp, Expr, ExprKind, Parser, UnOp};
use super::program::{Program, Scope};
use super::value::Value;
use crate::error::{Error, Result};
use std::collections::BTreeMap;
use std::sync::Arc;

/// The most parameters a user function may have (gnuplot's limit).
pub const MAX_PARAMS: usize = 5;

/// Limits for parsing and compiling.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Options {
    /// Deepest nesting accepted in a text (parentheses, operator chains, calls). Default 64.
    /// After user functions are expanded the limit is four times this. Each level costs stack
    /// (about 10 KB per parenthesis unoptimised): the default fits in a 2 MiB thread stack;
    /// raise it only on threads with larger stacks.
    pub max_depth: usize,
    /// Most nodes an expression may have after user functions are inlined (guards against
    /// definitions that double in size at each level). Default 1,000,000.
    pub max_nodes: usize,
    /// gnuplot's `set angles degrees`: `sin`, `cos`, `tan` take degrees and `asin`, `acos`,
    /// `atan`, `atan2`, `arg` give them (real arguments). Default radians.
    pub degrees: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            max_depth: 64,
            max_nodes: 1_000_000,
            degrees: false,
        }
    }
}

impl Options {
    /// Sets [`max_depth`](Self::max_depth).
    pub fn with_max_depth(mut self, max_depth: usize) -> Self {
        self.max_depth = max_depth;
        self
    }

    /// Sets [`max_nodes`](Self::max_nodes).
    pub fn with_max_nodes(mut self, max_nodes: usize) -> Self {
        self.max_nodes = max_nodes;
        self
    }
}

/// A user function: its parameters, its body and the text it was defined in.
#[derive(Debug, Clone)]
struct Function {
    params: Vec<String>,
    body: Expr,
    /// The text of the definitions it came from (shared by all of one `define_all`).
    source: Arc<str>,
}

/// User constants and functions, as gnuplot keeps them between commands.
///
/// ```
/// # fn main() -> trazo::Result<()> {
/// let mut ctx = trazo::expr::Context::new();
/// ctx.define_all("w = 2; f(x) = sin(w*x)")?;
/// let f = ctx.compile("f(x)/x", &["x"])?;
/// assert!((f.eval(&[1.5]) - (3.0f64).sin() / 1.5).abs() < 1e-15);
/// # Ok(()) }
/// ```
#[derive(Debug, Clone)]
pub struct Context {
    /// User constants: integers (`n = 5`), reals (`x = 5.0`) and complex values.
    vars: BTreeMap<String, Value>,
    funcs: BTreeMap<String, Function>,
    options: Options,
    rng: Rng,
}

impl Default for Context {
    fn default() -> Self {
        Self::new()
    }
}

fn is_ident(s: &str) -> bool {
    let mut c = s.chars();
    c.next().is_some_and(|c| c.is_alphabetic() || c == '_')
        && c.all(|c| c.is_alphanumeric() || c == '_')
}

impl Context {
    /// Whether angles are in degrees (gnuplot's `set angles degrees`).
    pub fn angles_degrees(&self) -> bool {
        self.options.degrees
    }

    /// Angles in degrees (`true`) or radians for the expressions compiled from now on.
    pub fn set_angles_degrees(&mut self, degrees: bool) {
        self.options.degrees = degrees;
    }

    /// A context with the constant `pi` and default [`Options`].
    pub fn new() -> Self {
        Self::with_options(Options::default())
    }

    /// A context with the constant `pi` and the given limits.
    pub fn with_options(options: Options) -> Self {
        let mut vars = BTreeMap::new();
        vars.insert("pi".to_string(), Value::Real(std::f64::consts::PI));
        vars.insert("NaN".to_string(), Value::Real(builtins::NAN_VALUE));
        Context {
            vars,
            funcs: BTreeMap::new(),
            options,
            rng: Rng::default(),
        }
    }

    /// The value of a user constant (the real part of a complex one).
    pub fn variable(&self, name: &str) -> Option<f64> {
        self.vars.get(name).map(|v| v.re())
    }

    /// The value of a user constant, integer, real or complex.
    pub fn value_of(&self, name: &str) -> Option<Value> {
        self.vars.get(name).copied()
    }

    pub(crate) fn has_function(&self, name: &str) -> bool {
        self.funcs.contains_key(name)
    }

    pub(crate) fn function_arity(&self, name: &str) -> Option<usize> {
        self.funcs.get(name).map(|f| f.params.len())
    }

    /// A user function's parameters, body and the text it was defined in.
    pub(crate) fn function_parts(&self, name: &str) -> Option<(&[String], &Expr, &str)> {
        self.funcs
            .get(name)
            .map(|f| (&f.params[..], &f.body, &*f.source))
    }

    /// Sets a constant from code.
    ///
    /// # Errors
    /// [`Error::Invalid`] when `name` is not a name or `value` is not finite.
    pub fn set_variable(&mut self, name: &str, value: f64) -> Result<()> {
        if !is_ident(name) {
            return Err(Error::invalid("variable name", format!("`{name}`")));
        }
        if !value.is_finite() {
            return Err(Error::invalid(
                "variable value",
                format!("{name} = {value}"),
            ));
        }
        self.vars.insert(name.to_string(), Value::Real(value));
        Ok(())
    }

    /// Sets an integer constant from code (a `do for` loop variable, as gnuplot's are).
    ///
    /// # Errors
    /// [`Error::Invalid`] when `name` is not a name.
    pub fn set_integer(&mut self, name: &str, value: i64) -> Result<()> {
        self.set_variable(name, 0.0)?;
        self.vars.insert(name.to_string(), Value::Int(value));
        Ok(())
    }

    /// Removes the user constant or function `name` (gnuplot's `undefine`); whether there was
    /// one.
    pub fn undefine(&mut self, name: &str) -> bool {
        let var = self.vars.remove(name).is_some();
        let func = self.funcs.remove(name).is_some();
        var || func
    }

    /// Parses `text` (no definitions) into a tree.
    ///
    /// # Errors
    /// [`Error::Expression`] with the column of the problem.
    pub fn parse(&self, text: &str) -> Result<Expr> {
        let tokens = tokenize(text, 0, text)?;
        Parser::new(&tokens, text, self.options.max_depth).parse_complete()
    }

    /// Runs every `;`-separated definition of `text` in order (empty pieces are skipped).
    ///
    /// # Errors
    /// As [`define`](Self::define); columns count from the start of the whole `text`, and the
    /// definitions before the failing one stay defined.
    pub fn define_all(&mut self, text: &str) -> Result<()> {
        let mut offset = 0;
        let shared: Arc<str> = Arc::from(text);
        for piece in text.split(';') {
            if !piece.trim().is_empty() {
                self.define_at(piece, offset, &shared)?;
            }
            offset += piece.chars().count() + 1;
        }
        Ok(())
    }

    /// Runs one definition: `name = expression` (evaluated now, as gnuplot does) or
    /// `name(a, b, ...) = expression` with 1 to 5 parameters.
    ///
    /// # Errors
    /// [`Error::Expression`]: bad syntax, a constant whose value is not finite, more than five
    /// or repeated parameters, redefining a built-in function, or, for a constant, any error of
    /// [`compile`](Self::compile) and an evaluation error. A function may call itself
    /// (gnuplot's recursion; see [`program`](super::program) for its limits).
    pub fn define(&mut self, text: &str) -> Result<()> {
        self.define_at(text, 0, &Arc::from(text))
    }

    fn define_at(&mut self, piece: &str, offset: usize, shared: &Arc<str>) -> Result<()> {
        let full: &str = shared;
        let tokens = tokenize(piece, offset, full)?;
        let err = |column: usize, m: String| Error::expression(full, column, m);
        let form = "expected `name = expression` or `name(a, b) = expression`";
        let (name, name_col) = match &tokens[0].tok {
            Tok::Ident(n) => (n.clone(), tokens[0].column),
            _ => return Err(err(tokens[0].column, form.to_string())),
        };
        let max_depth = self.options.max_depth;
        if tokens[1].tok == Tok::Op("=") {
            let mut p = Parser::new(&tokens[2..], full, max_depth);
            let body = p.parse_complete()?;
            let compiled = self.compile_expr(&body, full, &[])?;
            let value = compiled
                .eval_value(&[], &mut self.rng)
                .map_err(|m| err(tokens[2].column, m))?;
            if !(value.re().is_finite() && value.im().is_finite()) {
                return Err(err(
                    tokens[2].column,
                    format!(
                        "`{name}` would be {}; constants must be finite",
                        super::format_value(value)
                    ),
                ));
            }
            self.vars.insert(name, value);
            return Ok(());
        }
        if tokens[1].tok != Tok::Op("(") {
            return Err(err(tokens[1].column, form.to_string()));
        }
        let mut params: Vec<String> = Vec::new();
        let mut i = 2;
        loop {
            match &tokens[i].tok {
                Tok::Ident(p) if params.contains(p) => {
                    return Err(err(tokens[i].column, format!("parameter `{p}` repeated")))
                }
                Tok::Ident(p) => params.push(p.clone()),
                _ => {
                    return Err(err(
                        tokens[i].column,
                        "expected a parameter name".to_string(),
                    ))
                }
            }
            if params.len() > MAX_PARAMS {
                return Err(err(
                    tokens[i].column,
                    format!("a function takes at most {MAX_PARAMS} parameters"),
                ));
            }
            i += 1;
            match tokens[i].tok {
                Tok::Op(",") => i += 1,
                Tok::Op(")") => break,
                _ => return Err(err(tokens[i].column, "expected `,` or `)`".to_string())),
            }
        }
        if tokens[i + 1].tok != Tok::Op("=") {
            return Err(err(tokens[i + 1].column, form.to_string()));
        }
        if builtins::builtin(&name).is_some() {
            return Err(err(
                name_col,
                format!("`{name}` is a built-in function and cannot be redefined"),
            ));
        }
        let mut p = Parser::new(&tokens[i + 2..], full, max_depth);
        let body = p.parse_complete()?;
        self.funcs.insert(
            name,
            Function {
                params,
                body,
                source: Arc::clone(shared),
            },
        );
        Ok(())
    }

    /// Compiles `text` as a function of `params` (their values are passed to
    /// [`Compiled::eval`] in this order). The fast program inlines user functions and folds
    /// constants; the value program calls them (see [`Compiled`]).
    ///
    /// # Errors
    /// [`Error::Expression`]: syntax errors, an unknown variable or function, a wrong number of
    /// arguments (in every function the expression reaches), a chain of user functions nested
    /// past gnuplot's recursion limit, an expression too large after inlining, `%` or `!` on a
    /// value known to be real (the error then quotes the definition where it was found).
    /// [`Error::Invalid`] for a bad or repeated parameter name.
    pub fn compile(&self, text: &str, params: &[&str]) -> Result<Compiled> {
        for (i, p) in params.iter().enumerate() {
            if !is_ident(p) || params[..i].contains(p) {
                return Err(Error::invalid("parameter name", format!("`{p}`")));
            }
        }
        let e = self.parse(text)?;
        self.compile_expr(&e, text, params)
    }

    fn compile_expr(&self, e: &Expr, source: &str, params: &[&str]) -> Result<Compiled> {
        // The value program first: it finds every unknown name and wrong arity, in every
        // function the expression reaches, and refuses call chains past the recursion limit.
        let program = Program::compile(self, e, source, params)?;
        let mut x = Expander {
            ctx: self,
            next_slot: params.len() as u32,
            nodes: 0,
            calling: Vec::new(),
            unsupported: false,
        };
        let scope: Vec<(String, Node)> = params
            .iter()
            .enumerate()
            .map(|(i, p)| (p.to_string(), Node::Slot(i as u32)))
            .collect();
        let names = params.iter().map(|p| p.to_string()).collect();
        match x.expand(e, &scope, source, 0) {
            Ok(node) if !x.unsupported => Ok(Compiled::new(
                Some(&node),
                program,
                names,
                x.next_slot as usize,
            )),
            // Recursion, complex constants, mixed-type `?:` or a very deep expansion: only
            // the value program can run it.
            _ if x.unsupported => Ok(Compiled::new(None, program, names, 0)),
            Ok(_) => unreachable!("handled above"),
            Err(e) => Err(e),
        }
    }

    /// Compiles and evaluates `text` with no parameters, drawing `rand` values from the
    /// context's own generator (like gnuplot's `print`).
    ///
    /// # Errors
    /// As [`compile`](Self::compile).
    pub fn eval(&mut self, text: &str) -> Result<f64> {
        let c = self.compile(text, &[])?;
        Ok(c.eval_with(&[], &mut self.rng))
    }

    /// As [`eval`](Self::eval), with whether the value is an integer in gnuplot's sense (so
    /// that `print 2**62` shows `4611686018427387904`).
    ///
    /// # Errors
    /// As [`eval_value`](Self::eval_value).
    pub fn eval_typed(&mut self, text: &str) -> Result<(f64, bool)> {
        Ok(match self.eval_value(text)? {
            Value::Int(n) => (n as f64, true),
            v => (v.to_plot(super::DEFAULT_ZERO), false),
        })
    }

    /// Evaluates `text` as gnuplot's `print` does: an integer, a real or a complex value (see
    /// [`format_value`](super::format_value)). An undefined result is a NaN value, not an error.
    ///
    /// # Errors
    /// As [`compile`](Self::compile), and gnuplot's evaluation errors (`non-integer operand for
    /// %` on a value known only at run time, `recursion depth limit exceeded`, …) at column 1.
    pub fn eval_value(&mut self, text: &str) -> Result<Value> {
        let c = self.compile(text, &[])?;
        c.eval_value(&[], &mut self.rng)
            .map_err(|m| Error::expression(text, 1, m))
    }

    /// Evaluates a parsed tree by walking it, looking names up at every node: the simple
    /// reference that [`Compiled`] is tested and benchmarked against. `args` are the values of
    /// `params`.
    ///
    /// # Errors
    /// The same name, arity and recursion errors as [`compile`](Self::compile), found while
    /// walking (only on the branches taken).
    pub fn interpret(&self, e: &Expr, params: &[&str], args: &[f64], rng: &mut Rng) -> Result<f64> {
        let env: Vec<(&str, Typed)> = params
            .iter()
            .copied()
            .zip(args.iter().map(|&v| (v, false)))
            .collect();
        Ok(self.walk(e, &env, rng, 0, 0)?.0)
    }

    fn walk(
        &self,
        e: &Expr,
        env: &[(&str, Typed)],
        rng: &mut Rng,
        calls: usize,
        depth: usize,
    ) -> Result<Typed> {
        let err = |m: String| Error::expression(e.to_string(), 1, m);
        if depth > 4 * self.options.max_depth {
            return Err(Error::expression(
                "",
                1,
                format!(
                    "expression deeper than {} for the tree walker",
                    4 * self.options.max_depth
                ),
            ));
        }
        Ok(match &e.kind {
            ExprKind::Num(v) => (*v, false),
            ExprKind::Int(n) => (*n as f64, true),
            ExprKind::Complex(..) => {
                return Err(err("the tree walker has no complex values".into()))
            }
            ExprKind::Var(name) => match env.iter().find(|(n, _)| n == name) {
                Some((_, v)) => *v,
                None => match self.vars.get(name) {
                    Some(Value::Int(n)) => (*n as f64, true),
                    Some(Value::Real(v)) => (*v, false),
                    Some(Value::Complex(..)) => {
                        return Err(err(format!("`{name}` is complex (not in the tree walker)")))
                    }
                    None => return Err(err(format!("unknown variable `{name}`"))),
                },
            },
            ExprKind::Unary(op, a) => {
                let (x, int) = self.walk(a, env, rng, calls, depth + 1)?;
                if *op == UnOp::Fact && !int {
                    return Err(err("factorial (!) argument must be an integer".into()));
                }
                match op {
                    // `0 - n`, never -0, as the compiler folds it.
                    UnOp::Neg if int => (builtins::int_binary_f64(BinOp::Sub, 0.0, x), true),
                    _ => (builtins::unary(*op, x), int || *op != UnOp::Neg),
                }
            }
            ExprKind::Binary(op, a, b) => {
                let (x, xi) = self.walk(a, env, rng, calls, depth + 1)?;
                let (y, yi) = self.walk(b, env, rng, calls, depth + 1)?;
                let comparison = !matches!(
                    op,
                    BinOp::Add | BinOp::Sub | BinOp::Mul | BinOp::Div | BinOp::Rem | BinOp::Pow
                );
                if *op == BinOp::Rem && !(xi && yi) {
                    return Err(err("non-integer operand for %".into()));
                }
                if comparison {
                    (builtins::binary(*op, x, y), true)
                } else if xi && yi {
                    (builtins::int_binary_f64(*op, x, y), true)
                } else if *op == BinOp::Pow && !yi {
                    (builtins::pow_real(x, y), false)
                } else {
                    (builtins::binary(*op, x, y), false)
                }
            }
            ExprKind::And(a, b) | ExprKind::Or(a, b) => {
                let and = matches!(e.kind, ExprKind::And(..));
                match builtins::is_true(self.walk(a, env, rng, calls, depth + 1)?.0) {
                    None => (f64::NAN, true),
                    Some(v) if v != and => (f64::from(u8::from(v)), true),
                    Some(_) => {
                        let b = self.walk(b, env, rng, calls, depth + 1)?.0;
                        let not = |v| builtins::unary(UnOp::Not, v);
                        (not(not(b)), true)
                    }
                }
            }
            ExprKind::Cond(c, a, b) => {
                match builtins::is_true(self.walk(c, env, rng, calls, depth + 1)?.0) {
                    None => (f64::NAN, false),
                    Some(true) => self.walk(a, env, rng, calls, depth + 1)?,
                    Some(false) => self.walk(b, env, rng, calls, depth + 1)?,
                }
            }
            ExprKind::Call(name, args) => {
                let mut vals = Vec::with_capacity(args.len());
                for a in args {
                    vals.push(self.walk(a, env, rng, calls, depth + 1)?);
                }
                let all_int = vals.iter().all(|v| v.1);
                if let Some(b) = super::angles::builtin_in(name, self.options.degrees) {
                    if b.arity() != vals.len() {
                        return Err(err(arity_message(name, b.arity(), vals.len())));
                    }
                    let v: Vec<f64> = vals.iter().map(|v| v.0).collect();
                    match b {
                        Builtin::F1(f) => {
                            (f(v[0]), all_int && matches!(name.as_str(), "abs" | "sgn"))
                        }
                        Builtin::F1Int(f) => (f(v[0]), true),
                        Builtin::F2(f) => (f(v[0], v[1]), false),
                        Builtin::F3(f) => (f(v[0], v[1], v[2]), false),
                        Builtin::Rand => (rng.rand(v[0]), false),
                    }
                } else if let Some(f) = self.funcs.get(name) {
                    if f.params.len() != vals.len() {
                        return Err(err(arity_message(name, f.params.len(), vals.len())));
                    }
                    if calls >= MAX_WALK_CALLS {
                        return Err(err(format!(
                            "calls of `{name}` nested more than {MAX_WALK_CALLS} deep (the tree \
                             walker's limit)"
                        )));
                    }
                    let inner: Vec<(&str, Typed)> =
                        f.params.iter().map(|p| p.as_str()).zip(vals).collect();
                    self.walk(&f.body, &inner, rng, calls + 1, depth + 1)?
                } else {
                    return Err(err(format!("unknown function `{name}`")));
                }
            }
        })
    }
}

/// How deep the tree walker nests user-function calls (it recurses on the Rust stack).
const MAX_WALK_CALLS: usize = 16;

/// A value and whether it is an integer, for the tree walker.
type Typed = (f64, bool);

fn arity_message(name: &str, expected: usize, got: usize) -> String {
    format!("wrong number of arguments to `{name}`: expected {expected}, got {got}")
}

/// Expands a tree into a [`Node`] tree: names resolved, user functions inlined.
struct Expander<'c> {
    ctx: &'c Context,
    next_slot: u32,
    nodes: usize,
    /// The user functions being expanded, outermost first.
    calling: Vec<String>,
    /// Set when the expression needs the value program (recursion, complex constants, `?:`
    /// with an integer and a real branch, expansion too deep); expanding then stops.
    unsupported: bool,
}

/// The error that stops an expansion the fast program cannot hold (never shown).
fn unsupported() -> Error {
    Error::invalid("fast program", "not supported")
}

fn has_rand(n: &Node) -> bool {
    match n {
        Node::Num(_) | Node::Int(_) | Node::Slot(_) | Node::IntSlot(_) => false,
        Node::Rand(_) => true,
        Node::Un(_, a) | Node::F1(_, a) | Node::F1Int(_, a) => has_rand(a),
        Node::Bin(_, a, b)
        | Node::IntBin(_, a, b)
        | Node::And(a, b)
        | Node::Or(a, b)
        | Node::F2(_, a, b) => has_rand(a) || has_rand(b),
        Node::Let(_, a, b) => has_rand(a) || has_rand(b),
        Node::Cond(a, b, c) | Node::F3(_, a, b, c) => has_rand(a) || has_rand(b) || has_rand(c),
    }
}

impl Expander<'_> {
    /// Marks the expression as one for the value program only, and stops expanding.
    #[cold]
    fn need_values(&mut self) -> Error {
        self.unsupported = true;
        unsupported()
    }

    fn expand(
        &mut self,
        e: &Expr,
        scope: &[(String, Node)],
        src: &str,
        depth: usize,
    ) -> Result<Node> {
        let err = |m: String| Error::expression(src, e.column, m);
        self.nodes += 1;
        if self.nodes > self.ctx.options.max_nodes {
            return Err(err(format!(
                "expression has more than {} nodes after expanding user functions",
                self.ctx.options.max_nodes
            )));
        }
        // Inlining recurses on the Rust stack with large frames: past four times the nesting
        // limit, the value program (which calls instead of inlining) takes over.
        if depth > 4 * self.ctx.options.max_depth {
            return Err(self.need_values());
        }
        let d = depth + 1;
        Ok(match &e.kind {
            ExprKind::Num(v) => Node::Num(*v),
            ExprKind::Int(n) => Node::Int(*n),
            ExprKind::Complex(..) => {
                return Err(self.need_values());
            }
            ExprKind::Var(name) => {
                if let Some((_, n)) = scope.iter().find(|(p, _)| p == name) {
                    n.clone()
                } else if let Some(v) = self.ctx.vars.get(name) {
                    match v {
                        Value::Int(n) => Node::Int(*n),
                        Value::Real(x) => Node::Num(*x),
                        Value::Complex(..) => {
                            return Err(self.need_values());
                        }
                    }
                } else if builtins::builtin(name).is_some() || self.ctx.funcs.contains_key(name) {
                    return Err(err(format!(
                        "`{name}` is a function: call it as `{name}(...)`"
                    )));
                } else {
                    return Err(err(format!("unknown variable `{name}`")));
                }
            }
            ExprKind::Unary(op, a) => {
                let a = self.expand(a, scope, src, d)?;
                if *op == UnOp::Not && !a.is_integer() {
                    // gnuplot's "non-integer passed to boolean operator", where it is reached.
                    return Err(self.need_values());
                }
                if *op == UnOp::Fact && a.mixed_type() {
                    return Err(self.need_values());
                }
                if *op == UnOp::Fact && !a.is_integer() {
                    return Err(err("factorial (!) argument must be an integer".to_string()));
                }
                Node::un(*op, a)
            }
            ExprKind::Binary(op, a, b) => {
                let a = self.expand(a, scope, src, d)?;
                let b = self.expand(b, scope, src, d)?;
                // `?:` with an integer and a real branch has the type of the branch taken:
                // where that changes the result, only the value program knows it.
                let typed = matches!(op, BinOp::Div | BinOp::Rem | BinOp::Pow);
                if typed && (a.mixed_type() || b.mixed_type()) {
                    return Err(self.need_values());
                }
                if *op == BinOp::Rem && !(a.is_integer() && b.is_integer()) {
                    return Err(err("non-integer operand for %".to_string()));
                }
                Node::bin(*op, a, b)
            }
            ExprKind::And(a, b) => {
                let a = self.expand(a, scope, src, d)?;
                let b = self.expand(b, scope, src, d)?;
                if !(a.is_integer() && b.is_integer()) {
                    return Err(self.need_values());
                }
                Node::and(a, b)
            }
            ExprKind::Or(a, b) => {
                let a = self.expand(a, scope, src, d)?;
                let b = self.expand(b, scope, src, d)?;
                if !(a.is_integer() && b.is_integer()) {
                    return Err(self.need_values());
                }
                Node::or(a, b)
            }
            ExprKind::Cond(c, a, b) => {
                let c = self.expand(c, scope, src, d)?;
                if !c.is_integer() {
                    return Err(self.need_values());
                }
                let a = self.expand(a, scope, src, d)?;
                let b = self.expand(b, scope, src, d)?;
                Node::cond(c, a, b)
            }
            ExprKind::Call(name, args) => self.expand_call(e, name, args, scope, src, d)?,
        })
    }

    /// Expands a call: a built-in, or a user function inlined with its arguments bound.
    #[inline(never)]
    fn expand_call(
        &mut self,
        e: &Expr,
        name: &str,
        args: &[Expr],
        scope: &[(String, Node)],
        src: &str,
        d: usize,
    ) -> Result<Node> {
        let mut vals = Vec::with_capacity(args.len());
        for a in args {
            vals.push(self.expand(a, scope, src, d)?);
        }
        Ok(
            if let Some(b) = super::angles::builtin_in(name, self.ctx.options.degrees) {
                if b.arity() != vals.len() {
                    return Err(Error::expression(
                        src,
                        e.column,
                        arity_message(name, b.arity(), vals.len()),
                    ));
                }
                let vals_int = vals.iter().all(Node::is_integer);
                let mut v = vals.into_iter();
                let mut next = || v.next().unwrap_or(Node::Num(f64::NAN));
                match b {
                    Builtin::F1(f) if matches!(name, "abs" | "sgn") && vals_int => {
                        Node::f1_int(f, next())
                    }
                    Builtin::F1(f) => Node::f1(f, next()),
                    Builtin::F1Int(f) => Node::f1_int(f, next()),
                    Builtin::F2(f) => Node::f2(f, next(), next()),
                    Builtin::F3(f) => Node::f3(f, next(), next(), next()),
                    Builtin::Rand => Node::Rand(Box::new(next())),
                }
            } else if let Some(f) = self.ctx.funcs.get(name) {
                if f.params.len() != vals.len() {
                    return Err(Error::expression(
                        src,
                        e.column,
                        arity_message(name, f.params.len(), vals.len()),
                    ));
                }
                if self.calling.iter().any(|c| c == name) {
                    // Recursion: the value program calls instead of inlining.
                    return Err(self.need_values());
                }
                // Arguments are evaluated once (call by value): simple ones are substituted,
                // the others stored in fresh slots.
                if vals.iter().any(Node::mixed_type) {
                    return Err(self.need_values());
                }
                let mut inner = Vec::with_capacity(vals.len());
                let mut lets = Vec::new();
                for (p, v) in f.params.iter().zip(vals) {
                    match v {
                        Node::Num(_) | Node::Int(_) | Node::Slot(_) | Node::IntSlot(_) => {
                            inner.push((p.clone(), v))
                        }
                        _ => {
                            let s = self.next_slot;
                            self.next_slot += 1;
                            let slot = if v.is_integer() {
                                Node::IntSlot(s)
                            } else {
                                Node::Slot(s)
                            };
                            inner.push((p.clone(), slot));
                            lets.push((s, v));
                        }
                    }
                }
                self.calling.push(name.to_string());
                let mut body = self.expand(&f.body, &inner, &f.source, d + lets.len())?;
                self.calling.pop();
                for (s, v) in lets.into_iter().rev() {
                    if matches!(body, Node::Num(_) | Node::Int(_)) && !has_rand(&v) {
                        continue;
                    }
                    body = Node::Let(s, Box::new(v), Box::new(body));
                }
                body
            } else {
                return Err(Error::expression(
                    src,
                    e.column,
                    format!("unknown function `{name}`"),
                ));
            },
        )
    }
}

/// The compiler reads a context's definitions through [`Scope`].
impl Scope for Context {
    fn value_of(&self, name: &str) -> Option<Value> {
        Context::value_of(self, name)
    }

    fn has_function(&self, name: &str) -> bool {
        Context::has_function(self, name)
    }

    fn angles_degrees(&self) -> bool {
        Context::angles_degrees(self)
    }

    fn function_arity(&self, name: &str) -> Option<usize> {
        Context::function_arity(self, name)
    }

    fn function_parts(&self, name: &str) -> Option<(&[String], &Expr, &str)> {
        Context::function_parts(self, name)
    }
}
