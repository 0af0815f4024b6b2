//! Built-in functions, operator semantics and the `rand` generator.
//!
//! These are the real functions of the fast `f64` program; gnuplot's integer operations are
//! [`int_binary`] on integers carried in `f64`s. Where gnuplot's value is complex (`sqrt(-1)`,
//! `log(-1)`, `(-8)**(1/3.)`, `asin(2)`) the result here is NaN and the value program (see
//! `value.rs`) computes it; division by zero is NaN (gnuplot's undefined value), `log(0)` is
//! -inf. Evaluation never fails: the caller treats non-finite values as undefined points.
//!
//! Special functions come from two pure-Rust crates: `libm` (the musl maths library: Bessel
//! `j0 j1 y0 y1`, `erf`, `erfc`, `tgamma`, `lgamma`) and `puruspe` (inverse error function
//! `inverf`); the regularised incomplete gamma and beta are computed here, in logarithms.

use super::parser::{BinOp, UnOp};

/// How a built-in is evaluated.
#[derive(Clone, Copy)]
pub(crate) enum Builtin {
    /// A pure function of one argument.
    F1(fn(f64) -> f64),
    /// A function of one argument whose value gnuplot makes an integer (`floor`, `ceil`, `int`).
    F1Int(fn(f64) -> f64),
    /// A pure function of two arguments.
    F2(fn(f64, f64) -> f64),
    /// A pure function of three arguments.
    F3(fn(f64, f64, f64) -> f64),
    /// `rand(x)`, which reads and advances a [`Rng`].
    Rand,
}

impl Builtin {
    /// Number of arguments.
    pub(crate) fn arity(self) -> usize {
        match self {
            Builtin::F1(_) | Builtin::F1Int(_) | Builtin::Rand => 1,
            Builtin::F2(_) => 2,
            Builtin::F3(_) => 3,
        }
    }
}

/// The built-in function called `name`, if any.
pub(crate) fn builtin(name: &str) -> Option<Builtin> {
    use Builtin::*;
    Some(match name {
        "abs" => F1(f64::abs),
        "acos" => F1(f64::acos),
        "acosh" => F1(f64::acosh),
        "arg" => F1(arg),
        "asin" => F1(f64::asin),
        "asinh" => F1(f64::asinh),
        "atan" => F1(f64::atan),
        "atan2" => F2(f64::atan2),
        "atanh" => F1(f64::atanh),
        "besj0" => F1(libm::j0),
        "besj1" => F1(libm::j1),
        "besy0" => F1(libm::y0),
        "besy1" => F1(libm::y1),
        "ceil" => F1Int(ceil),
        "cos" => F1(f64::cos),
        "cosh" => F1(f64::cosh),
        "erf" => F1(libm::erf),
        "erfc" => F1(libm::erfc),
        "exp" => F1(f64::exp),
        "floor" => F1Int(floor),
        "gamma" => F1(libm::tgamma),
        "ibeta" => F3(ibeta),
        "igamma" => F2(igamma),
        "imag" => F1(imag),
        "int" => F1Int(int),
        "inverf" => F1(inverf),
        "invnorm" => F1(invnorm),
        "lgamma" => F1(libm::lgamma),
        // gnuplot: the logarithm of 0 is undefined, not -inf (which `!` or a comparison would
        // turn into a defined value).
        "log" => F1(|x| if x == 0.0 { f64::NAN } else { x.ln() }),
        "log10" => F1(|x| if x == 0.0 { f64::NAN } else { x.log10() }),
        "norm" => F1(norm),
        "rand" => Rand,
        "real" => F1(real),
        "sgn" => F1(sgn),
        "sin" => F1(f64::sin),
        "sinh" => F1(f64::sinh),
        "sqrt" => F1(f64::sqrt),
        "tan" => F1(f64::tan),
        "tanh" => F1(f64::tanh),
        _ => return None,
    })
}

/// gnuplot's `NaN`: a value, not the undefined value (`print int(1e30)` prints `NaN` where
/// `print 1/0` is the error "undefined value"). A NaN with its own payload, which arithmetic
/// carries along (`int(1e30)+1` is `NaN` too); plots draw it, like any NaN, as an undefined
/// point.
pub(crate) const NAN_VALUE: f64 = f64::from_bits(0x7ff8_0000_004e_614e);

/// Whether `x` is gnuplot's `NaN` value ([`NAN_VALUE`], either sign).
pub(crate) fn is_nan_value(x: f64) -> bool {
    x.to_bits() & !(1 << 63) == NAN_VALUE.to_bits()
}

/// An integer-valued result of `floor`, `ceil` or `int`: gnuplot's `NaN` value when it is not
/// an integer gnuplot can hold (`int(1e30)` prints `NaN` in gnuplot 5.4).
fn integer_or_nan(v: f64) -> f64 {
    if is_exact_integer(v) {
        v
    } else {
        NAN_VALUE
    }
}

fn floor(x: f64) -> f64 {
    integer_or_nan(x.floor())
}

fn ceil(x: f64) -> f64 {
    integer_or_nan(x.ceil())
}

fn int(x: f64) -> f64 {
    integer_or_nan(x.trunc())
}

/// Real division as gnuplot: division by zero is undefined (NaN), not ±inf.
#[inline]
pub(crate) fn divide(a: f64, b: f64) -> f64 {
    if b == 0.0 {
        f64::NAN
    } else {
        a / b
    }
}

/// `arg(x)` of a real number: 0 for `x >= 0`, pi for `x < 0`.
fn arg(x: f64) -> f64 {
    if x.is_nan() {
        x
    } else if x < 0.0 {
        std::f64::consts::PI
    } else {
        0.0
    }
}

/// `imag(x)` of a real number: 0.
fn imag(x: f64) -> f64 {
    if x.is_nan() {
        x
    } else {
        0.0
    }
}

/// `real(x)` of a real number: `x`.
fn real(x: f64) -> f64 {
    x
}

/// `sgn(x)`: 1, 0 or -1 (gnuplot gives 0 for 0).
fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        x * 0.0 // 0 for ±0, NaN for NaN
    }
}

/// `norm(x)`: the standard normal cumulative distribution.
fn norm(x: f64) -> f64 {
    0.5 * libm::erfc(-x / std::f64::consts::SQRT_2)
}

/// `inverf(x)`: the inverse error function on (-1, 1); ±inf at ±1, NaN outside.
fn inverf(x: f64) -> f64 {
    if x.is_nan() || x.abs() > 1.0 {
        f64::NAN
    } else if x == 1.0 {
        f64::INFINITY
    } else if x == -1.0 {
        f64::NEG_INFINITY
    } else {
        puruspe::inverf(x)
    }
}

/// `invnorm(p)`: the inverse of [`norm`], `sqrt(2) * inverf(2p - 1)`.
fn invnorm(p: f64) -> f64 {
    std::f64::consts::SQRT_2 * inverf(2.0 * p - 1.0)
}

/// `igamma(a, x)`: regularised lower incomplete gamma `P(a, x)`, for `a > 0`, `x >= 0`.
fn igamma(a: f64, x: f64) -> f64 {
    if a.is_nan() || x.is_nan() || a <= 0.0 || x < 0.0 {
        f64::NAN
    } else if x == f64::INFINITY {
        1.0
    } else if a == f64::INFINITY {
        f64::NAN
    } else if x == 0.0 {
        0.0
    } else {
        regularized_lower_gamma(a, x)
    }
}

/// `P(a, x)` for finite `a > 0`, `x > 0`: the power series `Σ x^n / (a(a+1)…(a+n))` below
/// `x = a + 1`, else `1 - Q(a, x)` with `Q` from its continued fraction (modified Lentz), both
/// scaled by `exp(a ln x - x - lgamma(a))` computed in logarithms so that large `a` (where
/// `puruspe::gammp` gives NaN: `igamma(100, 80)`) stays finite.
fn regularized_lower_gamma(a: f64, x: f64) -> f64 {
    let log_scale = a * x.ln() - x - libm::lgamma(a);
    if x < a + 1.0 {
        let (mut term, mut sum, mut n) = (1.0 / a, 1.0 / a, a);
        for _ in 0..100_000 {
            n += 1.0;
            term *= x / n;
            sum += term;
            if term.abs() < sum.abs() * 1e-17 {
                break;
            }
        }
        (sum.ln() + log_scale).exp().min(1.0)
    } else {
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..100_000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let delta = d * c;
            h *= delta;
            if (delta - 1.0).abs() < 1e-16 {
                break;
            }
        }
        (1.0 - (h.ln() + log_scale).exp()).max(0.0)
    }
}

/// `ibeta(p, q, x)`: regularised incomplete beta `I_x(p, q)`, for `p, q > 0`, `0 <= x <= 1`.
fn ibeta(p: f64, q: f64, x: f64) -> f64 {
    let valid = p > 0.0 && q > 0.0 && p.is_finite() && q.is_finite() && (0.0..=1.0).contains(&x);
    if valid && (x == 0.0 || x == 1.0) {
        x
    } else if valid && x > (p + 1.0) / (p + q + 2.0) {
        1.0 - beta_fraction(q, p, 1.0 - x)
    } else if valid {
        beta_fraction(p, q, x)
    } else {
        f64::NAN
    }
}

/// `I_x(p, q)` for `0 < x < 1` below the mean: the continued fraction of the incomplete beta
/// (modified Lentz) times `x^p (1-x)^q / (p B(p, q))`, the prefactor in logarithms so that large
/// `p`, `q` stay finite (`ibeta(4000, 4000, 0.5) = 0.5`, where `puruspe::betai` gave 0).
fn beta_fraction(p: f64, q: f64, x: f64) -> f64 {
    let log_scale =
        p * x.ln() + q * (-x).ln_1p() - libm::lgamma(p) - libm::lgamma(q) + libm::lgamma(p + q);
    let tiny = 1e-300;
    let clamp = |v: f64| if v.abs() < tiny { tiny } else { v };
    let mut c = 1.0;
    let mut d = 1.0 / clamp(1.0 - (p + q) * x / (p + 1.0));
    let mut h = d;
    for m in 1..100_000 {
        let m = m as f64;
        let even = m * (q - m) * x / ((p + 2.0 * m - 1.0) * (p + 2.0 * m));
        d = 1.0 / clamp(1.0 + even * d);
        c = clamp(1.0 + even / c);
        h *= d * c;
        let odd = -(p + m) * (p + q + m) * x / ((p + 2.0 * m) * (p + 2.0 * m + 1.0));
        d = 1.0 / clamp(1.0 + odd * d);
        c = clamp(1.0 + odd / c);
        let delta = d * c;
        h *= delta;
        if (delta - 1.0).abs() < 1e-16 {
            break;
        }
    }
    ((log_scale + h.ln()).exp() / p).clamp(0.0, 1.0)
}

/// `n!` as gnuplot 5.4 has it for an integer `n`: the product `1·2·…·n`, so 1 for `n < 1`
/// (`(-1)! = 1`); exact up to `20!`, a real product beyond (`21! = 5.10909e+19`). Non-integer
/// arguments are rejected before evaluation (gnuplot: "factorial (!) argument must be an
/// integer"); for them this returns `gamma(n + 1)`.
pub(crate) fn factorial(n: f64) -> f64 {
    if n.fract() == 0.0 && n < 1.0 {
        1.0
    } else if (0.0..=170.0).contains(&n) && n.fract() == 0.0 {
        let mut p = 1.0;
        let mut k = 2.0;
        while k <= n {
            p *= k;
            k += 1.0;
        }
        p
    } else {
        libm::tgamma(n + 1.0)
    }
}

/// 1 or 0 for a truth value; NaN stays NaN.
fn truth(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

/// A unary operator applied to `a`.
pub(crate) fn unary(op: UnOp, a: f64) -> f64 {
    match op {
        UnOp::Neg => -a,
        UnOp::Not => {
            if a.is_nan() {
                a
            } else {
                truth(a == 0.0)
            }
        }
        UnOp::Fact => factorial(a),
    }
}

/// A binary operator applied to `a` and `b`.
///
/// Comparisons give 1 or 0, and NaN when either side is undefined (an undefined point stays
/// undefined; gnuplot's `NaN` value compares as C's NaN: `NaN > 0` is 0, `NaN != NaN` 1).
/// `/` is always real division (`1/2 = 0.5`); `%` is C's `fmod` (sign of the dividend).
pub(crate) fn binary(op: BinOp, a: f64, b: f64) -> f64 {
    let undefined = |x: f64| x.is_nan() && !is_nan_value(x);
    let cmp = |r: bool| {
        if undefined(a) || undefined(b) {
            f64::NAN
        } else {
            truth(r)
        }
    };
    match op {
        BinOp::Add => a + b,
        BinOp::Sub => a - b,
        BinOp::Mul => a * b,
        BinOp::Div => divide(a, b),
        BinOp::Rem => a % b,
        BinOp::Pow => pow_integer_exponent(a, b),
        BinOp::Lt => cmp(a < b),
        BinOp::Le => cmp(a <= b),
        BinOp::Gt => cmp(a > b),
        BinOp::Ge => cmp(a >= b),
        BinOp::Eq => cmp(a == b),
        BinOp::Ne => cmp(a != b),
    }
}

/// `a ** b` for an integer exponent `b` carried in an `f64`: `powf`, except that an undefined
/// operand stays undefined (`powf(NaN, 0)` would be 1).
fn pow_integer_exponent(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.powf(b)
    }
}

/// `a ** b` for a real exponent `b`: `powf` for a base `>= 0`, NaN for a negative base (where
/// gnuplot's result is complex: [`Compiled`](super::Compiled) then asks the value program).
pub(crate) fn pow_real(a: f64, b: f64) -> f64 {
    if a >= 0.0 && !b.is_nan() {
        a.powf(b)
    } else {
        f64::NAN
    }
}

/// Whether `v` carries an integer: integral and inside gnuplot's 64-bit range.
pub(crate) fn is_exact_integer(v: f64) -> bool {
    v.fract() == 0.0 && v.abs() < 9_223_372_036_854_775_808.0 // 2**63
}

/// A value that stays an integer while an `f64` carries it exactly, else a real.
fn int_or_real(v: Option<i64>, real: f64) -> (f64, bool) {
    match v {
        Some(n) if (n as f64) as i64 == n && n != i64::MIN => (n as f64, true),
        Some(n) => (n as f64, false),
        None => (real, false),
    }
}

/// gnuplot's integer arithmetic on two integers: the value and whether it is still an integer.
///
/// `/` truncates toward zero (`7/2 = 3`, `-7/2 = -3`), `%` has the sign of the dividend, `**`
/// with a non-negative exponent is an exact power and with a negative one a real (`2**-2 =
/// 0.25`). Division by zero, `% 0` and `0**-1` are undefined (NaN). An overflowing result
/// becomes the real result, as in gnuplot 5.4 (`2**63 = 9.22337e+18`). Integers are carried in
/// `f64`s: every result an `f64` holds exactly stays an integer (`20!`, `2**62`), others
/// beyond 2**53 become reals.
/// Comparisons are not integer operations here: [`binary`] gives them.
pub(crate) fn int_binary(op: BinOp, a: i64, b: i64) -> (f64, bool) {
    let (x, y) = (a as f64, b as f64);
    match op {
        BinOp::Add => int_or_real(a.checked_add(b), x + y),
        BinOp::Sub => int_or_real(a.checked_sub(b), x - y),
        BinOp::Mul => int_or_real(a.checked_mul(b), x * y),
        BinOp::Div if b == 0 => (f64::NAN, false),
        BinOp::Div => int_or_real(a.checked_div(b), x / y),
        BinOp::Rem if b == 0 => (f64::NAN, false),
        BinOp::Rem => int_or_real(a.checked_rem(b), 0.0),
        BinOp::Pow if b < 0 && a == 0 => (f64::NAN, false),
        BinOp::Pow if b < 0 => (x.powf(y), false),
        BinOp::Pow => int_or_real(
            u32::try_from(b).ok().and_then(|e| a.checked_pow(e)),
            x.powf(y),
        ),
        _ => (binary(op, x, y), true),
    }
}

/// [`int_binary`] on integers carried in `f64`s, for the compiled program. A carrier that is
/// not an exact integer (an integer result that overflowed into a real, `2**-1`) is a real:
/// the real operation is applied.
pub(crate) fn int_binary_f64(op: BinOp, a: f64, b: f64) -> f64 {
    if is_exact_integer(a) && is_exact_integer(b) {
        int_binary(op, a as i64, b as i64).0
    } else {
        binary(op, a, b)
    }
}

/// A truth value for `&&`, `||` and `?:`: `None` for NaN, else whether it is non-zero.
pub(crate) fn is_true(a: f64) -> Option<bool> {
    if a.is_nan() {
        None
    } else {
        Some(a != 0.0)
    }
}

/// The deterministic generator behind `rand(x)`.
///
/// L'Ecuyer's combined multiplicative congruential generator (two 31-bit streams, period about
/// 2.3e18), the kind gnuplot uses. Semantics of `rand(x)`, following gnuplot's documentation:
/// `rand(0)` returns the next value in `(0, 1)`; `rand(x)` with `x < 0` resets both seeds to the
/// standard values and returns the first value; `rand(x)` with `x > 0` seeds both streams from
/// `int(x)` and returns the first value of the new sequence; `rand(NaN)` is NaN and leaves the
/// state alone. The sequence is this crate's own and is not claimed to equal gnuplot's digits.
///
/// The state is a value the caller owns (see [`Compiled::eval_with`](super::Compiled::eval_with)),
/// so results never depend on threads: a sequential caller threads one `Rng` through all points;
/// a parallel caller gives point `i` its own [`Rng::stream`]`(i)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rng {
    s1: i64,
    s2: i64,
}

const M1: i64 = 2_147_483_563;
const M2: i64 = 2_147_483_399;
const SEED1: i64 = 12_345;
const SEED2: i64 = 67_890;

impl Default for Rng {
    /// The standard seeds (what `rand(-1)` resets to).
    fn default() -> Self {
        Rng {
            s1: SEED1,
            s2: SEED2,
        }
    }
}

impl Rng {
    /// A generator seeded from `index`: independent-looking streams for parallel callers, the
    /// same for the same index on every run and thread count.
    pub fn stream(index: u64) -> Self {
        // splitmix64 scrambles the index into two seeds.
        let mut z = index.wrapping_add(0x9E37_79B9_7F4A_7C15);
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        Rng {
            s1: 1 + ((z & 0xFFFF_FFFF) as i64) % (M1 - 1),
            s2: 1 + ((z >> 32) as i64) % (M2 - 1),
        }
    }

    /// Seeds both streams from `seed` (clamped into their valid ranges).
    fn seed(&mut self, seed: f64) {
        let s = seed.min(1e15) as i64;
        self.s1 = 1 + (s - 1).rem_euclid(M1 - 1);
        self.s2 = 1 + (s - 1).rem_euclid(M2 - 1);
    }

    /// The next value in `(0, 1)`.
    pub fn next_value(&mut self) -> f64 {
        self.s1 = (40_014 * self.s1) % M1;
        self.s2 = (40_692 * self.s2) % M2;
        let mut z = self.s1 - self.s2;
        if z < 1 {
            z += M1 - 1;
        }
        z as f64 / M1 as f64
    }

    /// `rand(x)` with gnuplot's seeding semantics (see the type's docs).
    pub fn rand(&mut self, x: f64) -> f64 {
        if x.is_nan() {
            return x;
        }
        if x < 0.0 {
            *self = Rng::default();
        } else if x > 0.0 {
            self.seed(x);
        }
        self.next_value()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f1(name: &str) -> fn(f64) -> f64 {
        match builtin(name) {
            Some(Builtin::F1(f) | Builtin::F1Int(f)) => f,
            _ => panic!("{name} is not a one-argument built-in"),
        }
    }

    fn close(a: f64, b: f64, tol: f64) {
        assert!((a - b).abs() <= tol * b.abs().max(1.0), "{a} vs {b}");
    }

    #[test]
    fn known_values() {
        close(f1("besj0")(1.0), 0.765_197_686_557_966_6, 1e-15);
        close(f1("besj1")(1.0), 0.440_050_585_744_933_5, 1e-15);
        close(f1("besy0")(1.0), 0.088_256_964_215_676_96, 1e-14);
        close(f1("besy1")(1.0), -0.781_212_821_300_288_7, 1e-14);
        close(f1("erf")(1.0), 0.842_700_792_949_714_9, 1e-15);
        close(f1("erfc")(1.0), 0.157_299_207_050_285_13, 1e-15);
        assert_eq!(f1("gamma")(5.0), 24.0);
        close(f1("gamma")(0.5), std::f64::consts::PI.sqrt(), 1e-15);
        close(f1("lgamma")(10.0), 362_880f64.ln(), 1e-14);
        close(f1("invnorm")(0.975), 1.959_963_984_540_054, 1e-9);
        close(f1("norm")(1.959_963_984_540_054), 0.975, 1e-12);
        close(f1("inverf")(0.5), 0.476_936_276_204_469_9, 1e-9);
        close(f1("norm")(0.0), 0.5, 0.0);
        let Some(Builtin::F2(ig)) = builtin("igamma") else {
            panic!()
        };
        // the incomplete gamma is good to about 1e-11 here.
        close(ig(1.0, 1.0), 1.0 - (-1.0f64).exp(), 1e-10);
        close(ig(2.0, 3.0), 1.0 - 4.0 * (-3.0f64).exp(), 1e-10);
        close(ig(0.5, 2.0), libm::erf(2f64.sqrt()), 1e-10);
        assert!(ig(-1.0, 1.0).is_nan());
        let Some(Builtin::F3(ib)) = builtin("ibeta") else {
            panic!()
        };
        close(ib(2.0, 3.0, 0.4), 0.5248, 1e-10);
        close(ib(1.0, 1.0, 0.3), 0.3, 1e-10);
        close(ib(0.5, 0.5, 0.5), 0.5, 1e-10);
        assert!(ib(1.0, 1.0, 1.5).is_nan());
        assert_eq!(f1("sgn")(-3.0), -1.0);
        assert_eq!(f1("sgn")(0.0), 0.0);
        assert_eq!(f1("sgn")(2.0), 1.0);
        assert_eq!(f1("int")(-2.7), -2.0);
        assert_eq!(f1("int")(2.7), 2.0);
        assert_eq!(f1("arg")(-2.0), std::f64::consts::PI);
        assert_eq!(f1("arg")(2.0), 0.0);
        assert_eq!(f1("imag")(2.0), 0.0);
        assert_eq!(f1("real")(2.5), 2.5);
        close(f1("acosh")(2.0), 1.316_957_896_924_816_7, 1e-15);
        close(f1("asinh")(1.0), 0.881_373_587_019_543, 1e-15);
        close(f1("atanh")(0.5), 0.549_306_144_334_054_8, 1e-15);
        assert_eq!(f1("log10")(1000.0), 3.0);
    }

    #[test]
    fn out_of_domain_is_non_finite_not_an_error() {
        assert!(f1("sqrt")(-1.0).is_nan());
        assert!(f1("log")(0.0).is_nan());
        assert!(f1("log")(-1.0).is_nan());
        assert!(f1("acos")(2.0).is_nan());
        assert!(f1("inverf")(2.0).is_nan());
        assert!(!f1("gamma")(-1.0).is_finite());
        assert!(binary(BinOp::Div, 1.0, 0.0).is_nan());
        assert!(binary(BinOp::Rem, 1.0, 0.0).is_nan());
    }

    #[test]
    fn integer_arithmetic_like_gnuplot() {
        assert_eq!(int_binary(BinOp::Div, 1, 2), (0.0, true));
        assert_eq!(int_binary(BinOp::Div, -7, 2), (-3.0, true));
        assert_eq!(int_binary(BinOp::Rem, -7, 3), (-1.0, true));
        assert_eq!(int_binary(BinOp::Pow, 2, 10), (1024.0, true));
        assert_eq!(int_binary(BinOp::Pow, 2, -2), (0.25, false));
        assert_eq!(
            int_binary(BinOp::Pow, 2, 62),
            (4_611_686_018_427_387_904.0, true)
        );
        assert_eq!(
            int_binary(BinOp::Pow, 2, 63),
            (9_223_372_036_854_775_808.0, false)
        );
        assert!(int_binary(BinOp::Div, 1, 0).0.is_nan());
        assert!(int_binary(BinOp::Pow, 0, -1).0.is_nan());
        // A carrier that is not an exact integer is a real.
        assert_eq!(int_binary_f64(BinOp::Div, 0.25, 2.0), 0.125);
        assert_eq!(int_binary_f64(BinOp::Div, 7.0, 2.0), 3.0);
    }

    #[test]
    fn incomplete_gamma_and_beta_for_large_parameters() {
        close(igamma(100.0, 80.0), 0.017_108_313_035_131_4, 1e-12);
        close(igamma(100.0, 120.0), 0.972_136_260_109_481, 1e-12);
        // Symmetric: exactly one half at the middle (gnuplot 5.4 says "undefined value").
        close(ibeta(4000.0, 4000.0, 0.5), 0.5, 1e-9);
        close(ibeta(400.0, 400.0, 0.5), 0.5, 1e-9);
        close(ibeta(2.0, 3.0, 0.4), 0.5248, 1e-13);
        // I_x(p, q) = 1 - I_{1-x}(q, p).
        close(ibeta(30.0, 10.0, 0.7) + ibeta(10.0, 30.0, 0.3), 1.0, 1e-13);
    }

    #[test]
    fn factorial_exact_and_via_gamma() {
        assert_eq!(factorial(0.0), 1.0);
        assert_eq!(factorial(5.0), 120.0);
        assert_eq!(factorial(20.0), 2_432_902_008_176_640_000.0);
        close(factorial(0.5), 0.886_226_925_452_758, 1e-14);
        // gnuplot 5.4: the empty product for integers below 1 (`(-1)! = 1`).
        assert_eq!(factorial(-1.0), 1.0);
        assert_eq!(factorial(-7.0), 1.0);
        assert_eq!(factorial(171.0), f64::INFINITY);
    }

    #[test]
    fn operators_and_nan_propagation() {
        assert_eq!(binary(BinOp::Div, 1.0, 2.0), 0.5);
        assert_eq!(binary(BinOp::Rem, -7.0, 3.0), -1.0);
        assert_eq!(binary(BinOp::Lt, 1.0, 2.0), 1.0);
        assert_eq!(binary(BinOp::Ge, 1.0, 2.0), 0.0);
        assert!(binary(BinOp::Eq, f64::NAN, 2.0).is_nan());
        assert_eq!(unary(UnOp::Not, 0.0), 1.0);
        assert_eq!(unary(UnOp::Not, 3.0), 0.0);
        assert!(unary(UnOp::Not, f64::NAN).is_nan());
        assert_eq!(is_true(f64::NAN), None);
    }

    #[test]
    fn rand_is_deterministic_and_reseedable() {
        let mut r = Rng::default();
        let a: Vec<f64> = (0..5).map(|_| r.rand(0.0)).collect();
        assert!(a.iter().all(|v| *v > 0.0 && *v < 1.0));
        assert!(a.windows(2).all(|w| w[0] != w[1]));
        // rand(-1) resets to the standard seeds: the first value again.
        assert_eq!(r.rand(-1.0), a[0]);
        assert_eq!(r.rand(0.0), a[1]);
        // rand(seed) restarts a reproducible sequence.
        let s = r.rand(42.0);
        let t = r.rand(0.0);
        assert_eq!(r.rand(42.0), s);
        assert_eq!(r.rand(0.0), t);
        assert!(r.rand(f64::NAN).is_nan());
        assert_ne!(Rng::stream(0), Rng::stream(1));
        assert_eq!(Rng::stream(7), Rng::stream(7));
    }
}
