//! Models: polygon meshes, their readers, and the scene that groups them.
//!
//! A [`Mesh`] is a list of vertices and of faces given as vertex-index polygons. Every reader
//! documents the winding its files use ([`Winding`]); back-face culling needs it. [`load`] picks
//! the reader from a file's extension (`.geo`, `.obj`, `.stl`).

mod geo;
mod load;
mod mesh;
mod obj;
mod primitives;
mod stl;
mod weld;

pub use geo::{parse_geo, read_geo, GeoLimits};
pub use load::{file_stem, load, load_bytes, LoadOptions};
pub use mesh::{Dropped, Faces, Mesh, Winding};
pub use obj::{parse_obj, write_obj};
pub use primitives::{icosphere, unit_cube};
pub use stl::{parse_stl, write_stl_ascii, write_stl_binary};
pub use weld::{degenerate, is_closed, weld, Welded};
