//! `trazo plot`, `splot` and `table` are front-ends of `trazo gnuplot`'s session: the same
//! tables as a script's `set table`, and data grids read with gnuplot's data-file rules.

use std::path::Path;
use std::process::{Command, Output};

mod common;

fn trazo(dir: &Path, args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("run trazo");
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

#[test]
fn table_prints_what_a_scripts_set_table_prints() {
    let dir = common::scratch("front-table");
    let sub = trazo(
        &dir,
        &[
            "table",
            "x**2",
            "exp(-x)",
            "--xrange",
            "-1:2",
            "--samples",
            "7",
        ],
    );
    let script = trazo(
        &dir,
        &[
            "gnuplot",
            "-e",
            "set samples 7; set table; plot [-1:2] x**2, exp(-x)",
        ],
    );
    assert_eq!(sub.stdout, script.stdout);
    assert!(String::from_utf8_lossy(&sub.stdout).starts_with("Curve 0, 7 points\ni x=-1 y=1\n"));
    let sub = trazo(
        &dir,
        &[
            "table",
            "--parametric",
            "cos(t)",
            "sin(t)",
            "--trange",
            "0:pi",
            "--samples",
            "5",
        ],
    );
    let script = trazo(
        &dir,
        &[
            "gnuplot",
            "-e",
            "set parametric; set samples 5; set table; plot [0:pi] cos(t), sin(t)",
        ],
    );
    assert_eq!(sub.stdout, script.stdout);
    assert_eq!(String::from_utf8_lossy(&sub.stdout).lines().count(), 6);
    // `rand` runs one sequence through the samples (it gave one value at every sample).
    let sub = trazo(&dir, &["table", "rand(0)", "--samples", "4"]);
    let script = trazo(
        &dir,
        &["gnuplot", "-e", "set samples 4; set table; plot rand(0)"],
    );
    assert_eq!(sub.stdout, script.stdout);
    let text = String::from_utf8_lossy(&sub.stdout).into_owned();
    let ys: std::collections::BTreeSet<&str> = text
        .lines()
        .skip(1)
        .filter_map(|l| l.split(" y=").nth(1))
        .collect();
    assert_eq!(ys.len(), 4, "{text}");
}

#[test]
fn data_grids_follow_gnuplots_data_rules() {
    let dir = common::scratch("front-data");
    let z = |i: usize, j: usize| ((i * 7 + j * 3) % 5) as f64 - 1.5;
    let (mut one, mut three, mut missing) = (String::new(), String::new(), Vec::new());
    for j in 0..4 {
        for i in 0..5 {
            one.push_str(&format!("{}\n", z(i, j)));
            three.push_str(&format!("{i} {j} {}\n", z(i, j)));
        }
        one.push('\n');
        three.push('\n');
    }
    // The same grid with one node missing, written as gnuplot's three kinds of missing value.
    for mark in ["?", "nan", "-"] {
        missing.push(three.replacen("2 1 ", &format!("2 1 {mark} # "), 1));
    }
    let files = [("one.dat", &one), ("three.dat", &three)]
        .into_iter()
        .chain(["q.dat", "nan.dat", "dash.dat"].into_iter().zip(&missing));
    let mut svgs = Vec::new();
    for (name, text) in files {
        std::fs::write(dir.join(name), text).unwrap();
        let svg = name.replace(".dat", ".svg");
        trazo(&dir, &["splot", "--data", name, "--hidden3d", "-o", &svg]);
        common::check_svg(&dir.join(&svg));
        svgs.push(std::fs::read_to_string(dir.join(&svg)).unwrap());
    }
    // One column: z at (point number, block number), the same picture as the x y z file.
    assert_eq!(svgs[0], svgs[1]);
    // Every kind of missing value leaves the same hole, and it is a hole.
    assert_eq!(svgs[2], svgs[3]);
    assert_eq!(svgs[3], svgs[4]);
    assert_ne!(svgs[1], svgs[2]);
}

#[test]
fn data_files_are_read_with_one_size_limit() {
    let dir = common::scratch("front-limit");
    for args in [
        &["splot", "--data", "/dev/zero", "-o", "s.svg"][..],
        &["gnuplot", "-e", "plot '/dev/zero'", "-o", "p.svg"],
        &["gnuplot", "-e", "splot '/dev/zero'", "-o", "p.svg"],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
            .current_dir(&dir)
            .args(args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?}");
        assert!(
            err.contains("/dev/zero: the file is larger than the limit of 268435456 bytes"),
            "{args:?}: {err}"
        );
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            0,
            "nothing written"
        );
    }
}
