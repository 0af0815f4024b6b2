//! Raster primitives for the PNG preview: a frame buffer and the seed's generators.
//!
//! **Pixel coordinates.** As in the seed (PIXELS), pixel `(i, j)` is column `i` counted from the
//! left and row `j` counted from the **bottom**, both 0-based here (the seed starts at 1). The
//! continuous device plane has pixel `(i, j)` covering `[i, i+1) × [j, j+1)`, its centre at
//! `(i + ½, j + ½)`; the DDA addresses pixels by their centres at integer coordinates (its `+.5`
//! rounding), so a continuous point `p` is handed to it as `p − (½, ½)`. Only the PNG encoder
//! turns rows over (PNG rows run top to bottom).
//!
//! - [`dda_line`]: the symmetric digital differential analyser of LISTADO 1, step for step.
//! - [`dda_arc`]: the seed's DDA arc generator (GENERACIÓN DE CURVAS), used for round pen tips.
//! - [`fill_polygon`]: scanline polygon fill, non-zero or even-odd, with opacity.
//! - [`dash_polyline`]: splits a path into dashes the way SVG's `stroke-dasharray` does.

mod arc;
mod dash;
mod dda;
mod frame_buffer;
mod scanline;

pub use arc::dda_arc;
pub use dash::dash_polyline;
pub use dda::dda_line;
pub use frame_buffer::FrameBuffer;
pub use scanline::{fill_polygon, FillRule};
