//! The page-space result every backend writes: page, layers with pens, polylines and fills.
//!
//! A [`Drawing`] is fully resolved: coordinates are millimetres on the page, origin at the
//! bottom-left corner, y up (the PDF and HPGL convention; the SVG backend flips y). Layers keep
//! the order in which they were added, and within a layer items keep their order, so a backend is
//! a short, deterministic walk over the structure.
//!
//! [`PageSetup`] and [`PaperSize`] (module `page`) place a picture on paper; `merge` and `join`
//! turn loose segments into polylines — used by the renderer for dashed hidden lines and by the
//! plotter stage ([`crate::optimize`]).

pub(crate) mod join;
pub(crate) mod merge;
mod page;
pub mod scale;

pub use page::{PageSetup, PaperSize};

use crate::error::{Error, Result};
use crate::geom::{Point2, Transform2};
use serde::{Deserialize, Serialize};
use std::str::FromStr;

/// An sRGB colour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Color {
    /// Red, 0–255.
    pub r: u8,
    /// Green, 0–255.
    pub g: u8,
    /// Blue, 0–255.
    pub b: u8,
}

impl Color {
    /// Black.
    pub const BLACK: Color = Color::rgb(0, 0, 0);
    /// White.
    pub const WHITE: Color = Color::rgb(255, 255, 255);

    /// A colour from its components.
    ///
    /// # Examples
    ///
    /// ```
    /// use trazo::Color;
    ///
    /// let red = Color::rgb(255, 0, 0);
    /// assert_eq!(red.hex(), "#ff0000");
    /// assert_eq!("#ff0000".parse::<Color>()?, red);
    /// # Ok::<(), trazo::Error>(())
    /// ```
    pub const fn rgb(r: u8, g: u8, b: u8) -> Self {
        Self { r, g, b }
    }

    /// `#rrggbb`.
    pub fn hex(&self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
    }
}

impl FromStr for Color {
    type Err = Error;

    /// Parses `#rrggbb`, `rrggbb` or one of a few names (black, white, red, green, blue, grey).
    fn from_str(s: &str) -> Result<Self> {
        let named = match s.to_ascii_lowercase().as_str() {
            "black" => Some(Color::BLACK),
            "white" => Some(Color::WHITE),
            "red" => Some(Color::rgb(220, 30, 30)),
            "green" => Some(Color::rgb(30, 150, 50)),
            "blue" => Some(Color::rgb(30, 70, 200)),
            "grey" | "gray" => Some(Color::rgb(128, 128, 128)),
            _ => None,
        };
        if let Some(c) = named {
            return Ok(c);
        }
        let hex = s.strip_prefix('#').unwrap_or(s);
        let bad = || {
            Error::invalid(
                "colour",
                format!("'{s}': expected #rrggbb or a colour name"),
            )
        };
        if hex.len() != 6 || !hex.chars().all(|c| c.is_ascii_hexdigit()) {
            return Err(bad());
        }
        let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).map_err(|_| bad());
        Ok(Color::rgb(byte(0)?, byte(2)?, byte(4)?))
    }
}

/// A plotter pen: its carousel number, the colour it draws and its line width.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Pen {
    /// Pen number for plotters (`SP n`), 1-based.
    pub number: u32,
    /// Stroke colour.
    pub color: Color,
    /// Stroke width in mm.
    pub width: f64,
}

impl Default for Pen {
    fn default() -> Self {
        Self {
            number: 1,
            color: Color::BLACK,
            width: 0.35,
        }
    }
}

/// An open or closed chain of points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Polyline {
    /// The vertices, at least two.
    pub points: Vec<Point2>,
    /// Whether the last point joins the first.
    #[serde(default)]
    pub closed: bool,
}

impl Polyline {
    /// An open polyline through `points`, in order.
    ///
    /// # Examples
    ///
    /// ```
    /// use trazo::{Point2, Polyline};
    ///
    /// let l = Polyline::open(vec![Point2::new(0.0, 0.0), Point2::new(3.0, 0.0), Point2::new(3.0, 4.0)]);
    /// assert_eq!(l.length(), 7.0);
    /// assert_eq!(l.segments().count(), 2);
    /// ```
    pub fn open(points: Vec<Point2>) -> Self {
        Self {
            points,
            closed: false,
        }
    }

    /// A closed polygon outline: the side from the last point back to the first is drawn.
    ///
    /// # Examples
    ///
    /// ```
    /// use trazo::{Point2, Polyline};
    ///
    /// let square = Polyline::closed(vec![
    ///     Point2::new(0.0, 0.0),
    ///     Point2::new(1.0, 0.0),
    ///     Point2::new(1.0, 1.0),
    ///     Point2::new(0.0, 1.0),
    /// ]);
    /// assert_eq!(square.length(), 4.0);
    /// assert_eq!(square.segments().count(), 4);
    /// ```
    pub fn closed(points: Vec<Point2>) -> Self {
        Self {
            points,
            closed: true,
        }
    }

    /// Total length, including the closing side.
    pub fn length(&self) -> f64 {
        let open: f64 = self.points.windows(2).map(|w| (w[1] - w[0]).length()).sum();
        match (self.closed, self.points.first(), self.points.last()) {
            (true, Some(a), Some(b)) => open + (*a - *b).length(),
            _ => open,
        }
    }

    /// The segments, including the closing one.
    pub fn segments(&self) -> impl Iterator<Item = (Point2, Point2)> + '_ {
        let closing = match (
            self.closed && self.points.len() > 2,
            self.points.first(),
            self.points.last(),
        ) {
            (true, Some(a), Some(b)) => Some((*b, *a)),
            _ => None,
        };
        self.points.windows(2).map(|w| (w[0], w[1])).chain(closing)
    }
}

/// A filled polygon (painter's output). Drawn in list order, each one over those before it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Fill {
    /// The outline, implicitly closed.
    pub points: Vec<Point2>,
    /// Fill colour.
    pub color: Color,
    /// 1 = opaque; lower values let what lies behind show through.
    #[serde(default = "one")]
    pub opacity: f64,
    /// Whether the outline is stroked with the layer's pen.
    #[serde(default)]
    pub outline: bool,
}

fn one() -> f64 {
    1.0
}

/// A named set of paths drawn with one pen and one style.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Layer {
    /// Name shown by editors and plotter tools (Inkscape layer label).
    pub name: String,
    /// The pen.
    pub pen: Pen,
    /// Dash pattern in mm (on, off, …); empty for solid lines.
    #[serde(default)]
    pub dash: Vec<f64>,
    /// Filled polygons, drawn before the layer's polylines.
    #[serde(default)]
    pub fills: Vec<Fill>,
    /// Stroked paths.
    #[serde(default)]
    pub polylines: Vec<Polyline>,
}

impl Layer {
    /// An empty layer drawn with `pen`.
    ///
    /// # Examples
    ///
    /// ```
    /// use trazo::{Color, Layer, Pen};
    ///
    /// let red = Pen { number: 2, color: Color::rgb(200, 0, 0), width: 0.35 };
    /// let layer = Layer::new("outline", red);
    /// assert!(layer.polylines.is_empty() && layer.dash.is_empty());
    /// assert_eq!(layer.pen.number, 2);
    /// ```
    pub fn new(name: impl Into<String>, pen: Pen) -> Self {
        Self {
            name: name.into(),
            pen,
            dash: Vec::new(),
            fills: Vec::new(),
            polylines: Vec::new(),
        }
    }

    /// With a dash pattern (mm).
    #[must_use]
    pub fn with_dash(mut self, dash: Vec<f64>) -> Self {
        self.dash = dash;
        self
    }

    /// Whether the layer has nothing to draw.
    pub fn is_empty(&self) -> bool {
        self.fills.is_empty() && self.polylines.is_empty()
    }
}

/// The page size of a finished drawing, in mm.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Page {
    /// Width in mm.
    pub width: f64,
    /// Height in mm.
    pub height: f64,
}

/// A finished, page-space drawing: a page in mm and layers of polylines, each layer one pen.
///
/// Every front-end (render, sheet, plot, splot, the SVG reader) ends in a `Drawing`, and every
/// backend writes one; a drawing can also be built by hand:
///
/// ```
/// use trazo::prelude::*;
///
/// // A 50 mm square and its diagonal on an A6-sized page, on two pens.
/// let mut drawing = Drawing::new(105.0, 148.0);
/// let square = [(10.0, 10.0), (60.0, 10.0), (60.0, 60.0), (10.0, 60.0)];
/// let square = square.iter().map(|&(x, y)| Point2::new(x, y)).collect();
/// drawing.layer_mut("outline", Pen::default()).polylines.push(Polyline::closed(square));
/// let red = Pen { number: 2, color: Color::rgb(200, 0, 0), width: 0.25 };
/// let diagonal = vec![Point2::new(10.0, 10.0), Point2::new(60.0, 60.0)];
/// drawing.layer_mut("diagonal", red).polylines.push(Polyline::open(diagonal));
/// drawing.validate()?;
/// assert!((drawing.total_length() - (200.0 + 50.0 * 2f64.sqrt())).abs() < 1e-9);
/// assert_eq!(drawing.segment_count(), 5);
/// # Ok::<(), trazo::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Drawing {
    /// Page size.
    pub page: Page,
    /// Layers, drawn in order.
    pub layers: Vec<Layer>,
}

impl Drawing {
    /// An empty drawing on a page of `width × height` mm (origin bottom left, y up).
    ///
    /// # Examples
    ///
    /// ```
    /// use trazo::{Drawing, Pen, Point2, Polyline};
    ///
    /// let mut a4 = Drawing::new(210.0, 297.0);
    /// let line = Polyline::open(vec![Point2::new(10.0, 10.0), Point2::new(200.0, 10.0)]);
    /// a4.layer_mut("lines", Pen::default()).polylines.push(line);
    /// assert_eq!(a4.total_length(), 190.0);
    /// a4.validate()?;
    /// # Ok::<(), trazo::Error>(())
    /// ```
    pub fn new(width: f64, height: f64) -> Self {
        Self {
            page: Page { width, height },
            layers: Vec::new(),
        }
    }

    /// An empty drawing on the page of `setup`.
    pub fn for_page(setup: &PageSetup) -> Self {
        let (w, h) = setup.dimensions();
        Self::new(w, h)
    }

    /// The layer named `name`, created with `pen` at the end if it does not exist yet.
    pub fn layer_mut(&mut self, name: &str, pen: Pen) -> &mut Layer {
        let index = self.layer_index(name, &pen);
        &mut self.layers[index]
    }

    /// The index of the layer named `name`, created with `pen` at the end if it does not
    /// exist yet.
    pub fn layer_index(&mut self, name: &str, pen: &Pen) -> usize {
        match self.layers.iter().position(|l| l.name == name) {
            Some(i) => i,
            None => {
                self.layers.push(Layer::new(name, pen.clone()));
                self.layers.len() - 1
            }
        }
    }

    /// The layer named `name`, if any.
    pub fn layer(&self, name: &str) -> Option<&Layer> {
        self.layers.iter().find(|l| l.name == name)
    }

    /// Checks that every coordinate, width and opacity is finite.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the layer that holds a non-finite number.
    pub fn validate(&self) -> Result<()> {
        let page_ok = self.page.width.is_finite() && self.page.height.is_finite();
        if !page_ok || self.page.width <= 0.0 || self.page.height <= 0.0 {
            return Err(Error::invalid(
                "drawing",
                "the page size must be positive and finite",
            ));
        }
        for layer in &self.layers {
            let points_ok = layer
                .polylines
                .iter()
                .flat_map(|p| &p.points)
                .chain(layer.fills.iter().flat_map(|f| &f.points))
                .all(|p| p.is_finite());
            let style_ok = layer.pen.width.is_finite()
                && layer.dash.iter().all(|d| d.is_finite() && *d >= 0.0)
                && layer.fills.iter().all(|f| f.opacity.is_finite());
            if !points_ok || !style_ok {
                return Err(Error::invalid(
                    "drawing",
                    format!("layer '{}' holds a non-finite number", layer.name),
                ));
            }
        }
        Ok(())
    }

    /// Total stroked length over all layers (mm).
    pub fn total_length(&self) -> f64 {
        self.layers
            .iter()
            .flat_map(|l| &l.polylines)
            .map(Polyline::length)
            .sum()
    }

    /// Number of stroked segments over all layers.
    pub fn segment_count(&self) -> usize {
        self.layers
            .iter()
            .flat_map(|l| &l.polylines)
            .map(|p| p.segments().count())
            .sum()
    }

    /// Bounding box of everything drawn, or `None` for an empty drawing.
    pub fn bounds(&self) -> Option<(Point2, Point2)> {
        let points = self.layers.iter().flat_map(|l| {
            l.polylines
                .iter()
                .flat_map(|p| &p.points)
                .chain(l.fills.iter().flat_map(|f| &f.points))
        });
        points.fold(None, |acc, p| match acc {
            None => Some((*p, *p)),
            Some((lo, hi)) => Some((lo.min(*p), hi.max(*p))),
        })
    }

    /// Puts every layer's polylines in a canonical form and order: each open polyline runs from
    /// its lexicographically smaller end, each closed one starts at its smallest vertex, and the
    /// polylines are sorted. Two drawings with the same lines listed in different orders (a mesh
    /// whose faces or windings were listed differently) then give the same bytes. Fills keep
    /// their order: for filled output the order is the painting order.
    ///
    /// Points are compared as printed at 3 decimals (the writers' default precision); see
    /// [`Drawing::canonicalize_at`] for another precision.
    pub fn canonicalize(&mut self) {
        self.canonicalize_at(3);
    }

    /// [`Drawing::canonicalize`], comparing points as they print at `precision` decimals: two
    /// coordinates that print alike (say 85.99999999 and 86.00000001 at 3 decimals) compare
    /// equal, so renumbering a mesh's vertices cannot reorder lines that look the same.
    pub fn canonicalize_at(&mut self, precision: u32) {
        let scale = 10f64.powi(precision.min(crate::number::MAX_PRECISION) as i32);
        let key = |p: &Point2| ((p.x * scale).round(), (p.y * scale).round());
        let cmp = |a: &Point2, b: &Point2| {
            let (ka, kb) = (key(a), key(b));
            ka.0.total_cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
        };
        let less = |a: &Point2, b: &Point2| cmp(a, b) == std::cmp::Ordering::Less;
        for layer in &mut self.layers {
            for line in &mut layer.polylines {
                let n = line.points.len();
                if n < 2 {
                    continue;
                }
                if line.closed {
                    let start = (0..n)
                        .min_by(|&i, &j| cmp(&line.points[i], &line.points[j]))
                        .unwrap_or(0);
                    line.points.rotate_left(start);
                    // Of the two directions round the ring, take the one whose second point is smaller.
                    if less(&line.points[n - 1], &line.points[1]) {
                        line.points[1..].reverse();
                    }
                } else if less(&line.points[n - 1], &line.points[0]) {
                    line.points.reverse();
                }
            }
            layer.polylines.sort_by(|a, b| {
                let points = a.points.iter().zip(&b.points).map(|(p, q)| cmp(p, q));
                points
                    .fold(std::cmp::Ordering::Equal, std::cmp::Ordering::then)
                    .then(a.points.len().cmp(&b.points.len()))
                    .then(a.closed.cmp(&b.closed))
            });
        }
    }

    /// Applies `t` to every point (for example to fit a drawing made in model units to a page).
    pub fn transform(&mut self, t: &Transform2) {
        for layer in &mut self.layers {
            for p in layer.polylines.iter_mut().flat_map(|p| p.points.iter_mut()) {
                *p = t.apply(*p);
            }
            for p in layer.fills.iter_mut().flat_map(|f| f.points.iter_mut()) {
                *p = t.apply(*p);
            }
        }
    }

    /// Fits the drawing's content into `setup`'s page (keeping aspect, centred) and sets the page.
    pub fn fit_to_page(&mut self, setup: &PageSetup) {
        let (w, h) = setup.dimensions();
        self.page = Page {
            width: w,
            height: h,
        };
        if let Some((lo, hi)) = self.bounds() {
            let t = setup.fit(lo, hi);
            self.transform(&t);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_parse() {
        assert_eq!("#ff8000".parse::<Color>().unwrap(), Color::rgb(255, 128, 0));
        assert_eq!("black".parse::<Color>().unwrap(), Color::BLACK);
        assert!("#ff80".parse::<Color>().is_err());
        assert_eq!(Color::rgb(1, 2, 255).hex(), "#0102ff");
    }

    #[test]
    fn canonical_form_ignores_order_and_direction() {
        let p = |x: f64, y: f64| Point2::new(x, y);
        let mut a = Drawing::new(10.0, 10.0);
        let la = a.layer_mut("l", Pen::default());
        la.polylines
            .push(Polyline::open(vec![p(1.0, 1.0), p(0.0, 0.0)]));
        la.polylines.push(Polyline::closed(vec![
            p(5.0, 5.0),
            p(6.0, 5.0),
            p(6.0, 6.0),
        ]));
        la.polylines
            .push(Polyline::open(vec![p(-1.0, 2.0), p(3.0, 3.0)]));
        let mut b = Drawing::new(10.0, 10.0);
        let lb = b.layer_mut("l", Pen::default());
        lb.polylines.push(Polyline::closed(vec![
            p(6.0, 6.0),
            p(6.0, 5.0),
            p(5.0, 5.0),
        ]));
        lb.polylines
            .push(Polyline::open(vec![p(3.0, 3.0), p(-1.0, 2.0)]));
        lb.polylines
            .push(Polyline::open(vec![p(0.0, 0.0), p(1.0, 1.0)]));
        assert_ne!(a, b);
        a.canonicalize();
        b.canonicalize();
        assert_eq!(a, b);
        assert_eq!(
            a.layers[0].polylines[0].points,
            vec![p(-1.0, 2.0), p(3.0, 3.0)],
            "sorted, smaller end first"
        );
    }

    #[test]
    fn canonical_order_compares_points_as_they_print() {
        // Two lines whose start points differ below the printed precision, one way round in
        // `a` and the other way in `b` (as renumbering a mesh's vertices can do): same bytes.
        let (lo, hi) = (86.0 - 1e-10, 86.0 + 1e-10);
        let drawing = |x1: f64, x2: f64| {
            let mut d = Drawing::new(100.0, 100.0);
            let layer = d.layer_mut("visible", Pen::default());
            layer.polylines.push(Polyline::open(vec![
                Point2::new(x1, 5.0),
                Point2::new(90.0, 5.0),
            ]));
            layer.polylines.push(Polyline::open(vec![
                Point2::new(x2, 2.0),
                Point2::new(90.0, 2.0),
            ]));
            d.canonicalize();
            crate::backend::svg_string(&d, &crate::backend::SvgOptions::default())
        };
        assert_eq!(drawing(lo, hi), drawing(hi, lo));
    }

    #[test]
    fn polyline_length_counts_the_closing_side() {
        let square = vec![Point2::ZERO, Point2::X, Point2::ONE, Point2::Y];
        assert_eq!(Polyline::open(square.clone()).length(), 3.0);
        assert_eq!(Polyline::closed(square.clone()).length(), 4.0);
        assert_eq!(Polyline::closed(square).segments().count(), 4);
    }
}
