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

/// Positions read as `f32` (binary STL's), numbered in order of first appearance by exact
/// identity: what [`exact_map`] and the weld make of a vertex list, built one vertex at a time.
///
/// A reader that meets each corner once (three corners a triangle, each shared by about six
/// triangles) asks [`ExactIndex::index`] for every corner and gets the welded mesh directly,
/// without a list of every corner and its sort. `f32` to `f64` is exact and one to one, so two
/// corners are at the same position exactly when their `f32` bits agree (`-0` taken as `0`, as
/// [`key`] takes it). An open-addressing table (linear probing, at most three quarters full)
/// whose slots hold those bits beside the vertex number: 16 bytes a slot, and a look-up reads
/// one place in memory — the table — where comparing through the vertex list read two.
pub(crate) struct ExactIndex {
    /// The distinct positions, in order of first appearance (each as first met: a `-0` stays).
    vertices: Vec<Point3>,
    /// `[x, y, z, n]`: a position's bits and its vertex number + 1; `n = 0` is an empty slot.
    slots: Vec<[u32; 4]>,
    /// `slots.len() - 1` (a power of two less one).
    mask: usize,
}

impl ExactIndex {
    /// An empty index with room for about `expected` distinct positions before it grows.
    pub(crate) fn with_capacity(expected: usize) -> Self {
        let slots = (expected + expected / 3).max(16).next_power_of_two();
        Self {
            vertices: Vec::with_capacity(expected),
            slots: vec![[0; 4]; slots],
            mask: slots - 1,
        }
    }

    /// The numbers of `corners`, in order, as [`ExactIndex::index`] gives them one by one,
    /// into `numbers` (cleared first).
    ///
    /// The table is larger than the processor's caches, so a look-up mostly waits for memory;
    /// one by one, each wait comes after the last (the branch on what the last found is rarely
    /// guessed right). Every corner's slot is read first, in one pass without branches, so
    /// those reads overlap and the look-ups then find their slots in the cache.
    pub(crate) fn index_all(&mut self, corners: &[[f32; 3]], numbers: &mut Vec<u32>) {
        let warm = corners.iter().fold(0, |acc, &p| {
            acc ^ self.slots[slot_of(bits_of(p)) & self.mask][3]
        });
        std::hint::black_box(warm);
        numbers.clear();
        numbers.extend(corners.iter().map(|&p| self.index(p)));
    }

    /// The number of the position `p`: an earlier one's at exactly the same position, or a new
    /// one (the next number) when it is the first there.
    pub(crate) fn index(&mut self, p: [f32; 3]) -> u32 {
        let bits = bits_of(p);
        let mut slot = slot_of(bits) & self.mask;
        loop {
            let [x, y, z, n] = self.slots[slot];
            if n == 0 {
                break;
            }
            if [x, y, z] == bits {
                return n - 1;
            }
            slot = (slot + 1) & self.mask;
        }
        let n = self.vertices.len() as u32;
        self.vertices.push(p.map(f64::from).into());
        self.slots[slot] = [bits[0], bits[1], bits[2], n + 1];
        if 4 * self.vertices.len() > 3 * self.slots.len() {
            self.grow();
        }
        n
    }

    /// The distinct positions, in order of first appearance.
    pub(crate) fn into_vertices(self) -> Vec<Point3> {
        self.vertices
    }

    /// Twice the slots, every position placed again.
    fn grow(&mut self) {
        let old = std::mem::take(&mut self.slots);
        self.slots = vec![[0; 4]; 2 * old.len()];
        self.mask = self.slots.len() - 1;
        for entry in old.into_iter().filter(|e| e[3] != 0) {
            let mut slot = slot_of([entry[0], entry[1], entry[2]]) & self.mask;
            while self.slots[slot][3] != 0 {
                slot = (slot + 1) & self.mask;
            }
            self.slots[slot] = entry;
        }
    }
}

/// The bits of a position, `-0` taken as `0`.
fn bits_of(p: [f32; 3]) -> [u32; 3] {
    p.map(|c| (c + 0.0).to_bits())
}

/// A well-mixed hash of a position's bits (the finaliser of SplitMix64): nearby positions
/// spread over the table.
fn slot_of([x, y, z]: [u32; 3]) -> usize {
    let v = (u64::from(x) | u64::from(y) << 32) ^ u64::from(z).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    let v = (v ^ (v >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    let v = (v ^ (v >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    (v ^ (v >> 31)) as usize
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_exact_index_numbers_as_the_exact_map_does() {
        // A grid with every point met several times, -0 beside 0, across several growths.
        let corners: Vec<[f32; 3]> = (0..20_000u32)
            .map(|i| {
                let j = (i * 7919) % 3001;
                let x = (j % 37) as f32 - 18.0;
                let x = if x == 0.0 && i % 2 == 0 { -0.0 } else { x };
                [x, (j / 37) as f32 * 0.1, 0.5]
            })
            .collect();
        let points: Vec<Point3> = corners.iter().map(|c| c.map(f64::from).into()).collect();
        let map = exact_map(&points);
        let firsts: Vec<usize> = (0..map.len()).filter(|&i| map[i] as usize == i).collect();
        let mut index = ExactIndex::with_capacity(4);
        let numbers: Vec<u32> = corners.iter().map(|&c| index.index(c)).collect();
        let vertices = index.into_vertices();
        assert_eq!(vertices.len(), firsts.len());
        for (i, &n) in numbers.iter().enumerate() {
            let first = firsts[n as usize];
            assert_eq!(map[i] as usize, first, "corner {i}");
            let bits = |p: Point3| p.to_array().map(f64::to_bits);
            assert_eq!(
                bits(vertices[n as usize]),
                bits(points[first]),
                "as first met"
            );
        }
    }
}
