//! One way out: the same drawing written through every door — `trazo render`, `trazo gnuplot`
//! (`set terminal hpgl` + `set output`, and `-o`), `trazo plot`, and the library's
//! `trazo::output` — gives the same bytes and the same report (the plotter stage's figures, the
//! writer's warnings), and the README's rule holds everywhere: the plotter stage on by default
//! for HPGL and G-code, `--optimize` / `--no-optimize` to decide.

mod common;

use std::path::Path;
use std::process::Command;
use trazo::backend::Format;
use trazo::gnuplot::{Session, SessionOptions};
use trazo::output::{self, OutputOptions, Target};

struct Run {
    ok: bool,
    stderr: String,
}

fn trazo(dir: &Path, args: &[&str]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    Run {
        ok: out.status.success(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// The plotter stage's note in `stderr`, without the prefix of the door that printed it.
fn stage_note(stderr: &str) -> Option<String> {
    stderr
        .lines()
        .find_map(|l| l.find("plotter stage: ").map(|at| l[at..].to_string()))
}

#[test]
fn render_and_the_library_write_the_same_plot_and_report() {
    let dir = common::scratch("doors-render");
    let house = common::fixture("house.geo");
    let scene = dir.join("house.json");
    std::fs::write(
        &scene,
        format!(
            r#"{{"models": [{{"file": {:?}}}], "hidden": "dashed"}}"#,
            house.to_str().unwrap()
        ),
    )
    .unwrap();
    let cli = trazo(&dir, &["render", "house.json", "-o", "cli.hpgl"]);
    assert!(cli.ok, "{}", cli.stderr);

    // The library, as a program that depends on trazo would write it.
    let (scene, options) = trazo::render::scene_file::load_scene(&scene).unwrap();
    let writing = OutputOptions::default();
    let (page, _) = output::plotter_page(options.page, Format::Hpgl, &writing).unwrap();
    let rendered = trazo::render(&scene, &options.with_page(page)).unwrap();
    let target = Target::File(dir.join("lib.hpgl"));
    let report = output::write_drawing(&rendered.drawing, &target, &writing).unwrap();

    let cli_bytes = std::fs::read(dir.join("cli.hpgl")).unwrap();
    assert_eq!(cli_bytes, std::fs::read(dir.join("lib.hpgl")).unwrap());
    // The portrait page is turned onto the plotter's landscape paper, and both say so.
    let notes = report.notes();
    assert!(
        notes
            .iter()
            .any(|n| n.starts_with("page turned 90° onto hp7475a")),
        "{notes:?}"
    );
    for note in &notes {
        assert!(
            cli.stderr.contains(&format!("trazo: {note}")),
            "{note}: {}",
            cli.stderr
        );
    }
    let stage = notes
        .iter()
        .find(|n| n.starts_with("plotter stage: "))
        .cloned();
    assert_eq!(stage_note(&cli.stderr), stage);
    common::check_hpgl(&dir.join("cli.hpgl"));
}

#[test]
fn gnuplot_pages_go_out_as_every_other_drawing() {
    let dir = common::scratch("doors-gnuplot");
    let script = "set samples 50; plot sin(x)";
    let terminal = trazo(
        &dir,
        &[
            "gnuplot",
            "-e",
            &format!("set terminal hpgl; set output 'term.hpgl'; {script}"),
        ],
    );
    assert!(terminal.ok, "{}", terminal.stderr);
    let pattern = trazo(&dir, &["gnuplot", "-e", script, "-o", "pattern.hpgl"]);
    assert!(pattern.ok, "{}", pattern.stderr);
    let term_bytes = std::fs::read(dir.join("term.hpgl")).unwrap();
    assert_eq!(term_bytes, std::fs::read(dir.join("pattern.hpgl")).unwrap());
    // Both went through the plotter stage and said so, alike.
    let note = stage_note(&terminal.stderr).expect("the plotter stage runs for HPGL pages");
    assert_eq!(stage_note(&pattern.stderr), Some(note.clone()));

    // The library's session writes the same page and says the same.
    let mut session = Session::new(
        SessionOptions::default()
            .with_output(Some(dir.join("lib.hpgl")))
            .with_capture(true),
    );
    session.run_text("-e", script).unwrap();
    session.finish().unwrap();
    assert_eq!(term_bytes, std::fs::read(dir.join("lib.hpgl")).unwrap());
    assert_eq!(stage_note(&session.take_stderr()), Some(note));
    common::check_hpgl(&dir.join("term.hpgl"));

    // `--no-optimize` is taken, and writes the page as drawn: more pen-up travel, the same picture.
    let plain = trazo(
        &dir,
        &["gnuplot", "-e", script, "-o", "plain.hpgl", "--no-optimize"],
    );
    assert!(plain.ok, "{}", plain.stderr);
    assert_eq!(stage_note(&plain.stderr), None);
    let plain_bytes = std::fs::read(dir.join("plain.hpgl")).unwrap();
    assert_ne!(plain_bytes, term_bytes);
    let measure = |name: &str| {
        let options = trazo::stats::StatsOptions::default();
        let plot =
            trazo::readback::read_plot_file(&dir.join(name), &options.read_options()).unwrap();
        trazo::stats::measure(&plot, &options)
    };
    let (a, b) = (measure("plain.hpgl"), measure("term.hpgl"));
    // The stage only drops ink drawn twice (tics along the border): a little, never more.
    assert!(
        b.pen_down <= a.pen_down + 1e-6 && b.pen_down > 0.98 * a.pen_down,
        "ink {} → {}",
        a.pen_down,
        b.pen_down
    );
    assert_eq!(a.bounds, b.bounds);
    assert!(a.pen_up > b.pen_up, "the stage shortens travel");
    // And `--optimize` turns the stage on for SVG, as for every other command.
    let svg = trazo(
        &dir,
        &["gnuplot", "-e", script, "-o", "p.svg", "--optimize"],
    );
    assert!(
        svg.ok && stage_note(&svg.stderr).is_some(),
        "{}",
        svg.stderr
    );
}

#[test]
fn plot_and_gnuplot_report_alike() {
    let dir = common::scratch("doors-plot");
    let plot = trazo(&dir, &["plot", "sin(x)", "-o", "p.hpgl"]);
    assert!(plot.ok, "{}", plot.stderr);
    assert!(stage_note(&plot.stderr).is_some(), "{}", plot.stderr);
    let gcode = trazo(&dir, &["plot", "sin(x)", "-o", "p.gcode"]);
    assert!(
        gcode.ok && stage_note(&gcode.stderr).is_some(),
        "{}",
        gcode.stderr
    );
    let svg = trazo(&dir, &["plot", "sin(x)", "-o", "p.svg"]);
    assert!(
        svg.ok && stage_note(&svg.stderr).is_none(),
        "{}",
        svg.stderr
    );
}
