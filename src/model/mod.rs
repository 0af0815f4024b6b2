//! Models: polygon meshes, their readers, and the scene that groups them.
//!
//! A [`Mesh`] is a list of vertices and of faces given as vertex-index polygons. Every reader
//! documents the winding its files use ([`Winding`]); back-face culling needs it.

mod geo;
mod mesh;
mod primitives;

pub use geo::{parse_geo, read_geo, GeoLimits};
pub use mesh::{Mesh, Winding};
pub use primitives::icosphere;
