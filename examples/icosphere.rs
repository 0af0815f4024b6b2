//! A high-poly sphere for benchmarks: `cargo run --example icosphere -- N OUT.stl|OUT.obj`.
//!
//! An icosahedron subdivided `N` times (each triangle into four, new vertices pushed onto the
//! unit sphere): `20 · 4^N` triangles, closed, counter-clockwise seen from outside. STL output
//! is binary. The file is written atomically (a temporary file renamed at the end). The mesh is
//! [`trazo::model::icosphere`], the one the hidden-line benchmark uses.

use std::path::PathBuf;
use trazo::model::icosphere;
use trazo::model::{write_obj, write_stl_binary};
use trazo::output::write_file_atomic;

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
    let mesh = icosphere(levels, 1.0);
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
            println!("{}: {} triangles", out.display(), mesh.faces().len());
            std::process::ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("icosphere: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
