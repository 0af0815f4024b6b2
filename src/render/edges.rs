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
/// No hash map: the faces' sides are bucketed by their lower vertex (a counting sort, reading the
/// faces twice rather than keeping a list of sides), each small bucket is sorted into edges that
/// remember their first side, and the edges are then put in order of that side by one parallel
/// sort (`E log E` for `E` edges; the rest is linear). Nothing depends on the thread count.
pub fn mesh_edges(mesh: &Mesh) -> Vec<MeshEdge> {
    let canonical = mesh.canonical_vertices();
    let vertex_count = mesh.vertices().len();
    // Side `k` of `face` as (lower, upper) canonical vertex, or `None` when its ends coincide.
    let side = |face: &[u32], k: usize| {
        let (a, b) = (
            canonical[face[k] as usize],
            canonical[face[(k + 1) % face.len()] as usize],
        );
        (a != b).then(|| (a.min(b), a.max(b)))
    };
    let mut start = vec![0u32; vertex_count + 1];
    for face in mesh.faces().iter() {
        for k in 0..face.len() {
            if let Some((lo, _)) = side(face, k) {
                start[lo as usize + 1] += 1;
            }
        }
    }
    for v in 0..vertex_count {
        start[v + 1] += start[v];
    }
    // Bucket entries, in side order within a bucket: (upper vertex, side number, face).
    let mut bucket = vec![(0u32, 0u32, 0u32); start[vertex_count] as usize];
    let mut fill = start[..vertex_count].to_vec();
    let mut seq = 0u32;
    for (f, face) in mesh.faces().iter().enumerate() {
        for k in 0..face.len() {
            if let Some((lo, hi)) = side(face, k) {
                let slot = &mut fill[lo as usize];
                bucket[*slot as usize] = (hi, seq, f as u32);
                *slot += 1;
                seq += 1;
            }
        }
    }
    drop((fill, canonical));
    // Each edge with the number of its first side. A closed surface has half as many edges as
    // sides (a guess, not a bound).
    let mut edges: Vec<(u32, MeshEdge)> = Vec::with_capacity(bucket.len() / 2 + 1);
    for v in 0..vertex_count {
        let group = &mut bucket[start[v] as usize..start[v + 1] as usize];
        group.sort_unstable();
        for &(b, seq, face) in group.iter() {
            match edges.last_mut() {
                Some((_, e)) if e.a == v as u32 && e.b == b => {
                    if e.faces[e.face_count.min(2) as usize - 1] != face {
                        if e.face_count < 2 {
                            e.faces[1] = face;
                        }
                        e.face_count += 1;
                    }
                }
                _ => edges.push((
                    seq,
                    MeshEdge {
                        a: v as u32,
                        b,
                        faces: [face, NO_FACE],
                        face_count: 1,
                    },
                )),
            }
        }
    }
    drop((bucket, start));
    // In order of their first side (every side belongs to one edge: the keys are distinct).
    edges.par_sort_unstable_by_key(|(seq, _)| *seq);
    edges.into_iter().map(|(_, e)| e).collect()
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
    let normals: Vec<_> = (0..mesh.faces().len())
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
