//! Statistics of a drawing file (placeholder, filled below).
