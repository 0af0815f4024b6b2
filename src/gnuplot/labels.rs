//! `with labels`: the text of the last `using` column at each point of a data item (2D:
//! `using X:Y:TEXT`; 3D: `using X:Y:Z:TEXT`), the text a field as written (`3`,
//! `(stringcolumn(3))`) or a value printed with `%g`; on 3D pages centred where the point
//! lands, in the size of gnuplot's svg font, left out outside the box.

use super::data::{read_labels, Column};
use super::plotting::{Item, Source};
use super::session::Session;
use super::words::Cursor;
use crate::drawing::{Color, Drawing, Pen, Polyline};
use crate::error::{Error, Result};
use crate::geom::Point3;
use crate::surface::{IsoLines, Splotted, SurfaceGrid, SurfacePlot};
use crate::text::{Anchor, StrokeFont};

/// Cap height of labels on a 3D page, mm (gnuplot's 12 pt svg font).
const LABEL_MM: f64 = 2.3;

/// A surface that draws nothing and holds `points` for the box's autoscaling: a grid of one
/// row of the points and one undefined row (at least two columns). `None` without points.
///
/// # Errors
/// A point that is not finite.
pub(super) fn label_holder(points: &[Point3]) -> Result<Option<SurfacePlot>> {
    if points.is_empty() {
        return Ok(None);
    }
    let nu = points.len().max(2);
    let mut nodes: Vec<Option<Point3>> = points.iter().map(|p| Some(*p)).collect();
    nodes.resize(2 * nu, None);
    let grid = SurfaceGrid::new(nu, 2, nodes)?;
    Ok(Some(
        SurfacePlot::new(grid)
            .with_lines(IsoLines::None)
            .with_hides(false)
            .with_contours(false),
    ))
}

/// The labels of a 3D page: each text centred where its point lands, left out when the point
/// is outside the box's ranges.
///
/// # Errors
/// A text the stroke font cannot lay out.
pub(super) fn draw_labels_3d(
    drawing: &mut Drawing,
    plot: &Splotted,
    labels: &[(Point3, String)],
) -> Result<()> {
    if labels.is_empty() {
        return Ok(());
    }
    let (lo, hi) = (plot.map.lo, plot.map.hi);
    let within = |v: f64, a: f64, b: f64| v >= a.min(b) && v <= a.max(b);
    let font = StrokeFont::roman_simplex();
    let mut strokes = Vec::new();
    for (p, text) in labels {
        if !(within(p.x, lo.x, hi.x) && within(p.y, lo.y, hi.y) && within(p.z, lo.z, hi.z)) {
            continue;
        }
        if let Some(at) = plot.to_page(*p) {
            strokes.extend(font.layout(text, LABEL_MM, at, Anchor::CENTRE, 0.0)?);
        }
    }
    let pen = Pen {
        number: 1,
        color: Color::BLACK,
        width: 0.25,
    };
    drawing
        .layer_mut("point labels", pen)
        .polylines
        .extend(strokes.into_iter().map(Polyline::open));
    Ok(())
}

impl Session {
    /// The points (`dims` coordinates, 2 or 3; z is 0 in 2D) and texts of a `with labels`
    /// item.
    pub(super) fn label_points(
        &mut self,
        c: &Cursor<'_>,
        item: &Item,
        dims: usize,
    ) -> Result<(Vec<Point3>, Vec<String>)> {
        let Source::Data {
            file,
            using,
            index,
            every,
            ..
        } = &item.source
        else {
            return Err(c
                .error_at(item.at, "with labels is for data files (using X:Y:TEXT)")
                .into());
        };
        let Some(mut cols) = using.clone().filter(|u| u.len() > dims) else {
            let want = if dims == 2 { "X:Y:TEXT" } else { "X:Y:Z:TEXT" };
            return Err(c
                .error_at(item.at, format!("with labels needs using {want}"))
                .into());
        };
        let text_field = match cols.last() {
            Some(Column::Field(n)) => {
                let n = *n;
                cols.pop();
                Some(n)
            }
            _ => None,
        };
        let rows = read_labels(file, *index, every, &cols, text_field)
            .map_err(|e| Error::from(c.error_at(item.at, e.to_string())))?;
        let (points, texts) = rows
            .into_iter()
            .map(|(v, text)| {
                let z = if dims == 3 { v[2] } else { 0.0 };
                (Point3::new(v[0], v[1], z), text)
            })
            .unzip();
        Ok((points, texts))
    }
}
