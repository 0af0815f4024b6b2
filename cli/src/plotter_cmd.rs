//! `trazo plotter`: foreign SVG files in, an optimised plot out.

use clap::{Args, ValueEnum};
use std::path::PathBuf;
use trazo::drawing::PaperSize;
use trazo::input::{self, FillMode, LayerMode, PlaceOptions, SvgReadOptions};
use trazo::output::{OutputOptions, Target};
use trazo::{Error, Result};

/// What to do with filled shapes that have no stroke.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FillArg {
    /// Skip them (with a count on standard error).
    Skip,
    /// Draw their outlines.
    Outline,
}

/// How paths are grouped into layers (one pen each).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum LayersArg {
    /// Inkscape layers when the file has any, else one layer per file.
    Auto,
    /// One layer per stroke colour.
    ByColor,
    /// One layer per file.
    Single,
}

/// Arguments of `trazo plotter`.
#[derive(Args, Debug)]
pub struct PlotterArgs {
    /// SVG files; several files become several layers (pens 1, 2, …).
    #[arg(required = true)]
    pub inputs: Vec<PathBuf>,
    /// Output: .hpgl/.plt, .gcode/.nc, .svg, .pdf, .json, .png (the format follows the extension).
    #[arg(short, long)]
    pub output: PathBuf,
    /// Largest distance between a curve and its polyline, mm on paper.
    #[arg(long, default_value_t = 0.01)]
    pub tolerance: f64,
    /// Filled shapes without a stroke.
    #[arg(long, value_enum, default_value_t = FillArg::Skip)]
    pub fill: FillArg,
    /// Layer grouping.
    #[arg(long, value_enum, default_value_t = LayersArg::Auto)]
    pub layers: LayersArg,
    /// Pen for a layer, LAYER=N (repeatable).
    #[arg(long = "pen", value_name = "LAYER=N")]
    pub pens: Vec<String>,
    /// Page: A0 to A5, letter, legal, tabloid or WxH in mm. Default: the SVG's own size.
    #[arg(long)]
    pub page: Option<String>,
    /// Landscape orientation of --page.
    #[arg(long, requires = "page")]
    pub landscape: bool,
    /// Scale the drawing to fill the page inside --margin, centred.
    #[arg(long)]
    pub fit: bool,
    /// Centre the drawing on the page without scaling.
    #[arg(long)]
    pub center: bool,
    /// Scale factor (about the top-left corner).
    #[arg(long)]
    pub scale: Option<f64>,
    /// Rotate the drawing clockwise: 0 or 90 degrees.
    #[arg(long, default_value = "0", value_parser = ["0", "90"])]
    pub rotate: String,
    /// Margin for --fit, mm.
    #[arg(long, default_value_t = 10.0)]
    pub margin: f64,
    /// Skip the plotter stage (dedupe, join, sort).
    #[arg(long)]
    pub no_optimize: bool,
    /// Order paths by greedy nearest neighbour only (no 2-opt improvement).
    #[arg(long)]
    pub greedy_order: bool,
    /// Plotter: an HPGL profile (hp7475a, hp7550a, roland-dxy, hp7585b), for .gcode a G-code
    /// profile (grbl-servo, the default there, or grbl-z), or NAME@FILE.json.
    #[arg(long)]
    pub device: Option<String>,
    /// HPGL paper name on the device (default: the device's first).
    #[arg(long)]
    pub paper: Option<String>,
    /// Decimals in output coordinates (mm) for SVG and JSON.
    #[arg(long, default_value_t = 3)]
    pub precision: u32,
}

fn parse_pen(s: &str) -> Result<(String, u32)> {
    let bad = || Error::invalid("pen", format!("'{s}': expected LAYER=N with N ≥ 1"));
    let (name, n) = s.rsplit_once('=').ok_or_else(bad)?;
    let n: u32 = n.trim().parse().map_err(|_| bad())?;
    if n == 0 || name.is_empty() {
        return Err(bad());
    }
    Ok((name.to_string(), n))
}

pub fn run(args: PlotterArgs) -> Result<()> {
    let read = SvgReadOptions::default()
        .with_tolerance(args.tolerance)
        .with_fill(match args.fill {
            FillArg::Skip => FillMode::Skip,
            FillArg::Outline => FillMode::Outline,
        })
        .with_layers(match args.layers {
            LayersArg::Auto => LayerMode::Auto,
            LayersArg::ByColor => LayerMode::ByColor,
            LayersArg::Single => LayerMode::Single,
        });
    let pens = args
        .pens
        .iter()
        .map(|s| parse_pen(s))
        .collect::<Result<Vec<_>>>()?;
    let page = match &args.page {
        Some(p) => {
            let (w, h) = p.parse::<PaperSize>()?.dimensions();
            Some(if args.landscape {
                (w.max(h), w.min(h))
            } else {
                (w, h)
            })
        }
        None => None,
    };
    let mut documents = Vec::with_capacity(args.inputs.len());
    for path in &args.inputs {
        let doc = input::read_svg_file(path, &read)?;
        report(path, &doc.report);
        documents.push(doc);
    }
    let placed = input::place(
        &documents,
        &PlaceOptions::default()
            .with_page(page)
            .with_fit(args.fit)
            .with_center(args.center)
            .with_scale(args.scale)
            .with_rotate(args.rotate == "90")
            .with_margin(args.margin)
            .with_pens(pens),
    )?;
    for w in &placed.warnings {
        eprintln!("trazo: warning: {w}");
    }
    // The plotter stage runs for every format here (the command's job is a plot).
    let writing = OutputOptions::default()
        .with_precision(args.precision)
        .with_optimize(Some(!args.no_optimize))
        .with_improve_order(!args.greedy_order)
        .with_device(args.device)
        .with_paper(args.paper);
    crate::output::write_reported(
        &placed.drawing,
        &Target::from_arg(&args.output),
        &writing,
        crate::warnings::Warnings::new(false),
    )
}

/// One line on standard error for each kind of element that was not drawn as asked.
fn report(path: &std::path::Path, r: &input::SvgReport) {
    let p = path.display();
    if r.fill_only_skipped > 0 {
        eprintln!(
            "trazo: {p}: {} filled shape(s) without a stroke skipped (--fill outline draws them)",
            r.fill_only_skipped
        );
    }
    if r.texts_without_font > 0 {
        eprintln!(
            "trazo: {p}: {} text element(s) not drawn: no font found (convert text to paths)",
            r.texts_without_font
        );
    }
    if r.images > 0 {
        eprintln!(
            "trazo: {p}: {} raster image(s) not drawn (never loaded)",
            r.images
        );
    }
    if r.clips_ignored > 0 {
        eprintln!(
            "trazo: {p}: {} clip path(s) or mask(s) not applied",
            r.clips_ignored
        );
    }
}
