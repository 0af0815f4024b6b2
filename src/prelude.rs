//! The types and functions of the usual jobs, in one `use trazo::prelude::*;`: build a scene
//! (or a drawing), render it with exact hidden lines, lay out a sheet at a true scale, optimise
//! for a plotter, write any format.
//!
//! ```
//! use trazo::prelude::*;
//!
//! // A unit cube, seen in isometric view with its hidden edges dashed, written as SVG.
//! let scene = Scene::new().with_model(Model::new("cube", unit_cube()));
//! let options = RenderOptions::default()
//!     .with_preset(ViewPreset::Isometric)
//!     .with_hidden(HiddenMode::Dashed);
//! let rendered = render(&scene, &options)?;
//! assert_eq!(rendered.drawing.layer("visible").unwrap().polylines.len(), 9);
//! // The plotter stage joins the nine visible edges into fewer strokes, ink unchanged.
//! let (plot, report) = optimize(&rendered.drawing, &OptimizeOptions::default())?;
//! assert!((plot.total_length() - rendered.drawing.total_length()).abs() < 1e-9);
//! assert!(report.after.paths < report.before.paths);
//! let svg = svg_string(&plot, &SvgOptions::default());
//! assert!(svg.contains("<path"));
//! # Ok::<(), trazo::Error>(())
//! ```

pub use crate::backend::{
    svg_string, write, write_dxf, write_gcode, write_hpgl, write_pdf, write_svg, DxfOptions,
    Format, GcodeOptions, HpglOptions, Options, PdfOptions, SvgOptions,
};
pub use crate::drawing::scale::{Scale, ScaleChoice, Units};
pub use crate::drawing::{Color, Drawing, Layer, PageSetup, PaperSize, Pen, Polyline};
pub use crate::error::{Error, Result};
pub use crate::geom::{Point2, Point3, Transform2, Transform3};
pub use crate::model::{unit_cube, Faces, LoadOptions, Mesh, Winding};
pub use crate::optimize::{optimize, OptimizeOptions};
pub use crate::painter::render_filled;
pub use crate::render::{render, HiddenMode, RenderOptions, Rendered};
pub use crate::scene::{load, EdgeSelection, Line3, Model, Scene};
pub use crate::sheet::{make_sheet, SheetOptions};
pub use crate::view::{View, ViewPreset};
