//! `trazo render MODEL -o OUT`: a 3D model drawn with hidden lines.

use crate::output::OutputArgs;
use clap::Args;
use std::path::PathBuf;
use trazo::drawing::Color;
use trazo::geom::Point3;
use trazo::model::{read_geo, GeoLimits};
use trazo::painter::render_filled;
use trazo::render::{render_with_progress, HiddenMode, RenderOptions};
use trazo::scene::{EdgeSelection, Model, Scene};
use trazo::shade::Lighting;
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
    /// Fill the faces, painted far to near (BSP painter's algorithm), with this colour
    /// (#rrggbb or a name; default light grey). Implied by --light, --lighting and --opacity.
    #[arg(long, num_args = 0..=1, default_missing_value = "#ebebeb", value_name = "COLOUR")]
    pub fill: Option<String>,
    /// A point light at x,y,z (world coordinates); repeat for several. Shades the faces.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub light: Vec<String>,
    /// Lighting description (ambient, constant, lights, material) as JSON. Shades the faces.
    #[arg(long, value_name = "FILE.json")]
    pub lighting: Option<PathBuf>,
    /// Opacity of the filled faces, 0 to 1.
    #[arg(long)]
    pub opacity: Option<f64>,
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
    let mut model = Model::new(name, mesh).with_edges(edges);
    let options = RenderOptions::default()
        .with_preset(preset)
        .with_rotation([args.rotate_x, args.rotate_y, args.rotate_z])
        .with_page(page)
        .with_hidden(hidden)
        .with_cull(args.cull)
        .with_intersections(args.intersections);
    let filled = args.fill.is_some()
        || !args.light.is_empty()
        || args.lighting.is_some()
        || args.opacity.is_some();
    if !filled {
        let scene = Scene::new().with_model(model);
        let rendered =
            render_with_progress(&scene, &options, &crate::progress::bar("hidden lines"))?;
        return args.out.write(&rendered.drawing);
    }
    if let Some(colour) = &args.fill {
        model.fill = colour.parse::<Color>()?;
    }
    if let Some(opacity) = args.opacity {
        if !(opacity.is_finite() && (0.0..=1.0).contains(&opacity)) {
            return Err(Error::invalid(
                "opacity",
                format!("{opacity}: expected 0 to 1"),
            ));
        }
        model.opacity = opacity;
    }
    let mut lighting = match &args.lighting {
        Some(path) => Some(Lighting::read(path)?),
        None => None,
    };
    if !args.light.is_empty() {
        let positions = args
            .light
            .iter()
            .map(|s| parse_point(s))
            .collect::<Result<Vec<_>>>()?;
        let centre = model
            .mesh
            .bounds()
            .map_or(Point3::ZERO, |(lo, hi)| (lo + hi) / 2.0);
        let simple = Lighting::simple(&positions, centre);
        lighting = Some(match lighting {
            Some(mut l) => {
                l.lights.extend(simple.lights);
                l
            }
            None => simple,
        });
    }
    let scene = Scene::new().with_model(model);
    let painted = render_filled(&scene, &options, lighting.as_ref())?;
    args.out.write(&painted.drawing)
}

/// `x,y,z` with finite numbers.
fn parse_point(s: &str) -> Result<Point3> {
    let bad = || {
        Error::invalid(
            "light",
            format!("'{s}': expected x,y,z (three finite numbers)"),
        )
    };
    let parts: Vec<f64> = s
        .split(',')
        .map(|p| p.trim().parse::<f64>().map_err(|_| bad()))
        .collect::<Result<_>>()?;
    match parts.as_slice() {
        [x, y, z] if parts.iter().all(|v| v.is_finite()) => Ok(Point3::new(*x, *y, *z)),
        _ => Err(bad()),
    }
}
