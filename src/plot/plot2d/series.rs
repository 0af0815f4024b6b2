//! One curve of a [`Plot2d`] drawn: its runs on the page, their lines and marks (error bars,
//! arrows, impulses by style) and its key sample, for [`Plot2d::build`].

use super::{Curve, CurveStyle, Plot2d, Series};
use crate::drawing::{Drawing, Polyline};
use crate::error::Result;
use crate::geom::clip::clip_polyline;
use crate::geom::Point2;
use crate::plot::frame::{Frame, KeyEntry};
use crate::plot::marks::{arrow_head, mark};
use crate::plot::pens::{linetype_color, PenBook};

/// Where [`Plot2d::draw_series`] puts what it draws: the drawing (one layer per curve, and
/// one for a dashed curve's marks), the text strokes and the pens of the custom colours.
pub(super) struct SeriesOut<'a> {
    pub drawing: &'a mut Drawing,
    pub text: &'a mut Vec<Vec<Point2>>,
    pub pens: &'a mut PenBook,
}

impl Plot2d {
    /// Draws curve `i` (`s`) on its own layer, `curve N: title`: its runs, then its key
    /// sample (`entry`) when it has one. Marks are drawn solid: on the curve's layer, or on
    /// one of their own beside a dashed curve's.
    pub(super) fn draw_series(
        &self,
        i: usize,
        s: &Series,
        frame: &Frame,
        entry: Option<&KeyEntry>,
        out: &mut SeriesOut,
    ) -> Result<()> {
        let runs = self.series_runs(s, frame, out.text)?;
        let color = s.color.unwrap_or_else(|| linetype_color(i + 1));
        let pen = out.pens.pen(color, 0.35 * s.width);
        let kind = s.point_type.unwrap_or(i + 1);
        let name = format!("curve {}: {}", i + 1, s.title);
        let layer = out.drawing.layer_mut(&name, pen.clone());
        layer.dash.clone_from(&s.dash);
        let mark_size = if s.style == CurveStyle::Dots {
            0.3
        } else {
            self.mark_size.unwrap_or(0.45 * self.style.font_size) * s.point_size
        };
        let look = Look { s, kind, mark_size };
        let mut marks: Vec<Polyline> = Vec::new();
        for run in &runs {
            self.draw_run(&look, run, frame, &mut layer.polylines, &mut marks);
        }
        let entry = entry.filter(|(label, _)| {
            // A labels plot's key entry is its title alone.
            let labels = matches!(s.curve, Curve::Labels(_));
            if labels {
                out.text.extend(label.iter().cloned());
            }
            !labels
        });
        if let Some((label, line)) = entry {
            self.draw_key_sample(&look, line, &mut layer.polylines, &mut marks);
            out.text.extend(label.iter().cloned());
        }
        if s.dash.is_empty() {
            layer.polylines.extend(marks);
        } else if !marks.is_empty() {
            out.drawing
                .layer_mut(&format!("{name} points"), pen)
                .polylines
                .extend(marks);
        }
        Ok(())
    }

    /// The curve's runs on the page: data runs broken at points a log axis cannot show, a
    /// function traced or sampled on its grid; a labels plot puts its labels (inside the
    /// frame) into `text` and has no runs.
    fn series_runs(
        &self,
        s: &Series,
        frame: &Frame,
        text: &mut Vec<Vec<Point2>>,
    ) -> Result<Vec<Vec<Point2>>> {
        let to_page = |d: Point2| frame.to_page(d);
        let (t0, t1) = self.parameter_range(s);
        Ok(match &s.curve {
            Curve::Data(runs) => runs
                .iter()
                .flat_map(|r| {
                    // A point a log axis cannot show breaks the run, as gnuplot's
                    // undefined points do.
                    r.split(|p| !self.on_axes(*p).is_finite())
                        .filter(|piece| !piece.is_empty())
                        .map(|piece| piece.iter().map(|&p| to_page(p)).collect())
                })
                .collect(),
            Curve::Labels(labels) => {
                let font = crate::text::StrokeFont::roman_simplex();
                for (at, label) in labels {
                    let at = to_page(*at);
                    if frame.rect.contains(at) {
                        let anchor = crate::text::Anchor::CENTRE;
                        let size = self.style.font_size;
                        text.extend(font.layout(label, size, at, anchor, 0.0)?);
                    }
                }
                Vec::new()
            }
            _ if s.style == CurveStyle::Lines => {
                self.sampler
                    .trace(&|t| self.at(s, t), t0, t1, &to_page, &frame.rect)?
            }
            _ => self.grid_runs(s, t0, t1, &to_page)?,
        })
    }

    /// One run as the curve's style draws it, clipped to the frame: its line, its marks (into
    /// `marks`), its error bar, arrow or impulses (into `lines`).
    fn draw_run(
        &self,
        look: &Look,
        run: &[Point2],
        frame: &Frame,
        lines: &mut Vec<Polyline>,
        marks: &mut Vec<Polyline>,
    ) {
        let (s, kind, mark_size) = (look.s, look.kind, look.mark_size);
        if s.style.has_lines() {
            let pieces = clip_polyline(run, &frame.rect);
            lines.extend(pieces.into_iter().map(Polyline::open));
        }
        if s.style.has_marks() {
            for &p in run.iter().filter(|p| frame.rect.contains(**p)) {
                marks.extend(mark(kind, p, mark_size).into_iter().map(Polyline::open));
            }
        }
        if let CurveStyle::ErrorBars { .. } = s.style {
            self.draw_error_bar(run, kind, mark_size, &frame.rect, lines);
        }
        if let (CurveStyle::Vectors, [tail, tip]) = (s.style, run) {
            self.draw_arrow(*tail, *tip, &frame.rect, lines);
        }
        if s.style == CurveStyle::Impulses {
            let base = frame.to_page(Point2::new(0.0, 0.0)).y;
            for &p in run {
                let foot = Point2::new(p.x, base);
                if let Some((a, b)) = crate::geom::clip::clip_segment(foot, p, &frame.rect) {
                    lines.push(Polyline::open(vec![a, b]));
                }
            }
        }
    }

    /// The curve's sample on its key entry's `line`, as its style draws it: the line (an error
    /// bar's with a tic across each end and the mark, a vector's with its head) and the mark
    /// at its middle (into `marks`).
    fn draw_key_sample(
        &self,
        look: &Look,
        line: &[Point2],
        lines: &mut Vec<Polyline>,
        marks: &mut Vec<Polyline>,
    ) {
        let (s, kind, mark_size) = (look.s, look.kind, look.mark_size);
        if s.style.has_lines() || s.style == CurveStyle::Impulses {
            lines.push(Polyline::open(line.to_vec()));
        }
        let (left, right) = (line[0], line[line.len() - 1]);
        if let CurveStyle::ErrorBars { .. } = s.style {
            // gnuplot's sample: a line with a tic across each end, and the mark.
            let tic = Point2::new(0.0, 0.5 * self.style.tic_length);
            lines.extend(
                [left, right]
                    .map(|p| Polyline::open(vec![p - tic, p + tic]))
                    .into_iter()
                    .chain(std::iter::once(Polyline::open(line.to_vec()))),
            );
            let mid = (left + right) * 0.5;
            lines.extend(mark(kind, mid, mark_size).into_iter().map(Polyline::open));
        }
        if s.style == CurveStyle::Vectors {
            lines.push(Polyline::open(line.to_vec()));
            lines.extend(arrow_head(left, right, self.style.tic_length).map(Polyline::open));
        }
        if s.style.has_marks() {
            let mid = (line[0] + line[line.len() - 1]) * 0.5;
            marks.extend(mark(kind, mid, mark_size).into_iter().map(Polyline::open));
        }
    }
}

/// How a curve's points are marked: the curve, its mark type and mark size (mm).
struct Look<'a> {
    s: &'a Series,
    kind: usize,
    mark_size: f64,
}
