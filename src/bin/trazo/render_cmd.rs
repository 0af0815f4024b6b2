//! `trazo render MODEL -o OUT`: a 3D model drawn with hidden lines.

use crate::output::OutputArgs;
use clap::Args;
use std::path::Path;
use std::path::PathBuf;
use trazo::render::render;
use trazo::scene_file::{load_scene, CameraEntry, EdgesEntry, ModelEntry, PageEntry, SceneFile};
use trazo::view::ViewPreset;
use trazo::{Error, Result};

/// Arguments of `trazo render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// The model: a .geo (the seed's format), .obj or .stl file, or a .json scene file (which
    /// then sets the view, rotations, page, hidden mode and culling itself).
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
    /// Edges drawn: auto (features for triangle meshes, all for polygon meshes), all (every
    /// polygon edge) or features (boundaries, creases, silhouettes).
    #[arg(long, default_value = "auto")]
    pub edges: String,
    /// Crease angle for --edges features, degrees.
    #[arg(long, default_value_t = 30.0)]
    pub crease: f64,
    /// Cull back faces (closed, consistently oriented models only).
    #[arg(long)]
    pub cull: bool,
    /// Weld vertices closer than this distance (model units); 0 welds equal positions only.
    #[arg(long, default_value_t = 0.0)]
    pub weld: f64,
    /// Print the JSON scene this command line describes and exit (-o is then not written).
    #[arg(long)]
    pub dump_scene: bool,
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Runs the command.
pub fn run(args: RenderArgs) -> Result<()> {
    let is_scene = args
        .model
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let (scene, options) = if is_scene {
        load_scene(&args.model)?
    } else {
        let file = scene_file(&args)?;
        if args.dump_scene {
            print!("{}", file.to_json());
            return Ok(());
        }
        file.build(Path::new("<command line>"), Some(Path::new("")))?
    };
    if args.dump_scene {
        return Err(Error::invalid(
            "--dump-scene",
            "the input is already a scene file",
        ));
    }
    let rendered = render(&scene, &options)?;
    args.out.write(&rendered.drawing)
}

/// The scene file this command line describes (model path made absolute, so the dump works
/// from any folder).
fn scene_file(args: &RenderArgs) -> Result<SceneFile> {
    args.out.page_setup()?;
    let edges = match args.edges.as_str() {
        "auto" => None,
        "all" => Some(EdgesEntry::All),
        "features" => Some(EdgesEntry::Features),
        other => {
            return Err(Error::invalid(
                "edges",
                format!("'{other}': expected auto, all or features"),
            ))
        }
    };
    if !(args.weld.is_finite() && args.weld >= 0.0) {
        return Err(Error::invalid(
            "weld",
            format!("{}: expected a finite number ≥ 0", args.weld),
        ));
    }
    let file = std::path::absolute(&args.model).map_err(|e| Error::io(&args.model, e))?;
    let model = ModelEntry {
        file: Some(file),
        weld: args.weld,
        edges,
        crease: (edges != Some(EdgesEntry::All) && args.crease != 30.0).then_some(args.crease),
        ..Default::default()
    };
    let preset: ViewPreset = args.view.parse()?;
    Ok(SceneFile {
        models: vec![model],
        camera: CameraEntry {
            preset: Some(preset.to_string()),
            ..Default::default()
        },
        rotate: [args.rotate_x, args.rotate_y, args.rotate_z],
        page: PageEntry {
            size: args.out.page.clone(),
            landscape: args.out.landscape,
            margin: args.out.margin,
        },
        hidden: args.hidden.clone(),
        cull: args.cull,
    })
}
