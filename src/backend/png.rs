//! PNG preview backend: the drawing rasterised with the seed's DDA and written with the `png` crate.
//!
//! Page millimetres become pixels at [`PngOptions::dpi`] (or to fit [`PngOptions::width_px`]);
//! the frame buffer keeps the drawing's y-up orientation (see [`raster`](super::raster)) and the
//! rows are turned over only when encoded. Layers are drawn in order; within a layer each fill
//! (scanline, non-zero rule as in SVG, its opacity blended over what is below; then its outline
//! with the layer's pen when `outline` is set), then the polylines. Strokes:
//!
//! - a pen narrower than 1.5 px (including 0) draws one-pixel lines with [`dda_line`], after
//!   clipping each segment to the frame so the DDA's step count stays bounded;
//! - a wider pen draws each segment as a filled rectangle of the pen's width plus a disc at every
//!   vertex (the disc traced by [`dda_arc`] and filled): round caps and joins, as the SVG
//!   backend's `stroke-linecap="round"`. The pen radius is capped at the image's width + height;
//! - a dashed layer cuts its paths with [`dash_polyline`] first; a pattern whose period is below
//!   half a pixel draws solid.
//!
//! No antialiasing: the preview shows exactly which pixels a pen covers. The PNG holds no
//! timestamp or text chunk, only the image and its resolution (`pHYs`): same drawing, same bytes.

use super::raster::{dash_polyline, dda_arc, dda_line, fill_polygon, FillRule, FrameBuffer};
use crate::drawing::{Color, Drawing, Layer};
use crate::error::{Error, Result};
use crate::geom::clip::{clip_segment, Rect};
use crate::geom::Point2;
use std::f64::consts::TAU;
use std::io::Write;

/// Options of the PNG preview.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct PngOptions {
    /// Resolution in dots per inch. Default 96. Ignored when `width_px` is set.
    pub dpi: f64,
    /// Image width in pixels, the resolution following from the page width. Default `None`.
    pub width_px: Option<u32>,
    /// Colour under everything. Default white.
    pub background: Color,
    /// Largest image allowed, in pixels; a larger one is an error rather than an
    /// out-of-memory. Default 100 000 000 (an A4 page at about 1,200 dpi).
    pub max_pixels: u64,
}

impl Default for PngOptions {
    fn default() -> Self {
        Self {
            dpi: 96.0,
            width_px: None,
            background: Color::WHITE,
            max_pixels: 100_000_000,
        }
    }
}

impl PngOptions {
    /// With another resolution.
    #[must_use]
    pub fn with_dpi(mut self, dpi: f64) -> Self {
        self.dpi = dpi;
        self
    }

    /// With a fixed image width in pixels.
    #[must_use]
    pub fn with_width_px(mut self, width: u32) -> Self {
        self.width_px = Some(width);
        self
    }

    /// With another background.
    #[must_use]
    pub fn with_background(mut self, color: Color) -> Self {
        self.background = color;
        self
    }

    /// With another pixel limit.
    #[must_use]
    pub fn with_max_pixels(mut self, max: u64) -> Self {
        self.max_pixels = max;
        self
    }

    /// Pixels per millimetre and image size for a page of `w × h` mm.
    fn size(&self, w: f64, h: f64) -> Result<(f64, u32, u32)> {
        let (scale, wpx) = match self.width_px {
            Some(0) => return Err(Error::invalid("PNG width", "0 pixels: expected at least 1")),
            Some(px) => (f64::from(px) / w, f64::from(px)),
            None => {
                if !(self.dpi.is_finite() && self.dpi > 0.0) {
                    return Err(Error::invalid(
                        "dpi",
                        format!("{}: expected a positive finite number", self.dpi),
                    ));
                }
                let s = self.dpi / 25.4;
                (s, (w * s - 1e-6).ceil().max(1.0))
            }
        };
        let hpx = (h * scale - 1e-6).ceil().max(1.0);
        let limit = self.max_pixels.min(u64::from(u32::MAX)) as f64;
        let pixels = wpx * hpx;
        if pixels.is_nan() || pixels > limit {
            return Err(Error::invalid(
                "PNG size",
                format!(
                    "{wpx} × {hpx} pixels exceeds the limit of {} pixels; lower the dpi or width",
                    self.max_pixels
                ),
            ));
        }
        Ok((scale, wpx as u32, hpx as u32))
    }
}

/// Rasterises `drawing` into a frame buffer (see the module docs for how).
///
/// # Errors
/// [`Error::Invalid`] for a drawing with non-finite numbers, a bad resolution or width, or an
/// image over [`PngOptions::max_pixels`].
pub fn rasterise(drawing: &Drawing, options: &PngOptions) -> Result<FrameBuffer> {
    drawing.validate()?;
    let (scale, w, h) = options.size(drawing.page.width, drawing.page.height)?;
    let mut fb = FrameBuffer::new(w, h, options.background)?;
    for layer in drawing.layers.iter().filter(|l| !l.is_empty()) {
        let pen = Pen::new(layer, scale, &fb);
        for fill in &layer.fills {
            let pts: Vec<Point2> = fill.points.iter().map(|p| *p * scale).collect();
            fill_polygon(
                &mut fb,
                &[&pts],
                FillRule::NonZero,
                fill.color,
                fill.opacity,
            );
            if fill.outline && pts.len() >= 2 {
                pen.stroke(&mut fb, &pts, true);
            }
        }
        for line in layer.polylines.iter().filter(|l| l.points.len() >= 2) {
            let pts: Vec<Point2> = line.points.iter().map(|p| *p * scale).collect();
            pen.stroke(&mut fb, &pts, line.closed);
        }
    }
    Ok(fb)
}

/// Writes `drawing` as a PNG image.
///
/// # Errors
/// As [`rasterise`]; [`Error::Write`] when `out` fails.
pub fn write_png(drawing: &Drawing, options: &PngOptions, out: impl Write) -> Result<()> {
    let fb = rasterise(drawing, options)?;
    let (scale, _, _) = options.size(drawing.page.width, drawing.page.height)?;
    encode(&fb, scale, out)
}

/// Encodes `fb` as an 8-bit RGB PNG with a resolution of `px_per_mm`.
///
/// # Errors
/// [`Error::Write`] when `out` fails.
pub fn encode(fb: &FrameBuffer, px_per_mm: f64, out: impl Write) -> Result<()> {
    let mut encoder = ::png::Encoder::new(out, fb.width(), fb.height());
    encoder.set_color(::png::ColorType::Rgb);
    encoder.set_depth(::png::BitDepth::Eight);
    let ppm = (px_per_mm * 1000.0).round();
    if ppm >= 1.0 && ppm <= f64::from(u32::MAX) {
        encoder.set_pixel_dims(Some(::png::PixelDimensions {
            xppu: ppm as u32,
            yppu: ppm as u32,
            unit: ::png::Unit::Meter,
        }));
    }
    let mut writer = encoder.write_header().map_err(png_error)?;
    writer
        .write_image_data(&fb.rgb_top_down())
        .map_err(png_error)?;
    writer.finish().map_err(png_error)
}

fn png_error(e: ::png::EncodingError) -> Error {
    match e {
        ::png::EncodingError::IoError(io) => Error::Write(io),
        other => Error::invalid("PNG", other.to_string()),
    }
}

/// A layer's pen in pixels.
struct Pen {
    color: Color,
    radius: f64,
    dash: Vec<f64>,
    /// The pen tip traced by the DDA arc generator about the origin; empty for a thin pen.
    tip: Vec<Point2>,
}

impl Pen {
    fn new(layer: &Layer, scale: f64, fb: &FrameBuffer) -> Self {
        let cap = f64::from(fb.width()) + f64::from(fb.height());
        let radius = (layer.pen.width * scale / 2.0).clamp(0.0, cap);
        let tip = if radius >= 0.75 {
            dda_arc(Point2::ZERO, radius, 0.0, TAU)
        } else {
            Vec::new()
        };
        let dash: Vec<f64> = layer.dash.iter().map(|d| d * scale).collect();
        let period: f64 = dash.iter().sum();
        Self {
            color: layer.pen.color,
            radius,
            dash: if period >= 0.5 { dash } else { Vec::new() },
            tip,
        }
    }

    fn stroke(&self, fb: &mut FrameBuffer, pts: &[Point2], closed: bool) {
        for piece in dash_polyline(pts, closed, &self.dash) {
            if self.tip.is_empty() {
                self.thin(fb, &piece);
            } else {
                self.wide(fb, &piece);
            }
        }
    }

    fn thin(&self, fb: &mut FrameBuffer, piece: &[Point2]) {
        let (w, h) = (f64::from(fb.width()), f64::from(fb.height()));
        // Two pixels beyond the frame, so that lines along its border keep their pixels.
        let raster = Rect {
            min: Point2::splat(-2.0),
            max: Point2::new(w + 2.0, h + 2.0),
        };
        for seg in piece.windows(2) {
            if let Some((a, b)) = clip_segment(seg[0], seg[1], &raster) {
                dda_line(a.x - 0.5, a.y - 0.5, b.x - 0.5, b.y - 0.5, |i, j| {
                    fb.set(i, j, self.color);
                });
            }
        }
    }

    fn wide(&self, fb: &mut FrameBuffer, piece: &[Point2]) {
        let r = self.radius;
        let (w, h) = (f64::from(fb.width()), f64::from(fb.height()));
        let visible =
            |lo: Point2, hi: Point2| hi.x >= -r && hi.y >= -r && lo.x <= w + r && lo.y <= h + r;
        for seg in piece.windows(2) {
            let (a, b) = (seg[0], seg[1]);
            let d = b - a;
            let len = d.length();
            if len > 0.0 && visible(a.min(b), a.max(b)) {
                let n = Point2::new(-d.y, d.x) * (r / len);
                let quad = [a + n, b + n, b - n, a - n];
                fill_polygon(fb, &[&quad], FillRule::NonZero, self.color, 1.0);
            }
        }
        for &c in piece {
            if visible(c, c) {
                let disc: Vec<Point2> = self.tip.iter().map(|p| *p + c).collect();
                fill_polygon(fb, &[&disc], FillRule::NonZero, self.color, 1.0);
            }
        }
    }
}

/// Liang–Barsky clipping of segment `a–b` to the box `[x0, x1] × [y0, y1]`.
#[cfg(test)]
mod tests {
    use super::*;
    use crate::drawing::{Fill, Pen, Polyline};

    fn ink(fb: &FrameBuffer, bg: Color) -> usize {
        (0..fb.height() as i64)
            .flat_map(|j| (0..fb.width() as i64).map(move |i| (i, j)))
            .filter(|&(i, j)| fb.pixel(i, j) != Some(bg))
            .count()
    }

    fn hairline(d: &mut Drawing, name: &str, dash: Vec<f64>, pts: Vec<Point2>) {
        let pen = Pen {
            width: 0.0,
            ..Pen::default()
        };
        let layer = d.layer_mut(name, pen);
        layer.dash = dash;
        layer.polylines.push(Polyline::open(pts));
    }

    #[test]
    fn page_size_in_pixels_and_limit() {
        let o = PngOptions::default();
        // 100 mm at 96 dpi = 377.95… → 378 pixels; 25.4 mm → exactly 96.
        assert_eq!(o.size(100.0, 25.4).unwrap().1, 378);
        assert_eq!(o.size(100.0, 25.4).unwrap().2, 96);
        let fixed = PngOptions::default().with_width_px(500);
        let (scale, w, h) = fixed.size(200.0, 100.0).unwrap();
        assert_eq!((scale, w, h), (2.5, 500, 250));
        let err = PngOptions::default()
            .with_dpi(2400.0)
            .with_max_pixels(1_000_000)
            .size(210.0, 297.0)
            .unwrap_err()
            .to_string();
        assert!(err.contains("exceeds the limit"), "{err}");
        assert!(PngOptions::default()
            .with_dpi(f64::NAN)
            .size(1.0, 1.0)
            .is_err());
        assert!(PngOptions::default().with_dpi(0.0).size(1.0, 1.0).is_err());
        assert!(PngOptions {
            width_px: Some(0),
            ..PngOptions::default()
        }
        .size(1.0, 1.0)
        .is_err());
        // A huge page is refused before any allocation.
        let d = Drawing::new(1e6, 1e6);
        assert!(rasterise(&d, &PngOptions::default()).is_err());
    }

    #[test]
    fn y_up_page_becomes_top_down_rows() {
        // A 10 × 10 mm page at 25.4 px/mm… use 2.54 mm per pixel: 10 dpi → 4 × 4 pixels.
        let mut d = Drawing::new(10.16, 10.16);
        hairline(
            &mut d,
            "a",
            vec![],
            vec![Point2::new(1.0, 1.0), Point2::new(1.2, 1.2)],
        );
        let fb = rasterise(&d, &PngOptions::default().with_dpi(10.0)).unwrap();
        assert_eq!((fb.width(), fb.height()), (4, 4));
        assert_eq!(
            fb.pixel(0, 0),
            Some(Color::BLACK),
            "bottom-left of the page"
        );
        assert_eq!(ink(&fb, Color::WHITE), 1);
        let rows = fb.rgb_top_down();
        assert_eq!(
            &rows[3 * 12..3 * 12 + 3],
            &[0, 0, 0],
            "last PNG row, first column"
        );
    }

    #[test]
    fn dashes_leave_gaps_and_wide_pens_cover_their_width() {
        let line = vec![Point2::new(5.0, 10.0), Point2::new(95.0, 10.0)];
        let mut solid = Drawing::new(100.0, 20.0);
        hairline(&mut solid, "s", vec![], line.clone());
        let mut dashed = Drawing::new(100.0, 20.0);
        hairline(&mut dashed, "d", vec![3.0, 3.0], line.clone());
        let o = PngOptions::default().with_dpi(254.0); // 10 px/mm
        let s = ink(&rasterise(&solid, &o).unwrap(), Color::WHITE);
        let q = ink(&rasterise(&dashed, &o).unwrap(), Color::WHITE);
        assert!((899..=902).contains(&s), "a 90 mm line at 10 px/mm: {s}");
        assert!(
            (q as f64 - s as f64 / 2.0).abs() < 20.0,
            "half of it dashed: {q}"
        );
        // A 1 mm pen: a 10 px wide band with round ends, about 900 × 10 + π·5² pixels.
        let mut wide = Drawing::new(100.0, 20.0);
        let layer = wide.layer_mut(
            "w",
            Pen {
                width: 1.0,
                ..Pen::default()
            },
        );
        layer.polylines.push(Polyline::open(line));
        let fb = rasterise(&wide, &o).unwrap();
        let n = ink(&fb, Color::WHITE) as f64;
        let expect = 900.0 * 10.0 + std::f64::consts::PI * 25.0;
        assert!((n - expect).abs() / expect < 0.01, "{n} vs {expect}");
        assert_eq!(fb.pixel(500, 104), Some(Color::BLACK));
        assert_eq!(fb.pixel(500, 94), Some(Color::WHITE));
    }

    #[test]
    fn fills_blend_and_output_is_deterministic() {
        let mut d = Drawing::new(40.0, 40.0);
        let layer = d.layer_mut("f", Pen::default());
        let sq = |x: f64| {
            vec![
                Point2::new(x, 5.0),
                Point2::new(x + 20.0, 5.0),
                Point2::new(x + 20.0, 25.0),
                Point2::new(x, 25.0),
            ]
        };
        layer.fills.push(Fill {
            points: sq(5.0),
            color: Color::rgb(255, 0, 0),
            opacity: 1.0,
            outline: false,
        });
        layer.fills.push(Fill {
            points: sq(15.0),
            color: Color::rgb(0, 0, 255),
            opacity: 0.5,
            outline: true,
        });
        let o = PngOptions::default();
        let fb = rasterise(&d, &o).unwrap();
        let px = |x: f64, y: f64| fb.pixel((x * 96.0 / 25.4) as i64, (y * 96.0 / 25.4) as i64);
        assert_eq!(px(10.0, 15.0), Some(Color::rgb(255, 0, 0)));
        assert_eq!(
            px(20.0, 15.0),
            Some(Color::rgb(128, 0, 128)),
            "blue at ½ over red"
        );
        assert_eq!(
            px(30.0, 15.0),
            Some(Color::rgb(128, 128, 255)),
            "blue at ½ over white"
        );
        assert_eq!(
            px(35.0, 15.0),
            Some(Color::BLACK),
            "the outline on the right side"
        );
        let mut a = Vec::new();
        let mut b = Vec::new();
        write_png(&d, &o, &mut a).unwrap();
        write_png(&d, &o, &mut b).unwrap();
        assert_eq!(a, b);
        assert_eq!(&a[..8], b"\x89PNG\r\n\x1a\n");
        assert!(!a.windows(4).any(|w| w == b"tIME" || w == b"tEXt"));
        let mut bad = d.clone();
        bad.layers[0].fills[0].points[0].x = f64::NAN;
        assert!(write_png(&bad, &o, Vec::new()).is_err());
    }

    #[test]
    fn clipping_keeps_far_segments_cheap_and_correct() {
        let mut d = Drawing::new(10.0, 10.0);
        hairline(
            &mut d,
            "far",
            vec![],
            vec![Point2::new(-1e12, 5.0), Point2::new(1e12, 5.0)],
        );
        let fb = rasterise(&d, &PngOptions::default()).unwrap();
        assert_eq!(ink(&fb, Color::WHITE), fb.width() as usize, "one full row");
    }
}
