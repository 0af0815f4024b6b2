//! Sampling a curve for a plot: a fixed grid of samples, breaks at undefined points and at
//! poles, and adaptive refinement measured on the page.
//!
//! A curve is a map `t ↦ (x, y)` in data units (`y = f(x)` is the curve `t ↦ (t, f(t))`).
//! [`Sampler::trace`] walks the grid `t_i = t0 + i·((t1 − t0)/(N − 1))` (gnuplot's
//! `set samples N`) and, between consecutive samples:
//!
//! - **Undefined points.** A sample whose value (in data or page units) is not finite ends the
//!   line. The edge of the defined part is found by bisection between the last defined sample
//!   and the undefined one, so `sqrt(x)` starts within 2⁻⁶⁰ of the interval at `x = 0`, and no
//!   point of an undefined stretch is ever drawn.
//! - **Poles.** When a coordinate changes sign between two samples, the sign change is bracketed
//!   by bisection. If the values at the ends of the final bracket are larger in magnitude than
//!   both samples (a root would make them tend to 0), the change is a pole — `tan x` at π/2,
//!   `1/x` at 0 — and the line is broken there: it runs on to the bracket's near end (far
//!   outside the frame, so that clipping ends it exactly on the frame) and starts again at the
//!   far end. A finite jump that grows towards the change (`x < 0 ? -10 : 10` between samples of
//!   magnitude below 10) is broken too; a jump that does not (`sgn x`) is drawn as a connector.
//! - **Refinement.** The midpoint sample is compared with the chord on the page; while it is
//!   further than the tolerance (mm) from the chord, both halves are refined, to a depth limit
//!   and an evaluation budget. Stretches whose three points all lie beyond the same side of the
//!   frame are not refined: clipping removes them.
//!
//! The result is page-space polylines, not yet clipped: [`clip_polyline`](crate::geom::clip) does that.

use crate::error::{Error, Result};
use crate::geom::clip::Rect;
use crate::geom::Point2;

pub use crate::limits::MAX_SAMPLES;

/// Most evaluations refinement may add to one curve; beyond this, samples are joined by chords.
pub const MAX_REFINE_EVALS: usize = 2_000_000;

/// Bisection steps used to find an edge of the defined part or to bracket a sign change.
const BISECTION_STEPS: usize = 64;

/// How a curve is sampled: grid size, refinement tolerance and depth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampler {
    /// Grid samples, both ends included (gnuplot's `set samples`). Default 100.
    pub samples: usize,
    /// Largest distance (page mm) between the curve's midpoint sample and the chord that is
    /// accepted without subdividing. Default 0.05 mm.
    pub tolerance: f64,
    /// Most halvings of one grid interval. Default 10 (up to 1024 pieces an interval).
    pub max_depth: u32,
}

impl Default for Sampler {
    fn default() -> Self {
        Self {
            samples: 100,
            tolerance: 0.05,
            max_depth: 10,
        }
    }
}

/// One evaluated parameter: data point and page point, `None` where undefined.
#[derive(Debug, Clone, Copy)]
struct Sample {
    t: f64,
    v: Option<(Point2, Point2)>,
}

impl Sample {
    fn data(&self) -> Option<Point2> {
        self.v.map(|(d, _)| d)
    }
}

impl Sampler {
    /// With a grid of `samples` points.
    #[must_use]
    pub fn with_samples(mut self, samples: usize) -> Self {
        self.samples = samples;
        self
    }

    /// With a refinement tolerance in page mm.
    #[must_use]
    pub fn with_tolerance(mut self, tolerance: f64) -> Self {
        self.tolerance = tolerance;
        self
    }

    /// With a refinement depth limit (0 = no refinement).
    #[must_use]
    pub fn with_max_depth(mut self, max_depth: u32) -> Self {
        self.max_depth = max_depth;
        self
    }

    /// Checks the settings and the parameter range.
    ///
    /// # Errors
    /// [`Error::Invalid`] for fewer than 2 or more than [`MAX_SAMPLES`] samples, a tolerance that
    /// is not positive and finite, or a range bound that is not finite.
    pub fn validate(&self, t0: f64, t1: f64) -> Result<()> {
        if !(2..=MAX_SAMPLES).contains(&self.samples) {
            return Err(Error::invalid(
                "samples",
                format!("{}: expected 2 to {MAX_SAMPLES}", self.samples),
            ));
        }
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(Error::invalid(
                "tolerance",
                format!("{}: expected a positive distance in mm", self.tolerance),
            ));
        }
        if !t0.is_finite() || !t1.is_finite() {
            return Err(Error::invalid(
                "range",
                format!("[{t0}:{t1}] is not finite"),
            ));
        }
        Ok(())
    }

    /// The grid parameters `t_i = t0 + i·((t1 − t0)/(N − 1))`, the last one exactly `t1`.
    fn grid(&self, t0: f64, t1: f64) -> impl Iterator<Item = f64> {
        let n = self.samples.max(2);
        let step = (t1 - t0) / (n - 1) as f64;
        (0..n).map(move |i| if i + 1 == n { t1 } else { t0 + i as f64 * step })
    }

    /// The bounding box of the defined grid samples in data units, with the edges of undefined
    /// stretches (found by bisection, as [`trace`](Self::trace) draws them) and without the
    /// samples on either side of a pole (their size depends only on how close the grid happens
    /// to come to it). `None` when no sample is defined.
    ///
    /// # Errors
    /// As [`validate`](Self::validate).
    pub fn data_bounds(
        &self,
        curve: &dyn Fn(f64) -> Point2,
        t0: f64,
        t1: f64,
    ) -> Result<Option<(Point2, Point2)>> {
        self.validate(t0, t1)?;
        let identity = |d: Point2| d;
        let mut tracer = Tracer::new(curve, &identity, self, None);
        let samples: Vec<Sample> = self.grid(t0, t1).map(|t| tracer.eval(t)).collect();
        let mut near_pole = vec![false; samples.len()];
        // Edges of undefined stretches, with the defined grid sample they were reached from.
        let mut edges = Vec::new();
        for (i, w) in samples.windows(2).enumerate() {
            match (w[0].data(), w[1].data()) {
                (Some(_), Some(_)) => {
                    if tracer.pole(&w[0], &w[1]).is_some() {
                        near_pole[i] = true;
                        near_pole[i + 1] = true;
                    }
                }
                (Some(from), None) => edges.push((tracer.approach(&w[0], w[1].t), from)),
                (None, Some(from)) => edges.push((tracer.approach(&w[1], w[0].t), from)),
                (None, None) => {}
            }
        }
        let grid = |skip_poles: bool| {
            samples
                .iter()
                .zip(&near_pole)
                .filter(|(_, near)| !(skip_poles && **near))
                .filter_map(|(s, _)| s.data())
                .fold(None, extend)
        };
        let Some((lo, hi)) = grid(true).or_else(|| grid(false)) else {
            return Ok(None);
        };
        // An edge counts when it lies within one grid extent of the sample it was reached
        // from: `sqrt(x)` at 0 does, `1/x` or `log(x)` running off towards a pole does not.
        let span = hi - lo;
        let near = edges.iter().filter_map(|(edge, from)| {
            let d = edge.data()?;
            let off = (d - *from).abs();
            (off.x <= span.x && off.y <= span.y).then_some(d)
        });
        Ok(near.fold(Some((lo, hi)), extend))
    }

    /// The curve from `t0` to `t1` as page-space polylines (each of at least two points), broken
    /// at undefined points and poles and refined where it bends; `to_page` maps data to page mm
    /// and `frame` is the plot frame (stretches beyond one of its sides are not refined).
    ///
    /// # Errors
    /// As [`validate`](Self::validate).
    pub fn trace(
        &self,
        curve: &dyn Fn(f64) -> Point2,
        t0: f64,
        t1: f64,
        to_page: &dyn Fn(Point2) -> Point2,
        frame: &Rect,
    ) -> Result<Vec<Vec<Point2>>> {
        self.validate(t0, t1)?;
        let mut tracer = Tracer::new(curve, to_page, self, Some(*frame));
        let mut previous: Option<Sample> = None;
        for t in self.grid(t0, t1) {
            let s = tracer.eval(t);
            match previous {
                None => {
                    if let Some((_, p)) = s.v {
                        tracer.start(p);
                    }
                }
                Some(a) => tracer.interval(&a, &s, 0),
            }
            previous = Some(s);
        }
        tracer.finish();
        Ok(tracer.runs)
    }
}

/// `acc` grown to hold `d`.
fn extend(acc: Option<(Point2, Point2)>, d: Point2) -> Option<(Point2, Point2)> {
    match acc {
        None => Some((d, d)),
        Some((lo, hi)) => Some((lo.min(d), hi.max(d))),
    }
}

/// Distance from `p` to the segment `a..b`.
fn distance_to_segment(p: Point2, a: Point2, b: Point2) -> f64 {
    let ab = b - a;
    let len2 = ab.length_squared();
    let u = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * u)).length()
}

/// The state of one trace: the curve, the map, the runs built so far.
struct Tracer<'a> {
    curve: &'a dyn Fn(f64) -> Point2,
    to_page: &'a dyn Fn(Point2) -> Point2,
    tolerance: f64,
    max_depth: u32,
    frame: Option<Rect>,
    evals: usize,
    runs: Vec<Vec<Point2>>,
    current: Vec<Point2>,
}

impl<'a> Tracer<'a> {
    fn new(
        curve: &'a dyn Fn(f64) -> Point2,
        to_page: &'a dyn Fn(Point2) -> Point2,
        sampler: &Sampler,
        frame: Option<Rect>,
    ) -> Self {
        Self {
            curve,
            to_page,
            tolerance: sampler.tolerance,
            max_depth: sampler.max_depth,
            frame,
            evals: 0,
            runs: Vec::new(),
            current: Vec::new(),
        }
    }

    fn eval(&mut self, t: f64) -> Sample {
        self.evals += 1;
        let d = (self.curve)(t);
        let v = if d.is_finite() {
            let p = (self.to_page)(d);
            p.is_finite().then_some((d, p))
        } else {
            None
        };
        Sample { t, v }
    }

    /// Ends the current run (kept when it has two points or more).
    fn break_run(&mut self) {
        if self.current.len() >= 2 {
            self.runs.push(std::mem::take(&mut self.current));
        } else {
            self.current.clear();
        }
    }

    fn start(&mut self, p: Point2) {
        self.break_run();
        self.current.push(p);
    }

    fn emit(&mut self, s: &Sample) {
        if let Some((_, p)) = s.v {
            if self.current.last() != Some(&p) {
                self.current.push(p);
            }
        }
    }

    fn finish(&mut self) {
        self.break_run();
    }

    /// The defined sample nearest to `bad` reached by bisecting from the defined `good`.
    fn approach(&mut self, good: &Sample, bad: f64) -> Sample {
        let (mut good, mut bad) = (*good, bad);
        for _ in 0..BISECTION_STEPS {
            let t = 0.5 * (good.t + bad);
            if t == good.t || t == bad {
                break;
            }
            let s = self.eval(t);
            if s.v.is_some() {
                good = s;
            } else {
                bad = t;
            }
        }
        good
    }

    /// A pole (or an undefined point) between the defined samples `a` and `b`: the defined
    /// samples nearest to it on either side.
    fn pole(&mut self, a: &Sample, b: &Sample) -> Option<(Sample, Sample)> {
        let (da, db) = (a.data()?, b.data()?);
        for axis in 0..2 {
            let (ca, cb) = (da[axis], db[axis]);
            if !(ca < 0.0 && cb > 0.0 || ca > 0.0 && cb < 0.0) {
                continue;
            }
            let (mut lo, mut hi) = (*a, *b);
            let mut root = false;
            for _ in 0..BISECTION_STEPS {
                let t = 0.5 * (lo.t + hi.t);
                if t == lo.t || t == hi.t {
                    break;
                }
                let m = self.eval(t);
                let Some(dm) = m.data() else {
                    let near_a = self.approach(&lo, t);
                    let near_b = self.approach(&hi, t);
                    return Some((near_a, near_b));
                };
                let c = dm[axis];
                if c == 0.0 {
                    root = true;
                    break;
                }
                if (c < 0.0) == (ca < 0.0) {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            if root {
                continue;
            }
            let ends = ca.abs().max(cb.abs());
            let (cl, ch) = (lo.data()?[axis], hi.data()?[axis]);
            if cl.abs().min(ch.abs()) > ends {
                return Some((lo, hi));
            }
        }
        None
    }

    /// Between two grid or refinement samples, `a` already handled: ends, starts or continues
    /// the current run.
    fn interval(&mut self, a: &Sample, b: &Sample, depth: u32) {
        match (a.v.is_some(), b.v.is_some()) {
            (false, false) => {}
            (true, false) => {
                let edge = self.approach(a, b.t);
                self.smooth(a, &edge, depth);
                self.break_run();
            }
            (false, true) => {
                let edge = self.approach(b, a.t);
                if let Some((_, p)) = edge.v {
                    self.start(p);
                }
                self.smooth(&edge, b, depth);
            }
            (true, true) => self.smooth(a, b, depth),
        }
    }

    /// Whether `a`, `m` and `b` all lie beyond the same side of the frame.
    fn beyond_frame(&self, pts: [Point2; 3]) -> bool {
        let Some(f) = self.frame else {
            return false;
        };
        pts.iter().all(|p| p.x < f.min.x)
            || pts.iter().all(|p| p.x > f.max.x)
            || pts.iter().all(|p| p.y < f.min.y)
            || pts.iter().all(|p| p.y > f.max.y)
    }

    /// Both `a` and `b` defined, `a` emitted: emits the curve up to `b`.
    fn smooth(&mut self, a: &Sample, b: &Sample, depth: u32) {
        if depth >= self.max_depth || self.evals > MAX_REFINE_EVALS {
            self.emit(b);
            return;
        }
        if let Some((near_a, near_b)) = self.pole(a, b) {
            self.smooth(a, &near_a, depth + 1);
            self.break_run();
            if let Some((_, p)) = near_b.v {
                self.start(p);
            }
            self.smooth(&near_b, b, depth + 1);
            return;
        }
        let m = self.eval(0.5 * (a.t + b.t));
        let (Some((_, pa)), Some((_, pb))) = (a.v, b.v) else {
            return;
        };
        let Some((_, pm)) = m.v else {
            self.interval(a, &m, depth + 1);
            self.interval(&m, b, depth + 1);
            return;
        };
        if self.beyond_frame([pa, pm, pb]) || distance_to_segment(pm, pa, pb) <= self.tolerance {
            self.emit(b);
        } else {
            self.smooth(a, &m, depth + 1);
            self.smooth(&m, b, depth + 1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame() -> Rect {
        Rect::new(Point2::new(-1e9, -1e9), Point2::new(1e9, 1e9)).unwrap()
    }

    fn trace(f: impl Fn(f64) -> f64, t0: f64, t1: f64, s: Sampler) -> Vec<Vec<Point2>> {
        let curve = |t: f64| Point2::new(t, f(t));
        s.trace(&curve, t0, t1, &|d| d, &frame()).unwrap()
    }

    #[test]
    fn straight_lines_keep_the_grid() {
        let runs = trace(
            |x| 2.0 * x + 1.0,
            0.0,
            1.0,
            Sampler::default().with_samples(11),
        );
        assert_eq!(runs.len(), 1);
        assert_eq!(runs[0].len(), 11);
        assert_eq!(runs[0][10], Point2::new(1.0, 3.0));
    }

    #[test]
    fn reciprocal_breaks_at_zero_and_grid_hits_zero() {
        // The grid puts a sample exactly on x = 0 (1/0 = inf) in the first case and straddles
        // it in the second.
        for samples in [21, 20] {
            let runs = trace(
                |x| 1.0 / x,
                -1.0,
                1.0,
                Sampler::default().with_samples(samples),
            );
            assert_eq!(runs.len(), 2, "{samples}");
            assert!(runs[0].iter().all(|p| p.x < 0.0 && p.y < 0.0));
            assert!(runs[1].iter().all(|p| p.x > 0.0 && p.y > 0.0));
            // Each side runs right up to the pole.
            assert!(runs[0].last().unwrap().y < -1e12);
            assert!(runs[1][0].y > 1e12);
        }
    }

    #[test]
    fn roots_are_not_poles() {
        let runs = trace(f64::sin, -10.0, 10.0, Sampler::default());
        assert_eq!(runs.len(), 1);
        let runs = trace(f64::signum, -1.0, 1.0, Sampler::default().with_samples(10));
        assert_eq!(runs.len(), 1, "a bounded jump is a connector");
    }

    #[test]
    fn domain_edge_is_found_by_bisection() {
        let runs = trace(f64::sqrt, -1.0, 1.0, Sampler::default().with_samples(10));
        assert_eq!(runs.len(), 1);
        let first = runs[0][0];
        assert!(first.x >= 0.0 && first.x < 1e-12, "{first:?}");
    }

    #[test]
    fn refinement_adds_points_only_where_needed() {
        let coarse = Sampler::default().with_samples(5).with_tolerance(1e-3);
        let line = trace(|x| x, 0.0, 1.0, coarse);
        assert_eq!(line[0].len(), 5);
        let bent = trace(|x| (x * 8.0).sin(), 0.0, 1.0, coarse);
        assert!(bent[0].len() > 50, "{}", bent[0].len());
        let flat = trace(|x| (x * 8.0).sin(), 0.0, 1.0, coarse.with_max_depth(0));
        assert_eq!(flat[0].len(), 5);
    }

    #[test]
    fn bounds_skip_samples_next_to_poles() {
        let s = Sampler::default().with_samples(20);
        let curve = |t: f64| Point2::new(t, 1.0 / t);
        let (lo, hi) = s.data_bounds(&curve, -1.0, 1.0).unwrap().unwrap();
        assert_eq!((lo.x, hi.x), (-1.0, 1.0));
        // Nearest grid points to 0 are ±1/19 (y = ±19); the next ones are ±3/19.
        assert!((hi.y - 19.0 / 3.0).abs() < 1e-9, "{hi:?}");
        let none = |t: f64| Point2::new(t, f64::NAN);
        assert!(s.data_bounds(&none, 0.0, 1.0).unwrap().is_none());
        assert!(s.with_samples(1).data_bounds(&curve, 0.0, 1.0).is_err());
    }
}
