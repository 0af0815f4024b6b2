//! Tests of the splot assembly.

use super::*;
use crate::surface::Levels;

fn hill(n: usize) -> SurfaceGrid {
    SurfaceGrid::function(
        |x, y| (-(x * x + y * y)).exp(),
        (-3.0, 3.0),
        (-3.0, 3.0),
        n,
        n,
    )
    .unwrap()
}

fn distance_to(drawing: &Drawing, layer_prefix: &str, p: Point2) -> f64 {
    let mut best = f64::INFINITY;
    for l in drawing
        .layers
        .iter()
        .filter(|l| l.name.starts_with(layer_prefix))
    {
        for line in &l.polylines {
            for (a, b) in line.segments() {
                let d = b - a;
                let t = ((p - a).dot(d) / d.length_squared().max(1e-300)).clamp(0.0, 1.0);
                best = best.min((a + d * t - p).length());
            }
        }
    }
    best
}

#[test]
fn a_surface_contour_behind_the_hill_is_hidden() {
    let level: f64 = 0.2;
    let r = (-level.ln()).sqrt();
    let options = SplotOptions {
        view: GnuplotView {
            rot_x: 80.0,
            rot_z: 0.0,
            ..Default::default()
        },
        hidden3d: true,
        contour: Some(ContourOptions {
            place: ContourPlace::Surface,
            levels: Levels::Discrete(vec![level]),
            per_level: false,
            smooth: false,
        }),
        axes: false,
        ..Default::default()
    };
    let plot = splot(&[SurfacePlot::new(hill(61))], &options).unwrap();
    let front = plot.to_page(Point3::new(0.0, -r, level)).unwrap();
    let back = plot.to_page(Point3::new(0.0, r, level)).unwrap();
    let side = plot.to_page(Point3::new(r, 0.0, level)).unwrap();
    assert!(
        distance_to(&plot.drawing, "contours", front) < 0.5,
        "front part drawn"
    );
    assert!(
        distance_to(&plot.drawing, "contours", side) < 0.5,
        "side drawn"
    );
    assert!(
        distance_to(&plot.drawing, "contours", back) > 3.0,
        "back part hidden"
    );
    // Without hidden3d the same contour is drawn all round.
    let wire = splot(
        &[SurfacePlot::new(hill(61))],
        &SplotOptions {
            hidden3d: false,
            ..options
        },
    )
    .unwrap();
    assert!(distance_to(&wire.drawing, "contours", back) < 0.5);
}

#[test]
fn zrange_cuts_cells_at_the_plane() {
    // A tilted plane z = x cut at z ≤ 0.5, seen from the top (page x follows data x): the cut
    // cells end exactly at x = 0.5 and nothing beyond is drawn.
    let g = SurfaceGrid::function(|x, _| x, (-1.0, 1.0), (-1.0, 1.0), 5, 5).unwrap();
    let options = SplotOptions {
        view: GnuplotView {
            rot_x: 0.0,
            rot_z: 0.0,
            ..Default::default()
        },
        zrange: Some((-1.0, 0.5)),
        hidden3d: true,
        axes: false,
        ..Default::default()
    };
    let plot = splot(&[SurfacePlot::new(g)], &options).unwrap();
    let surface = plot.drawing.layer(SURFACE).unwrap();
    let cut_x = plot.to_page(Point3::new(0.5, 0.0, 0.5)).unwrap().x;
    let max_x = surface
        .polylines
        .iter()
        .flat_map(|l| l.points.iter())
        .map(|p| p.x)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!((max_x - cut_x).abs() < 1e-9, "{max_x} vs {cut_x}");
    // The iso lines along x stop at the cut: (0.5, y) is drawn, and the cells of the last
    // column (z from 0.5 to 1) are gone: 3 columns of 4 cells of 2 triangles remain.
    for y in [-1.0, 0.0, 1.0] {
        let p = plot.to_page(Point3::new(0.5, y, 0.5)).unwrap();
        assert!(distance_to(&plot.drawing, SURFACE, p) < 1e-9);
    }
    assert_eq!(plot.stats.triangles, 3 * 4 * 2);
}

#[test]
fn back_pen_separates_the_underside() {
    // A saddle seen from the side shows part of its underside.
    let g = SurfaceGrid::function(|x, y| x * x - y * y, (-1.0, 1.0), (-1.0, 1.0), 21, 21).unwrap();
    let back = Pen {
        number: 2,
        color: Color::rgb(0, 0, 200),
        width: 0.2,
    };
    let options = SplotOptions {
        view: GnuplotView {
            rot_x: 85.0,
            rot_z: 10.0,
            ..Default::default()
        },
        hidden3d: true,
        back_pen: Some(back),
        axes: false,
        ..Default::default()
    };
    let plot = splot(&[SurfacePlot::new(g.clone())], &options).unwrap();
    assert!(!plot.drawing.layer(BACK).unwrap().polylines.is_empty());
    assert!(!plot.drawing.layer(SURFACE).unwrap().polylines.is_empty());
    // Seen from the top nothing faces away.
    let top = SplotOptions {
        view: GnuplotView {
            rot_x: 0.0,
            rot_z: 0.0,
            ..Default::default()
        },
        ..options
    };
    let plot = splot(&[SurfacePlot::new(g)], &top).unwrap();
    assert!(plot.drawing.layer(BACK).is_none());
}

#[test]
fn output_is_the_same_on_one_thread() {
    let options = SplotOptions {
        hidden3d: true,
        contour: Some(ContourOptions {
            place: ContourPlace::Both,
            per_level: true,
            ..Default::default()
        }),
        ..Default::default()
    };
    let a = splot(&[SurfacePlot::new(hill(40))], &options).unwrap();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let b = pool.install(|| splot(&[SurfacePlot::new(hill(40))], &options).unwrap());
    assert_eq!(a.drawing, b.drawing);
    assert!(a
        .drawing
        .layers
        .iter()
        .any(|l| l.name.starts_with("contour ")));
    assert!(a.drawing.layer(LABELS).is_some());
}

#[test]
fn z_range_clipping_of_cells_and_iso_segments() {
    let tri = [
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(1.0, 0.0, 1.0),
        Point3::new(0.0, 1.0, 2.0),
    ];
    let slab = ClipBox::slab_z(0.5, 1.5);
    let c = slab.clip_polygon(&tri);
    assert!(c.iter().all(|p| (0.5..=1.5).contains(&p.z)));
    assert_eq!(c.len(), 5, "a pentagon: one corner kept, four cut points");
    let (a, b) = clip_segment(tri[0], tri[2], &slab).unwrap();
    assert_eq!((a.z, b.z), (0.5, 1.5));
    assert!(clip_segment(tri[0], tri[1], &ClipBox::slab_z(2.0, 3.0)).is_none());
}

#[test]
fn a_reversed_x_range_mirrors_the_plot() {
    let forward = SplotOptions {
        xrange: Some((-3.0, 3.0)),
        ..Default::default()
    };
    let reversed = SplotOptions {
        xrange: Some((3.0, -3.0)),
        ..Default::default()
    };
    let a = splot(&[SurfacePlot::new(hill(11))], &forward).unwrap();
    let b = splot(&[SurfacePlot::new(hill(11))], &reversed).unwrap();
    let (p, q) = (Point3::new(-3.0, 0.0, 0.0), Point3::new(3.0, 0.0, 0.0));
    let (ap, aq) = (a.to_page(p).unwrap(), a.to_page(q).unwrap());
    let (bp, bq) = (b.to_page(p).unwrap(), b.to_page(q).unwrap());
    assert!(ap.x < aq.x, "x grows to the right at view 60,30");
    assert!(bp.x > bq.x, "with xrange 3:-3 it grows to the left");
}

/// gnuplot 5.4's `levels auto 5` on the page's own data extents (its key lists these levels).
#[test]
fn automatic_levels_as_gnuplot_picks_them() {
    // splot [-3:3] [-2:2] x**2-y**2: z from -4 to 9; gnuplot's key shows 5 and 0.
    assert_eq!(super::gnuplot_auto_levels(5, -4.0, 9.0), vec![0.0, 5.0]);
    // hidden.dem page 6 (glass.dat using 1, z from -0.666926 to 0.681825): 0.5, 0, -0.5.
    assert_eq!(
        super::gnuplot_auto_levels(5, -0.666926, 0.681825),
        vec![-0.5, 0.0, 0.5]
    );
    // An empty extent has none.
    assert!(super::gnuplot_auto_levels(5, 1.0, 1.0).is_empty());
}
