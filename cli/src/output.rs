//! The output flags shared by every command that writes a drawing, turned into the library's
//! [`OutputOptions`] and [`Target`]; the write itself, its rules and its report are the
//! library's ([`trazo::output`]). What stays here is printing: the report's notes and the
//! writer's warnings on standard error, `--strict` refusing a warning before anything is written.

use clap::Args;
use std::path::PathBuf;
use trazo::backend::Format;
use trazo::drawing::{Drawing, PageSetup, PaperSize};
use trazo::output::{self, OutputOptions, Target};
use trazo::{Error, Result};

use crate::warnings::Warnings;

/// How a drawing is written, whatever its page: the flags `trazo gnuplot` shares with every
/// command that draws.
#[derive(Args, Debug, Clone)]
pub struct WriterArgs {
    /// Decimals in output coordinates (mm) for SVG and JSON.
    #[arg(long, default_value_t = 3)]
    pub precision: u32,
    /// Run the plotter stage (dedupe, join, simplify, sort). Default: on for HPGL and G-code,
    /// off otherwise.
    #[arg(long, overrides_with = "no_optimize")]
    pub optimize: bool,
    /// Skip the plotter stage, even for HPGL and G-code.
    #[arg(long)]
    pub no_optimize: bool,
    /// Plotter: an HPGL profile (hp7475a, the default there, hp7550a, roland-dxy, hp7585b), for
    /// .gcode a G-code profile (grbl-servo, the default there, or grbl-z), or NAME@FILE.json.
    #[arg(long)]
    pub device: Option<String>,
    /// HPGL paper name on the device (default: the device's first).
    #[arg(long)]
    pub paper: Option<String>,
    /// HPGL relative coordinates (PR) instead of absolute.
    #[arg(long)]
    pub relative: bool,
    /// HPGL: most coordinate pairs per PD command (small plotter buffers).
    #[arg(long)]
    pub max_pairs: Option<usize>,
    /// Canonical output: each layer's lines in a fixed direction and sorted, so the bytes do not
    /// depend on the order in which a model lists its faces (for snapshot tests).
    #[arg(long)]
    pub canonical: bool,
    /// PNG resolution, dots per inch.
    #[arg(long, default_value_t = 96.0)]
    pub dpi: f64,
    /// Improve the plotter stage's order with 2-opt (set by `trazo plotter`).
    #[arg(skip)]
    pub improve_order: bool,
}

impl WriterArgs {
    /// The library's options these flags describe.
    pub fn options(&self) -> OutputOptions {
        let optimize = if self.no_optimize {
            Some(false)
        } else {
            self.optimize.then_some(true)
        };
        OutputOptions::default()
            .with_precision(self.precision)
            .with_canonical(self.canonical)
            .with_optimize(optimize)
            .with_improve_order(self.improve_order)
            .with_device(self.device.clone())
            .with_paper(self.paper.clone())
            .with_relative(self.relative)
            .with_max_pairs(self.max_pairs)
            .with_dpi(self.dpi)
    }
}

/// Page and output options.
#[derive(Args, Debug, Clone)]
pub struct OutputArgs {
    /// Output file; the format follows its extension: .svg, .pdf, .hpgl/.plt, .gcode/.nc,
    /// .json, .png, .dxf, .html (a preview page).
    /// `-` writes SVG to standard output.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Paper: A0 to A5, letter, legal, tabloid, or WxH in mm.
    #[arg(long, default_value = "A4")]
    pub page: String,
    /// Landscape orientation.
    #[arg(long)]
    pub landscape: bool,
    /// Margin on every side, mm.
    #[arg(long, default_value_t = 10.0)]
    pub margin: f64,
    #[command(flatten)]
    pub writer: WriterArgs,
}

impl OutputArgs {
    /// The page setup these options describe. For HPGL the margin grows, if needed, until the
    /// fitted drawing lies within the plotter's range (with a note on standard error), so that a
    /// plot is never clipped by default.
    pub fn page_setup(&self) -> Result<PageSetup> {
        let size: PaperSize = self.page.parse()?;
        let setup = PageSetup::default()
            .with_size(size)
            .with_landscape(self.landscape)
            .with_margin(self.margin);
        setup.validate()?;
        if self.output.is_some() {
            return self.plotter_page(setup);
        }
        Ok(setup)
    }

    /// `setup` with the library's plotter margin rule applied ([`output::plotter_page`]), its
    /// note on standard error.
    pub fn plotter_page(&self, setup: PageSetup) -> Result<PageSetup> {
        let (setup, note) = output::plotter_page(setup, self.format()?, &self.writer.options())?;
        if let Some(note) = note {
            eprintln!("trazo: {note}");
        }
        Ok(setup)
    }

    /// For a drawing whose page is fixed (a sheet): the library's check that it fits the
    /// plotter's range ([`output::check_fixed_page`]); `what` names the drawing.
    pub fn check_fixed_page_on_plotter(&self, drawing: &Drawing, what: &str) -> Result<()> {
        output::check_fixed_page(drawing, self.format()?, &self.writer.options(), what)
    }

    /// The target `-o` names; `-o` is required by every command that draws.
    fn target(&self) -> Result<Target> {
        let path = self.output.as_deref().ok_or_else(|| {
            Error::invalid(
                "output",
                "no output file: give -o FILE (.svg, .pdf, .hpgl, .plt, .gcode, .nc, .json, .png, .dxf, .html) or -o -",
            )
        })?;
        Ok(Target::from_arg(path))
    }

    /// Whether the output goes to a pen plotter (HPGL or G-code), which cannot paint fills.
    pub fn is_plotter(&self) -> bool {
        self.target().is_ok_and(|t| t.is_plotter())
    }

    fn format(&self) -> Result<Format> {
        self.target()?.format()
    }

    /// Writes the drawing where `-o` says (atomically for files), after the plotter stage when
    /// it is on, and prints the report and the writer's warnings on standard error.
    pub fn write(&self, drawing: &Drawing) -> Result<()> {
        self.write_warning(drawing, Warnings::new(false))
    }

    /// [`OutputArgs::write`], the writer's warnings going to `warnings`: with `--strict` the
    /// first is an error and nothing is written (the bytes are made in memory first).
    pub fn write_warning(&self, drawing: &Drawing, warnings: Warnings) -> Result<()> {
        write_reported(drawing, &self.target()?, &self.writer.options(), warnings)
    }
}

/// Writes `drawing` to `target` through the library's output stage: the report's notes printed,
/// each writer warning checked by `warnings` before the bytes are committed and printed after.
pub fn write_reported(
    drawing: &Drawing,
    target: &Target,
    options: &OutputOptions,
    warnings: Warnings,
) -> Result<()> {
    let prepared = output::prepare(drawing, target, options)?;
    for note in prepared.report().notes() {
        eprintln!("trazo: {note}");
    }
    prepared
        .report()
        .warnings
        .iter()
        .try_for_each(|w| warnings.check(w))?;
    let report = prepared.commit()?;
    report.warnings.iter().try_for_each(|w| warnings.warn(w))
}
