//! Signals that would otherwise leave a temporary output file behind.
//!
//! The library writes every file to a temporary file beside the target and renames it
//! ([`trazo::output::write_file_atomic`]); it tells an observer the temporary file's path. The
//! observer installed here records that path where a signal handler can read it without a lock
//! or an allocation. SIGINT, SIGTERM and SIGHUP remove the recorded file and end the program
//! with 128 + the signal number, as the default action would. SIGXFSZ (a `ulimit -f` file size
//! limit) is ignored, so that an oversized write fails with an error that the writer handles
//! (removing its temporary file) instead of killing the program.

use std::path::Path;
use std::sync::atomic::{AtomicPtr, Ordering};

/// The temporary file being written, as a leaked boxed byte slice `[len (8 bytes LE), path…]`;
/// null when there is none.
static PENDING: AtomicPtr<u8> = AtomicPtr::new(std::ptr::null_mut());

extern "C" fn on_termination(signal: libc::c_int) {
    remove_pending(&PENDING);
    // SAFETY: `_exit` is async-signal-safe.
    unsafe { libc::_exit(128 + signal) }
}

/// Installs the handlers and the library's temporary-file observer.
pub fn install() {
    trazo::output::observe_temporary_files(track);
    let handler = on_termination as extern "C" fn(libc::c_int) as libc::sighandler_t;
    // SAFETY: the handler only calls async-signal-safe code (an atomic swap, unlink, _exit).
    unsafe {
        for signal in [libc::SIGINT, libc::SIGTERM, libc::SIGHUP] {
            libc::signal(signal, handler);
        }
        libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
    }
}

/// The library's observer: records the temporary file being written, or forgets it.
fn track(path: Option<&Path>) {
    match path {
        Some(path) => register(&PENDING, path),
        None => unregister(&PENDING),
    }
}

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
    // the rest; it was swapped out of its slot, so nobody else holds it.
    unsafe {
        let len = u64::from_le_bytes(*(record as *const [u8; 8])) as usize;
        drop(Box::from_raw(std::ptr::slice_from_raw_parts_mut(
            record,
            8 + len,
        )));
    }
}

/// Removes the temporary file recorded in `slot`, if any. Meant for a signal handler: it takes
/// no lock and does not allocate for a path shorter than a few hundred bytes. The record is
/// leaked (the process is about to exit).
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
    let _ = std::fs::remove_file(std::ffi::OsStr::from_bytes(path));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pending_temporary_file_can_be_removed_from_outside() {
        let dir =
            std::env::temp_dir().join(format!("trazo-signals-pending-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let tmp = dir.join(".x.tmp");
        std::fs::write(&tmp, b"partial").unwrap();
        static SLOT: AtomicPtr<u8> = AtomicPtr::new(std::ptr::null_mut());
        register(&SLOT, &tmp);
        remove_pending(&SLOT);
        assert!(!tmp.exists());
        remove_pending(&SLOT); // nothing pending: no effect
        register(&SLOT, &tmp);
        unregister(&SLOT);
        assert!(SLOT.load(Ordering::SeqCst).is_null());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
