//! Which vertices are the same: exact position keys and distinct counts, shared by the mesh
//! (its canonical vertices), the weld and the degeneracy test.

use crate::geom::Point3;
use rayon::prelude::*;

/// A position as a key that compares and hashes exactly: the bits of its coordinates, `-0`
/// taken as `0`.
pub(crate) fn key(p: Point3) -> [u64; 3] {
    [p.x, p.y, p.z].map(|c| (c + 0.0).to_bits())
}

/// For each vertex, the index of the first vertex at exactly the same position.
///
/// By sorting (position, index) pairs in parallel: equal positions end up side by side, the
/// first index first. The same map as a hash table's, three times faster than std's on the
/// 50k vertices of the benchmark height field, and the same for any thread count.
pub(crate) fn exact_map(vertices: &[Point3]) -> Vec<u32> {
    let mut keyed: Vec<([u64; 3], u32)> = vertices
        .par_iter()
        .enumerate()
        .map(|(i, v)| (key(*v), i as u32))
        .collect();
    keyed.par_sort_unstable();
    let mut map = vec![0u32; vertices.len()];
    for group in keyed.chunk_by(|a, b| a.0 == b.0) {
        let first = group[0].1;
        for &(_, i) in group {
            map[i as usize] = first;
        }
    }
    map
}

/// How many different values `items` holds: pairwise for a few (the triangles and quads of
/// every mesh, without an allocation), by sorting for more.
pub(crate) fn count_distinct<T: Ord + Copy>(items: &[T]) -> usize {
    if let [a, b, c] = *items {
        return if a == b && b == c {
            1
        } else if a == b || b == c || a == c {
            2
        } else {
            3
        };
    }
    if items.len() <= PAIRWISE_UP_TO {
        (0..items.len())
            .filter(|&k| !items[..k].contains(&items[k]))
            .count()
    } else {
        let mut v = items.to_vec();
        v.sort_unstable();
        v.dedup();
        v.len()
    }
}

/// Up to this many items are compared pairwise.
const PAIRWISE_UP_TO: usize = 8;
