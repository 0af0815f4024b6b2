//! gnuplot's plot styles on a 3D page (`splot … with points|dots|linespoints|impulses`): the
//! stroke marks at a surface's nodes and the impulses from z = 0 to each node, and the key
//! samples of each style.

use super::{SurfacePlot, NO_FACE};
use crate::geom::clip::{clip_segment, ClipBox};
use crate::geom::{Point2, Point3, Transform2};
use crate::plot::{mark, CurveStyle};
use crate::render::ScreenScene;
use crate::surface::axes::BoxMap;

/// A mark's size on a page placed as gnuplot's: its `h_tic` across times the surface's
/// point size (the svg terminal draws point type 1 `pointsize × h_tic / 2` out from the
/// point), and a dot's.
pub(super) fn mark_size(s: &SurfacePlot, tic: f64) -> f64 {
    if s.style == CurveStyle::Dots {
        0.1
    } else {
        tic * s.point_size
    }
}

/// Mark size in screen units when the page map is not known yet (the plot fitted to the page).
const SCREEN_MARK: f64 = 0.03;

/// What a key entry shows beside its title.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum KeySample {
    /// A short line (lines, impulses).
    Line,
    /// A mark of this point type and size (mm), with a line under it for linespoints.
    Mark { kind: usize, size: f64, line: bool },
    /// Nothing: the surface is not drawn (`unset surface`), its title stays.
    None,
}

impl KeySample {
    /// The sample of surface `s`, the `number`-th item (its point type), on a page with tics
    /// `tic` mm long.
    pub(super) fn of(s: &SurfacePlot, number: usize, tic: f64) -> Self {
        let drawn = s.lines != super::IsoLines::None || !s.style.has_lines();
        match s.style {
            _ if !drawn => KeySample::None,
            CurveStyle::Points | CurveStyle::Dots | CurveStyle::LinesPoints => KeySample::Mark {
                kind: number,
                size: mark_size(s, tic),
                line: s.style == CurveStyle::LinesPoints,
            },
            _ => KeySample::Line,
        }
    }

    /// The strokes of the sample on the line `from`–`to` (page mm).
    pub(super) fn strokes(self, from: Point2, to: Point2) -> Vec<Vec<Point2>> {
        match self {
            KeySample::Line => vec![vec![from, to]],
            KeySample::Mark { kind, size, line } => {
                let mut out = mark(kind, (from + to) * 0.5, size);
                if line {
                    out.push(vec![from, to]);
                }
                out
            }
            KeySample::None => Vec::new(),
        }
    }
}

/// The marks (the surface's point type) at the defined nodes of `s` inside the z range `clip`, on the
/// screen: laid out in page millimetres through `to_page` when it is known.
pub(super) fn add_marks(
    screen: &mut ScreenScene,
    s: &SurfacePlot,
    map: &BoxMap,
    clip: Option<ClipBox<Point3>>,
    to_page: Option<Transform2>,
    tic: f64,
    style: u32,
) {
    let view = screen.view;
    let kind = s.point_type.unwrap_or(s.item);
    let (nu, nv) = s.grid.size();
    let z_in = |p: &Point3| match &clip {
        Some(slab) => slab.contains(*p),
        None => true,
    };
    let mut strokes = Vec::new();
    for j in 0..nv {
        for i in 0..nu {
            let Some(p) = s.grid.point(i, j).filter(z_in) else {
                continue;
            };
            let Some(at) = view.project(map.apply(p)) else {
                continue;
            };
            let at = at.truncate();
            match &to_page {
                Some(m) => {
                    let back = m.inverse().unwrap_or(Transform2::IDENTITY);
                    let size = mark_size(s, tic);
                    strokes.extend(
                        mark(kind, m.apply(at), size)
                            .into_iter()
                            .map(|stroke| stroke.into_iter().map(|q| back.apply(q)).collect()),
                    );
                }
                None => strokes.extend(mark(kind, at, SCREEN_MARK)),
            }
        }
    }
    if !strokes.is_empty() {
        screen.texts.push((style, strokes));
    }
}

/// gnuplot's impulses: from z = 0 (held inside the z range) to every defined node of `s`, as
/// segments hidden like any line.
pub(super) fn add_impulses(
    screen: &mut ScreenScene,
    s: &SurfacePlot,
    map: &BoxMap,
    clip: Option<ClipBox<Point3>>,
    style: u32,
) {
    let (lo, hi) = (map.lo.z.min(map.hi.z), map.lo.z.max(map.hi.z));
    let foot = 0f64.clamp(lo, hi);
    let (nu, nv) = s.grid.size();
    for j in 0..nv {
        for i in 0..nu {
            let Some(p) = s.grid.point(i, j) else {
                continue;
            };
            let base = Point3::new(p.x, p.y, foot);
            let seg = match &clip {
                Some(slab) => clip_segment(base, p, slab),
                None => Some((base, p)),
            };
            if let Some((a, b)) = seg {
                screen.push_segment(map.apply(a), map.apply(b), [NO_FACE; 2], style);
            }
        }
    }
}
