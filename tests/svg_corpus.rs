//! A real SVG corpus nobody here wrote: the icons Debian's `adwaita-icon-theme` installs. Every
//! file must read without error, and the ink length (outlines of every painted shape, as
//! `--fill outline` draws them) must agree within 0.5 % with an independent flattening by
//! Python's `svgelements` (`tests/corpus/stroke_length.py`) — both through the library's reader
//! and through `trazo stats --fill outline` (the readback reader of every plotter format).
//!
//! `.ci/run` installs the theme and `svgelements`; elsewhere a missing one skips with a notice.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use trazo::input::{read_svg_file, FillMode, SvgReadOptions};

const THEME: &str = "/usr/share/icons/Adwaita";

fn svg_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            svg_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "svg") {
            out.push(p);
        }
    }
}

/// The Python that has `svgelements`: `TRAZO_PYTHON`, else `python3`.
fn python() -> Option<String> {
    let py = std::env::var("TRAZO_PYTHON").unwrap_or_else(|_| "python3".into());
    let ok = Command::new(&py)
        .args(["-c", "import svgelements"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        assert!(
            std::env::var_os("CI").is_none(),
            "svgelements is required under CI (.ci/run installs it)"
        );
        eprintln!("notice: {py} has no svgelements; skipping the length comparison");
    }
    ok.then_some(py)
}

#[test]
fn adwaita_icons_read_and_their_ink_agrees_with_svgelements() {
    let mut files = Vec::new();
    svg_files(Path::new(THEME), &mut files);
    if files.is_empty() {
        assert!(
            std::env::var_os("CI").is_none(),
            "{THEME} is required under CI (.ci/run installs adwaita-icon-theme)"
        );
        eprintln!("notice: no {THEME}; skipping the corpus");
        return;
    }
    // The icons are 16 px (4.2 mm) wide: at the default 0.01 mm a circle of radius 0.4 mm loses
    // up to tol / (3 r) ≈ 0.8 % of its length to its chords, so the comparison flattens finer.
    let options = SvgReadOptions::default()
        .with_tolerance(0.0002)
        .with_fill(FillMode::Outline)
        .with_system_fonts(false);
    let mut ours = Vec::with_capacity(files.len());
    for f in &files {
        let doc = read_svg_file(f, &options).unwrap_or_else(|e| panic!("{e}"));
        ours.push(doc.length());
    }
    let from_stats = stats_pen_down(&files);
    let Some(py) = python() else {
        return;
    };
    let script = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .join("tests/corpus/stroke_length.py");
    let mut compared = 0;
    let mut over = 0;
    let mut worst = (0.0f64, String::new());
    let mut stats_over = 0;
    for ((chunk, lengths), stats) in files
        .chunks(200)
        .zip(ours.chunks(200))
        .zip(from_stats.chunks(200))
    {
        let out = Command::new(&py).arg(&script).args(chunk).output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8(out.stdout).unwrap();
        for (((line, f), ours), stats) in text.lines().zip(chunk).zip(lengths).zip(stats) {
            let (name, value) = line.split_once('\t').unwrap();
            assert_eq!(Path::new(name), f.as_path());
            let Ok(theirs) = value.parse::<f64>() else {
                continue; // skipped by the script, with its reason
            };
            compared += 1;
            let rel = (ours - theirs).abs() / theirs.max(1e-9);
            if rel > 0.005 {
                over += 1;
                eprintln!("differs: {name}: {ours} mm vs svgelements {theirs} mm");
            }
            // `trazo stats` prints 0.001 mm: half of that is allowed on top of the 0.5 %.
            if (stats - theirs).abs() > 0.005 * theirs + 0.0005 {
                stats_over += 1;
                eprintln!("trazo stats differs: {name}: {stats} mm vs svgelements {theirs} mm");
            }
            if theirs > 0.0 && rel > worst.0 {
                worst = (rel, format!("{name}: {ours} mm vs svgelements {theirs} mm"));
            }
        }
    }
    eprintln!(
        "corpus: {} files read, {compared} compared, worst relative difference {:.5} ({})",
        files.len(),
        worst.0,
        worst.1
    );
    assert!(
        compared * 10 >= files.len() * 8,
        "only {compared} of {} compared",
        files.len()
    );
    assert_eq!(
        over, 0,
        "{over} files differ by more than 0.5 %; worst {}",
        worst.1
    );
    assert_eq!(
        stats_over, 0,
        "{stats_over} files differ by more than 0.5 % through trazo stats"
    );
}

/// `trazo stats --fill outline` of every file (200 per run): the pen-down length of each, in
/// the order given.
fn stats_pen_down(files: &[PathBuf]) -> Vec<f64> {
    let mut out = Vec::with_capacity(files.len());
    for chunk in files.chunks(200) {
        let run = Command::new(env!("CARGO_BIN_EXE_trazo"))
            .args(["stats", "--fill", "outline", "--tolerance", "0.0002"])
            .args(chunk)
            .output()
            .unwrap();
        assert!(
            run.status.success(),
            "trazo stats: {}",
            String::from_utf8_lossy(&run.stderr)
        );
        let text = String::from_utf8(run.stdout).unwrap();
        let reports: Vec<&str> = text.split("\n\n").collect();
        assert_eq!(reports.len(), chunk.len(), "one report per file");
        for (report, file) in reports.iter().zip(chunk) {
            let field = |key: &str| {
                report
                    .lines()
                    .find(|l| l.starts_with(key))
                    .unwrap_or_else(|| panic!("no {key} in {report}"))[12..]
                    .to_string()
            };
            assert_eq!(Path::new(&field("file")), file.as_path());
            let pen_down = field("pen-down");
            out.push(pen_down.trim_end_matches(" mm").parse().unwrap());
        }
    }
    out
}
