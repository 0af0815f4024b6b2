//! Foreign drawings read into a [`crate::drawing::Drawing`]: SVG through `usvg`, placed on a
//! page for a pen plotter.
//!
//! [`svg::read_svg_file`] reads one document into flattened polylines in its own frame
//! (mm, y down) with a report of what was skipped; [`layout::place`] puts one or several
//! documents on a page (true size by default; fit, centre, scale, rotate) and clips to it.

pub(crate) mod flatten;
mod fonts;
pub(crate) mod layout;
pub(crate) mod svg;

pub use layout::{place, PlaceOptions, Placed};
pub use svg::{
    read_svg, read_svg_file, FillMode, LayerMode, SvgDocument, SvgLayer, SvgReadOptions, SvgReport,
};
