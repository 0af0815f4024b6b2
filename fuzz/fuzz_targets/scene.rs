//! Fuzz target: JSON scenes (inline models only; file references are refused).
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = trazo::render::scene_file::parse_scene(text, Path::new("fuzz.json"), None);
    }
});
