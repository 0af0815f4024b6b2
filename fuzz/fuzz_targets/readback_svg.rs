//! Fuzz target: the SVG reader of `trazo stats`/`trazo preview` (roxmltree + usvg, then the
//! page flip and the float-resolution note) must return Ok or Err, never panic or hang, and the
//! preview page of what it reads must build.
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::path::Path;
use trazo::backend::{html_string, HtmlOptions};
use trazo::readback::{read_svg_plot, ReadOptions};
use trazo::stats::{measure, StatsOptions};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(plot) = read_svg_plot(text, Path::new("fuzz.svg"), &ReadOptions::default()) {
        let s = measure(&plot, &StatsOptions::default());
        assert!(s.pen_down.is_finite() && s.pen_up.is_finite());
        let page = html_string(&plot, &s, &HtmlOptions::default());
        assert!(!page.contains("NaN"));
    }
});
