//! gnuplot's key on 3D pages against gnuplot 5.4 itself: `set key at screen X,Y`, `left`,
//! `bottom`, `title`, `samplen`, `spacing`, `width`, `reverse` and `Left`, drawn by gnuplot
//! (svg terminal) and by `trazo gnuplot` on pages placed alike. Every line sample of
//! gnuplot's key has one of trazo's with both ends within 1 px, and every text of gnuplot's
//! key (its anchor: start, middle or end, and its baseline) has trazo's stroke text there.

mod common;

use common::svg_paths::{
    self, assert_text_where_gnuplots, gnuplot_texts, label_ink_px, paths, Line,
};

/// The horizontal two-point strokes of gnuplot's coloured paths (its key samples: a level's
/// opens its path, a surface's closes it).
fn gnuplot_samples(svg: &str) -> Vec<Line> {
    svg.split("<path stroke='")
        .skip(1)
        .filter(|p| !p.starts_with("black") && !p.starts_with("currentColor"))
        .flat_map(|p| {
            let tag = format!("<path {}", p.split('>').next().unwrap());
            paths(&tag, "d=")
        })
        .filter(|l| l.len() == 2 && (l[0].1 - l[1].1).abs() < 0.01)
        .collect()
}

/// trazo's horizontal two-point strokes of `length` px (to 1 px), in px.
fn trazo_samples(svg: &str, length: f64) -> Vec<Line> {
    let px = 96.0 / 25.4;
    paths(svg, "label=\"")
        .into_iter()
        .map(|l| {
            l.into_iter()
                .map(|(x, y)| (x * px, y * px))
                .collect::<Line>()
        })
        .filter(|l| l.len() == 2 && (l[0].1 - l[1].1).abs() < 0.01)
        .filter(|l| ((l[1].0 - l[0].0).abs() - length).abs() < 1.0)
        .collect()
}

/// The key of `settings` + `splot x*y` with contours: gnuplot's samples and texts right of
/// `key_left` px (the key's side of the page) on trazo's page.
fn key_agrees(name: &str, settings: &str, key_left: f64) {
    let script = format!(
        "set samples 20\nset isosamples 21\nset view 60, 30, 0.85, 1.1\nset contour\n\
         set cntrparam levels 5\n{settings}\nsplot x*y"
    );
    let Some((g, t, dir)) = svg_paths::both(env!("CARGO_BIN_EXE_trazo"), name, &script) else {
        return;
    };
    let theirs: Vec<Line> = gnuplot_samples(&g)
        .into_iter()
        .filter(|l| l[0].0.min(l[1].0) > key_left)
        .collect();
    assert!(
        theirs.len() >= 3,
        "{name}: gnuplot's key samples {theirs:?}"
    );
    let length = (theirs[0][1].0 - theirs[0][0].0).abs();
    let ours = trazo_samples(&t, length);
    let near = |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).hypot(a.1 - b.1) <= 1.0;
    for s in &theirs {
        let (lo, hi) = if s[0].0 < s[1].0 {
            (s[0], s[1])
        } else {
            (s[1], s[0])
        };
        assert!(
            ours.iter()
                .any(|o| (near(o[0], lo) && near(o[1], hi)) || (near(o[1], lo) && near(o[0], hi))),
            "{name} ({}): gnuplot's sample {s:?} not on trazo's page ({} of length {length:.1})",
            dir.display(),
            ours.len()
        );
    }
    assert_eq!(ours.len(), theirs.len(), "{name}: trazo's key samples");
    let ink = label_ink_px(&t);
    let mut checked = 0;
    for (x, y, anchor, text) in gnuplot_texts(&g) {
        if x < key_left || text.trim().is_empty() || text.starts_with("gnuplot") {
            continue;
        }
        // gnuplot's ink starts after the leading spaces of its `%8.3g` labels.
        let spaces = text.len() - text.trim_start().len();
        let x = if anchor == "start" {
            x + spaces as f64 * 12.0 * 0.2778
        } else {
            x
        };
        let what = format!("{name} ({})", dir.display());
        assert_text_where_gnuplots(&what, &ink, (x, y), &anchor, &text);
        checked += 1;
    }
    assert!(checked >= 5, "{name}: {checked} key texts");
}

/// contours.dem's `set key at screen 1.0, 0.9`, and the key's own options.
#[test]
fn three_d_keys_stand_where_gnuplots_do() {
    key_agrees("key-at-screen", "set key at screen 1.0, 0.9", 480.0);
    key_agrees(
        "key-reverse-left",
        "set key at screen 0.95, 0.95 reverse Left samplen 2 spacing 1.5 title \"levels\"",
        440.0,
    );
    key_agrees(
        "key-title-width",
        "set key title \"z levels\" width 2 samplen 6",
        400.0,
    );
    key_agrees("key-left-bottom", "set key left bottom", 0.0);
}

/// Whether `l` is a closed five-point outline (a box).
fn is_box(l: &Line) -> bool {
    l.len() == 5 && l[0] == l[4]
}

/// The bounding box of `l`: left, right, top, bottom (px).
fn box_of(l: &Line) -> [f64; 4] {
    let xs = l.iter().map(|p| p.0);
    let ys = l.iter().map(|p| p.1);
    [
        xs.clone().fold(f64::MAX, f64::min),
        xs.fold(f64::MIN, f64::max),
        ys.clone().fold(f64::MAX, f64::min),
        ys.fold(f64::MIN, f64::max),
    ]
}

/// The bounding box of a five-point closed outline right of `key_left` px, among `lines`.
fn key_outline(lines: Vec<Line>, key_left: f64) -> Option<[f64; 4]> {
    lines
        .iter()
        .find(|l| is_box(l) && l.iter().all(|p| p.0 > key_left))
        .map(box_of)
}

/// `set key box`: the box round gnuplot's 3D key (its width from the entries' characters,
/// its height a line a title and an entry) where gnuplot's is, to 1 px, with the line under
/// its title.
#[test]
fn three_d_key_box_stands_where_gnuplots_does() {
    let settings = "set key box title \"T\"";
    key_agrees("key-box", settings, 440.0);
    let script = format!("set contour\n{settings}\nsplot x*y");
    let Some((g, t, dir)) =
        svg_paths::both(env!("CARGO_BIN_EXE_trazo"), "key-box-outline", &script)
    else {
        return;
    };
    let px = 96.0 / 25.4;
    let theirs = key_outline(paths(&g, "stroke='black'"), 440.0).expect("gnuplot's key box");
    let ours: Vec<Line> = paths(&t, "label=\"axes\"")
        .into_iter()
        .map(|l| l.into_iter().map(|(x, y)| (x * px, y * px)).collect())
        .collect();
    let rule_y = theirs[2] + 18.0;
    let rule = ours
        .iter()
        .any(|l| l.len() == 2 && (l[0].1 - rule_y).abs() < 1.0 && (l[1].1 - rule_y).abs() < 1.0);
    let ours = key_outline(ours, 440.0).expect("trazo's key box");
    for (a, b) in ours.iter().zip(&theirs) {
        assert!(
            (a - b).abs() < 1.0,
            "({}): box {ours:?}, gnuplot's {theirs:?}",
            dir.display()
        );
    }
    assert!(rule, "({}): the line under the key's title", dir.display());
}

/// The largest closed five-point outline among `lines`: left, right, top, bottom (px).
fn largest_outline(lines: &[Line]) -> Option<[f64; 4]> {
    lines
        .iter()
        .filter(|l| is_box(l))
        .map(box_of)
        .max_by(|a, b| ((a[1] - a[0]) * (a[3] - a[2])).total_cmp(&((b[1] - b[0]) * (b[3] - b[2]))))
}

/// 2D keys laid out as gnuplot's: the line samples (and the box) measured from the frame's
/// corner the key sits in (from the page's origin for `at screen`), each of gnuplot's within
/// 1 px of one of trazo's (trazo's 2D frame is not placed as gnuplot's, so the frames are
/// aligned at that corner; for `at graph` the frames are scaled alike around it).
#[test]
fn two_d_keys_stand_where_gnuplots_do() {
    let plot = "plot sin(x), cos(x) title 'a longer one'";
    for (name, settings, corner) in [
        ("key2d-default", "", "right top"),
        ("key2d-screen", "set key at screen 0.9,0.9", "page"),
        (
            "key2d-left-bottom",
            "set key left bottom box reverse Left title 'T' samplen 2 spacing 1.5",
            "left bottom",
        ),
        (
            "key2d-graph",
            "set key at graph 1, 0.5 width 1 noreverse",
            "right middle",
        ),
    ] {
        let script = format!("{settings}\n{plot}");
        let Some((g, t, dir)) = svg_paths::both(env!("CARGO_BIN_EXE_trazo"), name, &script) else {
            return;
        };
        let px = 96.0 / 25.4;
        let ours_all: Vec<Line> = paths(&t, "label=\"")
            .into_iter()
            .map(|l| l.into_iter().map(|(x, y)| (x * px, y * px)).collect())
            .collect();
        let gf = largest_outline(&paths(&g, "stroke='black'")).expect("gnuplot's border");
        let tf = largest_outline(&ours_all).expect("trazo's frame");
        // Each page's reference point.
        let origin = |f: [f64; 4]| match corner {
            "right top" => (f[1], f[2]),
            "left bottom" => (f[0], f[3]),
            "right middle" => (f[1], 0.5 * (f[2] + f[3])),
            _ => (0.0, 0.0),
        };
        let (go, to) = (origin(gf), origin(tf));
        let theirs: Vec<Line> = gnuplot_samples(&g)
            .into_iter()
            .map(|l| l.into_iter().map(|p| (p.0 - go.0, p.1 - go.1)).collect())
            .collect();
        assert_eq!(theirs.len(), 2, "{name}: gnuplot's samples");
        let length = (theirs[0][1].0 - theirs[0][0].0).abs();
        let ours: Vec<Line> = trazo_samples(&t, length)
            .into_iter()
            .map(|l| l.into_iter().map(|p| (p.0 - to.0, p.1 - to.1)).collect())
            .collect();
        let near = |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).hypot(a.1 - b.1) <= 1.0;
        for s in &theirs {
            assert!(
                ours.iter().any(|o| near(o[0], s[0]) && near(o[1], s[1])),
                "{name} ({}): gnuplot's sample {s:?} (from its corner) not among trazo's {ours:?}",
                dir.display()
            );
        }
        if settings.contains("box") {
            let inner = |lines: &[Line], f: [f64; 4]| {
                let smaller: Vec<Line> = lines
                    .iter()
                    .filter(|l| l.len() == 5 && l[0] == l[4])
                    .filter(|l| {
                        l.iter()
                            .any(|p| (p.0 - f[0]).abs() > 2.0 && (p.0 - f[1]).abs() > 2.0)
                    })
                    .cloned()
                    .collect();
                largest_outline(&smaller)
            };
            let gb = inner(&paths(&g, "stroke='black'"), gf).expect("gnuplot's key box");
            let tb = inner(&ours_all, tf).expect("trazo's key box");
            let shift =
                |b: [f64; 4], o: (f64, f64)| [b[0] - o.0, b[1] - o.0, b[2] - o.1, b[3] - o.1];
            let (gb, tb) = (shift(gb, go), shift(tb, to));
            for (a, b) in tb.iter().zip(&gb) {
                assert!(
                    (a - b).abs() < 1.0,
                    "{name} ({}): box {tb:?}, gnuplot's {gb:?}",
                    dir.display()
                );
            }
        }
    }
}
