//! Atomic file output: the bytes are made in memory first, then written to a temporary file in
//! the target's directory and renamed over the target, so no reader ever sees a half-written
//! file and no temporary file outlives the program.
//!
//! The temporary file exists only while the finished bytes are written (not while a drawing is
//! rasterised or an optimiser runs), every error removes it and is reported under the target's
//! name, and while it exists an observer, if one is installed ([`observe_temporary_files`]), knows
//! its path: the command line installs one whose signal handler (SIGINT, SIGTERM, SIGHUP) removes
//! the file before exiting. The library itself keeps no registry and has no unsafe code.
//!
//! The file is not `fsync`ed before the rename (gnuplot and vpype do not sync either): the
//! rename is what makes the output all-or-nothing for readers, and a sync cost as much as
//! writing a 6 MB drawing (10 ms here). Durability through a power cut is left to the file
//! system (ext4's default `auto_da_alloc` flushes a file's data before a rename that replaces
//! another file commits).

use crate::error::{Error, Result};
use std::fs;
use std::io::Write;
use std::path::Path;
use std::sync::OnceLock;

/// Told the path of each temporary file when it is about to be created (`Some`), and `None` once
/// it has been renamed over its target or removed. Files are written one at a time.
pub type TemporaryFileObserver = fn(Option<&Path>);

static OBSERVER: OnceLock<TemporaryFileObserver> = OnceLock::new();

/// Installs the observer of temporary files for the rest of the process (a signal handler that
/// removes the pending one, say). Only the first call installs one; it returns whether this call
/// did.
pub fn observe_temporary_files(observer: TemporaryFileObserver) -> bool {
    OBSERVER.set(observer).is_ok()
}

fn tell_observer(path: Option<&Path>) {
    if let Some(observer) = OBSERVER.get() {
        observer(path);
    }
}

/// The temporary name for `path`: `.NAME.PID.tmp` beside it.
fn temp_path(path: &Path) -> Result<std::path::PathBuf> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .ok_or_else(|| Error::invalid("output", format!("{}: not a file name", path.display())))?;
    Ok(dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    )))
}

/// Writes a file atomically: `write` fills a buffer in memory; the bytes then go to a temporary
/// file renamed to `path`. On error the temporary file is removed and any existing `path` is left
/// untouched; errors name `path`, never the temporary file.
///
/// # Errors
/// The error of `write`, or [`Error::Io`] (naming `path`) when the file cannot be written.
pub fn write_file_atomic(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> Result<()>,
) -> Result<()> {
    // A path that cannot take a temporary file beside it is refused before any work.
    let tmp = temp_path(path)?;
    let mut bytes = Chunks::default();
    write(&mut bytes)?;
    write_through(&tmp, path, &bytes.0)
}

/// Writes a file atomically from bytes already made, in pieces (`parts` one after the other,
/// not copied into one buffer first): as [`write_file_atomic`].
///
/// # Errors
/// [`Error::Io`] (naming `path`) when the file cannot be written.
pub fn write_parts_atomic(path: &Path, parts: &[impl AsRef<[u8]>]) -> Result<()> {
    write_through(&temp_path(path)?, path, parts)
}

/// `parts` into the temporary file `tmp`, renamed to `path`; `tmp` removed on error.
fn write_through(tmp: &Path, path: &Path, parts: &[impl AsRef<[u8]>]) -> Result<()> {
    tell_observer(Some(tmp));
    let result = (|| {
        let mut file = fs::File::create(tmp)?;
        for part in parts {
            file.write_all(part.as_ref())?;
        }
        drop(file);
        fs::rename(tmp, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(tmp);
    }
    tell_observer(None);
    result.map_err(|e| Error::io(path, e))
}

/// Bytes in memory as a list of blocks of at least [`CHUNK`] bytes: a large file is copied
/// once, where one growing vector would copy it again at every doubling.
#[derive(Default)]
pub(super) struct Chunks(Vec<Vec<u8>>);

impl Chunks {
    /// The blocks, in order.
    pub(super) fn into_blocks(self) -> Vec<Vec<u8>> {
        self.0
    }
}

/// The size of a block of [`Chunks`].
const CHUNK: usize = 1 << 20;

impl Write for Chunks {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match self.0.last_mut() {
            Some(last) if last.capacity() - last.len() >= buf.len() => last.extend_from_slice(buf),
            _ => {
                let mut block = Vec::with_capacity(CHUNK.max(buf.len()));
                block.extend_from_slice(buf);
                self.0.push(block);
            }
        }
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_are_written_in_order_and_nothing_else_is_left() {
        let dir = std::env::temp_dir().join(format!("trazo-atomic-parts-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let target = dir.join("out.svg");
        write_parts_atomic(&target, &["<a>", "", "b", "</a>\n"]).unwrap();
        assert_eq!(fs::read_to_string(&target).unwrap(), "<a>b</a>\n");
        let names: Vec<_> = fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, ["out.svg"]);
        let e = write_parts_atomic(&dir.join("no/such/dir/out.svg"), &[b"x"]).unwrap_err();
        assert!(e.to_string().contains("no/such/dir/out.svg"), "{e}");
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn chunks_keep_every_byte_in_order() {
        let mut chunks = Chunks::default();
        let mut plain = Vec::new();
        for n in [0usize, 1, 7, CHUNK - 3, 5, CHUNK, 2 * CHUNK + 1, 3, 0, 4096] {
            let piece: Vec<u8> = (0..n).map(|k| (k * 31 + n) as u8).collect();
            chunks.write_all(&piece).unwrap();
            plain.extend_from_slice(&piece);
        }
        assert_eq!(chunks.0.concat(), plain);
        assert!(chunks.0.iter().all(|c| c.capacity() >= CHUNK));
    }

    #[test]
    fn errors_name_the_target_and_leave_nothing() {
        let dir = std::env::temp_dir().join(format!("trazo-atomic-errors-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let target = dir.join("out.svg");
        write_file_atomic(&target, |w| Ok(w.write_all(b"whole")?)).unwrap();
        assert_eq!(fs::read_to_string(&target).unwrap(), "whole");
        // A failing writer leaves the old file and no temporary file.
        let e = write_file_atomic(&target, |w| {
            w.write_all(b"half")?;
            Err(Error::invalid("test", "stop"))
        });
        assert!(e.is_err());
        assert_eq!(fs::read_to_string(&target).unwrap(), "whole");
        // A directory that does not exist: the message names the target.
        let missing = dir.join("no/such/dir/out.svg");
        let e = write_file_atomic(&missing, |w| Ok(w.write_all(b"x")?))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with(&missing.display().to_string()), "{e}");
        assert!(!e.contains(".tmp"), "{e}");
        let names: Vec<_> = fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("out.svg")]);
    }

    #[test]
    fn the_observer_sees_each_temporary_file_come_and_go() {
        use std::sync::Mutex;
        static SEEN: Mutex<Vec<Option<String>>> = Mutex::new(Vec::new());
        fn observe(path: Option<&Path>) {
            let name = path.map(|p| p.file_name().unwrap().to_string_lossy().to_string());
            SEEN.lock().unwrap().push(name);
        }
        assert!(observe_temporary_files(observe));
        assert!(
            !observe_temporary_files(observe),
            "only the first observer is installed"
        );
        let dir = std::env::temp_dir().join(format!("trazo-atomic-seen-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        write_parts_atomic(&dir.join("seen.svg"), &[b"<svg/>"]).unwrap();
        let seen = SEEN.lock().unwrap().clone();
        let tmp = format!(".seen.svg.{}.tmp", std::process::id());
        // Other tests of this binary write files too: find this one's pair.
        let at = seen
            .iter()
            .position(|s| s.as_deref() == Some(tmp.as_str()))
            .unwrap();
        assert!(seen[at + 1..].contains(&None), "{seen:?}");
        fs::remove_dir_all(&dir).unwrap();
    }
}
