//! Loading model files by extension: `.geo` (the seed's format), `.obj`, `.stl`.
//!
//! [`load`] reads the file (never more than [`LoadOptions::max_bytes`]), picks the reader from
//! the extension and returns one [`Model`] per object: a `.geo` and an STL file give one, an OBJ
//! file one per `o`/`g` group. Each model gets the edge selection suited to its faces:
//! every polygon edge for `.geo` and polygonal OBJ, feature edges ([`EdgeSelection::FEATURES`])
//! for triangle meshes (STL always, OBJ when all its faces are triangles), so that a triangulated
//! cube shows its 12 edges and not the diagonals of its sides.

use super::geo::{parse_geo, GeoLimits};
use super::{obj, stl, weld};
use crate::error::{Error, Result};
use crate::model::{Dropped, Mesh};
use crate::scene::{EdgeSelection, Model};
use std::path::Path;

/// Options and limits for the readers. Every limit is checked before memory is reserved for it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadOptions {
    /// Weld vertices closer than this distance (model units); 0 (default) welds exactly equal
    /// positions only. See [`weld`](super::weld::weld).
    pub weld_tolerance: f64,
    /// Largest file read, in bytes (default 1 GiB).
    pub max_bytes: u64,
    /// Most vertices accepted (default 10 million; an STL triangle counts three).
    pub max_vertices: usize,
    /// Most faces accepted (default 10 million).
    pub max_faces: usize,
    /// Most vertices in one face (default 65 536).
    pub max_face_vertices: usize,
    /// Drop degenerate faces (fewer than three distinct vertices, or collinear ones) instead of
    /// refusing the file (default false: refused, naming the line or triangle).
    pub skip_degenerate: bool,
}

impl Default for LoadOptions {
    fn default() -> Self {
        Self {
            weld_tolerance: 0.0,
            max_bytes: 1 << 30,
            max_vertices: 10_000_000,
            max_faces: 10_000_000,
            max_face_vertices: 65_536,
            skip_degenerate: false,
        }
    }
}

impl LoadOptions {
    /// With a weld tolerance.
    #[must_use]
    pub fn with_weld_tolerance(mut self, tolerance: f64) -> Self {
        self.weld_tolerance = tolerance;
        self
    }

    /// With a file-size limit.
    #[must_use]
    pub fn with_max_bytes(mut self, max_bytes: u64) -> Self {
        self.max_bytes = max_bytes;
        self
    }

    /// With vertex and face limits.
    #[must_use]
    pub fn with_max_counts(mut self, vertices: usize, faces: usize) -> Self {
        self.max_vertices = vertices;
        self.max_faces = faces;
        self
    }

    /// Skipping degenerate faces instead of refusing them.
    #[must_use]
    pub fn with_skip_degenerate(mut self, skip: bool) -> Self {
        self.skip_degenerate = skip;
        self
    }

    /// Checks the weld tolerance.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a negative or non-finite tolerance.
    pub fn validate(&self) -> Result<()> {
        if !(self.weld_tolerance.is_finite() && self.weld_tolerance >= 0.0) {
            return Err(Error::invalid(
                "weld tolerance",
                format!("{}: expected a finite number ≥ 0", self.weld_tolerance),
            ));
        }
        Ok(())
    }

    /// The `.geo` limits these options imply.
    pub fn geo_limits(&self) -> GeoLimits {
        GeoLimits {
            max_points: self.max_vertices,
            max_faces: self.max_faces,
            max_face_vertices: self.max_face_vertices,
            skip_degenerate: self.skip_degenerate,
        }
    }
}

/// The model name a file gives: its stem.
pub fn file_stem(path: &Path) -> String {
    path.file_stem()
        .map_or("model".to_string(), |s| s.to_string_lossy().into_owned())
}

/// Loads the models of a `.geo`, `.obj` or `.stl` file (extension in any case).
///
/// # Errors
/// [`Error::Invalid`] for an unknown extension or a bad tolerance, [`Error::Io`] when the file
/// cannot be read, [`Error::Parse`] naming the file, the line (or byte offset) and what was
/// expected for bad content.
pub fn load(path: &Path, options: &LoadOptions) -> Result<Vec<Model>> {
    options.validate()?;
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    if !matches!(ext.as_str(), "geo" | "obj" | "stl") {
        let found = if ext.is_empty() {
            "no extension".to_string()
        } else {
            format!("unknown extension .{ext}")
        };
        return Err(Error::invalid(
            "model file",
            format!("{}: {found}; expected .geo, .obj or .stl", path.display()),
        ));
    }
    let bytes = crate::input_text::read_bytes(path, options.max_bytes)?;
    load_bytes(&bytes, &ext, path, options)
}

/// Like [`load`] for bytes already in memory; `ext` (`geo`, `obj` or `stl`) picks the reader and
/// `source` names the input in messages.
///
/// # Errors
/// As [`load`].
pub fn load_bytes(
    bytes: &[u8],
    ext: &str,
    source: &Path,
    options: &LoadOptions,
) -> Result<Vec<Model>> {
    options.validate()?;
    let stem = file_stem(source);
    match ext {
        "geo" => {
            let text = crate::input_text::text(bytes, source)?;
            let mut mesh = parse_geo(text, source, &options.geo_limits())?;
            if options.weld_tolerance > 0.0 {
                mesh = welded(mesh, options.weld_tolerance)?;
            }
            Ok(vec![Model::new(stem, mesh)])
        }
        "obj" => Ok(obj::parse_obj(bytes, source, options)?
            .into_iter()
            .map(|(name, mesh)| triangle_model(name, mesh))
            .collect()),
        "stl" => Ok(stl::parse_stl(bytes, source, options)?
            .into_iter()
            .map(|(name, mesh)| {
                triangle_model(if name.is_empty() { stem.clone() } else { name }, mesh)
            })
            .collect()),
        other => Err(Error::invalid(
            "model file",
            format!("unknown format '{other}': expected geo, obj or stl"),
        )),
    }
}

/// A model for a mesh from OBJ or STL: feature edges when all faces are triangles.
fn triangle_model(name: String, mesh: Mesh) -> Model {
    let triangles = mesh.faces().iter().all(|f| f.len() == 3);
    let edges = if triangles {
        EdgeSelection::FEATURES
    } else {
        EdgeSelection::All
    };
    Model::new(name, mesh).with_edges(edges)
}

fn welded(mesh: Mesh, tolerance: f64) -> Result<Mesh> {
    let w = weld::weld(mesh.vertices(), mesh.faces(), tolerance);
    let dropped = Dropped {
        collapsed: mesh.dropped().collapsed + w.collapsed,
        ..mesh.dropped()
    };
    Ok(Mesh::new(w.vertices, w.faces, mesh.winding())?.with_dropped(dropped))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_extensions_are_refused_clearly() {
        let e = load(Path::new("part.step"), &LoadOptions::default())
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "invalid model file: part.step: unknown extension .step; expected .geo, .obj or .stl"
        );
        let e = load(Path::new("part"), &LoadOptions::default())
            .unwrap_err()
            .to_string();
        assert!(e.contains("no extension"), "{e}");
        let bad = LoadOptions::default().with_weld_tolerance(f64::NAN);
        assert!(load(Path::new("a.stl"), &bad).is_err());
    }

    #[test]
    fn geo_models_keep_all_edges() {
        let text = b"4 4 12\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 1 2 3\n3 1 4 2\n3 2 4 3\n3 3 4 1\n";
        let m = load_bytes(text, "geo", Path::new("t.geo"), &LoadOptions::default()).unwrap();
        assert_eq!(m.len(), 1);
        assert_eq!(m[0].name, "t");
        assert_eq!(m[0].edges, EdgeSelection::All);
    }
}
