//! Sampling and printing like gnuplot: `set samples N`, `%g` numbers, the `table` terminal.

use crate::error::{Error, Result};

/// `value` printed like C's `printf("%.*g", significant_digits, value)`.
///
/// `%g` picks fixed or exponent notation from the exponent `X` the value has once rounded to
/// `P` significant digits (`P = 0` counts as 1): fixed with `P - 1 - X` decimals when
/// `-4 <= X < P`, else `d.ddde±XX` (at least two exponent digits); trailing zeros and a trailing
/// point are removed. Rounding is to nearest on the exact binary value, as glibc does.
/// Non-finite values print as C does: `nan`, `inf`, `-inf`; negative zero prints `-0`.
pub fn format_g(value: f64, significant_digits: usize) -> String {
    if value.is_nan() {
        return "nan".to_string();
    }
    if value.is_infinite() {
        return if value > 0.0 { "inf" } else { "-inf" }.to_string();
    }
    let p = significant_digits.clamp(1, 40);
    let e = format!("{:.*e}", p - 1, value);
    let (mantissa, exponent) = e.split_once('e').unwrap_or((e.as_str(), "0"));
    let x: i64 = exponent.parse().unwrap_or(0);
    if x >= -4 && x < p as i64 {
        let decimals = (p as i64 - 1 - x) as usize;
        strip_zeros(format!("{value:.decimals$}"))
    } else {
        let sign = if x < 0 { '-' } else { '+' };
        format!(
            "{}e{sign}{:02}",
            strip_zeros(mantissa.to_string()),
            x.unsigned_abs()
        )
    }
}

fn strip_zeros(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// `samples` points of `f` from `min` to `max`, both ends included, as gnuplot's
/// `set samples N` computes them: `x_i = min + i * ((max - min) / (N - 1))`.
///
/// `f` is called in order of increasing `i`, so a stateful `f` (one that threads an
/// [`Rng`](super::Rng) through [`Compiled::eval_with`](super::Compiled::eval_with)) sees
/// `rand` values in sequence, as in gnuplot.
///
/// # Errors
/// [`Error::Invalid`] when `min` or `max` is not finite, or `samples < 2` (gnuplot's rule).
pub fn sample(
    mut f: impl FnMut(f64) -> f64,
    min: f64,
    max: f64,
    samples: usize,
) -> Result<Vec<(f64, f64)>> {
    if !min.is_finite() || !max.is_finite() {
        return Err(Error::invalid(
            "sample range",
            format!("[{min}:{max}] is not finite"),
        ));
    }
    let limit = crate::limits::MAX_SAMPLES;
    if !(2..=limit).contains(&samples) {
        return Err(Error::invalid(
            "samples",
            format!("{samples}: expected 2 to {limit}"),
        ));
    }
    let step = (max - min) / (samples - 1) as f64;
    Ok((0..samples)
        .map(|i| {
            let x = min + i as f64 * step;
            (x, f(x))
        })
        .collect())
}

/// gnuplot's `zero` threshold (`set zero`, default `1e-8`).
pub const DEFAULT_ZERO: f64 = 1e-8;

/// The text gnuplot's `table` terminal prints for curve number `curve`:
/// `Curve 0, 10 points` then one `i x=… y=…` line a point, numbers as `%g`.
///
/// Values whose magnitude is below `zero` print as `0`: the seed's listing prints `y=0` for
/// `sin(pi)` (1.22465e-16 in floating point), which is gnuplot's `zero` threshold at work
/// ([`DEFAULT_ZERO`]). A point whose `y` is not finite is marked `u` (undefined) instead of `i`.
pub fn table(curve: usize, points: &[(f64, f64)], zero: f64) -> String {
    let clean = |v: f64| if v.abs() < zero { 0.0 } else { v };
    let mut out = format!("Curve {curve}, {} points\n", points.len());
    for &(x, y) in points {
        let kind = if y.is_finite() { 'i' } else { 'u' };
        out.push_str(&format!(
            "{kind} x={} y={}\n",
            format_g(clean(x), 6),
            format_g(clean(y), 6)
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn format_g_matches_c() {
        // Expected strings are what glibc's printf("%g") prints.
        let cases: &[(f64, &str)] = &[
            (0.0, "0"),
            (-0.0, "-0"),
            (1.0, "1"),
            (0.349_065_850_398_865_9, "0.349066"),
            (std::f64::consts::PI / 3.0, "1.0472"),
            (std::f64::consts::PI, "3.14159"),
            (1.224_646_799_147_353_2e-16, "1.22465e-16"),
            (100_000.0, "100000"),
            (1_000_000.0, "1e+06"),
            (999_999.5, "1e+06"),
            (123_456_789.0, "1.23457e+08"),
            (0.0001, "0.0001"),
            (0.000_012_345, "1.2345e-05"),
            (-2.5, "-2.5"),
            (1e100, "1e+100"),
            (0.058_440_944_333_451_48, "0.0584409"),
        ];
        for (v, s) in cases {
            assert_eq!(format_g(*v, 6), *s, "{v}");
        }
        assert_eq!(format_g(2.0f64.sqrt(), 3), "1.41");
        assert_eq!(format_g(2.0f64.sqrt(), 0), "1");
        assert_eq!(format_g(f64::NAN, 6), "nan");
        assert_eq!(format_g(f64::NEG_INFINITY, 6), "-inf");
    }

    #[test]
    fn sample_includes_both_ends() {
        let s = sample(|x| x * x, -1.0, 1.0, 5).unwrap();
        let xs: Vec<f64> = s.iter().map(|p| p.0).collect();
        assert_eq!(xs, vec![-1.0, -0.5, 0.0, 0.5, 1.0]);
        assert_eq!(s[1].1, 0.25);
        assert!(sample(|x| x, 0.0, 1.0, 1).is_err());
        assert!(sample(|x| x, 0.0, f64::NAN, 10).is_err());
    }

    #[test]
    fn table_marks_undefined_points() {
        let t = table(1, &[(1.0, f64::NAN), (2.0, 1e-9)], DEFAULT_ZERO);
        assert_eq!(t, "Curve 1, 2 points\nu x=1 y=nan\ni x=2 y=0\n");
    }
}
