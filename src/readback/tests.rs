//! Tests of the plot model: runs built from a drawing and back.

use super::*;

fn square(x: f64) -> Polyline {
    Polyline::closed(vec![
        Point2::new(x, 0.0),
        Point2::new(x + 1.0, 0.0),
        Point2::new(x + 1.0, 1.0),
        Point2::new(x, 1.0),
    ])
}

#[test]
fn a_drawing_becomes_runs_in_order_and_back() {
    let mut d = Drawing::new(10.0, 5.0);
    let a = d.layer_mut("a", Pen::default());
    a.polylines.push(square(1.0));
    // Starts where the square ends: still a separate stroke.
    a.polylines.push(Polyline::open(vec![
        Point2::new(1.0, 0.0),
        Point2::new(1.0, 3.0),
    ]));
    d.layer_mut("b", Pen::default()).polylines.push(square(5.0));
    let plot = Plot::from_drawing(&d);
    let kinds: Vec<(bool, usize, usize)> = plot
        .runs
        .iter()
        .map(|r| (r.down, r.layer, r.points.len()))
        .collect();
    assert_eq!(
        kinds,
        [
            (false, 0, 2),
            (true, 0, 5),
            (true, 0, 2),
            (false, 1, 2),
            (true, 1, 5)
        ]
    );
    assert_eq!(plot.strokes(), 3);
    assert_eq!(plot.runs[0].length(), 1.0);
    let back = plot.to_drawing();
    assert_eq!(back.layers.len(), 2);
    assert_eq!(back.layers[0].polylines.len(), 2);
    assert_eq!(back.layers[1].polylines[0].length(), 4.0);
    assert_eq!((back.page.width, back.page.height), (10.0, 5.0));
}

#[test]
fn read_plot_file_refuses_nul_bytes_and_other_formats() {
    let dir = std::env::temp_dir().join(format!("trazo-readback-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let nul = dir.join("z.svg");
    std::fs::write(&nul, [0u8; 4096]).unwrap();
    let e = read_plot_file(&nul, &ReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("z.svg:1:") && e.contains("NUL byte"), "{e}");
    let png = dir.join("x.png");
    std::fs::write(&png, b"x").unwrap();
    assert!(read_plot_file(&png, &ReadOptions::default()).is_err());
    let bad = ReadOptions {
        tolerance: -1.0,
        ..ReadOptions::default()
    };
    assert!(read_plot_file(&nul, &bad).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}
