//! Options shared by every command that writes a drawing, and the write itself.

use clap::Args;
use std::io::Write;
use std::path::{Path, PathBuf};
use trazo::backend::{
    self, write_file_atomic, Format, GcodeOptions, HpglOptions, Options, PngOptions, SvgOptions,
};
use trazo::device;
use trazo::drawing::{Drawing, PageSetup, PaperSize};
use trazo::optimize::{optimize, OptimizeOptions};
use trazo::{Error, Result};

use crate::warnings::Warnings;

/// Page and output options.
#[derive(Args, Debug, Clone)]
pub struct OutputArgs {
    /// Output file; the format follows its extension: .svg, .pdf, .hpgl/.plt, .gcode/.nc,
    /// .json, .png, .dxf, .html (a preview page).
    /// `-` writes SVG to standard output.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Paper: A3, A4, A5, letter, legal, tabloid, or WxH in mm.
    #[arg(long, default_value = "A4")]
    pub page: String,
    /// Landscape orientation.
    #[arg(long)]
    pub landscape: bool,
    /// Margin on every side, mm.
    #[arg(long, default_value_t = 10.0)]
    pub margin: f64,
    /// Decimals in output coordinates (mm) for SVG and JSON.
    #[arg(long, default_value_t = 3)]
    pub precision: u32,
    /// Run the plotter stage (dedupe, join, simplify, sort). Default: on for HPGL, off otherwise.
    #[arg(long, overrides_with = "no_optimize")]
    pub optimize: bool,
    /// Skip the plotter stage, even for HPGL.
    #[arg(long)]
    pub no_optimize: bool,
    /// Plotter: an HPGL profile (hp7475a, hp7550a, roland-dxy, hp7585b), for .gcode a G-code
    /// profile (grbl-servo, the default there, or grbl-z), or NAME@FILE.json.
    #[arg(long, default_value = "hp7475a")]
    pub device: String,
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

impl OutputArgs {
    /// The page setup these options describe. For HPGL the margin grows, if needed, until the
    /// fitted drawing lies within the plotter's range (with a note on standard error), so that a
    /// plot is never clipped by default.
    pub fn page_setup(&self) -> Result<PageSetup> {
        let size: PaperSize = self.page.parse()?;
        let mut setup = PageSetup::default()
            .with_size(size)
            .with_landscape(self.landscape)
            .with_margin(self.margin);
        setup.validate()?;
        if self.output.is_some() && self.format()? == Format::Hpgl {
            setup = self.plotter_page(setup)?;
        }
        Ok(setup)
    }

    /// For HPGL output, `setup` with the margin raised to the plotter's range when needed (the
    /// library's rule, [`device::plotter_page`]), with its note on standard error; `setup` itself
    /// for other formats.
    pub fn plotter_page(&self, setup: PageSetup) -> Result<PageSetup> {
        if !self.is_plotter() {
            return Ok(setup);
        }
        let (setup, note) = device::plotter_page(setup, &self.options()?.hpgl)?;
        if let Some(note) = note {
            eprintln!("trazo: {note}");
        }
        Ok(setup)
    }

    /// For HPGL output of a drawing whose page is fixed (a drawing sheet, which no margin may
    /// shrink): an error unless every line lies within the plotter's range, so that a frame is
    /// never clipped; `what` names the drawing in the message.
    pub fn check_fixed_page_on_plotter(&self, drawing: &Drawing, what: &str) -> Result<()> {
        if !self.is_plotter() {
            return Ok(());
        }
        let hpgl = self.options()?.hpgl;
        let paper = hpgl.device.paper(hpgl.paper.as_deref())?;
        let (w, h) = (drawing.page.width, drawing.page.height);
        let rotate = hpgl
            .rotate
            .unwrap_or_else(|| device::PlotterMap::auto_rotate(paper, w, h));
        let map = device::PlotterMap::new(&hpgl.device, paper, w, h, rotate);
        let Some((lo, hi)) = drawing.bounds() else {
            return Ok(());
        };
        if map.range.contains(map.apply(lo)) && map.range.contains(map.apply(hi)) {
            return Ok(());
        }
        Err(Error::invalid(
            "device",
            format!(
                "the {what} ({w} × {h} mm) does not fit the plotting range of {} {} paper; \
                 choose larger paper (--paper) or another --device",
                hpgl.device.name, paper.name
            ),
        ))
    }

    /// The output path; `-o` is required by every command that draws.
    fn path(&self) -> Result<&Path> {
        self.output.as_deref().ok_or_else(|| {
            Error::invalid(
                "output",
                "no output file: give -o FILE (.svg, .pdf, .hpgl, .plt, .gcode, .nc, .json, .png, .dxf, .html) or -o -",
            )
        })
    }

    /// Whether the output goes to a pen plotter (HPGL), which cannot paint fills over lines.
    pub fn is_plotter(&self) -> bool {
        self.output.is_some() && matches!(self.format(), Ok(Format::Hpgl | Format::Gcode))
    }

    fn format(&self) -> Result<Format> {
        let path = self.path()?;
        if path.as_os_str() == "-" {
            Ok(Format::Svg)
        } else {
            Format::from_path(path)
        }
    }

    fn options(&self) -> Result<Options> {
        let most = trazo::backend::MAX_PRECISION;
        if self.precision > most {
            return Err(Error::invalid(
                "precision",
                format!("{}: expected 0 to {most} decimals", self.precision),
            ));
        }
        if !(self.dpi.is_finite() && self.dpi > 0.0 && self.dpi <= 4800.0) {
            return Err(Error::invalid(
                "dpi",
                format!("{}: expected 0 < dpi ≤ 4800", self.dpi),
            ));
        }
        if self.format()? == Format::Gcode {
            return Ok(Options::default()
                .with_precision(self.precision)
                .with_gcode(GcodeOptions::default().with_device(self.gcode_profile()?)));
        }
        let profile = device::resolve(&self.device)?;
        let hpgl = HpglOptions {
            device: profile,
            paper: self.paper.clone(),
            relative: self.relative,
            max_pairs_per_command: self.max_pairs,
            ..HpglOptions::default()
        };
        Ok(Options::default()
            .with_svg(SvgOptions::default().with_precision(self.precision))
            .with_precision(self.precision)
            .with_hpgl(hpgl)
            .with_png(PngOptions::default().with_dpi(self.dpi)))
    }

    /// The G-code machine `--device` names; the HPGL default (`hp7475a`) means `grbl-servo`.
    fn gcode_profile(&self) -> Result<trazo::device::gcode::GcodeProfile> {
        // `--device` defaults to the HP-GL plotter; for G-code that default means grbl-servo.
        let spec = match self.device.as_str() {
            "hp7475a" => "grbl-servo",
            spec => spec,
        };
        trazo::device::gcode::resolve(spec)
    }

    /// Writes the drawing where `-o` says (atomically for files), after the plotter stage when
    /// it is on, and prints the writer's warnings on standard error.
    pub fn write(&self, drawing: &Drawing) -> Result<()> {
        self.write_warning(drawing, Warnings::new(false))
    }

    /// [`OutputArgs::write`], the writer's warnings going to `warnings`: with `--strict` the
    /// first is an error and nothing is written (the bytes are made in memory first).
    pub fn write_warning(&self, drawing: &Drawing, warnings: Warnings) -> Result<()> {
        let format = self.format()?;
        let options = self.options()?;
        let run_optimizer =
            !self.no_optimize && (self.optimize || matches!(format, Format::Hpgl | Format::Gcode));
        let canonical;
        let drawing = if self.canonical {
            let mut d = drawing.clone();
            d.canonicalize_at(self.precision);
            canonical = d;
            &canonical
        } else {
            drawing
        };
        let optimized;
        let drawing = if run_optimizer {
            let stage = OptimizeOptions::default().with_two_opt(self.improve_order);
            let (d, report) = optimize(drawing, &stage)?;
            eprintln!(
                "trazo: plotter stage: {} → {} paths, pen-up travel {:.1} → {:.1} mm",
                report.before.paths, report.after.paths, report.before.pen_up, report.after.pen_up
            );
            optimized = d;
            &optimized
        } else {
            drawing
        };
        let path = self.path()?;
        let written = if path.as_os_str() == "-" {
            let mut bytes = Vec::new();
            let w = backend::write(format, drawing, &options, &mut bytes)?;
            w.iter().try_for_each(|w| warnings.check(w))?;
            let stdout = std::io::stdout();
            let mut lock = stdout.lock();
            lock.write_all(&bytes)?;
            lock.flush()?;
            w
        } else if format == Format::Svg {
            // The writer notes nothing for SVG; its pieces go to the file as they are.
            backend::write_svg_file(drawing, &options.svg, path)?;
            Vec::new()
        } else {
            let mut written = Vec::new();
            write_file_atomic(path, |out| {
                written = backend::write(format, drawing, &options, out)?;
                written.iter().try_for_each(|w| warnings.check(w))
            })?;
            written
        };
        written.iter().try_for_each(|w| warnings.warn(w))
    }
}
