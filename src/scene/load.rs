//! Model files as scene models: the meshes of [`read_meshes`], each with the edge selection
//! suited to its faces — every polygon edge for `.geo` and polygonal OBJ, feature edges
//! ([`EdgeSelection::FEATURES`]) for triangle meshes (STL always, OBJ when all its faces are
//! triangles), so that a triangulated cube shows its 12 edges and not the diagonals of its
//! sides.

use super::{EdgeSelection, Model};
use crate::error::Result;
use crate::model::{read_mesh_bytes, read_meshes, LoadOptions, MeshFormat, NamedMesh};
use std::path::Path;

/// Loads the models of a `.geo`, `.obj` or `.stl` file (extension in any case): one per object
/// (a `.geo` and an STL file give one, an OBJ file one per `o`/`g` group).
///
/// # Errors
/// As [`read_meshes`].
pub fn load(path: &Path, options: &LoadOptions) -> Result<Vec<Model>> {
    Ok(read_meshes(path, options)?.into_iter().map(model).collect())
}

/// Like [`load`] for bytes already in memory; `ext` (`geo`, `obj` or `stl`) picks the reader and
/// `source` names the input in messages.
///
/// # Errors
/// As [`read_meshes`].
pub fn load_bytes(
    bytes: &[u8],
    ext: &str,
    source: &Path,
    options: &LoadOptions,
) -> Result<Vec<Model>> {
    Ok(read_mesh_bytes(bytes, ext, source, options)?
        .into_iter()
        .map(model)
        .collect())
}

/// The scene model of a mesh read from a file.
fn model(m: NamedMesh) -> Model {
    let triangles = m.mesh.faces().iter().all(|f| f.len() == 3);
    let edges = match m.format {
        MeshFormat::Obj | MeshFormat::Stl if triangles => EdgeSelection::FEATURES,
        _ => EdgeSelection::All,
    };
    Model::new(m.name, m.mesh).with_edges(edges)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_format_gets_its_edges() {
        let tetra = "4 4 12\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 1 2 3\n3 1 4 2\n3 2 4 3\n3 3 4 1\n";
        let options = LoadOptions::default();
        let geo = load_bytes(tetra.as_bytes(), "geo", Path::new("t.geo"), &options).unwrap();
        assert_eq!(geo[0].name, "t");
        assert_eq!(geo[0].edges, EdgeSelection::All, "a .geo keeps every edge");
        let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
        let tri = load_bytes(obj.as_bytes(), "obj", Path::new("t.obj"), &options).unwrap();
        assert_eq!(tri[0].edges, EdgeSelection::FEATURES, "triangles: features");
        let quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
        let poly = load_bytes(quad.as_bytes(), "obj", Path::new("q.obj"), &options).unwrap();
        assert_eq!(poly[0].edges, EdgeSelection::All, "polygons: every edge");
    }
}
