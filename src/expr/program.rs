//! The value program: an expression and the user functions it reaches, compiled once each to a
//! stack machine over [`Value`]s, with real calls (no inlining) so that recursion works.
//!
//! This is gnuplot's evaluation model: integers, reals and complex values decided at run time,
//! `?:`, `&&` and `||` evaluated lazily (so `fact(n) = n<=1 ? 1 : n*fact(n-1)` terminates), and
//! user functions called with their arguments by value. Calls and values live on heap stacks,
//! never on the Rust stack, so a deep recursion is a clear error and never a stack overflow:
//! - at most [`RECURSION_LIMIT`] + 1 nested user-function calls, as gnuplot 5.4 (`h(250)` of
//!   `h(n) = n<=0 ? 0 : h(n-1)` runs, `h(251)` is "recursion depth limit exceeded"); a chain of
//!   non-recursive definitions nested deeper than that is refused when compiled;
//! - at most [`MAX_STEPS`] instructions per evaluation (an endless or exponential recursion
//!   stops with an error instead of hanging).
//!
//! [`Compiled`](super::Compiled) runs its fast `f64` program first and this one only where that
//! gives NaN (and for what it cannot express: recursion, complex constants).

use super::builtins::Rng;
use super::parser::{BinOp, Expr, ExprKind, UnOp};
use super::value::{self, EvalError, Value, ValueFn};
use crate::error::{Error, Result};
use std::collections::HashMap;

/// Nested user-function calls gnuplot 5.4 allows, less one (see the module docs).
pub const RECURSION_LIMIT: usize = 250;

/// Most instructions one evaluation may run.
pub const MAX_STEPS: u64 = 10_000_000;

/// One instruction.
#[derive(Debug, Clone, Copy)]
enum VOp {
    Const(Value),
    /// Push argument `n` of the current call.
    Load(u32),
    Un(UnOp),
    Bin(BinOp),
    Fn(ValueFnOp),
    /// Pop a condition: undefined pushes NaN and jumps to `end`; false jumps to `else_`.
    Branch {
        else_: u32,
        end: u32,
    },
    Jump(u32),
    /// `&&` after its left side: undefined pushes NaN, false pushes 0, both jump.
    AndJump(u32),
    /// `||` after its left side: undefined pushes NaN, true pushes 1, both jump.
    OrJump(u32),
    /// Replace the top with its truth value (1, 0 or NaN).
    Truth,
    /// Call user function number `func` with the top `argc` values as its arguments.
    Call {
        func: u32,
        argc: u32,
    },
    Return,
}

#[derive(Clone, Copy)]
struct ValueFnOp(ValueFn);

impl std::fmt::Debug for ValueFnOp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("builtin")
    }
}

/// What compiling a program needs to know of the definitions in force — a gnuplot session's
/// [`Context`](super::Context) implements it — so that the compiler depends on no context.
pub(crate) trait Scope {
    /// The value of the variable `name`, if one is defined.
    fn value_of(&self, name: &str) -> Option<Value>;
    /// Whether a user function `name` is defined.
    fn has_function(&self, name: &str) -> bool;
    /// Whether trigonometric functions take degrees (`set angles degrees`).
    fn angles_degrees(&self) -> bool;
    /// The number of parameters of the user function `name`.
    fn function_arity(&self, name: &str) -> Option<usize>;
    /// The user function `name`: its parameters, its body and the body's text.
    fn function_parts(&self, name: &str) -> Option<(&[String], &Expr, &str)>;
}

/// A compiled value program (immutable, `Send + Sync`).
#[derive(Debug, Clone)]
pub(crate) struct Program {
    code: Vec<VOp>,
    /// Entry of each user function in `code`.
    entries: Vec<u32>,
    uses_rand: bool,
}

struct Builder<'c> {
    ctx: &'c dyn Scope,
    code: Vec<VOp>,
    /// User functions by name: their number.
    numbers: HashMap<String, u32>,
    /// Names in number order, and which other functions each calls.
    names: Vec<String>,
    callees: Vec<Vec<u32>>,
    uses_rand: bool,
}

fn arity_message(name: &str, expected: usize, got: usize) -> String {
    format!("wrong number of arguments to `{name}`: expected {expected}, got {got}")
}

impl Builder<'_> {
    fn push(&mut self, op: VOp) -> usize {
        self.code.push(op);
        self.code.len() - 1
    }

    fn here(&self) -> u32 {
        self.code.len() as u32
    }

    fn patch(&mut self, at: usize, to: u32) {
        match &mut self.code[at] {
            VOp::Jump(t) | VOp::AndJump(t) | VOp::OrJump(t) => *t = to,
            VOp::Branch { end, .. } => *end = to,
            _ => {}
        }
    }

    /// The number of user function `name`, registering it for compilation.
    fn function(&mut self, name: &str) -> u32 {
        if let Some(&n) = self.numbers.get(name) {
            return n;
        }
        let n = self.names.len() as u32;
        self.numbers.insert(name.to_string(), n);
        self.names.push(name.to_string());
        self.callees.push(Vec::new());
        n
    }

    /// Emits `e`; `params` are the names of the current call's arguments, `caller` the user
    /// function being compiled (`None` for the expression itself).
    ///
    /// A left-leaning chain (`1+1+…+1`, `a&&b&&…`) is walked in a loop, not by recursion, so
    /// that the longest chain the parser accepts needs little stack.
    fn emit(&mut self, e: &Expr, params: &[String], src: &str, caller: Option<u32>) -> Result<()> {
        let mut spine = Vec::new();
        let mut leftmost = e;
        while let ExprKind::Binary(_, a, _) | ExprKind::And(a, _) | ExprKind::Or(a, _) =
            &leftmost.kind
        {
            spine.push(leftmost);
            leftmost = a;
        }
        self.emit_node(leftmost, params, src, caller)?;
        for node in spine.into_iter().rev() {
            self.emit_after_left(node, params, src, caller)?;
        }
        Ok(())
    }

    /// The rest of a binary node whose left operand is already on the stack.
    fn emit_after_left(
        &mut self,
        e: &Expr,
        params: &[String],
        src: &str,
        caller: Option<u32>,
    ) -> Result<()> {
        match &e.kind {
            ExprKind::Binary(op, _, b) => {
                self.emit(b, params, src, caller)?;
                self.push(VOp::Bin(*op));
            }
            ExprKind::And(_, b) | ExprKind::Or(_, b) => {
                let at = if matches!(e.kind, ExprKind::And(..)) {
                    self.push(VOp::AndJump(0))
                } else {
                    self.push(VOp::OrJump(0))
                };
                self.emit(b, params, src, caller)?;
                self.push(VOp::Truth);
                let end = self.here();
                self.patch(at, end);
            }
            _ => self.emit_node(e, params, src, caller)?,
        }
        Ok(())
    }

    /// Emits one node that is not a binary operator (those go through [`emit`](Self::emit)).
    fn emit_node(
        &mut self,
        e: &Expr,
        params: &[String],
        src: &str,
        caller: Option<u32>,
    ) -> Result<()> {
        let err = |m: String| Error::expression(src, e.column, m);
        match &e.kind {
            ExprKind::Num(v) => {
                self.push(VOp::Const(Value::Real(*v)));
            }
            ExprKind::Int(n) => {
                self.push(VOp::Const(Value::Int(*n)));
            }
            ExprKind::Complex(re, im) => {
                self.push(VOp::Const(Value::complex(*re, *im)));
            }
            ExprKind::Var(name) => {
                if let Some(i) = params.iter().position(|p| p == name) {
                    self.push(VOp::Load(i as u32));
                } else if let Some(v) = self.ctx.value_of(name) {
                    self.push(VOp::Const(v));
                } else if super::builtins::builtin(name).is_some() || self.ctx.has_function(name) {
                    return Err(err(format!(
                        "`{name}` is a function: call it as `{name}(...)`"
                    )));
                } else {
                    return Err(err(format!("unknown variable `{name}`")));
                }
            }
            ExprKind::Unary(op, a) => {
                self.emit(a, params, src, caller)?;
                self.push(VOp::Un(*op));
            }
            ExprKind::Binary(..) | ExprKind::And(..) | ExprKind::Or(..) => {
                self.emit(e, params, src, caller)?;
            }
            ExprKind::Cond(c, a, b) => {
                self.emit(c, params, src, caller)?;
                let at = self.push(VOp::Branch { else_: 0, end: 0 });
                self.emit(a, params, src, caller)?;
                let jump = self.push(VOp::Jump(0));
                let else_ = self.here();
                self.emit(b, params, src, caller)?;
                let end = self.here();
                if let VOp::Branch { else_: e, .. } = &mut self.code[at] {
                    *e = else_;
                }
                self.patch(at, end);
                self.patch(jump, end);
            }
            ExprKind::Call(name, args) => {
                for a in args {
                    self.emit(a, params, src, caller)?;
                }
                let degrees = self.ctx.angles_degrees();
                if let Some(b) = super::angles::builtin_in(name, degrees) {
                    if b.arity() != args.len() {
                        return Err(err(arity_message(name, b.arity(), args.len())));
                    }
                    // In degrees the real version stands for the complex one.
                    let as_value = if degrees && super::angles::takes_angles(name) {
                        ""
                    } else {
                        name
                    };
                    let f = value::value_fn(as_value, b);
                    self.uses_rand |= matches!(f, ValueFn::Rand);
                    self.push(VOp::Fn(ValueFnOp(f)));
                } else if let Some(arity) = self.ctx.function_arity(name) {
                    if arity != args.len() {
                        return Err(err(arity_message(name, arity, args.len())));
                    }
                    let func = self.function(name);
                    if let Some(c) = caller {
                        self.callees[c as usize].push(func);
                    }
                    self.push(VOp::Call {
                        func,
                        argc: args.len() as u32,
                    });
                } else {
                    return Err(err(format!("unknown function `{name}`")));
                }
            }
        }
        Ok(())
    }

    /// The longest chain of nested calls starting at function `f` (cut at `limit`), ignoring
    /// recursive cycles (those are limited at run time).
    fn chain(&self, f: u32, memo: &mut [Option<usize>], open: &mut [bool], limit: usize) -> usize {
        if let Some(d) = memo[f as usize] {
            return d;
        }
        if open[f as usize] || limit == 0 {
            return 1;
        }
        open[f as usize] = true;
        let mut longest = 0;
        for &g in &self.callees[f as usize] {
            longest = longest.max(self.chain(g, memo, open, limit - 1));
            if longest >= limit {
                break;
            }
        }
        open[f as usize] = false;
        memo[f as usize] = Some(longest + 1);
        longest + 1
    }
}

impl Program {
    /// Compiles `e` (the text `src`) with arguments `params`, and every user function it can
    /// reach.
    ///
    /// # Errors
    /// [`Error::Expression`]: an unknown name, a wrong number of arguments, or a chain of user
    /// functions nested deeper than gnuplot's recursion limit.
    pub(crate) fn compile(
        ctx: &dyn Scope,
        e: &Expr,
        src: &str,
        params: &[&str],
    ) -> Result<Program> {
        let mut b = Builder {
            ctx,
            code: Vec::new(),
            numbers: HashMap::new(),
            names: Vec::new(),
            callees: Vec::new(),
            uses_rand: false,
        };
        let params: Vec<String> = params.iter().map(|p| p.to_string()).collect();
        b.emit(e, &params, src, None)?;
        b.push(VOp::Return);
        let mut entries = Vec::new();
        let mut next = 0;
        while next < b.names.len() {
            let name = b.names[next].clone();
            entries.push(b.here());
            let (fparams, body, fsrc) = ctx.function_parts(&name).ok_or_else(|| {
                Error::expression(src, e.column, format!("unknown function `{name}`"))
            })?;
            b.emit(body, fparams, fsrc, Some(next as u32))?;
            b.push(VOp::Return);
            next += 1;
        }
        // The top-level calls: each must not start a chain deeper than the limit.
        let mut memo = vec![None; b.names.len()];
        let mut open = vec![false; b.names.len()];
        let limit = RECURSION_LIMIT + 1;
        for (f, name) in b.names.iter().enumerate() {
            let depth = b.chain(f as u32, &mut memo, &mut open, limit);
            if depth > limit {
                return Err(Error::expression(
                    src,
                    e.column,
                    format!(
                        "recursion depth limit exceeded: `{name}` calls user functions nested \
                         more than {limit} deep (gnuplot's limit)"
                    ),
                ));
            }
        }
        Ok(Program {
            code: b.code,
            entries,
            uses_rand: b.uses_rand,
        })
    }

    /// Whether the program calls `rand`.
    pub(crate) fn uses_rand(&self) -> bool {
        self.uses_rand
    }

    /// Runs the program with `args` as the values of its parameters.
    pub(crate) fn run(&self, args: &[Value], rng: &mut Rng) -> Result<Value, EvalError> {
        let mut stack: Vec<Value> = Vec::with_capacity(16);
        stack.extend_from_slice(args);
        // (return address, base of the arguments) of each active call; the expression itself
        // is the first.
        let mut frames: Vec<(u32, u32)> = vec![(u32::MAX, 0)];
        let mut base = 0usize;
        let mut pc = 0usize;
        let mut steps: u64 = 0;
        let code = &self.code[..];
        let pop = |stack: &mut Vec<Value>| stack.pop().unwrap_or(Value::Real(f64::NAN));
        loop {
            steps += 1;
            if steps > MAX_STEPS {
                return Err(format!(
                    "evaluation stopped after {MAX_STEPS} steps (endless recursion?)"
                ));
            }
            match code[pc] {
                VOp::Const(v) => stack.push(v),
                VOp::Load(i) => {
                    let v = stack[base + i as usize];
                    stack.push(v);
                }
                VOp::Un(op) => {
                    let a = pop(&mut stack);
                    stack.push(value::unary(op, a)?);
                }
                VOp::Bin(op) => {
                    let b = pop(&mut stack);
                    let a = pop(&mut stack);
                    stack.push(value::binary(op, a, b)?);
                }
                VOp::Fn(ValueFnOp(f)) => {
                    let v = match f {
                        ValueFn::F1(f) => {
                            let a = pop(&mut stack);
                            f(a)?
                        }
                        ValueFn::Real1(f) => Value::Real(f(pop(&mut stack).re())),
                        ValueFn::F2(f) => {
                            let b = pop(&mut stack).re();
                            let a = pop(&mut stack).re();
                            Value::Real(f(a, b))
                        }
                        ValueFn::F3(f) => {
                            let c = pop(&mut stack).re();
                            let b = pop(&mut stack).re();
                            let a = pop(&mut stack).re();
                            Value::Real(f(a, b, c))
                        }
                        ValueFn::Rand => Value::Real(rng.rand(pop(&mut stack).re())),
                    };
                    stack.push(v);
                }
                VOp::Branch { else_, end } => match value::truth(pop(&mut stack))? {
                    None => {
                        stack.push(Value::Real(f64::NAN));
                        pc = end as usize;
                        continue;
                    }
                    Some(false) => {
                        pc = else_ as usize;
                        continue;
                    }
                    Some(true) => {}
                },
                VOp::Jump(t) => {
                    pc = t as usize;
                    continue;
                }
                VOp::AndJump(t) | VOp::OrJump(t) => {
                    let short = matches!(code[pc], VOp::OrJump(_));
                    match value::truth(pop(&mut stack))? {
                        None => {
                            stack.push(Value::Real(f64::NAN));
                            pc = t as usize;
                            continue;
                        }
                        Some(v) if v == short => {
                            stack.push(Value::Int(i64::from(short)));
                            pc = t as usize;
                            continue;
                        }
                        Some(_) => {}
                    }
                }
                VOp::Truth => {
                    let v = match value::truth(pop(&mut stack))? {
                        None => Value::Real(f64::NAN),
                        Some(t) => Value::Int(i64::from(t)),
                    };
                    stack.push(v);
                }
                VOp::Call { func, argc } => {
                    if frames.len() > RECURSION_LIMIT + 1 {
                        return Err("recursion depth limit exceeded".to_string());
                    }
                    base = stack.len() - argc as usize;
                    frames.push((pc as u32 + 1, base as u32));
                    pc = self.entries[func as usize] as usize;
                    continue;
                }
                VOp::Return => {
                    let v = pop(&mut stack);
                    let (ret, at) = frames.pop().unwrap_or((u32::MAX, 0));
                    if ret == u32::MAX {
                        return Ok(v);
                    }
                    stack.truncate(at as usize);
                    stack.push(v);
                    base = frames.last().map_or(0, |f| f.1 as usize);
                    pc = ret as usize;
                    continue;
                }
            }
            pc += 1;
        }
    }
}
