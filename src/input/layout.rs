//! Placing read SVG documents on a page: true size by default, or the usual layout jobs.
//!
//! The steps, in this order, all in the documents' frame (mm, origin top-left, y down):
//! 1. several documents are laid over each other at their own positions, one layer each
//!    (named after the document); one document keeps its own layers;
//! 2. [`PlaceOptions::rotate`] turns the drawing a quarter turn clockwise on its sheet (the
//!    sheet's width and height swap);
//! 3. [`PlaceOptions::scale`] scales about the sheet's top-left corner (the sheet with it);
//! 4. the page is [`PlaceOptions::page`], or the (rotated, scaled) sheet when none is given;
//! 5. [`PlaceOptions::fit`] scales the ink's bounding box into the page inside the margin
//!    (keeping its aspect) and centres it; [`PlaceOptions::center`] only centres it;
//! 6. everything is flipped into the [`Drawing`] frame (origin bottom-left, y up) and clipped
//!    exactly to the page, with a warning giving the ink removed.
//!
//! Pens: layers get pens 1, 2, 3… in order; [`PlaceOptions::pens`] overrides them by layer name.

use super::svg::SvgDocument;
use crate::drawing::{Color, Drawing, Layer, Pen, Polyline};
use crate::error::{Error, Result};
use crate::geom::clip::{clip_segment, Rect};
use crate::geom::Point2;

/// Options of [`place`].
#[derive(Debug, Clone, PartialEq, Default)]
#[non_exhaustive]
pub struct PlaceOptions {
    /// Page width and height, mm; `None` keeps the document's own size (default).
    pub page: Option<(f64, f64)>,
    /// Scale the ink to fill the page inside [`PlaceOptions::margin`], centred. Default: `false`.
    pub fit: bool,
    /// Centre the ink on the page (without scaling). Default: `false`.
    pub center: bool,
    /// Scale factor about the sheet's top-left corner; `None` for 1. Default: `None`.
    pub scale: Option<f64>,
    /// Turn the drawing a quarter turn clockwise. Default: `false`.
    pub rotate: bool,
    /// Margin for [`PlaceOptions::fit`], mm. Default: `0`.
    pub margin: f64,
    /// Pen numbers by layer name. Default: empty.
    pub pens: Vec<(String, u32)>,
}

/// One builder a field, for the fields no other method sets.
impl PlaceOptions {
    /// With [`PlaceOptions::page`].
    #[must_use]
    pub fn with_page(mut self, page: Option<(f64, f64)>) -> Self {
        self.page = page;
        self
    }

    /// With [`PlaceOptions::fit`].
    #[must_use]
    pub fn with_fit(mut self, fit: bool) -> Self {
        self.fit = fit;
        self
    }

    /// With [`PlaceOptions::center`].
    #[must_use]
    pub fn with_center(mut self, center: bool) -> Self {
        self.center = center;
        self
    }

    /// With [`PlaceOptions::scale`].
    #[must_use]
    pub fn with_scale(mut self, scale: Option<f64>) -> Self {
        self.scale = scale;
        self
    }

    /// With [`PlaceOptions::rotate`].
    #[must_use]
    pub fn with_rotate(mut self, rotate: bool) -> Self {
        self.rotate = rotate;
        self
    }

    /// With [`PlaceOptions::margin`].
    #[must_use]
    pub fn with_margin(mut self, margin: f64) -> Self {
        self.margin = margin;
        self
    }

    /// With [`PlaceOptions::pens`].
    #[must_use]
    pub fn with_pens(mut self, pens: Vec<(String, u32)>) -> Self {
        self.pens = pens;
        self
    }
}

/// The placed drawing and its warnings (ink clipped at the page border).
#[derive(Debug, Clone, PartialEq)]
pub struct Placed {
    /// The drawing, ready for the plotter stage and a backend.
    pub drawing: Drawing,
    /// Human-readable warnings.
    pub warnings: Vec<String>,
}

/// Places `documents` on a page (see the module docs).
///
/// # Errors
/// [`Error::Invalid`] for no documents, no ink, a bad page, scale or margin, a `pens` entry
/// naming no layer or pen 0, or a drawing that lies entirely off the page.
pub fn place(documents: &[SvgDocument], options: &PlaceOptions) -> Result<Placed> {
    if documents.is_empty() {
        return Err(Error::invalid("input", "no SVG file given"));
    }
    let mut layers = input_layers(documents);
    let mut sheet = documents.iter().fold((0.0f64, 0.0f64), |(w, h), d| {
        (w.max(d.width), h.max(d.height))
    });
    if options.rotate {
        let h = sheet.1;
        each_point(&mut layers, &|p| Point2::new(h - p.y, p.x));
        sheet = (sheet.1, sheet.0);
    }
    if let Some(s) = options.scale {
        if !(s.is_finite() && s > 0.0) {
            return Err(Error::invalid(
                "scale",
                format!("{s}: expected a positive factor"),
            ));
        }
        each_point(&mut layers, &|p| p * s);
        sheet = (sheet.0 * s, sheet.1 * s);
    }
    let (w, h) = options.page.unwrap_or(sheet);
    if !(w.is_finite() && h.is_finite() && w > 0.0 && h > 0.0) {
        return Err(Error::invalid(
            "page",
            format!("{w} × {h} mm: expected a positive width and height"),
        ));
    }
    let Some((lo, hi)) = ink_bounds(&layers) else {
        return Err(Error::invalid(
            "input",
            "nothing to plot: no stroked path in the input (fill-only shapes need --fill outline)",
        ));
    };
    if options.fit || options.center {
        fit_or_centre(&mut layers, (lo, hi), (w, h), options)?;
    }
    each_point(&mut layers, &|p| Point2::new(p.x, h - p.y));
    let (drawing, warnings) = clip_to_page(layers, (w, h), options)?;
    Ok(Placed { drawing, warnings })
}

/// One input layer before placing: its name, colour and paths (SVG coordinates, y down).
type InputLayer = (String, Color, Vec<Polyline>);

/// The layers to place: a single document's own layers, or one layer per document (named
/// after it, in its first layer's colour) when there are several.
fn input_layers(documents: &[SvgDocument]) -> Vec<InputLayer> {
    if documents.len() == 1 {
        documents[0]
            .layers
            .iter()
            .map(|l| (l.name.clone(), l.color, l.polylines.clone()))
            .collect()
    } else {
        documents
            .iter()
            .map(|d| {
                let color = d.layers.first().map_or(Color::BLACK, |l| l.color);
                let lines = d.layers.iter().flat_map(|l| l.polylines.clone()).collect();
                (d.name.clone(), color, lines)
            })
            .collect()
    }
}

/// Maps every point of every layer through `f`.
fn each_point(layers: &mut [InputLayer], f: &dyn Fn(Point2) -> Point2) {
    for p in layers
        .iter_mut()
        .flat_map(|l| l.2.iter_mut())
        .flat_map(|l| l.points.iter_mut())
    {
        *p = f(*p);
    }
}

/// The bounding box of all the points, if there are any.
fn ink_bounds(layers: &[InputLayer]) -> Option<(Point2, Point2)> {
    layers
        .iter()
        .flat_map(|l| &l.2)
        .flat_map(|l| &l.points)
        .fold(None, |b: Option<(Point2, Point2)>, p| {
            Some(b.map_or((*p, *p), |(lo, hi)| (lo.min(*p), hi.max(*p))))
        })
}

/// Centres the ink `(lo, hi)` on the `(w, h)` page, scaled with `--fit` to fill it within the
/// margin (a flat drawing by its one extent, a single point not at all).
fn fit_or_centre(
    layers: &mut [InputLayer],
    (lo, hi): (Point2, Point2),
    (w, h): (f64, f64),
    options: &PlaceOptions,
) -> Result<()> {
    let m = options.margin;
    if options.fit && !(m.is_finite() && m >= 0.0 && 2.0 * m < w.min(h)) {
        return Err(Error::invalid(
            "margin",
            format!("{m} mm: expected 0 ≤ margin < {} mm", w.min(h) / 2.0),
        ));
    }
    let size = hi - lo;
    let k = if options.fit {
        let avail = Point2::new(w - 2.0 * m, h - 2.0 * m);
        match (size.x > 0.0, size.y > 0.0) {
            (true, true) => (avail.x / size.x).min(avail.y / size.y),
            (true, false) => avail.x / size.x,
            (false, true) => avail.y / size.y,
            (false, false) => 1.0,
        }
    } else {
        1.0
    };
    let centre = (lo + hi) * 0.5;
    let page_centre = Point2::new(w, h) * 0.5;
    each_point(layers, &|p| (p - centre) * k + page_centre);
    Ok(())
}

/// The drawing: each layer with its pen (from `--pens`, else its position) and its paths
/// clipped to the `(w, h)` page, with a warning per layer that lost ink. Errors when a pen is
/// 0, a `--pens` name matches no layer, or no ink is left on the page.
fn clip_to_page(
    layers: Vec<InputLayer>,
    (w, h): (f64, f64),
    options: &PlaceOptions,
) -> Result<(Drawing, Vec<String>)> {
    let page = Rect {
        min: Point2::ZERO,
        max: Point2::new(w, h),
    };
    let mut drawing = Drawing::new(w, h);
    let mut warnings = Vec::new();
    let (mut ink, mut removed) = (0.0, 0.0);
    for (i, (name, color, lines)) in layers.into_iter().enumerate() {
        let number = match options.pens.iter().find(|(n, _)| *n == name) {
            Some((_, 0)) => {
                return Err(Error::invalid("pen", format!("{name}=0: pens start at 1")));
            }
            Some((_, n)) => *n,
            None => i as u32 + 1,
        };
        let mut layer = Layer::new(
            name.clone(),
            Pen {
                number,
                color,
                ..Pen::default()
            },
        );
        let mut lost = 0.0;
        for line in &lines {
            ink += line.length();
            lost += clip_polyline(line, &page, &mut layer.polylines);
        }
        if lost > 1e-9 {
            warnings.push(format!(
                "layer '{name}': {} mm of ink outside the {} × {} mm page was clipped",
                crate::number::fixed(lost, 3),
                crate::number::fixed(w, 1),
                crate::number::fixed(h, 1)
            ));
        }
        removed += lost;
        if !layer.is_empty() {
            drawing.layers.push(layer);
        }
    }
    for (name, _) in &options.pens {
        if !drawing.layers.iter().any(|l| l.name == *name) {
            let names: Vec<_> = drawing.layers.iter().map(|l| l.name.as_str()).collect();
            return Err(Error::invalid(
                "pen",
                format!("no layer '{name}'; the layers are {}", names.join(", ")),
            ));
        }
    }
    if drawing.layers.is_empty() || removed >= ink * (1.0 - 1e-12) {
        return Err(Error::invalid(
            "page",
            format!(
                "the drawing lies entirely off the {} × {} mm page",
                crate::number::fixed(w, 1),
                crate::number::fixed(h, 1)
            ),
        ));
    }
    Ok((drawing, warnings))
}

/// Appends the parts of `line` inside `rect` to `out` and returns the length removed.
fn clip_polyline(line: &Polyline, rect: &Rect, out: &mut Vec<Polyline>) -> f64 {
    if line.points.iter().all(|p| rect.contains(*p)) {
        out.push(line.clone());
        return 0.0;
    }
    let mut lost = 0.0;
    let mut run: Vec<Point2> = Vec::new();
    for (a, b) in line.segments() {
        match clip_segment(a, b, rect) {
            Some((ca, cb)) => {
                lost += ((b - a).length() - (cb - ca).length()).max(0.0);
                if run.last() != Some(&ca) {
                    if run.len() >= 2 {
                        out.push(Polyline::open(std::mem::take(&mut run)));
                    }
                    run.clear();
                    run.push(ca);
                }
                run.push(cb);
            }
            None => lost += (b - a).length(),
        }
    }
    if run.len() >= 2 {
        out.push(Polyline::open(run));
    }
    lost
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::svg::{SvgLayer, SvgReport};

    fn doc(name: &str, w: f64, h: f64, lines: Vec<Vec<(f64, f64)>>) -> SvgDocument {
        SvgDocument {
            name: name.into(),
            width: w,
            height: h,
            layers: vec![SvgLayer {
                name: name.into(),
                color: Color::BLACK,
                polylines: lines
                    .into_iter()
                    .map(|l| {
                        Polyline::open(l.into_iter().map(|(x, y)| Point2::new(x, y)).collect())
                    })
                    .collect(),
            }],
            report: SvgReport::default(),
            largest_coordinate_mm: w.max(h),
        }
    }

    fn points(p: &Placed) -> Vec<(f64, f64)> {
        p.drawing.layers[0].polylines[0]
            .points
            .iter()
            .map(|q| (q.x, q.y))
            .collect()
    }

    #[test]
    fn true_size_flips_into_the_page_frame() {
        let d = doc("a", 100.0, 50.0, vec![vec![(10.0, 10.0), (20.0, 10.0)]]);
        let p = place(&[d], &PlaceOptions::default()).unwrap();
        assert_eq!((p.drawing.page.width, p.drawing.page.height), (100.0, 50.0));
        assert_eq!(points(&p), vec![(10.0, 40.0), (20.0, 40.0)]);
        assert!(p.warnings.is_empty());
    }

    #[test]
    fn rotate_scale_center_and_fit() {
        let d = doc("a", 100.0, 50.0, vec![vec![(10.0, 10.0), (20.0, 10.0)]]);
        let rot = PlaceOptions {
            rotate: true,
            ..PlaceOptions::default()
        };
        let p = place(std::slice::from_ref(&d), &rot).unwrap();
        // Quarter turn clockwise: (x, y) → (50 − y, x) on a 50 × 100 sheet, then y flipped.
        assert_eq!((p.drawing.page.width, p.drawing.page.height), (50.0, 100.0));
        assert_eq!(points(&p), vec![(40.0, 90.0), (40.0, 80.0)]);
        let scaled = PlaceOptions {
            scale: Some(2.0),
            ..PlaceOptions::default()
        };
        let p = place(std::slice::from_ref(&d), &scaled).unwrap();
        assert_eq!(points(&p), vec![(20.0, 80.0), (40.0, 80.0)]);
        let centred = PlaceOptions {
            page: Some((200.0, 100.0)),
            center: true,
            ..PlaceOptions::default()
        };
        let p = place(std::slice::from_ref(&d), &centred).unwrap();
        assert_eq!(points(&p), vec![(95.0, 50.0), (105.0, 50.0)]);
        let fitted = PlaceOptions {
            page: Some((200.0, 100.0)),
            fit: true,
            margin: 10.0,
            ..PlaceOptions::default()
        };
        let p = place(&[d], &fitted).unwrap();
        assert_eq!(points(&p), vec![(10.0, 50.0), (190.0, 50.0)]);
    }

    #[test]
    fn clipped_ink_is_reported_and_off_page_is_an_error() {
        let d = doc(
            "a",
            100.0,
            50.0,
            vec![vec![
                (90.0, 10.0),
                (130.0, 10.0),
                (130.0, 20.0),
                (90.0, 20.0),
            ]],
        );
        let p = place(&[d], &PlaceOptions::default()).unwrap();
        assert_eq!(p.drawing.layers[0].polylines.len(), 2);
        assert!(p.warnings[0].contains("70 mm of ink"), "{:?}", p.warnings);
        let off = doc("a", 100.0, 50.0, vec![vec![(200.0, 10.0), (300.0, 10.0)]]);
        let err = place(&[off], &PlaceOptions::default()).unwrap_err();
        assert!(err.to_string().contains("entirely off"), "{err}");
    }

    #[test]
    fn several_documents_are_layers_with_pens() {
        let a = doc("a", 100.0, 50.0, vec![vec![(10.0, 10.0), (20.0, 10.0)]]);
        let b = doc("b", 80.0, 80.0, vec![vec![(10.0, 10.0), (20.0, 20.0)]]);
        let opts = PlaceOptions {
            pens: vec![("b".into(), 5)],
            ..PlaceOptions::default()
        };
        let p = place(&[a.clone(), b.clone()], &opts).unwrap();
        assert_eq!((p.drawing.page.width, p.drawing.page.height), (100.0, 80.0));
        let pens: Vec<_> = p
            .drawing
            .layers
            .iter()
            .map(|l| (l.name.as_str(), l.pen.number))
            .collect();
        assert_eq!(pens, vec![("a", 1), ("b", 5)]);
        let bad = PlaceOptions {
            pens: vec![("c".into(), 2)],
            ..PlaceOptions::default()
        };
        let err = place(&[a, b], &bad).unwrap_err().to_string();
        assert!(
            err.contains("no layer 'c'") && err.contains("a, b"),
            "{err}"
        );
    }
}
