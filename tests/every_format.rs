//! Every fixture in every output format passes its validator, output is byte-identical across
//! runs, and golden SVG files pin the exact text (`TRAZO_BLESS=1 cargo test` rewrites them).

mod common;

use common::{check_hpgl, check_pdf, check_svg, fixture, golden, scratch};
use std::path::Path;
use trazo::backend::{self, Format, Options};
use trazo::drawing::Drawing;
use trazo::model::{read_geo, GeoLimits};
use trazo::render::{render, HiddenMode, RenderOptions};
use trazo::scene::{Model, Scene};
use trazo::view::ViewPreset;

const FIXTURES: &[&str] = &[
    "cube.geo",
    "house.geo",
    "prism.geo",
    "bracket.geo",
    "tetrahedron.geo",
    "star.geo",
    "two-boxes.geo",
    "piercing.geo",
    "cyclic-bars.geo",
];

fn drawing(name: &str, view: ViewPreset, hidden: HiddenMode) -> Drawing {
    let mesh = read_geo(&fixture(name), &GeoLimits::default()).unwrap();
    let scene = Scene::new().with_model(Model::new(name, mesh));
    render(
        &scene,
        &RenderOptions::default()
            .with_preset(view)
            .with_hidden(hidden),
    )
    .unwrap()
    .drawing
}

fn bytes(d: &Drawing, format: Format) -> Vec<u8> {
    let mut out = Vec::new();
    backend::write(format, d, &Options::default(), &mut out).unwrap();
    out
}

#[test]
fn every_fixture_passes_every_validator() {
    let dir = scratch("every-format");
    for name in FIXTURES {
        let d = drawing(name, ViewPreset::Isometric, HiddenMode::Dashed);
        let stem = name.trim_end_matches(".geo");
        for (ext, format) in [
            ("svg", Format::Svg),
            ("pdf", Format::Pdf),
            ("hpgl", Format::Hpgl),
            ("json", Format::Json),
            ("png", Format::Png),
        ] {
            let path = dir.join(format!("{stem}.{ext}"));
            let data = bytes(&d, format);
            assert_eq!(data, bytes(&d, format), "{name} .{ext}: two writes differ");
            std::fs::write(&path, &data).unwrap();
            match format {
                Format::Svg => {
                    check_svg(&path);
                }
                Format::Pdf => check_pdf(&path),
                Format::Hpgl => check_hpgl(&path),
                Format::Json => {
                    let back =
                        backend::read_json(std::str::from_utf8(&data).unwrap(), &path).unwrap();
                    assert_eq!(back.layers.len(), d.layers.len());
                    assert_eq!(
                        back.segment_count(),
                        d.segment_count(),
                        "{name}: JSON keeps every segment"
                    );
                }
                _ => {
                    let decoder = png::Decoder::new(std::io::Cursor::new(&data));
                    let info = decoder.read_info().unwrap().info().clone();
                    assert_eq!((info.width, info.height), (794, 1123), "A4 at 96 dpi");
                }
            }
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn golden_svg_files() {
    let cases = [
        (
            "house-isometric.svg",
            "house.geo",
            ViewPreset::Isometric,
            HiddenMode::Remove,
        ),
        (
            "bracket-dimetric-dashed.svg",
            "bracket.geo",
            ViewPreset::Dimetric,
            HiddenMode::Dashed,
        ),
        (
            "star-cabinet.svg",
            "star.geo",
            ViewPreset::Cabinet,
            HiddenMode::Remove,
        ),
        (
            "two-boxes-perspective2.svg",
            "two-boxes.geo",
            ViewPreset::Perspective2,
            HiddenMode::Dashed,
        ),
        (
            "cube-wireframe-perspective.svg",
            "cube.geo",
            ViewPreset::Perspective,
            HiddenMode::None,
        ),
    ];
    let dir = scratch("golden");
    for (golden_name, fixture_name, view, hidden) in cases {
        let text =
            String::from_utf8(bytes(&drawing(fixture_name, view, hidden), Format::Svg)).unwrap();
        let path = dir.join(golden_name);
        std::fs::write(&path, &text).unwrap();
        check_svg(&path);
        golden(golden_name, &text);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn hp2xx_draws_what_our_preview_draws() {
    if !common::tool("hp2xx") || !common::tool("timeout") {
        return;
    }
    let dir = scratch("hp2xx-vs-preview");
    for name in ["house.geo", "bracket.geo", "star.geo", "cyclic-bars.geo"] {
        let mesh = read_geo(&fixture(name), &GeoLimits::default()).unwrap();
        let scene = Scene::new().with_model(Model::new(name, mesh));
        let page = trazo::drawing::PageSetup::default()
            .with_landscape(true)
            .with_margin(20.0);
        let d = render(
            &scene,
            &RenderOptions::default()
                .with_preset(ViewPreset::Dimetric)
                .with_page(page),
        )
        .unwrap()
        .drawing;
        let hpgl = dir.join(name.replace(".geo", ".hpgl"));
        std::fs::write(&hpgl, bytes(&d, Format::Hpgl)).unwrap();
        check_hpgl(&hpgl);
        let theirs = common::ink_mask(&std::fs::read(hpgl.with_extension("hp2xx.png")).unwrap());
        let ours = common::ink_mask(&bytes(&d, Format::Png));
        let (a, b) = (
            common::normalised(&ours, 120),
            common::normalised(&theirs, 120),
        );
        let (ab, ba) = (common::ink_agreement(&a, &b), common::ink_agreement(&b, &a));
        eprintln!("{name}: preview vs hp2xx agreement {ab:.3} / {ba:.3}");
        assert!(
            ab > 0.95 && ba > 0.95,
            "{name}: preview vs hp2xx agreement {ab:.3} / {ba:.3}"
        );
        // The comparison can fail: the same picture upside down does not match.
        let flipped = (
            b.0,
            b.1,
            (0..b.1)
                .rev()
                .flat_map(|y| b.2[y * b.0..(y + 1) * b.0].to_vec())
                .collect(),
        );
        assert!(
            common::ink_agreement(&a, &flipped) < 0.8,
            "{name}: the check must tell a flipped picture apart"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn canonical_output_ignores_the_order_of_faces_and_of_their_vertices() {
    for name in ["house.geo", "bracket.geo", "two-boxes.geo"] {
        let mesh = read_geo(&fixture(name), &GeoLimits::default()).unwrap();
        let mut faces = mesh.faces().to_nested();
        faces.reverse();
        for face in &mut faces {
            face.rotate_left(1); // same polygon, same winding, another first vertex
        }
        let shuffled =
            trazo::model::Mesh::new(mesh.vertices().to_vec(), faces, mesh.winding()).unwrap();
        let svg = |m: trazo::model::Mesh| {
            let scene = Scene::new().with_model(Model::new(name, m));
            let mut d = render(
                &scene,
                &RenderOptions::default()
                    .with_preset(ViewPreset::Trimetric)
                    .with_hidden(HiddenMode::Dashed),
            )
            .unwrap()
            .drawing;
            let plain = bytes(&d, Format::Svg);
            d.canonicalize();
            (plain, bytes(&d, Format::Svg))
        };
        let ((plain_a, canon_a), (plain_b, canon_b)) = (svg(mesh), svg(shuffled));
        assert_ne!(
            plain_a, plain_b,
            "{name}: without --canonical the order follows the faces"
        );
        assert_eq!(canon_a, canon_b, "{name}: canonical output is the same");
    }
}

#[test]
fn hpgl_from_the_command_line_fits_the_plotter_without_clipping() {
    let dir = scratch("hpgl-cli");
    let out = dir.join("house.hpgl");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args([
            "render",
            fixture("house.geo").to_str().unwrap(),
            "--hidden",
            "dashed",
            "-o",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(run.status.success(), "{stderr}");
    assert!(
        !stderr.contains("clipped"),
        "the default margin is raised to the plotter's range: {stderr}"
    );
    // Every coordinate within the HP 7475A's A4 range (0..11040 × 0..7721 units).
    let text = std::fs::read_to_string(&out).unwrap();
    let numbers: Vec<i64> = text
        .split(';')
        .map(str::trim_start)
        .filter(|c| c.starts_with("PU") || c.starts_with("PD") || c.starts_with("PA"))
        .flat_map(|c| {
            c[2..]
                .split(',')
                .filter(|s| !s.trim().is_empty())
                .map(|s| s.trim().parse::<i64>().unwrap())
                .collect::<Vec<_>>()
        })
        .collect();
    assert!(numbers.len() > 10);
    for pair in numbers.chunks(2) {
        assert!(
            (0..=11040).contains(&pair[0]) && (0..=7721).contains(&pair[1]),
            "{pair:?} outside the range"
        );
    }
    check_hpgl(&out);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn golden_pdf_content_stream() {
    use trazo::backend::{pdf_bytes, PdfOptions};
    let d = drawing("house.geo", ViewPreset::Isometric, HiddenMode::Dashed);
    let raw = pdf_bytes(&d, &PdfOptions::default().with_compression(None)).unwrap();
    let doc = lopdf::Document::load_mem(&raw).unwrap();
    let page = *doc.get_pages().get(&1).unwrap();
    let content = doc.get_page_content(page);
    golden(
        "house-isometric-dashed.pdf-content",
        &String::from_utf8(content).unwrap(),
    );
    // The compressed file carries the same stream.
    let packed = pdf_bytes(&d, &PdfOptions::default()).unwrap();
    let doc = lopdf::Document::load_mem(&packed).unwrap();
    let page = *doc.get_pages().get(&1).unwrap();
    let decoded = doc
        .get_and_decode_page_content(page)
        .unwrap()
        .encode()
        .unwrap();
    let plain = lopdf::content::Content::decode(
        &std::fs::read(
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .parent()
                .unwrap()
                .join("tests/golden/house-isometric-dashed.pdf-content"),
        )
        .unwrap(),
    )
    .unwrap()
    .encode()
    .unwrap();
    assert_eq!(decoded, plain, "compression does not change the drawing");
}

#[test]
fn degenerate_faces_are_refused_or_skipped_on_request() {
    let dir = scratch("degenerate");
    let stl = dir.join("deg.stl");
    let facet = |v: [[f64; 3]; 3]| {
        let vs: String = v
            .iter()
            .map(|p| format!("vertex {} {} {}\n", p[0], p[1], p[2]))
            .collect();
        format!("facet normal 0 0 1\nouter loop\n{vs}endloop\nendfacet\n")
    };
    let text = format!(
        "solid t\n{}{}endsolid t\n",
        facet([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
        facet([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    );
    std::fs::write(&stl, text).unwrap();
    let out = dir.join("deg.svg");
    let run = |extra: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_trazo"))
            .args(["render", stl.to_str().unwrap(), "-o", out.to_str().unwrap()])
            .args(extra)
            .output()
            .unwrap()
    };
    let refused = run(&[]);
    assert!(!refused.status.success());
    assert!(
        String::from_utf8_lossy(&refused.stderr).contains("deg.stl:9: facet: degenerate"),
        "{}",
        String::from_utf8_lossy(&refused.stderr)
    );
    assert!(!out.exists());
    let skipped = run(&["--skip-degenerate"]);
    assert!(
        skipped.status.success(),
        "{}",
        String::from_utf8_lossy(&skipped.stderr)
    );
    let svg = std::fs::read_to_string(&out).unwrap();
    assert_eq!(
        svg.matches("<path").count(),
        3,
        "the good triangle's three edges"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn stats_of_hpgl_in_device_units_agree_with_the_svg() {
    let dir = scratch("stats-units");
    let (hpgl, svg) = (dir.join("h.hpgl"), dir.join("h.svg"));
    let trazo = |args: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_trazo"))
            .args(args)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let house = fixture("house.geo");
    let house = house.to_str().unwrap();
    trazo(&[
        "render",
        house,
        "--no-optimize",
        "--margin",
        "25",
        "-o",
        hpgl.to_str().unwrap(),
    ]);
    trazo(&[
        "render",
        house,
        "--margin",
        "25",
        "-o",
        svg.to_str().unwrap(),
    ]);
    let pen_down = |report: &str| -> f64 {
        let line = report.lines().find(|l| l.starts_with("pen-down")).unwrap();
        line.split_whitespace().nth(1).unwrap().parse().unwrap()
    };
    let from_svg = pen_down(&trazo(&["stats", svg.to_str().unwrap()]));
    let from_hpgl = pen_down(&trazo(&[
        "stats",
        hpgl.to_str().unwrap(),
        "--device",
        "hp7475a",
    ]));
    let nominal = pen_down(&trazo(&["stats", hpgl.to_str().unwrap()]));
    assert!(
        (from_hpgl - from_svg).abs() < 1e-3 * from_svg,
        "{from_hpgl} vs {from_svg}"
    );
    assert!(
        (nominal - from_svg).abs() > 2e-3 * from_svg,
        "the nominal 0.025 mm unit is off by 0.5 %"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn stats_count_outlined_fills_in_json_as_in_svg() {
    let dir = scratch("stats-fills");
    let mesh = read_geo(&fixture("house.geo"), &GeoLimits::default()).unwrap();
    let scene = Scene::new().with_model(Model::new("house", mesh));
    let d = trazo::painter::render_filled(&scene, &RenderOptions::default(), None)
        .unwrap()
        .drawing;
    let (json, svg) = (dir.join("f.json"), dir.join("f.svg"));
    std::fs::write(&json, bytes(&d, Format::Json)).unwrap();
    std::fs::write(&svg, bytes(&d, Format::Svg)).unwrap();
    let (a, b) = (
        trazo::stats::stats_from_file(&json).unwrap(),
        trazo::stats::stats_from_file(&svg).unwrap(),
    );
    assert!(
        a.paths > 0 && a.paths == b.paths && a.segments == b.segments,
        "{a:?} vs {b:?}"
    );
    assert!(
        (a.pen_down - b.pen_down).abs() < 1e-2,
        "{} vs {}",
        a.pen_down,
        b.pen_down
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
