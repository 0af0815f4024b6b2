//! Which mesh edges are drawn: all polygon edges, or the feature edges of a smooth mesh.

use crate::hidden::triangulate::newell_normal;
use crate::model::Mesh;
use crate::scene::EdgeSelection;
use std::collections::HashMap;

/// A polygon edge with the faces that share it (local face indices).
#[derive(Debug, Clone, PartialEq)]
pub struct MeshEdge {
    /// First vertex (index into the mesh).
    pub a: u32,
    /// Second vertex.
    pub b: u32,
    /// Faces having this edge, in face order.
    pub faces: Vec<u32>,
}

/// Every polygon edge once, with its faces, in order of first appearance. Vertices at the same
/// position count as one (duplicated vertices neither double an edge nor break adjacency).
pub fn mesh_edges(mesh: &Mesh) -> Vec<MeshEdge> {
    let canonical = mesh.canonical_vertices();
    let mut index: HashMap<(u32, u32), usize> = HashMap::new();
    let mut edges: Vec<MeshEdge> = Vec::new();
    for (f, face) in mesh.faces.iter().enumerate() {
        for k in 0..face.len() {
            let (a, b) = (
                canonical[face[k] as usize],
                canonical[face[(k + 1) % face.len()] as usize],
            );
            if a == b {
                continue;
            }
            let key = (a.min(b), a.max(b));
            let slot = *index.entry(key).or_insert_with(|| {
                edges.push(MeshEdge {
                    a: key.0,
                    b: key.1,
                    faces: Vec::new(),
                });
                edges.len() - 1
            });
            let faces = &mut edges[slot].faces;
            if faces.last() != Some(&(f as u32)) {
                faces.push(f as u32);
            }
        }
    }
    edges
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
        .filter(|e| match e.faces.as_slice() {
            [f1, f2] => {
                let (f1, f2) = (*f1 as usize, *f2 as usize);
                let silhouette = front[f1] != front[f2];
                let crease = normals[f1].dot(normals[f2]) < cos_limit;
                silhouette || crease
            }
            _ => true, // boundary (one face) or non-manifold (three or more)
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
        assert!(features.iter().all(|e| e.faces.len() == 2));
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
