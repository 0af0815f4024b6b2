//! Generated meshes: the unit cube and the icosphere (benchmarks, tests, examples). Surfaces are
//! in [`crate::surface`].

use super::mesh::{Mesh, Winding};
use crate::geom::Point3;
use std::collections::HashMap;

/// The unit cube `[0, 1]³` as six quads, counter-clockwise seen from outside. Vertex `i` is
/// `(i & 1, i >> 1 & 1, i >> 2 & 1)`.
pub fn unit_cube() -> Mesh {
    let vertices = (0..8u32)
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
    let faces = quads.iter().map(|q| q.to_vec()).collect();
    Mesh::from_valid_parts(vertices, faces, Winding::CounterClockwise)
}

/// A sphere of `radius` made by subdividing an icosahedron `level` times: `20·4^level`
/// triangles, counter-clockwise seen from outside.
pub fn icosphere(level: u32, radius: f64) -> Mesh {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut vertices: Vec<Point3> = [
        (-1.0, t, 0.0),
        (1.0, t, 0.0),
        (-1.0, -t, 0.0),
        (1.0, -t, 0.0),
        (0.0, -1.0, t),
        (0.0, 1.0, t),
        (0.0, -1.0, -t),
        (0.0, 1.0, -t),
        (t, 0.0, -1.0),
        (t, 0.0, 1.0),
        (-t, 0.0, -1.0),
        (-t, 0.0, 1.0),
    ]
    .iter()
    .map(|&(x, y, z)| Point3::new(x, y, z).normalize())
    .collect();
    let mut faces: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..level {
        let mut midpoints: HashMap<(u32, u32), u32> = HashMap::new();
        let mut mid = |a: u32, b: u32, vertices: &mut Vec<Point3>| {
            *midpoints.entry((a.min(b), a.max(b))).or_insert_with(|| {
                vertices.push(((vertices[a as usize] + vertices[b as usize]) * 0.5).normalize());
                (vertices.len() - 1) as u32
            })
        };
        let mut next = Vec::with_capacity(faces.len() * 4);
        for [a, b, c] in faces {
            let (ab, bc, ca) = (
                mid(a, b, &mut vertices),
                mid(b, c, &mut vertices),
                mid(c, a, &mut vertices),
            );
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        faces = next;
    }
    Mesh::from_valid_parts(
        vertices.into_iter().map(|v| v * radius).collect(),
        faces.into_iter().map(|f| f.to_vec()).collect(),
        Winding::CounterClockwise,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_unit_cube_is_closed_and_faces_outward() {
        let m = unit_cube();
        assert!(Mesh::new(m.vertices().to_vec(), m.faces().clone(), m.winding()).is_ok());
        assert!((0..6).all(|f| {
            let c = m.faces()[f]
                .iter()
                .fold(Point3::ZERO, |a, &i| a + m.vertices()[i as usize])
                / 4.0;
            m.face_normal(f).dot(c - Point3::splat(0.5)) > 0.0
        }));
    }

    #[test]
    fn icosphere_counts_and_radius() {
        let m = icosphere(2, 3.0);
        assert_eq!(m.faces().len(), 320);
        assert_eq!(m.vertices().len(), 162);
        assert!(m
            .vertices()
            .iter()
            .all(|v| (v.length() - 3.0).abs() < 1e-12));
        assert!(Mesh::new(m.vertices().to_vec(), m.faces().clone(), m.winding()).is_ok());
        // Outward normals: counter-clockwise from outside.
        assert!((0..m.faces().len()).all(|f| {
            let c = m.faces()[f]
                .iter()
                .fold(Point3::ZERO, |a, &i| a + m.vertices()[i as usize]);
            m.face_normal(f).dot(c) > 0.0
        }));
    }
}
