//! The C heap tuned for one short run over a large model.
//!
//! glibc's malloc serves large blocks with fresh `mmap`s and gives freed memory back to the
//! kernel; a run that builds and drops several arrays of a few megabytes then pays a page
//! fault for every page each time, and a growing vector pays a copy. For a process that lives
//! a fraction of a second that is pure overhead (the 100k-triangle floor of `trazo render`:
//! 15.5k page faults before, fewer after). The heap keeps what it got instead: big blocks
//! come from the main heap, which is not trimmed. Memory use at the peak
//! is unchanged; it is just not returned before the process ends.
//!
//! All threads share that one heap (one arena): memory that one thread frees — the projected
//! triangles the main thread drops once the splitter has its own copy — serves what the worker
//! threads allocate next, instead of each worker's own arena taking fresh pages. On the
//! 100k-triangle render the peak falls from 51 MiB to 42–50 MiB (by which thread frees first)
//! at the same speed; the locks a shared arena takes cost nothing measurable at two threads
//! (the render and the plotter stage were timed both ways).

/// Sets the thresholds and the one arena (no effect outside glibc).
pub fn tune() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only changes the allocator's parameters; it is called before any thread
    // is started.
    unsafe {
        const GIB: libc::c_int = 1 << 30;
        libc::mallopt(libc::M_MMAP_THRESHOLD, GIB);
        libc::mallopt(libc::M_TRIM_THRESHOLD, GIB);
        libc::mallopt(libc::M_ARENA_MAX, 1);
    }
}
