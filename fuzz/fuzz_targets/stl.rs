//! Fuzz target: the stl reader must return Ok or Err, never panic or hang.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::path::Path;
use trazo::model::LoadOptions;
use trazo::scene::load_bytes;

fuzz_target!(|data: &[u8]| {
    let options = LoadOptions::default().with_max_counts(100_000, 100_000);
    let _ = load_bytes(data, "stl", Path::new("fuzz.stl"), &options);
    let welded = options.with_weld_tolerance(0.01).with_skip_degenerate(true);
    let _ = load_bytes(data, "stl", Path::new("fuzz.stl"), &welded);
});
