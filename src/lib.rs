//! trazo: exact vector line drawings from 2D and 3D geometry.
#![warn(missing_docs)]

pub mod backend;
pub mod clip;
pub mod curve;
pub mod device;
pub mod drawing;
pub mod error;
pub mod expr;
pub mod geom;
pub mod hidden;
pub mod model;
pub mod optimize;
pub mod painter;
pub mod plot;
pub mod render;
pub mod scene;
pub mod scene_file;
pub mod shade;
pub mod stats;
pub mod surface;
pub mod text;
pub mod view;

pub use error::{Error, Location, Result};
