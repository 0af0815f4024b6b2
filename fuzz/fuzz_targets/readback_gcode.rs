//! Fuzz target: the G-code reader of `trazo stats`/`trazo preview` (arcs, units, relative moves)
//! must return Ok or Err, never panic or hang, and what it measures must be finite.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::path::Path;
use trazo::readback::{read_gcode, ReadOptions};
use trazo::stats::{measure, StatsOptions};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(plot) = read_gcode(text, Path::new("fuzz.gcode"), &ReadOptions::default()) {
        let s = measure(&plot, &StatsOptions::default());
        assert!(s.pen_down.is_finite() && s.pen_up.is_finite());
    }
});
