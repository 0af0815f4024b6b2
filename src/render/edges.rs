//! Which mesh edges are drawn: all polygon edges, or the feature edges of a smooth mesh.

use crate::hidden::triangulate::newell_normal;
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
/// Built by a parallel sort of the faces' sides rather than a hash map (faster on a million
/// faces); the order does not depend on the thread count.
pub fn mesh_edges(mesh: &Mesh) -> Vec<MeshEdge> {
    let canonical = mesh.canonical_vertices();
    // (canonical key, sequence number, face); sorting by (key, sequence) groups each edge's
    // sides in face order.
    let mut sides: Vec<(u64, u32, u32)> = Vec::with_capacity(mesh.faces.iter().map(Vec::len).sum());
    for (f, face) in mesh.faces.iter().enumerate() {
        for k in 0..face.len() {
            let (a, b) = (
                canonical[face[k] as usize],
                canonical[face[(k + 1) % face.len()] as usize],
            );
            if a != b {
                let seq = sides.len() as u32;
                sides.push(((a.min(b) as u64) << 32 | a.max(b) as u64, seq, f as u32));
            }
        }
    }
    sides.par_sort_unstable_by_key(|&(key, seq, _)| (key, seq));
    let mut edges: Vec<(u32, MeshEdge)> = Vec::new();
    for &(key, seq, face) in &sides {
        match edges.last_mut() {
            Some((_, e)) if ((e.a as u64) << 32 | e.b as u64) == key => {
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
                    a: (key >> 32) as u32,
                    b: key as u32,
                    faces: [face, NO_FACE],
                    face_count: 1,
                },
            )),
        }
    }
    edges.par_sort_unstable_by_key(|(first, _)| *first);
    edges.into_iter().map(|(_, e)| e).collect()
}

/// The edges to draw under `selection`. `front[f]` tells whether face `f` faces the viewer
/// (for silhouettes).
pub fn select_edges(mesh: &Mesh, selection: EdgeSelection, front: &[bool]) -> Vec<MeshEdge> {
    let all = mesh_edges(mesh);
    let EdgeSelection::Features { crease_degrees } = selection else {
        return all;
    };
    let cos_limit = crease_degrees.to_radians().cos();
    let normals: Vec<_> = mesh
        .faces
        .iter()
        .map(|face| {
            let pts: Vec<_> = face.iter().map(|&i| mesh.vertices[i as usize]).collect();
            newell_normal(&pts).normalize_or_zero()
        })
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
        let v: Vec<Point3> = (0..8)
            .map(|i| Point3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
            .collect();
        let quads = [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ];
        let faces = quads
            .iter()
            .flat_map(|q| [vec![q[0], q[1], q[2]], vec![q[0], q[2], q[3]]])
            .collect();
        Mesh::new(v, faces, Winding::CounterClockwise).unwrap()
    }

    #[test]
    fn a_triangulated_cube_shows_its_twelve_edges() {
        let cube = triangle_cube();
        assert_eq!(mesh_edges(&cube).len(), 18, "12 edges + 6 diagonals");
        let front = vec![true; 12];
        let features = select_edges(&cube, EdgeSelection::FEATURES, &front);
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
            select_edges(&m, EdgeSelection::FEATURES, &[true, true]).len(),
            4
        );
        // ...unless one triangle faces away: then the diagonal is a silhouette.
        assert_eq!(
            select_edges(&m, EdgeSelection::FEATURES, &[true, false]).len(),
            5
        );
    }
}
