//! Generated meshes: the icosphere (benchmarks, tests) and the height-field grid.

use super::mesh::{Mesh, Winding};
use crate::geom::Point3;
use std::collections::HashMap;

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
    Mesh {
        vertices: vertices.into_iter().map(|v| v * radius).collect(),
        faces: faces.into_iter().map(|f| f.to_vec()).collect(),
        winding: Winding::CounterClockwise,
    }
}

/// The grid `z = f(x, y)` over `[x0, x1] × [y0, y1]` with `nx × ny` quad cells, counter-clockwise
/// seen from +z. Cells with a non-finite corner are left out (holes, not spikes).
pub fn height_field(
    f: impl Fn(f64, f64) -> f64,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    nx: usize,
    ny: usize,
) -> Mesh {
    let mut vertices = Vec::with_capacity((nx + 1) * (ny + 1));
    for j in 0..=ny {
        for i in 0..=nx {
            let x = x0 + (x1 - x0) * i as f64 / nx as f64;
            let y = y0 + (y1 - y0) * j as f64 / ny as f64;
            vertices.push(Point3::new(x, y, f(x, y)));
        }
    }
    let id = |i: usize, j: usize| (j * (nx + 1) + i) as u32;
    let mut faces = Vec::with_capacity(nx * ny);
    for j in 0..ny {
        for i in 0..nx {
            let cell = vec![id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)];
            if cell.iter().all(|&k| vertices[k as usize].z.is_finite()) {
                faces.push(cell);
            }
        }
    }
    // Vertices of undefined points stay in the list (unused) so indices remain a plain grid.
    for v in &mut vertices {
        if !v.z.is_finite() {
            v.z = 0.0;
        }
    }
    Mesh {
        vertices,
        faces,
        winding: Winding::CounterClockwise,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn icosphere_counts_and_radius() {
        let m = icosphere(2, 3.0);
        assert_eq!(m.faces.len(), 320);
        assert_eq!(m.vertices.len(), 162);
        assert!(m.vertices.iter().all(|v| (v.length() - 3.0).abs() < 1e-12));
        assert!(Mesh::new(m.vertices.clone(), m.faces.clone(), m.winding).is_ok());
        // Outward normals: counter-clockwise from outside.
        assert!((0..m.faces.len()).all(|f| {
            let c = m.faces[f]
                .iter()
                .fold(Point3::ZERO, |a, &i| a + m.vertices[i as usize]);
            m.face_normal(f).dot(c) > 0.0
        }));
    }

    #[test]
    fn height_field_leaves_holes_for_undefined_points() {
        let m = height_field(
            |x, y| {
                if x == 0.0 && y == 0.0 {
                    f64::NAN
                } else {
                    x + y
                }
            },
            (-1.0, 1.0),
            (-1.0, 1.0),
            2,
            2,
        );
        assert_eq!(
            m.faces.len(),
            0,
            "every cell of a 2×2 grid touches the centre"
        );
        let m = height_field(|x, y| x * y, (0.0, 1.0), (0.0, 1.0), 3, 2);
        assert_eq!((m.vertices.len(), m.faces.len()), (12, 6));
    }
}
