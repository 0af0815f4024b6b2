//! Polygon meshes and their readers and writers.
//!
//! A [`Mesh`] is a list of vertices and of faces given as vertex-index polygons. Every reader
//! documents the winding its files use ([`Winding`]); back-face culling needs it.
//! [`read_meshes`] picks the reader from a file's extension (`.geo`, `.obj`, `.stl`). This module
//! knows nothing of scenes: `trazo::scene::load` makes scene models of the meshes.

mod geo;
mod identity;
mod load;
mod mesh;
mod obj;
mod options;
mod primitives;
mod stl;
mod weld;

pub use geo::{parse_geo, read_geo, GeoLimits};
pub use load::{read_mesh_bytes, read_meshes, MeshFormat, NamedMesh};
pub use mesh::{Dropped, Faces, Mesh, Winding};
pub use obj::{parse_obj, write_obj};
pub use options::{file_stem, LoadOptions};
pub use primitives::{icosphere, unit_cube};
pub use stl::{parse_stl, write_stl_ascii, write_stl_binary};
pub use weld::{degenerate, is_closed, weld, Welded};
