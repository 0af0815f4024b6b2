//! Uniform cubic B-splines with the seed's end sections (B-SPLINES).
//!
//! # Sections and windows
//! A curve over control points `P1..Pn` is made of `n − 3` cubic sections. Section `s`
//! (1-based) blends the window `(Ps, Ps+1, Ps+2, Ps+3)` for `u` in 0..1:
//!
//! | section | functions | window |
//! |---|---|---|
//! | 1 | `B′1..B′4` | `P1..P4` — starts exactly on `P1` (`B′1(0) = 1`) |
//! | 2 | `B″1..B″4` | `P2..P5` |
//! | 3 … n−5 | uniform `B1..B4` | `Ps..Ps+3` |
//! | n−4 | `B″R` (`B″iR(u) = B″5−i(1 − u)`) | `Pn−4..Pn−1` |
//! | n−3 | `B′R` (`B′iR(u) = B′5−i(1 − u)`) | `Pn−3..Pn` — ends exactly on `Pn` |
//!
//! These are the pieces of the cubic B-spline on the clamped uniform knot vector
//! `0,0,0,0,1,2,…,n−4,n−3,n−3,n−3,n−3`; adjacent sections meet with equal position, slope and
//! curvature. The table needs all four special sections, so it holds for `n ≥ 7`. For
//! `n = 4, 5, 6` the same knot vector is evaluated with de Boor's algorithm (for `n = 4` the
//! curve is the cubic Bézier of the four points); `n = 3` gives the quadratic Bézier (a parabola
//! from `P1` to `P3` pulled towards `P2`), `n = 2` the segment, `n = 1` the point, `n = 0`
//! nothing.
//!
//! A closed B-spline polygon uses the uniform `B1..B4` all round: one section per control
//! point, windows `(Pi, Pi+1, Pi+2, Pi+3)` with indices wrapping.
//!
//! # Repeated control points
//! A point given twice pulls the curve closer and sharpens the corner; given three times the
//! curve passes through it (with a corner there). [`repeat_point`] builds such lists.

use super::section::{flatten_sections, Section};
use super::{ControlPolygon, CurvePoint, Poly3};
use crate::error::Result;

/// The seed's uniform cubic B-spline functions `B1..B4` (middle sections).
pub const UNIFORM: [Poly3; 4] = [
    Poly3([1.0 / 6.0, -0.5, 0.5, -1.0 / 6.0]), // (1−u)³/6
    Poly3([2.0 / 3.0, 0.0, -1.0, 0.5]),        // u³/2 − u² + 2/3
    Poly3([1.0 / 6.0, 0.5, 0.5, -0.5]),        // −u³/2 + u²/2 + u/2 + 1/6
    Poly3([0.0, 0.0, 0.0, 1.0 / 6.0]),         // u³/6
];

/// The seed's first-section functions `B′1..B′4`.
pub const FIRST: [Poly3; 4] = [
    Poly3([1.0, -3.0, 3.0, -1.0]),        // (1−u)³
    Poly3([0.0, 3.0, -4.5, 21.0 / 12.0]), // 21u³/12 − 9u²/2 + 3u
    Poly3([0.0, 0.0, 1.5, -11.0 / 12.0]), // −11u³/12 + 3u²/2
    Poly3([0.0, 0.0, 0.0, 1.0 / 6.0]),    // u³/6
];

/// The seed's second-section functions `B″1..B″4`.
pub const SECOND: [Poly3; 4] = [
    Poly3([0.25, -0.75, 0.75, -0.25]),            // (1−u)³/4
    Poly3([7.0 / 12.0, 0.25, -1.25, 7.0 / 12.0]), // 7u³/12 − 5u²/4 + u/4 + 7/12
    Poly3([1.0 / 6.0, 0.5, 0.5, -0.5]),           // −u³/2 + u²/2 + u/2 + 1/6
    Poly3([0.0, 0.0, 0.0, 1.0 / 6.0]),            // u³/6
];

/// The mirrored functions of an end section: `BiR(u) = B5−i(1 − u)` (`B′R`, `B″R`).
pub fn mirrored(b: &[Poly3; 4]) -> [Poly3; 4] {
    [
        b[3].mirrored(),
        b[2].mirrored(),
        b[1].mirrored(),
        b[0].mirrored(),
    ]
}

/// A uniform cubic B-spline: open (clamped to its end points) or closed.
#[derive(Debug, Clone, PartialEq)]
pub struct BSpline<P> {
    control: ControlPolygon<P>,
}

impl<P: CurvePoint> BSpline<P> {
    /// The open curve from the first control point to the last (see the module docs).
    ///
    /// # Errors
    /// [`Error::Invalid`](crate::Error::Invalid) if a point is not finite.
    pub fn open(points: Vec<P>) -> Result<Self> {
        Ok(Self {
            control: ControlPolygon::new(points, false)?,
        })
    }

    /// The closed B-spline polygon (uniform functions all round).
    ///
    /// # Errors
    /// [`Error::Invalid`](crate::Error::Invalid) if a point is not finite.
    pub fn closed(points: Vec<P>) -> Result<Self> {
        Ok(Self {
            control: ControlPolygon::new(points, true)?,
        })
    }

    /// The control points.
    pub fn points(&self) -> &[P] {
        &self.control.points
    }

    pub(crate) fn sections(&self) -> Vec<Section<P>> {
        let p = &self.control.points;
        let n = p.len();
        if self.control.closed {
            let mut out: Vec<Section<P>> = (0..n)
                .map(|i| {
                    let w = [p[i], p[(i + 1) % n], p[(i + 2) % n], p[(i + 3) % n]];
                    Section::blend(w, &UNIFORM, 0.0, 1.0)
                })
                .collect();
            if let Some(start) = out.first().map(|s| s.eval(0.0)) {
                if let Some(last) = out.last_mut() {
                    *last = last.ending_at(start);
                }
            }
            return out;
        }
        let mut out = match n {
            0 | 1 => Vec::new(),
            2 => {
                let zero = Poly3([0.0; 4]);
                let basis = [
                    Poly3([1.0, -1.0, 0.0, 0.0]),
                    Poly3([0.0, 1.0, 0.0, 0.0]),
                    zero,
                    zero,
                ];
                vec![Section::blend([p[0], p[1], p[0], p[0]], &basis, 0.0, 1.0)]
            }
            3 => {
                let basis = [
                    Poly3([1.0, -2.0, 1.0, 0.0]),
                    Poly3([0.0, 2.0, -2.0, 0.0]),
                    Poly3([0.0, 0.0, 1.0, 0.0]),
                    Poly3([0.0; 4]),
                ];
                vec![Section::blend([p[0], p[1], p[2], p[0]], &basis, 0.0, 1.0)]
            }
            4..=6 => de_boor_sections(p),
            _ => seed_sections(p),
        };
        if let Some(last) = out.last_mut() {
            *last = last.ending_at(p[n - 1]);
        }
        out
    }

    /// The curve as a polyline within `tolerance` of the true curve. An open curve starts on
    /// the first control point and ends on the last; a closed one ends on its own first point
    /// (repeated, so draw it as an open polyline).
    ///
    /// # Tolerance
    /// Every section `C(u)` is halved until each piece `[a, b]` satisfies
    /// `(b − a)²/8 · max(|C''(a)|, |C''(b)|) ≤ tolerance`. Along a piece the curve's distance
    /// from its chord is at most `(b − a)²/8 · max|C''|`, and `C''` of a cubic is linear so its
    /// norm peaks at an end: every curve point is within `tolerance` of the polyline and every
    /// polyline point within `tolerance` of the curve. The halving depth is limited to 20
    /// levels per section; a tolerance that would need more is an error, never a silent miss.
    ///
    /// # Errors
    /// [`Error::Invalid`](crate::Error::Invalid) for a tolerance that is not positive and finite,
    /// or so fine that the depth limit or [`MAX_POINTS`](super::MAX_POINTS) would be exceeded.
    pub fn flatten(&self, tolerance: f64) -> Result<Vec<P>> {
        super::check_tolerance(tolerance)?;
        let sections = self.sections();
        let start = match (
            self.control.closed,
            sections.first(),
            self.control.points.first(),
        ) {
            (true, Some(s), _) => s.eval(0.0),
            (_, _, Some(p)) => *p,
            (_, _, None) => return Ok(Vec::new()),
        };
        let mut out = vec![start];
        flatten_sections(&sections, tolerance, &mut out)?;
        Ok(out)
    }
}

/// The seed's sections for `n ≥ 7` control points (table in the module docs).
fn seed_sections<P: CurvePoint>(p: &[P]) -> Vec<Section<P>> {
    let n = p.len();
    let first_r = mirrored(&FIRST);
    let second_r = mirrored(&SECOND);
    (1..=n - 3)
        .map(|s| {
            let basis = match s {
                1 => &FIRST,
                2 => &SECOND,
                _ if s == n - 3 => &first_r,
                _ if s == n - 4 => &second_r,
                _ => &UNIFORM,
            };
            let w = [p[s - 1], p[s], p[s + 1], p[s + 2]];
            Section::blend(w, basis, 0.0, 1.0)
        })
        .collect()
}

/// The sections of the clamped uniform cubic B-spline by de Boor's algorithm (any `n ≥ 4`),
/// converted to power form from four samples per section.
fn de_boor_sections<P: CurvePoint>(p: &[P]) -> Vec<Section<P>> {
    let n = p.len();
    let m = (n - 3) as f64;
    let knot = |i: usize| ((i as f64) - 3.0).clamp(0.0, m);
    (3..n)
        .map(|j| {
            let t0 = knot(j);
            let f = [0.0, 1.0, 2.0, 3.0].map(|k| de_boor(p, &knot, j, t0 + k / 3.0));
            // Newton forward differences at step 1/3, then powers of s = 3u.
            let d1 = f[1] - f[0];
            let d2 = f[2] - f[1] * 2.0 + f[0];
            let d3 = f[3] - f[2] * 3.0 + f[1] * 3.0 - f[0];
            let c = [
                f[0],
                (d1 - d2 * 0.5 + d3 * (1.0 / 3.0)) * 3.0,
                (d2 * 0.5 - d3 * 0.5) * 9.0,
                d3 * (27.0 / 6.0),
            ];
            Section {
                c,
                u0: 0.0,
                u1: 1.0,
                end: None,
            }
        })
        .collect()
}

/// de Boor's algorithm, degree 3, knot span `j`.
fn de_boor<P: CurvePoint>(p: &[P], knot: &impl Fn(usize) -> f64, j: usize, t: f64) -> P {
    let mut d = [p[j - 3], p[j - 2], p[j - 1], p[j]];
    for r in 1..=3 {
        for i in (r..=3).rev() {
            let lo = knot(i + j - 3);
            let hi = knot(i + 1 + j - r);
            let alpha = if hi > lo { (t - lo) / (hi - lo) } else { 0.0 };
            d[i] = d[i - 1] * (1.0 - alpha) + d[i] * alpha;
        }
    }
    d[3]
}

/// A copy of `points` in which `points[index]` appears `times` times in a row (2: a sharper
/// corner closer to the point; 3: the curve passes through it). `times = 0` removes the point;
/// an `index` out of range returns an unchanged copy.
pub fn repeat_point<P: Copy>(points: &[P], index: usize, times: usize) -> Vec<P> {
    let mut out = Vec::with_capacity(points.len() + times);
    for (i, p) in points.iter().enumerate() {
        let k = if i == index { times } else { 1 };
        out.extend(std::iter::repeat_n(*p, k));
    }
    out
}

/// The open B-spline of `points`, flattened within `tolerance`.
///
/// # Errors
/// As [`BSpline::flatten`], and for non-finite points.
pub fn bspline<P: CurvePoint>(points: &[P], tolerance: f64) -> Result<Vec<P>> {
    BSpline::open(points.to_vec())?.flatten(tolerance)
}

/// The closed B-spline polygon of `points`, flattened within `tolerance`; the first point is
/// repeated at the end.
///
/// # Errors
/// As [`BSpline::flatten`], and for non-finite points.
pub fn bspline_closed<P: CurvePoint>(points: &[P], tolerance: f64) -> Result<Vec<P>> {
    BSpline::closed(points.to_vec())?.flatten(tolerance)
}

#[cfg(test)]
mod tests;
