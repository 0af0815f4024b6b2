//! Fuzz target: the `trazo` command line. The input is split at NUL bytes into arguments, and the
//! real binary runs them (in a scratch folder, under a 10 s CPU and 2 GB memory limit): it must
//! exit 0, 1 (an error message) or 2 (clap's usage error), never panic (101) or die of a signal.
//! Set `TRAZO_BIN` to the binary (default: `../target/debug/trazo`, built with `cargo build`).
#![no_main]
use libfuzzer_sys::fuzz_target;
use std::process::Command;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let args: Vec<&str> = text.split('\0').take(24).collect();
    let bin = std::env::var("TRAZO_BIN").unwrap_or_else(|_| "../target/debug/trazo".into());
    let dir = std::env::temp_dir().join(format!("trazo-fuzz-cli-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    let out = Command::new("prlimit")
        .args(["--cpu=10", "--as=2000000000", "--"])
        .arg(&bin)
        .args(&args)
        .current_dir(&dir)
        .output()
        .expect("prlimit and the trazo binary");
    let code = out.status.code();
    assert!(
        matches!(code, Some(0..=2)),
        "{args:?}: exit {code:?}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    if code == Some(1) {
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.lines().last().is_some_and(|l| l.starts_with("trazo: ") && l.len() < 1000), "{err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
});
