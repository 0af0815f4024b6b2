//! Exact clipping to an axis-aligned box (Liang–Barsky for segments and polylines,
//! Sutherland–Hodgman for polygons), in 2D and 3D: the one clipper of the crate.
//!
//! Used to clip plot lines to their frame, drawings to a plotter's device range and to the
//! raster, perspective edges to the field of view, and surfaces to a z-range (a box whose x and y
//! sides are infinite, see [`ClipBox::slab_z`]).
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

use super::CurvePoint;
use crate::error::{Error, Result};
use crate::geom::{Point2, Point3};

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

    /// The parameter interval `(t0, t1)`, `0 ≤ t0 ≤ t1 ≤ 1`, of the part of `a + t (b − a)`
    /// inside the box, or `None` when nothing (or only one point of a proper segment) is inside.
    pub fn params(&self, a: P, b: P) -> Option<(f64, f64)> {
        self.clip_with_params(a, b).map(|(_, t0, t1)| (t0, t1))
    }

    /// Liang–Barsky: the visible parameter interval and its exact end points.
    fn clip(&self, a: P, b: P) -> Option<Piece<P>> {
        self.clip_with_params(a, b).map(|(piece, _, _)| piece)
    }

    fn clip_with_params(&self, a: P, b: P) -> Option<(Piece<P>, f64, f64)> {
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
        let piece = Piece {
            p: at(t0, enter, a),
            q: at(t1, exit, b),
            starts_at_a: enter.is_none(),
            ends_at_b: exit.is_none(),
        };
        Some((piece, t0, t1))
    }

    /// Sutherland–Hodgman: the part of the closed polygon `points` inside the box (the box is
    /// convex, so one polygon or nothing). A point cut on a side has that coordinate set exactly
    /// to the side's value; consecutive repeated points are dropped. Fewer than three points
    /// come back when nothing with area is left.
    pub fn clip_polygon(&self, points: &[P]) -> Vec<P> {
        let mut poly = points.to_vec();
        for axis in 0..P::DIM {
            for (bound, keep_below) in [(self.min.coord(axis), false), (self.max.coord(axis), true)]
            {
                if !bound.is_finite() || poly.is_empty() {
                    continue;
                }
                let inside = |p: &P| {
                    if keep_below {
                        p.coord(axis) <= bound
                    } else {
                        p.coord(axis) >= bound
                    }
                };
                let mut out = Vec::with_capacity(poly.len() + 2);
                for (k, &a) in poly.iter().enumerate() {
                    let b = poly[(k + 1) % poly.len()];
                    if inside(&a) {
                        out.push(a);
                    }
                    if inside(&a) != inside(&b) {
                        let t = (bound - a.coord(axis)) / (b.coord(axis) - a.coord(axis));
                        let mut cut = a + (b - a) * t;
                        cut.set_coord(axis, bound);
                        out.push(cut);
                    }
                }
                poly = out;
            }
        }
        poly.dedup();
        while poly.len() > 1 && poly.first() == poly.last() {
            poly.pop();
        }
        poly
    }
}

impl ClipBox<Point3> {
    /// The slab `lo ≤ z ≤ hi`, unbounded in x and y (a surface's z range).
    pub fn slab_z(lo: f64, hi: f64) -> Self {
        Self {
            min: Point3::new(f64::NEG_INFINITY, f64::NEG_INFINITY, lo.min(hi)),
            max: Point3::new(f64::INFINITY, f64::INFINITY, lo.max(hi)),
        }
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
mod tests;
