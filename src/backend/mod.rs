//! Backends: each one a short walk over a finished [`Drawing`](crate::drawing::Drawing).
//!
//! The output format is chosen from the file extension ([`Format::from_path`]). Files are written
//! atomically ([`write_file_atomic`]): into a temporary file beside the target, renamed over it
//! only when everything succeeded, so an error never leaves half a file behind.

pub mod number;
pub mod png;
pub mod raster;
pub mod svg;

use crate::error::{Error, Result};
use std::fs;
use std::io::{BufWriter, Write};
use std::path::Path;

pub use svg::{svg_string, write_svg, SvgOptions};

/// Output formats, by file extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// `.svg`
    Svg,
}

impl Format {
    /// All formats with the extensions that select them.
    pub const EXTENSIONS: &'static [(&'static str, Format)] = &[("svg", Format::Svg)];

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
