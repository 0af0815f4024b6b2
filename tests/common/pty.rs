//! Pseudo-terminals for the tests that drive `trazo` as a terminal or a serial port would
//! (`openpty`).

use std::fs::File;
use std::os::fd::FromRawFd;

/// A new pseudo-terminal in the kernel's default (cooked) mode: `(master, slave)`, both
/// close-on-exec (a child gets the slave only where it is given as its standard streams).
pub fn openpty() -> (File, File) {
    let (mut master, mut slave) = (0, 0);
    // SAFETY: openpty writes two descriptors; the name, termios and winsize pointers are null.
    let rc = unsafe {
        libc::openpty(
            &mut master,
            &mut slave,
            std::ptr::null_mut(),
            std::ptr::null(),
            std::ptr::null(),
        )
    };
    assert_eq!(rc, 0, "openpty failed");
    // SAFETY: fcntl on the descriptors just opened.
    unsafe {
        assert_eq!(libc::fcntl(master, libc::F_SETFD, libc::FD_CLOEXEC), 0);
        assert_eq!(libc::fcntl(slave, libc::F_SETFD, libc::FD_CLOEXEC), 0);
    }
    // SAFETY: the descriptors are ours, each owned by one File.
    unsafe { (File::from_raw_fd(master), File::from_raw_fd(slave)) }
}
