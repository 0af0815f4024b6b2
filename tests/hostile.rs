//! Hostile input against the `trazo` binary (issue 12): every case runs the real command — under a
//! memory cap (`prlimit --as`) where the case is about memory — and checks the exit code, the
//! message, and that no output or temporary file is left behind. Large inputs are generated here,
//! never checked in.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Address-space cap of the memory cases: far below what the unbounded code asked for (2.6 to
/// 16.8 GB), far above what the bounded code needs.
const CAP: &str = "1500000000";

struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

fn finish(out: Output) -> Run {
    Run {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

fn trazo() -> Command {
    Command::new(env!("CARGO_BIN_EXE_trazo"))
}

/// `trazo args` in `dir` under the memory cap.
fn capped(dir: &Path, args: &[&str]) -> Run {
    assert!(common::tool("prlimit"), "prlimit (util-linux) is needed");
    let out = Command::new("prlimit")
        .arg(format!("--as={CAP}"))
        .arg("--")
        .arg(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    finish(out)
}

/// `trazo args` in `dir`.
fn run(dir: &Path, args: &[&str]) -> Run {
    finish(trazo().args(args).current_dir(dir).output().unwrap())
}

/// The files in `dir`, sorted.
fn files(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// A refusal: exit 1, one line on standard error containing `message`, no file but `inputs`.
fn refused(r: &Run, message: &str, dir: &Path, inputs: &[&str]) {
    assert_eq!(r.code, Some(1), "exit code; stderr: {}", r.stderr);
    let last = r.stderr.lines().last().unwrap_or("");
    assert!(
        last.starts_with("trazo: ") && last.contains(message),
        "expected '{message}' in: {}",
        r.stderr
    );
    assert!(last.len() < 300, "a short message: {} bytes", last.len());
    assert_eq!(files(dir), inputs, "no file left behind");
}

/// A success: exit 0, and exactly `expected` files in `dir`.
fn succeeded(r: &Run, dir: &Path, expected: &[&str]) {
    assert_eq!(r.code, Some(0), "exit code; stderr: {}", r.stderr);
    assert_eq!(files(dir), expected);
}

/// A binary STL of `n` copies of one triangle.
fn identical_triangles_stl(path: &Path, n: u32) {
    let mut bytes = vec![0u8; 80];
    bytes.extend_from_slice(&n.to_le_bytes());
    let mut record = Vec::with_capacity(50);
    for v in [
        0f32, 0.0, 1.0, 0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 10.0, 0.0,
    ] {
        record.extend_from_slice(&v.to_le_bytes());
    }
    record.extend_from_slice(&[0, 0]);
    for _ in 0..n {
        bytes.extend_from_slice(&record);
    }
    std::fs::write(path, bytes).unwrap();
}

fn svg_paths(path: &Path) -> usize {
    std::fs::read_to_string(path)
        .unwrap()
        .matches("<path")
        .count()
        + std::fs::read_to_string(path)
            .unwrap()
            .matches("<polyline")
            .count()
}

#[test]
fn identical_triangles_keep_memory_linear() {
    // 50,000 copies: the flat grid's u32 counter wrapped and panicked; 30,000 asked for 7.2 GB.
    let dir = common::scratch("hostile-identical");
    identical_triangles_stl(&dir.join("same.stl"), 50_000);
    let r = capped(&dir, &["render", "same.stl", "-o", "out.svg"]);
    succeeded(&r, &dir, &["out.svg", "same.stl"]);
}

#[test]
fn stacked_squares_seen_from_the_top_keep_memory_linear_and_stop_early() {
    // Unit squares at z = 0, 1, 2, …: 40,000 asked for 16.8 GB before, the 10,000 here for about
    // 3 GB (over the cap); each lower edge is hidden by the top square, found first.
    let dir = common::scratch("hostile-stacked");
    let n = 10_000;
    let mut geo = format!("{} {} {}\n", 4 * n, n, 5 * n);
    for z in 0..n {
        for (x, y) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
            geo.push_str(&format!("{x} {y} {z}\n"));
        }
    }
    for k in 0..n {
        let b = 4 * k + 1;
        geo.push_str(&format!("4 {} {} {} {}\n", b, b + 1, b + 2, b + 3));
    }
    std::fs::write(dir.join("stack.geo"), geo).unwrap();
    let r = capped(
        &dir,
        &["render", "stack.geo", "--view", "top", "-o", "out.svg"],
    );
    succeeded(&r, &dir, &["out.svg", "stack.geo"]);
    // The top square's four sides, nothing else.
    assert_eq!(
        svg_paths(&dir.join("out.svg")),
        4,
        "the four sides of the top square"
    );
}

#[test]
fn the_largest_face_allowed_keeps_memory_linear() {
    // One valid 65,536-vertex face (the documented limit) asked for 5.5 GB.
    let dir = common::scratch("hostile-big-face");
    let n = 65_536;
    let mut geo = format!("{n} 1 {}\n", n + 1);
    for k in 0..n {
        let a = k as f64 / n as f64 * std::f64::consts::TAU;
        geo.push_str(&format!("{:.9} {:.9} 0\n", a.cos(), a.sin()));
    }
    geo.push_str(&n.to_string());
    for k in 1..=n {
        geo.push_str(&format!(" {k}"));
    }
    geo.push('\n');
    std::fs::write(dir.join("disc.geo"), geo).unwrap();
    let r = capped(
        &dir,
        &["render", "disc.geo", "--view", "front", "-o", "out.svg"],
    );
    succeeded(&r, &dir, &["disc.geo", "out.svg"]);
}

#[test]
fn sizes_without_a_bound_are_refused_with_the_limit() {
    let dir = common::scratch("hostile-sizes");
    let r = capped(&dir, &["table", "x", "--samples", "1000000000"]);
    refused(&r, "1000000000: expected 2 to 1000000", &dir, &[]);
    for args in [
        &["splot", "x*y", "--isosamples", "100000", "-o", "s.svg"][..],
        &[
            "splot",
            "x*y",
            "--isosamples",
            "100000,100000",
            "--hidden3d",
            "-o",
            "s.svg",
        ],
        &[
            "splot",
            "x*y",
            "--isosamples",
            "3000",
            "--hidden3d",
            "-o",
            "s.svg",
        ],
    ] {
        let r = capped(&dir, args);
        refused(&r, "the limit is 1000000 points a grid", &dir, &[]);
    }
}

#[test]
fn side_inputs_are_read_with_a_size_limit() {
    let dir = common::scratch("hostile-side");
    std::os::unix::fs::symlink("/dev/zero", dir.join("zero.svg")).unwrap();
    let limit = "larger than the limit of 268435456 bytes";
    let cube = common::fixture("cube.geo");
    let cube = cube.to_str().unwrap();
    let cases: [&[&str]; 5] = [
        &["splot", "--data", "/dev/zero", "-o", "s.svg"],
        &["render", cube, "--lighting", "/dev/zero", "-o", "c.svg"],
        &["render", cube, "--device", "d@/dev/zero", "-o", "c.hpgl"],
        &["render", cube, "--device", "d@/dev/zero", "-o", "c.gcode"],
        &["stats", "zero.svg"],
    ];
    for args in cases {
        let r = capped(&dir, args);
        refused(&r, limit, &dir, &["zero.svg"]);
    }
}

#[test]
fn a_huge_token_gives_a_short_message() {
    // A 50 MB token gave a 50 MB error line (and a 1 GiB one aborted allocating it); 20 MB here.
    let dir = common::scratch("hostile-token");
    let token = "7".repeat(20 << 20);
    std::fs::write(dir.join("one.geo"), format!("{token} 1 3\n")).unwrap();
    let r = capped(&dir, &["render", "one.geo", "-o", "out.svg"]);
    refused(&r, "one.geo:1: ", &dir, &["one.geo"]);
    assert!(r.stderr.contains('…'), "the quote is cut: {}", r.stderr);
}

#[test]
fn a_full_disk_on_standard_output_is_an_error_not_a_panic() {
    let dir = common::scratch("hostile-full");
    let full = || std::fs::File::create("/dev/full").unwrap();
    let svg = dir.join("c.svg");
    succeeded(
        &run(
            &dir,
            &[
                "render",
                common::fixture("cube.geo").to_str().unwrap(),
                "-o",
                "c.svg",
            ],
        ),
        &dir,
        &["c.svg"],
    );
    for args in [
        &["stats", svg.to_str().unwrap()][..],
        &[
            "render",
            common::fixture("house.geo").to_str().unwrap(),
            "--dump-scene",
        ],
        &["table", "x"],
    ] {
        let out = trazo()
            .args(args)
            .stdout(full())
            .current_dir(&dir)
            .output()
            .unwrap();
        let r = finish(out);
        refused(&r, "No space left on device", &dir, &["c.svg"]);
    }
}

#[test]
fn a_closed_pipe_ends_quietly() {
    let dir = common::scratch("hostile-pipe");
    let mut child = trazo()
        .args(["table", "x", "--samples", "200000"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(141));
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(files(&dir).is_empty());
}

#[test]
fn thousands_of_threads_are_capped() {
    let dir = common::scratch("hostile-threads");
    let out = Command::new("prlimit")
        .arg(format!("--as={CAP}"))
        .arg("--")
        .arg(env!("CARGO_BIN_EXE_trazo"))
        .args(["render", common::fixture("cube.geo").to_str().unwrap()])
        .args(["-o", "c.svg"])
        .env("RAYON_NUM_THREADS", "3000")
        .current_dir(&dir)
        .output()
        .unwrap();
    let r = finish(out);
    succeeded(&r, &dir, &["c.svg"]);
    assert!(r.stderr.contains("capped at 64 threads"), "{}", r.stderr);
}

#[test]
fn a_file_size_limit_leaves_no_temporary_file() {
    // `ulimit -f 1`: a write past 1 KiB fails (SIGXFSZ used to kill trazo before it cleaned up).
    let dir = common::scratch("hostile-ulimit");
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -f 1 && exec '{}' render '{}' -o out.svg",
            env!("CARGO_BIN_EXE_trazo"),
            common::fixture("teapot.obj").display()
        ))
        .current_dir(&dir)
        .output()
        .unwrap();
    let r = finish(out);
    refused(&r, "out.svg: ", &dir, &[]);
    assert!(
        !r.stderr.contains(".tmp"),
        "names the -o path: {}",
        r.stderr
    );
}

#[test]
fn killing_a_render_leaves_no_temporary_file() {
    let dir = common::scratch("hostile-kill");
    for delay_ms in [300, 1500] {
        let child = trazo()
            .args(["render", common::fixture("teapot.obj").to_str().unwrap()])
            .args(["--fill", "#c0c0c0", "-o", "out.png", "--dpi", "1000"])
            .current_dir(&dir)
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_millis(delay_ms));
        let pid = child.id().to_string();
        let _ = Command::new("kill").args(["-TERM", &pid]).status();
        let out = child.wait_with_output().unwrap();
        let left: Vec<String> = files(&dir)
            .into_iter()
            .filter(|f| f.ends_with(".tmp"))
            .collect();
        assert!(left.is_empty(), "{left:?} after {out:?}");
        let _ = std::fs::remove_file(dir.join("out.png"));
    }
}

fn write(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

#[test]
fn a_bom_changes_nothing_in_any_text_reader() {
    let dir = common::scratch("hostile-bom");
    let obj = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n";
    let geo = b"3 1 4\n0 0 0\n1 0 0\n0 1 0\n3 1 2 3\n";
    for (name, body) in [("t.obj", &obj[..]), ("t.geo", &geo[..])] {
        write(&dir, name, body);
        write(
            &dir,
            &format!("bom-{name}"),
            &[b"\xEF\xBB\xBF", body].concat(),
        );
        let plain = run(&dir, &["render", name, "-o", "plain.svg"]);
        let bom = run(&dir, &["render", &format!("bom-{name}"), "-o", "bom.svg"]);
        assert_eq!(plain.code, Some(0), "{}", plain.stderr);
        assert_eq!(bom.code, Some(0), "{}", bom.stderr);
        assert_eq!(
            std::fs::read(dir.join("plain.svg")).unwrap(),
            std::fs::read(dir.join("bom.svg")).unwrap(),
            "{name} with a BOM draws the same"
        );
    }
}

#[test]
fn obj_lines_with_trailing_comments_are_read() {
    let dir = common::scratch("hostile-obj-comment");
    write(
        &dir,
        "c.obj",
        b"v 0 0 0 # origin\nv 1 0 0\nv 0 1 0 # c\nf 1 2 3 # the face\n",
    );
    write(&dir, "p.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    let a = run(&dir, &["render", "c.obj", "-o", "c.svg"]);
    let b = run(&dir, &["render", "p.obj", "-o", "p.svg"]);
    assert_eq!(a.code, Some(0), "{}", a.stderr);
    assert_eq!(b.code, Some(0), "{}", b.stderr);
    assert_eq!(
        std::fs::read(dir.join("c.svg")).unwrap(),
        std::fs::read(dir.join("p.svg")).unwrap()
    );
}

#[test]
fn cull_keeps_the_edges_of_an_open_model() {
    let dir = common::scratch("hostile-cull");
    write(
        &dir,
        "one.geo",
        b"4 1 5\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 1 2 3 4\n",
    );
    let r = run(&dir, &["render", "one.geo", "--cull", "-o", "out.svg"]);
    succeeded(&r, &dir, &["one.geo", "out.svg"]);
    assert_eq!(
        svg_paths(&dir.join("out.svg")),
        4,
        "the four sides are drawn"
    );
}

#[test]
fn splot_takes_the_ranges_plot_takes() {
    let dir = common::scratch("hostile-range");
    let r = run(
        &dir,
        &[
            "splot", "x*y", "--xrange", "[-1:3]", "--yrange", "-pi:pi", "-o", "s.svg",
        ],
    );
    succeeded(&r, &dir, &["s.svg"]);
}

#[test]
fn precision_above_nine_is_refused() {
    let dir = common::scratch("hostile-precision");
    let cube = common::fixture("cube.geo");
    let r = run(
        &dir,
        &[
            "render",
            cube.to_str().unwrap(),
            "--precision",
            "12",
            "-o",
            "c.svg",
        ],
    );
    refused(&r, "12: expected 0 to 9 decimals", &dir, &[]);
}

#[test]
fn huge_pen_lift_times_are_refused() {
    let dir = common::scratch("hostile-lift");
    let cube = common::fixture("cube.geo");
    succeeded(
        &run(&dir, &["render", cube.to_str().unwrap(), "-o", "c.svg"]),
        &dir,
        &["c.svg"],
    );
    let r = run(&dir, &["stats", "c.svg", "--pen-lift-time", "1e308"]);
    refused(&r, "expected 0 to 60 s", &dir, &["c.svg"]);
    assert!(r.stdout.is_empty());
}

#[test]
fn flags_a_scene_file_sets_are_refused_not_dropped() {
    let dir = common::scratch("hostile-scene-flags");
    let cube = common::fixture("cube.geo");
    let dump = run(&dir, &["render", cube.to_str().unwrap(), "--dump-scene"]);
    assert_eq!(dump.code, Some(0), "{}", dump.stderr);
    write(&dir, "scene.json", dump.stdout.as_bytes());
    let r = run(
        &dir,
        &[
            "render",
            "scene.json",
            "--view",
            "top",
            "--hidden",
            "dashed",
            "--rotate-x",
            "30",
            "--page",
            "A3",
            "-o",
            "s.svg",
        ],
    );
    refused(
        &r,
        "scene.json: --view, --rotate-x, --hidden, --page set in the scene file",
        &dir,
        &["scene.json"],
    );
    // Output options still apply.
    let r = run(
        &dir,
        &["render", "scene.json", "--precision", "1", "-o", "s.svg"],
    );
    succeeded(&r, &dir, &["s.svg", "scene.json"]);
}

#[test]
fn a_scene_file_plotted_gets_the_margin_rule_of_the_command_line() {
    let dir = common::scratch("hostile-scene-margin");
    let cube = common::fixture("cube.geo");
    let flags = ["--margin", "0"];
    let direct = run(
        &dir,
        &[
            &["render", cube.to_str().unwrap(), "-o", "direct.hpgl"][..],
            &flags,
        ]
        .concat(),
    );
    assert_eq!(direct.code, Some(0), "{}", direct.stderr);
    assert!(
        direct.stderr.contains("margin raised to"),
        "{}",
        direct.stderr
    );
    let dump = run(
        &dir,
        &[
            &["render", cube.to_str().unwrap(), "--dump-scene"][..],
            &flags,
        ]
        .concat(),
    );
    write(&dir, "scene.json", dump.stdout.as_bytes());
    let scene = run(&dir, &["render", "scene.json", "-o", "scene.hpgl"]);
    assert_eq!(scene.code, Some(0), "{}", scene.stderr);
    assert!(
        scene.stderr.contains("margin raised to"),
        "{}",
        scene.stderr
    );
    assert_eq!(
        std::fs::read(dir.join("direct.hpgl")).unwrap(),
        std::fs::read(dir.join("scene.hpgl")).unwrap()
    );
}

#[test]
fn the_readme_contour_plot_fits_the_default_plotter() {
    // Contour layers use pens past the hp7475a's six: they are cycled, with a note.
    let dir = common::scratch("hostile-pens");
    let r = run(
        &dir,
        &[
            "splot",
            "sin(x)*cos(y)",
            "--view",
            "70,45",
            "--hidden3d",
            "--contour",
            "both",
            "--levels",
            "auto:8",
            "-o",
            "s.hpgl",
        ],
    );
    succeeded(&r, &dir, &["s.hpgl"]);
    assert!(
        r.stderr.contains("plotted with pen") && r.stderr.contains("hp7475a has pens 1 to 6"),
        "{}",
        r.stderr
    );
    let hpgl = std::fs::read_to_string(dir.join("s.hpgl")).unwrap();
    let pens: Vec<u32> = hpgl
        .split(';')
        .filter_map(|c| c.trim().strip_prefix("SP")?.parse().ok())
        .collect();
    // Pens 1 to 6, then SP0 (the pen put away) at the end.
    let (last, drawn) = pens.split_last().unwrap();
    assert_eq!(*last, 0);
    assert!(drawn.iter().all(|p| (1..=6).contains(p)), "{pens:?}");
    common::check_hpgl(&dir.join("s.hpgl"));
}

#[test]
fn a_blank_page_says_why() {
    let dir = common::scratch("hostile-blank");
    identical_triangles_stl(&dir.join("none.stl"), 0);
    write(&dir, "flat.obj", b"v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
    let house = common::fixture("house.geo");
    let cases: [(&[&str], &str); 3] = [
        (&["render", "none.stl", "-o", "a.svg"], "a.svg"),
        (
            &["render", "flat.obj", "--skip-degenerate", "-o", "b.svg"],
            "b.svg",
        ),
        (
            &[
                "render",
                house.to_str().unwrap(),
                "--weld",
                "1e308",
                "-o",
                "c.svg",
            ],
            "c.svg",
        ),
    ];
    for (args, out) in cases {
        let r = run(&dir, args);
        assert!(
            r.stderr.contains("trazo: warning: the page is blank")
                || (r.code == Some(1) && r.stderr.starts_with("trazo: ")),
            "{args:?}: {:?} {}",
            r.code,
            r.stderr
        );
        if r.code == Some(0) {
            assert!(dir.join(out).exists());
        } else {
            assert!(!dir.join(out).exists());
        }
        // With --strict the warning is an error: exit 1, the reason, no output.
        let _ = std::fs::remove_file(dir.join(out));
        let strict = run(&dir, &[args, &["--strict"]].concat());
        assert_eq!(strict.code, Some(1), "{args:?} --strict: {}", strict.stderr);
        let last = strict.stderr.lines().last().unwrap_or("");
        assert!(
            last.starts_with("trazo: ")
                && (last.contains("the page is blank") || last.contains("collapsed")),
            "{args:?} --strict: {}",
            strict.stderr
        );
        assert!(!dir.join(out).exists(), "{args:?} --strict wrote {out}");
    }
}

#[test]
fn a_weld_that_collapses_faces_says_how_many() {
    // --weld 3.5 on the house merges corners of its small faces: 9 segments instead of 15, and
    // it used to say nothing.
    let dir = common::scratch("hostile-weld-collapse");
    let house = common::fixture("house.geo");
    let house = house.to_str().unwrap();
    let all = run(&dir, &["render", house, "-o", "all.svg"]);
    assert_eq!(all.code, Some(0), "{}", all.stderr);
    assert!(!all.stderr.contains("collapsed"), "{}", all.stderr);
    let r = run(
        &dir,
        &["render", house, "--weld", "3.5", "-o", "welded.svg"],
    );
    succeeded(&r, &dir, &["all.svg", "welded.svg"]);
    let faces = std::fs::read_to_string(house).unwrap();
    let total: usize = faces.split_whitespace().nth(1).unwrap().parse().unwrap();
    let warning = r
        .stderr
        .lines()
        .find(|l| l.contains("collapsed"))
        .unwrap_or_else(|| panic!("no collapse warning: {}", r.stderr));
    assert!(
        warning.starts_with("trazo: warning: ")
            && warning.contains("house.geo: --weld 3.5 collapsed ")
            && warning.contains(&format!(" of {total} face(s)")),
        "{warning}"
    );
    // The count is the faces that are gone: the welded drawing has fewer lines.
    assert!(svg_paths(&dir.join("welded.svg")) < svg_paths(&dir.join("all.svg")));
    for command in ["render", "sheet"] {
        let r = run(
            &dir,
            &[
                command,
                house,
                "--weld",
                "3.5",
                "--strict",
                "-o",
                "strict.svg",
            ],
        );
        refused(&r, "collapsed", &dir, &["all.svg", "welded.svg"]);
    }
    let r = run(&dir, &["sheet", house, "--weld", "3.5", "-o", "sheet.svg"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert!(r.stderr.contains("--weld 3.5 collapsed"), "{}", r.stderr);
}

#[test]
fn a_gigabyte_of_nul_bytes_is_refused_at_the_first() {
    // `truncate -s 1G x.geo`: one 1 GiB "token" ran for minutes; NUL is never text.
    let dir = common::scratch("hostile-nul");
    let file = std::fs::File::create(dir.join("x.geo")).unwrap();
    file.set_len(1 << 30).unwrap();
    drop(file);
    let r = capped(&dir, &["render", "x.geo", "-o", "out.svg"]);
    refused(&r, "x.geo:1: a NUL byte: expected text", &dir, &["x.geo"]);
    let _ = std::fs::remove_file(dir.join("x.geo"));
}

#[test]
fn a_huge_token_gives_a_short_message_in_every_reader() {
    let dir = common::scratch("hostile-token-readers");
    let token = "7".repeat(4 << 20);
    let cases = [
        ("t.obj", format!("v {token} 0 0\n")),
        ("t.stl", format!("solid x\nfacet normal {token}\n")),
        ("t.json", format!("{{\"models\": [{token}]}}\n")),
        ("t.dat", format!("{token}\n")),
    ];
    for (name, body) in &cases {
        write(&dir, name, body.as_bytes());
    }
    let inputs: Vec<&str> = {
        let mut v: Vec<&str> = cases.iter().map(|(n, _)| *n).collect();
        v.sort();
        v
    };
    for (name, _) in &cases {
        let args: Vec<&str> = if name.ends_with(".dat") {
            vec!["splot", "--data", name, "-o", "out.svg"]
        } else {
            vec!["render", name, "-o", "out.svg"]
        };
        let r = capped(&dir, &args);
        refused(&r, name, &dir, &inputs);
    }
}

#[test]
fn obj_errors_name_the_line() {
    // Errors that came from tobj carried no line ("OBJ: face texcoord index out of bounds").
    let dir = common::scratch("hostile-obj-lines");
    let head = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    let cases = [
        ("vt.obj", format!("{head}vt 0 0\nf 1/1 2/2 3/1\n"), "vt.obj:5: texture coordinate index 2 is out of range"),
        ("vn.obj", format!("{head}vn 0 0 1\nf 1//1 2//2 3//1\n"), "vn.obj:5: normal index 2 is out of range; expected 1 to 1"),
        ("w.obj", format!("v 0 0 0 0\n{head}f 1 2 3\n"), "w.obj:1: the weight w is 0"),
        ("cont.obj", format!("{head}f 1 \\\n 2 9\n"), "cont.obj:4: vertex index 9 is out of range"),
        ("colour.obj", format!("v 0 0 0 1 1\n{head}f 1 2 3\n"), "colour.obj:1: expected 'v x y z' (3 coordinates, optionally w or r g b), found 5 numbers"),
    ];
    let mut inputs: Vec<&str> = cases.iter().map(|c| c.0).collect();
    inputs.sort();
    for (name, body, _) in &cases {
        write(&dir, name, body.as_bytes());
    }
    for (name, _, message) in &cases {
        let r = run(&dir, &["render", name, "-o", "out.svg"]);
        refused(&r, message, &dir, &inputs);
    }
    // Polylines are counted, not drawn, and not an error.
    write(
        &dir,
        "l.obj",
        format!("{head}l 1 2 3\nf 1 2 3\n").as_bytes(),
    );
    let r = run(&dir, &["render", "l.obj", "-o", "l.svg"]);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    assert!(
        r.stderr.contains("1 polyline(s) ('l') not drawn"),
        "{}",
        r.stderr
    );
}

#[test]
fn intersections_of_identical_triangles_stay_fast() {
    // 2,000 copies took 53 s: every triangle met every other in 4,000 cells each. Now each pair
    // is met once (1,000 copies here keep the debug-built test short).
    let dir = common::scratch("hostile-intersections");
    identical_triangles_stl(&dir.join("same.stl"), 1_000);
    let r = capped(
        &dir,
        &["render", "same.stl", "--intersections", "-o", "out.svg"],
    );
    succeeded(&r, &dir, &["out.svg", "same.stl"]);
}

#[test]
fn skip_degenerate_works_for_geo_and_huge_solids_are_not_collinear() {
    let dir = common::scratch("hostile-geo-degenerate");
    // A triangle and a collinear face.
    write(
        &dir,
        "two.geo",
        b"6 2 8\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 2\n0 0 3\n3 1 2 3\n3 4 5 6\n",
    );
    let r = run(&dir, &["render", "two.geo", "-o", "a.svg"]);
    refused(
        &r,
        "two.geo:9: face 2: degenerate, its vertices are collinear",
        &dir,
        &["two.geo"],
    );
    let r = run(
        &dir,
        &["render", "two.geo", "--skip-degenerate", "-o", "a.svg"],
    );
    succeeded(&r, &dir, &["a.svg", "two.geo"]);
    assert_eq!(
        svg_paths(&dir.join("a.svg")),
        3,
        "the triangle's three sides"
    );
    // Cubes of side 2e120 and 2e-150 are solids, not collinear faces (1e154 and beyond are
    // checked in the unit test of the collinearity test; the view overflows there, and says so
    // naming the file).
    let cube = std::fs::read_to_string(common::fixture("cube.geo")).unwrap();
    for (name, scale) in [
        ("big.geo", "e120"),
        ("small.geo", "e-150"),
        ("huge.geo", "e154"),
    ] {
        let scaled: String = cube
            .lines()
            .enumerate()
            .map(|(i, l)| {
                let fields: Vec<&str> = l.split_whitespace().collect();
                if (1..=8).contains(&i) {
                    fields
                        .iter()
                        .map(|f| format!("{f}{scale}"))
                        .collect::<Vec<_>>()
                        .join(" ")
                        + "\n"
                } else {
                    format!("{l}\n")
                }
            })
            .collect();
        write(&dir, name, scaled.as_bytes());
        let r = run(&dir, &["render", name, "-o", "c.svg"]);
        if name == "huge.geo" {
            assert_eq!(r.code, Some(1));
            assert!(
                r.stderr.contains("huge.geo") && !r.stderr.contains("collinear"),
                "{}",
                r.stderr
            );
            continue;
        }
        assert_eq!(r.code, Some(0), "{name}: {}", r.stderr);
        assert_eq!(
            svg_paths(&dir.join("c.svg")),
            9,
            "{name}: the isometric cube's nine edges"
        );
    }
}

#[test]
fn sparse_gigabyte_side_files_are_refused_by_their_size() {
    // A 2 GB sparse --data file aborted; `stats` on a 2 GB all-NUL .svg said "0 paths".
    let dir = common::scratch("hostile-sparse");
    for name in ["big.dat", "big.svg"] {
        let file = std::fs::File::create(dir.join(name)).unwrap();
        file.set_len(2 << 30).unwrap();
    }
    let limit = "larger than the limit of 268435456 bytes";
    let r = capped(&dir, &["splot", "--data", "big.dat", "-o", "s.svg"]);
    refused(
        &r,
        &format!("big.dat: the file is {limit}"),
        &dir,
        &["big.dat", "big.svg"],
    );
    let r = capped(&dir, &["stats", "big.svg"]);
    refused(
        &r,
        &format!("big.svg: the file is {limit}"),
        &dir,
        &["big.dat", "big.svg"],
    );
    assert!(r.stdout.is_empty(), "{}", r.stdout);
}

#[test]
fn a_self_intersecting_quad_and_an_overflowing_view_say_what_they_are() {
    let dir = common::scratch("hostile-bow-tie");
    write(
        &dir,
        "bow.geo",
        b"4 1 5\n0 0 0\n1 1 0\n1 0 0\n0 1 0\n4 1 2 3 4\n",
    );
    let r = run(&dir, &["render", "bow.geo", "-o", "o.svg"]);
    refused(
        &r,
        "bow.geo:6: face 1: degenerate, it crosses itself and its area cancels out",
        &dir,
        &["bow.geo"],
    );
    // A view distance past f64 in a scene file: the error names the file and the line.
    let cube = common::fixture("cube.geo");
    let scene = format!(
        "{{\"models\": [{{\"file\": {:?}}}], \"camera\": {{\"reference\": [0, 0, 0], \"normal\": [1, 1, 1], \"distance\": 1e400, \"up\": [0, 0, 1]}}}}\n",
        cube.to_str().unwrap()
    );
    write(&dir, "far.json", scene.as_bytes());
    let r = run(&dir, &["render", "far.json", "-o", "o.svg"]);
    refused(&r, "far.json:1: ", &dir, &["bow.geo", "far.json"]);
}

/// Issue 12, point 8: a device whose plotter unit is absurdly small (1e-300 mm) once said
/// "0 mm of line removed" after clipping everything; the profile is now refused where it is read,
/// naming the file, the field and the range, and nothing is written.
#[test]
fn a_device_with_an_absurd_unit_is_refused() {
    let dir = common::scratch("hostile-unit");
    let house = common::fixture("house.geo");
    for unit in ["1e-300", "0", "-0.025", "1e300"] {
        std::fs::write(
            dir.join("tiny.json"),
            format!(
                r#"[{{"name": "tiny", "description": "absurd unit", "unit_mm": {unit}, "pens": 2,
  "papers": [{{"name": "A4", "width_mm": 297.0, "height_mm": 210.0, "origin": "lower_left",
    "x_min": 0, "y_min": 0, "x_max": 11040, "y_max": 7721}}]}}]"#
            ),
        )
        .unwrap();
        let args = [
            "render",
            house.to_str().unwrap(),
            "--device",
            "tiny@tiny.json",
            "-o",
            "out.hpgl",
        ];
        let r = run(&dir, &args);
        refused(
            &r,
            "tiny.json: invalid device: tiny: unit_mm",
            &dir,
            &["tiny.json"],
        );
        assert!(
            r.stderr.contains("expected 1e-6 to 10 mm"),
            "{unit}: {}",
            r.stderr
        );
    }
}
