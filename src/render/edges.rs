//! Which mesh edges are drawn: all polygon edges, or the feature edges of a smooth mesh.

use crate::geom::newell_normal;
use crate::hidden::NO_FACE;
use crate::model::Mesh;
use crate::scene::EdgeSelection;
use rayon::prelude::*;

/// A polygon edge with the faces that share it (local face indices).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MeshEdge {
    /// First vertex (index into the mesh; the lower canonical index).
    pub a: u32,
    /// Second vertex.
    pub b: u32,
    /// The first two faces having this edge, in face order; [`NO_FACE`] where absent.
    pub faces: [u32; 2],
    /// How many faces have it: 1 on a boundary, 2 inside a manifold, more where non-manifold.
    pub face_count: u32,
}

/// Every polygon edge once, with its faces, in order of first appearance. Vertices at the same
/// position count as one (duplicated vertices neither double an edge nor break adjacency).
///
/// No hash map and no sort: the faces' sides are bucketed by their lower vertex (a counting
/// sort), each bucket in side order. A third read of the faces then meets every side again, in
/// order, at its place in its bucket: a side whose upper vertex no earlier entry of the bucket
/// has is its edge's first, and the edge (with its faces, from the later entries of the same
/// upper vertex) is written then — so the edges come out in order of first appearance. A bucket
/// holds a vertex's sides to its higher neighbours, about three. Linear time; nothing depends
/// on the thread count. (The edges were put in that order by a parallel sort before, which cost
/// more than all the rest.)
pub fn mesh_edges(mesh: &Mesh) -> Vec<MeshEdge> {
    let canonical = mesh.canonical_vertices();
    // A welded mesh has a vertex a position: its sides then need no look-up (three reads of
    // every side).
    if canonical.iter().enumerate().all(|(v, &c)| c as usize == v) {
        drop(canonical);
        edges_of(mesh, |v| v)
    } else {
        edges_of(mesh, |v| canonical[v as usize])
    }
}

/// Calls `visit(face, lower, upper)` for every side of every face in order, its ends counted as
/// `canonical(v)`; a side whose ends coincide is left out. All-triangle meshes are read three
/// indices at a time (no face slices, no wrap-around test a side).
fn each_side(mesh: &Mesh, canonical: &impl Fn(u32) -> u32, mut visit: impl FnMut(u32, u32, u32)) {
    let faces = mesh.faces();
    let mut side = |f: usize, a: u32, b: u32| {
        if a != b {
            visit(f as u32, a.min(b), a.max(b));
        }
    };
    // Every face has at least three vertices: three indices a face means triangles only.
    if faces.indices().len() == 3 * faces.len() {
        for (f, t) in faces.indices().chunks_exact(3).enumerate() {
            let (a, b, c) = (canonical(t[0]), canonical(t[1]), canonical(t[2]));
            side(f, a, b);
            side(f, b, c);
            side(f, c, a);
        }
        return;
    }
    for (f, face) in faces.iter().enumerate() {
        for (k, &v) in face.iter().enumerate() {
            let next = face[if k + 1 == face.len() { 0 } else { k + 1 }];
            side(f, canonical(v), canonical(next));
        }
    }
}

/// [`mesh_edges`] with vertex `v` counted as `canonical(v)`.
fn edges_of(mesh: &Mesh, canonical: impl Fn(u32) -> u32) -> Vec<MeshEdge> {
    let vertex_count = mesh.vertices().len();
    let mut start = vec![0u32; vertex_count + 1];
    each_side(mesh, &canonical, |_, lo, _| start[lo as usize + 1] += 1);
    for v in 0..vertex_count {
        start[v + 1] += start[v];
    }
    // Bucket entries, in side order within a bucket: (upper vertex, face).
    let mut bucket = vec![(0u32, 0u32); start[vertex_count] as usize];
    let mut fill = start[..vertex_count].to_vec();
    each_side(mesh, &canonical, |f, lo, hi| {
        let slot = &mut fill[lo as usize];
        bucket[*slot as usize] = (hi, f);
        *slot += 1;
    });
    fill.copy_from_slice(&start[..vertex_count]);
    // Room for the edges exactly (an open surface has more than half as many edges as sides,
    // and a guess of half grew the list to twice its size): a bucket holds one edge for each
    // upper vertex it names, counted at its first entry.
    let count = (0..vertex_count)
        .map(|v| {
            let entries = &bucket[start[v] as usize..start[v + 1] as usize];
            (0..entries.len())
                .filter(|&i| entries[..i].iter().all(|&(b, _)| b != entries[i].0))
                .count()
        })
        .sum();
    let mut edges = Vec::with_capacity(count);
    each_side(mesh, &canonical, |_, lo, hi| {
        let here = fill[lo as usize] as usize;
        fill[lo as usize] += 1;
        let entries = &bucket[start[lo as usize] as usize..start[lo as usize + 1] as usize];
        let at = here - start[lo as usize] as usize;
        if entries[..at].iter().any(|&(b, _)| b == hi) {
            return; // not the edge's first side
        }
        let mut edge = MeshEdge {
            a: lo,
            b: hi,
            faces: [entries[at].1, NO_FACE],
            face_count: 1,
        };
        for &(_, face) in entries[at + 1..].iter().filter(|&&(b, _)| b == hi) {
            if edge.faces[edge.face_count.min(2) as usize - 1] != face {
                if edge.face_count < 2 {
                    edge.faces[1] = face;
                }
                edge.face_count += 1;
            }
        }
        edges.push(edge);
    });
    edges
}

/// The edges to draw under `selection`. `front[f]` tells whether face `f` faces the viewer
/// (for silhouettes).
///
/// `all` is the mesh's [`mesh_edges`].
pub fn select_edges(
    mesh: &Mesh,
    all: Vec<MeshEdge>,
    selection: EdgeSelection,
    front: &[bool],
) -> Vec<MeshEdge> {
    let EdgeSelection::Features { crease_degrees } = selection else {
        return all;
    };
    let cos_limit = crease_degrees.to_radians().cos();
    // In parallel, in order (rayon's collect keeps the order of the items). The filter below is
    // cheap and, sequential, keeps the edges in their own allocation.
    let normals: Vec<_> = (0..mesh.faces().len())
        .into_par_iter()
        .map(|f| newell_normal(mesh.face_points(f)).normalize_or_zero())
        .collect();
    all.into_iter()
        .filter(|e| {
            if e.face_count != 2 {
                return true; // boundary (one face) or non-manifold (three or more)
            }
            let (f1, f2) = (e.faces[0] as usize, e.faces[1] as usize);
            let silhouette = front[f1] != front[f2];
            let crease = normals[f1].dot(normals[f2]) < cos_limit;
            silhouette || crease
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point3;
    use crate::model::Winding;

    /// A unit cube as 12 triangles (counter-clockwise from outside).
    fn triangle_cube() -> Mesh {
        let quads = crate::model::unit_cube();
        let faces: Vec<Vec<u32>> = quads
            .faces()
            .iter()
            .flat_map(|q| [vec![q[0], q[1], q[2]], vec![q[0], q[2], q[3]]])
            .collect();
        Mesh::new(quads.vertices().to_vec(), faces, Winding::CounterClockwise).unwrap()
    }

    #[test]
    fn a_triangulated_cube_shows_its_twelve_edges() {
        let cube = triangle_cube();
        assert_eq!(mesh_edges(&cube).len(), 18, "12 edges + 6 diagonals");
        let front = vec![true; 12];
        let features = select_edges(&cube, mesh_edges(&cube), EdgeSelection::FEATURES, &front);
        assert_eq!(
            features.len(),
            12,
            "diagonals of flat faces are not features"
        );
        assert!(features.iter().all(|e| e.face_count == 2));
        // Order of first appearance, faces in face order.
        let all = mesh_edges(&cube);
        assert_eq!(
            (all[0].a, all[0].b, all[0].faces),
            (0, 2, [0, 9]),
            "side 0–2 of face 0 and of face 9 (quad 0-4-6-2)"
        );
    }

    #[test]
    fn boundaries_and_silhouettes() {
        // Two coplanar triangles forming a square: 4 boundary edges, the diagonal is not drawn...
        let v = vec![
            Point3::ZERO,
            Point3::X,
            Point3::new(1.0, 1.0, 0.0),
            Point3::Y,
        ];
        let m = Mesh::new(
            v,
            vec![vec![0, 1, 2], vec![0, 2, 3]],
            Winding::CounterClockwise,
        )
        .unwrap();
        assert_eq!(
            select_edges(&m, mesh_edges(&m), EdgeSelection::FEATURES, &[true, true]).len(),
            4
        );
        // ...unless one triangle faces away: then the diagonal is a silhouette.
        assert_eq!(
            select_edges(&m, mesh_edges(&m), EdgeSelection::FEATURES, &[true, false]).len(),
            5
        );
    }
}
