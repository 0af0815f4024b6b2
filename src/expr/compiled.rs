//! The compiled form: an expanded, constant-folded tree lowered to a flat `f64` stack program
//! (the fast path), and the [`Program`] over gnuplot's values for what it cannot do.
//!
//! The fast program has static types (parameters are real) and no complex numbers: where
//! gnuplot's value would be complex it gives NaN, and [`Compiled::eval_with`] then runs the
//! value program, so a NaN costs a second evaluation and everything else costs nothing. Its
//! typing is exact: an expression whose run-time type it cannot know (recursion, complex
//! constants, a `?:` with an integer and a real branch feeding `/`, `%` or `**`) has no fast
//! program.

use super::builtins::{self, Rng};
use super::parser::{BinOp, UnOp};
use super::program::Program;
use super::value::{EvalError, Value};
use std::sync::Arc;

/// A node of the expanded tree: user functions inlined, names resolved to slots or constants.
#[derive(Debug, Clone)]
pub(crate) enum Node {
    Num(f64),
    /// An integer constant (gnuplot keeps integers apart from reals).
    Int(i64),
    /// A local slot: a parameter of the compiled expression or an argument of an inlined call.
    Slot(u32),
    /// A local slot holding an integer (an integer argument of an inlined call).
    IntSlot(u32),
    /// An integer operation on two integer operands ([`builtins::int_binary`]).
    IntBin(BinOp, Box<Node>, Box<Node>),
    /// A built-in whose value is an integer (`floor`, `ceil`, `int`).
    F1Int(fn(f64) -> f64, Box<Node>),
    Un(UnOp, Box<Node>),
    Bin(BinOp, Box<Node>, Box<Node>),
    And(Box<Node>, Box<Node>),
    Or(Box<Node>, Box<Node>),
    Cond(Box<Node>, Box<Node>, Box<Node>),
    F1(fn(f64) -> f64, Box<Node>),
    F2(fn(f64, f64) -> f64, Box<Node>, Box<Node>),
    F3(fn(f64, f64, f64) -> f64, Box<Node>, Box<Node>, Box<Node>),
    Rand(Box<Node>),
    /// Evaluate the value into the slot, then the body.
    Let(u32, Box<Node>, Box<Node>),
}

fn num(n: &Node) -> Option<f64> {
    match n {
        Node::Num(v) => Some(v.to_owned()),
        Node::Int(i) => Some(*i as f64),
        _ => None,
    }
}

/// An integer constant for `v` when it is one exactly, else the real `v`.
fn int_node(v: f64) -> Node {
    if builtins::is_exact_integer(v) {
        Node::Int(v as i64)
    } else {
        Node::Num(v)
    }
}

/// Whether a comparison (its value is the integer 0 or 1).
fn is_comparison(op: BinOp) -> bool {
    matches!(
        op,
        BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge | BinOp::Eq | BinOp::Ne
    )
}

/// Smart constructors that fold constant operands with the same functions the program uses.
impl Node {
    /// Whether the value is an integer in gnuplot's sense. Types are static: parameters are
    /// real, literals and user constants have their own type, and an operation on two integers
    /// is an integer (see [`builtins::int_binary`]).
    pub(crate) fn is_integer(&self) -> bool {
        match self {
            Node::Int(_) | Node::IntSlot(_) | Node::IntBin(..) | Node::F1Int(..) => true,
            Node::Num(_) | Node::Slot(_) | Node::F1(..) | Node::F2(..) | Node::F3(..) => false,
            Node::Rand(_) => false,
            Node::Un(UnOp::Neg, a) => a.is_integer(),
            Node::Un(UnOp::Not | UnOp::Fact, _) => true,
            Node::Bin(op, _, _) => is_comparison(*op),
            Node::And(..) | Node::Or(..) => true,
            Node::Cond(_, a, b) => a.is_integer() && b.is_integer(),
            Node::Let(_, _, body) => body.is_integer(),
        }
    }

    /// Whether the value may be an integer at run time: a `?:` with an integer branch, or an
    /// operation on such values. Static typing holds where this equals [`is_integer`](Self::is_integer).
    pub(crate) fn maybe_integer(&self) -> bool {
        match self {
            Node::Cond(_, a, b) => a.maybe_integer() || b.maybe_integer(),
            Node::Bin(op, a, b) if !is_comparison(*op) => a.maybe_integer() && b.maybe_integer(),
            Node::Un(UnOp::Neg, a) => a.maybe_integer(),
            Node::Let(_, _, body) => body.maybe_integer(),
            other => other.is_integer(),
        }
    }

    /// Whether the static type may differ from gnuplot's run-time type.
    pub(crate) fn mixed_type(&self) -> bool {
        self.maybe_integer() && !self.is_integer()
    }

    pub(crate) fn un(op: UnOp, a: Node) -> Node {
        if let (UnOp::Neg, Node::Int(i)) = (op, &a) {
            if let Some(n) = i.checked_neg() {
                return Node::Int(n);
            }
        }
        if op == UnOp::Neg && a.is_integer() {
            return Node::bin(BinOp::Sub, Node::Int(0), a);
        }
        let integer = op != UnOp::Neg;
        match num(&a) {
            Some(x) if integer => int_node(builtins::unary(op, x)),
            Some(x) => Node::Num(builtins::unary(op, x)),
            None => Node::Un(op, Box::new(a)),
        }
    }

    pub(crate) fn bin(op: BinOp, a: Node, b: Node) -> Node {
        if op == BinOp::Pow && !b.is_integer() {
            // A real exponent: a negative base needs the complex power (the value program).
            return Node::f2(builtins::pow_real, a, b);
        }
        if a.is_integer() && b.is_integer() && !is_comparison(op) {
            return match (&a, &b) {
                (Node::Int(x), Node::Int(y)) => match builtins::int_binary(op, *x, *y) {
                    (v, true) => Node::Int(v as i64),
                    (v, false) => Node::Num(v),
                },
                _ => Node::IntBin(op, Box::new(a), Box::new(b)),
            };
        }
        match (num(&a), num(&b)) {
            (Some(x), Some(y)) if is_comparison(op) => int_node(builtins::binary(op, x, y)),
            (Some(x), Some(y)) => Node::Num(builtins::binary(op, x, y)),
            _ => Node::Bin(op, Box::new(a), Box::new(b)),
        }
    }

    pub(crate) fn and(a: Node, b: Node) -> Node {
        match num(&a).map(builtins::is_true) {
            Some(None) => Node::Num(f64::NAN),
            Some(Some(false)) => Node::Int(0),
            Some(Some(true)) => Node::un(UnOp::Not, Node::un(UnOp::Not, b)),
            None => Node::And(Box::new(a), Box::new(b)),
        }
    }

    pub(crate) fn or(a: Node, b: Node) -> Node {
        match num(&a).map(builtins::is_true) {
            Some(None) => Node::Num(f64::NAN),
            Some(Some(true)) => Node::Int(1),
            Some(Some(false)) => Node::un(UnOp::Not, Node::un(UnOp::Not, b)),
            None => Node::Or(Box::new(a), Box::new(b)),
        }
    }

    pub(crate) fn cond(c: Node, a: Node, b: Node) -> Node {
        match num(&c).map(builtins::is_true) {
            Some(None) => Node::Num(f64::NAN),
            Some(Some(true)) => a,
            Some(Some(false)) => b,
            None => Node::Cond(Box::new(c), Box::new(a), Box::new(b)),
        }
    }

    pub(crate) fn f1(f: fn(f64) -> f64, a: Node) -> Node {
        match num(&a) {
            Some(x) => Node::Num(f(x)),
            None => Node::F1(f, Box::new(a)),
        }
    }

    pub(crate) fn f1_int(f: fn(f64) -> f64, a: Node) -> Node {
        match num(&a) {
            // Folded only when the result is an exact integer: `floor(1/0.)` stays an
            // integer-typed call (as the tree walker types it) instead of a real constant.
            Some(x) if builtins::is_exact_integer(f(x)) => int_node(f(x)),
            _ => Node::F1Int(f, Box::new(a)),
        }
    }

    pub(crate) fn f2(f: fn(f64, f64) -> f64, a: Node, b: Node) -> Node {
        match (num(&a), num(&b)) {
            (Some(x), Some(y)) => Node::Num(f(x, y)),
            _ => Node::F2(f, Box::new(a), Box::new(b)),
        }
    }

    pub(crate) fn f3(f: fn(f64, f64, f64) -> f64, a: Node, b: Node, c: Node) -> Node {
        match (num(&a), num(&b), num(&c)) {
            (Some(x), Some(y), Some(z)) => Node::Num(f(x, y, z)),
            _ => Node::F3(f, Box::new(a), Box::new(b), Box::new(c)),
        }
    }
}

/// One instruction of the stack program.
#[derive(Debug, Clone, Copy)]
enum Op {
    Const(f64),
    Load(u32),
    /// Pop into a slot.
    Store(u32),
    Un(UnOp),
    Add,
    Sub,
    Mul,
    Div,
    Bin(BinOp),
    IntBin(BinOp),
    F1(fn(f64) -> f64),
    F2(fn(f64, f64) -> f64),
    F3(fn(f64, f64, f64) -> f64),
    Rand,
    /// Pop a condition: NaN pushes NaN and jumps to `end`; false jumps to `else_`.
    Branch {
        else_: u32,
        end: u32,
    },
    Jump(u32),
    /// `&&` after its left side: NaN pushes NaN, false pushes 0, and both jump to the target;
    /// true falls through to the right side.
    AndJump(u32),
    /// `||` after its left side: NaN pushes NaN, true pushes 1, both jump; false falls through.
    OrJump(u32),
    /// Replace the top with its truth value (1, 0, or NaN).
    Truth,
}

/// A compiled expression: a flat stack program, immutable, `Send + Sync`.
///
/// Built by [`Context::compile`](super::Context::compile). It captures the values of user
/// variables at compile time; redefining a variable later does not change it.
#[derive(Debug, Clone)]
pub struct Compiled {
    /// The fast program; empty when the expression needs the value program.
    ops: Vec<Op>,
    program: Arc<Program>,
    params: Vec<String>,
    slots: usize,
    max_stack: usize,
    uses_rand: bool,
    integer: bool,
    /// The first evaluation error a plot evaluation met (shared by clones), for the caller to
    /// report: gnuplot stops the plot command there.
    first_error: Arc<std::sync::OnceLock<EvalError>>,
}

struct Emitter {
    ops: Vec<Op>,
    depth: usize,
    max: usize,
    uses_rand: bool,
}

impl Emitter {
    fn push(&mut self, op: Op, delta: isize) {
        self.ops.push(op);
        self.depth = (self.depth as isize + delta) as usize;
        self.max = self.max.max(self.depth);
    }

    fn patch(&mut self, at: usize, to: usize) {
        let to = to as u32;
        match &mut self.ops[at] {
            Op::Jump(t) | Op::AndJump(t) | Op::OrJump(t) => *t = to,
            Op::Branch { end, .. } => *end = to,
            _ => {}
        }
    }

    fn emit(&mut self, n: &Node) {
        match n {
            Node::Num(v) => self.push(Op::Const(*v), 1),
            Node::Int(i) => self.push(Op::Const(*i as f64), 1),
            Node::Slot(s) | Node::IntSlot(s) => self.push(Op::Load(*s), 1),
            Node::IntBin(op, a, b) => {
                self.emit(a);
                self.emit(b);
                self.push(Op::IntBin(*op), -1);
            }
            Node::Un(op, a) => {
                self.emit(a);
                self.push(Op::Un(*op), 0);
            }
            Node::Bin(op, a, b) => {
                self.emit(a);
                self.emit(b);
                let op = match op {
                    BinOp::Add => Op::Add,
                    BinOp::Sub => Op::Sub,
                    BinOp::Mul => Op::Mul,
                    BinOp::Div => Op::Div,
                    other => Op::Bin(*other),
                };
                self.push(op, -1);
            }
            Node::F1(f, a) | Node::F1Int(f, a) => {
                self.emit(a);
                self.push(Op::F1(*f), 0);
            }
            Node::F2(f, a, b) => {
                self.emit(a);
                self.emit(b);
                self.push(Op::F2(*f), -1);
            }
            Node::F3(f, a, b, c) => {
                self.emit(a);
                self.emit(b);
                self.emit(c);
                self.push(Op::F3(*f), -2);
            }
            Node::Rand(a) => {
                self.uses_rand = true;
                self.emit(a);
                self.push(Op::Rand, 0);
            }
            Node::Let(slot, value, body) => {
                self.emit(value);
                self.push(Op::Store(*slot), -1);
                self.emit(body);
            }
            Node::And(a, b) | Node::Or(a, b) => {
                self.emit(a);
                let at = self.ops.len();
                let jump = if matches!(n, Node::And(..)) {
                    Op::AndJump(0)
                } else {
                    Op::OrJump(0)
                };
                self.push(jump, -1);
                self.emit(b);
                self.push(Op::Truth, 0);
                let end = self.ops.len();
                self.patch(at, end);
            }
            Node::Cond(c, a, b) => {
                self.emit(c);
                let at = self.ops.len();
                self.push(Op::Branch { else_: 0, end: 0 }, -1);
                let base = self.depth;
                self.emit(a);
                let jump = self.ops.len();
                self.push(Op::Jump(0), 0);
                let else_ = self.ops.len() as u32;
                self.depth = base;
                self.emit(b);
                let end = self.ops.len();
                if let Op::Branch { else_: e, .. } = &mut self.ops[at] {
                    *e = else_;
                }
                self.patch(at, end);
                self.patch(jump, end);
            }
        }
    }
}

impl Compiled {
    /// Lowers an expanded tree whose slots `0..params.len()` are the parameters.
    /// Lowers an expanded tree (when there is one) whose slots `0..params.len()` are the
    /// parameters, next to the value program of the same expression.
    pub(crate) fn new(
        node: Option<&Node>,
        program: Program,
        params: Vec<String>,
        slots: usize,
    ) -> Compiled {
        let mut e = Emitter {
            ops: Vec::new(),
            depth: 0,
            max: 0,
            uses_rand: false,
        };
        if let Some(node) = node {
            e.emit(node);
        }
        Compiled {
            ops: e.ops,
            params,
            slots: slots.max(1),
            max_stack: e.max.max(1),
            uses_rand: e.uses_rand || program.uses_rand(),
            integer: node.is_some_and(Node::is_integer),
            program: Arc::new(program),
            first_error: Arc::default(),
        }
    }

    /// Whether the expression runs on the fast `f64` program (else only the value program).
    pub fn is_fast(&self) -> bool {
        !self.ops.is_empty()
    }

    /// The value at `args` as gnuplot computes it (integer, real or complex), drawing `rand`
    /// values from `rng`.
    ///
    /// # Errors
    /// gnuplot's evaluation errors, as a message (`recursion depth limit exceeded`, …).
    pub fn eval_value(&self, args: &[f64], rng: &mut Rng) -> Result<Value, EvalError> {
        if args.len() != self.params.len() {
            return Ok(Value::Real(f64::NAN));
        }
        let values: Vec<Value> = args.iter().map(|&x| Value::Real(x)).collect();
        self.program.run(&values, rng)
    }

    /// The first evaluation error (gnuplot's run-time errors: `non-integer passed to boolean
    /// operator`, `recursion depth limit exceeded`, …) that [`eval`](Self::eval) or
    /// [`eval_with`](Self::eval_with) turned into an undefined point, on this expression or a
    /// clone of it. gnuplot stops the plot command at such an error; the caller can too.
    pub fn evaluation_error(&self) -> Option<&str> {
        self.first_error.get().map(String::as_str)
    }

    /// The parameter names, in the order [`eval`](Self::eval) takes their values.
    pub fn params(&self) -> &[String] {
        &self.params
    }

    /// Whether the program calls `rand` (and so depends on the [`Rng`] it is given).
    pub fn uses_rand(&self) -> bool {
        self.uses_rand
    }

    /// Whether the fast program's value is an integer in gnuplot's sense (`1/2`, `floor(x)`,
    /// `n!`); false without a fast program (use [`eval_value`](Self::eval_value) for the type).
    pub fn is_integer(&self) -> bool {
        self.integer
    }

    /// Number of instructions (after inlining and constant folding).
    pub fn len(&self) -> usize {
        self.ops.len()
    }

    /// Whether the program has no instructions (never true for a compiled expression).
    pub fn is_empty(&self) -> bool {
        self.ops.is_empty()
    }

    /// The value at `args` (one per parameter, in order); NaN when `args` has the wrong length.
    ///
    /// Pure: `rand` starts from the standard seeds at every call, so `rand(0)` gives the same
    /// value each time. Use [`eval_with`](Self::eval_with) for a sequence.
    pub fn eval(&self, args: &[f64]) -> f64 {
        let mut rng = Rng::default();
        self.eval_with(args, &mut rng)
    }

    /// The value at `args`, drawing `rand` values from `rng` (which it advances).
    ///
    /// The real a plot draws: gnuplot's value when it is real, its real part when the imaginary
    /// part is at most [`DEFAULT_ZERO`](super::DEFAULT_ZERO) (gnuplot's `set zero` rule), NaN
    /// (an undefined point) for other complex values and for evaluation errors (the first is
    /// kept: [`evaluation_error`](Self::evaluation_error)).
    pub fn eval_with(&self, args: &[f64], rng: &mut Rng) -> f64 {
        if args.len() != self.params.len() {
            return f64::NAN;
        }
        if self.ops.is_empty() {
            return self.eval_values(args, rng);
        }
        let saved = *rng;
        let v = self.eval_fast(args, rng);
        if !v.is_nan() {
            return v;
        }
        // Undefined on the fast path: the value may be complex (`sqrt(-4)`), or complex on the
        // way to a real (`real(sqrt(x))`, `abs(log(x))`). Same `rand` values the second time.
        *rng = saved;
        self.eval_values(args, rng)
    }

    #[cold]
    fn eval_values(&self, args: &[f64], rng: &mut Rng) -> f64 {
        match self.eval_value(args, rng) {
            Ok(v) => v.to_plot(super::DEFAULT_ZERO),
            Err(e) => {
                let _ = self.first_error.set(e);
                f64::NAN
            }
        }
    }

    fn eval_fast(&self, args: &[f64], rng: &mut Rng) -> f64 {
        let need = self.slots + self.max_stack;
        if need <= 64 {
            let mut buf = [0.0f64; 64];
            self.run(args, &mut buf[..need], rng)
        } else {
            let mut buf = vec![0.0f64; need];
            self.run(args, &mut buf, rng)
        }
    }

    fn run(&self, args: &[f64], buf: &mut [f64], rng: &mut Rng) -> f64 {
        let (locals, stack) = buf.split_at_mut(self.slots);
        locals[..args.len()].copy_from_slice(args);
        let mut sp = 0usize; // number of values on the stack
        let mut pc = 0usize;
        let ops = &self.ops[..];
        while pc < ops.len() {
            match ops[pc] {
                Op::Const(v) => {
                    stack[sp] = v;
                    sp += 1;
                }
                Op::Load(s) => {
                    stack[sp] = locals[s as usize];
                    sp += 1;
                }
                Op::Store(s) => {
                    sp -= 1;
                    locals[s as usize] = stack[sp];
                }
                Op::Un(op) => stack[sp - 1] = builtins::unary(op, stack[sp - 1]),
                Op::Add => {
                    sp -= 1;
                    stack[sp - 1] += stack[sp];
                }
                Op::Sub => {
                    sp -= 1;
                    stack[sp - 1] -= stack[sp];
                }
                Op::Mul => {
                    sp -= 1;
                    stack[sp - 1] *= stack[sp];
                }
                Op::Div => {
                    sp -= 1;
                    stack[sp - 1] = builtins::divide(stack[sp - 1], stack[sp]);
                }
                Op::Bin(op) => {
                    sp -= 1;
                    stack[sp - 1] = builtins::binary(op, stack[sp - 1], stack[sp]);
                }
                Op::IntBin(op) => {
                    sp -= 1;
                    stack[sp - 1] = builtins::int_binary_f64(op, stack[sp - 1], stack[sp]);
                }
                Op::F1(f) => stack[sp - 1] = f(stack[sp - 1]),
                Op::F2(f) => {
                    sp -= 1;
                    stack[sp - 1] = f(stack[sp - 1], stack[sp]);
                }
                Op::F3(f) => {
                    sp -= 2;
                    stack[sp - 1] = f(stack[sp - 1], stack[sp], stack[sp + 1]);
                }
                Op::Rand => stack[sp - 1] = rng.rand(stack[sp - 1]),
                Op::Branch { else_, end } => {
                    sp -= 1;
                    match builtins::is_true(stack[sp]) {
                        None => {
                            stack[sp] = f64::NAN;
                            sp += 1;
                            pc = end as usize;
                            continue;
                        }
                        Some(false) => {
                            pc = else_ as usize;
                            continue;
                        }
                        Some(true) => {}
                    }
                }
                Op::Jump(t) => {
                    pc = t as usize;
                    continue;
                }
                Op::AndJump(t) | Op::OrJump(t) => {
                    let short = !matches!(ops[pc], Op::AndJump(_));
                    sp -= 1;
                    match builtins::is_true(stack[sp]) {
                        None => {
                            stack[sp] = f64::NAN;
                            sp += 1;
                            pc = t as usize;
                            continue;
                        }
                        Some(v) if v == short => {
                            stack[sp] = if short { 1.0 } else { 0.0 };
                            sp += 1;
                            pc = t as usize;
                            continue;
                        }
                        Some(_) => {}
                    }
                }
                Op::Truth => {
                    stack[sp - 1] = match builtins::is_true(stack[sp - 1]) {
                        None => f64::NAN,
                        Some(true) => 1.0,
                        Some(false) => 0.0,
                    }
                }
            }
            pc += 1;
        }
        if sp == 0 {
            f64::NAN
        } else {
            stack[sp - 1]
        }
    }
}
