//! B-spline smoothing of a polygon with a doubled and a tripled control point (the seed's
//! B-SPLINES figures), drawn with its dashed grey control polygon and the interpolating curve
//! through the same points; below it, a closed polygon smoothed both ways.
//!
//! ```text
//! cargo run --example bspline [out.svg]      # default target/bspline.svg
//! ```

use trazo::backend::{write_svg, SvgOptions};
use trazo::curve::{self, BSpline, InterpolatingCurve};
use trazo::drawing::{Color, Drawing, PageSetup, Pen, Polyline};
use trazo::geom::Point2;
use trazo::output::write_file_atomic;

/// Tolerance on the page, mm.
const TOLERANCE_MM: f64 = 0.01;

fn main() -> trazo::Result<()> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/bspline.svg".to_string());

    // Open polygon: point 4 doubled (sharper, closer), point 6 tripled (the curve hits it).
    let base = [
        (0.0, 0.0),
        (2.0, 4.0),
        (4.0, 1.0),
        (6.0, 5.0),
        (8.0, 0.5),
        (10.0, 4.5),
        (12.0, 1.0),
        (14.0, 3.5),
    ]
    .map(|(x, y)| Point2::new(x, y));
    let open = curve::repeat_point(&curve::repeat_point(&base, 5, 3), 3, 2);
    // Closed polygon below it.
    let ring = [
        (1.0, -7.0),
        (5.0, -8.0),
        (7.0, -4.0),
        (11.0, -3.5),
        (13.0, -8.0),
        (8.0, -10.0),
        (3.0, -11.0),
    ]
    .map(|(x, y)| Point2::new(x, y))
    .to_vec();

    // Page scale from the control points (every curve here reaches at least their bounds, so
    // the final fit scales by at most this): the model tolerance that is 0.01 mm on paper.
    let setup = PageSetup::default().with_landscape(true);
    let all: Vec<Point2> = base.iter().chain(&ring).copied().collect();
    let (lo, hi) = all
        .iter()
        .fold((all[0], all[0]), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    let fit = setup.fit(lo, hi);
    let scale = (fit.apply(Point2::X) - fit.apply(Point2::ZERO)).length();
    let tol = TOLERANCE_MM / scale;

    let mut drawing = Drawing::for_page(&setup);
    let grey = Pen {
        number: 1,
        color: Color::rgb(150, 150, 150),
        width: 0.25,
    };
    let control = drawing.layer_mut("control polygon", grey.clone());
    control.dash = vec![2.0, 1.5];
    control.polylines.push(Polyline::open(base.to_vec()));
    control.polylines.push(Polyline::closed(ring.clone()));
    let markers = drawing.layer_mut("control points", grey);
    for p in base.iter().chain(&ring) {
        markers
            .polylines
            .push(Polyline::open(curve::circle(*p, 0.12, tol)?));
    }
    let blue = Pen {
        number: 2,
        color: Color::rgb(30, 70, 200),
        width: 0.5,
    };
    let spline = BSpline::open(open)?.flatten(tol)?;
    let closed_spline = BSpline::closed(ring.clone())?.flatten(tol)?;
    let layer = drawing.layer_mut("b-spline", blue);
    layer.polylines.push(Polyline::open(spline));
    layer.polylines.push(Polyline::open(closed_spline));
    let red = Pen {
        number: 3,
        color: Color::rgb(200, 40, 40),
        width: 0.35,
    };
    let through = InterpolatingCurve::open(base.to_vec())?.flatten(tol)?;
    let closed_through = InterpolatingCurve::closed(ring)?.flatten(tol)?;
    let layer = drawing.layer_mut("interpolating", red);
    layer.polylines.push(Polyline::open(through));
    layer.polylines.push(Polyline::open(closed_through));

    drawing.fit_to_page(&setup);
    let options = SvgOptions::default();
    let path = std::path::Path::new(&out);
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| trazo::Error::io(dir, e))?;
    }
    write_file_atomic(path, |w| write_svg(&drawing, &options, w))?;
    println!(
        "{out}: {} segments, tolerance {TOLERANCE_MM} mm ({tol:.2e} model units)",
        drawing.segment_count()
    );
    Ok(())
}
