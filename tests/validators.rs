//! External validators on produced files: `qpdf --check` and `mutool draw` for PDF, a pixel
//! comparison of the PDF (pdftoppm) against the SVG (rsvg-convert), and `hp2xx` for every HP-GL
//! variant. A missing tool skips its test with a printed notice, and fails it under CI
//! (`common::tool`).

mod common;

use common::tool;
use std::path::{Path, PathBuf};
use std::process::Command;
use trazo::backend::{self, Format, HpglOptions, Options, PdfOptions};
use trazo::drawing::{Color, Drawing, Fill, Pen, Polyline};
use trazo::geom::Point2;

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("trazo-validators-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn sample() -> Drawing {
    let mut d = Drawing::new(120.0, 80.0);
    let l = d.layer_mut(
        "outline",
        Pen {
            number: 1,
            color: Color::BLACK,
            width: 0.8,
        },
    );
    l.polylines.push(Polyline::closed(vec![
        Point2::new(10.0, 10.0),
        Point2::new(110.0, 10.0),
        Point2::new(110.0, 70.0),
        Point2::new(10.0, 70.0),
    ]));
    l.fills.push(Fill {
        points: vec![
            Point2::new(20.0, 20.0),
            Point2::new(60.0, 20.0),
            Point2::new(40.0, 60.0),
        ],
        color: Color::rgb(200, 30, 30),
        opacity: 1.0,
        outline: false,
    });
    let h = d.layer_mut(
        "hidden",
        Pen {
            number: 2,
            color: Color::rgb(30, 70, 200),
            width: 0.5,
        },
    );
    h.dash = vec![3.0, 2.0];
    for i in 0..8 {
        let x = 70.0 + 4.0 * i as f64;
        h.polylines.push(Polyline::open(vec![
            Point2::new(x, 15.0),
            Point2::new(x + 10.0, 65.0),
        ]));
    }
    d
}

fn write(path: &Path, format: Format, options: &Options) -> Vec<String> {
    let mut out = Vec::new();
    let w = backend::write(format, &sample(), options, &mut out).unwrap();
    std::fs::write(path, out).unwrap();
    w
}

#[test]
fn pdf_passes_qpdf_and_mutool() {
    if !tool("qpdf") || !tool("mutool") {
        return;
    }
    let d = dir("pdf");
    for (name, pdf) in [
        ("compressed.pdf", PdfOptions::default()),
        (
            "plain.pdf",
            PdfOptions::default()
                .with_compression(None)
                .with_layers(false),
        ),
    ] {
        let path = d.join(name);
        write(&path, Format::Pdf, &Options::default().with_pdf(pdf));
        let q = Command::new("qpdf")
            .arg("--check")
            .arg(&path)
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&q.stdout);
        assert!(
            q.status.success() && text.contains("No syntax or stream encoding errors"),
            "{name}: {text}"
        );
        let m = Command::new("mutool")
            .args(["draw", "-q", "-o"])
            .arg(d.join("m.png"))
            .arg(&path)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&m.stderr);
        // This mutool build prints a notice about its own missing ICC support; anything else
        // it reports concerns the file.
        let problems: Vec<&str> = err
            .lines()
            .filter(|l| !l.contains("ICC support is not available"))
            .filter(|l| l.contains("error") || l.contains("warning"))
            .collect();
        assert!(m.status.success() && problems.is_empty(), "{name}: {err}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}

fn decode(path: &Path) -> (u32, u32, Vec<u8>) {
    let dec = png::Decoder::new(std::fs::File::open(path).unwrap());
    let mut reader = dec.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    // Grey level per pixel, composited over white.
    let grey = buf[..info.buffer_size()]
        .chunks(channels)
        .map(|c| {
            let (v, a) = match channels {
                1 => (c[0] as u32, 255),
                2 => (c[0] as u32, c[1] as u32),
                3 => ((c[0] as u32 + c[1] as u32 + c[2] as u32) / 3, 255),
                _ => ((c[0] as u32 + c[1] as u32 + c[2] as u32) / 3, c[3] as u32),
            };
            ((v * a + 255 * (255 - a)) / 255) as u8
        })
        .collect();
    (info.width, info.height, grey)
}

#[test]
fn pdf_and_svg_render_alike() {
    if !tool("pdftoppm") || !tool("rsvg-convert") {
        return;
    }
    let d = dir("compare");
    write(&d.join("a.pdf"), Format::Pdf, &Options::default());
    write(&d.join("a.svg"), Format::Svg, &Options::default());
    let p = Command::new("pdftoppm")
        .args(["-r", "50", "-png", "-singlefile"])
        .arg(d.join("a.pdf"))
        .arg(d.join("pdf"))
        .output()
        .unwrap();
    assert!(
        p.status.success() && !String::from_utf8_lossy(&p.stderr).contains("Syntax Error"),
        "{p:?}"
    );
    let (pw, ph, pdf) = decode(&d.join("pdf.png"));
    let r = Command::new("rsvg-convert")
        .args([
            "-w",
            &pw.to_string(),
            "-h",
            &ph.to_string(),
            "-b",
            "white",
            "-o",
        ])
        .arg(d.join("svg.png"))
        .arg(d.join("a.svg"))
        .output()
        .unwrap();
    assert!(r.status.success(), "{r:?}");
    let (sw, sh, svg) = decode(&d.join("svg.png"));
    assert_eq!((pw, ph), (sw, sh));
    assert_eq!(
        (pw, ph),
        (237, 158),
        "120 × 80 mm at 50 dpi, rounded up by pdftoppm"
    );
    // Ink must be there, and both renderings agree pixel by pixel except along antialiased edges.
    let dark = pdf.iter().filter(|v| **v < 128).count();
    assert!(dark > 1500, "ink drawn: {dark}");
    if let Ok(keep) = std::env::var("TRAZO_KEEP_RENDERS") {
        let _ = std::fs::copy(d.join("pdf.png"), Path::new(&keep).join("pdf.png"));
        let _ = std::fs::copy(d.join("svg.png"), Path::new(&keep).join("svg.png"));
    }
    // Both renderings blurred over 3 × 3 pixels (antialiasing and half-pixel placement differ
    // between poppler and librsvg), then compared: misplaced geometry still shows.
    let differing = differing_pixels(&pdf, &svg, pw as usize, ph as usize);
    eprintln!("pdf vs svg: {differing} pixels differ ({dark} dark)");
    assert!(
        differing * 20 < dark,
        "{differing} pixels differ ({dark} dark)"
    );
    // Negative control: the same comparison against a picture with the triangle moved by 3 mm.
    let mut moved = sample();
    for p in &mut moved.layers[0].fills[0].points {
        p.y += 3.0;
    }
    let mut svg_moved = Vec::new();
    backend::write(Format::Svg, &moved, &Options::default(), &mut svg_moved).unwrap();
    std::fs::write(d.join("moved.svg"), svg_moved).unwrap();
    let r = Command::new("rsvg-convert")
        .args([
            "-w",
            &pw.to_string(),
            "-h",
            &ph.to_string(),
            "-b",
            "white",
            "-o",
        ])
        .arg(d.join("moved.png"))
        .arg(d.join("moved.svg"))
        .output()
        .unwrap();
    assert!(r.status.success());
    let (_, _, moved) = decode(&d.join("moved.png"));
    let wrong = differing_pixels(&pdf, &moved, pw as usize, ph as usize);
    eprintln!("pdf vs moved svg: {wrong} pixels differ");
    assert!(
        wrong * 20 >= dark,
        "the comparison must see a 3 mm shift: {wrong}"
    );
    std::fs::remove_dir_all(&d).unwrap();
}

fn blur(img: &[u8], w: usize, h: usize) -> Vec<u32> {
    let mut out = vec![0u32; w * h];
    for y in 0..h {
        for x in 0..w {
            let (mut sum, mut n) = (0u32, 0u32);
            for t in y.saturating_sub(1)..=(y + 1).min(h - 1) {
                for u in x.saturating_sub(1)..=(x + 1).min(w - 1) {
                    sum += u32::from(img[t * w + u]);
                    n += 1;
                }
            }
            out[y * w + x] = sum / n;
        }
    }
    out
}

fn differing_pixels(a: &[u8], b: &[u8], w: usize, h: usize) -> usize {
    let (a, b) = (blur(a, w, h), blur(b, w, h));
    a.iter()
        .zip(&b)
        .filter(|(x, y)| x.abs_diff(**y) > 80)
        .count()
}

#[test]
fn hp2xx_reads_every_variant() {
    if !tool("hp2xx") || !tool("timeout") {
        return;
    }
    let d = dir("hpgl");
    let variants = [
        ("abs.hpgl", HpglOptions::default()),
        ("rel.plt", HpglOptions::default().with_relative(true)),
        (
            "capped.hpgl",
            HpglOptions::default()
                .with_max_pairs(2)
                .with_velocity(1, 20.0),
        ),
        (
            "dxy.hpgl",
            HpglOptions::default()
                .with_device(trazo::device::builtin("roland-dxy").unwrap())
                .with_paper("A4"),
        ),
        (
            "centre.hpgl",
            HpglOptions::default()
                .with_device(trazo::device::builtin("hp7585b").unwrap())
                .with_paper("A3"),
        ),
    ];
    for (name, hpgl) in variants {
        let path = d.join(name);
        let warnings = write(&path, Format::Hpgl, &Options::default().with_hpgl(hpgl));
        assert!(
            warnings.iter().all(|w| w.contains("fills are not plotted")),
            "{warnings:?}"
        );
        let out = Command::new("timeout")
            .args(["20", "hp2xx", "-m", "png", "-f"])
            .arg(d.join("x.png"))
            .arg(&path)
            .stdin(std::process::Stdio::null())
            .output()
            .unwrap();
        let log = format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(out.status.success(), "{name}: {log}");
        assert!(log.contains("ignored: 0"), "{name}: {log}");
    }
    std::fs::remove_dir_all(&d).unwrap();
}
