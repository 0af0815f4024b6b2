//! SVG read back through the `usvg` reader of `trazo plotter` ([`crate::input::svg`]).
//!
//! Each layer of the document (Inkscape layers, else one) becomes a plot layer with pens 1, 2, …
//! in order; its stroked paths (and with [`ReadOptions::outline_fills`] the outlines of
//! fill-only shapes) are drawn in document order, the pen travelling from the page's
//! bottom-left corner. Coordinates are flipped into the page frame (y up) and are `f64` from
//! there on; fill-only shapes, text without a font, images and ignored clip paths are counted in
//! the plot's notes.
//!
//! # Resolution
//! usvg parses numbers and transforms into 32-bit floats (24-bit mantissa): a coordinate of
//! magnitude `m` is known only to `m · 2⁻²⁴` (half a unit in the last place), 0.006 mm at
//! 100 m. The reader takes the largest magnitude of the numbers usvg held for the drawn paths
//! ([`crate::input::SvgDocument::largest_coordinate_mm`]: raw coordinates times the transform's
//! scale plus its translation, so a path far from the origin brought back by a transform
//! counts) and, when the spacing of floats there (at most `m · 2⁻²³`) exceeds
//! [`ReadOptions::resolution`], adds a note with the figure: every point may be off by that
//! much, and a detail finer than it may vanish. Recentring cannot help: the path data itself is
//! stored in 32-bit floats before any transform applies.

use super::{Builder, Plot, PlotLayer, ReadOptions};
use crate::error::Result;
use crate::geom::Point2;
use crate::input::{read_svg, FillMode, LayerMode, SvgReadOptions};
use std::path::Path;

/// Reads SVG text into a plot; `source` names it in errors.
///
/// # Errors
/// As [`read_svg`]: malformed XML with its line and column, a document `usvg` cannot use.
pub fn read_svg_plot(text: &str, source: &Path, options: &ReadOptions) -> Result<Plot> {
    let doc = read_svg(
        text,
        source,
        &SvgReadOptions {
            tolerance: options.tolerance,
            fill: if options.outline_fills {
                FillMode::Outline
            } else {
                FillMode::Skip
            },
            layers: LayerMode::Auto,
            system_fonts: true,
            // The 64 MiB of `trazo plotter`: usvg's tree takes many times the text's size.
            ..SvgReadOptions::default()
        },
    )?;
    let mut plot = Plot {
        page: Some((doc.width, doc.height)),
        ..Plot::default()
    };
    let flip = |p: Point2| Point2::new(p.x, doc.height - p.y);
    let mut builder = Builder::new(Point2::ZERO);
    for (index, layer) in doc.layers.iter().enumerate() {
        plot.layers.push(PlotLayer {
            name: layer.name.clone(),
            pen: index as u32 + 1,
            color: layer.color,
        });
        for line in &layer.polylines {
            let mut flipped = line.clone();
            flipped.points.iter_mut().for_each(|p| *p = flip(*p));
            builder.polyline(index, &flipped);
        }
    }
    plot.runs = builder.finish();
    let largest = doc.largest_coordinate_mm;
    let ulp = largest * f64::powi(2.0, -23);
    if ulp > options.resolution {
        plot.notes.push(format!(
            "coordinates reach {largest:.0} mm from the SVG's origin, where usvg's 32-bit floats \
             resolve only about {ulp:.4} mm: every point may be off by up to that much"
        ));
    }
    let r = &doc.report;
    let mut note = |count: usize, what: &str| {
        if count > 0 {
            plot.notes.push(format!("{count} {what}"));
        }
    };
    note(
        r.fill_only_skipped,
        "filled shape(s) without a stroke not drawn",
    );
    note(r.texts_without_font, "text element(s) not drawn: no font");
    note(r.images, "raster image(s) not drawn");
    note(r.clips_ignored, "clip path(s) or mask(s) not applied");
    Ok(plot)
}
