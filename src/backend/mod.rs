//! Backends: pure writers, each one a short walk over a finished [`Drawing`] into any
//! `impl Write` — SVG, PDF, HPGL, G-code, DXF, JSON, PNG. The bottom of the output path: they
//! know nothing of files, devices' defaults or the plotter stage, which [`crate::output`]
//! decides once for every front end.
//!
//! The output format is chosen from the file extension ([`Format::from_path`]).

pub(crate) mod dxf;
pub(crate) mod gcode;
pub(crate) mod hpgl;
pub(crate) mod json;
pub(crate) mod pdf;
pub(crate) mod png;
pub(crate) mod raster;
pub(crate) mod svg;

use crate::drawing::Drawing;
use crate::error::{Error, Result};
use std::io::Write;
use std::path::Path;

pub use crate::number::MAX_PRECISION;
pub use dxf::{write_dxf, DxfOptions};
pub use gcode::{write_gcode, GcodeOptions};
pub use hpgl::{write_hpgl, HpglOptions};
pub use json::{read_json, write_json};
pub use pdf::{pdf_bytes, pdf_pages_bytes, write_pdf, PdfOptions};
pub use png::{rasterise, write_png, PngOptions};
pub use raster::FrameBuffer;
pub use svg::{svg_document_parts, svg_string, write_svg, SvgOptions};

/// Output formats, by file extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Format {
    /// `.svg`
    Svg,
    /// `.pdf`
    Pdf,
    /// `.hpgl` or `.plt`: HP-GL for pen plotters.
    Hpgl,
    /// `.json`: the [`Drawing`] itself.
    Json,
    /// `.png`: the DDA raster preview.
    Png,
    /// `.dxf`: DXF R2000 for CAD programs.
    Dxf,
    /// `.gcode` or `.nc`: G-code for GRBL-style pen plotters.
    Gcode,
    /// `.html`: a self-contained preview page of the plot ([`crate::preview::write_html`],
    /// written by [`crate::output`], not by [`write()`]).
    Html,
}

impl Format {
    /// Whether this is a pen plotter's format (HPGL or G-code): the plotter stage runs by
    /// default, and fills cannot be painted.
    pub fn is_plotter(self) -> bool {
        matches!(self, Format::Hpgl | Format::Gcode)
    }

    /// All formats with the extensions that select them.
    pub const EXTENSIONS: &'static [(&'static str, Format)] = &[
        ("svg", Format::Svg),
        ("pdf", Format::Pdf),
        ("hpgl", Format::Hpgl),
        ("plt", Format::Hpgl),
        ("json", Format::Json),
        ("png", Format::Png),
        ("dxf", Format::Dxf),
        ("gcode", Format::Gcode),
        ("nc", Format::Gcode),
        ("html", Format::Html),
    ];

    /// The format selected by `path`'s extension (case-insensitive).
    ///
    /// # Errors
    /// [`Error::Invalid`] for a missing or unknown extension, listing the known ones.
    pub fn from_path(path: &Path) -> Result<Format> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let known = || {
            Self::EXTENSIONS
                .iter()
                .map(|(e, _)| format!(".{e}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        match ext {
            Some(ext) => Self::EXTENSIONS
                .iter()
                .find(|(e, _)| *e == ext)
                .map(|(_, f)| *f)
                .ok_or_else(|| {
                    Error::invalid(
                        "output",
                        format!(
                            "{}: unknown extension .{ext}; expected one of {}",
                            path.display(),
                            known()
                        ),
                    )
                }),
            None => Err(Error::invalid(
                "output",
                format!(
                    "{}: no extension; expected one of {}",
                    path.display(),
                    known()
                ),
            )),
        }
    }
}

/// Options of every backend, for [`write()`].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Options {
    /// SVG writer options. Default: `SvgOptions::default()`.
    pub svg: SvgOptions,
    /// PDF writer options. Default: `PdfOptions::default()`.
    pub pdf: PdfOptions,
    /// HP-GL writer options (device profile, paper, pens). Default: `HpglOptions::default()`.
    pub hpgl: HpglOptions,
    /// Decimals kept in JSON coordinates (mm). Default 3, like the SVG writer.
    pub json_precision: u32,
    /// Raster preview options. Default: `PngOptions::default()`.
    pub png: PngOptions,
    /// DXF writer options. Default: `DxfOptions::default()`.
    pub dxf: DxfOptions,
    /// G-code writer options (machine profile). Default: `GcodeOptions::default()`.
    pub gcode: GcodeOptions,
}

/// One builder a field, for the fields no other method sets.
impl Options {
    /// With [`Options::json_precision`].
    #[must_use]
    pub fn with_json_precision(mut self, json_precision: u32) -> Self {
        self.json_precision = json_precision;
        self
    }

    /// With [`Options::dxf`].
    #[must_use]
    pub fn with_dxf(mut self, dxf: DxfOptions) -> Self {
        self.dxf = dxf;
        self
    }
}

impl Default for Options {
    /// Every backend's defaults; JSON precision 3 decimals.
    fn default() -> Self {
        Self {
            svg: SvgOptions::default(),
            pdf: PdfOptions::default(),
            hpgl: HpglOptions::default(),
            json_precision: 3,
            png: PngOptions::default(),
            dxf: DxfOptions::default(),
            gcode: GcodeOptions::default(),
        }
    }
}

impl Options {
    /// With SVG options.
    #[must_use]
    pub fn with_svg(mut self, svg: SvgOptions) -> Self {
        self.svg = svg;
        self
    }

    /// With PDF options.
    #[must_use]
    pub fn with_pdf(mut self, pdf: PdfOptions) -> Self {
        self.pdf = pdf;
        self
    }

    /// With HP-GL options.
    #[must_use]
    pub fn with_hpgl(mut self, hpgl: HpglOptions) -> Self {
        self.hpgl = hpgl;
        self
    }

    /// With G-code options.
    #[must_use]
    pub fn with_gcode(mut self, gcode: GcodeOptions) -> Self {
        self.gcode = gcode;
        self
    }

    /// With raster preview options.
    #[must_use]
    pub fn with_png(mut self, png: PngOptions) -> Self {
        self.png = png;
        self
    }

    /// With the decimal precision of the text formats (SVG and JSON coordinates, mm).
    #[must_use]
    pub fn with_precision(mut self, precision: u32) -> Self {
        self.svg.precision = precision;
        self.json_precision = precision;
        self
    }
}

/// Writes `drawing` in `format` to `out`.
///
/// Returns the warnings of the writer — for HP-GL and G-code, the geometry clipped at the
/// plotter's range — which the caller should show; the other formats return none.
///
/// # Errors
/// [`Error::Invalid`] for a drawing with non-finite numbers or unusable options (nothing is
/// written then); [`Error::Write`] when `out` fails.
pub fn write(
    format: Format,
    drawing: &Drawing,
    options: &Options,
    out: impl Write,
) -> Result<Vec<String>> {
    match format {
        Format::Svg => write_svg(drawing, &options.svg, out).map(|()| Vec::new()),
        Format::Pdf => write_pdf(drawing, &options.pdf, out).map(|()| Vec::new()),
        Format::Hpgl => write_hpgl(drawing, &options.hpgl, out),
        Format::Json => write_json(drawing, options.json_precision, out).map(|()| Vec::new()),
        Format::Png => write_png(drawing, &options.png, out).map(|()| Vec::new()),
        Format::Dxf => write_dxf(drawing, &options.dxf, out).map(|()| Vec::new()),
        Format::Gcode => write_gcode(drawing, &options.gcode, out),
        Format::Html => Err(Error::invalid(
            "output",
            "the HTML preview is a page about a plot, written by trazo::output or \
             trazo::preview::write_html, not by a backend",
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_by_extension() {
        assert_eq!(
            Format::from_path(Path::new("a/b.SVG")).unwrap(),
            Format::Svg
        );
        let err = Format::from_path(Path::new("x.docx"))
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("unknown extension .docx") && err.contains(".svg"),
            "{err}"
        );
        assert!(Format::from_path(Path::new("noext")).is_err());
        assert_eq!(Format::from_path(Path::new("x.plt")).unwrap(), Format::Hpgl);
        assert_eq!(
            Format::from_path(Path::new("x.HPGL")).unwrap(),
            Format::Hpgl
        );
        assert_eq!(Format::from_path(Path::new("x.pdf")).unwrap(), Format::Pdf);
        assert_eq!(
            Format::from_path(Path::new("x.json")).unwrap(),
            Format::Json
        );
    }
}
