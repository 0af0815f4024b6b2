use super::*;

fn read(text: &str) -> SvgDocument {
    read_svg(text, Path::new("t.svg"), &SvgReadOptions::default()).unwrap()
}

fn read_with(text: &str, options: &SvgReadOptions) -> SvgDocument {
    read_svg(text, Path::new("t.svg"), options).unwrap()
}

fn all_points(d: &SvgDocument) -> Vec<Point2> {
    d.layers
        .iter()
        .flat_map(|l| &l.polylines)
        .flat_map(|p| p.points.clone())
        .collect()
}

fn close(a: Point2, b: (f64, f64)) -> bool {
    (a - Point2::new(b.0, b.1)).length() < 1e-4
}

#[test]
fn units_and_view_box() {
    let d = read(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="50mm" viewBox="0 0 200 100">
        <line x1="0" y1="10" x2="200" y2="10" stroke="black"/></svg>"#,
    );
    assert!((d.width - 100.0).abs() < 1e-4 && (d.height - 50.0).abs() < 1e-4);
    let p = all_points(&d);
    assert!(
        close(p[0], (0.0, 5.0)) && close(p[1], (100.0, 5.0)),
        "{p:?}"
    );
    for (size, mm) in [
        ("96", 25.4),
        ("96px", 25.4),
        ("1in", 25.4),
        ("2.54cm", 25.4),
        ("72pt", 25.4),
        ("25.4mm", 25.4),
    ] {
        let d = read(&format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{size}" height="{size}"><path d="M0 0H1" stroke="red"/></svg>"#
        ));
        assert!((d.width - mm).abs() < 1e-4, "{size}: {}", d.width);
    }
}

#[test]
fn preserve_aspect_ratio_meet_and_none() {
    let svg = |par: &str| {
        format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="50mm" viewBox="0 0 100 100" preserveAspectRatio="{par}">
            <line x1="0" y1="0" x2="100" y2="100" stroke="black"/></svg>"#
        )
    };
    // Centred at half scale: the 50 mm square sits 25 mm from the left.
    let p = all_points(&read(&svg("xMidYMid meet")));
    assert!(
        close(p[0], (25.0, 0.0)) && close(p[1], (75.0, 50.0)),
        "{p:?}"
    );
    let p = all_points(&read(&svg("xMinYMin meet")));
    assert!(
        close(p[0], (0.0, 0.0)) && close(p[1], (50.0, 50.0)),
        "{p:?}"
    );
    let p = all_points(&read(&svg("none")));
    assert!(
        close(p[0], (0.0, 0.0)) && close(p[1], (100.0, 50.0)),
        "{p:?}"
    );
}

#[test]
fn nested_transforms_use_and_css() {
    let d = read(
        r##"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="96" height="96">
        <style>.ink { stroke: #ff0000 } #hidden { display: none }</style>
        <defs><line id="l" x1="0" y1="0" x2="10" y2="0" class="ink"/></defs>
        <g transform="translate(10 20)"><g transform="scale(2)"><use xlink:href="#l" y="5"/></g></g>
        <use href="#l" x="50" transform="rotate(90 50 0)"/>
        <line id="hidden" x1="0" y1="0" x2="5" y2="5" stroke="black"/>
        </svg>"##,
    );
    let s = MM_PER_PX;
    let p = all_points(&d);
    assert_eq!(p.len(), 4, "{p:?}");
    assert!(close(p[0], (10.0 * s, 30.0 * s)) && close(p[1], (30.0 * s, 30.0 * s)));
    assert!(
        close(p[2], (50.0 * s, 0.0)) && close(p[3], (50.0 * s, 10.0 * s)),
        "{p:?}"
    );
    assert_eq!(d.layers[0].color, Color::rgb(255, 0, 0));
    assert_eq!(d.report.stroked, 2);
}

#[test]
fn every_shape_and_curves_within_tolerance() {
    // A circle of radius 30 mm: every vertex on the circle (up to usvg's arc-to-cubic error,
    // below 2.8e-4 × r) and every chord's midpoint within the tolerance of it.
    let d = read(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm" viewBox="0 0 100 100">
        <circle cx="50" cy="50" r="30" fill="none" stroke="black"/></svg>"#,
    );
    let line = &d.layers[0].polylines[0];
    assert!(line.closed);
    let c = Point2::new(50.0, 50.0);
    let arc_error = 2.8e-4 * 30.0;
    let mut worst_sag: f64 = 0.0;
    for (a, b) in line.segments() {
        assert!((a.distance(c) - 30.0).abs() < arc_error + 1e-4);
        worst_sag = worst_sag.max(30.0 - ((a + b) * 0.5).distance(c));
    }
    assert!(worst_sag <= 0.01 + arc_error, "sagitta {worst_sag}");
    assert!(worst_sag > 0.002, "not over-sampled: {worst_sag}");
    let length = line.length();
    assert!(
        (length - 60.0 * std::f64::consts::PI).abs() < 0.05,
        "{length}"
    );
    let coarse = read_with(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm" viewBox="0 0 100 100">
        <circle cx="50" cy="50" r="30" fill="none" stroke="black"/></svg>"#,
        &SvgReadOptions {
            tolerance: 0.5,
            ..SvgReadOptions::default()
        },
    );
    assert!(coarse.layers[0].polylines[0].points.len() < line.points.len() / 5);

    let shapes = read(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="200mm" height="200mm" viewBox="0 0 200 200" stroke="black" fill="none">
        <rect x="10" y="10" width="20" height="10"/>
        <rect x="40" y="10" width="20" height="10" rx="3"/>
        <ellipse cx="100" cy="100" rx="20" ry="10"/>
        <polyline points="0,0 10,10 20,0"/>
        <polygon points="0,50 10,60 20,50"/>
        <path d="M 0 100 Q 10 120 20 100 T 40 100 C 50 80 60 120 70 100 S 90 80 100 100 A 10 10 0 0 1 120 100 Z"/>
        </svg>"#,
    );
    let lines = &shapes.layers[0].polylines;
    assert_eq!(lines.len(), 6);
    assert!((lines[0].length() - 60.0).abs() < 1e-4 && lines[0].closed);
    assert_eq!(lines[3].points.len(), 3);
    assert!(!lines[3].closed && lines[4].closed);
    // The rounded rectangle: 2 × (14 + 4) straight plus a full circle of radius 3; chords of
    // sagitta ≤ tol shorten an arc of length L and radius r by at most L·tol / (3r).
    let corners = 6.0 * std::f64::consts::PI;
    let rounded = 2.0 * (14.0 + 4.0) + corners;
    let deficit = rounded - lines[1].length();
    assert!(
        deficit >= 0.0 && deficit < corners * 0.01 / 9.0 + 1e-3,
        "{deficit}"
    );
}

#[test]
fn hidden_fill_only_and_outline() {
    let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">
        <rect x="1" y="1" width="5" height="5" fill="blue"/>
        <rect x="1" y="1" width="5" height="5" fill="none" stroke="black" visibility="hidden"/>
        <rect x="1" y="1" width="5" height="5" fill="none" stroke="none"/>
        <g display="none"><line x1="0" y1="0" x2="9" y2="9" stroke="black"/></g>
        <line x1="0" y1="0" x2="9" y2="9" stroke="black"/>
        </svg>"#;
    let d = read(svg);
    assert_eq!(d.report.stroked, 1);
    assert_eq!(d.report.fill_only_skipped, 1);
    assert_eq!(d.layers[0].polylines.len(), 1);
    let outlined = read_with(
        svg,
        &SvgReadOptions {
            fill: FillMode::Outline,
            ..SvgReadOptions::default()
        },
    );
    assert_eq!(outlined.report.fills_outlined, 1);
    assert_eq!(outlined.report.fill_only_skipped, 0);
    assert_eq!(outlined.layers[0].polylines.len(), 2);
}

#[test]
fn inkscape_layers_and_by_color() {
    let svg = r##"<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="100" height="100">
        <g inkscape:groupmode="layer" id="layer1" inkscape:label="Outline">
          <line x1="0" y1="0" x2="9" y2="0" stroke="#000000"/>
          <g inkscape:groupmode="layer" id="layer3" inkscape:label="Sub"><line x1="0" y1="1" x2="9" y2="1" stroke="#0000ff"/></g>
        </g>
        <g inkscape:groupmode="layer" id="layer2" inkscape:label="Hatch">
          <line x1="0" y1="2" x2="9" y2="2" stroke="#0000ff"/>
        </g>
        <line x1="0" y1="3" x2="9" y2="3" stroke="#000000"/>
        </svg>"##;
    let d = read(svg);
    let names: Vec<_> = d
        .layers
        .iter()
        .map(|l| (l.name.as_str(), l.polylines.len()))
        .collect();
    assert_eq!(names, vec![("Outline", 2), ("Hatch", 1), ("t", 1)]);
    let by_color = read_with(
        svg,
        &SvgReadOptions {
            layers: LayerMode::ByColor,
            ..SvgReadOptions::default()
        },
    );
    let names: Vec<_> = by_color
        .layers
        .iter()
        .map(|l| (l.name.as_str(), l.polylines.len()))
        .collect();
    assert_eq!(names, vec![("#000000", 2), ("#0000ff", 2)]);
}

#[test]
fn text_without_a_font_is_counted() {
    let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">
        <text x="10" y="50" font-size="20">Hello</text>
        <line x1="0" y1="0" x2="9" y2="9" stroke="black"/></svg>"#;
    let d = read_with(
        svg,
        &SvgReadOptions {
            system_fonts: false,
            ..SvgReadOptions::default()
        },
    );
    assert_eq!((d.report.texts, d.report.texts_without_font), (0, 1));
    assert_eq!(d.layers[0].polylines.len(), 1);
}

#[test]
fn malformed_xml_has_line_and_column() {
    let err = read_svg(
        "<svg xmlns=\"http://www.w3.org/2000/svg\">\n  <line x1=\"0\"\n   <g/></svg>",
        Path::new("bad.svg"),
        &SvgReadOptions::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.starts_with("bad.svg:3: column 4: malformed XML"),
        "{err}"
    );
    let err = read_svg("<html/>", Path::new("h.svg"), &SvgReadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(err.starts_with("h.svg: not a usable SVG document"), "{err}");
}

#[test]
fn entity_expansion_and_size_are_bounded() {
    let mut lol = String::from("<?xml version=\"1.0\"?>\n<!DOCTYPE svg [\n<!ENTITY a \"<g/><g/><g/><g/><g/><g/><g/><g/><g/><g/>\">\n");
    let mut prev = 'a';
    for name in "bcdefghij".chars() {
        lol.push_str(&format!(
            "<!ENTITY {name} \"&{prev};&{prev};&{prev};&{prev};&{prev};&{prev};&{prev};&{prev};&{prev};&{prev};\">\n"
        ));
        prev = name;
    }
    lol.push_str(
        "]>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\">&j;</svg>",
    );
    let started = std::time::Instant::now();
    let err = read_svg(&lol, Path::new("lol.svg"), &SvgReadOptions::default()).unwrap_err();
    assert!(started.elapsed().as_secs() < 20);
    assert!(err.to_string().starts_with("lol.svg:"), "{err}");
    let small = SvgReadOptions {
        max_bytes: 10,
        ..SvgReadOptions::default()
    };
    let err = read_svg(
        "<svg xmlns=\"http://www.w3.org/2000/svg\"/>",
        Path::new("s.svg"),
        &small,
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains("10 byte limit"), "{err}");
}

#[test]
fn bad_tolerance_is_refused() {
    for tol in [0.0, -1.0, f64::NAN] {
        let o = SvgReadOptions {
            tolerance: tol,
            ..SvgReadOptions::default()
        };
        assert!(read_svg("<svg/>", Path::new("x.svg"), &o).is_err());
    }
}

#[test]
fn text_in_a_generic_family_is_drawn_in_an_installed_font() {
    let mut probe = usvg::fontdb::Database::new();
    probe.load_system_fonts();
    if probe.faces().next().is_none() {
        assert!(std::env::var_os("CI").is_none(), "CI installs fonts");
        return;
    }
    // Inkscape's default family, the other generic ones, a family list ending in a generic
    // one, and no family at all (the default font).
    let families = [
        "sans-serif",
        "serif",
        "monospace",
        "cursive",
        "fantasy",
        "'No Such Font', sans-serif",
    ];
    let mut svg =
        String::from(r#"<svg xmlns="http://www.w3.org/2000/svg" width="200" height="200">"#);
    for (k, family) in families.iter().enumerate() {
        svg.push_str(&format!(
            r#"<text x="10" y="{}" font-size="12" font-family="{family}">Hola</text>"#,
            20 + 20 * k
        ));
    }
    svg.push_str(r#"<text x="10" y="180" font-size="12">Hola</text></svg>"#);
    let d = read(&svg);
    assert_eq!(
        (d.report.texts, d.report.texts_without_font),
        (families.len() + 1, 0),
        "{:?}",
        d.report
    );
    // Each text drew its glyphs' outlines: ink above each baseline (mm, y down).
    let ys: Vec<f64> = d
        .layers
        .iter()
        .flat_map(|l| &l.polylines)
        .flat_map(|p| p.points.iter().map(|q| q.y))
        .collect();
    let mm = 25.4 / 96.0;
    let baselines = (0..families.len())
        .map(|k| 20.0 + 20.0 * k as f64)
        .chain([180.0]);
    for baseline in baselines {
        let (top, bottom) = ((baseline - 12.0) * mm, (baseline + 3.0) * mm);
        assert!(
            ys.iter().any(|y| (top..bottom).contains(y)),
            "no ink for the text at y = {baseline} px"
        );
    }
}
