//! One plot axis: its range (fixed, or autoscaled out to nice tick values), its ticks, minor
//! ticks and their look, linear or logarithmic (gnuplot's `set logscale`).

use crate::curve::{nice_range, nice_ticks};
use crate::error::{Error, Result};
use crate::expr::format_g;

/// An axis of a 2D plot: the data range shown across the frame and the tick values in it.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Data value at the left (bottom) side of the frame.
    pub min: f64,
    /// Data value at the right (top) side. May be below `min` for a reversed fixed range.
    pub max: f64,
    /// Tick values, increasing, inside the range; exact decimals (`0.3`, never `-0`).
    pub ticks: Vec<f64>,
    /// The ticks' labels when given (gnuplot's tic lists), one a tick; `None`: the values.
    pub texts: Option<Vec<String>>,
    /// Tic marks repeated on the opposite side of the frame.
    pub mirror: bool,
    /// Minor tick values inside the range (gnuplot's `set mxtics`, on log axes by default).
    pub minor: Vec<f64>,
    /// The base of a logarithmic axis (`set logscale x 10`); `None`: linear.
    pub log_base: Option<f64>,
    /// gnuplot's tic step when the ticks are gnuplot's ([`Axis::gnuplot`]); `None`: 1–2–5
    /// ticks for the axis's length.
    pub step: Option<crate::plot::TicStep>,
    /// How the ticks are drawn.
    pub look: crate::plot::TicLook,
}

/// Most ticks an axis of `length` mm gets when ticks are at least `spacing` mm apart.
pub fn tick_count(length: f64, spacing: f64) -> usize {
    if !(length.is_finite() && spacing.is_finite() && spacing > 0.0) {
        return 2;
    }
    ((length / spacing).floor() as usize + 1).clamp(2, 21)
}

/// The text of a tick label: `%g` with 6 significant digits, as gnuplot's default format, and
/// `0` for zero whatever its sign.
pub fn tick_label(value: f64) -> String {
    if value == 0.0 {
        "0".to_string()
    } else {
        format_g(value, 6)
    }
}

impl Axis {
    /// The axis for the data extent `data` (ordered) drawn `length` mm long with at most
    /// `max_ticks` ticks: `fixed` when given (kept as it is, reversed ranges included),
    /// otherwise `data` widened with [`nice_range`] to tick values (gnuplot's autoscale,
    /// `set autoscale` with `extend`).
    ///
    /// # Errors
    /// [`Error::Invalid`] for a fixed range that is empty or not finite (`what` names the axis).
    pub fn new(
        what: &'static str,
        fixed: Option<(f64, f64)>,
        data: (f64, f64),
        max_ticks: usize,
    ) -> Result<Axis> {
        Self::new_scaled(what, fixed, data, max_ticks, None)
    }

    /// [`Axis::new`] on a logarithmic axis of base `log` when given: the range autoscaled out
    /// to powers of the base, ticks at powers (gnuplot's `set logscale`).
    ///
    /// # Errors
    /// As [`Axis::new`], and `logscaled axis must have positive range` (gnuplot's words) for a
    /// log range with an end that is not positive.
    pub fn new_scaled(
        what: &'static str,
        fixed: Option<(f64, f64)>,
        data: (f64, f64),
        max_ticks: usize,
        log: Option<f64>,
    ) -> Result<Axis> {
        if let Some(base) = log {
            return Self::new_log(what, fixed, data, base);
        }
        let (min, max) = match fixed {
            Some((a, b)) => checked_fixed(what, a, b)?,
            None => nice_range(data.0, data.1, max_ticks),
        };
        let mut axis = Axis::linear(what, min, max, None)?;
        axis.retick(max_ticks);
        Ok(axis)
    }

    /// A linear axis with gnuplot 5.4's automatic tics (axis.c: the step of
    /// `quantize_normal_tics` for 20 tics, from the fixed range or the data's extent, and an
    /// autoscaled range widened out to multiples of it), whatever the axis's length.
    ///
    /// # Errors
    /// As [`Axis::new`].
    pub fn gnuplot(
        what: &'static str,
        fixed: Option<(f64, f64)>,
        data: (f64, f64),
    ) -> Result<Axis> {
        let (min, max, step) = match fixed {
            Some((a, b)) => {
                let (a, b) = checked_fixed(what, a, b)?;
                (a, b, crate::plot::TicStep::for_span(b - a))
            }
            None => {
                let (lo, hi) = crate::plot::widened(data.0, data.1);
                let step = crate::plot::TicStep::for_span(hi - lo);
                let (a, b) = step.map_or((lo, hi), |s| s.round_outward(lo, hi));
                (a, b, step)
            }
        };
        let mut axis = Axis::linear(what, min, max, step)?;
        axis.retick(0);
        Ok(axis)
    }

    /// A linear axis over `[min, max]` without ticks yet; an error when the range is not two
    /// different finite numbers.
    fn linear(
        what: &'static str,
        min: f64,
        max: f64,
        step: Option<crate::plot::TicStep>,
    ) -> Result<Axis> {
        if !(min.is_finite() && max.is_finite()) || min == max {
            return Err(Error::invalid(
                what,
                format!("autoscaled to [{min}:{max}]; give the range explicitly"),
            ));
        }
        Ok(Axis {
            min,
            max,
            ticks: Vec::new(),
            texts: None,
            mirror: true,
            minor: Vec::new(),
            log_base: None,
            step,
            look: crate::plot::TicLook::default(),
        })
    }

    fn new_log(
        what: &'static str,
        fixed: Option<(f64, f64)>,
        data: (f64, f64),
        base: f64,
    ) -> Result<Axis> {
        let positive = |a: f64, b: f64| a > 0.0 && b > 0.0 && a.is_finite() && b.is_finite();
        let (min, max) = match fixed {
            Some((a, b)) if !positive(a, b) || a == b => {
                return Err(Error::invalid(
                    what,
                    format!("[{a}:{b}]: logscaled axis must have positive range"),
                ));
            }
            Some(r) => r,
            None => crate::plot::log_autoscale(data.0, data.1, base).ok_or_else(|| {
                Error::invalid(
                    what,
                    "all points undefined on the logscaled axis (no positive value)",
                )
            })?,
        };
        let mut axis = Axis {
            min,
            max,
            ticks: Vec::new(),
            texts: None,
            mirror: true,
            minor: Vec::new(),
            log_base: Some(base),
            step: None,
            look: crate::plot::TicLook::default(),
        };
        axis.retick(0);
        Ok(axis)
    }

    /// Recomputes the ticks for at most `max_ticks` of them, keeping the range.
    /// Log axes keep their powers of the base, gnuplot's axes their step.
    pub fn retick(&mut self, max_ticks: usize) {
        self.ticks = match (self.log_base, self.step) {
            (Some(b), _) => crate::plot::log_major_tics(self.min, self.max, b),
            (None, Some(step)) => step.tics(self.min, self.max),
            (None, None) => nice_ticks(self.min, self.max, max_ticks),
        };
        self.texts = None;
        self.minor = crate::plot::minor_tics(
            crate::plot::MinorTics::Default,
            &self.ticks,
            self.min,
            self.max,
            self.log_base,
        );
    }

    /// The tics and labels of gnuplot's tic settings instead of the automatic ones (automatic
    /// tics, when the settings keep them, are today's); the mirror setting.
    pub fn apply_tics(&mut self, tics: &crate::plot::AxisTics) {
        self.mirror = tics.mirror;
        self.look = tics.look;
        self.apply_major_tics(tics);
        let (lo, hi) = (self.min.min(self.max), self.min.max(self.max));
        // Minor tics go with computed or series tics, not with a list of its own.
        let listed = !tics.list.is_empty() && !tics.add;
        self.minor = if tics.on && !listed {
            let majors = match (tics.series, self.log_base) {
                (Some(_), _) => self.ticks.clone(),
                // Automatic tics: the whole series, whatever labels are left out.
                (None, Some(b)) => crate::plot::log_major_tics(lo, hi, b),
                (None, None) => self.ticks.clone(),
            };
            crate::plot::minor_tics(tics.minor, &majors, lo, hi, self.log_base)
        } else {
            Vec::new()
        };
        if tics.on {
            self.minor
                .extend(tics.minor_list.iter().filter(|v| **v >= lo && **v <= hi));
            self.minor.sort_by(f64::total_cmp);
        }
    }

    fn apply_major_tics(&mut self, tics: &crate::plot::AxisTics) {
        if tics.on && !tics.is_given() {
            return;
        }
        let auto_ticks = self.ticks.clone();
        let auto = |lo: f64, hi: f64| {
            auto_ticks
                .iter()
                .copied()
                .filter(|v| *v >= lo && *v <= hi)
                .collect()
        };
        let mut given = tics.tics(self.min, self.max, &auto, &|v| tick_label(v));
        if let (Some(base), Some(series)) = (self.log_base, tics.series) {
            // On a log axis a series steps by a factor (gnuplot's `set logscale; set xtics
            // 1, 10`); a factor at most 1 draws none, as gnuplot ignores it.
            given = log_series(series, self.min, self.max, base)
                .into_iter()
                .map(|v| {
                    (
                        v,
                        tics.format
                            .as_ref()
                            .map_or_else(|| tick_label(v), |f| f.apply(v)),
                    )
                })
                .chain(tics.list.iter().filter_map(|(v, t)| {
                    let label = t.clone().unwrap_or_else(|| tick_label(*v));
                    (tics.add && *v >= self.min.min(self.max) && *v <= self.min.max(self.max))
                        .then_some((*v, label))
                }))
                .collect();
            given.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        self.ticks = given.iter().map(|(v, _)| *v).collect();
        self.texts = Some(given.into_iter().map(|(_, t)| t).collect());
    }

    /// The tick labels, one a tick.
    ///
    /// Six significant digits, as gnuplot's `%g`, or more when six would print two ticks alike
    /// (a narrow range far from zero, such as 1e6 to 1e6 + 1).
    pub fn labels(&self) -> Vec<String> {
        if let Some(texts) = &self.texts {
            return texts.clone();
        }
        for digits in 6..=15 {
            let labels: Vec<String> = self
                .ticks
                .iter()
                .map(|v| {
                    if *v == 0.0 {
                        "0".to_string()
                    } else {
                        format_g(*v, digits)
                    }
                })
                .collect();
            if labels.windows(2).all(|w| w[0] != w[1]) {
                return labels;
            }
        }
        self.ticks.iter().map(|v| tick_label(*v)).collect()
    }

    /// Where `value` falls, as a fraction of the axis: 0 at `min`, 1 at `max` (in the
    /// logarithm on a log axis; NaN for a value that is not positive there).
    pub fn fraction(&self, value: f64) -> f64 {
        match self.log_base {
            Some(_) if value.is_nan() || value <= 0.0 => f64::NAN,
            Some(_) => (value / self.min).ln() / (self.max / self.min).ln(),
            None => (value - self.min) / (self.max - self.min),
        }
    }

    /// The value at fraction `f` of the axis (the inverse of [`fraction`](Self::fraction)).
    pub fn value_at(&self, f: f64) -> f64 {
        match self.log_base {
            Some(_) => self.min * (self.max / self.min).powf(f),
            None => self.min + f * (self.max - self.min),
        }
    }

    /// Whether `value` lies strictly inside the range (not on either end).
    pub fn strictly_contains(&self, value: f64) -> bool {
        let (lo, hi) = (self.min.min(self.max), self.min.max(self.max));
        value > lo && value < hi
    }
}

/// The tics `start · incr^k` of a series on a log axis inside `min..=max`.
pub(crate) fn log_series(
    series: crate::plot::TicSeries,
    min: f64,
    max: f64,
    base: f64,
) -> Vec<f64> {
    let (lo, hi) = (min.min(max), min.max(max));
    let factor = series.incr;
    if !(factor > 1.0 && factor.is_finite()) {
        return Vec::new();
    }
    let start = series.start.filter(|s| *s > 0.0).unwrap_or_else(|| {
        // No positive start: the power of the factor at or below the range's start.
        crate::plot::power(factor, (lo.ln() / factor.ln()).floor())
    });
    let end = series.end.map_or(hi, |e| e.min(hi));
    let mut out = Vec::new();
    let mut k = 0.0;
    while out.len() < 1000 {
        let v = start * factor.powf(k);
        if v > end * (1.0 + 1e-9) {
            break;
        }
        if v >= lo * (1.0 - 1e-9) {
            let snapped = crate::plot::power(base, (v.ln() / base.ln()).round());
            out.push(if ((snapped - v) / v).abs() < 1e-12 {
                snapped
            } else {
                v
            });
        }
        k += 1.0;
    }
    out
}

/// A fixed range `[a:b]`, checked: two different finite bounds.
fn checked_fixed(what: &'static str, a: f64, b: f64) -> Result<(f64, f64)> {
    if !(a.is_finite() && b.is_finite()) || a == b {
        return Err(Error::invalid(
            what,
            format!("[{a}:{b}]: expected two different finite bounds"),
        ));
    }
    Ok((a, b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::{AxisTics, TicSeries};

    #[test]
    fn gnuplot_tic_settings_replace_the_automatic_ticks() {
        let mut x = Axis::new("x range", Some((-10.0, 10.0)), (0.0, 1.0), 5).unwrap();
        let auto = x.ticks.clone();
        x.apply_tics(&AxisTics::default());
        assert_eq!((x.ticks.clone(), x.mirror), (auto, true));
        x.apply_tics(&AxisTics {
            series: Some(TicSeries {
                start: Some(-9.0),
                incr: 6.0,
                end: Some(9.0),
            }),
            mirror: false,
            ..AxisTics::default()
        });
        assert_eq!(x.ticks, [-9.0, -3.0, 3.0, 9.0]);
        assert_eq!(x.labels(), ["-9", "-3", "3", "9"]);
        assert!(!x.mirror);
        x.apply_tics(&AxisTics {
            list: vec![(-5.0, Some("low".into())), (5.0, None)],
            ..AxisTics::default()
        });
        assert_eq!(
            (x.ticks.clone(), x.labels()),
            (vec![-5.0, 5.0], vec!["low".to_string(), "5".to_string()])
        );
        x.apply_tics(&AxisTics {
            on: false,
            ..AxisTics::default()
        });
        assert!(x.ticks.is_empty() && x.labels().is_empty());
    }

    #[test]
    fn labels_are_clean_decimals() {
        assert_eq!(tick_label(-0.0), "0");
        assert_eq!(tick_label(0.1 + 0.2), "0.3");
        assert_eq!(tick_label(1e6), "1e+06");
        assert_eq!(tick_label(-2.5), "-2.5");
        // A narrow range far from zero: six digits would print every tick "1e+06".
        let narrow = Axis::new("x range", Some((1e6, 1e6 + 1.0)), (0.0, 1.0), 3).unwrap();
        let labels = narrow.labels();
        assert!(labels.windows(2).all(|w| w[0] != w[1]), "{labels:?}");
        let a = Axis::new("y", None, (-0.27, 0.31), 8).unwrap();
        assert_eq!((a.min, a.max), (-0.3, 0.4));
        assert_eq!(
            a.labels(),
            ["-0.3", "-0.2", "-0.1", "0", "0.1", "0.2", "0.3", "0.4"]
        );
    }

    #[test]
    fn fixed_ranges_are_kept() {
        let pi = std::f64::consts::PI;
        let a = Axis::new("x", Some((-2.0 * pi, 2.0 * pi)), (0.0, 0.0), 11).unwrap();
        assert_eq!(a.min, -2.0 * pi);
        assert_eq!(a.ticks, [-6.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0]);
        let r = Axis::new("x", Some((10.0, -10.0)), (0.0, 0.0), 5).unwrap();
        assert_eq!(r.fraction(10.0), 0.0);
        assert_eq!(r.ticks, [-10.0, -5.0, 0.0, 5.0, 10.0]);
        assert!(Axis::new("x", Some((1.0, 1.0)), (0.0, 1.0), 5).is_err());
        assert!(Axis::new("x", Some((f64::NAN, 1.0)), (0.0, 1.0), 5).is_err());
    }

    /// gnuplot 5.4's own 2D tics: `plot sin(x)` has x tics -10…10 by 5 and y tics -1…1 by
    /// 0.2 (its samples reach ±0.9996, a span just under 2), autoscaled out to the step.
    #[test]
    fn gnuplot_axes_take_its_steps_and_autoscaling() {
        let x = Axis::gnuplot("x", Some((-10.0, 10.0)), (0.0, 0.0)).unwrap();
        assert_eq!(x.ticks, [-10.0, -5.0, 0.0, 5.0, 10.0]);
        let y = Axis::gnuplot("y", None, (-0.9996, 0.9996)).unwrap();
        assert_eq!((y.min, y.max, y.ticks.len()), (-1.0, 1.0, 11));
        let mut y2 = y.clone();
        y2.retick(3);
        assert_eq!(y2.ticks, y.ticks, "retick keeps gnuplot's step");
        assert!(Axis::gnuplot("x", Some((1.0, 1.0)), (0.0, 0.0)).is_err());
    }

    #[test]
    fn tick_counts_follow_the_length() {
        assert_eq!(tick_count(250.0, 25.0), 11);
        assert_eq!(tick_count(10.0, 25.0), 2);
        assert_eq!(tick_count(f64::NAN, 25.0), 2);
        assert_eq!(tick_count(1e9, 1.0), 21);
    }
}
