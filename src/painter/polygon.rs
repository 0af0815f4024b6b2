//! [`ScreenPolygon`]: a planar polygon in (normalised) screen space that remembers which of its
//! sides are parts of the original face's edges, and its split by a plane.
//!
//! Splitting follows Sutherland–Hodgman against the two half-spaces of a plane. Every output
//! side that runs along an input side inherits that side's "original" flag; the new sides that
//! run along the cutting plane are marked not original, so the painter never outlines a cut.
//! For a concave polygon the pieces may contain zero-area bridges along the cut; they fill
//! nothing and, being cut sides, are never stroked.

use crate::geom::{Point3, Vector3};

/// A polygon in screen space `(x, y, depth)`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScreenPolygon {
    /// Vertices.
    pub points: Vec<Point3>,
    /// `original[k]`: whether the side from `points[k]` to `points[k + 1]` (cyclically) is part
    /// of an edge of the source face (drawn as outline), rather than a cut or a diagonal.
    pub original: Vec<bool>,
    /// Index of the source face in the painter's face table.
    pub face: u32,
}

/// A plane `normal · p = offset` (normal not necessarily unit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SplitPlane {
    /// Normal.
    pub normal: Vector3,
    /// Offset.
    pub offset: f64,
}

impl SplitPlane {
    /// Signed value of `p` (positive on the side the normal points to).
    pub fn eval(&self, p: Point3) -> f64 {
        self.normal.dot(p) - self.offset
    }
}

/// Where a polygon lies with respect to a plane.
#[derive(Debug, Clone, PartialEq)]
pub enum Side {
    /// In the plane (within the tolerance).
    Coplanar,
    /// Entirely on the positive side (touching allowed).
    Front,
    /// Entirely on the negative side (touching allowed).
    Back,
    /// Crossing: the two pieces `(front, back)`.
    Split(ScreenPolygon, ScreenPolygon),
}

impl ScreenPolygon {
    /// A polygon whose sides are all original.
    pub fn new(points: Vec<Point3>, face: u32) -> Self {
        let original = vec![true; points.len()];
        Self {
            points,
            original,
            face,
        }
    }

    /// Whether no side was cut (the outline of the polygon is the outline of the face).
    pub fn is_whole(&self) -> bool {
        self.original.iter().all(|&o| o)
    }

    /// The plane through the polygon by Newell's method (unit normal), or `None` when the
    /// polygon has no area (all points on a line).
    pub fn plane(&self) -> Option<SplitPlane> {
        let n = self.points.len();
        let centroid = self.points.iter().fold(Point3::ZERO, |a, p| a + *p) / n as f64;
        let normal = crate::geom::newell_normal(self.points.iter().copied());
        let len = normal.length();
        let diameter = self
            .points
            .iter()
            .map(|p| (*p - centroid).length())
            .fold(0.0, f64::max);
        if len.is_nan() || len <= 1e-12 * diameter * diameter {
            return None;
        }
        let normal = normal / len;
        Some(SplitPlane {
            normal,
            offset: normal.dot(centroid),
        })
    }

    /// Classifies (and if needed splits) the polygon against `plane`; points within `eps` of
    /// the plane count as on it.
    pub fn classify(&self, plane: &SplitPlane, eps: f64) -> Side {
        let sides: Vec<i8> = self
            .points
            .iter()
            .map(|p| {
                let s = plane.eval(*p);
                if s > eps {
                    1
                } else if s < -eps {
                    -1
                } else {
                    0
                }
            })
            .collect();
        let front = sides.iter().any(|&s| s > 0);
        let back = sides.iter().any(|&s| s < 0);
        match (front, back) {
            (false, false) => Side::Coplanar,
            (true, false) => Side::Front,
            (false, true) => Side::Back,
            (true, true) => {
                let f = self.half(plane, &sides, 1);
                let b = self.half(plane, &sides, -1);
                match (f, b) {
                    (Some(f), Some(b)) => Side::Split(f, b),
                    // A sliver thinner than the tolerance on one side: keep it whole.
                    (Some(_), None) => Side::Front,
                    (None, _) => Side::Back,
                }
            }
        }
    }

    /// The part on side `keep` (1 or -1) of the plane.
    fn half(&self, plane: &SplitPlane, sides: &[i8], keep: i8) -> Option<ScreenPolygon> {
        let n = self.points.len();
        let mut points = Vec::with_capacity(n + 2);
        let mut original = Vec::with_capacity(n + 2);
        for k in 0..n {
            let j = (k + 1) % n;
            let (a, b) = (self.points[k], self.points[j]);
            let (sa, sb) = (sides[k] * keep, sides[j] * keep);
            let flag = self.original[k];
            if sa >= 0 {
                // The side a→b continues inside unless it leaves from a point on the plane.
                let along = sb >= 0 || sa > 0;
                points.push(a);
                original.push(along && flag);
            }
            if sa * sb < 0 {
                let (va, vb) = (plane.eval(a), plane.eval(b));
                let cut = a + (b - a) * (va / (va - vb));
                points.push(cut);
                // Entering: the rest of a→b is kept; leaving: the next side runs along the cut.
                original.push(sa < 0 && flag);
            }
        }
        dedupe(&mut points, &mut original);
        (points.len() >= 3).then_some(ScreenPolygon {
            points,
            original,
            face: self.face,
        })
    }
}

/// Removes consecutive repeated points (a cut through a vertex); the surviving point keeps the
/// flag of the side that leaves it.
fn dedupe(points: &mut Vec<Point3>, original: &mut Vec<bool>) {
    let mut k = 0;
    while points.len() > 1 && k < points.len() {
        let j = (k + 1) % points.len();
        if points[k] == points[j] {
            // Side k has zero length: drop point k, point j keeps its outgoing flag.
            points.remove(k);
            original.remove(k);
        } else {
            k += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> ScreenPolygon {
        ScreenPolygon::new(
            vec![
                Point3::new(0.0, 0.0, 1.0),
                Point3::new(2.0, 0.0, 1.0),
                Point3::new(2.0, 2.0, 1.0),
                Point3::new(0.0, 2.0, 1.0),
            ],
            7,
        )
    }

    fn x_plane(c: f64) -> SplitPlane {
        SplitPlane {
            normal: Vector3::X,
            offset: c,
        }
    }

    fn area(p: &ScreenPolygon) -> f64 {
        crate::geom::newell_normal(p.points.iter().copied()).length() / 2.0
    }

    #[test]
    fn a_cut_is_not_an_original_side() {
        let Side::Split(f, b) = square().classify(&x_plane(0.5), 1e-12) else {
            panic!("expected a split");
        };
        assert!((area(&f) - 3.0).abs() < 1e-12 && (area(&b) - 1.0).abs() < 1e-12);
        assert_eq!((f.face, b.face), (7, 7));
        // Exactly one side of each piece lies on x = 0.5, and it is the only non-original one.
        for piece in [&f, &b] {
            let n = piece.points.len();
            assert_eq!(n, 4);
            for k in 0..n {
                let (p, q) = (piece.points[k], piece.points[(k + 1) % n]);
                let on_cut = (p.x - 0.5).abs() < 1e-12 && (q.x - 0.5).abs() < 1e-12;
                assert_eq!(piece.original[k], !on_cut, "side {k} of {piece:?}");
            }
            assert!(!piece.is_whole());
        }
    }

    #[test]
    fn cut_through_vertices_and_touching() {
        // The diagonal plane x = y passes through two corners.
        let diag = SplitPlane {
            normal: Vector3::new(1.0, -1.0, 0.0).normalize(),
            offset: 0.0,
        };
        let Side::Split(f, b) = square().classify(&diag, 1e-12) else {
            panic!("expected a split");
        };
        for piece in [&f, &b] {
            assert_eq!(piece.points.len(), 3, "{piece:?}");
            assert_eq!(piece.original.iter().filter(|&&o| !o).count(), 1);
            assert!((area(piece) - 2.0).abs() < 1e-12);
        }
        assert_eq!(square().classify(&x_plane(2.0), 1e-12), Side::Back);
        assert_eq!(square().classify(&x_plane(-1.0), 1e-12), Side::Front);
        let depth = SplitPlane {
            normal: Vector3::Z,
            offset: 1.0,
        };
        assert_eq!(square().classify(&depth, 1e-12), Side::Coplanar);
    }

    #[test]
    fn planes_of_degenerate_polygons() {
        let line = ScreenPolygon::new(vec![Point3::ZERO, Point3::X, Point3::X * 2.0], 0);
        assert!(line.plane().is_none());
        let p = square().plane().unwrap();
        assert!((p.normal.z.abs() - 1.0).abs() < 1e-12);
        assert!((p.eval(Point3::new(5.0, 5.0, 1.0))).abs() < 1e-12);
    }
}
