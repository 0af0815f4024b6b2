//! Reading mesh files by extension: `.geo` (the seed's format), `.obj`, `.stl`.
//!
//! [`read_meshes`] reads the file (never more than [`LoadOptions::max_bytes`]), picks the reader
//! from the extension and returns one [`NamedMesh`] per object: a `.geo` and an STL file give
//! one, an OBJ file one per `o`/`g` group. Which edges of a mesh a drawing shows is the scene's
//! choice (`trazo::scene::load` makes models of these meshes).

use super::geo::parse_geo;
use super::options::{file_stem, LoadOptions};
use super::{obj, stl, weld};
use crate::error::{Error, Result};
use crate::model::{Dropped, Mesh};
use std::path::Path;

/// A mesh read from a file: the name the file gives it and the format it came in.
#[derive(Debug, Clone, PartialEq)]
pub struct NamedMesh {
    /// The object's name: the file's stem, or an OBJ group's or STL solid's name.
    pub name: String,
    /// Its mesh.
    pub mesh: Mesh,
    /// The file format.
    pub format: MeshFormat,
}

/// The mesh file formats trazo reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshFormat {
    /// The seed's `.geo` (LISTADO 4 and 7).
    Geo,
    /// Wavefront OBJ.
    Obj,
    /// STL, ASCII or binary.
    Stl,
}

/// Reads the meshes of a `.geo`, `.obj` or `.stl` file (extension in any case).
///
/// # Errors
/// [`Error::Invalid`] for an unknown extension or a bad tolerance, [`Error::Io`] when the file
/// cannot be read, [`Error::Parse`] naming the file, the line (or byte offset) and what was
/// expected for bad content.
pub fn read_meshes(path: &Path, options: &LoadOptions) -> Result<Vec<NamedMesh>> {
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
    read_mesh_bytes(&bytes, &ext, path, options)
}

/// Like [`read_meshes`] for bytes already in memory; `ext` (`geo`, `obj` or `stl`) picks the
/// reader and `source` names the input in messages.
///
/// # Errors
/// As [`read_meshes`].
pub fn read_mesh_bytes(
    bytes: &[u8],
    ext: &str,
    source: &Path,
    options: &LoadOptions,
) -> Result<Vec<NamedMesh>> {
    options.validate()?;
    let stem = file_stem(source);
    let named = |format| move |(name, mesh): (String, Mesh)| NamedMesh { name, mesh, format };
    match ext {
        "geo" => {
            let text = crate::input_text::text(bytes, source)?;
            let mut mesh = parse_geo(text, source, &options.geo_limits())?;
            if options.weld_tolerance > 0.0 {
                mesh = welded(mesh, options.weld_tolerance)?;
            }
            Ok(vec![named(MeshFormat::Geo)((stem, mesh))])
        }
        "obj" => Ok(obj::parse_obj(bytes, source, options)?
            .into_iter()
            .map(named(MeshFormat::Obj))
            .collect()),
        "stl" => Ok(stl::parse_stl(bytes, source, options)?
            .into_iter()
            .map(|(name, mesh)| (if name.is_empty() { stem.clone() } else { name }, mesh))
            .map(named(MeshFormat::Stl))
            .collect()),
        other => Err(Error::invalid(
            "model file",
            format!("unknown format '{other}': expected geo, obj or stl"),
        )),
    }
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
        let e = read_meshes(Path::new("part.step"), &LoadOptions::default())
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "invalid model file: part.step: unknown extension .step; expected .geo, .obj or .stl"
        );
        let e = read_meshes(Path::new("part"), &LoadOptions::default())
            .unwrap_err()
            .to_string();
        assert!(e.contains("no extension"), "{e}");
        let bad = LoadOptions::default().with_weld_tolerance(f64::NAN);
        assert!(read_meshes(Path::new("a.stl"), &bad).is_err());
    }

    #[test]
    fn a_geo_file_is_one_mesh_named_by_its_stem() {
        let text = b"4 4 12\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 1 2 3\n3 1 4 2\n3 2 4 3\n3 3 4 1\n";
        let m = read_mesh_bytes(text, "geo", Path::new("t.geo"), &LoadOptions::default()).unwrap();
        assert_eq!(m.len(), 1);
        assert_eq!(m[0].name, "t");
        assert_eq!(m[0].format, MeshFormat::Geo);
        assert_eq!(m[0].mesh.faces().len(), 4);
    }
}
