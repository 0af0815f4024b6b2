//! The one way out: a finished [`Drawing`] and where it goes → the bytes written, and a report.
//!
//! Every entry point writes through here — each command of the `trazo` command line, every page
//! of a gnuplot session (`set terminal` / `set output` or `-o`), the preview — so that the same
//! drawing gives the same bytes and the same report from every door. The rules live here once:
//!
//! - the format follows the target's extension ([`Target::format`]); standard output is SVG;
//! - the plotter stage ([`crate::optimize`]) runs for HPGL and G-code unless
//!   [`OutputOptions::optimize`] says otherwise, and for any format when it says so;
//! - [`OutputOptions::canonical`] puts each layer's lines in a fixed order and direction first;
//! - the device: `hp7475a` for HPGL and `grbl-servo` for G-code unless
//!   [`OutputOptions::device`] names another;
//! - for plotters, the page margin grows until the fitted drawing lies within the plotter's
//!   range ([`plotter_page`]), and a page that may not shrink (a sheet) must fit it
//!   ([`check_fixed_page`]);
//! - the writer's warnings (geometry clipped at the plotter's range) come back in the
//!   [`Report`], never dropped; the bytes are made in memory first, so a caller can refuse them
//!   ([`Prepared`]) before anything is written;
//! - files are written atomically ([`write_file_atomic`]).
//!
//! ```
//! use trazo::backend::Format;
//! use trazo::output::{drawing_bytes, OutputOptions};
//! use trazo::{Drawing, Pen, Point2, Polyline};
//!
//! let mut drawing = Drawing::new(100.0, 100.0);
//! let lines = drawing.layer_mut("lines", Pen::default());
//! lines.polylines.push(Polyline::open(vec![Point2::new(10.0, 10.0), Point2::new(90.0, 10.0)]));
//! lines.polylines.push(Polyline::open(vec![Point2::new(90.0, 90.0), Point2::new(90.0, 10.0)]));
//! // HPGL runs the plotter stage by default: the two lines meet and become one stroke.
//! let (hpgl, report) = drawing_bytes(&drawing, Format::Hpgl, &OutputOptions::default())?;
//! let stage = report.plotter_stage.as_ref().unwrap();
//! assert_eq!((stage.before.paths, stage.after.paths), (2, 1));
//! assert!(hpgl.starts_with(b"IN;"));
//! // SVG does not, unless asked.
//! let (_, report) = drawing_bytes(&drawing, Format::Svg, &OutputOptions::default())?;
//! assert!(report.plotter_stage.is_none());
//! # Ok::<(), trazo::Error>(())
//! ```

mod atomic;
mod options;
mod pages;
mod plotter;

pub use atomic::{
    observe_temporary_files, write_file_atomic, write_parts_atomic, TemporaryFileObserver,
};
pub use options::OutputOptions;
pub use pages::write_pages;
pub use plotter::{check_fixed_page, plotter_page};

use crate::backend::{self, Format};
use crate::drawing::Drawing;
use crate::error::Result;
use crate::optimize::{optimize, OptimizeOptions, OptimizeReport};
use std::borrow::Cow;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Where a drawing goes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Target {
    /// A file; its extension picks the format.
    File(PathBuf),
    /// Standard output, as SVG.
    Stdout,
}

impl Target {
    /// The target a command line names: `-` is standard output, anything else a file.
    pub fn from_arg(arg: &Path) -> Target {
        if arg.as_os_str() == "-" {
            Target::Stdout
        } else {
            Target::File(arg.to_path_buf())
        }
    }

    /// The format written to this target: the file's extension, SVG for standard output.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a missing or unknown extension.
    pub fn format(&self) -> Result<Format> {
        match self {
            Target::File(path) => Format::from_path(path),
            Target::Stdout => Ok(Format::Svg),
        }
    }

    /// Whether this target is a pen plotter's file (HPGL or G-code), which cannot paint fills.
    pub fn is_plotter(&self) -> bool {
        self.format().is_ok_and(Format::is_plotter)
    }
}

/// What a write did: the format, the plotter stage's figures when it ran, and the writer's
/// warnings (for HPGL and G-code, the geometry clipped at the plotter's range).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Report {
    /// The format written.
    pub format: Format,
    /// The plotter stage's report, when it ran.
    pub plotter_stage: Option<OptimizeReport>,
    /// The writer's warnings, for the user to see.
    pub warnings: Vec<String>,
    /// How the page was put on the plotter, when it was turned 90° onto the paper or bed.
    pub placement: Option<String>,
}

impl Report {
    /// The notes every front end prints (without the warnings): the plotter stage's figures,
    /// `plotter stage: 89 → 79 paths, pen-up travel 7952.0 → 2387.0 mm`, and a page turned onto
    /// the plotter.
    pub fn notes(&self) -> Vec<String> {
        let stage = self.plotter_stage.iter().map(|r| {
            format!(
                "plotter stage: {} → {} paths, pen-up travel {:.1} → {:.1} mm",
                r.before.paths, r.after.paths, r.before.pen_up, r.after.pen_up
            )
        });
        stage.chain(self.placement.clone()).collect()
    }
}

/// A drawing made into the bytes of its target, not written yet: look at the [`Report`] (a
/// `--strict` command refuses its warnings), then [`commit`](Prepared::commit).
#[derive(Debug)]
pub struct Prepared {
    target: Target,
    parts: Vec<Vec<u8>>,
    report: Report,
}

impl Prepared {
    /// What the write will report.
    pub fn report(&self) -> &Report {
        &self.report
    }

    /// The bytes, in one piece.
    pub fn bytes(&self) -> Vec<u8> {
        self.parts.concat()
    }

    /// Writes the bytes to the target (a file atomically) and returns the report.
    ///
    /// # Errors
    /// [`Error::Io`] naming the file, or [`Error::Write`] for standard output.
    pub fn commit(self) -> Result<Report> {
        match &self.target {
            Target::File(path) => write_parts_atomic(path, &self.parts)?,
            Target::Stdout => write_stdout(&self.parts)?,
        }
        Ok(self.report)
    }
}

/// Writes `parts` to standard output, in order, and flushes it.
///
/// # Errors
/// [`crate::Error::Write`] when standard output fails (a closed pipe among them).
fn write_stdout(parts: &[impl AsRef<[u8]>]) -> Result<()> {
    let mut out = std::io::stdout().lock();
    for part in parts {
        out.write_all(part.as_ref())?;
    }
    out.flush()?;
    Ok(())
}

/// Makes the bytes of `drawing` for `target` under `options` (see the module docs for the
/// rules), without writing them.
///
/// # Errors
/// [`Error::Invalid`] for a drawing with non-finite numbers, an unknown extension, device or
/// paper, a precision or resolution out of range; the plotter stage's and the writer's errors.
pub fn prepare(drawing: &Drawing, target: &Target, options: &OutputOptions) -> Result<Prepared> {
    prepare_in(drawing, target, target.format()?, options)
}

/// [`prepare`] in `format`, whatever the target's name says (gnuplot's `set terminal pdf` with
/// `set output 'plot.out'`).
///
/// # Errors
/// As [`prepare`].
pub fn prepare_in(
    drawing: &Drawing,
    target: &Target,
    format: Format,
    options: &OutputOptions,
) -> Result<Prepared> {
    let (parts, report) = make_parts(drawing, format, options)?;
    Ok(Prepared {
        target: target.clone(),
        parts,
        report,
    })
}

/// Writes `drawing` to `target`: [`prepare`], then [`Prepared::commit`].
///
/// # Errors
/// As [`prepare`] and [`Prepared::commit`]; nothing is written on error.
pub fn write_drawing(
    drawing: &Drawing,
    target: &Target,
    options: &OutputOptions,
) -> Result<Report> {
    prepare(drawing, target, options)?.commit()
}

/// The bytes of `drawing` in `format`, as [`write_drawing`] would write them, and the report.
///
/// # Errors
/// As [`prepare`].
pub fn drawing_bytes(
    drawing: &Drawing,
    format: Format,
    options: &OutputOptions,
) -> Result<(Vec<u8>, Report)> {
    let (parts, report) = make_parts(drawing, format, options)?;
    Ok((parts.concat(), report))
}

/// The drawing after the canonical order and the plotter stage, as the writer sees it.
///
/// # Errors
/// The plotter stage's errors.
pub fn staged<'a>(
    drawing: &'a Drawing,
    format: Format,
    options: &OutputOptions,
) -> Result<(Cow<'a, Drawing>, Option<OptimizeReport>)> {
    let mut staged = Cow::Borrowed(drawing);
    if options.canonical {
        staged.to_mut().canonicalize_at(options.precision);
    }
    if !options.runs_plotter_stage(format) {
        return Ok((staged, None));
    }
    let stage = OptimizeOptions::default().with_two_opt(options.improve_order);
    let (optimised, report) = optimize(&staged, &stage)?;
    Ok((Cow::Owned(optimised), Some(report)))
}

fn make_parts(
    drawing: &Drawing,
    format: Format,
    options: &OutputOptions,
) -> Result<(Vec<Vec<u8>>, Report)> {
    let writers = options.backend_options(format)?;
    let (drawing, plotter_stage) = staged(drawing, format, options)?;
    let (parts, warnings) = match format {
        // The SVG writer prints its pieces in parallel; they are written as they are.
        Format::Svg => {
            let parts = backend::svg_document_parts(&drawing, &writers.svg)?;
            (
                parts.into_iter().map(String::into_bytes).collect(),
                Vec::new(),
            )
        }
        Format::Html => {
            let mut bytes = Vec::new();
            crate::preview::write_html(&drawing, &options.html_options(), &mut bytes)?;
            (vec![bytes], Vec::new())
        }
        _ => {
            let mut chunks = atomic::Chunks::default();
            let warnings = backend::write(format, &drawing, &writers, &mut chunks)?;
            (chunks.into_blocks(), warnings)
        }
    };
    let report = Report {
        format,
        plotter_stage,
        warnings,
        placement: placement(&drawing, format, &writers)?,
    };
    Ok((parts, report))
}

/// The note for a page turned 90° onto a plotter's paper (HPGL) or bed (G-code), as the writer
/// turns it.
fn placement(
    drawing: &Drawing,
    format: Format,
    writers: &backend::Options,
) -> Result<Option<String>> {
    let (w, h) = (drawing.page.width, drawing.page.height);
    let (turned, onto) = match format {
        Format::Gcode => (
            writers.gcode.turns_page(w, h),
            format!("the bed of {}", writers.gcode.device.name),
        ),
        Format::Hpgl => {
            let hpgl = &writers.hpgl;
            let paper = hpgl.device.paper(hpgl.paper.as_deref())?;
            let turned = hpgl.turns_page(paper, w, h);
            (turned, format!("{} {} paper", hpgl.device.name, paper.name))
        }
        _ => (false, String::new()),
    };
    Ok(turned.then(|| format!("page turned 90° onto {onto}")))
}

#[cfg(test)]
mod tests;
