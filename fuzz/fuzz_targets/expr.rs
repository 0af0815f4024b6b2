//! Fuzz target: gnuplot expressions and definitions: parse, compile, evaluate.
#![no_main]
use libfuzzer_sys::fuzz_target;
use trazo::expr::Context;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let mut ctx = Context::new();
    // Definitions first (up to the last ';'), then one expression of x and y.
    let (defs, expr) = text.rsplit_once(';').unwrap_or(("", text));
    let _ = ctx.define_all(defs);
    if let Ok(f) = ctx.compile(expr, &["x", "y"]) {
        let _ = f.eval(&[0.5, -1.25]);
    }
    let _ = ctx.eval(expr);
});
