//! trazo: exact vector line drawings from 2D and 3D geometry.
#![warn(missing_docs)]

pub mod backend;
pub mod drawing;
pub mod error;
pub mod expr;
pub mod geom;

pub use error::{Error, Location, Result};
