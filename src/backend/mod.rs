//! Backends: each one a short walk over a finished [`Drawing`].
//!
//! The output format is chosen from the file extension ([`Format::from_path`]). Files are written
//! atomically ([`write_file_atomic`]): into a temporary file beside the target, renamed over it
//! only when everything succeeded, so an error never leaves half a file behind.

pub mod gcode;
pub mod hpgl;
pub mod json;
pub mod number;
pub mod pdf;
pub mod png;
pub mod raster;
pub mod svg;

use crate::drawing::Drawing;
use crate::error::{Error, Result};
use std::fs;
use std::io::{BufWriter, Write};
use std::path::Path;

pub use gcode::{write_gcode, GcodeOptions};
pub use hpgl::{write_hpgl, HpglOptions};
pub use json::{read_json, write_json};
pub use pdf::{write_pdf, PdfOptions};
pub use png::{write_png, PngOptions};
pub use svg::{svg_string, write_svg, SvgOptions};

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
    /// `.gcode` or `.nc`: G-code for GRBL-style pen plotters.
    Gcode,
}

impl Format {
    /// All formats with the extensions that select them.
    pub const EXTENSIONS: &'static [(&'static str, Format)] = &[
        ("svg", Format::Svg),
        ("pdf", Format::Pdf),
        ("hpgl", Format::Hpgl),
        ("plt", Format::Hpgl),
        ("json", Format::Json),
        ("png", Format::Png),
        ("gcode", Format::Gcode),
        ("nc", Format::Gcode),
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
pub struct Options {
    /// SVG writer options.
    pub svg: SvgOptions,
    /// PDF writer options.
    pub pdf: PdfOptions,
    /// HP-GL writer options (device profile, paper, pens).
    pub hpgl: HpglOptions,
    /// Decimals kept in JSON coordinates (mm). Default 3, like the SVG writer.
    pub json_precision: u32,
    /// Raster preview options.
    pub png: PngOptions,
    /// G-code writer options (machine profile).
    pub gcode: GcodeOptions,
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
        Format::Gcode => write_gcode(drawing, &options.gcode, out),
    }
}

/// Writes a file atomically: `write` fills a temporary file in the target's directory, which is
/// renamed to `path` only if `write` succeeds. On error the temporary file is removed and any
/// existing `path` is left untouched.
///
/// # Errors
/// The error of `write`, or [`Error::Io`] when the file cannot be created or renamed.
pub fn write_file_atomic(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> Result<()>,
) -> Result<()> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .ok_or_else(|| Error::invalid("output", format!("{}: not a file name", path.display())))?;
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let file = fs::File::create(&tmp).map_err(|e| Error::io(&tmp, e))?;
        let mut out = BufWriter::new(file);
        write(&mut out)?;
        out.flush().map_err(|e| Error::io(&tmp, e))?;
        out.get_ref().sync_all().map_err(|e| Error::io(&tmp, e))?;
        drop(out);
        fs::rename(&tmp, path).map_err(|e| Error::io(path, e))
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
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

    #[test]
    fn atomic_write_leaves_nothing_on_error() {
        let dir = std::env::temp_dir().join(format!("trazo-atomic-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let target = dir.join("out.svg");
        let err = write_file_atomic(&target, |w| {
            w.write_all(b"half")?;
            Err(Error::invalid("test", "boom"))
        });
        assert!(err.is_err());
        assert!(!target.exists());
        assert_eq!(
            fs::read_dir(&dir).unwrap().count(),
            0,
            "temporary file removed"
        );
        write_file_atomic(&target, |w| Ok(w.write_all(b"whole")?)).unwrap();
        assert_eq!(fs::read_to_string(&target).unwrap(), "whole");
        fs::remove_dir_all(&dir).unwrap();
    }
}
