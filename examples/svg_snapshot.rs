//! Workflow 3, snapshot tests on SVG text, as a downstream crate writes them:
//! `cargo run --example svg_snapshot -- [OUT.svg]` prints (or writes) the snapshot.
//!
//! A crate that draws with trazo pins its pictures by comparing the exact SVG text with a
//! reviewed golden file. That only works when equal geometry always gives equal bytes, so the
//! drawing is made canonical first: [`Drawing::canonicalize_at`] (the `--canonical` flag of the
//! CLI) turns every polyline to start at its smaller end and sorts them as they print at the
//! snapshot's precision, so the order in which the faces and vertices were listed, and each
//! face's starting vertex, do not matter (the renderer joins the dashed hidden pieces in a
//! canonical order of its own); the SVG writer prints fixed decimals (no `-0`, no exponent), and
//! the hidden-line pass gives the same pieces on any number of threads. See the README's section
//! "Snapshot tests on SVG".
//!
//! The golden file here is `examples/snapshots/house.svg`. On a mismatch the test writes what it
//! got beside it as `house.new.svg` and fails naming the first differing line; review by
//! rendering both (`rsvg-convert -o old.png house.svg`, `… house.new.svg`) and, if the change is
//! intended, accept it with `TRAZO_BLESS=1 cargo test --example svg_snapshot`.
//!
//! How this example is tested: it is declared with `test = true` in `Cargo.toml`, so
//! `cargo test` compiles this very file with its `tests` module: the snapshot matches, shuffled
//! faces give the same bytes, and a real change (one vertex moved) shows up as a diff.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use trazo::backend::{svg_string, SvgOptions};
use trazo::drawing::Drawing;
use trazo::geom::Point3;
use trazo::model::{Mesh, Winding};
use trazo::render::{render, HiddenMode, RenderOptions};
use trazo::scene::{Model, Scene};
use trazo::view::ViewPreset;

/// The downstream crate's geometry: a house (4 × 6 m box, gable roof 5 m high), its faces
/// listed clockwise seen from outside, 0-based.
pub fn house() -> (Vec<Point3>, Vec<Vec<u32>>) {
    let ends = [(0.0, 0.0), (4.0, 0.0), (4.0, 3.0), (2.0, 5.0), (0.0, 3.0)];
    let vertices = [0.0, 6.0]
        .iter()
        .flat_map(|&y| ends.iter().map(move |&(x, z)| Point3::new(x, y, z)))
        .collect();
    let mut faces = vec![vec![4, 3, 2, 1, 0], vec![5, 6, 7, 8, 9]];
    faces.extend((0..5).map(|k| vec![(k + 1) % 5, (k + 1) % 5 + 5, k + 5, k]));
    (vertices, faces)
}

/// The canonical SVG of a mesh: isometric view, hidden edges dashed, A4 page, canonical order
/// at [`PRECISION`] decimals.
///
/// # Errors
/// A mesh the library refuses (an index out of range, a degenerate face) or a failed render.
pub fn snapshot_svg(vertices: Vec<Point3>, faces: Vec<Vec<u32>>) -> trazo::Result<String> {
    let mesh = Mesh::new(vertices, faces, Winding::Clockwise)?;
    let scene = Scene::new().with_model(Model::new("house", mesh));
    let options = RenderOptions::default()
        .with_preset(ViewPreset::Isometric)
        .with_hidden(HiddenMode::Dashed);
    let mut drawing: Drawing = render(&scene, &options)?.drawing;
    drawing.canonicalize_at(PRECISION);
    Ok(svg_string(
        &drawing,
        &SvgOptions::default().with_precision(PRECISION),
    ))
}

/// Decimals of the snapshot's coordinates (mm): 3 is 1 µm.
pub const PRECISION: u32 = 3;

/// Where a snapshot's golden file lives.
pub fn golden_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/snapshots")
        .join(name)
}

/// Compares `text` with the golden file `name`; with `bless` (the test passes whether
/// `TRAZO_BLESS` is set) the golden file is (re)written instead. On a mismatch the text is written beside it as `*.new.svg` and the error
/// names the first differing line.
///
/// # Errors
/// A missing or different golden file, as a one-line message.
pub fn check_snapshot(name: &str, text: &str, bless: bool) -> Result<(), String> {
    let path = golden_path(name);
    if bless {
        return std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()));
    }
    let expected = std::fs::read_to_string(&path).map_err(|e| {
        format!(
            "{}: {e}; create it with TRAZO_BLESS=1 cargo test --example svg_snapshot",
            path.display()
        )
    })?;
    if expected == text {
        return Ok(());
    }
    let new = path.with_extension("new.svg");
    std::fs::write(&new, text).map_err(|e| format!("{}: {e}", new.display()))?;
    let line = expected
        .lines()
        .zip(text.lines())
        .position(|(a, b)| a != b)
        .unwrap_or_else(|| expected.lines().count().min(text.lines().count()))
        + 1;
    Err(format!(
        "{} differs from {} first at line {line}; review both as PNG, accept with TRAZO_BLESS=1",
        new.display(),
        path.display()
    ))
}

fn main() -> ExitCode {
    let (vertices, faces) = house();
    let svg = match snapshot_svg(vertices, faces) {
        Ok(svg) => svg,
        Err(e) => {
            eprintln!("svg_snapshot: {e}");
            return ExitCode::FAILURE;
        }
    };
    match std::env::args_os().nth(1) {
        None => print!("{svg}"),
        Some(out) => {
            let out = PathBuf::from(out);
            if let Err(e) = trazo::output::write_file_atomic(&out, |w| {
                w.write_all(svg.as_bytes()).map_err(trazo::Error::from)
            }) {
                eprintln!("svg_snapshot: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_house_matches_its_snapshot() {
        let (vertices, faces) = house();
        let svg = snapshot_svg(vertices, faces).unwrap();
        let bless = std::env::var_os("TRAZO_BLESS").is_some();
        if let Err(e) = check_snapshot("house.svg", &svg, bless) {
            panic!("{e}");
        }
    }

    #[test]
    fn shuffled_faces_give_the_same_bytes() {
        let (vertices, faces) = house();
        let reference = snapshot_svg(vertices.clone(), faces.clone()).unwrap();
        // Every reordering of the faces (by a fixed shuffle), each face also starting at another
        // of its vertices (same winding), and the vertex list itself permuted.
        for seed in 1..40u32 {
            let mut shuffled = faces.clone();
            let n = shuffled.len();
            for i in (1..n).rev() {
                shuffled.swap(i, (seed as usize * 7 + i * 3) % (i + 1));
            }
            for (k, face) in shuffled.iter_mut().enumerate() {
                let len = face.len();
                face.rotate_left((k + seed as usize) % len);
            }
            // Vertex v moves to slot perm[v].
            let count = vertices.len() as u32;
            let perm: Vec<u32> = (0..count).map(|v| (v * 3 + seed) % count).collect();
            let mut moved = vertices.clone();
            for (v, p) in vertices.iter().zip(&perm) {
                moved[*p as usize] = *v;
            }
            for face in &mut shuffled {
                face.iter_mut().for_each(|i| *i = perm[*i as usize]);
            }
            assert_ne!(shuffled, faces);
            let svg = snapshot_svg(moved, shuffled).unwrap();
            assert!(
                svg == reference,
                "seed {seed}: shuffled input changed the bytes"
            );
        }
    }

    #[test]
    fn a_real_change_shows_up_as_a_diff() {
        let (mut vertices, faces) = house();
        vertices[3].z = 5.5; // the front gable 0.5 m higher
        let svg = snapshot_svg(vertices, faces).unwrap();
        // Never blessed: this change is the one the golden file must catch.
        let err = check_snapshot("house.svg", &svg, false).unwrap_err();
        let new = golden_path("house.new.svg");
        assert_eq!(std::fs::read_to_string(&new).unwrap(), svg);
        std::fs::remove_file(&new).unwrap();
        assert!(
            err.contains("first at line") && !err.contains('\n'),
            "{err}"
        );
        let golden = std::fs::read_to_string(golden_path("house.svg")).unwrap();
        let changed = golden
            .lines()
            .zip(svg.lines())
            .filter(|(a, b)| a != b)
            .count();
        assert!(changed > 0, "the moved gable changed no path");
    }

    #[test]
    fn the_bytes_do_not_depend_on_the_number_of_threads() {
        // A sphere of 1280 triangles, enough for the hidden-line pass to split its work.
        let (vertices, faces, _) = trazo::model::icosphere(3, 1.0).into_parts();
        let faces: Vec<Vec<u32>> = faces.iter().map(<[u32]>::to_vec).collect();
        let on = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            // The icosphere is counter-clockwise seen from outside: reverse for the seed's order.
            let clockwise = faces
                .iter()
                .map(|f| f.iter().rev().copied().collect())
                .collect();
            pool.install(|| snapshot_svg(vertices.clone(), clockwise).unwrap())
        };
        let one = on(1);
        assert!(one.matches("<path").count() > 100, "{one}");
        assert!(
            on(4) == one && on(3) == one,
            "the thread count changed the bytes"
        );
    }

    #[test]
    fn a_bad_mesh_is_an_error_not_a_panic() {
        let (vertices, mut faces) = house();
        faces[0][0] = 99;
        assert!(snapshot_svg(vertices, faces).is_err());
    }
}
