//! gnuplot 5.4's automatic tics (axis.c's `quantize_normal_tics` with its fixed guide of 20
//! tics, and `round_outward`): the tic step of a range, the autoscaled range widened to
//! multiples of it, and the tic values, all exact decimals (`0.1`, never `0.30000000000000004`).

/// A tic step `mantissa × 10^exponent`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TicStep {
    mantissa: f64,
    exponent: i32,
}

/// `x × 10^e`, dividing by `10^−e` for a negative `e` so that decimals round once.
fn scale10(x: f64, e: i32) -> f64 {
    if e >= 0 {
        x * 10f64.powi(e)
    } else {
        x / 10f64.powi(-e)
    }
}

/// How many tics gnuplot aims at (it always asks for 20, whatever the terminal).
const GUIDE: f64 = 20.0;

/// Tolerance, in steps, for a range end that lies on a tic up to rounding.
const SLACK: f64 = 1e-9;

impl TicStep {
    /// gnuplot's step for a range `span` wide (`None` for an empty or non-finite span): with
    /// `p` the power of ten below the span and `n = span / p` (1 to 10), the step is
    /// 0.05, 0.1, 0.2, 0.5, 1 or 2 times `p` as `20 / n` passes 40, 20, 10, 4, 2 and 0.5, and
    /// `ceil(n) · p` below that.
    pub fn for_span(span: f64) -> Option<TicStep> {
        Self::for_span_aiming(span, GUIDE)
    }

    /// The step for `span` aiming at `guide` tics instead of 20 (gnuplot's contour levels
    /// use `2 (levels + 1)`).
    pub fn for_span_aiming(span: f64, guide: f64) -> Option<TicStep> {
        let span = span.abs();
        if !(span.is_finite() && span > 0.0) {
            return None;
        }
        let e = span.log10().floor() as i32;
        let xnorm = span / scale10(1.0, e);
        let per_decade = guide / xnorm;
        let (mantissa, exponent) = if per_decade > 40.0 {
            (5.0, e - 2)
        } else if per_decade > 20.0 {
            (1.0, e - 1)
        } else if per_decade > 10.0 {
            (2.0, e - 1)
        } else if per_decade > 4.0 {
            (5.0, e - 1)
        } else if per_decade > 2.0 {
            (1.0, e)
        } else if per_decade > 0.5 {
            (2.0, e)
        } else {
            (xnorm.ceil(), e)
        };
        Some(TicStep { mantissa, exponent })
    }

    /// The step's value.
    #[cfg(test)]
    fn value(self) -> f64 {
        scale10(self.mantissa, self.exponent)
    }

    /// The `k`-th multiple, the double nearest the decimal (`0` never negative).
    fn multiple(self, k: f64) -> f64 {
        let v = scale10(k * self.mantissa, self.exponent);
        if v == 0.0 {
            0.0
        } else {
            v
        }
    }

    /// `x` in steps.
    fn steps(self, x: f64) -> f64 {
        scale10(x, -self.exponent) / self.mantissa
    }

    /// `lo..hi` (ordered) widened outward to multiples of the step, as gnuplot autoscales.
    pub fn round_outward(self, lo: f64, hi: f64) -> (f64, f64) {
        let a = (self.steps(lo) + SLACK).floor();
        let b = (self.steps(hi) - SLACK).ceil();
        (self.multiple(a), self.multiple(b))
    }

    /// The multiples of the step in `min..=max` (either order), increasing; at most 1000.
    pub fn tics(self, min: f64, max: f64) -> Vec<f64> {
        let (lo, hi) = (min.min(max), min.max(max));
        let first = (self.steps(lo) - SLACK).ceil();
        let last = (self.steps(hi) + SLACK).floor();
        let mut out = Vec::new();
        let mut k = first;
        while k <= last && out.len() < 1000 {
            out.push(self.multiple(k));
            k += 1.0;
        }
        out
    }
}

/// gnuplot's automatic tics of the range `min..max`.
#[cfg(test)]
fn gnuplot_tics(min: f64, max: f64) -> Vec<f64> {
    TicStep::for_span(max - min).map_or_else(Vec::new, |s| s.tics(min, max))
}

/// The extent gnuplot autoscales from: ordered, an empty one widened as gnuplot does (by 1
/// around 0, else by 1 % of the value).
pub fn widened(lo: f64, hi: f64) -> (f64, f64) {
    if lo == hi {
        let h = if lo == 0.0 { 1.0 } else { 0.01 * lo.abs() };
        (lo - h, hi + h)
    } else {
        (lo.min(hi), lo.max(hi))
    }
}

/// gnuplot's autoscaled range for data spanning `lo..=hi`: [`widened`], then out to multiples
/// of the data's tic step (which stays the axis's step: see [`TicStep::for_span`]).
pub fn gnuplot_autoscale(lo: f64, hi: f64) -> (f64, f64) {
    let (lo, hi) = widened(lo, hi);
    match TicStep::for_span(hi - lo) {
        Some(s) => s.round_outward(lo, hi),
        None => (lo, hi),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Steps and ranges read from gnuplot 5.4's own pages (hidden.dem, surface1.dem).
    #[test]
    fn steps_and_ranges_as_gnuplot_picks_them() {
        let step = |span: f64| TicStep::for_span(span).unwrap().value();
        assert_eq!(step(6.0), 1.0);
        assert_eq!(step(4.0), 0.5);
        assert_eq!(step(0.947), 0.1);
        assert_eq!(step(2.0), 0.5);
        assert_eq!(step(20.0), 5.0);
        assert_eq!(step(1.8), 0.2);
        assert_eq!(step(100.0), 20.0);
        assert_eq!(gnuplot_autoscale(0.0526, 1.0), (0.0, 1.0));
        assert_eq!(gnuplot_autoscale(-0.93, 0.93), (-1.0, 1.0));
        // The step of data spanning 0.947 stays the axis's once it is widened to 0…1.
        assert_eq!(
            TicStep::for_span(0.947).unwrap().tics(0.0, 1.0),
            vec![0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
        );
        assert_eq!(gnuplot_tics(0.0, 1.0), vec![0.0, 0.2, 0.4, 0.6, 0.8, 1.0]);
        assert_eq!(gnuplot_tics(-2.0, 2.0).len(), 9);
        assert_eq!(
            gnuplot_tics(3.0, -3.0),
            vec![-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0]
        );
        assert!(TicStep::for_span(0.0).is_none() && gnuplot_tics(1.0, f64::NAN).is_empty());
    }
}
