//! SVG backend: millimetre units with a `viewBox`, one Inkscape layer group per [`Layer`].
//!
//! The document is written by hand rather than through the `svg` crate: that crate stores every
//! number as `f32` and prints it with `to_string()`, so it can neither honour a fixed precision
//! nor guarantee byte-identical output (README, design notes, has the measurement). The `svg`
//! crate's parser is used by tests and benchmarks; `trazo stats` reads SVG back through usvg.
//!
//! Output is deterministic: layers in drawing order, items in layer order, numbers through
//! [`push_fixed`], y flipped so that page y-up becomes SVG y-down.

use crate::drawing::{Drawing, Layer, Polyline};
use crate::error::Result;
use crate::geom::Point2;
use crate::number::push_fixed;
use rayon::prelude::*;
use std::io::Write;

/// Polylines printed by one task of the parallel writer.
const PATHS_PER_BLOCK: usize = 4096;

/// Options of the SVG writer.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct SvgOptions {
    /// Decimals in coordinates (mm). Default 3 (1 µm).
    pub precision: u32,
    /// Background colour painted under everything; `None` (default) leaves it transparent.
    pub background: Option<crate::drawing::Color>,
}

impl Default for SvgOptions {
    fn default() -> Self {
        Self {
            precision: 3,
            background: None,
        }
    }
}

impl SvgOptions {
    /// With another precision.
    #[must_use]
    pub fn with_precision(mut self, precision: u32) -> Self {
        self.precision = precision;
        self
    }

    /// With a background colour.
    #[must_use]
    pub fn with_background(mut self, color: crate::drawing::Color) -> Self {
        self.background = Some(color);
        self
    }
}

/// Writes `drawing` as SVG.
///
/// # Errors
/// [`Error::Invalid`](crate::Error::Invalid) if the drawing holds a non-finite coordinate (nothing
/// is written then); [`Error::Write`](crate::Error::Write) if the writer fails.
pub fn write_svg(drawing: &Drawing, options: &SvgOptions, mut out: impl Write) -> Result<()> {
    drawing.validate()?;
    for part in svg_parts(drawing, options) {
        out.write_all(part.as_bytes())?;
    }
    Ok(())
}

/// The SVG document in pieces, in order, printed in parallel (see [`svg_string`] for one
/// string): a file can take them as they are, without one buffer of the whole document.
///
/// # Errors
/// [`Error::Invalid`](crate::Error::Invalid) if the drawing holds a non-finite coordinate.
pub fn svg_document_parts(drawing: &Drawing, options: &SvgOptions) -> Result<Vec<String>> {
    drawing.validate()?;
    Ok(svg_parts(drawing, options))
}

/// The SVG document as a string (see [`write_svg`]).
pub fn svg_string(drawing: &Drawing, options: &SvgOptions) -> String {
    let parts = svg_parts(drawing, options);
    let mut s = String::with_capacity(parts.iter().map(String::len).sum());
    for part in &parts {
        s.push_str(part);
    }
    s
}

/// The document in pieces, in order: the header and each layer's opening tag, and each layer's
/// paths in blocks of [`PATHS_PER_BLOCK`] printed in parallel — the same bytes for any number of
/// threads.
fn svg_parts(drawing: &Drawing, options: &SvgOptions) -> Vec<String> {
    let p = options.precision;
    let (w, h) = (drawing.page.width, drawing.page.height);
    let mut s = String::with_capacity(1024);
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str("<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" version=\"1.1\" width=\"");
    push_fixed(&mut s, w, p);
    s.push_str("mm\" height=\"");
    push_fixed(&mut s, h, p);
    s.push_str("mm\" viewBox=\"0 0 ");
    push_fixed(&mut s, w, p);
    s.push(' ');
    push_fixed(&mut s, h, p);
    s.push_str("\">\n");
    if let Some(bg) = options.background {
        s.push_str("<rect x=\"0\" y=\"0\" width=\"100%\" height=\"100%\" fill=\"");
        s.push_str(&bg.hex());
        s.push_str("\"/>\n");
    }
    let mut parts = Vec::new();
    for (i, layer) in drawing.layers.iter().enumerate() {
        if layer.is_empty() {
            continue;
        }
        write_layer_head(&mut s, i + 1, layer, h, p);
        parts.push(std::mem::take(&mut s));
        parts.extend(
            layer
                .polylines
                .par_chunks(PATHS_PER_BLOCK)
                .map(|lines| path_block(lines, h, p))
                .collect::<Vec<String>>(),
        );
        s.push_str("</g>\n");
    }
    s.push_str("</svg>\n");
    parts.push(s);
    parts
}

/// A layer's opening tag and its fills.
fn write_layer_head(s: &mut String, index: usize, layer: &Layer, page_height: f64, p: u32) {
    s.push_str("<g id=\"layer");
    s.push_str(&index.to_string());
    s.push_str("\" inkscape:groupmode=\"layer\" inkscape:label=\"");
    push_escaped(s, &layer.name);
    s.push_str("\" fill=\"none\" stroke=\"");
    s.push_str(&layer.pen.color.hex());
    s.push_str("\" stroke-width=\"");
    push_fixed(s, layer.pen.width, p.max(2));
    s.push_str("\" stroke-linecap=\"round\" stroke-linejoin=\"round\"");
    if !layer.dash.is_empty() {
        s.push_str(" stroke-dasharray=\"");
        for (k, d) in layer.dash.iter().enumerate() {
            if k > 0 {
                s.push(' ');
            }
            push_fixed(s, *d, p);
        }
        s.push('"');
    }
    s.push_str(">\n");
    for fill in &layer.fills {
        s.push_str("<path d=\"");
        push_path(s, &fill.points, true, page_height, p);
        s.push_str("\" fill=\"");
        s.push_str(&fill.color.hex());
        s.push('"');
        if fill.opacity < 1.0 {
            s.push_str(" fill-opacity=\"");
            push_fixed(s, fill.opacity.clamp(0.0, 1.0), 3);
            s.push('"');
        }
        if !fill.outline {
            s.push_str(" stroke=\"none\"");
        }
        s.push_str("/>\n");
    }
}

/// The `<path>` elements of `lines` (a polyline of fewer than two points has none).
fn path_block(lines: &[Polyline], page_height: f64, p: u32) -> String {
    let mut block = String::with_capacity(40 * lines.len());
    for line in lines {
        if line.points.len() < 2 {
            continue;
        }
        block.push_str("<path d=\"");
        push_path(&mut block, &line.points, line.closed, page_height, p);
        block.push_str("\"/>\n");
    }
    block
}

fn push_path(s: &mut String, points: &[Point2], closed: bool, page_height: f64, p: u32) {
    for (k, pt) in points.iter().enumerate() {
        s.push(if k == 0 {
            'M'
        } else if k == 1 {
            'L'
        } else {
            ' '
        });
        push_fixed(s, pt.x, p);
        s.push(' ');
        push_fixed(s, page_height - pt.y, p);
    }
    if closed {
        s.push('Z');
    }
}

fn push_escaped(s: &mut String, text: &str) {
    for c in text.chars() {
        match c {
            '&' => s.push_str("&amp;"),
            '<' => s.push_str("&lt;"),
            '>' => s.push_str("&gt;"),
            '"' => s.push_str("&quot;"),
            c if (c as u32) < 0x20 => s.push(' '),
            c => s.push(c),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drawing::{Fill, Pen, Polyline};

    fn sample() -> Drawing {
        let mut d = Drawing::new(100.0, 50.0);
        let layer = d.layer_mut("edges <visible>", Pen::default());
        layer.polylines.push(Polyline::open(vec![
            Point2::new(0.0, 0.0),
            Point2::new(10.5, 20.25),
        ]));
        layer.polylines.push(Polyline::closed(vec![
            Point2::new(1.0, 1.0),
            Point2::new(2.0, 1.0),
            Point2::new(2.0, 2.0),
        ]));
        layer.fills.push(Fill {
            points: vec![Point2::ZERO, Point2::X, Point2::Y],
            color: crate::drawing::Color::rgb(10, 20, 30),
            opacity: 0.5,
            outline: false,
        });
        d
    }

    #[test]
    fn exact_text_for_a_small_drawing() {
        let text = svg_string(&sample(), &SvgOptions::default());
        let expected = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" version=\"1.1\" width=\"100mm\" height=\"50mm\" viewBox=\"0 0 100 50\">\n\
<g id=\"layer1\" inkscape:groupmode=\"layer\" inkscape:label=\"edges &lt;visible&gt;\" fill=\"none\" stroke=\"#000000\" stroke-width=\"0.35\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n\
<path d=\"M0 50L1 50 0 49Z\" fill=\"#0a141e\" fill-opacity=\"0.5\" stroke=\"none\"/>\n\
<path d=\"M0 50L10.5 29.75\"/>\n\
<path d=\"M1 49L2 49 2 48Z\"/>\n\
</g>\n\
</svg>\n";
        assert_eq!(text, expected);
    }

    #[test]
    fn non_finite_coordinates_are_refused() {
        let mut d = sample();
        d.layers[0].polylines[0].points[0].x = f64::NAN;
        let mut out = Vec::new();
        assert!(write_svg(&d, &SvgOptions::default(), &mut out).is_err());
        assert!(out.is_empty(), "nothing written");
    }
}
