//! gnuplot's plot styles, keys and colours in `trazo gnuplot`, against gnuplot 5.4's own SVG
//! of the same script: both rendered by rsvg-convert and compared as ink masks (inside the plot
//! frames for 2D pages, whole pages for 3D ones), and the ink a feature adds to gnuplot's
//! picture (gnuplot with the feature against gnuplot without it) looked for in trazo's.

mod common;

use common::pictures::{covered, gnuplot_svg, inside, only_in, png_mask, Mask};
use std::path::Path;
use std::process::Command;

/// Runs `script` through `trazo gnuplot -o NAME.svg` in `dir`, returns the SVG's path.
fn trazo_svg(dir: &Path, name: &str, script: &str) -> std::path::PathBuf {
    std::fs::write(dir.join(format!("{name}.gp")), script).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .current_dir(dir)
        .args([
            "gnuplot",
            &format!("{name}.gp"),
            "-o",
            &format!("{name}.svg"),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "trazo {name}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    dir.join(format!("{name}.svg"))
}

fn gnuplot_and_rsvg() -> bool {
    common::tool("gnuplot") && common::tool("rsvg-convert")
}

/// The inside of the frame of an SVG page at full resolution (480 × 384 cells).
fn frame_mask(svg: &Path) -> Mask {
    inside(&png_mask(svg), 480).unwrap_or_else(|| panic!("no frame in {}", svg.display()))
}

const BAR_DATA: &str = "1 2 0.5 0.3 0.4\n2 3 0.4 -0.5 0.6\n3 2.5 0.8 0.6 -0.2\n\
                        4 4 0.3 0.2 0.5\n5 3.2 0.6 -0.4 -0.6\n";

/// Error bars with gnuplot's caps and vectors with its default heads: trazo's picture overlays
/// gnuplot's, and the caps and heads (the ink gnuplot's page loses with `set errorbars 0` and
/// `nohead`) are on trazo's page.
#[test]
fn error_bar_caps_and_vector_heads_as_gnuplots() {
    if !gnuplot_and_rsvg() {
        return;
    }
    let dir = common::scratch("gp-bars");
    std::fs::write(dir.join("d.dat"), BAR_DATA).unwrap();
    let plot = |bars: &str, head: &str| {
        format!(
            "unset key\nset xrange [0:6]\nset yrange [0:6]\n{bars}\nplot 'd.dat' using 1:2:3 \
             with yerrorbars, 'd.dat' using 1:($2+1):3 with xerrorbars, 'd.dat' using 1:($2-1):4:5 \
             with vectors {head}\n"
        )
    };
    let ours = frame_mask(&trazo_svg(&dir, "t", &plot("", "")));
    let theirs = frame_mask(&gnuplot_svg(&dir, "g", &plot("", "")));
    let bare = frame_mask(&gnuplot_svg(&dir, "g0", &plot("set errorbars 0", "nohead")));
    let (a, b) = (
        common::ink_agreement(&ours, &theirs),
        common::ink_agreement(&theirs, &ours),
    );
    eprintln!("bars and vectors: {a:.3} of ours on gnuplot's, {b:.3} of gnuplot's on ours");
    assert!(a > 0.9 && b > 0.85, "{a:.3} / {b:.3} ({})", dir.display());
    let caps_and_heads = only_in(&theirs, &bare);
    assert!(caps_and_heads.len() > 100, "{}", caps_and_heads.len());
    let found = covered(&caps_and_heads, &ours);
    eprintln!("caps and heads: {found:.3} of gnuplot's on ours");
    assert!(
        found > 0.85,
        "caps and heads {found:.3} ({})",
        dir.display()
    );
    // The control: the bars' and arrows' points alone do not cover them.
    let points = "unset key\nset xrange [0:6]\nset yrange [0:6]\nplot 'd.dat' using 1:2 w p, \
                  'd.dat' using 1:($2+1) w p, 'd.dat' using 1:($2-1) w p\n";
    let control = covered(&caps_and_heads, &frame_mask(&trazo_svg(&dir, "p", points)));
    assert!(control < 0.3, "control {control:.3}");
}

const LABEL_DATA: &str = "1 2 Alpha\n2 3 Beta\n3 2.5 \"Gamma\"\n4 4 d\n5 3.2 E5\n";

/// `with labels`: the text of a column (as written, or through `stringcolumn`) centred at each
/// point, as gnuplot places it; the same labels half a unit higher fail the measure.
#[test]
fn labels_at_points_as_gnuplots() {
    if !gnuplot_and_rsvg() {
        return;
    }
    let dir = common::scratch("gp-labels");
    std::fs::write(dir.join("lab.dat"), LABEL_DATA).unwrap();
    let plot = |shift: &str| {
        format!(
            "unset key\nset xrange [0:6]\nset yrange [0:5]\nplot 'lab.dat' using 1:($2{shift}):3 \
             with labels, 'lab.dat' using 1:($2-1):(stringcolumn(3)) with labels\n"
        )
    };
    let coarse = |svg: &Path| inside(&png_mask(svg), 120).unwrap();
    let theirs = coarse(&gnuplot_svg(&dir, "g", &plot("")));
    let ours = coarse(&trazo_svg(&dir, "t", &plot("")));
    let moved = coarse(&trazo_svg(&dir, "m", &plot("+0.5")));
    let agree = |a: &Mask| {
        (
            common::ink_agreement(a, &theirs),
            common::ink_agreement(&theirs, a),
        )
    };
    let (a, b) = agree(&ours);
    let (ma, mb) = agree(&moved);
    eprintln!("labels: {a:.3} / {b:.3}; moved: {ma:.3} / {mb:.3}");
    assert!(a > 0.85 && b > 0.85, "{a:.3} / {b:.3} ({})", dir.display());
    assert!(
        ma < 0.7 && mb < 0.7,
        "the control passes: {ma:.3} / {mb:.3}"
    );
}

/// `splot … with impulses|linespoints|points`: whole 3D pages (placed as gnuplot places them)
/// overlay gnuplot's; each page drawn `with lines` instead does not cover the impulses' or
/// marks' ink of gnuplot's page.
#[test]
fn splot_styles_as_gnuplots() {
    if !gnuplot_and_rsvg() {
        return;
    }
    let dir = common::scratch("gp-splot-styles");
    for (name, style) in [
        ("impulses", "impulses"),
        ("linespoints", "linespoints"),
        ("points", "points"),
    ] {
        let script = |with: &str| {
            format!(
                "set samples 7\nset isosamples 7\nsplot [-3:3] [-3:3] x*y with {with}, \
                 x**2+y**2-9 with {with}\n"
            )
        };
        let theirs = png_mask(&gnuplot_svg(&dir, &format!("g-{name}"), &script(style)));
        let ours = png_mask(&trazo_svg(&dir, &format!("t-{name}"), &script(style)));
        let lines = png_mask(&trazo_svg(&dir, &format!("l-{name}"), &script("lines")));
        let g_lines = png_mask(&gnuplot_svg(&dir, &format!("gl-{name}"), &script("lines")));
        let (a, b) = (
            common::ink_agreement(&ours, &theirs),
            common::ink_agreement(&theirs, &ours),
        );
        // The ink the style adds to gnuplot's lines page: ours has it, our lines page not.
        let added = only_in(&theirs, &g_lines);
        let (found, control) = (covered(&added, &ours), covered(&added, &lines));
        eprintln!("{name}: {a:.3} / {b:.3}; the style's ink {found:.3}, on lines {control:.3}");
        assert!(
            a > 0.85 && b > 0.85,
            "{name}: {a:.3} / {b:.3} ({})",
            dir.display()
        );
        assert!(added.len() > 200, "{name}: {}", added.len());
        assert!(
            found > 0.8 && control < 0.5,
            "{name}: {found:.3} / {control:.3}"
        );
    }
}
