//! Foreign SVG read through `usvg` into stroked polylines in page millimetres.
//!
//! `usvg` resolves what makes SVG hard — CSS, `<use>`, nested transforms, units, `viewBox` and
//! `preserveAspectRatio`, every shape turned into a path — into a tree of paths with absolute
//! transforms. This module walks that tree: each stroked, visible path becomes polylines whose
//! curves are flattened within [`SvgReadOptions::tolerance`] *after* mapping to millimetres
//! (see [`super::flatten`]), so the tolerance is a distance on paper. The result keeps the
//! SVG's own frame: origin at the top-left corner, y down, 96 px to the inch; layout on a page
//! ([`super::layout`]) turns it into a [`crate::drawing::Drawing`].
//!
//! What is drawn: the centre line of every visible stroke (the stroke width and dash pattern
//! are not reproduced — a plotter's pen has its own width). Fill-only shapes are skipped and
//! counted, or outlined with [`FillMode::Outline`]. Text is drawn as the outlines of its glyphs
//! when a system font is found, otherwise it is counted in [`SvgReport::texts_without_font`].
//! Raster images are never drawn and never loaded (the resolver refuses every reference, so no
//! file and no network address named by the SVG is ever read); clip paths and masks are not
//! applied and are counted.
//!
//! # Tolerance
//! Quadratic and cubic curves are flattened within the tolerance (mm). Elliptical arcs (and
//! circles, ellipses, rounded rectangles) reach this module as cubic curves: `usvg` converts
//! them with kurbo at 0.1 user unit, whose approximation never uses fewer than four cubics per
//! full turn, so the arc's own error is below `min(0.1 user unit, 2.8·10⁻⁴ × radius)` — for a
//! circle of radius 30 mm, 0.008 mm. usvg stores coordinates as 32-bit floats: about 7
//! significant digits, 0.03 µm at 1 m from the origin.
//!
//! # Errors
//! Malformed XML is reported with its line and column; input over
//! [`SvgReadOptions::max_bytes`], more than [`MAX_NODES`] XML nodes (entity expansion included)
//! and a document without a usable size are refused.

use super::flatten;
use crate::drawing::{Color, Polyline};
use crate::error::{Error, Location, Result};
use crate::geom::Point2;
use std::collections::HashMap;
use std::io::Read;
use std::path::Path;

/// Millimetres per CSS pixel (96 px to the inch).
pub const MM_PER_PX: f64 = 25.4 / 96.0;

/// Most XML nodes a document may create (elements, text, attributes of entity expansions).
pub const MAX_NODES: u32 = 2_000_000;

/// What to do with shapes that are filled but not stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FillMode {
    /// Skip them and count them (default): a plotter draws lines.
    #[default]
    Skip,
    /// Draw their outlines.
    Outline,
}

/// How paths are grouped into layers (one pen each).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LayerMode {
    /// Inkscape layers (`<g inkscape:groupmode="layer">`, named by their label) when the
    /// document has any, otherwise one layer (default).
    #[default]
    Auto,
    /// One layer per stroke colour, named `#rrggbb`, in order of first appearance.
    ByColor,
    /// Everything in one layer.
    Single,
}

/// Options of [`read_svg`].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct SvgReadOptions {
    /// Largest distance (mm on paper) between a curve and its polyline. Default 0.01.
    pub tolerance: f64,
    /// Fill-only shapes. Default [`FillMode::Skip`].
    pub fill: FillMode,
    /// Layer grouping. Default [`LayerMode::Auto`].
    pub layers: LayerMode,
    /// Largest accepted input, bytes. Default 64 MiB.
    pub max_bytes: u64,
    /// Load the system's fonts for `<text>` (only done when the document has text). Default true.
    pub system_fonts: bool,
}

/// One builder a field, for the fields no other method sets.
impl SvgReadOptions {
    /// With [`SvgReadOptions::tolerance`].
    #[must_use]
    pub fn with_tolerance(mut self, tolerance: f64) -> Self {
        self.tolerance = tolerance;
        self
    }

    /// With [`SvgReadOptions::fill`].
    #[must_use]
    pub fn with_fill(mut self, fill: FillMode) -> Self {
        self.fill = fill;
        self
    }

    /// With [`SvgReadOptions::layers`].
    #[must_use]
    pub fn with_layers(mut self, layers: LayerMode) -> Self {
        self.layers = layers;
        self
    }

    /// With [`SvgReadOptions::max_bytes`].
    #[must_use]
    pub fn with_max_bytes(mut self, max_bytes: u64) -> Self {
        self.max_bytes = max_bytes;
        self
    }

    /// With [`SvgReadOptions::system_fonts`].
    #[must_use]
    pub fn with_system_fonts(mut self, system_fonts: bool) -> Self {
        self.system_fonts = system_fonts;
        self
    }
}

impl Default for SvgReadOptions {
    fn default() -> Self {
        Self {
            tolerance: 0.01,
            fill: FillMode::Skip,
            layers: LayerMode::Auto,
            max_bytes: 64 << 20,
            system_fonts: true,
        }
    }
}

/// Counts of what was and was not drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SvgReport {
    /// Stroked paths drawn.
    pub stroked: usize,
    /// Fill-only paths skipped ([`FillMode::Skip`]).
    pub fill_only_skipped: usize,
    /// Fill-only paths drawn as outlines ([`FillMode::Outline`]).
    pub fills_outlined: usize,
    /// Paths neither stroked nor filled, or hidden (`visibility: hidden`).
    pub invisible: usize,
    /// Text elements drawn as glyph outlines.
    pub texts: usize,
    /// Text elements not drawn because no font was found.
    pub texts_without_font: usize,
    /// Raster images (never drawn, never loaded).
    pub images: usize,
    /// Groups whose clip path or mask was not applied.
    pub clips_ignored: usize,
}

/// One layer of a read SVG, in the SVG's frame (mm, origin top-left, y down).
#[derive(Debug, Clone, PartialEq)]
pub struct SvgLayer {
    /// Inkscape label, `#rrggbb`, or the document's name.
    pub name: String,
    /// Stroke colour of the first path drawn in the layer.
    pub color: Color,
    /// The flattened paths in document order.
    pub polylines: Vec<Polyline>,
}

/// A read SVG document.
#[derive(Debug, Clone, PartialEq)]
pub struct SvgDocument {
    /// The name used for the document's layer (file stem).
    pub name: String,
    /// Document width, mm.
    pub width: f64,
    /// Document height, mm.
    pub height: f64,
    /// Layers in order of first appearance; empty layers are left out.
    pub layers: Vec<SvgLayer>,
    /// What was drawn and skipped.
    pub report: SvgReport,
    /// Largest magnitude of the numbers usvg held for the drawn paths, mm: path coordinates
    /// times the transform's scale plus its translation. usvg's 32-bit floats resolve each point
    /// only to about this × 2⁻²⁴ (see [`crate::readback::read_svg_plot`]).
    pub largest_coordinate_mm: f64,
}

impl SvgDocument {
    /// Total drawn length, mm.
    pub fn length(&self) -> f64 {
        self.layers
            .iter()
            .flat_map(|l| &l.polylines)
            .map(Polyline::length)
            .sum()
    }
}

/// Reads an SVG file (at most `options.max_bytes`).
///
/// # Errors
/// [`Error::Io`] when it cannot be read; otherwise as [`read_svg`].
pub fn read_svg_file(path: &Path, options: &SvgReadOptions) -> Result<SvgDocument> {
    let file = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
    let mut bytes = Vec::new();
    file.take(options.max_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| Error::io(path, e))?;
    if bytes.len() as u64 > options.max_bytes {
        return Err(Error::parse(
            Location::new(path, 0),
            format!(
                "larger than the {} byte limit for SVG input",
                options.max_bytes
            ),
        ));
    }
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        let line = bytes[..e.valid_up_to()]
            .iter()
            .filter(|b| **b == b'\n')
            .count()
            + 1;
        Error::parse(
            Location::new(path, line),
            "not UTF-8 text (compressed .svgz is not read)",
        )
    })?;
    read_svg(text, path, options)
}

/// Reads SVG text; `source` names it in errors and gives the document's name (its stem).
///
/// # Errors
/// [`Error::Parse`] with line (and column) for malformed XML, an oversized input or one that
/// `usvg` cannot use; [`Error::Invalid`] for a bad tolerance.
pub fn read_svg(text: &str, source: &Path, options: &SvgReadOptions) -> Result<SvgDocument> {
    let tol = options.tolerance;
    if !(tol.is_finite() && tol > 0.0) {
        return Err(Error::invalid(
            "tolerance",
            format!("{tol}: expected a positive number of mm"),
        ));
    }
    let at = |line: usize| Location::new(source, line);
    if text.len() as u64 > options.max_bytes {
        return Err(Error::parse(
            at(0),
            format!(
                "larger than the {} byte limit for SVG input",
                options.max_bytes
            ),
        ));
    }
    let xml = roxmltree::Document::parse_with_options(
        text,
        roxmltree::ParsingOptions {
            allow_dtd: true,
            nodes_limit: MAX_NODES,
            // External entities are never resolved (nothing outside the text is read).
            entity_resolver: None,
        },
    )
    .map_err(|e| {
        let pos = e.pos();
        Error::parse(
            at(pos.row as usize),
            format!("column {}: malformed XML: {e}", pos.col),
        )
    })?;
    let scan = Scan::of(&xml);
    let mut usvg_options = usvg::Options {
        image_href_resolver: usvg::ImageHrefResolver {
            resolve_data: Box::new(|_, _, _| None),
            resolve_string: Box::new(|_, _| None),
        },
        ..usvg::Options::default()
    };
    if scan.texts > 0 && options.system_fonts {
        let fonts = usvg_options.fontdb_mut();
        fonts.load_system_fonts();
        // `sans-serif`, `serif`, `monospace` … name installed families, as in a browser.
        if let Some(serif) = super::fonts::map_generic_families(fonts) {
            usvg_options.font_family = serif;
        }
    }
    let tree = usvg::Tree::from_xmltree(&xml, &usvg_options)
        .map_err(|e| Error::parse(at(0), format!("not a usable SVG document: {e}")))?;
    let size = tree.size();
    let name = source
        .file_stem()
        .map_or_else(|| "svg".to_string(), |s| s.to_string_lossy().into_owned());
    let mut walk = Walk {
        options,
        layer_labels: &scan.layers,
        layers: Vec::new(),
        index: HashMap::new(),
        report: SvgReport {
            images: scan.images,
            ..SvgReport::default()
        },
        default_name: name.clone(),
        largest: 0.0,
    };
    walk.group(tree.root(), None);
    walk.report.texts_without_font = scan.texts.saturating_sub(walk.report.texts);
    // usvg keeps the size as a 32-bit float in px: 150 mm comes back as 150.000001. Sizes are
    // rounded to 0.1 µm, below that float's resolution for any page under 1.6 m.
    let mm = |px: f32| (f64::from(px) * MM_PER_PX * 1e4).round() / 1e4;
    Ok(SvgDocument {
        name,
        width: mm(size.width()),
        height: mm(size.height()),
        layers: walk.layers,
        report: walk.report,
        largest_coordinate_mm: walk.largest * MM_PER_PX,
    })
}

/// What the XML itself says that usvg does not keep: Inkscape layer labels, text and images.
struct Scan {
    /// Layer group id → label.
    layers: HashMap<String, String>,
    texts: usize,
    images: usize,
}

impl Scan {
    fn of(xml: &roxmltree::Document<'_>) -> Self {
        const INKSCAPE: &str = "http://www.inkscape.org/namespaces/inkscape";
        let mut scan = Scan {
            layers: HashMap::new(),
            texts: 0,
            images: 0,
        };
        for node in xml.descendants().filter(roxmltree::Node::is_element) {
            match node.tag_name().name() {
                "g" if node.attribute((INKSCAPE, "groupmode")) == Some("layer") => {
                    if let Some(id) = node.attribute("id") {
                        let label = node.attribute((INKSCAPE, "label")).unwrap_or(id);
                        scan.layers.insert(id.to_string(), label.to_string());
                    }
                }
                "text" => scan.texts += 1,
                "image" => scan.images += 1,
                _ => {}
            }
        }
        scan
    }
}

struct Walk<'a> {
    options: &'a SvgReadOptions,
    layer_labels: &'a HashMap<String, String>,
    layers: Vec<SvgLayer>,
    index: HashMap<String, usize>,
    report: SvgReport,
    default_name: String,
    /// Largest magnitude of the numbers of the drawn paths, px (see
    /// [`SvgDocument::largest_coordinate_mm`]).
    largest: f64,
}

impl Walk<'_> {
    /// Walks `group`; `layer` is the label of the enclosing top-level Inkscape layer.
    fn group(&mut self, group: &usvg::Group, layer: Option<&str>) {
        if group.clip_path().is_some() || group.mask().is_some() {
            self.report.clips_ignored += 1;
        }
        let layer = layer.or_else(|| self.layer_labels.get(group.id()).map(String::as_str));
        for node in group.children() {
            match node {
                usvg::Node::Group(g) => self.group(g, layer),
                usvg::Node::Path(p) => self.path(p, layer, false),
                usvg::Node::Text(t) => {
                    self.report.texts += 1;
                    self.text_group(t.flattened(), layer);
                }
                usvg::Node::Image(_) => {}
            }
        }
    }

    /// A text's glyph outlines: every path is outlined, whatever its paint.
    fn text_group(&mut self, group: &usvg::Group, layer: Option<&str>) {
        for node in group.children() {
            match node {
                usvg::Node::Group(g) => self.text_group(g, layer),
                usvg::Node::Path(p) => self.path(p, layer, true),
                usvg::Node::Text(_) | usvg::Node::Image(_) => {}
            }
        }
    }

    fn path(&mut self, path: &usvg::Path, layer: Option<&str>, glyph: bool) {
        let paint = match (path.stroke(), path.fill()) {
            _ if !path.is_visible() => None,
            (Some(s), _) => {
                if !glyph {
                    self.report.stroked += 1;
                }
                Some(s.paint())
            }
            (None, Some(f)) if glyph => Some(f.paint()),
            (None, Some(f)) => match self.options.fill {
                FillMode::Skip => {
                    self.report.fill_only_skipped += 1;
                    None
                }
                FillMode::Outline => {
                    self.report.fills_outlined += 1;
                    Some(f.paint())
                }
            },
            (None, None) => None,
        };
        let Some(paint) = paint else {
            if !glyph {
                self.report.invisible += 1;
            }
            return;
        };
        let color = match paint {
            usvg::Paint::Color(c) => Color::rgb(c.red, c.green, c.blue),
            _ => Color::BLACK,
        };
        let name = match self.options.layers {
            LayerMode::ByColor => color.hex(),
            LayerMode::Single => self.default_name.clone(),
            LayerMode::Auto => layer.unwrap_or(&self.default_name).to_string(),
        };
        let t = path.abs_transform();
        let b = path.data().bounds();
        let raw = [b.left(), b.top(), b.right(), b.bottom()]
            .into_iter()
            .fold(0.0f64, |m, v| m.max(f64::from(v).abs()));
        let scale = f64::from(t.sx.abs() + t.kx.abs()).max(f64::from(t.ky.abs() + t.sy.abs()));
        let shift = f64::from(t.tx.abs()).max(f64::from(t.ty.abs()));
        self.largest = self.largest.max(raw * scale + shift);
        let polylines = flatten_path(path.data(), t, self.options.tolerance);
        if polylines.is_empty() {
            return;
        }
        let index = match self.index.get(&name) {
            Some(&i) => i,
            None => {
                self.index.insert(name.clone(), self.layers.len());
                self.layers.push(SvgLayer {
                    name,
                    color,
                    polylines: Vec::new(),
                });
                self.layers.len() - 1
            }
        };
        self.layers[index].polylines.extend(polylines);
    }
}

/// The path's subpaths in mm (y down), curves flattened within `tolerance`.
fn flatten_path(
    data: &usvg::tiny_skia_path::Path,
    t: usvg::Transform,
    tolerance: f64,
) -> Vec<Polyline> {
    use usvg::tiny_skia_path::PathSegment;
    let map = |p: usvg::tiny_skia_path::Point| {
        let (x, y) = (f64::from(p.x), f64::from(p.y));
        Point2::new(
            f64::from(t.sx) * x + f64::from(t.kx) * y + f64::from(t.tx),
            f64::from(t.ky) * x + f64::from(t.sy) * y + f64::from(t.ty),
        ) * MM_PER_PX
    };
    let mut out = Vec::new();
    let mut current: Vec<Point2> = Vec::new();
    let finish = |points: &mut Vec<Point2>, closed: bool, out: &mut Vec<Polyline>| {
        let mut points = std::mem::take(points);
        if closed && points.len() > 2 && points.first() == points.last() {
            points.pop();
        }
        let finite = points.iter().all(|p| p.is_finite());
        if points.len() >= 2 && finite {
            out.push(Polyline { points, closed });
        }
    };
    for segment in data.segments() {
        match segment {
            PathSegment::MoveTo(p) => {
                finish(&mut current, false, &mut out);
                current.push(map(p));
            }
            PathSegment::LineTo(p) => {
                let q = map(p);
                if current.last() != Some(&q) {
                    current.push(q);
                }
            }
            PathSegment::QuadTo(p1, p) => {
                if let Some(&p0) = current.last() {
                    flatten::push_quad(&mut current, [p0, map(p1), map(p)], tolerance);
                }
            }
            PathSegment::CubicTo(p1, p2, p) => {
                if let Some(&p0) = current.last() {
                    flatten::push_cubic(&mut current, [p0, map(p1), map(p2), map(p)], tolerance);
                }
            }
            PathSegment::Close => {
                let start = current.first().copied();
                finish(&mut current, true, &mut out);
                // A segment after a close starts again from the subpath's first point.
                if let Some(s) = start {
                    current.push(s);
                }
            }
        }
    }
    finish(&mut current, false, &mut out);
    out
}

#[cfg(test)]
mod tests;
