//! Models: polygon meshes, their readers, and the scene that groups them.
//!
//! A [`Mesh`] is a list of vertices and of faces given as vertex-index polygons. Every reader
//! documents the winding its files use ([`Winding`]); back-face culling needs it. [`load`] picks
//! the reader from a file's extension (`.geo`, `.obj`, `.stl`).

mod geo;
mod load;
mod mesh;
pub mod obj;
mod primitives;
pub mod stl;
pub mod weld;

pub use geo::{parse_geo, read_geo, GeoLimits};
pub use load::{file_stem, load, load_bytes, LoadOptions};
pub use mesh::{Dropped, Faces, Mesh, Winding};
pub use primitives::{icosphere, unit_cube};
