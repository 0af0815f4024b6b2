//! trazo: exact vector line drawings from 2D and 3D geometry.
//!
//! Geometry stays as exact line segments through transform and projection; a triangle-based
//! hidden-line splitter cuts every edge into its visible pieces; backends write SVG, PDF, HPGL,
//! G-code, DXF, JSON and a PNG preview of the resulting page-space [`Drawing`].
//!
//! ```text
//! input ──▶ Scene ──▶ View ──▶ screen (x, y, depth) ──▶ hidden ──▶ Drawing ──▶ output ──▶ file
//! model     scene     view     render::project_scene     hidden     drawing     optimize +
//!                                                                               backend
//! ```
//!
//! The vocabulary is at the root: [`Drawing`], [`Layer`], [`Polyline`], [`Pen`], [`Color`],
//! [`PageSetup`], [`Mesh`], [`Model`], [`Scene`], [`View`], [`ViewPreset`], [`render()`],
//! [`RenderOptions`], [`HiddenMode`], [`Error`]; [`prelude`] brings in the usual jobs' types.
//!
//! - [`geom`]: the seed's points, lines, planes and 2D/3D transforms; [`curve`], [`geom::clip`].
//! - [`model`], [`scene`]: meshes and their readers (`.geo`, OBJ, STL); scenes;
//!   [`render::scene_file`]: scene files.
//! - [`view`]: the seed's viewing parameters and every projection it describes.
//! - [`render`] + [`hidden`]: the line pipeline; [`painter`] (with [`painter::shade`]): filled, lit faces.
//! - [`expr`], [`plot`], [`surface`], [`gnuplot`]: gnuplot's expressions, `plot`, `splot` and
//!   its command language; [`text`].
//! - [`drawing`]: the page; [`output`]: the one way out (plotter stage, device rules, atomic
//!   files) over [`backend`]'s pure writers and [`optimize`]'s plotter stage; [`device`] and
//!   [`send`]: plotters; [`readback`], [`stats`], [`preview`]: plot files read back, measured
//!   and previewed; [`input`]: foreign SVG.
//! - [`sheet`] + [`drawing::scale`]: technical drawing sheets (standard views, ISO frame and title
//!   block) and true scale.
//!
//! # Example
//!
//! A tetrahedron from the seed's `.geo` format, seen in isometric view with its hidden edge
//! dashed, written as SVG through the output stage:
//!
//! ```
//! use trazo::backend::Format;
//! use trazo::model::{parse_geo, GeoLimits};
//! use trazo::output::{drawing_bytes, OutputOptions};
//! use trazo::{render, HiddenMode, Model, RenderOptions, Scene, ViewPreset};
//!
//! let geo = "4 4 12\n0 0 0\n3 0 0\n1.5 2.6 0\n1.5 0.87 2.45\n\
//!            3 1 3 2\n3 1 2 4\n3 2 3 4\n3 3 1 4\n";
//! let mesh = parse_geo(geo, "tetra.geo".as_ref(), &GeoLimits::default())?;
//! let scene = Scene::new().with_model(Model::new("tetra", mesh));
//! let options = RenderOptions::default()
//!     .with_preset(ViewPreset::Isometric)
//!     .with_hidden(HiddenMode::Dashed);
//! let rendered = render(&scene, &options)?;
//! assert_eq!(rendered.stats.edges, 6);
//! let visible = rendered.drawing.layer("visible").unwrap().polylines.len();
//! let hidden = rendered.drawing.layer("hidden").unwrap().polylines.len();
//! assert_eq!(visible + hidden, 6, "every edge is either seen or dashed, here whole");
//! // The way every front end writes: here SVG in memory (`output::write_drawing` for a file).
//! let (svg, report) = drawing_bytes(&rendered.drawing, Format::Svg, &OutputOptions::default())?;
//! assert!(svg.starts_with(b"<?xml"));
//! assert!(report.warnings.is_empty());
//! # Ok::<(), trazo::Error>(())
//! ```
#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod backend;
mod choice;
pub mod curve;
pub mod device;
pub mod drawing;
mod error;
pub mod expr;
pub mod geom;
pub mod gnuplot;
pub mod hidden;
pub mod input;
pub mod input_text;
pub mod limits;
pub mod model;
mod number;
pub mod optimize;
pub mod output;
pub mod painter;
pub mod plot;
pub mod prelude;
pub mod preview;
pub mod readback;
pub mod render;
pub mod scene;
pub mod send;
pub mod sheet;
pub mod stats;
pub mod surface;
pub mod text;
pub mod view;

pub use choice::Choice;
pub use drawing::{Color, Drawing, Layer, PageSetup, PaperSize, Pen, Polyline};
pub use error::{Error, Location, Result};
pub use geom::{Point2, Point3};
pub use model::Mesh;
pub use render::{render, HiddenMode, RenderOptions};
pub use scene::{Model, Scene};
pub use view::{View, ViewPreset};
