//! Helpers shared by the integration tests: external validators and fixture loading.
//!
//! A validator that is not installed skips its check with a notice — except under CI (`CI` set),
//! where `.ci/run` installs them and a missing one is a failure.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// Whether `name` is on the PATH. Under CI a missing tool fails the test.
pub fn tool(name: &str) -> bool {
    let found = Command::new("sh")
        .arg("-c")
        .arg(format!("command -v {name}"))
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        assert!(
            std::env::var_os("CI").is_none(),
            "{name} is required under CI (.ci/run installs it)"
        );
        eprintln!("notice: {name} not installed; skipping its check");
    }
    found
}

/// A fresh scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("trazo-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The path of a bundled fixture.
pub fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures")
        .join(name)
}

/// Renders an SVG with rsvg-convert (`RSVG_LOG=1`, whose log — not its exit code — reports bad
/// path data) and returns the PNG path. Panics on any complaint.
pub fn check_svg(svg: &Path) -> Option<PathBuf> {
    if !tool("rsvg-convert") {
        return None;
    }
    let png = svg.with_extension("rsvg.png");
    let out = Command::new("rsvg-convert")
        .env("RSVG_LOG", "1")
        .arg("-o")
        .arg(&png)
        .arg(svg)
        .output()
        .unwrap();
    let log = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.status.success()
            && !log.contains("could not parse")
            && !log.to_lowercase().contains("error"),
        "{}: {log}",
        svg.display()
    );
    Some(png)
}

/// `qpdf --check` and `mutool draw` (qpdf does not look inside content streams); poppler's
/// `Syntax Error` lines from pdftoppm count as failures too.
pub fn check_pdf(pdf: &Path) {
    if tool("qpdf") {
        let out = Command::new("qpdf")
            .arg("--check")
            .arg(pdf)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "qpdf --check {}: {}",
            pdf.display(),
            String::from_utf8_lossy(&out.stdout)
        );
    }
    if tool("mutool") {
        let png = pdf.with_extension("mu.png");
        let out = Command::new("mutool")
            .arg("draw")
            .arg("-q")
            .arg("-o")
            .arg(&png)
            .arg(pdf)
            .output()
            .unwrap();
        let log = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.success() && !log.contains("error"),
            "mutool draw {}: {log}",
            pdf.display()
        );
    }
    if tool("pdftoppm") {
        let prefix = pdf.with_extension("poppler");
        let out = Command::new("pdftoppm")
            .args(["-r", "20", "-png"])
            .arg(pdf)
            .arg(&prefix)
            .output()
            .unwrap();
        let log = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.success() && !log.contains("Syntax Error"),
            "pdftoppm {}: {log}",
            pdf.display()
        );
    }
}

/// hp2xx, always under a timeout (it hangs on some bad input), requiring `ignored: 0`.
pub fn check_hpgl(hpgl: &Path) {
    if !tool("hp2xx") || !tool("timeout") {
        return;
    }
    let png = hpgl.with_extension("hp2xx.png");
    let out = Command::new("timeout")
        .arg("20")
        .arg("hp2xx")
        .args(["-m", "png", "-f"])
        .arg(&png)
        .arg(hpgl)
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    let log = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success(), "hp2xx {}: {log}", hpgl.display());
    assert!(
        log.contains("ignored: 0"),
        "hp2xx ignored commands in {}: {log}",
        hpgl.display()
    );
}
