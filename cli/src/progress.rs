//! Progress on standard error for long jobs: a bar when standard error is a terminal, nothing
//! otherwise (logs and CI stay clean).

use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// Jobs with fewer items than this finish too fast to need a bar.
const MIN_ITEMS: usize = 200_000;

/// A progress callback `(done, total)` that draws `label [#####.....] 42%` on a terminal.
pub fn bar(label: &'static str) -> impl Fn(usize, usize) + Sync {
    let terminal = std::io::stderr().is_terminal();
    let start = Instant::now();
    let last = AtomicUsize::new(usize::MAX);
    move |done, total| {
        if !terminal || total < MIN_ITEMS {
            return;
        }
        let percent = done * 100 / total.max(1);
        if last.swap(percent, Ordering::Relaxed) == percent {
            return;
        }
        let filled = percent / 4;
        let mut err = std::io::stderr().lock();
        let _ = write!(
            err,
            "\r{label} [{}{}] {percent:3}% {:.1} s",
            "#".repeat(filled),
            ".".repeat(25 - filled),
            start.elapsed().as_secs_f64()
        );
        if done >= total {
            let _ = writeln!(err);
        }
        let _ = err.flush();
    }
}
