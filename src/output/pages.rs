//! Several drawings as the pages of one file: today a multi-page PDF (gnuplot's `pdf` terminal
//! keeps every page until `set output` changes).

use super::{write_parts_atomic, write_stdout, OutputOptions, Report, Target};
use crate::backend::{self, Format};
use crate::drawing::Drawing;
use crate::error::{Error, Result};

/// Writes `pages` as one multi-page file at `target` (PDF only), atomically.
///
/// # Errors
/// [`Error::Invalid`] for no pages or a format that has no pages; the writer's and the file's
/// errors.
pub fn write_pages(pages: &[Drawing], target: &Target, options: &OutputOptions) -> Result<Report> {
    let format = target.format()?;
    if format != Format::Pdf {
        return Err(Error::invalid(
            "output",
            format!("{format:?} has one page a file; only PDF holds several"),
        ));
    }
    let writers = options.backend_options(format)?;
    let bytes = backend::pdf_pages_bytes(pages, &writers.pdf)?;
    // The document is made already: written as it is, not copied into another buffer.
    match target {
        Target::File(path) => write_parts_atomic(path, &[&bytes])?,
        Target::Stdout => write_stdout(&[&bytes])?,
    }
    Ok(Report {
        format,
        plotter_stage: None,
        warnings: Vec::new(),
        placement: None,
    })
}
