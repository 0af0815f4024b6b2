//! Fuzz target: the HPGL reader of `trazo stats` must return Ok or Err, never panic or hang, and
//! its figures must be finite.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::path::Path;
use trazo::stats::{hpgl_stats, StatsOptions};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(s) = hpgl_stats(text, Path::new("fuzz.hpgl"), &StatsOptions::default()) {
        assert!(s.pen_down.is_finite() && s.pen_up.is_finite() && s.plot_time.is_finite());
    }
});
