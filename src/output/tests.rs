//! The output stage's rules, each checked on the bytes it writes.

use super::*;
use crate::drawing::{PageSetup, Pen, Polyline};
use crate::geom::Point2;

/// Two lines that meet at a corner, far apart from a third.
fn corner() -> Drawing {
    let mut d = Drawing::new(100.0, 80.0);
    let layer = d.layer_mut("lines", Pen::default());
    let p = |x, y| Point2::new(x, y);
    layer
        .polylines
        .push(Polyline::open(vec![p(10.0, 10.0), p(50.0, 10.0)]));
    layer
        .polylines
        .push(Polyline::open(vec![p(80.0, 70.0), p(90.0, 70.0)]));
    layer
        .polylines
        .push(Polyline::open(vec![p(50.0, 40.0), p(50.0, 10.0)]));
    d
}

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("trazo-output-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn the_plotter_stage_runs_for_plotters_unless_told() {
    let d = corner();
    let defaults = OutputOptions::default();
    for format in [Format::Hpgl, Format::Gcode] {
        let (_, report) = drawing_bytes(&d, format, &defaults).unwrap();
        let stage = report
            .plotter_stage
            .clone()
            .expect("on by default for plotters");
        assert_eq!(
            (stage.before.paths, stage.after.paths),
            (3, 2),
            "{format:?}"
        );
        assert_eq!(report.notes().len(), 1);
        assert!(report.notes()[0].starts_with("plotter stage: 3 → 2 paths"));
    }
    for format in [Format::Svg, Format::Json, Format::Pdf, Format::Dxf] {
        let (_, report) = drawing_bytes(&d, format, &defaults).unwrap();
        assert!(report.plotter_stage.is_none(), "{format:?}");
        assert!(report.notes().is_empty());
    }
    let off = defaults.clone().with_optimize(Some(false));
    let (_, report) = drawing_bytes(&d, Format::Hpgl, &off).unwrap();
    assert!(report.plotter_stage.is_none());
    let on = defaults.with_optimize(Some(true));
    let (svg, report) = drawing_bytes(&d, Format::Svg, &on).unwrap();
    assert!(report.plotter_stage.is_some());
    let svg = String::from_utf8(svg).unwrap();
    assert_eq!(svg.matches("<path").count(), 2, "joined: {svg}");
}

#[test]
fn the_bytes_are_the_writers_after_the_stage() {
    // What the stage does, then the plain writer: the same bytes as the output stage gives.
    let d = corner();
    let options = OutputOptions::default();
    let (staged_drawing, _) = staged(&d, Format::Hpgl, &options).unwrap();
    let mut plain = Vec::new();
    let writers = options.backend_options(Format::Hpgl).unwrap();
    backend::write(Format::Hpgl, &staged_drawing, &writers, &mut plain).unwrap();
    let (bytes, _) = drawing_bytes(&d, Format::Hpgl, &options).unwrap();
    assert_eq!(bytes, plain);
    // SVG in pieces is the SVG string.
    let (svg, _) = drawing_bytes(&d, Format::Svg, &options).unwrap();
    let text = backend::svg_string(&d, &writers.svg);
    assert_eq!(String::from_utf8(svg).unwrap(), text);
}

#[test]
fn canonical_order_does_not_depend_on_the_input_order() {
    let d = corner();
    let mut reversed = d.clone();
    reversed.layers[0].polylines.reverse();
    for line in &mut reversed.layers[0].polylines {
        line.points.reverse();
    }
    let canonical = OutputOptions::default().with_canonical(true);
    let a = drawing_bytes(&d, Format::Svg, &canonical).unwrap().0;
    let b = drawing_bytes(&reversed, Format::Svg, &canonical).unwrap().0;
    assert_eq!(a, b);
    let plain = OutputOptions::default();
    assert_ne!(
        drawing_bytes(&d, Format::Svg, &plain).unwrap().0,
        drawing_bytes(&reversed, Format::Svg, &plain).unwrap().0
    );
}

#[test]
fn devices_default_per_format_and_bad_ones_are_refused() {
    let d = corner();
    let (gcode, _) = drawing_bytes(&d, Format::Gcode, &OutputOptions::default()).unwrap();
    let named = OutputOptions::default().with_device(Some("grbl-servo".into()));
    assert_eq!(gcode, drawing_bytes(&d, Format::Gcode, &named).unwrap().0);
    let z = OutputOptions::default().with_device(Some("grbl-z".into()));
    assert_ne!(gcode, drawing_bytes(&d, Format::Gcode, &z).unwrap().0);
    let bad = OutputOptions::default().with_device(Some("nosuch".into()));
    let e = drawing_bytes(&d, Format::Hpgl, &bad)
        .unwrap_err()
        .to_string();
    assert!(e.contains("nosuch"), "{e}");
    let precision = OutputOptions::default().with_precision(99);
    assert!(drawing_bytes(&d, Format::Svg, &precision).is_err());
    let dpi = OutputOptions::default().with_dpi(f64::NAN);
    assert!(drawing_bytes(&d, Format::Png, &dpi).is_err());
}

#[test]
fn writer_warnings_are_reported_not_dropped() {
    // A line far outside the plotter's range is clipped, with a warning.
    let mut d = corner();
    d.layers[0].polylines.push(Polyline::open(vec![
        Point2::new(10.0, 10.0),
        Point2::new(5000.0, 10.0),
    ]));
    let (_, report) = drawing_bytes(&d, Format::Hpgl, &OutputOptions::default()).unwrap();
    assert!(!report.warnings.is_empty(), "{report:?}");
}

#[test]
fn a_prepared_write_leaves_nothing_until_committed() {
    let path = temp("prepared.hpgl");
    let _ = std::fs::remove_file(&path);
    let target = Target::File(path.clone());
    let prepared = prepare(&corner(), &target, &OutputOptions::default()).unwrap();
    assert!(!path.exists());
    let bytes = prepared.bytes();
    let report = prepared.commit().unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), bytes);
    assert_eq!(report.format, Format::Hpgl);
    // A bad extension is refused before any work, naming the file.
    let e = prepare(
        &corner(),
        &Target::File(temp("x.docx")),
        &OutputOptions::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("x.docx"), "{e}");
    // `prepare_in` writes the format it is told, whatever the name.
    let odd = temp("plot.out");
    let svg = prepare_in(
        &corner(),
        &Target::File(odd.clone()),
        Format::Svg,
        &OutputOptions::default(),
    )
    .unwrap()
    .commit()
    .unwrap();
    assert_eq!(svg.format, Format::Svg);
    assert!(std::fs::read_to_string(&odd).unwrap().starts_with("<?xml"));
}

#[test]
fn the_plotter_margin_rule_and_the_fixed_page_check() {
    let options = OutputOptions::default();
    let a4 = PageSetup::default().with_margin(0.0);
    let (raised, note) = plotter_page(a4, Format::Hpgl, &options).unwrap();
    assert!(
        raised.margin > 0.0,
        "the HP 7475A cannot reach the paper's edge"
    );
    assert!(note.unwrap().contains("margin raised"));
    let (same, note) = plotter_page(a4, Format::Svg, &options).unwrap();
    assert_eq!((same, note), (a4, None));
    // A drawing to the very edge of A4 does not fit the plotter's range.
    let mut edge = Drawing::new(210.0, 297.0);
    edge.layer_mut("frame", Pen::default())
        .polylines
        .push(Polyline::closed(vec![
            Point2::new(0.0, 0.0),
            Point2::new(210.0, 0.0),
            Point2::new(210.0, 297.0),
            Point2::new(0.0, 297.0),
        ]));
    let e = check_fixed_page(&edge, Format::Hpgl, &options, "A4 sheet")
        .unwrap_err()
        .to_string();
    assert!(e.contains("A4 sheet") && e.contains("hp7475a"), "{e}");
    assert!(check_fixed_page(&edge, Format::Pdf, &options, "A4 sheet").is_ok());
}

#[test]
fn a_portrait_page_is_turned_onto_a_landscape_bed_and_the_report_says_so() {
    // A4 portrait, ink to 5 mm of the edges: the G-code bed (A4 landscape) takes it turned.
    let mut d = Drawing::new(210.0, 297.0);
    d.layer_mut("frame", Pen::default())
        .polylines
        .push(Polyline::closed(vec![
            Point2::new(5.0, 5.0),
            Point2::new(205.0, 5.0),
            Point2::new(205.0, 292.0),
            Point2::new(5.0, 292.0),
        ]));
    let (_, report) = drawing_bytes(&d, Format::Gcode, &OutputOptions::default()).unwrap();
    assert!(
        report.warnings.is_empty(),
        "nothing clipped: {:?}",
        report.warnings
    );
    assert_eq!(
        report.placement.as_deref(),
        Some("page turned 90° onto the bed of grbl-servo")
    );
    assert!(report.notes().contains(&report.placement.clone().unwrap()));
    // HPGL turns it onto the plotter's landscape paper as well, and now says so.
    let (_, report) = drawing_bytes(&d, Format::Hpgl, &OutputOptions::default()).unwrap();
    assert_eq!(
        report.placement.as_deref(),
        Some("page turned 90° onto hp7475a A4 paper")
    );
    // A landscape page is not turned.
    let wide = Drawing::new(297.0, 210.0);
    let (_, report) = drawing_bytes(&wide, Format::Gcode, &OutputOptions::default()).unwrap();
    assert_eq!(report.placement, None);
}

#[test]
fn html_goes_through_the_preview() {
    let (html, _) = drawing_bytes(&corner(), Format::Html, &OutputOptions::default()).unwrap();
    let html = String::from_utf8(html).unwrap();
    assert!(
        html.starts_with("<!DOCTYPE html>") && html.contains("<svg"),
        "{html:.200}"
    );
}

#[test]
fn several_pages_only_for_pdf() {
    let pages = [corner(), corner()];
    let path = temp("pages.pdf");
    write_pages(
        &pages,
        &Target::File(path.clone()),
        &OutputOptions::default(),
    )
    .unwrap();
    let pdf = std::fs::read(&path).unwrap();
    assert!(pdf.starts_with(b"%PDF"));
    let read = lopdf::Document::load_mem(&pdf).unwrap();
    assert_eq!(read.get_pages().len(), 2);
    assert!(write_pages(
        &pages,
        &Target::File(temp("pages.svg")),
        &OutputOptions::default()
    )
    .is_err());
}
