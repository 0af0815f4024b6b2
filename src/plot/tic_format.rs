//! gnuplot's `set format` for tic labels: C's printf conversions of one number — `%f`, `%e`,
//! `%E`, `%g`, `%G`, `%d`, `%i`, `%x`, `%X`, `%o` with the flags `-+ 0#`, a width and a
//! precision — and `%%`, in any surrounding text. gnuplot's own conversions (`%t`, `%l`, `%s`,
//! `%h`, `%T`, `%L`, …) are refused when the format is set. Unlike C, a value that prints as
//! zero has no minus sign (`%.1f` of −0.01 is `0.0`).

use crate::error::{Error, Result};

/// One conversion of a format.
#[derive(Debug, Clone, PartialEq)]
struct Spec {
    left: bool,
    plus: bool,
    space: bool,
    zero: bool,
    alt: bool,
    width: usize,
    precision: Option<usize>,
    conversion: char,
}

/// A checked tic format: text and at most one conversion.
#[derive(Debug, Clone, PartialEq)]
pub struct TicFormat {
    before: String,
    spec: Option<Spec>,
    after: String,
}

impl TicFormat {
    /// Parses a printf format.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a conversion trazo does not know, a second conversion, or a `%`
    /// at the end.
    pub fn parse(format: &str) -> Result<TicFormat> {
        let bad = |why: String| Error::invalid("format", format!("\"{format}\": {why}"));
        let mut out = TicFormat {
            before: String::new(),
            spec: None,
            after: String::new(),
        };
        let mut chars = format.chars().peekable();
        while let Some(c) = chars.next() {
            let text = if out.spec.is_some() {
                &mut out.after
            } else {
                &mut out.before
            };
            if c != '%' {
                text.push(c);
                continue;
            }
            if chars.peek() == Some(&'%') {
                chars.next();
                text.push('%');
                continue;
            }
            let mut spec = Spec {
                left: false,
                plus: false,
                space: false,
                zero: false,
                alt: false,
                width: 0,
                precision: None,
                conversion: 'g',
            };
            while let Some(&f) = chars.peek() {
                match f {
                    '-' => spec.left = true,
                    '+' => spec.plus = true,
                    ' ' => spec.space = true,
                    '0' => spec.zero = true,
                    '#' => spec.alt = true,
                    _ => break,
                }
                chars.next();
            }
            let number = |chars: &mut std::iter::Peekable<std::str::Chars<'_>>| {
                let mut n = 0usize;
                while let Some(d) = chars.peek().and_then(|c| c.to_digit(10)) {
                    n = (n * 10 + d as usize).min(100);
                    chars.next();
                }
                n
            };
            spec.width = number(&mut chars);
            if chars.peek() == Some(&'.') {
                chars.next();
                spec.precision = Some(number(&mut chars));
            }
            let conversion = chars.next().ok_or_else(|| bad("ends in `%`".into()))?;
            if !"feEgGdixXo".contains(conversion) {
                return Err(bad(format!(
                    "`%{conversion}` is not a conversion trazo prints (f, e, g, d, x, o)"
                )));
            }
            if out.spec.is_some() {
                return Err(bad("more than one conversion".into()));
            }
            spec.conversion = conversion;
            out.spec = Some(spec);
        }
        Ok(out)
    }

    /// `value` printed with the format.
    pub fn apply(&self, value: f64) -> String {
        let body = self
            .spec
            .as_ref()
            .map_or_else(String::new, |s| s.print(value));
        format!("{}{}{}", self.before, body, self.after)
    }
}

impl Spec {
    fn print(&self, v: f64) -> String {
        let v = if v == 0.0 { 0.0 } else { v };
        let p = self.precision;
        let digits = match self.conversion {
            'f' => format!("{:.*}", p.unwrap_or(6), v.abs()),
            'e' | 'E' => exponential(v.abs(), p.unwrap_or(6)),
            'g' | 'G' => general(v.abs(), p.unwrap_or(6), self.alt),
            'd' | 'i' => (v.abs().trunc() as u64).to_string(),
            // gnuplot passes an int: a negative value prints as its 32-bit two's complement.
            c => {
                let n = (v.trunc() as i64) as u32;
                match c {
                    'x' => format!("{n:x}"),
                    'X' => format!("{n:X}"),
                    _ => format!("{n:o}"),
                }
            }
        };
        let unsigned = matches!(self.conversion, 'x' | 'X' | 'o');
        let digits = if self.conversion.is_ascii_uppercase() {
            digits.to_uppercase()
        } else {
            digits
        };
        let negative =
            !unsigned && v < 0.0 && digits.chars().any(|c| c.is_ascii_digit() && c != '0');
        let sign = if negative {
            "-"
        } else if self.plus {
            "+"
        } else if self.space {
            " "
        } else {
            ""
        };
        let len = sign.len() + digits.len();
        let pad = self.width.saturating_sub(len);
        if self.left {
            format!("{sign}{digits}{}", " ".repeat(pad))
        } else if self.zero {
            format!("{sign}{}{digits}", "0".repeat(pad))
        } else {
            format!("{}{sign}{digits}", " ".repeat(pad))
        }
    }
}

/// C's `%.{p}e` of a non-negative number: `1.500000e+03`.
fn exponential(v: f64, p: usize) -> String {
    let s = format!("{v:.p$e}");
    let (mantissa, exp) = s.split_once('e').unwrap_or((&s, "0"));
    let e: i32 = exp.parse().unwrap_or(0);
    format!("{mantissa}e{}{:02}", if e < 0 { '-' } else { '+' }, e.abs())
}

/// C's `%.{p}g` of a non-negative number (trailing zeros dropped unless `alt`).
fn general(v: f64, p: usize, alt: bool) -> String {
    let p = p.max(1);
    if v == 0.0 {
        return "0".into();
    }
    let e = exponential(v, p - 1);
    let x: i32 = e
        .rsplit_once('e')
        .and_then(|(_, x)| x.parse().ok())
        .unwrap_or(0);
    let s = if x < -4 || x >= p as i32 {
        e
    } else {
        format!("{v:.*}", (p as i32 - 1 - x).max(0) as usize)
    };
    if alt {
        return s;
    }
    let trim = |m: &str| -> String {
        if m.contains('.') {
            m.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            m.to_string()
        }
    };
    match s.split_once('e') {
        Some((m, x)) => format!("{}e{x}", trim(m)),
        None => trim(&s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The same numbers printed by C's printf (gnuplot's `set format` uses it).
    #[test]
    fn prints_as_c_printf() {
        let f = |fmt: &str, v: f64| TicFormat::parse(fmt).unwrap().apply(v);
        assert_eq!(f("%.1f", 0.25), "0.2");
        assert_eq!(f("%.2f", -1.0), "-1.00");
        assert_eq!(f("%3.0f", 5.0), "  5");
        assert_eq!(f("%g", 0.0001), "0.0001");
        assert_eq!(f("%g", 1e-5), "1e-05");
        assert_eq!(f("%g", 123456789.0), "1.23457e+08");
        assert_eq!(f("%.2e", 1500.0), "1.50e+03");
        assert_eq!(f("%E", 0.5), "5.000000E-01");
        assert_eq!(f("%+d", 3.7), "+3");
        assert_eq!(f("%05.1f", -2.5), "-02.5");
        assert_eq!(f("%-5d|", 42.0), "42   |");
        assert_eq!(f("%x", 255.0), "ff");
        assert_eq!(f("%x", -2.5), "fffffffe");
        assert_eq!(f("%.0f%%", 50.0), "50%");
        assert_eq!(f("$%.1f", 2.0), "$2.0");
        // C prints -0.0; trazo never writes a negative zero.
        assert_eq!(f("%.1f", -0.01), "0.0");
        assert_eq!(f("%.1f", -0.0), "0.0");
        assert!(TicFormat::parse("%t").is_err());
        assert!(TicFormat::parse("%f %f").is_err());
        assert!(TicFormat::parse("50%").is_err());
    }
}
