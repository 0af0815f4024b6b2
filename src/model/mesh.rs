//! The polygon mesh.

use crate::error::{Error, Result};
use crate::geom::{Point3, Transform3, Vector3};
use std::collections::HashMap;

/// The order in which a face's vertices run when the face is seen from outside.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Winding {
    /// The seed's convention: outer faces are drawn clockwise seen from outside.
    #[default]
    Clockwise,
    /// OBJ, STL and most modelling tools: counter-clockwise seen from outside.
    CounterClockwise,
}

/// Vertices and polygon faces (1 face = a list of vertex indices, at least three).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Mesh {
    /// Vertex positions.
    pub vertices: Vec<Point3>,
    /// Faces as indices into `vertices`.
    pub faces: Vec<Vec<u32>>,
    /// Winding of the faces seen from outside.
    pub winding: Winding,
}

impl Mesh {
    /// A mesh, checking indices, face sizes and coordinates.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a non-finite vertex, an index out of range or a face with fewer
    /// than three distinct vertices.
    pub fn new(vertices: Vec<Point3>, faces: Vec<Vec<u32>>, winding: Winding) -> Result<Self> {
        if let Some(i) = vertices.iter().position(|v| !v.is_finite()) {
            return Err(Error::invalid(
                "mesh",
                format!("vertex {} is not finite", i + 1),
            ));
        }
        for (f, face) in faces.iter().enumerate() {
            if let Some(&bad) = face.iter().find(|&&i| i as usize >= vertices.len()) {
                return Err(Error::invalid(
                    "mesh",
                    format!(
                        "face {} uses vertex {} but there are {} vertices",
                        f + 1,
                        bad + 1,
                        vertices.len()
                    ),
                ));
            }
            if distinct_count(face) < 3 {
                return Err(Error::invalid(
                    "mesh",
                    format!("face {} has fewer than 3 distinct vertices", f + 1),
                ));
            }
        }
        Ok(Self {
            vertices,
            faces,
            winding,
        })
    }

    /// The axis-aligned bounding box, or `None` for a mesh without vertices.
    pub fn bounds(&self) -> Option<(Point3, Point3)> {
        let first = *self.vertices.first()?;
        Some(
            self.vertices
                .iter()
                .fold((first, first), |(lo, hi), v| (lo.min(*v), hi.max(*v))),
        )
    }

    /// A copy with every vertex moved by `t`. A transform with negative determinant (a
    /// reflection) flips the winding.
    pub fn transformed(&self, t: &Transform3) -> Mesh {
        let flips = t.matrix.determinant() < 0.0;
        let winding = match (self.winding, flips) {
            (w, false) => w,
            (Winding::Clockwise, true) => Winding::CounterClockwise,
            (Winding::CounterClockwise, true) => Winding::Clockwise,
        };
        Mesh {
            vertices: self.vertices.iter().map(|v| t.apply(*v)).collect(),
            faces: self.faces.clone(),
            winding,
        }
    }

    /// The undirected edges of all faces, each once (an edge shared by two faces appears once),
    /// as `(a, b)` with `a < b`, in order of first appearance. Vertices at the same position are
    /// treated as one, so duplicated vertices do not double an edge.
    pub fn edges(&self) -> Vec<(u32, u32)> {
        let canonical = self.canonical_vertices();
        let mut seen = HashMap::new();
        let mut edges = Vec::new();
        for face in &self.faces {
            for k in 0..face.len() {
                let (a, b) = (
                    canonical[face[k] as usize],
                    canonical[face[(k + 1) % face.len()] as usize],
                );
                if a == b {
                    continue;
                }
                let key = (a.min(b), a.max(b));
                if seen.insert(key, ()).is_none() {
                    edges.push(key);
                }
            }
        }
        edges
    }

    /// For each vertex, the index of the first vertex at exactly the same position.
    pub fn canonical_vertices(&self) -> Vec<u32> {
        let mut first: HashMap<[u64; 3], u32> = HashMap::with_capacity(self.vertices.len());
        self.vertices
            .iter()
            .enumerate()
            .map(|(i, v)| {
                let key = [v.x, v.y, v.z].map(|c| (c + 0.0).to_bits());
                *first.entry(key).or_insert(i as u32)
            })
            .collect()
    }

    /// The (unnormalised) outward normal of face `f` by Newell's method, following the winding:
    /// it points out of the solid for a consistently oriented closed mesh.
    pub fn face_normal(&self, f: usize) -> Vector3 {
        let face = &self.faces[f];
        let mut n = Vector3::ZERO;
        for k in 0..face.len() {
            let a = self.vertices[face[k] as usize];
            let b = self.vertices[face[(k + 1) % face.len()] as usize];
            n += Vector3::new(
                (a.y - b.y) * (a.z + b.z),
                (a.z - b.z) * (a.x + b.x),
                (a.x - b.x) * (a.y + b.y),
            );
        }
        // Newell's normal points toward the side from which the face runs counter-clockwise.
        match self.winding {
            Winding::CounterClockwise => n,
            Winding::Clockwise => -n,
        }
    }
}

fn distinct_count(face: &[u32]) -> usize {
    let mut v = face.to_vec();
    v.sort_unstable();
    v.dedup();
    v.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Mesh {
        let v = vec![
            Point3::ZERO,
            Point3::X,
            Point3::new(1.0, 1.0, 0.0),
            Point3::Y,
        ];
        Mesh::new(v, vec![vec![0, 1, 2, 3]], Winding::CounterClockwise).unwrap()
    }

    #[test]
    fn edges_are_unique_and_ordered() {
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
        assert_eq!(m.edges(), vec![(0, 1), (1, 2), (0, 2), (2, 3), (0, 3)]);
    }

    #[test]
    fn duplicate_vertices_do_not_double_edges() {
        let v = vec![
            Point3::ZERO,
            Point3::X,
            Point3::Y,
            Point3::ZERO,
            Point3::X,
            Point3::new(1.0, -1.0, 0.0),
        ];
        let m = Mesh::new(
            v,
            vec![vec![0, 1, 2], vec![4, 3, 5]],
            Winding::CounterClockwise,
        )
        .unwrap();
        assert_eq!(m.edges().len(), 5, "the shared side 0–1 / 3–4 appears once");
    }

    #[test]
    fn normals_follow_the_winding() {
        let mut m = square();
        assert!(m.face_normal(0).z > 0.0);
        m.winding = Winding::Clockwise;
        assert!(m.face_normal(0).z < 0.0);
        let mirrored = m.transformed(&Transform3::scale(1.0, 1.0, -1.0));
        assert_eq!(mirrored.winding, Winding::CounterClockwise);
    }

    #[test]
    fn bad_meshes_are_refused() {
        assert!(Mesh::new(vec![Point3::ZERO], vec![vec![0, 0, 1]], Winding::Clockwise).is_err());
        let v = vec![Point3::ZERO, Point3::X, Point3::Y];
        assert!(Mesh::new(v.clone(), vec![vec![0, 1, 1]], Winding::Clockwise).is_err());
        assert!(Mesh::new(
            vec![Point3::new(f64::NAN, 0.0, 0.0)],
            vec![],
            Winding::Clockwise
        )
        .is_err());
        assert!(Mesh::new(v, vec![vec![0, 1, 2]], Winding::Clockwise).is_ok());
    }
}
