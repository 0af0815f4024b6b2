//! A high-poly sphere for benchmarks: `cargo run --example icosphere -- N OUT.stl|OUT.obj`.
//!
//! An icosahedron subdivided `N` times (each triangle into four, new vertices pushed onto the
//! unit sphere): `20 · 4^N` triangles, closed, counter-clockwise seen from outside. STL output
//! is binary. The file is written atomically (a temporary file renamed at the end).

use std::collections::HashMap;
use std::path::PathBuf;
use trazo::backend::write_file_atomic;
use trazo::geom::Point3;
use trazo::model::obj::write_obj;
use trazo::model::stl::write_stl_binary;
use trazo::model::{Mesh, Winding};

/// The subdivided icosahedron.
fn icosphere(levels: u32) -> Mesh {
    let g = (1.0 + 5f64.sqrt()) / 2.0;
    let mut v: Vec<Point3> = [
        (-1.0, g, 0.0),
        (1.0, g, 0.0),
        (-1.0, -g, 0.0),
        (1.0, -g, 0.0),
        (0.0, -1.0, g),
        (0.0, 1.0, g),
        (0.0, -1.0, -g),
        (0.0, 1.0, -g),
        (g, 0.0, -1.0),
        (g, 0.0, 1.0),
        (-g, 0.0, -1.0),
        (-g, 0.0, 1.0),
    ]
    .iter()
    .map(|&(x, y, z)| Point3::new(x, y, z).normalize())
    .collect();
    let mut f: Vec<[u32; 3]> = vec![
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
    for _ in 0..levels {
        let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
        let mut midpoint = |a: u32, b: u32, v: &mut Vec<Point3>| {
            *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                v.push(((v[a as usize] + v[b as usize]) * 0.5).normalize());
                (v.len() - 1) as u32
            })
        };
        let mut next = Vec::with_capacity(f.len() * 4);
        for [a, b, c] in f {
            let ab = midpoint(a, b, &mut v);
            let bc = midpoint(b, c, &mut v);
            let ca = midpoint(c, a, &mut v);
            next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        f = next;
    }
    // Orient counter-clockwise from outside: the signed volume must be positive.
    let volume: f64 = f
        .iter()
        .map(|t| v[t[0] as usize].dot(v[t[1] as usize].cross(v[t[2] as usize])))
        .sum();
    let faces = f
        .into_iter()
        .map(|[a, b, c]| {
            if volume > 0.0 {
                vec![a, b, c]
            } else {
                vec![a, c, b]
            }
        })
        .collect();
    Mesh::new(v, faces, Winding::CounterClockwise).expect("a valid sphere")
}

fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = || {
        eprintln!("usage: icosphere N OUT.stl|OUT.obj   (N = subdivision level, 0 to 9)");
        std::process::ExitCode::FAILURE
    };
    let [n, out] = args.as_slice() else {
        return usage();
    };
    let Some(levels) = n.parse::<u32>().ok().filter(|&l| l <= 9) else {
        return usage();
    };
    let out = PathBuf::from(out);
    let mesh = icosphere(levels);
    let ext = out
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let result = match ext.as_deref() {
        Some("stl") => write_file_atomic(&out, |w| write_stl_binary(&mesh, w)),
        Some("obj") => write_file_atomic(&out, |w| write_obj([("icosphere", &mesh)], w)),
        _ => return usage(),
    };
    match result {
        Ok(()) => {
            println!("{}: {} triangles", out.display(), mesh.faces.len());
            std::process::ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("icosphere: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
