//! Fixed-precision number output shared by the text backends.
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

/// Appends `value` rounded to `precision` decimals (at most [`MAX_PRECISION`]).
pub fn push_fixed(out: &mut String, value: f64, precision: u32) {
    let precision = precision.min(MAX_PRECISION) as usize;
    let scale = POW10[precision];
    let scaled = (value * scale as f64).round();
    if !scaled.is_finite() || scaled.abs() >= 9.0e15 {
        // Out of the exactly representable integer range: fall back to Rust's shortest form.
        use std::fmt::Write;
        let v = if value == 0.0 || !value.is_finite() {
            0.0
        } else {
            value
        };
        let _ = write!(out, "{v}");
        return;
    }
    let n = scaled as i64;
    if n == 0 {
        out.push('0');
        return;
    }
    // The number is written right to left into a stack buffer, then appended at once.
    let mut buf = [0u8; 24];
    let mut i = buf.len();
    let mut push = |b: u8| {
        i -= 1;
        buf[i] = b;
    };
    let magnitude = n.unsigned_abs();
    let (mut int, mut frac) = (magnitude / scale, magnitude % scale);
    if frac != 0 {
        let mut digits = precision;
        while frac % 10 == 0 {
            frac /= 10;
            digits -= 1;
        }
        for _ in 0..digits {
            push(b'0' + (frac % 10) as u8);
            frac /= 10;
        }
        push(b'.');
    }
    loop {
        push(b'0' + (int % 10) as u8);
        int /= 10;
        if int == 0 {
            break;
        }
    }
    if n < 0 {
        push(b'-');
    }
    // The buffer holds ASCII only.
    out.push_str(std::str::from_utf8(&buf[i..]).unwrap_or("0"));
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
    }
}
