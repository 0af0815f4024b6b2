//! `trazo render MODEL -o OUT`: a 3D model drawn with hidden lines.

use crate::output::OutputArgs;
use clap::Args;
use std::path::PathBuf;
use trazo::model::{read_geo, GeoLimits};
use trazo::render::{render_with_progress, HiddenMode, RenderOptions};
use trazo::scene::{EdgeSelection, Model, Scene};
use trazo::view::ViewPreset;
use trazo::{Error, Result};

/// Arguments of `trazo render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// The model: a .geo file (the seed's format).
    pub model: PathBuf,
    /// front, top, side, isometric, dimetric, trimetric, cavalier, cabinet, perspective,
    /// perspective1, perspective2, perspective3.
    #[arg(long, default_value = "isometric")]
    pub view: String,
    /// Rotation about x, degrees (applied first, as in LISTADO 7).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub rotate_x: f64,
    /// Rotation about y, degrees (applied second).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub rotate_y: f64,
    /// Rotation about z, degrees (applied last).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub rotate_z: f64,
    /// Hidden lines: remove, dashed (own layer) or none (wire frame).
    #[arg(long, default_value = "remove")]
    pub hidden: String,
    /// Edges drawn: all (every polygon edge) or features (boundaries, creases, silhouettes).
    #[arg(long, default_value = "all")]
    pub edges: String,
    /// Crease angle for --edges features, degrees.
    #[arg(long, default_value_t = 30.0)]
    pub crease: f64,
    /// Cull back faces (closed, consistently oriented models only).
    #[arg(long)]
    pub cull: bool,
    /// Also draw the lines where faces pierce each other.
    #[arg(long)]
    pub intersections: bool,
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Runs the command.
pub fn run(args: RenderArgs) -> Result<()> {
    let page = args.out.page_setup()?;
    let preset: ViewPreset = args.view.parse()?;
    let hidden: HiddenMode = args.hidden.parse()?;
    let edges = match args.edges.as_str() {
        "all" => EdgeSelection::All,
        "features" => {
            if !(args.crease.is_finite() && (0.0..=180.0).contains(&args.crease)) {
                return Err(Error::invalid(
                    "crease",
                    format!("{}: expected 0 to 180 degrees", args.crease),
                ));
            }
            EdgeSelection::Features {
                crease_degrees: args.crease,
            }
        }
        other => {
            return Err(Error::invalid(
                "edges",
                format!("'{other}': expected all or features"),
            ))
        }
    };
    let mesh = read_geo(&args.model, &GeoLimits::default())?;
    let name = args
        .model
        .file_stem()
        .map_or("model".to_string(), |s| s.to_string_lossy().into_owned());
    let scene = Scene::new().with_model(Model::new(name, mesh).with_edges(edges));
    let options = RenderOptions::default()
        .with_preset(preset)
        .with_rotation([args.rotate_x, args.rotate_y, args.rotate_z])
        .with_page(page)
        .with_hidden(hidden)
        .with_cull(args.cull)
        .with_intersections(args.intersections);
    let rendered = render_with_progress(&scene, &options, &crate::progress::bar("hidden lines"))?;
    args.out.write(&rendered.drawing)
}
