//! `trazo render MODEL -o OUT`: a 3D model drawn with hidden lines.

use crate::choices::choice;
use crate::choices::EdgesArg;
use crate::output::OutputArgs;
use crate::warnings::Warnings;
use clap::Args;
use std::path::Path;
use std::path::PathBuf;
use trazo::drawing::scale::{ScaleChoice, Units};
use trazo::drawing::Color;
use trazo::geom::Point3;
use trazo::painter::render_filled;
use trazo::painter::shade::Lighting;
use trazo::render::scene_file::{
    load_scene, CameraEntry, EdgesEntry, ModelEntry, PageEntry, SceneFile,
};
use trazo::render::{render_with_progress, HiddenMode};
use trazo::scene::Scene;
use trazo::view::ViewPreset;
use trazo::{Error, Result};

/// Arguments of `trazo render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// The model: a .geo (the seed's format), .obj or .stl file, or a .json scene file (which
    /// then sets the view, rotations, page, hidden mode and culling itself).
    pub model: PathBuf,
    /// The view (a preset fitted to the model).
    #[arg(long, value_parser = choice::<ViewPreset>(), ignore_case = true, default_value_t = ViewPreset::Isometric)]
    pub view: ViewPreset,
    /// Rotation about x, degrees (applied first; LISTADO 7 asks for its angles in this order).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub rotate_x: f64,
    /// Rotation about y, degrees (applied second).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub rotate_y: f64,
    /// Rotation about z, degrees (applied last).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub rotate_z: f64,
    /// Hidden lines.
    #[arg(long, value_parser = choice::<HiddenMode>(), default_value_t = HiddenMode::Remove)]
    pub hidden: HiddenMode,
    /// Edges drawn.
    #[arg(long, value_enum, default_value_t = EdgesArg::Auto)]
    pub edges: EdgesArg,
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
    /// Weld vertices closer than this distance (model units); 0 welds equal positions only.
    #[arg(long, default_value_t = 0.0)]
    pub weld: f64,
    /// Drop degenerate faces (collinear or repeated vertices, common in exported STL) instead of
    /// refusing the file.
    #[arg(long)]
    pub skip_degenerate: bool,
    /// Drawing scale PAPER:MODEL (1:2, 2:1, …), `auto` (the largest ISO 5455 scale that fits)
    /// or `fit` (default: fill the page at whatever scale that takes).
    #[arg(long, default_value = "fit", allow_hyphen_values = true)]
    pub scale: String,
    /// Units of the model's coordinates for --scale.
    #[arg(long, value_parser = choice::<Units>(), default_value_t = Units::Millimetre)]
    pub units: Units,
    /// Print the JSON scene this command line describes and exit (no -o needed).
    #[arg(long)]
    pub dump_scene: bool,
    /// Warnings become errors: faces collapsed by --weld, a blank page, a writer's warning —
    /// the command then exits non-zero and writes nothing.
    #[arg(long)]
    pub strict: bool,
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
        refuse_scene_flags(&args)?;
        let (scene, options) = load_scene(&args.model)?;
        // The plotter margin rule applies to the scene's page as to the command line's.
        let page = args.out.plotter_page(options.page)?;
        (scene, options.with_page(page))
    } else {
        let file = scene_file(&args)?;
        if args.dump_scene {
            let unsaved = [
                (args.fill.is_some(), "--fill"),
                (!args.light.is_empty(), "--light"),
                (args.lighting.is_some(), "--lighting"),
                (args.opacity.is_some(), "--opacity"),
                (args.intersections, "--intersections"),
                (args.scale != "fit", "--scale"),
                (args.units != Units::Millimetre, "--units"),
            ];
            for (_, flag) in unsaved.iter().filter(|(given, _)| *given) {
                eprintln!("trazo: {flag} is not part of a scene file and is not in the dump");
            }
            return crate::stdout::write(file.to_json().as_bytes());
        }
        file.build(Path::new("<command line>"), Some(Path::new("")))?
    };
    if args.dump_scene {
        return Err(Error::invalid(
            "--dump-scene",
            "the input is already a scene file",
        ));
    }
    let warnings = Warnings::new(args.strict);
    let welding = if is_scene {
        "welding (the scene file's 'weld')".to_string()
    } else {
        crate::warnings::weld_flag(args.weld)
    };
    warnings.dropped_faces(&scene, &args.model, &welding)?;
    let mut options = options.with_intersections(args.intersections);
    let units = args.units;
    if args.scale != "fit" {
        options = options.with_scale(args.scale.parse::<ScaleChoice>()?, units);
    }
    match lighting_of(&args, &scene, warnings)? {
        None => {
            let rendered =
                render_with_progress(&scene, &options, &crate::progress::bar("hidden lines"))
                    .map_err(|e| naming_the_model(e, &args.model))?;
            warn_if_blank(
                &scene,
                rendered.stats.visible_pieces + rendered.stats.hidden_pieces,
                warnings,
            )?;
            let written = args.out.write_warning(&rendered.drawing, warnings);
            // The process ends after this: the operating system takes the memory back at once,
            // where dropping a drawing of 100k polylines one by one costs 5 % of the command.
            std::mem::forget(rendered);
            std::mem::forget(scene);
            written
        }
        Some((scene, lighting)) => {
            let painted = render_filled(&scene, &options, lighting.as_ref())
                .map_err(|e| naming_the_model(e, &args.model))?;
            args.out.write_warning(&painted.drawing, warnings)
        }
    }
}

/// For filled output (`--fill`, `--light`, `--lighting`, `--opacity`): the scene with the fill
/// colour and opacity applied, and the lighting; `None` for line drawings.
fn lighting_of(
    args: &RenderArgs,
    scene: &Scene,
    warnings: Warnings,
) -> Result<Option<(Scene, Option<Lighting>)>> {
    let filled = args.fill.is_some()
        || !args.light.is_empty()
        || args.lighting.is_some()
        || args.opacity.is_some();
    if !filled {
        return Ok(None);
    }
    if args.out.is_plotter() {
        warnings
            .warn("a pen plotter cannot paint fills: plotting the hidden-line drawing instead")?;
        return Ok(None);
    }
    if args.hidden != HiddenMode::Remove {
        warnings.warn(format!(
            "--hidden {} has no effect on filled output (faces paint over what they hide)",
            args.hidden.name()
        ))?;
    }
    let mut scene = scene.clone();
    if let Some(colour) = &args.fill {
        let colour = colour.parse::<Color>()?;
        scene.models.iter_mut().for_each(|m| m.fill = colour);
    }
    if let Some(opacity) = args.opacity {
        if !(opacity.is_finite() && (0.0..=1.0).contains(&opacity)) {
            return Err(Error::invalid(
                "opacity",
                format!("{opacity}: expected 0 to 1"),
            ));
        }
        scene.models.iter_mut().for_each(|m| m.opacity = opacity);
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
        let bounds = scene
            .models
            .iter()
            .filter_map(|m| m.mesh.bounds())
            .reduce(|a, b| (a.0.min(b.0), a.1.max(b.1)));
        let centre = bounds.map_or(Point3::ZERO, |(lo, hi)| (lo + hi) / 2.0);
        let simple = Lighting::simple(&positions, centre);
        lighting = Some(match lighting {
            Some(mut l) => {
                l.lights.extend(simple.lights);
                l
            }
            None => simple,
        });
    }
    Ok(Some((scene, lighting)))
}

/// A render error about the scene (a view that overflows for a model of 1e154 units) names the
/// input file it came from.
fn naming_the_model(e: Error, model: &Path) -> Error {
    match e {
        Error::Invalid { what, message } => {
            Error::invalid(what, format!("{message} (rendering {})", model.display()))
        }
        other => other,
    }
}

/// A blank page is a legal result (everything culled or clipped), but never a silent one: say
/// why when nothing is drawn.
fn warn_if_blank(scene: &Scene, drawn: usize, warnings: Warnings) -> Result<()> {
    if drawn > 0 {
        return Ok(());
    }
    let faces: usize = scene.models.iter().map(|m| m.mesh.faces().len()).sum();
    let lines: usize = scene.lines.len();
    let why = if faces == 0 && lines == 0 {
        "the models have no faces (none in the file, or all dropped as degenerate or collapsed by --weld)".to_string()
    } else {
        format!("{faces} face(s) and {lines} line(s), none visible in this view")
    };
    warnings.warn(format!("the page is blank: {why}"))
}

/// A scene file sets the view, rotations, hidden mode, culling, edges, welding and page itself:
/// the same flags on the command line are an error, never silently dropped.
fn refuse_scene_flags(args: &RenderArgs) -> Result<()> {
    let out = &args.out;
    let given: Vec<&str> = [
        (args.view != ViewPreset::Isometric, "--view"),
        (args.rotate_x != 0.0, "--rotate-x"),
        (args.rotate_y != 0.0, "--rotate-y"),
        (args.rotate_z != 0.0, "--rotate-z"),
        (args.hidden != HiddenMode::Remove, "--hidden"),
        (args.edges != EdgesArg::Auto, "--edges"),
        (args.crease != 30.0, "--crease"),
        (args.cull, "--cull"),
        (args.weld != 0.0, "--weld"),
        (args.skip_degenerate, "--skip-degenerate"),
        (out.page != "A4", "--page"),
        (out.landscape, "--landscape"),
        (out.margin != 10.0, "--margin"),
    ]
    .into_iter()
    .filter_map(|(given, flag)| given.then_some(flag))
    .collect();
    if given.is_empty() {
        return Ok(());
    }
    Err(Error::invalid(
        "render",
        format!(
            "{}: {} set in the scene file (camera, rotate, hidden, cull, models, page), not on the command line",
            args.model.display(),
            given.join(", ")
        ),
    ))
}

/// The scene file this command line describes (model path made absolute, so the dump works
/// from any folder).
fn scene_file(args: &RenderArgs) -> Result<SceneFile> {
    let page_setup = args.out.page_setup()?;
    let edges = match args.edges {
        EdgesArg::Auto => None,
        EdgesArg::All => Some(EdgesEntry::All),
        EdgesArg::Features => Some(EdgesEntry::Features),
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
        skip_degenerate: args.skip_degenerate,
        edges,
        crease: (edges != Some(EdgesEntry::All) && args.crease != 30.0).then_some(args.crease),
        ..Default::default()
    };
    let preset = args.view;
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
            margin: page_setup.margin,
        },
        hidden: args.hidden.name().to_string(),
        cull: args.cull,
    })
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
