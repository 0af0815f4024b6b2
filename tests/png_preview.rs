//! The PNG preview against a real SVG renderer: the same drawing written as SVG and rendered by
//! `rsvg-convert` (Debian `librsvg2-bin`) must put its ink where the preview puts it.

mod common;

use std::path::Path;
use std::process::Command;
use trazo::backend::{write_png, PngOptions};
use trazo::backend::{write_svg, SvgOptions};
use trazo::drawing::{Color, Drawing, Fill, Pen, Polyline};
use trazo::geom::Point2;
use trazo::text::{Anchor, StrokeFont};

fn sample() -> Drawing {
    let mut d = Drawing::new(120.0, 80.0);
    let edges = d.layer_mut(
        "edges",
        Pen {
            width: 0.5,
            ..Pen::default()
        },
    );
    edges.fills.push(Fill {
        points: vec![
            Point2::new(70.0, 10.0),
            Point2::new(110.0, 10.0),
            Point2::new(90.0, 45.0),
        ],
        color: Color::rgb(40, 90, 200),
        opacity: 1.0,
        outline: true,
    });
    let zigzag = (0..12)
        .map(|k| Point2::new(8.0 + 4.5 * k as f64, if k % 2 == 0 { 12.0 } else { 40.0 }))
        .collect();
    edges.polylines.push(Polyline::open(zigzag));
    let circle = (0..96)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / 96.0;
            Point2::new(92.0 + 15.0 * t.cos(), 62.0 + 12.0 * t.sin())
        })
        .collect();
    edges.polylines.push(Polyline::closed(circle));
    let hidden = d.layer_mut(
        "hidden",
        Pen {
            number: 2,
            color: Color::rgb(200, 30, 30),
            width: 0.35,
        },
    );
    hidden.dash = vec![2.0, 1.5];
    hidden.polylines.push(Polyline::open(vec![
        Point2::new(5.0, 5.0),
        Point2::new(115.0, 50.0),
    ]));
    let font = StrokeFont::roman_simplex();
    let label = font
        .layout(
            "Proyección −1.5 ×2",
            4.0,
            Point2::new(38.0, 70.0),
            Anchor::CENTRE,
            0.0,
        )
        .unwrap();
    let text = d.layer_mut(
        "text",
        Pen {
            number: 3,
            color: Color::BLACK,
            width: 0.3,
        },
    );
    text.polylines.extend(label.into_iter().map(Polyline::open));
    d
}

/// RGB pixels, rows top-down.
fn decode(path: &Path) -> (u32, u32, Vec<[u8; 3]>) {
    let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    let channels = match info.color_type {
        png::ColorType::Rgb => 3,
        png::ColorType::Rgba => 4,
        other => panic!("unexpected colour type {other:?}"),
    };
    let pixels = buf[..info.buffer_size()]
        .chunks_exact(channels)
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    (info.width, info.height, pixels)
}

fn is_ink(p: [u8; 3]) -> bool {
    p.iter().any(|&c| c < 170)
}

/// Fraction of `a`'s ink pixels that have ink in `b` within `radius` pixels.
fn agreement(w: u32, h: u32, a: &[[u8; 3]], b: &[[u8; 3]], radius: i64) -> f64 {
    let (w, h) = (i64::from(w), i64::from(h));
    let mut total = 0usize;
    let mut matched = 0usize;
    for y in 0..h {
        for x in 0..w {
            if !is_ink(a[(y * w + x) as usize]) {
                continue;
            }
            total += 1;
            let near = (-radius..=radius).any(|dy| {
                (-radius..=radius).any(|dx| {
                    let (xx, yy) = (x + dx, y + dy);
                    xx >= 0 && yy >= 0 && xx < w && yy < h && is_ink(b[(yy * w + xx) as usize])
                })
            });
            matched += usize::from(near);
        }
    }
    assert!(total > 500, "the image has ink: {total}");
    matched as f64 / total as f64
}

#[test]
fn preview_agrees_with_rsvg() {
    if !common::tool("rsvg-convert") {
        return;
    }
    let dir = std::env::temp_dir().join(format!("trazo-png-preview-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let d = sample();
    let options = PngOptions::default().with_dpi(150.0);
    let ours = dir.join("ours.png");
    let mut bytes = Vec::new();
    write_png(&d, &options, &mut bytes).unwrap();
    std::fs::write(&ours, &bytes).unwrap();
    let svg = dir.join("d.svg");
    let mut text = Vec::new();
    write_svg(
        &d,
        &SvgOptions::default().with_background(Color::WHITE),
        &mut text,
    )
    .unwrap();
    std::fs::write(&svg, &text).unwrap();
    let (w, h, a) = decode(&ours);
    let theirs = dir.join("rsvg.png");
    let status = Command::new("rsvg-convert")
        .args(["-w", &w.to_string(), "-h", &h.to_string(), "-o"])
        .arg(&theirs)
        .arg(&svg)
        .status()
        .unwrap();
    assert!(status.success());
    let (w2, h2, b) = decode(&theirs);
    assert_eq!((w, h), (w2, h2));
    let ours_in_theirs = agreement(w, h, &a, &b, 2);
    let theirs_in_ours = agreement(w, h, &b, &a, 2);
    println!("ink agreement: ours in rsvg {ours_in_theirs:.4}, rsvg in ours {theirs_in_ours:.4}");
    assert!(ours_in_theirs > 0.95, "{ours_in_theirs}");
    assert!(theirs_in_ours > 0.95, "{theirs_in_ours}");
    // A shifted drawing must not agree: the measure can fail.
    let mut moved = d.clone();
    moved.transform(&trazo::geom::Transform2::translation(3.0, 2.0));
    let mut moved_bytes = Vec::new();
    write_png(&moved, &options, &mut moved_bytes).unwrap();
    std::fs::write(dir.join("moved.png"), &moved_bytes).unwrap();
    let (_, _, m) = decode(&dir.join("moved.png"));
    assert!(agreement(w, h, &m, &b, 2) < 0.8);
    if std::env::var_os("TRAZO_KEEP_PREVIEW").is_none() {
        std::fs::remove_dir_all(&dir).unwrap();
    } else {
        println!("kept in {}", dir.display());
    }
}
