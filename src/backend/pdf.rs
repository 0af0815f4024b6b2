//! PDF backend through `printpdf` 0.12: one page of the drawing's size, one optional-content
//! group (a layer viewers can hide) per [`Layer`].
//!
//! Each layer sets its stroke colour, width, dash pattern, round caps and joins inside a saved
//! graphics state; fills are painted first (non-zero rule), with their opacity through an
//! `ExtGState` (`/ca`) when below 1. Coordinates are page millimetres converted to points;
//! printpdf stores them as `f32` (0.1 µm on an A0 page).
//!
//! Output is deterministic. printpdf names resources and the trailer `/ID` with a process-wide
//! counter, so two files written in one process would differ: this writer names every layer and
//! graphics state itself (`L1`, `GA500`…), replaces the `/ID` by a hash of the page content,
//! and leaves the document dates at printpdf's default (the 1970 epoch). Streams are compressed
//! here with zlib at a fast level instead of printpdf's `best` level, which dominated the time
//! on large drawings (see the crate notes).

use crate::drawing::{Color, Drawing, Layer};
use crate::error::{Error, Result};
use printpdf::{
    ExtendedGraphicsState, ExtendedGraphicsStateId, LayerInternalId, Line, LineCapStyle,
    LineDashPattern, LineJoinStyle, LinePoint, Mm, Op, PaintMode, PdfDocument, PdfPage,
    PdfSaveOptions, Point, Polygon, PolygonRing, Pt, Rgb, WindingOrder,
};
use std::io::Write;

/// Options of the PDF writer.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct PdfOptions {
    /// Document title (the `/Title` entry). Default `trazo drawing`.
    pub title: String,
    /// zlib level 0–9 for content streams, `None` for uncompressed. Default `Some(1)`.
    pub compression: Option<u32>,
    /// One optional-content group per layer. Default true.
    pub layers: bool,
}

impl Default for PdfOptions {
    fn default() -> Self {
        Self {
            title: "trazo drawing".into(),
            compression: Some(1),
            layers: true,
        }
    }
}

impl PdfOptions {
    /// With a title.
    #[must_use]
    pub fn with_title(mut self, title: impl Into<String>) -> Self {
        self.title = title.into();
        self
    }
    /// With a compression level (0–9), or `None` for none.
    #[must_use]
    pub fn with_compression(mut self, level: Option<u32>) -> Self {
        self.compression = level;
        self
    }
    /// Optional-content layers on or off.
    #[must_use]
    pub fn with_layers(mut self, on: bool) -> Self {
        self.layers = on;
        self
    }
}

/// Writes `drawing` as a one-page PDF.
///
/// # Errors
/// [`Error::Invalid`] for non-finite numbers or a compression level above 9 (nothing is
/// written); [`Error::Write`] when `out` fails.
pub fn write_pdf(drawing: &Drawing, options: &PdfOptions, mut out: impl Write) -> Result<()> {
    let bytes = pdf_bytes(drawing, options)?;
    out.write_all(&bytes)?;
    Ok(())
}

/// The PDF file as bytes (see [`write_pdf`]).
///
/// # Errors
/// As [`write_pdf`].
pub fn pdf_bytes(drawing: &Drawing, options: &PdfOptions) -> Result<Vec<u8>> {
    pdf_pages_bytes(std::slice::from_ref(drawing), options)
}

/// One PDF file with a page for each drawing, in order (gnuplot's multi-page `pdf` output).
/// A single drawing gives the same bytes as [`pdf_bytes`].
///
/// # Errors
/// As [`write_pdf`]; [`Error::Invalid`] for no drawings.
pub fn pdf_pages_bytes(drawings: &[Drawing], options: &PdfOptions) -> Result<Vec<u8>> {
    if drawings.is_empty() {
        return Err(Error::invalid("pdf", "no pages to write"));
    }
    for drawing in drawings {
        drawing.validate()?;
    }
    if options.compression.is_some_and(|l| l > 9) {
        return Err(Error::invalid(
            "compression",
            "expected a zlib level 0 to 9",
        ));
    }
    let mut doc = PdfDocument::new(&options.title);
    let mut pages = Vec::with_capacity(drawings.len());
    for (page_index, drawing) in drawings.iter().enumerate() {
        let mut ops = Vec::new();
        for (i, layer) in drawing.layers.iter().enumerate() {
            if layer.is_empty() {
                continue;
            }
            let id = if page_index == 0 {
                LayerInternalId(format!("L{}", i + 1))
            } else {
                LayerInternalId(format!("P{}L{}", page_index + 1, i + 1))
            };
            if options.layers {
                let mut l = printpdf::Layer::new(&layer.name);
                l.creator = "trazo".into();
                doc.resources.layers.map.insert(id.clone(), l);
                ops.push(Op::BeginLayer { layer_id: id });
            }
            layer_ops(&mut doc, layer, &mut ops);
            if options.layers {
                ops.push(Op::EndLayer);
            }
        }
        pages.push(PdfPage::new(
            Mm(drawing.page.width as f32),
            Mm(drawing.page.height as f32),
            ops,
        ));
    }
    doc.with_pages(pages);
    let save = PdfSaveOptions {
        optimize: false,
        ..PdfSaveOptions::default()
    };
    let mut warnings = Vec::new();
    let mut lo = doc.to_lopdf_document(&save, &mut warnings);
    let mut hash = Fnv::new();
    for obj in lo.objects.values_mut() {
        if let lopdf::Object::Stream(stream) = obj {
            hash.write(&stream.content);
            if let Some(level) = options.compression {
                if stream.dict.get(b"Filter").is_err() && stream.allows_compression {
                    let mut z = flate2::write::ZlibEncoder::new(
                        Vec::new(),
                        flate2::Compression::new(level),
                    );
                    z.write_all(&stream.content)?;
                    let packed = z.finish()?;
                    stream
                        .dict
                        .set("Filter", lopdf::Object::Name(b"FlateDecode".to_vec()));
                    stream.set_content(packed);
                }
            }
        }
    }
    let id = format!(
        "{:016x}{:016x}",
        hash.0,
        hash.0.rotate_left(17) ^ 0x9e37_79b9_7f4a_7c15
    );
    let id_string =
        || lopdf::Object::String(id.as_bytes().to_vec(), lopdf::StringFormat::Hexadecimal);
    lo.trailer
        .set("ID", lopdf::Object::Array(vec![id_string(), id_string()]));
    // Optional content (one group per layer) and transparency need PDF 1.5 / 1.4.
    lo.version = "1.5".to_string();
    let mut bytes = Vec::new();
    lo.save_to(&mut bytes)?;
    Ok(bytes)
}

fn rgb(c: Color) -> printpdf::Color {
    printpdf::Color::Rgb(Rgb {
        r: f32::from(c.r) / 255.0,
        g: f32::from(c.g) / 255.0,
        b: f32::from(c.b) / 255.0,
        icc_profile: None,
    })
}

fn point(p: crate::geom::Point2) -> LinePoint {
    LinePoint {
        p: Point {
            x: Pt((p.x * MM_TO_PT) as f32),
            y: Pt((p.y * MM_TO_PT) as f32),
        },
        bezier: false,
    }
}

const MM_TO_PT: f64 = 72.0 / 25.4;

fn layer_ops(doc: &mut PdfDocument, layer: &Layer, ops: &mut Vec<Op>) {
    ops.push(Op::SaveGraphicsState);
    ops.push(Op::SetOutlineColor {
        col: rgb(layer.pen.color),
    });
    ops.push(Op::SetOutlineThickness {
        pt: Pt((layer.pen.width.max(0.0) * MM_TO_PT) as f32),
    });
    ops.push(Op::SetLineCapStyle {
        cap: LineCapStyle::Round,
    });
    ops.push(Op::SetLineJoinStyle {
        join: LineJoinStyle::Round,
    });
    if !layer.dash.is_empty() && layer.dash.iter().any(|d| *d > 0.0) {
        let pattern: Vec<f32> = layer.dash.iter().map(|d| (d * MM_TO_PT) as f32).collect();
        ops.push(Op::SetLineDashPattern {
            dash: LineDashPattern::new(0.0, &pattern),
        });
    }
    for fill in layer.fills.iter().filter(|f| f.points.len() >= 3) {
        ops.push(Op::SaveGraphicsState);
        ops.push(Op::SetFillColor {
            col: rgb(fill.color),
        });
        let alpha = (fill.opacity.clamp(0.0, 1.0) * 1000.0).round() as u32;
        if alpha < 1000 {
            let gs = ExtendedGraphicsStateId(format!("GA{alpha}"));
            doc.resources
                .extgstates
                .map
                .entry(gs.clone())
                .or_insert_with(|| {
                    ExtendedGraphicsState::default().with_current_fill_alpha(alpha as f32 / 1000.0)
                });
            ops.push(Op::LoadGraphicsState { gs });
        }
        ops.push(Op::DrawPolygon {
            polygon: Polygon {
                rings: vec![PolygonRing {
                    points: fill.points.iter().map(|p| point(*p)).collect(),
                }],
                mode: if fill.outline {
                    PaintMode::FillStroke
                } else {
                    PaintMode::Fill
                },
                winding_order: WindingOrder::NonZero,
            },
        });
        ops.push(Op::RestoreGraphicsState);
    }
    for line in layer.polylines.iter().filter(|l| l.points.len() >= 2) {
        ops.push(Op::DrawLine {
            line: Line {
                points: line.points.iter().map(|p| point(*p)).collect(),
                is_closed: line.closed,
            },
        });
    }
    ops.push(Op::RestoreGraphicsState);
}

/// 64-bit FNV-1a, for the file identifier.
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
    fn write(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.0 ^= u64::from(*b);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drawing::{Fill, Pen, Polyline};
    use crate::geom::Point2;

    pub(crate) fn sample() -> Drawing {
        let mut d = Drawing::new(100.0, 50.0);
        let l = d.layer_mut("visible", Pen::default());
        l.polylines.push(Polyline::closed(vec![
            Point2::new(10.0, 10.0),
            Point2::new(90.0, 10.0),
            Point2::new(50.0, 40.0),
        ]));
        l.fills.push(Fill {
            points: vec![
                Point2::new(20.0, 20.0),
                Point2::new(40.0, 20.0),
                Point2::new(30.0, 30.0),
            ],
            color: Color::rgb(200, 30, 30),
            opacity: 0.5,
            outline: false,
        });
        let h = d.layer_mut(
            "hidden",
            Pen {
                number: 2,
                color: Color::rgb(0, 0, 255),
                width: 0.2,
            },
        );
        h.dash = vec![2.0, 1.0];
        h.polylines.push(Polyline::open(vec![
            Point2::new(10.0, 45.0),
            Point2::new(90.0, 45.0),
        ]));
        d
    }

    #[test]
    fn same_bytes_twice_and_content_as_expected() {
        let a = pdf_bytes(&sample(), &PdfOptions::default()).unwrap();
        let b = pdf_bytes(&sample(), &PdfOptions::default()).unwrap();
        assert_eq!(a, b, "deterministic within one process");
        let raw = pdf_bytes(&sample(), &PdfOptions::default().with_compression(None)).unwrap();
        let doc = lopdf::Document::load_mem(&raw).unwrap();
        let pages = doc.get_pages();
        let page_id = *pages.get(&1).unwrap();
        let content = doc.get_and_decode_page_content(page_id).unwrap();
        let ops: Vec<String> = content
            .operations
            .iter()
            .map(|o| o.operator.clone())
            .collect();
        // Two layers, each in BDC … EMC; one fill with its graphics state; dash on the second.
        assert_eq!(ops.iter().filter(|o| *o == "BDC").count(), 2);
        assert_eq!(ops.iter().filter(|o| *o == "gs").count(), 1);
        assert_eq!(ops.iter().filter(|o| *o == "d").count(), 1);
        assert_eq!(ops.iter().filter(|o| *o == "f").count(), 1, "{ops:?}");
        assert!(ops.iter().any(|o| o == "J") && ops.iter().any(|o| o == "j"));
        let text = String::from_utf8_lossy(&raw);
        assert!(text.contains("/OCProperties"));
        assert!(text.contains("/ca 0.5"), "fill opacity in an ExtGState");
    }

    #[test]
    fn nan_refused() {
        let mut d = sample();
        d.layers[0].polylines[0].points[1].x = f64::INFINITY;
        assert!(pdf_bytes(&d, &PdfOptions::default()).is_err());
    }
}
