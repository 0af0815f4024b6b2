//! Logarithmic axes and minor tics as gnuplot 5.4 makes them (axis.c's `gen_tics`):
//!
//! - a log axis of base `b` is linear in `log_b(value)`; its automatic major tics are powers of
//!   `b`, every `k`-th one where `k` is the step gnuplot's 20-tic guide picks in decades (at
//!   least 1), and autoscaling widens the range out to such powers;
//! - minor tics (`set mxtics`): `Default` draws them on log axes only (`b − 2` evenly spaced
//!   ones between two majors: 2, 3, … 9 × 10^k for base 10); `Auto` (`set mxtics` alone) splits
//!   a linear step into 2 when its mantissa is 2 and into 5 otherwise; `Intervals(n)` (`set
//!   mxtics n`) into `n` (on a log axis `n = b` means `b − 1`, as gnuplot counts).

use super::gnuplot_tics::TicStep;

/// `set mxtics` for one axis.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum MinorTics {
    /// No `set mxtics` given: minor tics on log axes only.
    #[default]
    Default,
    /// `unset mxtics`.
    Off,
    /// `set mxtics` without a number.
    Auto,
    /// `set mxtics N`: `N` intervals between two major tics.
    Intervals(f64),
}

/// The exponent `log_b(v)`; `None` for a value that is not positive or not finite.
pub fn log_of(v: f64, base: f64) -> Option<f64> {
    (v.is_finite() && v > 0.0).then(|| v.ln() / base.ln())
}

/// `b^e`, snapped to the nearest integer or decimal power when within rounding of one (so that
/// tic 10^-2 is exactly `0.01`).
pub fn power(base: f64, e: f64) -> f64 {
    let v = base.powf(e);
    if base == 10.0 && e.fract() == 0.0 {
        // Exact decimal: parse the literal rather than multiply errors up.
        return format!("1e{}", e as i64).parse().unwrap_or(v);
    }
    let r = v.round();
    if r != 0.0 && ((v - r) / r).abs() < 1e-12 {
        r
    } else {
        v
    }
}

/// The decade step of a log axis spanning `span` powers of its base (gnuplot's 20-tic guide,
/// at least one power).
pub fn decade_step(span: f64) -> f64 {
    TicStep::for_span(span).map_or(1.0, |s| s.value().max(1.0))
}

/// gnuplot's autoscaled log range for positive data `lo..=hi`: out to powers of `base` that
/// are multiples of the decade step.
pub fn log_autoscale(lo: f64, hi: f64, base: f64) -> Option<(f64, f64)> {
    let (a, b) = (log_of(lo, base)?, log_of(hi, base)?);
    let (a, b) = if a == b { (a - 1.0, b + 1.0) } else { (a, b) };
    let step = decade_step(b - a);
    let slack = 1e-9;
    let a = (a / step + slack).floor() * step;
    let b = (b / step - slack).ceil() * step;
    Some((power(base, a), power(base, b)))
}

/// The automatic major tics of the log axis `min..max` (either order, both positive):
/// the powers of `base` that are multiples of the decade step, increasing.
pub fn log_major_tics(min: f64, max: f64, base: f64) -> Vec<f64> {
    let (Some(a), Some(b)) = (log_of(min.min(max), base), log_of(min.max(max), base)) else {
        return Vec::new();
    };
    let step = decade_step(b - a);
    let slack = 1e-9;
    let first = (a / step - slack).ceil() as i64;
    let last = (b / step + slack).floor() as i64;
    (first..=last)
        .take(1000)
        .map(|k| power(base, k as f64 * step))
        .collect()
}

/// The minor tics between the major tics `majors` (increasing) inside `min..=max`, in user
/// values: the intervals one step beyond each end are filled too. `step` is the major step of
/// a linear axis (`None`: taken from the majors); `log` the base of a log axis.
pub fn minor_tics(
    setting: MinorTics,
    majors: &[f64],
    min: f64,
    max: f64,
    log: Option<f64>,
) -> Vec<f64> {
    let (lo, hi) = (min.min(max), min.max(max));
    if majors.len() < 2 {
        return Vec::new();
    }
    let intervals = match (setting, log) {
        (MinorTics::Off, _) => return Vec::new(),
        (MinorTics::Default, None) => return Vec::new(),
        (MinorTics::Intervals(n), Some(b)) if n == b => n - 1.0,
        (MinorTics::Intervals(n), _) => n,
        (MinorTics::Default | MinorTics::Auto, Some(b)) => b - 1.0,
        (MinorTics::Auto, None) => {
            let step = (majors[1] - majors[0]).abs();
            let mantissa = (step / 10f64.powf(step.log10().floor())).round();
            if mantissa == 2.0 {
                2.0
            } else {
                5.0
            }
        }
    };
    if !(intervals.is_finite() && intervals > 1.0) {
        return Vec::new();
    }
    // The majors one step beyond either end, so that minor tics fill the whole range.
    let mut ends = Vec::with_capacity(majors.len() + 2);
    match log {
        Some(_) => {
            let ratio = majors[1] / majors[0];
            ends.push(majors[0] / ratio);
            ends.extend_from_slice(majors);
            ends.push(majors[majors.len() - 1] * ratio);
        }
        None => {
            let step = majors[1] - majors[0];
            ends.push(majors[0] - step);
            ends.extend_from_slice(majors);
            ends.push(majors[majors.len() - 1] + step);
        }
    }
    let slack = 1e-9 * (hi - lo);
    let mut out = Vec::new();
    for w in ends.windows(2) {
        let (a, b) = (w[0], w[1]);
        let mut k = 1.0;
        while k < intervals - 1e-9 && out.len() < 10_000 {
            // Evenly spaced in user values, as gnuplot spaces them on log axes too.
            let v = clean(a + k / intervals * (b - a));
            if v > lo + slack && v < hi - slack {
                out.push(v);
            }
            k += 1.0;
        }
    }
    out
}

/// `v` to 12 significant digits (the binary noise of `a + k/n (b − a)` away), never `-0`.
fn clean(v: f64) -> f64 {
    let c: f64 = format!("{v:.11e}").parse().unwrap_or(v);
    if c == 0.0 {
        0.0
    } else {
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Tics read from gnuplot 5.4's svg pages (`set logscale y; plot [0.1:100] x**2` has y tics
    /// 0.01 … 10000; `set mxtics` on -10…10 with step 5 has 4 minor tics an interval).
    #[test]
    fn log_tics_and_ranges_as_gnuplots() {
        assert_eq!(log_autoscale(0.01, 10000.0, 10.0), Some((0.01, 10000.0)));
        assert_eq!(log_autoscale(0.013, 9000.0, 10.0), Some((0.01, 10000.0)));
        assert_eq!(
            log_major_tics(0.01, 10000.0, 10.0),
            [0.01, 0.1, 1.0, 10.0, 100.0, 1000.0, 10000.0]
        );
        assert_eq!(log_major_tics(1.0, 100.0, 2.0).len(), 7, "1, 2, 4, … 64");
        assert!(log_major_tics(-1.0, 10.0, 10.0).is_empty());
        assert_eq!(log_of(0.0, 10.0), None);
        let minor = minor_tics(MinorTics::Default, &[1.0, 10.0], 1.0, 10.0, Some(10.0));
        assert_eq!(minor, [2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
        let minor = minor_tics(
            MinorTics::Intervals(10.0),
            &[1.0, 10.0],
            1.0,
            10.0,
            Some(10.0),
        );
        assert_eq!(
            minor.len(),
            8,
            "mxtics 10 on base 10 is gnuplot's 9 intervals"
        );
        assert!(minor_tics(MinorTics::Default, &[0.0, 5.0], 0.0, 5.0, None).is_empty());
        let linear = minor_tics(MinorTics::Auto, &[-10.0, -5.0, 0.0], -12.0, 0.0, None);
        assert_eq!(
            linear,
            [-11.0, -9.0, -8.0, -7.0, -6.0, -4.0, -3.0, -2.0, -1.0]
        );
        assert_eq!(
            minor_tics(MinorTics::Auto, &[0.0, 0.2, 0.4], 0.0, 0.4, None),
            [0.1, 0.3]
        );
        assert_eq!(
            minor_tics(MinorTics::Intervals(4.0), &[0.0, 1.0], 0.0, 1.0, None),
            [0.25, 0.5, 0.75]
        );
        assert!(minor_tics(MinorTics::Off, &[1.0, 10.0], 1.0, 10.0, Some(10.0)).is_empty());
    }
}
