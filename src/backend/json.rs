//! JSON backend: the [`Drawing`] itself, serialised with serde, and its reader.
//!
//! Coordinates, widths, dashes and opacities are rounded to a fixed number of decimals before
//! serialising (and `-0` becomes `0`), so the same drawing always gives the same bytes; the
//! shortest round-trip form of each rounded `f64` is what serde_json prints. The reader
//! ([`read_json`]) checks that every number is finite, so the optimiser and `stats` can trust it.

use crate::drawing::Drawing;
use crate::error::{Error, Location, Result};
use std::io::Write;
use std::path::Path;

/// Rounds `v` to `precision` decimals (at most 9), mapping `-0` to `0`.
fn round(v: f64, precision: u32) -> f64 {
    let scale = 10f64.powi(precision.min(crate::number::MAX_PRECISION) as i32);
    let r = (v * scale).round() / scale;
    if r == 0.0 || !r.is_finite() {
        if v.is_finite() {
            0.0
        } else {
            v
        }
    } else {
        r
    }
}

/// A copy of `drawing` with every number rounded to `precision` decimals.
pub fn rounded(drawing: &Drawing, precision: u32) -> Drawing {
    let mut d = drawing.clone();
    d.page.width = round(d.page.width, precision);
    d.page.height = round(d.page.height, precision);
    for layer in &mut d.layers {
        layer.pen.width = round(layer.pen.width, precision.max(2));
        for v in &mut layer.dash {
            *v = round(*v, precision);
        }
        let points = layer
            .polylines
            .iter_mut()
            .flat_map(|p| p.points.iter_mut())
            .chain(layer.fills.iter_mut().flat_map(|f| f.points.iter_mut()));
        for p in points {
            p.x = round(p.x, precision);
            p.y = round(p.y, precision);
        }
        for f in &mut layer.fills {
            f.opacity = round(f.opacity, 3);
        }
    }
    d
}

/// Writes `drawing` as pretty-printed JSON with coordinates rounded to `precision` decimals.
///
/// # Errors
/// [`Error::Invalid`] for a drawing with non-finite numbers (nothing is written);
/// [`Error::Write`] when `out` fails.
pub fn write_json(drawing: &Drawing, precision: u32, mut out: impl Write) -> Result<()> {
    drawing.validate()?;
    let d = rounded(drawing, precision);
    let mut text = serde_json::to_string_pretty(&d)
        .map_err(|e| Error::invalid("drawing", format!("cannot serialise: {e}")))?;
    text.push('\n');
    out.write_all(text.as_bytes())?;
    Ok(())
}

/// Reads a drawing written by [`write_json`] (or by hand) from `text`; `source` names it in
/// errors.
///
/// # Errors
/// [`Error::Parse`] with the line of a syntax or shape error, or for non-finite numbers.
pub fn read_json(text: &str, source: &Path) -> Result<Drawing> {
    let drawing: Drawing = serde_json::from_str(text).map_err(|e| {
        Error::parse(
            Location::new(source, e.line()),
            format!("not a trazo drawing: {e}"),
        )
    })?;
    drawing
        .validate()
        .map_err(|e| Error::parse(Location::new(source, 0), e.to_string()))?;
    Ok(drawing)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drawing::{Pen, Polyline};
    use crate::geom::Point2;

    fn sample() -> Drawing {
        let mut d = Drawing::new(100.0, 50.0);
        d.layer_mut("a", Pen::default())
            .polylines
            .push(Polyline::open(vec![
                Point2::new(1.23456, -0.0001),
                Point2::new(0.1 + 0.2, 7.0),
            ]));
        d
    }

    #[test]
    fn rounds_and_round_trips() {
        let mut out = Vec::new();
        write_json(&sample(), 3, &mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        assert!(!text.contains("-0"), "{text}");
        let back = read_json(&text, Path::new("x.json")).unwrap();
        let pts = &back.layers[0].polylines[0].points;
        assert_eq!(pts[0], Point2::new(1.235, 0.0));
        assert_eq!(pts[1], Point2::new(0.3, 7.0));
        // Writing the read-back drawing gives the same bytes.
        let mut again = Vec::new();
        write_json(&back, 3, &mut again).unwrap();
        assert_eq!(again, text.as_bytes());
    }

    #[test]
    fn reader_rejects_garbage_and_names_the_line() {
        let err = read_json(
            "{\n\"page\": {\"width\": 1,\n\"height\": x}}",
            Path::new("bad.json"),
        )
        .unwrap_err()
        .to_string();
        assert!(err.starts_with("bad.json:3:"), "{err}");
        // A huge exponent parses to infinity in some readers; serde_json refuses it, and a
        // non-finite width would be caught by validate.
        assert!(read_json(
            "{\"page\":{\"width\":1e999,\"height\":1},\"layers\":[]}",
            Path::new("x")
        )
        .is_err());
        assert!(read_json(
            "{\"page\":{\"width\":-1,\"height\":1},\"layers\":[]}",
            Path::new("x")
        )
        .is_err());
        assert!(read_json("", Path::new("x")).is_err());
    }
}
