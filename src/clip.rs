//! Exact clipping of segments and polylines to an axis-aligned box (Liang–Barsky) and to
//! convex sets of half-planes / half-spaces (Cyrus–Beck), in 2D and 3D.
//!
//! Used to clip plot lines to their frame, drawings to a plotter's device range, and surfaces
//! to a z-range (a slab, see [`HalfSpace::slab`]).
//!
//! # Conventions
//! - Regions are closed: a point on the boundary is inside, and a segment lying along an edge
//!   is kept whole.
//! - A segment that only touches the region at a single point is dropped (nothing visible);
//!   a degenerate input segment (`a == b`) is kept when its point is inside.
//! - **Exactness (boxes).** A piece's end on a box side has that coordinate set exactly to the
//!   side's value, the other coordinates are clamped into the box, and an end that was inside
//!   is the input point itself, bit for bit. Every output point therefore lies in the box and
//!   consecutive visible segments share their input vertex exactly.
//! - A polyline that leaves and re-enters comes back as several polylines, in input order.

use crate::curve::CurvePoint;
use crate::error::{Error, Result};
use crate::geom::Point2;

/// An axis-aligned box (a rectangle in 2D), `min ≤ p ≤ max` on every axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClipBox<P> {
    /// Lowest corner.
    pub min: P,
    /// Highest corner.
    pub max: P,
}

/// An axis-aligned rectangle.
pub type Rect = ClipBox<Point2>;

impl<P: CurvePoint> ClipBox<P> {
    /// The box spanned by two opposite corners, in any order.
    ///
    /// # Errors
    /// [`Error::Invalid`] if a coordinate is not finite.
    pub fn new(a: P, b: P) -> Result<Self> {
        if !a.is_finite() || !b.is_finite() {
            return Err(Error::invalid("clip box", "corners must be finite"));
        }
        let (mut min, mut max) = (a, b);
        for i in 0..P::DIM {
            let (x, y) = (a.coord(i), b.coord(i));
            min.set_coord(i, x.min(y));
            max.set_coord(i, x.max(y));
        }
        Ok(Self { min, max })
    }

    /// Whether `p` is inside or on the boundary.
    pub fn contains(&self, p: P) -> bool {
        (0..P::DIM).all(|i| p.coord(i) >= self.min.coord(i) && p.coord(i) <= self.max.coord(i))
    }

    /// Liang–Barsky: the visible parameter interval and its exact end points.
    fn clip(&self, a: P, b: P) -> Option<Piece<P>> {
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        let (mut enter, mut exit): (Snap, Snap) = (None, None);
        for i in 0..P::DIM {
            let (lo, hi, ai, d) = (
                self.min.coord(i),
                self.max.coord(i),
                a.coord(i),
                b.coord(i) - a.coord(i),
            );
            if d == 0.0 {
                if ai < lo || ai > hi {
                    return None;
                }
                continue;
            }
            let (near, far) = if d > 0.0 { (lo, hi) } else { (hi, lo) };
            let (tn, tf) = ((near - ai) / d, (far - ai) / d);
            if tn > t0 {
                t0 = tn;
                enter = Some((i, near));
            }
            if tf < t1 {
                t1 = tf;
                exit = Some((i, far));
            }
        }
        if t0 > t1 || (t0 == t1 && a != b) {
            return None;
        }
        let at = |t: f64, snap: Snap, exact: P| match snap {
            None => exact,
            Some((axis, value)) => {
                let mut p = a + (b - a) * t;
                for i in 0..P::DIM {
                    p.set_coord(i, p.coord(i).clamp(self.min.coord(i), self.max.coord(i)));
                }
                p.set_coord(axis, value);
                p
            }
        };
        Some(Piece {
            p: at(t0, enter, a),
            q: at(t1, exit, b),
            starts_at_a: enter.is_none(),
            ends_at_b: exit.is_none(),
        })
    }
}

/// The half-space `normal · p ≤ offset` (a half-plane in 2D).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfSpace<P> {
    /// Outward normal (need not be unit length).
    pub normal: P,
    /// Offset along the normal.
    pub offset: f64,
}

impl<P: CurvePoint> HalfSpace<P> {
    /// The points with `normal · p ≤ offset`.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a zero or non-finite normal or a non-finite offset.
    pub fn new(normal: P, offset: f64) -> Result<Self> {
        if !normal.is_finite() || normal == P::ZERO || !offset.is_finite() {
            return Err(Error::invalid(
                "half-space",
                "expected a finite non-zero normal and a finite offset",
            ));
        }
        Ok(Self { normal, offset })
    }

    /// The slab `lo ≤ normal · p ≤ hi` as two half-spaces (for example a z-range).
    ///
    /// # Errors
    /// As [`HalfSpace::new`], and when `lo > hi`.
    pub fn slab(normal: P, lo: f64, hi: f64) -> Result<[Self; 2]> {
        if lo > hi {
            return Err(Error::invalid("slab", format!("{lo} > {hi}")));
        }
        Ok([Self::new(normal * -1.0, -lo)?, Self::new(normal, hi)?])
    }

    /// Whether `p` is inside or on the boundary.
    pub fn contains(&self, p: P) -> bool {
        self.normal.dot(p) <= self.offset
    }
}

/// The axis and side value a clipped end lies on (`None`: the input end itself).
type Snap = Option<(usize, f64)>;

/// A visible piece of one segment.
struct Piece<P> {
    p: P,
    q: P,
    starts_at_a: bool,
    ends_at_b: bool,
}

/// Cyrus–Beck against the intersection of `planes`.
fn clip_half_spaces<P: CurvePoint>(a: P, b: P, planes: &[HalfSpace<P>]) -> Option<Piece<P>> {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for h in planes {
        let (fa, fb) = (h.normal.dot(a) - h.offset, h.normal.dot(b) - h.offset);
        match (fa > 0.0, fb > 0.0) {
            (true, true) => return None,
            (false, false) => {}
            (true, false) => t0 = t0.max(fa / (fa - fb)),
            (false, true) => t1 = t1.min(fa / (fa - fb)),
        }
    }
    if t0 > t1 || (t0 == t1 && a != b) {
        return None;
    }
    Some(Piece {
        p: if t0 == 0.0 { a } else { a + (b - a) * t0 },
        q: if t1 == 1.0 { b } else { a + (b - a) * t1 },
        starts_at_a: t0 == 0.0,
        ends_at_b: t1 == 1.0,
    })
}

/// The visible part of the segment `a..b` inside `bounds`, if any.
pub fn clip_segment<P: CurvePoint>(a: P, b: P, bounds: &ClipBox<P>) -> Option<(P, P)> {
    bounds.clip(a, b).map(|c| (c.p, c.q))
}

/// The visible pieces of a polyline inside `bounds`, each with at least two points.
pub fn clip_polyline<P: CurvePoint>(points: &[P], bounds: &ClipBox<P>) -> Vec<Vec<P>> {
    assemble(points, |a, b| bounds.clip(a, b))
}

/// The visible pieces of a closed polyline (the last point joins the first): a piece running
/// through the first vertex is joined up rather than split there. A loop that is inside
/// throughout comes back as one polyline ending on its first point again.
pub fn clip_closed_polyline<P: CurvePoint>(points: &[P], bounds: &ClipBox<P>) -> Vec<Vec<P>> {
    assemble_closed(points, |a, b| bounds.clip(a, b))
}

/// The visible part of `a..b` inside every half-space of `planes`.
pub fn clip_segment_half_spaces<P: CurvePoint>(
    a: P,
    b: P,
    planes: &[HalfSpace<P>],
) -> Option<(P, P)> {
    clip_half_spaces(a, b, planes).map(|c| (c.p, c.q))
}

/// The visible pieces of a polyline inside every half-space of `planes` (a convex region).
pub fn clip_polyline_half_spaces<P: CurvePoint>(
    points: &[P],
    planes: &[HalfSpace<P>],
) -> Vec<Vec<P>> {
    assemble(points, |a, b| clip_half_spaces(a, b, planes))
}

fn assemble<P: CurvePoint>(points: &[P], clip: impl Fn(P, P) -> Option<Piece<P>>) -> Vec<Vec<P>> {
    let mut pieces = Vec::new();
    let mut current: Vec<P> = Vec::new();
    let flush = |current: &mut Vec<P>, pieces: &mut Vec<Vec<P>>| {
        if current.len() >= 2 {
            pieces.push(std::mem::take(current));
        } else {
            current.clear();
        }
    };
    for w in points.windows(2) {
        match clip(w[0], w[1]) {
            None => flush(&mut current, &mut pieces),
            Some(c) => {
                if !c.starts_at_a || current.is_empty() {
                    flush(&mut current, &mut pieces);
                    current.push(c.p);
                }
                current.push(c.q);
                if !c.ends_at_b {
                    flush(&mut current, &mut pieces);
                }
            }
        }
    }
    flush(&mut current, &mut pieces);
    pieces
}

fn assemble_closed<P: CurvePoint>(
    points: &[P],
    clip: impl Fn(P, P) -> Option<Piece<P>>,
) -> Vec<Vec<P>> {
    let Some(&first) = points.first() else {
        return Vec::new();
    };
    let mut ring = points.to_vec();
    if points.last() != Some(&first) {
        ring.push(first);
    }
    let mut pieces = assemble(&ring, &clip);
    let joined = pieces.len() >= 2
        && pieces.first().and_then(|p| p.first()) == Some(&first)
        && pieces.last().and_then(|p| p.last()) == Some(&first)
        && clip(ring[0], ring[1]).is_some_and(|c| c.starts_at_a);
    if joined {
        let head = pieces.remove(0);
        if let Some(tail) = pieces.last_mut() {
            tail.extend_from_slice(&head[1..]);
        }
    }
    pieces
}

#[cfg(test)]
#[path = "clip_tests.rs"]
mod tests;
