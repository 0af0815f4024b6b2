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
    pub(crate) fn value(self) -> f64 {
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

/// `set xtics start, incr, end` (start and end optional: `set xtics incr`, `set xtics a, b`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TicSeries {
    /// First tic (`None`: the multiples of `incr` from the range's start).
    pub start: Option<f64>,
    /// Step; negative steps run down from `start`.
    pub incr: f64,
    /// Last tic at most (`None`: the range's end).
    pub end: Option<f64>,
}

/// One axis's tic settings, as gnuplot's `set xtics`/`unset xtics` leave them.
#[derive(Debug, Clone, PartialEq)]
pub struct AxisTics {
    /// Tics drawn at all (`unset xtics`: no tics, no labels).
    pub on: bool,
    /// Tic marks repeated on the opposite border (`mirror`, gnuplot's default for x and y).
    pub mirror: bool,
    /// A series instead of automatic tics.
    pub series: Option<TicSeries>,
    /// Explicit tics `("label" pos, …)`: these alone, or added to the series or automatic ones
    /// with `add`. A `None` label prints the value.
    pub list: Vec<(f64, Option<String>)>,
    /// `add`: the list comes on top of the other tics.
    pub add: bool,
    /// `set format`: how the values are printed (`None`: `%g`-like, 6 digits).
    pub format: Option<super::TicFormat>,
    /// `set mxtics`: the minor tics.
    pub minor: super::MinorTics,
    /// The level-1 entries of tic lists: minor tics at these values.
    pub minor_list: Vec<f64>,
    /// How the tics look: in or out, their lengths, the labels' turn and offset, on the axis.
    pub look: TicLook,
}

/// How an axis's tics are drawn (`set xtics in|out scale … rotate … offset … axis|border`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TicLook {
    /// `in` (gnuplot's default): marks drawn from the border into the frame; `out`: away
    /// from it (the labels move out by the mark's length).
    pub inward: bool,
    /// `scale major, minor`: the marks' lengths as factors of the default tic (1 and 0.5).
    pub scale: (f64, f64),
    /// `rotate [by A]`: the labels turned by `A` degrees counter-clockwise (`rotate`: 90).
    pub rotate: f64,
    /// `offset x, y`: the labels moved by `x`, `y` characters.
    pub offset: (f64, f64),
    /// `axis`: the tics on the zero axis instead of the border (2D plots).
    pub on_axis: bool,
}

impl Default for TicLook {
    fn default() -> Self {
        Self {
            inward: true,
            scale: (1.0, 0.5),
            rotate: 0.0,
            offset: (0.0, 0.0),
            on_axis: false,
        }
    }
}

impl Default for AxisTics {
    fn default() -> Self {
        Self {
            on: true,
            mirror: true,
            series: None,
            list: Vec::new(),
            add: false,
            format: None,
            minor: super::MinorTics::Default,
            minor_list: Vec::new(),
            look: TicLook::default(),
        }
    }
}

/// Most tics a series or list gives one axis.
const MAX_AXIS_TICS: usize = 1000;

impl AxisTics {
    /// Whether automatic tics are replaced (by a series or a list) or printed by a format.
    pub fn is_given(&self) -> bool {
        self.series.is_some() || !self.list.is_empty() || self.format.is_some()
    }

    /// The tics inside `min..=max` (either order) with their labels, in increasing value:
    /// none when off; else the series' (or `auto`'s) values labelled by `label`, with the
    /// list's tics instead or added.
    pub fn tics(
        &self,
        min: f64,
        max: f64,
        auto: &dyn Fn(f64, f64) -> Vec<f64>,
        label: &dyn Fn(f64) -> String,
    ) -> Vec<(f64, String)> {
        if !self.on {
            return Vec::new();
        }
        let formatted = |v: f64| self.format.as_ref().map(|f| f.apply(v));
        let label = |v: f64| formatted(v).unwrap_or_else(|| label(v));
        let (lo, hi) = (min.min(max), min.max(max));
        let slack = 1e-9 * (hi - lo).abs();
        let inside = |v: f64| v >= lo - slack && v <= hi + slack;
        let mut out: Vec<(f64, String)> = Vec::new();
        if self.list.is_empty() || self.add {
            let values = match self.series {
                Some(s) => series_values(s, lo, hi),
                None => auto(lo, hi),
            };
            out.extend(values.into_iter().map(|v| (v, label(v))));
        }
        for (v, text) in &self.list {
            if inside(*v) {
                // A listed tic replaces a computed one at the same place.
                out.retain(|(w, _)| (w - v).abs() > slack);
                out.push((*v, text.clone().unwrap_or_else(|| label(*v))));
            }
        }
        out.retain(|(v, _)| inside(*v));
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        out.truncate(MAX_AXIS_TICS);
        out
    }
}

/// The values of a series inside `lo..=hi`, `start + k·incr` (clean of `-0`).
fn series_values(s: TicSeries, lo: f64, hi: f64) -> Vec<f64> {
    let incr = s.incr.abs();
    if !(incr.is_finite() && incr > 0.0) {
        return Vec::new();
    }
    // A negative step runs down from start: the same values, from end up to start.
    let (first, last) = if s.incr > 0.0 {
        (s.start, s.end)
    } else {
        (s.end, s.start)
    };
    let from = first.map_or(lo, |f| f.max(lo));
    let to = last.map_or(hi, |l| l.min(hi));
    let origin = first.unwrap_or(0.0);
    let slack = 1e-9;
    let k0 = ((from - origin) / incr - slack).ceil();
    let k1 = ((to - origin) / incr + slack).floor();
    let mut out = Vec::new();
    let mut k = k0;
    while k <= k1 && out.len() < MAX_AXIS_TICS {
        // To 12 significant digits: away goes the binary noise of k·incr (0.8999999999999999
        // is 0.9).
        let v: f64 = format!("{:.11e}", origin + k * incr)
            .parse()
            .unwrap_or(origin + k * incr);
        out.push(if v == 0.0 { 0.0 } else { v });
        k += 1.0;
    }
    out
}

#[cfg(test)]
mod axis_tics_tests {
    use super::*;

    fn label(v: f64) -> String {
        crate::expr::format_g(v, 6)
    }

    #[test]
    fn series_lists_and_unset() {
        let auto = |lo: f64, hi: f64| TicStep::for_span(hi - lo).unwrap().tics(lo, hi);
        let series = |start, incr, end| AxisTics {
            series: Some(TicSeries { start, incr, end }),
            ..AxisTics::default()
        };
        let values = |t: &AxisTics, lo, hi| -> Vec<f64> {
            t.tics(lo, hi, &auto, &label)
                .into_iter()
                .map(|(v, _)| v)
                .collect()
        };
        // hidden.dem: set ztics -1,0.5,1 on z -1…1.
        assert_eq!(
            values(&series(Some(-1.0), 0.5, Some(1.0)), -1.0, 1.0),
            [-1.0, -0.5, 0.0, 0.5, 1.0]
        );
        // set xtics 0.3 on 0…1: multiples of the step, clean decimals.
        assert_eq!(
            values(&series(None, 0.3, None), 0.0, 1.0),
            [0.0, 0.3, 0.6, 0.9]
        );
        assert_eq!(
            values(&series(None, 0.1, None), 0.25, 0.75),
            [0.3, 0.4, 0.5, 0.6, 0.7]
        );
        // set xtics 2,5 on 0…20: from 2 upwards.
        assert_eq!(
            values(&series(Some(2.0), 5.0, None), 0.0, 20.0),
            [2.0, 7.0, 12.0, 17.0]
        );
        // A negative step counts down from start.
        assert_eq!(
            values(&series(Some(10.0), -5.0, Some(0.0)), -20.0, 20.0),
            [0.0, 5.0, 10.0]
        );
        let list = AxisTics {
            list: vec![
                (1.0, Some("a".into())),
                (2.0, None),
                (9.0, Some("out".into())),
            ],
            ..AxisTics::default()
        };
        assert_eq!(
            list.tics(0.0, 5.0, &auto, &label),
            vec![(1.0, "a".to_string()), (2.0, "2".to_string())]
        );
        let added = AxisTics { add: true, ..list };
        let both = added.tics(0.0, 2.0, &auto, &label);
        assert_eq!(values(&added, 0.0, 2.0), [0.0, 0.5, 1.0, 1.5, 2.0]);
        assert_eq!(both[2].1, "a", "the listed label wins");
        let off = AxisTics {
            on: false,
            ..AxisTics::default()
        };
        assert!(off.tics(0.0, 1.0, &auto, &label).is_empty());
    }
}
