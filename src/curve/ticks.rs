//! Axis ticks for plots: steps of 1, 2 or 5 × 10^k with exact decimal tick values.
//!
//! A tick value is computed as the integer `k·m` (step `m × 10^e`, `m` ∈ {1, 2, 5}) scaled by
//! an exact power of ten, multiplying for `e ≥ 0` and dividing for `e < 0`. The result is the
//! double nearest to the decimal number itself (`0.3`, not `0.30000000000000004`), and `-0` is
//! written as `0`.

/// A step `m × 10^e`.
#[derive(Debug, Clone, Copy)]
struct Step {
    m: f64,
    e: i32,
}

impl Step {
    fn value(self) -> f64 {
        scale10(self.m, self.e)
    }

    /// The `k`-th multiple, exact to the nearest double of the decimal.
    fn multiple(self, k: f64) -> f64 {
        let v = scale10(k * self.m, self.e);
        if v == 0.0 {
            0.0
        } else {
            v
        }
    }

    /// The next larger step in the 1–2–5 sequence.
    fn next(self) -> Step {
        match self.m as u8 {
            1 => Step { m: 2.0, e: self.e },
            2 => Step { m: 5.0, e: self.e },
            _ => Step {
                m: 1.0,
                e: self.e + 1,
            },
        }
    }
}

/// `x × 10^e`, dividing by `10^−e` for negative `e` so that decimals round once.
fn scale10(x: f64, e: i32) -> f64 {
    if e >= 0 {
        x * 10f64.powi(e)
    } else {
        x / 10f64.powi(-e)
    }
}

/// The range to work on: ordered, widened when empty, `None` when not finite.
fn normalise(min: f64, max: f64) -> Option<(f64, f64)> {
    if !min.is_finite() || !max.is_finite() {
        return None;
    }
    let (lo, hi) = if min <= max { (min, max) } else { (max, min) };
    let (lo, hi) = if lo == hi {
        let h = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        (lo - h, hi + h)
    } else {
        (lo, hi)
    };
    (hi - lo).is_finite().then_some((lo, hi))
}

/// The smallest 1–2–5 step for which `count(step)` is at most `max_count`.
fn choose(lo: f64, hi: f64, max_count: usize, count: impl Fn(Step) -> f64) -> Option<Step> {
    if max_count == 0 {
        return None;
    }
    let max_count = max_count.min(MAX_TICKS);
    let span = hi - lo;
    let rough = span / max_count as f64;
    let e = rough.log10().floor() as i32 - 1;
    let mut step = Step { m: 1.0, e };
    for _ in 0..64 {
        if count(step) <= max_count as f64 {
            return Some(step);
        }
        step = step.next();
    }
    None
}

/// Most ticks ever returned; a larger `max_count` is treated as this.
pub const MAX_TICKS: usize = 10_000;

/// Slack, in units of the step, for values that sit on a tick but whose quotient rounds
/// just past it (`0.3 / 0.1 = 2.9999999999999996`).
const SLACK: f64 = 1e-9;

/// Number of steps below `x`, rounding down (with slack).
fn k_floor(x: f64, s: Step) -> f64 {
    (scale10(x, -s.e) / s.m + SLACK).floor()
}

/// Number of steps below `x`, rounding up (with slack).
fn k_ceil(x: f64, s: Step) -> f64 {
    (scale10(x, -s.e) / s.m - SLACK).ceil()
}

fn tick_step(lo: f64, hi: f64, max_count: usize) -> Option<Step> {
    choose(lo, hi, max_count, |s| k_floor(hi, s) - k_ceil(lo, s) + 1.0)
}

/// The tick step (1, 2 or 5 × 10^k) used by [`nice_ticks`]: the smallest one that puts at most
/// `max_count` ticks in `min..=max`. `None` for a non-finite range or `max_count = 0`.
pub fn nice_step(min: f64, max: f64, max_count: usize) -> Option<f64> {
    let (lo, hi) = normalise(min, max)?;
    tick_step(lo, hi, max_count).map(Step::value)
}

/// At most `max_count` tick values in `min..=max` (the bounds may come in either order), at
/// multiples of [`nice_step`], increasing, exact decimals. A bound within 10⁻⁹ step of a tick
/// counts as on it. An empty range `min = max` is
/// widened by 10 % of its value (by 1 around 0). Empty for non-finite bounds or
/// `max_count = 0`.
pub fn nice_ticks(min: f64, max: f64, max_count: usize) -> Vec<f64> {
    let Some((lo, hi)) = normalise(min, max) else {
        return Vec::new();
    };
    let Some(step) = tick_step(lo, hi, max_count) else {
        return Vec::new();
    };
    let (first, last) = (k_ceil(lo, step), k_floor(hi, step));
    let mut ticks = Vec::new();
    let mut k = first;
    while k <= last && ticks.len() < max_count.min(MAX_TICKS) {
        ticks.push(step.multiple(k));
        k += 1.0;
    }
    ticks
}

/// `min..max` widened outwards to multiples of the smallest 1–2–5 step for which the widened
/// range holds at most `max_count` ticks (its ends included): the autoscale of a plot axis.
/// Bounds may come in either order; the result is ordered. A non-finite range, or
/// `max_count < 2`, is returned unchanged (ordered).
pub fn nice_range(min: f64, max: f64, max_count: usize) -> (f64, f64) {
    let unchanged = (min.min(max), min.max(max));
    let Some((lo, hi)) = normalise(min, max) else {
        return unchanged;
    };
    if max_count < 2 {
        return unchanged;
    }
    // A range straddling zero needs at least three tick values; asking for fewer would find no
    // step, so widen the request until a step covers the data.
    for count in max_count..max_count + 4 {
        let step = choose(lo, hi, count, |s| k_ceil(hi, s) - k_floor(lo, s) + 1.0);
        if let Some(s) = step {
            let (a, b) = (s.multiple(k_floor(lo, s)), s.multiple(k_ceil(hi, s)));
            if a < b && a <= lo && b >= hi {
                return (a, b);
            }
        }
    }
    unchanged
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_range_across_zero_with_few_ticks_still_covers_the_data() {
        for n in [2, 3, 5] {
            let (a, b) = nice_range(-1.0, 1.0, n);
            assert!(a <= -1.0 && b >= 1.0 && a < b, "{n}: {a} {b}");
        }
        assert_eq!(nice_range(-0.99, 0.99, 2), (-1.0, 1.0));
    }

    #[test]
    fn ticks_are_exact_decimals() {
        assert_eq!(
            nice_ticks(0.0, 1.0, 11),
            vec![0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
        );
        assert_eq!(
            nice_ticks(-0.25, 0.35, 7),
            vec![-0.2, -0.1, 0.0, 0.1, 0.2, 0.3]
        );
        assert_eq!(
            nice_ticks(0.0, 100.0, 6),
            vec![0.0, 20.0, 40.0, 60.0, 80.0, 100.0]
        );
        assert_eq!(nice_ticks(3.0, 17.0, 4), vec![5.0, 10.0, 15.0]);
        assert_eq!(
            nice_ticks(1e-7, 5e-7, 5),
            vec![1e-7, 2e-7, 3e-7, 4e-7, 5e-7]
        );
        assert_eq!(nice_ticks(-3e6, 3e6, 4), vec![-2e6, 0.0, 2e6]);
        // 0.3 / 0.1 rounds below 3: the end tick must not be lost.
        assert_eq!(nice_ticks(0.0, 0.3, 4), vec![0.0, 0.1, 0.2, 0.3]);
        assert_eq!(nice_range(0.0, 0.3, 4), (0.0, 0.3));
    }

    #[test]
    fn no_negative_zero_and_reversed_bounds() {
        let t = nice_ticks(0.5, -0.5, 3);
        assert_eq!(t, vec![-0.5, 0.0, 0.5]);
        assert!(t[1].is_sign_positive());
        let (lo, hi) = nice_range(-0.0, -0.0, 3);
        assert!(lo < 0.0 && hi > 0.0);
    }

    #[test]
    fn step_is_one_two_five() {
        assert_eq!(nice_step(0.0, 10.0, 11), Some(1.0));
        assert_eq!(nice_step(0.0, 10.0, 10), Some(2.0));
        assert_eq!(nice_step(0.0, 10.0, 5), Some(5.0));
        assert_eq!(nice_step(0.0, 10.0, 2), Some(10.0));
        assert_eq!(nice_step(0.0, 0.7, 8), Some(0.1));
        assert_eq!(nice_step(f64::NAN, 1.0, 5), None);
        assert!(nice_ticks(0.0, f64::INFINITY, 5).is_empty());
        assert!(nice_ticks(0.0, 1.0, 0).is_empty());
    }

    #[test]
    fn range_extends_to_ticks() {
        assert_eq!(nice_range(0.13, 0.87, 6), (0.0, 1.0));
        assert_eq!(nice_range(0.13, 0.87, 11), (0.1, 0.9));
        assert_eq!(nice_range(-7.3, 42.0, 8), (-10.0, 50.0));
        assert_eq!(nice_range(5.0, 5.0, 5), (4.5, 5.5));
        assert_eq!(nice_range(f64::NAN, 1.0, 5).1, 1.0);
        let (lo, hi) = nice_range(0.13, 0.87, 6);
        assert!(nice_ticks(lo, hi, 6).len() <= 6);
    }

    #[test]
    fn tick_count_never_exceeds_the_limit() {
        for (i, &(lo, hi)) in [(0.0, 1.0), (-13.7, 2.2), (1e5, 1e5 + 3.0), (-1e-9, 7e-9)]
            .iter()
            .enumerate()
        {
            for max in 1..15 {
                let t = nice_ticks(lo, hi, max);
                assert!(t.len() <= max, "case {i}, max {max}: {t:?}");
                assert!(t.windows(2).all(|w| w[0] < w[1]));
                assert!(t.iter().all(|v| *v >= lo && *v <= hi));
                if max >= 2 {
                    assert!(!t.is_empty(), "case {i}, max {max}");
                }
            }
        }
    }
}
