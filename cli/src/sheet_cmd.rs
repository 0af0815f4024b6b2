//! `trazo sheet MODEL -o OUT`: a technical drawing sheet with the standard views at a true scale.

use crate::choices::choice;
use crate::choices::{EdgesArg, SheetHidden};
use crate::output::OutputArgs;
use crate::warnings::Warnings;
use clap::Args;
use std::path::PathBuf;
use std::time::{SystemTime, UNIX_EPOCH};
use trazo::drawing::scale::{ScaleChoice, Units};
use trazo::model::LoadOptions;
use trazo::render::scene_file::{CameraEntry, PageEntry, SceneFile, MAX_SCENE_BYTES};
use trazo::scene::load;
use trazo::scene::{EdgeSelection, Scene};
use trazo::sheet::{
    make_sheet, parse_views, Method, SheetFormat, SheetOptions, SheetSize, TitleFields,
};
use trazo::{Error, Result};

/// Arguments of `trazo sheet`. The sheet size is `--page` (A4 … A0), in the ISO 5457 orientation
/// (A4 portrait, larger sizes landscape) unless `--landscape` or `--portrait` says otherwise.
#[derive(Args, Debug)]
pub struct SheetArgs {
    /// The model: a .geo, .obj or .stl file, or a .json scene file (its models; a camera, page,
    /// rotation, hidden mode or culling set in it is refused).
    pub model: PathBuf,
    /// Views, comma-separated: front, top, left, right, bottom, rear, side (the side view right
    /// of the front), iso.
    #[arg(long, default_value = "front,top,side,iso")]
    pub views: String,
    /// Projection method.
    #[arg(long, value_parser = choice::<Method>(), default_value = "first")]
    pub method: Method,
    /// Scale of the views: auto (the largest ISO 5455 scale at which they fit) or PAPER:MODEL.
    #[arg(long, default_value = "auto", allow_hyphen_values = true)]
    pub scale: String,
    /// Scale of the isometric view: auto (the scale of the other views) or PAPER:MODEL, then
    /// lettered below the view.
    #[arg(long, default_value = "auto", allow_hyphen_values = true)]
    pub iso_scale: String,
    /// Units of the model's coordinates.
    #[arg(long, value_parser = choice::<Units>(), default_value_t = Units::Millimetre)]
    pub units: Units,
    /// Portrait orientation (default: A4 portrait, A3 … A0 landscape).
    #[arg(long, conflicts_with = "landscape")]
    pub portrait: bool,
    /// Hidden edges.
    #[arg(long, value_enum, default_value_t = SheetHidden::Dashed)]
    pub hidden: SheetHidden,
    /// Title (title block).
    #[arg(long)]
    pub title: Option<String>,
    /// Drawing number.
    #[arg(long)]
    pub number: Option<String>,
    /// Who drew it.
    #[arg(long)]
    pub author: Option<String>,
    /// Date of issue (default: today, UTC, or the date of SOURCE_DATE_EPOCH when set).
    #[arg(long)]
    pub date: Option<String>,
    /// Sheet number, `n/m` (default 1/1).
    #[arg(long)]
    pub sheet_number: Option<String>,
    /// Title block fields from a JSON object (title, number, author, date, sheet); flags win.
    #[arg(long, value_name = "FILE.json")]
    pub fields: Option<PathBuf>,
    /// Edges drawn.
    #[arg(long, value_enum, default_value_t = EdgesArg::Auto)]
    pub edges: EdgesArg,
    /// Crease angle for feature edges, degrees.
    #[arg(long, default_value_t = 30.0)]
    pub crease: f64,
    /// Weld vertices closer than this distance (model units).
    #[arg(long, default_value_t = 0.0)]
    pub weld: f64,
    /// Drop degenerate faces instead of refusing the file.
    #[arg(long)]
    pub skip_degenerate: bool,
    /// Warnings become errors: faces collapsed by --weld, a writer's warning — the command then
    /// exits non-zero and writes nothing.
    #[arg(long)]
    pub strict: bool,
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Runs the command.
pub fn run(args: SheetArgs) -> Result<()> {
    refuse_page_options(&args)?;
    let method = args.method;
    let views = parse_views(&args.views, method)?;
    let scale: ScaleChoice = args.scale.parse()?;
    let units = args.units;
    let iso_scale = match args.iso_scale.parse::<ScaleChoice>()? {
        ScaleChoice::Auto => None,
        ScaleChoice::Fixed(s) => Some(s),
    };
    if iso_scale.is_some() && !views.iter().any(|v| v.is_pictorial()) {
        return Err(Error::invalid(
            "iso-scale",
            "the views have no isometric view (add iso to --views)",
        ));
    }
    let size: SheetSize = args.out.page.parse()?;
    let mut format = SheetFormat::standard(size);
    if args.out.landscape {
        format.landscape = true;
    }
    if args.portrait {
        format.landscape = false;
    }
    let hidden = args.hidden == SheetHidden::Dashed;
    let mut fields = match &args.fields {
        Some(path) => TitleFields::read(path)?,
        None => TitleFields::default(),
    };
    let flags = TitleFields {
        title: args.title.clone().unwrap_or_default(),
        number: args.number.clone().unwrap_or_default(),
        author: args.author.clone().unwrap_or_default(),
        date: args.date.clone().unwrap_or_default(),
        sheet: args.sheet_number.clone().unwrap_or_default(),
    };
    fields = fields.overridden_by(&flags);
    if fields.date.is_empty() {
        fields.date = today()?;
    }
    if fields.sheet.is_empty() {
        fields.sheet = "1/1".into();
    }
    if !(args.weld.is_finite() && args.weld >= 0.0) {
        return Err(Error::invalid(
            "weld",
            format!("{}: expected a finite number ≥ 0", args.weld),
        ));
    }
    let load_options = LoadOptions::default()
        .with_weld_tolerance(args.weld)
        .with_skip_degenerate(args.skip_degenerate);
    if !(args.crease.is_finite() && (0.0..=180.0).contains(&args.crease)) {
        return Err(Error::invalid(
            "crease",
            format!("{}: expected 0 to 180 degrees", args.crease),
        ));
    }
    let features = EdgeSelection::Features {
        crease_degrees: args.crease,
    };
    let edges = args.edges.selection(args.crease);
    let is_scene_file = args
        .model
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    let models = if is_scene_file {
        scene_file_models(&args)?
    } else {
        load(&args.model, &load_options)?
    };
    let warnings = Warnings::new(args.strict);
    let mut scene = Scene::new();
    for mut model in models {
        if is_scene_file && edges.is_none() {
            // The scene file's own edge choice stands unless --edges says otherwise.
            scene = scene.with_model(model);
            continue;
        }
        match (edges, model.edges) {
            (Some(e), _) => model.edges = e,
            (None, EdgeSelection::Features { .. }) => model.edges = features,
            (None, EdgeSelection::All) => {}
        }
        scene = scene.with_model(model);
    }
    let welding = if is_scene_file {
        "welding (the scene file's 'weld')".to_string()
    } else {
        crate::warnings::weld_flag(args.weld)
    };
    warnings.dropped_faces(&scene, &args.model, &welding)?;
    let options = SheetOptions::default()
        .with_views(views)
        .with_method(method)
        .with_scale(scale)
        .with_units(units)
        .with_format(format)
        .with_hidden(hidden)
        .with_fields(fields)
        .with_iso_scale(iso_scale);
    let sheet = make_sheet(&scene, &options).map_err(|e| match e {
        Error::Invalid { what, message } => {
            Error::invalid(what, format!("{}: {message}", args.model.display()))
        }
        other => other,
    })?;
    for note in &sheet.notes {
        eprintln!("trazo: note: {note}");
    }
    let what = format!("{} sheet", args.out.page);
    args.out
        .check_fixed_page_on_plotter(&sheet.drawing, &what)?;
    args.out.write_warning(&sheet.drawing, warnings)
}

/// The models of a JSON scene file, placed and styled as the file says. A sheet draws its own
/// standard views on its own ISO sheet, so the scene's settings that a sheet cannot use — camera,
/// whole-scene rotation, page, hidden-line mode, culling — are refused when set, as are the
/// loading flags that belong to the scene's model entries.
fn scene_file_models(args: &SheetArgs) -> Result<Vec<trazo::scene::Model>> {
    let path = &args.model;
    let bytes = trazo::input_text::read_bytes(path, MAX_SCENE_BYTES)?;
    let text = trazo::input_text::text(&bytes, path)?;
    let file = SceneFile::from_json(text, path)?;
    let refuse = |key: &str, why: &str| {
        Error::invalid(
            "scene",
            format!("{}: \"{key}\" is set, but {why}", path.display()),
        )
    };
    let views = "a sheet draws its own standard views (--views, --method)";
    if file.camera != CameraEntry::default() {
        return Err(refuse("camera", views));
    }
    if file.rotate != [0.0; 3] {
        return Err(refuse(
            "rotate",
            "a sheet looks along the model's axes; place the model with its own transform",
        ));
    }
    if file.page != PageEntry::default() {
        return Err(refuse(
            "page",
            "a sheet is an ISO 5457 sheet (--page A4…A0, --landscape, --portrait)",
        ));
    }
    if file.hidden != "remove" {
        return Err(refuse(
            "hidden",
            "a sheet's hidden lines are set by --hidden",
        ));
    }
    if file.cull {
        return Err(refuse("cull", "a sheet's views see every face"));
    }
    let flags = [
        (args.weld != 0.0, "--weld"),
        (args.skip_degenerate, "--skip-degenerate"),
        (args.crease != 30.0, "--crease"),
    ];
    if let Some((_, flag)) = flags.iter().find(|(given, _)| *given) {
        return Err(Error::invalid(
            "scene",
            format!(
                "{}: {flag} does not apply to a scene file; set it in the scene's model entries",
                path.display()
            ),
        ));
    }
    let base = path.parent().unwrap_or(std::path::Path::new(""));
    let (scene, _) = file.build(path, Some(base))?;
    Ok(scene.models)
}

/// The shared output options that a sheet cannot honour: `--margin` (the ISO 5457 frame fixes
/// the margins: 20 mm filing margin, 10 mm elsewhere). Every other output option works as for
/// the other commands (precision, canonical, optimize, dpi, device, paper, relative, max-pairs).
fn refuse_page_options(args: &SheetArgs) -> Result<()> {
    if args.out.margin != 10.0 {
        return Err(Error::invalid(
            "margin",
            format!(
                "{} mm: a drawing sheet's margins are fixed by its ISO 5457 frame \
                 (20 mm filing margin, 10 mm elsewhere); leave --margin out",
                args.out.margin
            ),
        ));
    }
    Ok(())
}

/// Today's date (UTC) as YYYY-MM-DD, or that of `SOURCE_DATE_EPOCH` when set (reproducible
/// builds' convention), so that a build can fix the bytes of its sheets.
fn today() -> Result<String> {
    let seconds = match std::env::var("SOURCE_DATE_EPOCH") {
        Ok(v) => v.trim().parse::<i64>().map_err(|_| {
            Error::invalid(
                "SOURCE_DATE_EPOCH",
                format!("'{v}': expected whole seconds since 1970"),
            )
        })?,
        Err(_) => SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map_or(0, |d| d.as_secs() as i64),
    };
    let (y, m, d) = civil_from_days(seconds.div_euclid(86_400));
    Ok(format!("{y:04}-{m:02}-{d:02}"))
}

/// The proleptic Gregorian date of a day count from 1970-01-01 (H. Hinnant's algorithm).
fn civil_from_days(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let y = yoe + era * 400 + i64::from(m <= 2);
    (y, m, d)
}

#[cfg(test)]
mod tests {
    use super::civil_from_days;

    #[test]
    fn dates() {
        assert_eq!(civil_from_days(0), (1970, 1, 1));
        assert_eq!(civil_from_days(20_803), (2026, 12, 16));
        assert_eq!(civil_from_days(11_016), (2000, 2, 29));
    }
}
