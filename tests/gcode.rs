//! G-code output through the binary: golden bytes, every command, a parse-back that checks
//! each word and keeps every move on the bed, `trazo stats` and bad device profiles.

mod common;

use std::path::Path;
use std::process::{Command, Output};

fn trazo(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .output()
        .unwrap()
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Every line is comments or words (a letter and a number); every XY move stays inside `bed`.
/// Returns the number of drawing moves.
fn parse_back(text: &str, bed: [f64; 4]) -> usize {
    let mut draws = 0;
    for (i, line) in text.lines().enumerate() {
        let code = line.split(';').next().unwrap().trim();
        if code.is_empty() {
            continue;
        }
        let mut g = None;
        for word in code.split_whitespace() {
            let (letter, number) = word.split_at(1);
            let v: f64 = number
                .parse()
                .unwrap_or_else(|_| panic!("line {}: bad word {word}", i + 1));
            assert!(v.is_finite() && number != "-0", "line {}: {word}", i + 1);
            match letter {
                "G" => g = Some(v as u32),
                "X" => assert!(
                    v >= bed[0] && v <= bed[2],
                    "line {}: X{v} off the bed",
                    i + 1
                ),
                "Y" => assert!(
                    v >= bed[1] && v <= bed[3],
                    "line {}: Y{v} off the bed",
                    i + 1
                ),
                "M" | "S" | "F" | "P" | "Z" => {}
                other => panic!("line {}: unexpected word letter {other}", i + 1),
            }
        }
        if g == Some(1) && code.contains('X') {
            draws += 1;
        }
    }
    draws
}

#[test]
fn plotter_gcode_golden_parses_back_and_stats_agree() {
    let dir = common::scratch("gcode-golden");
    let out = dir.join("plot.gcode");
    let svg = common::fixture("plotter/inkscape-layers.svg");
    let run = trazo(&["plotter", s(&svg), "-o", s(&out), "--device", "grbl-z"]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let text = std::fs::read_to_string(&out).unwrap();
    common::golden("inkscape-layers-grbl-z.gcode", &text);
    assert!(parse_back(&text, [0.0, 0.0, 420.0, 297.0]) > 100);
    // The same drawing as JSON, for the lengths.
    let json = dir.join("plot.json");
    assert!(trazo(&["plotter", s(&svg), "-o", s(&json)])
        .status
        .success());
    let stats = |p: &Path| String::from_utf8(trazo(&["stats", s(p)]).stdout).unwrap();
    let field = |text: &str, key: &str| -> f64 {
        let line = text.lines().find(|l| l.starts_with(key)).unwrap();
        line.split_whitespace().nth(1).unwrap().parse().unwrap()
    };
    let (g, j) = (stats(&out), stats(&json));
    assert!(
        (field(&g, "pen-down") - field(&j, "pen-down")).abs() < 0.01,
        "{g}\n{j}"
    );
    assert_eq!(field(&g, "paths"), field(&j, "paths"));
    assert!(g.contains("layers      2"), "{g}");
}

#[test]
fn every_command_writes_gcode() {
    let dir = common::scratch("gcode-every");
    let cube = common::fixture("cube.geo");
    let cases: Vec<Vec<String>> = vec![
        vec!["render".into(), s(&cube).into()],
        vec!["plot".into(), "sin(x)".into()],
        vec!["splot".into(), "x*y".into()],
    ];
    for (k, mut args) in cases.into_iter().enumerate() {
        let out = dir.join(format!("{k}.nc"));
        args.extend(["-o".into(), s(&out).into()]);
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let run = trazo(&refs);
        assert!(
            run.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&run.stderr)
        );
        let text = std::fs::read_to_string(&out).unwrap();
        assert!(
            text.starts_with("; trazo G-code for grbl-servo\n"),
            "{args:?}"
        );
        assert!(parse_back(&text, [0.0, 0.0, 297.0, 210.0]) > 3, "{args:?}");
        let stats = trazo(&["stats", s(&out)]);
        assert!(
            stats.status.success(),
            "{}",
            String::from_utf8_lossy(&stats.stderr)
        );
    }
}

#[test]
fn bad_profiles_and_off_bed_geometry() {
    let dir = common::scratch("gcode-bad");
    let svg = common::fixture("plotter/inkscape-layers.svg");
    let profiles = dir.join("mine.json");
    std::fs::write(
        &profiles,
        r#"[{"name":"slow","pen":{"servo":{"up":0,"down":90}},"draw_feed":0,
            "origin":"bottom_left","bed":[0,0,100,100],"pens":1}]"#,
    )
    .unwrap();
    let good = dir.join("small.json");
    std::fs::write(
        &good,
        r#"[{"name":"small","pen":{"z":{"up":2,"down":-1,"feed":300}},"draw_feed":800,
            "origin":"centre","bed":[-50,-40,50,40],"pens":1}]"#,
    )
    .unwrap();
    let out = dir.join("x.gcode");
    let bad = format!("slow@{}", s(&profiles));
    let run = trazo(&["plotter", s(&svg), "-o", s(&out), "--device", &bad]);
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(
        !run.status.success() && err.contains("draw_feed 0 must be positive"),
        "{err}"
    );
    assert!(!out.exists());
    let small = format!("small@{}", s(&good));
    let run = trazo(&["plotter", s(&svg), "-o", s(&out), "--device", &small]);
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "{err}");
    assert!(
        err.contains("outside the bed of small were clipped"),
        "{err}"
    );
    let text = std::fs::read_to_string(&out).unwrap();
    parse_back(&text, [-50.0, -40.0, 50.0, 40.0]);
    let run = trazo(&["plotter", s(&svg), "-o", s(&out), "--device", "hp7475b"]);
    assert!(!run.status.success());
}
