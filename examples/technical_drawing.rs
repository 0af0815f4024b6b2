//! Workflow 1, a technical drawing from a mesh at a true scale:
//! `cargo run --example technical_drawing -- [MODEL.stl|.obj|.geo] [OUT_DIR]`.
//!
//! The CAD-like bracket (`fixtures/bracket.stl`, modelled in centimetres) goes on an A3 sheet in
//! front, top, left and isometric views at **1:1**, hidden edges dashed, with the ISO frame and
//! title block, and is written as `bracket.svg` and `bracket.pdf`. One millimetre of paper is
//! one millimetre of part: the 6 cm flange is 60 mm long on the printed sheet.
//!
//! How this example is tested: it is declared with `test = true` in `Cargo.toml`, so
//! `cargo test` (or `cargo test --example technical_drawing`) compiles this very file with its
//! `tests` module below, which calls the same [`export`] that `main` calls and measures the
//! written SVG on paper. Only high-level API is used: `scene::load`, `scene`, `sheet::make_sheet`
//! and the `backend` writers.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use trazo::backend::{write_pdf, write_svg, PdfOptions, SvgOptions};
use trazo::drawing::scale::{Scale, ScaleChoice, Units};
use trazo::model::LoadOptions;
use trazo::output::write_file_atomic;
use trazo::scene::load;
use trazo::scene::Scene;
use trazo::sheet::{make_sheet, Sheet, SheetOptions, TitleFields};

/// The files one export wrote.
pub struct Exported {
    /// The sheet as drawn (page millimetres).
    pub sheet: Sheet,
    /// The SVG file.
    pub svg: PathBuf,
    /// The PDF file.
    pub pdf: PathBuf,
}

/// Draws `model` (coordinates in centimetres) at 1:1 on an A3 sheet and writes
/// `OUT_DIR/<stem>.svg` and `.pdf` (each atomically: a failed write leaves no file behind).
///
/// # Errors
/// The reader's file-and-line errors, a sheet that does not fit at 1:1, or a write failure.
pub fn export(model: &Path, out_dir: &Path) -> trazo::Result<Exported> {
    let models = load(model, &LoadOptions::default())?;
    let mut scene = Scene::new();
    for m in models {
        scene = scene.with_model(m);
    }
    let options = SheetOptions::default()
        .with_scale(ScaleChoice::Fixed(Scale::new(1.0, 1.0)?))
        .with_units(Units::Centimetre)
        .with_fields(TitleFields {
            title: "Bracket".into(),
            date: "2026-12-16".into(),
            ..TitleFields::default()
        });
    let sheet = make_sheet(&scene, &options)?;
    let stem = model
        .file_stem()
        .map_or("drawing".into(), |s| s.to_string_lossy().into_owned());
    let svg = out_dir.join(format!("{stem}.svg"));
    let pdf = out_dir.join(format!("{stem}.pdf"));
    write_file_atomic(&svg, |w| {
        write_svg(&sheet.drawing, &SvgOptions::default(), w)
    })?;
    write_file_atomic(&pdf, |w| {
        write_pdf(
            &sheet.drawing,
            &PdfOptions::default().with_title(stem.as_str()),
            w,
        )
    })?;
    Ok(Exported { sheet, svg, pdf })
}

fn main() -> ExitCode {
    let mut args = std::env::args_os().skip(1);
    let model = args.next().map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/bracket.stl"),
        PathBuf::from,
    );
    let out_dir = args
        .next()
        .map_or_else(|| PathBuf::from("."), PathBuf::from);
    match export(&model, &out_dir) {
        Ok(done) => {
            println!(
                "{} and {}: {} views at {}",
                done.svg.display(),
                done.pdf.display(),
                done.sheet.views.len(),
                done.sheet.scale
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("technical_drawing: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
#[path = "../tests/common/mod.rs"]
mod common;

#[cfg(test)]
mod tests {
    use super::*;
    use trazo::sheet::ViewName;

    /// The straight segments of the SVG's layer labelled `label`, in SVG millimetres (y down),
    /// read back from the file's path data (`M x y L x y x y …`, `Z` closing).
    fn svg_segments(svg: &str, label: &str) -> Vec<((f64, f64), (f64, f64))> {
        let start = svg
            .find(&format!("inkscape:label=\"{label}\""))
            .unwrap_or_else(|| panic!("no layer {label}"));
        let group = &svg[start..start + svg[start..].find("</g>").unwrap()];
        let mut out = Vec::new();
        for path in group.split("<path d=\"").skip(1) {
            let d = &path[..path.find('"').unwrap()];
            let closed = d.ends_with('Z');
            let numbers: Vec<f64> = d
                .replace(['M', 'L', 'Z'], " ")
                .split_whitespace()
                .map(|t| t.parse().unwrap())
                .collect();
            let mut points: Vec<(f64, f64)> = numbers.chunks(2).map(|c| (c[0], c[1])).collect();
            if closed {
                points.push(points[0]);
            }
            out.extend(points.windows(2).map(|w| (w[0], w[1])));
        }
        out
    }

    #[test]
    fn the_bracket_measures_true_on_paper() {
        let dir = common::scratch("example-technical-drawing");
        let done = export(&common::fixture("bracket.stl"), &dir).unwrap();
        assert_eq!(done.sheet.scale.to_string(), "1:1");
        let svg = std::fs::read_to_string(&done.svg).unwrap();
        // The page is A3 landscape in millimetres, one user unit a millimetre.
        assert!(
            svg.contains("width=\"420mm\" height=\"297mm\" viewBox=\"0 0 420 297\""),
            "{}",
            &svg[..300]
        );
        // The bracket is 6 × 5 × 5 cm (flange 6 × 5 cm, plate 5 cm high): the front view
        // (x by z) and the top view (x by y) both have a 60 × 50 mm outline on paper.
        let paper_box = |name: ViewName| {
            let view = done.sheet.views.iter().find(|v| v.name == name).unwrap();
            let (lo, hi) = view.paper_box;
            assert!(
                (hi.x - lo.x - 60.0).abs() < 1e-9 && (hi.y - lo.y - 50.0).abs() < 1e-9,
                "{name:?}: {lo} to {hi}"
            );
            (lo, hi)
        };
        let (lo, hi) = paper_box(ViewName::Front);
        // The flange's bottom edge is drawn as visible lines along the whole 60 mm. The mesh's
        // triangles may cut it into pieces: their union must cover it without gaps. (SVG y runs
        // down from the top of the page.)
        let bottom = 297.0 - lo.y;
        let mut pieces: Vec<(f64, f64)> = svg_segments(&svg, "visible")
            .iter()
            .filter(|(a, b)| (a.1 - bottom).abs() < 1e-3 && (b.1 - bottom).abs() < 1e-3)
            .filter(|(a, b)| a.0.min(b.0) >= lo.x - 1e-3 && a.0.max(b.0) <= hi.x + 1e-3)
            .map(|(a, b)| (a.0.min(b.0), a.0.max(b.0)))
            .collect();
        assert!(
            !pieces.is_empty(),
            "no visible line on the front view's bottom"
        );
        pieces.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut reach = lo.x;
        for (from, to) in &pieces {
            assert!(
                *from <= reach + 1e-3,
                "gap on the bottom edge at {reach} mm: {pieces:?}"
            );
            reach = reach.max(*to);
        }
        assert!(
            (reach - hi.x).abs() <= 1e-3 && (pieces[0].0 - lo.x).abs() <= 1e-3,
            "the front view's bottom edge runs {} to {reach} mm, expected {} to {}",
            pieces[0].0,
            lo.x,
            hi.x
        );
        // The hole (2 cm across) seen in the top view spans 20 mm of paper.
        let (tlo, thi) = paper_box(ViewName::Top);
        let in_top = |p: &(f64, f64)| {
            p.0 > tlo.x + 1e-3
                && p.0 < thi.x - 1e-3
                && 297.0 - p.1 > tlo.y + 1e-3
                && 297.0 - p.1 < thi.y - 1e-3
        };
        let hole: Vec<(f64, f64)> = svg_segments(&svg, "visible")
            .into_iter()
            .filter(|(a, b)| in_top(a) && in_top(b))
            .flat_map(|(a, b)| [a, b])
            .collect();
        let span = hole.iter().map(|p| p.0).fold(f64::MIN, f64::max)
            - hole.iter().map(|p| p.0).fold(f64::MAX, f64::min);
        assert!((span - 20.0).abs() <= 2e-3, "hole spans {span} mm");
        // Both files are read by independent tools.
        common::check_svg(&done.svg);
        common::check_pdf(&done.pdf);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_missing_model_is_a_one_line_error_and_no_file() {
        let dir = common::scratch("example-technical-drawing-bad");
        let e = export(&dir.join("nope.stl"), &dir)
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("nope.stl") && !e.contains('\n'), "{e}");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
