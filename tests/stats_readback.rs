//! `trazo stats` on the readback readers, through the binary: issue 12's hostile cases (tiny
//! viewBox, absurd option values, NUL and garbage files, coordinates far from the origin), HP-GL
//! arcs, G-code read with a machine profile, and one report per file.

mod common;

use std::path::Path;
use std::process::{Command, Output};

fn trazo(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

fn stdout(out: &Output) -> String {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout.clone()).unwrap()
}

/// The error line of a failed run, checked to be one line with exit status 1 and no output.
fn refused(out: &Output) -> String {
    assert_eq!(out.status.code(), Some(1), "{out:?}");
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(err.lines().count(), 1, "{err}");
    err
}

fn field(report: &str, key: &str) -> String {
    report
        .lines()
        .find(|l| l.starts_with(key))
        .unwrap_or_else(|| panic!("no {key} in {report}"))[12..]
        .to_string()
}

fn mm(report: &str, key: &str) -> f64 {
    field(report, key).trim_end_matches(" mm").parse().unwrap()
}

#[test]
fn hostile_files_and_options_of_issue_12() {
    let dir = common::scratch("stats-hostile");
    let put = |name: &str, bytes: &[u8]| std::fs::write(dir.join(name), bytes).unwrap();
    // All NUL and garbage: errors naming the file and line, not "0 paths".
    put("nul.svg", &[0u8; 1 << 16]);
    let e = refused(&trazo(&dir, &["stats", "nul.svg"]));
    assert!(e.starts_with("trazo: nul.svg:1: a NUL byte"), "{e}");
    put("junk.svg", b"\x01\x02 not xml at all <<<");
    let e = refused(&trazo(&dir, &["stats", "junk.svg"]));
    assert!(
        e.contains("junk.svg:1:") && e.contains("malformed XML"),
        "{e}"
    );
    put("nul.hpgl", &[0u8; 100]);
    assert!(refused(&trazo(&dir, &["stats", "nul.hpgl"])).contains("nul.hpgl:1:"));
    // A tiny viewBox gave "NaN mm".
    put(
        "tiny.svg",
        br#"<svg xmlns="http://www.w3.org/2000/svg" width="10mm" height="10mm" viewBox="0 0 1e-30 1e-30">
<line x1="0" y1="0" x2="1e-30" y2="1e-30" stroke="black"/></svg>"#,
    );
    let out = trazo(&dir, &["stats", "tiny.svg"]);
    let all = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(!all.contains("NaN") && !all.contains("inf"), "{all}");
    // Absurd option values: clear errors.
    put(
        "a.svg",
        br#"<svg xmlns="http://www.w3.org/2000/svg" width="10mm" height="10mm" viewBox="0 0 10 10">
<line x1="1" y1="5" x2="1.001" y2="5" stroke="black"/></svg>"#,
    );
    for (flag, value, expected) in [
        ("--pen-lift-time", "1e308", "expected 0 to 60 s"),
        ("--pen-down-speed", "NaN", "expected 0.01 to 100000 mm/s"),
        ("--pen-up-speed", "-1", "expected 0.01 to 100000 mm/s"),
        ("--tolerance", "0", "expected 1e-6 to 100 mm"),
    ] {
        let arg = format!("{flag}={value}");
        let e = refused(&trazo(&dir, &["stats", "a.svg", &arg]));
        assert!(e.contains(expected), "{flag} {value}: {e}");
    }
    // 0.001 mm near the origin is exact; at 100 m it cannot be, and the report says so.
    assert_eq!(
        field(&stdout(&trazo(&dir, &["stats", "a.svg"])), "pen-down"),
        "0.001 mm"
    );
    put(
        "far.svg",
        br#"<svg xmlns="http://www.w3.org/2000/svg" width="200000mm" height="10mm" viewBox="0 0 200000 10">
<line x1="100000" y1="5" x2="100000.001" y2="5" stroke="black"/></svg>"#,
    );
    let far = stdout(&trazo(&dir, &["stats", "far.svg"]));
    assert!(
        field(&far, "warning").contains("resolve only about 0.0119 mm"),
        "{far}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn hpgl_arcs_gcode_profiles_and_several_files() {
    let dir = common::scratch("stats-formats");
    // A circle of radius 400 units (10 mm at 0.025 mm) and a half arc about a relative centre.
    std::fs::write(
        dir.join("c.hpgl"),
        "IN;SP1;PU2000,2000;CI400;PU0,0;PD;AR400,0,-180;PU;SP0;",
    )
    .unwrap();
    let r = stdout(&trazo(&dir, &["stats", "c.hpgl"]));
    let expected = 2.0 * std::f64::consts::PI * 10.0 + std::f64::consts::PI * 10.0;
    assert!(
        (mm(&r, "pen-down") - expected).abs() < 5e-4 * expected,
        "{r}"
    );
    assert_eq!(field(&r, "paths"), "2");
    // Foreign G-code driving a servo: the grbl-servo profile says which S lowers the pen.
    std::fs::write(
        dir.join("s.gcode"),
        "G21 G90\nM3 S0\nG0 X10 Y0\nM3 S90\nG0 X30 Y0\nM3 S0\nG0 X0 Y0\n",
    )
    .unwrap();
    let plain = stdout(&trazo(&dir, &["stats", "s.gcode"]));
    assert_eq!(field(&plain, "paths"), "0", "{plain}");
    let servo = stdout(&trazo(
        &dir,
        &["stats", "s.gcode", "--device", "grbl-servo"],
    ));
    assert_eq!(field(&servo, "paths"), "1", "{servo}");
    assert_eq!(mm(&servo, "pen-down"), 20.0);
    // Several files: one report each, in order; one bad file fails the whole run.
    let both = stdout(&trazo(&dir, &["stats", "c.hpgl", "s.gcode"]));
    let reports: Vec<&str> = both.split("\n\n").collect();
    assert_eq!(reports.len(), 2);
    assert_eq!(field(reports[0], "file"), "c.hpgl");
    assert_eq!(field(reports[1], "file"), "s.gcode");
    std::fs::write(dir.join("bad.plt"), "IN;PDnan;").unwrap();
    let e = refused(&trazo(&dir, &["stats", "c.hpgl", "bad.plt"]));
    assert!(e.contains("bad.plt:1:"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
