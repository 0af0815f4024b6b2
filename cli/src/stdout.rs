//! Standard output and the process's resources, handled as errors instead of panics.
//!
//! `print!` panics when standard output fails (`> /dev/full`); here a failed write is an error
//! message and a non-zero exit, and a closed pipe (`trazo stats f.svg | head -1`) ends the
//! program quietly with the status a shell shows for SIGPIPE. The rayon pool is built here too,
//! with the thread count capped, so that `RAYON_NUM_THREADS=3000` under a memory limit is an
//! error message, not a panic inside rayon.

use std::io::Write;
use trazo::{Error, Result};

/// Most worker threads, whatever `RAYON_NUM_THREADS` asks for (more than the cores of any
/// machine this runs on; each thread reserves a stack).
pub const MAX_THREADS: usize = 64;

/// The exit status after a closed pipe: 128 + SIGPIPE, as a shell reports a program it ended.
pub const BROKEN_PIPE_STATUS: u8 = 141;

/// Writes `bytes` to standard output and flushes it.
///
/// # Errors
/// [`Error::Write`] when the write fails.
pub fn write(bytes: &[u8]) -> Result<()> {
    let stdout = std::io::stdout();
    let mut lock = stdout.lock();
    lock.write_all(bytes)?;
    lock.flush()?;
    Ok(())
}

/// Whether `e` is a write to a pipe whose reader has gone.
pub fn is_broken_pipe(e: &Error) -> bool {
    match e {
        Error::Write(io) | Error::Io { source: io, .. } => {
            io.kind() == std::io::ErrorKind::BrokenPipe
        }
        _ => false,
    }
}

/// Builds rayon's global pool: `RAYON_NUM_THREADS` threads if set (at most [`MAX_THREADS`]),
/// otherwise one a core.
///
/// # Errors
/// [`Error::Invalid`] when the variable is not a number, or the threads cannot be started.
pub fn thread_pool() -> Result<()> {
    let threads = match std::env::var("RAYON_NUM_THREADS") {
        Ok(v) => v.trim().parse::<usize>().map_err(|_| {
            Error::invalid(
                "RAYON_NUM_THREADS",
                format!(
                    "'{}': expected a number of threads",
                    trazo::input_text::quote(&v)
                ),
            )
        })?,
        Err(_) => 0,
    };
    if threads > MAX_THREADS {
        eprintln!("trazo: RAYON_NUM_THREADS={threads} capped at {MAX_THREADS} threads");
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.min(MAX_THREADS))
        .build_global()
        .map_err(|e| {
            Error::invalid(
                "RAYON_NUM_THREADS",
                format!("cannot start {threads} worker threads: {e}"),
            )
        })
}
