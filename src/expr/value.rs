//! gnuplot's values: integers, reals and complex numbers, with gnuplot 5.4's arithmetic.
//!
//! gnuplot keeps two kinds of number: 64-bit integers and complex numbers (a real is a complex
//! number whose imaginary part is 0). [`Value`] has the three cases apart so that the common real
//! path does no complex arithmetic; [`Value::complex`] folds an imaginary part of exactly 0 back
//! into a real, as gnuplot prints `{1,0}` as `1.0`.
//!
//! The rules, each checked against gnuplot 5.4 (see `tests.rs` and `tests/gnuplot_arith.rs`):
//! - `+ - *` on two integers stay integers; an overflowing result becomes the real result
//!   (`2**62*4 = 1.84467e+19`); unary minus wraps as gnuplot's does (`-(-2**63)` is `-2**63`).
//! - `/` on two integers truncates toward zero (`7/-2 = -3`); `%` takes integers only; division
//!   by zero is undefined.
//! - `**`: integer to a non-negative integer is exact while it fits; integer to a negative one is
//!   a real (`2**-2 = 0.25`); a real base with an integer exponent is `powf`; a negative or complex
//!   base with a real or complex exponent goes through the polar form, so `(-8)**(1/3.)` is
//!   `{1.0, 1.73205}` and `(-2)**2.` has a tiny imaginary part, as in gnuplot.
//! - Comparisons `< <= > >=` compare real parts, `==`/`!=` both parts; a NaN operand gives NaN
//!   (an undefined point stays undefined, where gnuplot would compare NaN as false).
//! - Elementary functions (`sqrt exp log log10 sin cos tan sinh cosh tanh asin acos atan asinh
//!   acosh atanh`) are defined on complex arguments with gnuplot's branches; out of the real
//!   domain they return complex values (`sqrt(-4) = {0.0, 2.0}`, `acosh(0.5) = {0.0, 1.0472}`),
//!   except where gnuplot says "undefined value" (`log(0)`, `atanh(2)`, `atan({0,2})`).
//! - `real imag abs arg` take complex arguments; `floor ceil int sgn` and the special functions
//!   use the real part (as gnuplot does), Bessel functions refuse a complex argument.
//!
//! An undefined value is a real NaN; [`Value::to_plot`] turns a value into the real that a plot
//! draws (NaN when the imaginary part is not ~0).

use super::builtins::{self, Builtin};
use super::parser::{BinOp, UnOp};
use std::f64::consts::{FRAC_PI_2, LN_10, PI};

/// A value of a gnuplot expression.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// A 64-bit integer (`1`, `7/2`, `floor(x)`, `n!`).
    Int(i64),
    /// A real number; NaN is gnuplot's undefined value.
    Real(f64),
    /// A complex number whose imaginary part is not 0.
    Complex(f64, f64),
}

/// Why an evaluation stopped: gnuplot's run-time errors (`undefined value` is not one: it is a
/// NaN value).
pub(crate) type EvalError = String;

/// The result of an operation on values.
pub(crate) type VResult = Result<Value, EvalError>;

impl Value {
    /// `re + im·i`, a [`Value::Real`] when `im` is 0.
    pub fn complex(re: f64, im: f64) -> Value {
        if im == 0.0 {
            Value::Real(re)
        } else {
            Value::Complex(re, im)
        }
    }

    /// The real part (an integer as `f64`).
    pub fn re(self) -> f64 {
        match self {
            Value::Int(n) => n as f64,
            Value::Real(x) | Value::Complex(x, _) => x,
        }
    }

    /// The imaginary part (0 for integers and reals).
    pub fn im(self) -> f64 {
        match self {
            Value::Complex(_, y) => y,
            _ => 0.0,
        }
    }

    /// Whether the value is undefined (a NaN part).
    pub fn is_undefined(self) -> bool {
        self.re().is_nan() || self.im().is_nan()
    }

    /// Whether the value is gnuplot's `NaN` value (`int(1e30)`, the variable `NaN`), which
    /// `print` prints as `NaN`, rather than the undefined value (`1/0`), which it refuses.
    pub fn is_nan_value(self) -> bool {
        matches!(self, Value::Real(x) if builtins::is_nan_value(x))
    }

    /// The real a plot draws: the real part when `|imag| <= zero` (gnuplot's `set zero` rule,
    /// 1e-8 by default), else NaN (an undefined point).
    pub fn to_plot(self, zero: f64) -> f64 {
        match self {
            Value::Complex(x, y) if y.abs() <= zero => x,
            Value::Complex(..) => f64::NAN,
            v => v.re(),
        }
    }

    fn parts(self) -> (f64, f64) {
        (self.re(), self.im())
    }
}

/// `value` as gnuplot's `print` shows it, with reals in the seed's `%g` (6 significant digits):
/// integers in full, reals as `%g`, complex values as gnuplot 5.4 writes them, `{re, im}` with a
/// `.0` added to a part that prints without a point (`{0.0, 2.0}`).
pub fn format_value(value: Value) -> String {
    match value {
        Value::Int(n) => n.to_string(),
        Value::Real(x) => super::format_g(x, 6),
        Value::Complex(x, y) => format!("{{{}, {}}}", complex_part(x), complex_part(y)),
    }
}

fn complex_part(v: f64) -> String {
    let s = super::format_g(v, 6);
    if v.is_finite() && !s.contains(['.', 'e']) {
        s + ".0"
    } else {
        s
    }
}

// ----- complex arithmetic on (re, im) pairs -----

type C = (f64, f64);

fn c_mul(a: C, b: C) -> C {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

fn c_div(a: C, b: C) -> C {
    let d = b.0 * b.0 + b.1 * b.1;
    if d == 0.0 {
        return (f64::NAN, 0.0);
    }
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}

fn c_abs(a: C) -> f64 {
    a.0.hypot(a.1)
}

fn c_arg(a: C) -> f64 {
    a.1.atan2(a.0)
}

fn c_exp(a: C) -> C {
    let m = a.0.exp();
    (m * a.1.cos(), m * a.1.sin())
}

fn c_log(a: C) -> C {
    if a.0 == 0.0 && a.1 == 0.0 {
        return (f64::NAN, 0.0);
    }
    (c_abs(a).ln(), c_arg(a))
}

fn c_sqrt(a: C) -> C {
    let r = c_abs(a);
    let re = ((r + a.0) / 2.0).sqrt();
    let im = ((r - a.0) / 2.0).sqrt();
    (re, if a.1 < 0.0 { -im } else { im })
}

fn c_pow(a: C, b: C) -> C {
    if a.0 == 0.0 && a.1 == 0.0 {
        return if b.1 == 0.0 && b.0 > 0.0 {
            (0.0, 0.0)
        } else {
            (f64::NAN, 0.0)
        };
    }
    let (r, t) = (c_abs(a), c_arg(a));
    let ln_r = r.ln();
    let mag = (b.0 * ln_r - b.1 * t).exp();
    let ang = b.0 * t + b.1 * ln_r;
    (mag * ang.cos(), mag * ang.sin())
}

fn val(c: C) -> Value {
    Value::complex(c.0, c.1)
}

/// `-i·ln(i·z + sqrt(1 - z²))`.
fn c_asin(z: C) -> C {
    let s = c_sqrt((1.0 - (z.0 * z.0 - z.1 * z.1), -2.0 * z.0 * z.1));
    let l = c_log((s.0 - z.1, s.1 + z.0));
    (l.1, -l.0)
}

/// `(i/2)·ln((i + z)/(i - z))`.
fn c_atan(z: C) -> C {
    let q = c_div((z.0, 1.0 + z.1), (-z.0, 1.0 - z.1));
    let l = c_log(q);
    (-l.1 / 2.0, l.0 / 2.0)
}

// ----- operators -----

fn int_or_real(v: Option<i64>, real: f64) -> Value {
    v.map_or(Value::Real(real), Value::Int)
}

fn nan_cmp(a: Value, b: Value) -> bool {
    (a.is_undefined() && !a.is_nan_value()) || (b.is_undefined() && !b.is_nan_value())
}

/// A binary operator on two values (gnuplot 5.4's rules, see the module docs).
pub(crate) fn binary(op: BinOp, a: Value, b: Value) -> VResult {
    use Value::{Int, Real};
    if let (Int(x), Int(y)) = (a, b) {
        let (fx, fy) = (x as f64, y as f64);
        return Ok(match op {
            BinOp::Add => int_or_real(x.checked_add(y), fx + fy),
            BinOp::Sub => int_or_real(x.checked_sub(y), fx - fy),
            BinOp::Mul => int_or_real(x.checked_mul(y), fx * fy),
            BinOp::Div if y == 0 => Real(f64::NAN),
            BinOp::Div => int_or_real(x.checked_div(y), fx / fy),
            BinOp::Rem if y == 0 => Real(f64::NAN),
            BinOp::Rem => Int(x.checked_rem(y).unwrap_or(0)),
            BinOp::Pow if y < 0 && x == 0 => Real(f64::NAN),
            BinOp::Pow if y < 0 => Real(fx.powf(fy)),
            BinOp::Pow => int_or_real(
                u32::try_from(y).ok().and_then(|e| x.checked_pow(e)),
                fx.powf(fy),
            ),
            BinOp::Lt => Int(i64::from(x < y)),
            BinOp::Le => Int(i64::from(x <= y)),
            BinOp::Gt => Int(i64::from(x > y)),
            BinOp::Ge => Int(i64::from(x >= y)),
            BinOp::Eq => Int(i64::from(x == y)),
            BinOp::Ne => Int(i64::from(x != y)),
        });
    }
    let cmp = |r: bool| {
        if nan_cmp(a, b) {
            Real(f64::NAN)
        } else {
            Int(i64::from(r))
        }
    };
    let (x, y) = (a.parts(), b.parts());
    let real = x.1 == 0.0 && y.1 == 0.0;
    Ok(match op {
        BinOp::Add => Value::complex(x.0 + y.0, x.1 + y.1),
        BinOp::Sub => Value::complex(x.0 - y.0, x.1 - y.1),
        BinOp::Mul if real => Real(x.0 * y.0),
        BinOp::Mul => val(c_mul(x, y)),
        BinOp::Div if real && y.0 == 0.0 => Real(f64::NAN),
        BinOp::Div if real => Real(x.0 / y.0),
        BinOp::Div => val(c_div(x, y)),
        BinOp::Rem => return Err("non-integer operand for %".to_string()),
        BinOp::Pow => power(a, b),
        BinOp::Lt => cmp(x.0 < y.0),
        BinOp::Le => cmp(x.0 <= y.0),
        BinOp::Gt => cmp(x.0 > y.0),
        BinOp::Ge => cmp(x.0 >= y.0),
        BinOp::Eq => cmp(x == y),
        BinOp::Ne => cmp(x != y),
    })
}

/// `a ** b` when not both are integers.
fn power(a: Value, b: Value) -> Value {
    match (a, b) {
        (Value::Int(_) | Value::Real(_), Value::Int(n)) => Value::Real(a.re().powf(n as f64)),
        (Value::Int(_) | Value::Real(_), Value::Real(e)) if a.re() >= 0.0 || e.is_nan() => {
            Value::Real(a.re().powf(e))
        }
        _ if a.is_undefined() || b.is_undefined() => Value::Real(f64::NAN),
        _ => val(c_pow(a.parts(), b.parts())),
    }
}

/// A unary operator on a value.
pub(crate) fn unary(op: UnOp, a: Value) -> VResult {
    match (op, a) {
        (UnOp::Neg, Value::Int(n)) => Ok(Value::Int(n.wrapping_neg())),
        (UnOp::Neg, Value::Real(x)) => Ok(Value::Real(-x)),
        (UnOp::Neg, Value::Complex(x, y)) => Ok(Value::Complex(-x, -y)),
        (UnOp::Not, v) => Ok(match truth(v)? {
            None => Value::Real(f64::NAN),
            Some(t) => Value::Int(i64::from(!t)),
        }),
        (UnOp::Fact, Value::Int(n)) => Ok(factorial(n)),
        (UnOp::Fact, _) => Err("factorial (!) argument must be an integer".to_string()),
    }
}

/// `n!` as gnuplot 5.4: 1 below 1, exact integers up to `20!`, reals beyond.
fn factorial(n: i64) -> Value {
    let mut p: i64 = 1;
    for k in 2..=n {
        match p.checked_mul(k) {
            Some(q) => p = q,
            None => return Value::Real(builtins::factorial(n as f64)),
        }
    }
    Value::Int(p)
}

/// The truth of a condition (`?:`, `&&`, `||`, `!`): integers only, as in gnuplot 5.4; a real
/// or complex value (`0.5 ? 1 : 2`, `!1.0`, `x && 1` with a real `x`) is gnuplot's error
/// "non-integer passed to boolean operator".
pub(crate) fn truth(v: Value) -> Result<Option<bool>, EvalError> {
    match v {
        Value::Int(n) => Ok(Some(n != 0)),
        Value::Real(_) | Value::Complex(..) => Err(NON_INTEGER_BOOLEAN.to_string()),
    }
}

/// gnuplot's message for a real or complex operand of `?:`, `&&`, `||` or `!`.
pub(crate) const NON_INTEGER_BOOLEAN: &str = "non-integer passed to boolean operator";

// ----- built-in functions on values -----

/// How a built-in is applied to values.
#[derive(Clone, Copy)]
pub(crate) enum ValueFn {
    /// A function of one value.
    F1(fn(Value) -> VResult),
    /// A real function of one argument, applied to the real part (gnuplot's `erf`, `gamma`,
    /// `lgamma`, `norm`, `invnorm`, `inverf` do so).
    Real1(fn(f64) -> f64),
    /// A real function of two arguments, applied to the real parts.
    F2(fn(f64, f64) -> f64),
    /// A real function of three arguments, applied to the real parts.
    F3(fn(f64, f64, f64) -> f64),
    /// `rand(x)`.
    Rand,
}

/// Lifts a real function: a real argument in its domain gives `f(x)`; a complex argument or a
/// real one where `f` is NaN goes to the complex version `c`.
fn lift(a: Value, f: fn(f64) -> f64, c: fn(C) -> C) -> VResult {
    let x = a.re();
    if a.im() == 0.0 {
        let v = f(x);
        if !v.is_nan() || x.is_nan() {
            return Ok(Value::Real(v));
        }
    }
    Ok(val(c(a.parts())))
}

fn v_sqrt(a: Value) -> VResult {
    lift(a, f64::sqrt, c_sqrt)
}

fn v_exp(a: Value) -> VResult {
    lift(a, f64::exp, c_exp)
}

fn v_log(a: Value) -> VResult {
    if a.re() == 0.0 && a.im() == 0.0 {
        return Ok(Value::Real(f64::NAN));
    }
    lift(a, f64::ln, c_log)
}

fn v_log10(a: Value) -> VResult {
    match v_log(a)? {
        Value::Complex(x, y) => Ok(Value::complex(x / LN_10, y / LN_10)),
        _ if a.im() == 0.0 => Ok(Value::Real(a.re().log10())),
        v => Ok(Value::Real(v.re() / LN_10)),
    }
}

fn v_sin(a: Value) -> VResult {
    lift(a, f64::sin, |(x, y)| {
        (x.sin() * y.cosh(), x.cos() * y.sinh())
    })
}

fn v_cos(a: Value) -> VResult {
    lift(a, f64::cos, |(x, y)| {
        (x.cos() * y.cosh(), -x.sin() * y.sinh())
    })
}

fn v_tan(a: Value) -> VResult {
    lift(a, f64::tan, |z| {
        let s = (z.0.sin() * z.1.cosh(), z.0.cos() * z.1.sinh());
        let c = (z.0.cos() * z.1.cosh(), -z.0.sin() * z.1.sinh());
        c_div(s, c)
    })
}

fn v_sinh(a: Value) -> VResult {
    lift(a, f64::sinh, |(x, y)| {
        (x.sinh() * y.cos(), x.cosh() * y.sin())
    })
}

fn v_cosh(a: Value) -> VResult {
    lift(a, f64::cosh, |(x, y)| {
        (x.cosh() * y.cos(), x.sinh() * y.sin())
    })
}

fn v_tanh(a: Value) -> VResult {
    lift(a, f64::tanh, |z| {
        let s = (z.0.sinh() * z.1.cos(), z.0.cosh() * z.1.sin());
        let c = (z.0.cosh() * z.1.cos(), z.0.sinh() * z.1.sin());
        c_div(s, c)
    })
}

/// `asin(x)` of a real `|x| > 1`: `(sgn(x)·pi/2, ln(|x| + sqrt(x² - 1)))`, gnuplot's branch.
fn asin_outside(x: f64) -> C {
    (FRAC_PI_2.copysign(x), (x.abs() + (x * x - 1.0).sqrt()).ln())
}

fn v_asin(a: Value) -> VResult {
    if a.im() == 0.0 && a.re().abs() > 1.0 {
        return Ok(val(asin_outside(a.re())));
    }
    lift(a, f64::asin, c_asin)
}

fn v_acos(a: Value) -> VResult {
    if a.im() == 0.0 && a.re().abs() > 1.0 {
        let s = asin_outside(a.re());
        return Ok(val((FRAC_PI_2 - s.0, -s.1)));
    }
    lift(a, f64::acos, |z| {
        let s = c_asin(z);
        (FRAC_PI_2 - s.0, -s.1)
    })
}

fn v_atan(a: Value) -> VResult {
    if a.re() == 0.0 && a.im().abs() >= 1.0 {
        return Ok(Value::Real(f64::NAN));
    }
    lift(a, f64::atan, c_atan)
}

fn v_asinh(a: Value) -> VResult {
    // asinh(z) = -i·asin(i·z)
    lift(a, f64::asinh, |(x, y)| {
        let s = c_asin((-y, x));
        (s.1, -s.0)
    })
}

fn v_acosh(a: Value) -> VResult {
    // ln(z + sqrt(z + 1)·sqrt(z - 1))
    lift(a, f64::acosh, |(x, y)| {
        let p = c_mul(c_sqrt((x + 1.0, y)), c_sqrt((x - 1.0, y)));
        c_log((x + p.0, y + p.1))
    })
}

fn v_atanh(a: Value) -> VResult {
    if a.im() == 0.0 {
        // gnuplot: undefined for real |x| >= 1.
        let x = a.re();
        return Ok(Value::Real(if x.abs() >= 1.0 {
            f64::NAN
        } else {
            x.atanh()
        }));
    }
    // ½·ln((1 + z)/(1 - z))
    let (x, y) = a.parts();
    let l = c_log(c_div((1.0 + x, y), (1.0 - x, -y)));
    Ok(val((l.0 / 2.0, l.1 / 2.0)))
}

fn v_abs(a: Value) -> VResult {
    Ok(match a {
        Value::Int(n) => Value::Int(n.wrapping_abs()),
        Value::Real(x) => Value::Real(x.abs()),
        Value::Complex(x, y) => Value::Real(c_abs((x, y))),
    })
}

fn v_arg(a: Value) -> VResult {
    Ok(Value::Real(match a {
        Value::Complex(x, y) => c_arg((x, y)),
        v if v.re().is_nan() => f64::NAN,
        v if v.re() < 0.0 => PI,
        _ => 0.0,
    }))
}

fn v_real(a: Value) -> VResult {
    Ok(Value::Real(a.re()))
}

fn v_imag(a: Value) -> VResult {
    Ok(Value::Real(if a.re().is_nan() { f64::NAN } else { a.im() }))
}

fn v_sgn(a: Value) -> VResult {
    let x = a.re();
    Ok(if x.is_nan() {
        Value::Real(x)
    } else {
        Value::Int(i64::from(x > 0.0) - i64::from(x < 0.0))
    })
}

/// `floor`, `ceil`, `int` of the real part: an integer, NaN when it does not fit (gnuplot's
/// `int(1e30)` prints `NaN`).
fn to_int(x: f64) -> Value {
    if builtins::is_exact_integer(x) {
        Value::Int(x as i64)
    } else {
        Value::Real(builtins::NAN_VALUE)
    }
}

fn v_floor(a: Value) -> VResult {
    Ok(match a {
        Value::Int(n) => Value::Int(n),
        v => to_int(v.re().floor()),
    })
}

fn v_ceil(a: Value) -> VResult {
    Ok(match a {
        Value::Int(n) => Value::Int(n),
        v => to_int(v.re().ceil()),
    })
}

fn v_int(a: Value) -> VResult {
    Ok(match a {
        Value::Int(n) => Value::Int(n),
        v => to_int(v.re().trunc()),
    })
}

/// The built-in `name` on values; `real_fn` is its real version (from [`builtins::builtin`]).
pub(crate) fn value_fn(name: &str, real_fn: Builtin) -> ValueFn {
    let f: fn(Value) -> VResult = match name {
        "sqrt" => v_sqrt,
        "exp" => v_exp,
        "log" => v_log,
        "log10" => v_log10,
        "sin" => v_sin,
        "cos" => v_cos,
        "tan" => v_tan,
        "sinh" => v_sinh,
        "cosh" => v_cosh,
        "tanh" => v_tanh,
        "asin" => v_asin,
        "acos" => v_acos,
        "atan" => v_atan,
        "asinh" => v_asinh,
        "acosh" => v_acosh,
        "atanh" => v_atanh,
        "abs" => v_abs,
        "arg" => v_arg,
        "real" => v_real,
        "imag" => v_imag,
        "sgn" => v_sgn,
        "floor" => v_floor,
        "ceil" => v_ceil,
        "int" => v_int,
        "besj0" => |a| bessel(a, libm::j0),
        "besj1" => |a| bessel(a, libm::j1),
        "besy0" => |a| bessel(a, libm::y0),
        "besy1" => |a| bessel(a, libm::y1),
        _ => {
            return match real_fn {
                Builtin::F1(f) | Builtin::F1Int(f) => ValueFn::Real1(f),
                Builtin::F2(f) => ValueFn::F2(f),
                Builtin::F3(f) => ValueFn::F3(f),
                Builtin::Rand => ValueFn::Rand,
            }
        }
    };
    ValueFn::F1(f)
}

fn bessel(a: Value, f: fn(f64) -> f64) -> VResult {
    if a.im() != 0.0 {
        return Err("can only do bessel functions of reals".to_string());
    }
    Ok(Value::Real(f(a.re())))
}
