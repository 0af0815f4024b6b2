//! Fixed-precision number output shared by the text backends.
//!
//! Numbers are rounded to a fixed number of decimals, trailing zeros are dropped, and a value
//! that rounds to zero is written `0` — never `-0`, `NaN` or `inf` (backends check the drawing
//! for non-finite values before they write anything). No locale is involved.

/// Largest precision accepted (decimals).
pub const MAX_PRECISION: u32 = 9;

/// Appends `value` rounded to `precision` decimals (at most [`MAX_PRECISION`]).
pub fn push_fixed(out: &mut String, value: f64, precision: u32) {
    let precision = precision.min(MAX_PRECISION);
    let scale = 10f64.powi(precision as i32);
    let scaled = (value * scale).round();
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
    if n < 0 {
        out.push('-');
    }
    let n = n.unsigned_abs();
    let int = n / scale as u64;
    let mut frac = n % scale as u64;
    push_digits(out, int, 1);
    if frac != 0 {
        let mut digits = precision as usize;
        while frac % 10 == 0 {
            frac /= 10;
            digits -= 1;
        }
        out.push('.');
        push_digits(out, frac, digits);
    }
}

/// Appends the decimal digits of `n`, left-padded with zeros to at least `width` digits.
fn push_digits(out: &mut String, mut n: u64, width: usize) {
    let mut buf = [b'0'; 20];
    let mut i = buf.len();
    while n > 0 {
        i -= 1;
        buf[i] = b'0' + (n % 10) as u8;
        n /= 10;
    }
    let start = i.min(buf.len() - width.clamp(1, buf.len()));
    // The buffer holds ASCII digits only.
    out.push_str(std::str::from_utf8(&buf[start..]).unwrap_or("0"));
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
    }
}
