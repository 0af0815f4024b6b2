//! trazo: exact vector line drawings from 2D and 3D geometry.
#![warn(missing_docs)]

pub mod backend;
pub mod device;
pub mod drawing;
pub mod error;
pub mod geom;
pub mod optimize;
pub mod stats;

pub use error::{Error, Location, Result};
