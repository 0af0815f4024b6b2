//! Fixed-precision number output: the text writers' coordinates and every figure a report or
//! message prints. The ground floor of the crate (it imports nothing of it), so that drawings,
//! devices, readers and writers all print numbers one way.
//!
//! Numbers are rounded to a fixed number of decimals, trailing zeros are dropped, and a value
//! that rounds to zero is written `0` — never `-0`, `NaN` or `inf` (backends check the drawing
//! for non-finite values before they write anything). No locale is involved.

/// Largest precision accepted (decimals).
pub const MAX_PRECISION: u32 = 9;

/// Powers of ten up to [`MAX_PRECISION`].
const POW10: [u64; MAX_PRECISION as usize + 1] = [
    1,
    10,
    100,
    1_000,
    10_000,
    100_000,
    1_000_000,
    10_000_000,
    100_000_000,
    1_000_000_000,
];

/// Appends `value` rounded to `precision` decimals (at most [`MAX_PRECISION`]), halves away
/// from zero.
///
/// This is the writers' inner loop (a drawing of 100k edges prints 600k numbers), so it avoids
/// a libm call for the rounding and formats the digits in a stack buffer.
pub fn push_fixed(out: &mut String, value: f64, precision: u32) {
    let precision = precision.min(MAX_PRECISION) as usize;
    let scale = POW10[precision];
    let Some(n) = round_half_away(value * scale as f64) else {
        // Out of the exactly representable integer range: fall back to Rust's shortest form.
        use std::fmt::Write;
        let v = if value == 0.0 || !value.is_finite() {
            0.0
        } else {
            value
        };
        let _ = write!(out, "{v}");
        return;
    };
    if n == 0 {
        out.push('0');
        return;
    }
    // The number is written right to left into a stack buffer, then appended at once.
    let mut buf = [0u8; 24];
    let mut i = buf.len();
    let magnitude = n.unsigned_abs();
    let (int, mut frac) = (magnitude / scale, magnitude % scale);
    if frac != 0 {
        let mut digits = precision;
        while frac % 10 == 0 {
            frac /= 10;
            digits -= 1;
        }
        i = put_digits(&mut buf, i, frac, digits);
        i -= 1;
        buf[i] = b'.';
    }
    i = put_digits(&mut buf, i, int, 1);
    if n < 0 {
        i -= 1;
        buf[i] = b'-';
    }
    // `buf[i..]` holds only the ASCII bytes `0`–`9`, `.` and `-` written just above, so the
    // check (ASCII's fast path) always passes.
    if let Ok(digits) = std::str::from_utf8(&buf[i..]) {
        out.push_str(digits);
    }
}

/// The decimal digits of 0–99, two by two.
const DIGIT_PAIRS: &[u8; 200] = b"\
0001020304050607080910111213141516171819\
2021222324252627282930313233343536373839\
4041424344454647484950515253545556575859\
6061626364656667686970717273747576777879\
8081828384858687888990919293949596979899";

/// Writes `v` in decimal into `buf`, ending before index `end`, with at least `min_digits`
/// digits (leading zeros), two digits a step; returns where the digits start.
fn put_digits(buf: &mut [u8; 24], end: usize, mut v: u64, min_digits: usize) -> usize {
    let mut i = end;
    while v >= 100 || end - i + 2 <= min_digits.saturating_sub(1) {
        let pair = (v % 100) as usize * 2;
        v /= 100;
        i -= 2;
        buf[i..i + 2].copy_from_slice(&DIGIT_PAIRS[pair..pair + 2]);
    }
    // At most two digits are left (fewer when `min_digits` does not ask for them).
    if v >= 10 || end - i + 2 <= min_digits {
        let pair = v as usize * 2;
        i -= 2;
        buf[i..i + 2].copy_from_slice(&DIGIT_PAIRS[pair..pair + 2]);
    } else {
        i -= 1;
        buf[i] = b'0' + v as u8;
    }
    i
}

/// `x.round()` as an integer when its magnitude is below 9e15 (exactly representable, with
/// room to spare), else `None` (also for NaN and infinities). The remainder `x - trunc(x)` is
/// exact below 2⁵², so comparing it with ½ rounds exactly as `f64::round` does.
fn round_half_away(x: f64) -> Option<i64> {
    const LIMIT: f64 = 9.0e15;
    if x.is_nan() || x.abs() >= LIMIT {
        return None;
    }
    let truncated = x as i64;
    let rest = x - truncated as f64;
    let n = if rest >= 0.5 {
        truncated + 1
    } else if rest <= -0.5 {
        truncated - 1
    } else {
        truncated
    };
    (n.unsigned_abs() < LIMIT as u64).then_some(n)
}

/// `value` formatted with [`push_fixed`].
pub fn fixed(value: f64, precision: u32) -> String {
    let mut s = String::new();
    push_fixed(&mut s, value, precision);
    s
}

#[cfg(test)]
mod tests {
    use super::fixed;

    #[test]
    fn fixed_precision_without_negative_zero() {
        assert_eq!(fixed(1.0, 3), "1");
        assert_eq!(fixed(1.5, 3), "1.5");
        assert_eq!(fixed(-0.0001, 3), "0");
        assert_eq!(fixed(-0.0, 3), "0");
        assert_eq!(fixed(-2.25, 1), "-2.3");
        assert_eq!(fixed(0.05, 3), "0.05");
        assert_eq!(fixed(12.3456789, 3), "12.346");
        assert_eq!(fixed(-0.001, 3), "-0.001");
        assert_eq!(fixed(1234.0, 0), "1234");
        assert_eq!(fixed(0.1 + 0.2, 3), "0.3");
        assert_eq!(fixed(1e20, 3), "100000000000000000000");
        assert_eq!(fixed(0.000000001, 9), "0.000000001");
        assert_eq!(fixed(-1234567.125, 2), "-1234567.13");
        assert_eq!(fixed(10.0, 9), "10");
        assert_eq!(fixed(-7.05, 9), "-7.05");
        assert_eq!(fixed(8.9e6, 9), "8900000");
        assert_eq!(fixed(0.49999999999999994, 0), "0");
        assert_eq!(fixed(-0.5, 0), "-1");
        assert_eq!(fixed(2.5, 0), "3");
        assert_eq!(fixed(8_999_999_999_999_999.0, 0), "8999999999999999");
        assert_eq!(fixed(9.0e15, 0), "9000000000000000");
        assert_eq!(fixed(f64::NAN, 3), "0");
    }

    /// The digits by another route: `f64::round`, the integer printed by `format!`, the point
    /// put in by string slicing.
    fn reference(value: f64, precision: u32) -> String {
        let scaled = (value * 10f64.powi(precision as i32)).round();
        if scaled == 0.0 {
            return "0".into();
        }
        let digits = format!(
            "{:0>width$}",
            (scaled as i64).unsigned_abs(),
            width = precision as usize + 1
        );
        let (int, frac) = digits.split_at(digits.len() - precision as usize);
        let frac = frac.trim_end_matches('0');
        let sign = if scaled < 0.0 { "-" } else { "" };
        if frac.is_empty() {
            format!("{sign}{int}")
        } else {
            format!("{sign}{int}.{frac}")
        }
    }

    #[test]
    fn fixed_agrees_with_a_string_reference() {
        // A deterministic spread of magnitudes, signs, halves and near-halves.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for k in 0..200_000 {
            let precision = (k % 10) as u32;
            let mantissa = (next() % 2_000_000_001) as f64 - 1e9;
            let exponent = (next() % 16) as i32 - 10;
            let mut value = mantissa * 10f64.powi(exponent);
            if k % 7 == 0 {
                // Exactly a half at this precision (or as near as binary allows).
                value = (value.trunc() + 0.5) / 10f64.powi(precision as i32);
            }
            if (value * 10f64.powi(precision as i32)).abs() >= 9.0e15 {
                continue;
            }
            assert_eq!(
                fixed(value, precision),
                reference(value, precision),
                "{value:e} at {precision} decimals"
            );
        }
    }
}
