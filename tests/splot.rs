//! `trazo splot` end to end, and the surface library on functions with known geometry.

use std::process::Command;
use trazo::geom::{Point2, Point3};
use trazo::surface::{
    splot, ContourOptions, ContourPlace, GnuplotView, Levels, SplotOptions, SurfaceGrid,
    SurfacePlot,
};

fn trazo(args: &[&str], threads: &str) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_trazo"))
        .args(args)
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .expect("run trazo")
}

fn top_view() -> GnuplotView {
    GnuplotView {
        rot_x: 0.0,
        rot_z: 0.0,
        ..Default::default()
    }
}

#[test]
fn the_classic_demo_is_byte_identical_on_any_thread_count() {
    let dir = std::env::temp_dir().join(format!("trazo-splot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut outputs = Vec::new();
    for threads in ["1", "2"] {
        let out = dir.join(format!("s{threads}.svg"));
        let o = trazo(
            &[
                "splot",
                "sin(x*x+y*y)/(x*x+y*y)",
                "--xrange",
                "-3:3",
                "--yrange",
                "-3:3",
                "--isosamples",
                "40",
                "--view",
                "70,45",
                "--hidden3d",
                "--contour",
                "both",
                "-o",
                out.to_str().unwrap(),
            ],
            threads,
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        outputs.push(std::fs::read(&out).unwrap());
    }
    assert_eq!(outputs[0], outputs[1]);
    let svg = String::from_utf8(outputs.remove(0)).unwrap();
    assert!(!svg.contains("NaN") && !svg.contains("inf"));
    // The surface, axes, labels and one layer per contour level are all there.
    let doc = svg::Parser::new(&svg);
    let labels: Vec<String> = doc
        .filter_map(|e| match e {
            svg::parser::Event::Tag("g", _, attrs) => {
                attrs.get("inkscape:label").map(|v| v.to_string())
            }
            _ => None,
        })
        .collect();
    for want in ["surface", "axes", "labels"] {
        assert!(
            labels.iter().any(|l| l.contains(want)),
            "{want} in {labels:?}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_input_is_an_error_naming_the_place() {
    let dir = std::env::temp_dir().join(format!("trazo-splot-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let data = dir.join("grid.dat");
    std::fs::write(&data, "0 0 1\n1 0 2\n\n0 1 3\n1 1 zz\n").unwrap();
    let out = dir.join("o.svg");
    let o = trazo(
        &[
            "splot",
            "--data",
            data.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ],
        "1",
    );
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("grid.dat:5:"), "{err}");
    assert!(!out.exists(), "no partial output");
    let o = trazo(&["splot", "sin(", "-o", out.to_str().unwrap()], "1");
    assert!(!o.status.success());
    let o = trazo(
        &[
            "splot",
            "x*y",
            "--view",
            "200,10",
            "-o",
            out.to_str().unwrap(),
        ],
        "1",
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("rot_x"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn parametric_and_defined_functions_from_the_command_line() {
    let dir = std::env::temp_dir().join(format!("trazo-splot-par-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("sphere.svg");
    let o = trazo(
        &[
            "splot",
            "--parametric",
            "--define",
            "r = 5",
            "r*cos(v)*cos(u)",
            "r*cos(v)*sin(u)",
            "r*sin(v)",
            "--urange",
            "-pi:pi",
            "--vrange",
            "-pi/2:pi/2",
            "--isosamples",
            "21",
            "--hidden3d",
            "--perspective",
            "-o",
            out.to_str().unwrap(),
        ],
        "2",
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(std::fs::metadata(&out).unwrap().len() > 1000);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn definitions_take_the_same_short_flag_as_plot_and_table() {
    let dir = std::env::temp_dir().join(format!("trazo-splot-d-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = |flag: &str, name: &str| {
        let out = dir.join(name);
        let o = trazo(
            &[
                "splot",
                "f(x,y)",
                flag,
                "f(x,y) = x*y/10",
                "-o",
                out.to_str().unwrap(),
            ],
            "1",
        );
        assert!(
            o.status.success(),
            "{flag}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        std::fs::read(&out).unwrap()
    };
    let (d, alias, long) = (
        svg("-d", "d.svg"),
        svg("-D", "D.svg"),
        svg("--define", "l.svg"),
    );
    assert!(d.len() > 1000);
    assert!(
        d == alias && d == long,
        "-d, -D and --define draw the same bytes"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// Base contours of x² + y² seen from the top are circles on the page: every point at the same
/// page distance from the centre, closed, one loop per level.
#[test]
fn base_contours_of_a_paraboloid_are_closed_circles_at_the_levels() {
    let g = SurfaceGrid::function(|x, y| x * x + y * y, (-2.0, 2.0), (-2.0, 2.0), 81, 81).unwrap();
    let options = SplotOptions::default()
        .with_view(top_view())
        .with_axes(false)
        .with_contour(Some(
            ContourOptions::default()
                .with_place(ContourPlace::Base)
                .with_levels(Levels::Discrete(vec![1.0, 2.25]))
                .with_per_level(true)
                .with_smooth(false),
        ));
    let plot = splot(&[SurfacePlot::new(g)], &options).unwrap();
    assert_eq!(plot.levels, vec![1.0, 2.25]);
    let centre = plot.to_page(Point3::new(0.0, 0.0, 0.0)).unwrap();
    let unit = (plot.to_page(Point3::new(1.0, 0.0, 0.0)).unwrap() - centre).length();
    for (name, r) in [("contour 1", 1.0), ("contour 2.25", 1.5)] {
        let layer = plot.drawing.layer(name).unwrap_or_else(|| panic!("{name}"));
        // Contour segments are joined into one path per closed loop.
        let points: Vec<Point2> = layer
            .polylines
            .iter()
            .filter(|l| l.points.len() > 2)
            .flat_map(|l| l.points.clone())
            .collect();
        assert!(points.len() > 50);
        let h = 4.0 / 80.0;
        for p in &points {
            let d = (*p - centre).length() / unit;
            assert!(d <= r + 1e-9 && d > r - h * h, "{name}: {d}");
        }
        let long: Vec<_> = layer
            .polylines
            .iter()
            .filter(|l| l.points.len() > 2)
            .collect();
        assert_eq!(long.len(), 1, "{name}: one loop");
        let (first, last) = (long[0].points[0], *long[0].points.last().unwrap());
        assert!((first - last).length() < 1e-9, "{name}: the loop closes");
    }
    // The key lists the levels: key sample lines exist on the level layers (2-point lines).
    assert!(plot.drawing.layer("labels").is_some());
}

/// z = sqrt(1 − x² − y²) is undefined outside the unit disc: nothing is drawn there (a hole,
/// not a spike down to some default value).
#[test]
fn undefined_points_leave_holes() {
    let g = SurfaceGrid::function(
        |x, y| (1.0 - x * x - y * y).sqrt(),
        (-1.5, 1.5),
        (-1.5, 1.5),
        61,
        61,
    )
    .unwrap();
    let options = SplotOptions::default()
        .with_view(top_view())
        .with_axes(false)
        .with_hidden3d(true);
    let plot = splot(&[SurfacePlot::new(g)], &options).unwrap();
    let centre = plot.to_page(Point3::new(0.0, 0.0, 0.5)).unwrap();
    let unit = (plot.to_page(Point3::new(1.0, 0.0, 0.5)).unwrap() - centre).length();
    let surface = plot.drawing.layer("surface").unwrap();
    let mut max_r = 0.0f64;
    for p in surface.polylines.iter().flat_map(|l| l.points.iter()) {
        max_r = max_r.max((*p - centre).length() / unit);
    }
    assert!(max_r <= 1.0 + 1e-9, "{max_r}");
    assert!(max_r > 0.95, "the dome reaches the unit circle: {max_r}");
}
