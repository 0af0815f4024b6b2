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
    if !common::pictures::gnuplot_and_rsvg() {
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
    // `set errorbars 0` takes the caps away, `set errorbars 3` makes them three tics long,
    // as in gnuplot.
    let capless = frame_mask(&gnuplot_svg(&dir, "g-caps0", &plot("set errorbars 0", "")));
    let caps = only_in(&theirs, &capless);
    let ours_capless = frame_mask(&trazo_svg(&dir, "t-caps0", &plot("set errorbars 0", "")));
    let gone = covered(&caps, &ours_capless);
    assert!(
        caps.len() > 50 && gone < 0.3,
        "caps left with errorbars 0: {gone:.3}"
    );
    let big = plot("set errorbars 3", "");
    let (g3, t3) = (
        frame_mask(&gnuplot_svg(&dir, "g-caps3", &big)),
        frame_mask(&trazo_svg(&dir, "t-caps3", &big)),
    );
    let big_caps = only_in(&g3, &theirs);
    let found3 = covered(&big_caps, &t3);
    eprintln!(
        "errorbars 0: {gone:.3} of the caps left; errorbars 3: {found3:.3} of the longer caps"
    );
    assert!(
        big_caps.len() > 50 && found3 > 0.85,
        "errorbars 3: {found3:.3}"
    );
}

const LABEL_DATA: &str = "1 2 Alpha\n2 3 Beta\n3 2.5 \"Gamma\"\n4 4 d\n5 3.2 E5\n";

/// `with labels`: the text of a column (as written, or through `stringcolumn`) centred at each
/// point, as gnuplot places it; the same labels half a unit higher fail the measure.
#[test]
fn labels_at_points_as_gnuplots() {
    if !common::pictures::gnuplot_and_rsvg() {
        return;
    }
    let dir = common::scratch("gp-labels");
    std::fs::write(dir.join("lab.dat"), LABEL_DATA).unwrap();
    let plot = |shift: &str| {
        format!(
            "unset key\nset xrange [0:6]\nset yrange [0:5]\nplot 'lab.dat' using 1:($2{shift}):3 \
             with labels, '' using 1:($2-1):(stringcolumn(3)) with labels\n"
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
    if !common::pictures::gnuplot_and_rsvg() {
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

/// The stroke colours (`#rrggbb`) of gnuplot's SVG, by plot group (`gnuplot_plot_N`, from 1;
/// group 0 is what comes before the first), in order of first use.
fn gnuplot_colors(svg: &str) -> Vec<Vec<String>> {
    let mut groups = vec![Vec::new()];
    for piece in svg.split("<g id=\"gnuplot_plot_").enumerate() {
        let (k, text) = piece;
        if k > 0 {
            groups.push(Vec::new());
        }
        for rgb in text.split("stroke='rgb(").skip(1) {
            let inner = rgb.split(')').next().unwrap();
            let v: Vec<u8> = inner
                .split(',')
                .map(|c| c.trim().parse().unwrap())
                .collect();
            let hex = format!("#{:02x}{:02x}{:02x}", v[0], v[1], v[2]);
            let group = groups.last_mut().unwrap();
            if !group.contains(&hex) {
                group.push(hex);
            }
        }
    }
    groups
}

/// The stroke colour of each layer of a trazo SVG: (label, `#rrggbb`).
fn trazo_layers(svg: &str) -> Vec<(String, String)> {
    svg.split("inkscape:label=\"")
        .skip(1)
        .map(|rest| {
            let label = rest.split('"').next().unwrap().to_string();
            let stroke = rest.split("stroke=\"").nth(1).unwrap();
            (label, stroke.split('"').next().unwrap().to_string())
        })
        .collect()
}

/// Each curve and surface its own pen, coloured as gnuplot colours it (numbers read from
/// gnuplot's own SVG): gnuplot 5's linetype colours in order, `lt N`, `lc N`, `lc rgb "name"`
/// and `"#rrggbb"`; with hidden3d each surface's underside in the next linetype's colour and
/// the next surface two linetypes on. One pen number a colour, the lowest first.
#[test]
fn curves_and_surfaces_coloured_as_gnuplots() {
    if !common::tool("gnuplot") {
        return;
    }
    let dir = common::scratch("gp-colours");
    let two_d = "plot [-3:3] sin(x), cos(x) lt 7, x/5 lc rgb 'red', -x/5 lc rgb '#00ff80', \
                 0.5 lc 4, -0.5\n";
    let theirs = gnuplot_colors(&std::fs::read_to_string(gnuplot_svg(&dir, "g2", two_d)).unwrap());
    let ours = trazo_layers(&std::fs::read_to_string(trazo_svg(&dir, "t2", two_d)).unwrap());
    for n in 1..=6 {
        let layer = ours
            .iter()
            .find(|(l, _)| l.starts_with(&format!("curve {n}:")))
            .unwrap_or_else(|| panic!("no curve {n} in {ours:?}"));
        assert_eq!(
            theirs[n].first(),
            Some(&layer.1),
            "curve {n}: {theirs:?} / {ours:?}"
        );
    }
    let three_d = "set hidden3d\nset isosamples 8\nsplot x*y, x**2+y**2-100, x-y\n";
    let theirs =
        gnuplot_colors(&std::fs::read_to_string(gnuplot_svg(&dir, "g3", three_d)).unwrap());
    let ours = trazo_layers(&std::fs::read_to_string(trazo_svg(&dir, "t3", three_d)).unwrap());
    // gnuplot draws every hidden3d line in one group, then each key sample in its own.
    assert_eq!(theirs.len(), 5, "{theirs:?}");
    for n in 1..=3 {
        let front = &ours
            .iter()
            .find(|(l, _)| *l == format!("surface {n}"))
            .unwrap_or_else(|| panic!("no surface {n} in {ours:?}"))
            .1;
        let key = theirs[n + 1].first();
        assert_eq!(key, Some(front), "surface {n}: {theirs:?} / {ours:?}");
    }
    let mut gnuplots: Vec<&String> = theirs.iter().flatten().collect();
    let mut trazos: Vec<&String> = ours
        .iter()
        .filter(|(l, _)| l.starts_with("surface"))
        .map(|(_, c)| c)
        .collect();
    for v in [&mut gnuplots, &mut trazos] {
        v.sort();
        v.dedup();
    }
    assert_eq!(gnuplots, trazos, "fronts and undersides");
    // One pen number a colour in the HP-GL of the same page.
    let hpgl = dir.join("t3.hpgl");
    let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
        .current_dir(&dir)
        .args(["gnuplot", "t3.gp", "-o"])
        .arg(&hpgl)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&hpgl).unwrap();
    let pens: std::collections::BTreeSet<u32> = text
        .split(';')
        .filter_map(|c| c.trim().strip_prefix("SP"))
        .map(|n| n.parse().unwrap())
        .filter(|n| *n != 0)
        .collect();
    // The lowest numbers, black first: 1 to the number of colours.
    let want: std::collections::BTreeSet<u32> = (1..=trazos.len() as u32 + 1).collect();
    assert_eq!(pens, want, "pens {pens:?} for {trazos:?} and black");
}

/// `unset surface`: the key keeps the surface's title, without a sample, above the contour
/// levels (the ink the title adds to gnuplot's page, against `notitle`, is on trazo's page,
/// and trazo's page with `notitle` lacks it).
#[test]
fn key_keeps_the_title_of_a_surface_not_drawn() {
    if !common::pictures::gnuplot_and_rsvg() {
        return;
    }
    let dir = common::scratch("gp-nosurface-key");
    let script = |title: &str| format!("unset surface\nset contour base\nsplot x*y {title}\n");
    let theirs = png_mask(&gnuplot_svg(&dir, "g", &script("")));
    let untitled = png_mask(&gnuplot_svg(&dir, "g0", &script("notitle")));
    let ours = png_mask(&trazo_svg(&dir, "t", &script("")));
    let ours_untitled = png_mask(&trazo_svg(&dir, "t0", &script("notitle")));
    let title = only_in(&theirs, &untitled);
    let (found, control) = (covered(&title, &ours), covered(&title, &ours_untitled));
    eprintln!("the title's ink: {found:.3} on ours, {control:.3} on ours without it");
    assert!(title.len() > 30, "{}", title.len());
    assert!(
        found > 0.85 && control < 0.6,
        "{found:.3} / {control:.3} ({})",
        dir.display()
    );
}

/// Keys outside the frame (`set key below`, `bmargin horizontal`, `outside`): the frame
/// shrinks to make room as gnuplot's does, so the curves inside it overlay gnuplot's and no key
/// ink is left inside; the same plot with its key inside the frame does not overlay as well.
#[test]
fn keys_outside_the_frame_as_gnuplots() {
    if !common::pictures::gnuplot_and_rsvg() {
        return;
    }
    let dir = common::scratch("gp-keys-outside");
    let plot = "plot [-3:3] sin(x), cos(x) title 'a longer title', x/3, -x/4 title 'four'\n";
    for (name, key) in [
        ("below", "set key below box"),
        ("bmargin", "set key bmargin center horizontal"),
        ("outside", "set key outside"),
    ] {
        let script = format!("{key}\n{plot}");
        let inside_key = format!("set key inside\n{plot}");
        let theirs = frame_mask(&gnuplot_svg(&dir, &format!("g-{name}"), &script));
        let ours = frame_mask(&trazo_svg(&dir, &format!("t-{name}"), &script));
        let control = frame_mask(&trazo_svg(&dir, &format!("c-{name}"), &inside_key));
        let a = common::ink_agreement(&ours, &theirs);
        let b = common::ink_agreement(&theirs, &ours);
        let c = common::ink_agreement(&control, &theirs);
        eprintln!("key {name}: {a:.3} / {b:.3}; the key inside: {c:.3}");
        assert!(
            a > 0.9 && b > 0.9,
            "{name}: {a:.3} / {b:.3} ({})",
            dir.display()
        );
        assert!(c < a - 0.05, "{name}: the control {c:.3} against {a:.3}");
    }
}

/// `splot 'file' using x:y:z:text with labels`: the texts where gnuplot puts them on the 3D
/// page (whole pages overlay gnuplot's; the labels one unit higher do not).
#[test]
fn splot_labels_as_gnuplots() {
    if !common::pictures::gnuplot_and_rsvg() {
        return;
    }
    let dir = common::scratch("gp-splot-labels");
    std::fs::write(
        dir.join("l3.dat"),
        "1 1 1 Alpha\n2 3 2 Beta\n3 2 4 Gamma\n4 4 3 Delta\n0 0 0 O\n",
    )
    .unwrap();
    let script = |z: &str| {
        format!(
            "unset key\nset xrange [0:5]\nset yrange [0:5]\nset zrange [0:5]\n\
             splot 'l3.dat' using 1:2:({z}):4 with labels, x*y/5\n"
        )
    };
    let theirs = png_mask(&gnuplot_svg(&dir, "g", &script("$3")));
    let ours = png_mask(&trazo_svg(&dir, "t", &script("$3")));
    let moved = png_mask(&trazo_svg(&dir, "m", &script("$3+1")));
    let labels = only_in(
        &theirs,
        &png_mask(&gnuplot_svg(&dir, "g0", &script("$3+99"))),
    );
    let (found, control) = (covered(&labels, &ours), covered(&labels, &moved));
    let a = common::ink_agreement(&ours, &theirs);
    let b = common::ink_agreement(&theirs, &ours);
    eprintln!("splot labels: {a:.3} / {b:.3}; the labels' ink {found:.3}, moved {control:.3}");
    assert!(a > 0.85 && b > 0.85, "{a:.3} / {b:.3} ({})", dir.display());
    assert!(
        labels.len() > 100 && found > 0.8 && control < 0.5,
        "{found:.3} / {control:.3}"
    );
}

/// Bad input to the styles, colours and smoothing: one error naming the command line, a caret,
/// a non-zero exit and no page.
#[test]
fn bad_style_input_is_one_clear_error() {
    let dir = common::scratch("gp-bad-styles");
    std::fs::write(dir.join("d.dat"), BAR_DATA).unwrap();
    std::fs::write(dir.join("lab.dat"), LABEL_DATA).unwrap();
    for (cmd, want) in [
        (
            "plot 'd.dat' using 1:2:3 with vectors",
            "vectors need using X:Y:DX:DY",
        ),
        (
            "plot 'd.dat' with labels",
            "with labels needs using X:Y:TEXT",
        ),
        ("plot sin(x) with labels", "with labels is for data files"),
        (
            "splot 'lab.dat' using 1:2:1:9 with labels",
            "lab.dat:1: label column 9",
        ),
        (
            "plot 'lab.dat' using 1:2:9 with labels",
            "lab.dat:1: label column 9",
        ),
        ("plot sin(x) lc rgb 'nosuch'", "unknown colour `nosuch`"),
        ("plot sin(x) lc rgb '#12345'", "unknown colour `#12345`"),
        ("plot sin(x) lc rgb", "expected a colour in quotes"),
        (
            "plot 'd.dat' using 1:2:(-1) smooth acsplines",
            "all weights have to be > 0",
        ),
        ("set errorbars -1", "expected a size of 0 or more"),
        ("plot sin(x) lw -1", "lw: expected a size of 0 or more"),
        ("plot sin(x) ps -2", "ps: expected a size of 0 or more"),
        ("plot sin(x) dt 1.5", "expected a dash type 0 or more"),
        ("plot sin(x) dt (5,", "expected"),
        ("plot sin(x) ls 0.5", "expected a line style number from 1"),
        ("plot sin(x) ls 0", "expected a line style number from 1"),
        ("set style line -1", "expected a line style number from 1"),
        (
            "set style line 2 lw 2 ls 1",
            "unknown line style option `ls`",
        ),
        ("set style line 2 foo", "unknown line style option `foo`"),
        ("set errorbars foo", "unknown errorbars option `foo`"),
        (
            "plot '' using 1:2",
            "'' names the previous data file; there is none",
        ),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_trazo"))
            .current_dir(&dir)
            .args(["gnuplot", "-e", cmd, "-o", "bad.svg"])
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{cmd}: succeeded");
        assert!(
            err.starts_with("trazo: -e:1: ") && err.contains(want),
            "{cmd}: {err}"
        );
        assert_eq!(err.matches('^').count(), 1, "{cmd}: {err}");
        assert!(!dir.join("bad.svg").exists(), "{cmd}: a page was written");
    }
}

/// `splot` of a data file of one block (scattered points): the one line through them, or its
/// marks or impulses, as gnuplot draws them. The ink the data adds to gnuplot's page (against
/// the same page drawn in white) is on trazo's page, not on trazo's white one. (Whole pages
/// differ more: gnuplot also puts tics on the back edges of the base, much of so sparse a
/// page.)
#[test]
fn splot_of_one_block_as_gnuplots() {
    if !common::pictures::gnuplot_and_rsvg() {
        return;
    }
    let dir = common::scratch("gp-one-block");
    std::fs::write(dir.join("sc.dat"), "1 1 1\n2 3 2\n3 2 4\n4 4 3\n0 0 0\n").unwrap();
    for style in ["lines", "points", "impulses"] {
        let script = |colour: &str| format!("splot 'sc.dat' with {style} {colour}\n");
        let theirs = png_mask(&gnuplot_svg(&dir, &format!("g-{style}"), &script("")));
        let blank = png_mask(&gnuplot_svg(
            &dir,
            &format!("w-{style}"),
            &script("lc rgb 'white'"),
        ));
        let ours = png_mask(&trazo_svg(&dir, &format!("t-{style}"), &script("")));
        let ours_blank = png_mask(&trazo_svg(
            &dir,
            &format!("b-{style}"),
            &script("lc rgb 'white'"),
        ));
        let data = only_in(&theirs, &blank);
        let (found, control) = (covered(&data, &ours), covered(&data, &ours_blank));
        eprintln!("one block with {style}: {found:.3} of the data's ink, {control:.3} in white");
        assert!(data.len() > 50, "{style}: {}", data.len());
        assert!(
            found > 0.85 && control < 0.3,
            "{style}: {found:.3} / {control:.3} ({})",
            dir.display()
        );
    }
}
