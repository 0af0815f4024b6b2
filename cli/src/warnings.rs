//! Warnings of a command, and `--strict`, which makes each of them an error: the command then
//! exits non-zero before any output file is written.

use trazo::model::Dropped;
use trazo::scene::Scene;
use trazo::{Error, Result};

/// Where a command's warnings go: standard error, or (with `--strict`) an error.
#[derive(Debug, Clone, Copy)]
pub struct Warnings {
    strict: bool,
}

impl Warnings {
    /// Warnings that are printed, or errors when `strict`.
    pub fn new(strict: bool) -> Self {
        Self { strict }
    }

    /// Prints `trazo: warning: {message}`, or with `--strict` returns it as an error.
    pub fn warn(&self, message: impl std::fmt::Display) -> Result<()> {
        if self.strict {
            return Err(Error::invalid(
                "input (--strict)",
                format!("{message}; no output written"),
            ));
        }
        eprintln!("trazo: warning: {message}");
        Ok(())
    }

    /// With `--strict`, `message` as an error; nothing otherwise (for a check made before the
    /// output is committed, the warning itself printed after).
    pub fn check(&self, message: impl std::fmt::Display) -> Result<()> {
        if self.strict {
            return self.warn(message);
        }
        Ok(())
    }

    /// Says what the readers left out of the models of `input`: faces welding collapsed (a
    /// warning: the drawing lost faces the file has), degenerate faces skipped and polylines not
    /// drawn (notes: what `--skip-degenerate` asked for, and what a line drawing of faces omits).
    /// `welding` says how the models were welded (`--weld 3.5`, or the scene file's entries).
    pub fn dropped_faces(
        &self,
        scene: &Scene,
        input: &std::path::Path,
        welding: &str,
    ) -> Result<()> {
        let mut sum = Dropped::default();
        let mut faces = 0;
        for m in &scene.models {
            let d = m.mesh.dropped();
            sum.collapsed += d.collapsed;
            sum.degenerate += d.degenerate;
            sum.lines += d.lines;
            faces += m.mesh.faces().len();
        }
        let input = input.display();
        if sum.degenerate > 0 {
            eprintln!(
                "trazo: note: {input}: --skip-degenerate left out {} degenerate face(s)",
                sum.degenerate
            );
        }
        if sum.lines > 0 {
            eprintln!(
                "trazo: note: {input}: {} polyline(s) ('l') not drawn (faces only)",
                sum.lines
            );
        }
        if sum.collapsed > 0 {
            self.warn(format!(
                "{input}: {welding} collapsed {} of {} face(s) (fewer than three distinct corners left); they are not drawn",
                sum.collapsed,
                sum.collapsed + faces
            ))?;
        }
        Ok(())
    }
}

/// `--weld W` as a message shows it: `W` as given for ordinary sizes, in exponent form for huge
/// or tiny ones (`--weld 1e308`, not 309 digits).
pub fn weld_flag(tolerance: f64) -> String {
    if tolerance == 0.0 || (1e-4..1e9).contains(&tolerance) {
        format!("--weld {tolerance}")
    } else {
        format!("--weld {tolerance:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weld_tolerances_print_short() {
        assert_eq!(weld_flag(3.5), "--weld 3.5");
        assert_eq!(weld_flag(1e308), "--weld 1e308");
        assert_eq!(weld_flag(1e-16), "--weld 1e-16");
    }
}
