//! The visible parameter intervals of a list of edges, stored flat.
//!
//! A scene of 100k edges has about as many visible pieces; one vector per edge cost an
//! allocation each and three words of header, more than the pieces themselves. Here every
//! piece sits in one array and each edge keeps the range of its own.

use std::ops::Index;

/// For each edge, its visible intervals `(t0, t1)` in `[0, 1]` (`t` from 0 at the edge's start
/// to 1 at its end), in increasing order.
///
/// ```
/// use trazo::geom::Point3;
/// use trazo::hidden::{scene_tolerance, split_edges, ScreenEdge, ScreenTriangle, NO_FACE};
///
/// // A square in front (depth 0) hides the middle of an edge behind it (depth 1).
/// let p = |x: f64, y: f64| Point3::new(x, y, 0.0);
/// let square = [
///     ScreenTriangle { v: [p(1.0, -1.0), p(2.0, -1.0), p(2.0, 1.0)], face: 0 },
///     ScreenTriangle { v: [p(1.0, -1.0), p(2.0, 1.0), p(1.0, 1.0)], face: 0 },
/// ];
/// let edge = ScreenEdge {
///     a: Point3::new(0.0, 0.0, 1.0),
///     b: Point3::new(3.0, 0.0, 1.0),
///     faces: [NO_FACE; 2],
/// };
/// let tol = scene_tolerance(&[edge], &square);
/// let visible = split_edges(&[edge], &square, &tol);
/// assert_eq!(visible.len(), 1);
/// let pieces = visible.of(0);
/// assert_eq!(pieces.len(), 2);
/// assert!((pieces[0].1 - 1.0 / 3.0).abs() < 1e-12 && (pieces[1].0 - 2.0 / 3.0).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Intervals {
    /// Per edge, where its pieces lie in `pieces`.
    spans: Vec<(usize, usize)>,
    pieces: Vec<(f64, f64)>,
}

impl Intervals {
    /// No edges, with room for `edges` of them.
    pub fn with_capacity(edges: usize) -> Self {
        Self {
            spans: Vec::with_capacity(edges),
            pieces: Vec::with_capacity(edges),
        }
    }

    /// Number of edges.
    pub fn len(&self) -> usize {
        self.spans.len()
    }

    /// Whether there are no edges.
    pub fn is_empty(&self) -> bool {
        self.spans.is_empty()
    }

    /// The visible intervals of edge `edge`.
    ///
    /// # Panics
    /// When `edge` is not below [`Intervals::len`].
    pub fn of(&self, edge: usize) -> &[(f64, f64)] {
        let (start, end) = self.spans[edge];
        &self.pieces[start..end]
    }

    /// The edges' intervals, in edge order.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = &[(f64, f64)]> + '_ {
        self.spans.iter().map(|&(s, e)| &self.pieces[s..e])
    }

    /// Total number of visible pieces.
    pub fn piece_count(&self) -> usize {
        self.spans.iter().map(|(s, e)| e - s).sum()
    }

    /// Leaves edge `edge` with no visible piece.
    ///
    /// # Panics
    /// When `edge` is not below [`Intervals::len`].
    pub fn clear(&mut self, edge: usize) {
        let span = &mut self.spans[edge];
        span.1 = span.0;
    }

    /// Appends one edge with the given pieces.
    pub fn push(&mut self, pieces: &[(f64, f64)]) {
        let start = self.pieces.len();
        self.pieces.extend_from_slice(pieces);
        self.spans.push((start, self.pieces.len()));
    }

    /// Appends one edge whose pieces `fill` appends to the vector it is given.
    pub(crate) fn push_with(&mut self, fill: impl FnOnce(&mut Vec<(f64, f64)>)) {
        let start = self.pieces.len();
        fill(&mut self.pieces);
        self.spans.push((start, self.pieces.len()));
    }

    /// Appends the edges of `other`, in order.
    pub fn append(&mut self, other: &Intervals) {
        let shift = self.pieces.len();
        self.pieces.extend_from_slice(&other.pieces);
        self.spans
            .extend(other.spans.iter().map(|&(s, e)| (s + shift, e + shift)));
    }

    /// One vector per edge.
    pub fn to_vecs(&self) -> Vec<Vec<(f64, f64)>> {
        self.iter().map(<[_]>::to_vec).collect()
    }
}

impl Index<usize> for Intervals {
    type Output = [(f64, f64)];

    fn index(&self, edge: usize) -> &[(f64, f64)] {
        self.of(edge)
    }
}

impl From<Vec<Vec<(f64, f64)>>> for Intervals {
    fn from(per_edge: Vec<Vec<(f64, f64)>>) -> Self {
        let mut out = Intervals::with_capacity(per_edge.len());
        for pieces in &per_edge {
            out.push(pieces);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edges_keep_their_own_pieces() {
        let mut v = Intervals::default();
        v.push(&[(0.0, 0.5)]);
        let mut w = Intervals::default();
        w.push(&[(0.0, 0.1), (0.2, 1.0)]);
        w.push_with(|_| {});
        w.push_with(|out| out.push((0.0, 1.0)));
        v.append(&w);
        v.push(&[]);
        v.push(&[]);
        assert_eq!(v.len(), 6);
        assert_eq!(v.piece_count(), 4);
        assert_eq!(v.of(1), &[(0.0, 0.1), (0.2, 1.0)]);
        assert!(v[2].is_empty());
        assert_eq!(v[3], [(0.0, 1.0)]);
        v.clear(1);
        assert!(v.of(1).is_empty());
        assert_eq!(v.of(3), &[(0.0, 1.0)], "clearing one edge leaves the next");
        assert_eq!(
            v.to_vecs(),
            vec![
                vec![(0.0, 0.5)],
                vec![],
                vec![],
                vec![(0.0, 1.0)],
                vec![],
                vec![]
            ]
        );
        assert_eq!(Intervals::from(v.to_vecs()).to_vecs(), v.to_vecs());
    }
}
