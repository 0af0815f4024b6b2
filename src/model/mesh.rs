//! The polygon mesh.

use crate::error::{Error, Result};
use crate::geom::{newell_normal, Point3, Transform3, Vector3};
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

/// The faces of a mesh: each a list of vertex indices, stored flat (one allocation for all the
/// faces, not one per face).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Faces {
    indices: Vec<u32>,
    /// Face `f` is `indices[starts[f]..starts[f + 1]]`; one more entry than faces.
    starts: Vec<u32>,
}

impl Default for Faces {
    fn default() -> Self {
        Self::new()
    }
}

impl Faces {
    /// No faces.
    pub fn new() -> Self {
        Self {
            indices: Vec::new(),
            starts: vec![0],
        }
    }

    /// Room for `faces` faces of `indices` indices in all.
    pub fn with_capacity(faces: usize, indices: usize) -> Self {
        let mut starts = Vec::with_capacity(faces + 1);
        starts.push(0);
        Self {
            indices: Vec::with_capacity(indices),
            starts,
        }
    }

    /// Appends a face.
    ///
    /// # Panics
    /// When the total number of indices passes `u32::MAX`.
    pub fn push(&mut self, face: &[u32]) {
        self.indices.extend_from_slice(face);
        let end = u32::try_from(self.indices.len()).expect("fewer than 2^32 face indices");
        self.starts.push(end);
    }

    /// Appends every face of `other`, in order.
    ///
    /// # Panics
    /// When the total number of indices passes `u32::MAX`.
    pub fn extend(&mut self, other: &Faces) {
        let base = u32::try_from(self.indices.len()).expect("fewer than 2^32 face indices");
        u32::try_from(self.indices.len() + other.indices.len())
            .expect("fewer than 2^32 face indices");
        self.indices.extend_from_slice(&other.indices);
        self.starts
            .extend(other.starts.iter().skip(1).map(|&end| base + end));
    }

    /// How many faces.
    pub fn len(&self) -> usize {
        self.starts.len() - 1
    }

    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Face `f`'s vertex indices, or `None` past the end.
    pub fn get(&self, f: usize) -> Option<&[u32]> {
        let (a, b) = (*self.starts.get(f)?, *self.starts.get(f + 1)?);
        Some(&self.indices[a as usize..b as usize])
    }

    /// Every face in order.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = &[u32]> + Clone + '_ {
        self.starts
            .windows(2)
            .map(|w| &self.indices[w[0] as usize..w[1] as usize])
    }

    /// Every vertex index of every face, face after face.
    pub fn indices(&self) -> &[u32] {
        &self.indices
    }

    /// The faces as nested lists.
    pub fn to_nested(&self) -> Vec<Vec<u32>> {
        self.iter().map(<[u32]>::to_vec).collect()
    }
}

impl std::ops::Index<usize> for Faces {
    type Output = [u32];

    fn index(&self, f: usize) -> &[u32] {
        let (a, b) = (self.starts[f], self.starts[f + 1]);
        &self.indices[a as usize..b as usize]
    }
}

impl<'a> IntoIterator for &'a Faces {
    type Item = &'a [u32];
    type IntoIter = Box<dyn ExactSizeIterator<Item = &'a [u32]> + 'a>;

    fn into_iter(self) -> Self::IntoIter {
        Box::new(self.iter())
    }
}

impl FromIterator<Vec<u32>> for Faces {
    fn from_iter<I: IntoIterator<Item = Vec<u32>>>(iter: I) -> Self {
        let mut faces = Faces::new();
        iter.into_iter().for_each(|f| faces.push(&f));
        faces
    }
}

impl From<Vec<Vec<u32>>> for Faces {
    fn from(nested: Vec<Vec<u32>>) -> Self {
        let total = nested.iter().map(Vec::len).sum();
        let mut faces = Faces::with_capacity(nested.len(), total);
        nested.iter().for_each(|f| faces.push(f));
        faces
    }
}

/// Vertices and polygon faces (a face is a list of vertex indices with at least three distinct
/// vertices). The fields are private: every mesh has passed [`Mesh::new`]'s checks, so an index
/// is always in range and every coordinate finite.
#[derive(Debug, Clone, Default)]
pub struct Mesh {
    vertices: Vec<Point3>,
    faces: Faces,
    winding: Winding,
    dropped: Dropped,
    /// Known to have every vertex at a position of its own (its reader welded it exactly), so
    /// that [`Mesh::canonical_vertices`] is the identity without a look at the positions. A
    /// cache of a fact about the vertices, not part of the mesh's value: it is not compared.
    distinct: bool,
}

impl PartialEq for Mesh {
    fn eq(&self, other: &Self) -> bool {
        self.vertices == other.vertices
            && self.faces == other.faces
            && self.winding == other.winding
            && self.dropped == other.dropped
    }
}

/// The faces of the file that a reader left out of a mesh, so that a front-end can say so (a
/// drawing with fewer faces than the file is never silently smaller).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Dropped {
    /// Faces welding left with fewer than three distinct corners (`--weld`).
    pub collapsed: usize,
    /// Degenerate faces left out (`--skip-degenerate`).
    pub degenerate: usize,
    /// Polylines of the file (OBJ `l`), which are not drawn.
    pub lines: usize,
}

impl Mesh {
    /// A mesh, checking indices, face sizes and coordinates. `faces` is a [`Faces`] or nested
    /// lists (`Vec<Vec<u32>>`).
    ///
    /// # Errors
    /// [`Error::Invalid`] for a non-finite vertex, an index out of range or a face with fewer
    /// than three distinct vertices.
    ///
    /// # Example
    /// ```
    /// use trazo::geom::Point3;
    /// use trazo::model::{Mesh, Winding};
    ///
    /// let v = vec![Point3::ZERO, Point3::X, Point3::Y];
    /// let triangle = Mesh::new(v.clone(), vec![vec![0, 1, 2]], Winding::CounterClockwise)?;
    /// assert_eq!(triangle.faces().len(), 1);
    /// assert!(Mesh::new(v, vec![vec![0, 1, 3]], Winding::CounterClockwise).is_err());
    /// # Ok::<(), trazo::Error>(())
    /// ```
    pub fn new(vertices: Vec<Point3>, faces: impl Into<Faces>, winding: Winding) -> Result<Self> {
        let faces = faces.into();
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
            if super::identity::count_distinct(face) < 3 {
                return Err(Error::invalid(
                    "mesh",
                    format!("face {} has fewer than 3 distinct vertices", f + 1),
                ));
            }
        }
        Ok(Self {
            dropped: Dropped::default(),
            vertices,
            faces,
            winding,
            distinct: false,
        })
    }

    /// A mesh from parts its maker has already checked (a reader that validated every index and
    /// coordinate with its own line-numbered errors, or a generator valid by construction); the
    /// checks of [`Mesh::new`] run in debug builds only.
    pub(crate) fn from_valid_parts(vertices: Vec<Point3>, faces: Faces, winding: Winding) -> Self {
        debug_assert!(
            Mesh::new(vertices.clone(), faces.clone(), winding).is_ok(),
            "invalid mesh parts"
        );
        Self {
            vertices,
            faces,
            winding,
            dropped: Dropped::default(),
            distinct: false,
        }
    }

    /// The mesh marked as having every vertex at a position of its own, which its maker knows
    /// (an exact weld's survivors): [`Mesh::canonical_vertices`] then skips the look at the
    /// positions — a sort of every vertex, the costliest step of finding a large mesh's edges.
    /// Checked in debug builds.
    pub(crate) fn with_distinct_vertices(mut self) -> Self {
        debug_assert!(
            super::identity::exact_map(&self.vertices)
                .iter()
                .enumerate()
                .all(|(i, &first)| first as usize == i),
            "vertices at the same position"
        );
        self.distinct = true;
        self
    }

    /// Vertex positions.
    pub fn vertices(&self) -> &[Point3] {
        &self.vertices
    }

    /// The faces, as indices into [`Mesh::vertices`].
    pub fn faces(&self) -> &Faces {
        &self.faces
    }

    /// The winding of the faces seen from outside.
    pub fn winding(&self) -> Winding {
        self.winding
    }

    /// The same mesh declared with another winding.
    #[must_use]
    pub fn with_winding(mut self, winding: Winding) -> Self {
        self.winding = winding;
        self
    }

    /// The positions of face `f`'s corners.
    pub fn face_points(&self, f: usize) -> impl ExactSizeIterator<Item = Point3> + '_ {
        self.faces[f].iter().map(|&i| self.vertices[i as usize])
    }

    /// The vertices and faces, taken apart.
    pub fn into_parts(self) -> (Vec<Point3>, Faces, Winding) {
        (self.vertices, self.faces, self.winding)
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
            dropped: self.dropped,
            // Rounding may bring two positions together.
            distinct: false,
        }
    }

    /// The faces of the file its reader left out (none for a mesh built in code).
    pub fn dropped(&self) -> Dropped {
        self.dropped
    }

    /// The mesh with `dropped` recorded as the faces its reader left out.
    pub fn with_dropped(mut self, dropped: Dropped) -> Self {
        self.dropped = dropped;
        self
    }

    /// The undirected edges of all faces, each once (an edge shared by two faces appears once),
    /// as `(a, b)` with `a < b`, in order of first appearance. Vertices at the same position are
    /// treated as one, so duplicated vertices do not double an edge.
    pub fn edges(&self) -> Vec<(u32, u32)> {
        let canonical = self.canonical_vertices();
        let mut seen = HashMap::new();
        let mut edges = Vec::new();
        for face in self.faces.iter() {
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
        if self.distinct {
            return (0..self.vertices.len() as u32).collect();
        }
        super::identity::exact_map(&self.vertices)
    }

    /// The (unnormalised) outward normal of face `f` by Newell's method, following the winding:
    /// it points out of the solid for a consistently oriented closed mesh.
    pub fn face_normal(&self, f: usize) -> Vector3 {
        let n = newell_normal(self.face_points(f));
        // Newell's normal points toward the side from which the face runs counter-clockwise.
        match self.winding {
            Winding::CounterClockwise => n,
            Winding::Clockwise => -n,
        }
    }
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
        let m = square();
        assert!(m.face_normal(0).z > 0.0);
        let m = m.with_winding(Winding::Clockwise);
        assert!(m.face_normal(0).z < 0.0);
        let mirrored = m.transformed(&Transform3::scale(1.0, 1.0, -1.0));
        assert_eq!(mirrored.winding, Winding::CounterClockwise);
    }

    #[test]
    fn faces_are_stored_flat_and_read_back_whole() {
        let nested = vec![vec![0, 1, 2], vec![2, 3, 4, 5], vec![5, 6, 7]];
        let faces = Faces::from(nested.clone());
        assert_eq!(faces.len(), 3);
        assert_eq!(&faces[1], &[2, 3, 4, 5]);
        assert_eq!(faces.get(2), Some(&[5, 6, 7][..]));
        assert_eq!(faces.get(3), None);
        assert_eq!(faces.indices().len(), 10);
        assert_eq!(faces.to_nested(), nested);
        assert!(Faces::default().is_empty());
        assert_eq!(nested.into_iter().collect::<Faces>(), faces);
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
