//! What every reader is given: [`LoadOptions`] (limits, weld tolerance, degenerate faces) and
//! the name a file gives its model.

use super::geo::GeoLimits;
use crate::error::{Error, Result};
use std::path::Path;

/// Options and limits for the readers. Every limit is checked before memory is reserved for it.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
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

/// One builder a field, for the fields no other method sets.
impl LoadOptions {
    /// With [`LoadOptions::max_vertices`].
    #[must_use]
    pub fn with_max_vertices(mut self, max_vertices: usize) -> Self {
        self.max_vertices = max_vertices;
        self
    }

    /// With [`LoadOptions::max_faces`].
    #[must_use]
    pub fn with_max_faces(mut self, max_faces: usize) -> Self {
        self.max_faces = max_faces;
        self
    }

    /// With [`LoadOptions::max_face_vertices`].
    #[must_use]
    pub fn with_max_face_vertices(mut self, max_face_vertices: usize) -> Self {
        self.max_face_vertices = max_face_vertices;
        self
    }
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
