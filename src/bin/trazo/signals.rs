//! Signals that would otherwise leave a temporary output file behind.
//!
//! SIGINT, SIGTERM and SIGHUP remove the temporary file being written (see
//! [`trazo::backend::remove_pending_temp`]) and end the program with 128 + the signal number, as
//! the default action would. SIGXFSZ (a `ulimit -f` file size limit) is ignored, so that an
//! oversized write fails with an error that the writer handles (removing its temporary file)
//! instead of killing the program.

extern "C" fn on_termination(signal: libc::c_int) {
    trazo::backend::remove_pending_temp();
    // SAFETY: `_exit` is async-signal-safe.
    unsafe { libc::_exit(128 + signal) }
}

/// Installs the handlers.
pub fn install() {
    let handler = on_termination as extern "C" fn(libc::c_int) as libc::sighandler_t;
    // SAFETY: the handler only calls async-signal-safe code (an atomic swap, unlink, _exit).
    unsafe {
        for signal in [libc::SIGINT, libc::SIGTERM, libc::SIGHUP] {
            libc::signal(signal, handler);
        }
        libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
    }
}
