//! Atomic file output: the bytes are made in memory first, then written to a temporary file in
//! the target's directory and renamed over the target, so no reader ever sees a half-written
//! file and no temporary file outlives the program.
//!
//! The temporary file exists only while the finished bytes are written (not while a drawing is
//! rasterised or an optimiser runs), every error removes it and is reported under the target's
//! name, and while it exists its path is registered so that a signal handler (the CLI installs one
//! for SIGINT, SIGTERM and SIGHUP) can remove it with [`remove_pending_temp`] before exiting.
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
use std::sync::atomic::{AtomicPtr, Ordering};

/// The temporary file being written, as a leaked boxed byte slice `[len (8 bytes LE), path…]`;
/// null when there is none.
static PENDING: AtomicPtr<u8> = AtomicPtr::new(std::ptr::null_mut());

/// Registers `path` as the pending temporary file in `slot`.
fn register(slot: &AtomicPtr<u8>, path: &Path) {
    use std::os::unix::ffi::OsStrExt;
    let bytes = path.as_os_str().as_bytes();
    let mut record = Vec::with_capacity(8 + bytes.len());
    record.extend_from_slice(&(bytes.len() as u64).to_le_bytes());
    record.extend_from_slice(bytes);
    let leaked = Box::leak(record.into_boxed_slice());
    let old = slot.swap(leaked.as_mut_ptr(), Ordering::SeqCst);
    free(old);
}

/// Forgets the pending temporary file in `slot` (it was renamed or removed).
fn unregister(slot: &AtomicPtr<u8>) {
    free(slot.swap(std::ptr::null_mut(), Ordering::SeqCst));
}

fn free(record: *mut u8) {
    if record.is_null() {
        return;
    }
    // SAFETY: `record` came from `register`'s leaked box, whose first 8 bytes hold the length of
    // the rest; it was swapped out of PENDING, so nobody else holds it.
    unsafe {
        let len = u64::from_le_bytes(*(record as *const [u8; 8])) as usize;
        drop(Box::from_raw(std::ptr::slice_from_raw_parts_mut(
            record,
            8 + len,
        )));
    }
}

/// Removes the temporary file being written, if any. Meant for a signal handler: it takes no
/// lock and does not allocate for a path shorter than a few hundred bytes. The registration is
/// leaked (the process is about to exit).
pub fn remove_pending_temp() {
    remove_pending(&PENDING);
}

fn remove_pending(slot: &AtomicPtr<u8>) {
    use std::os::unix::ffi::OsStrExt;
    let record = slot.swap(std::ptr::null_mut(), Ordering::SeqCst);
    if record.is_null() {
        return;
    }
    // SAFETY: as in `free`; the record is never freed afterwards.
    let path = unsafe {
        let len = u64::from_le_bytes(*(record as *const [u8; 8])) as usize;
        std::slice::from_raw_parts(record.add(8), len)
    };
    let _ = fs::remove_file(std::ffi::OsStr::from_bytes(path));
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
    register(&PENDING, tmp);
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
    unregister(&PENDING);
    result.map_err(|e| Error::io(path, e))
}

/// Bytes in memory as a list of blocks of at least [`CHUNK`] bytes: a large file is copied
/// once, where one growing vector would copy it again at every doubling.
#[derive(Default)]
struct Chunks(Vec<Vec<u8>>);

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
    fn a_pending_temporary_file_can_be_removed_from_outside() {
        let dir = std::env::temp_dir().join(format!("trazo-atomic-pending-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let tmp = dir.join(".x.tmp");
        fs::write(&tmp, b"partial").unwrap();
        static SLOT: AtomicPtr<u8> = AtomicPtr::new(std::ptr::null_mut());
        register(&SLOT, &tmp);
        remove_pending(&SLOT);
        assert!(!tmp.exists());
        remove_pending(&SLOT); // nothing pending: no effect
        register(&SLOT, &tmp);
        unregister(&SLOT);
        assert!(SLOT.load(Ordering::SeqCst).is_null());
    }
}
