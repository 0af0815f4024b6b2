//! gnuplot's plot styles on a 3D page (`splot … with points|dots|linespoints|impulses`): the
//! stroke marks at a surface's nodes and the impulses from z = 0 to each node, and the key
//! samples of each style.

use super::{SurfacePlot, NO_FACE};
use crate::geom::clip::{clip_segment, ClipBox};
use crate::geom::{Point2, Point3, Transform2};
use crate::hidden::ScreenEdge;
use crate::plot::{mark, CurveStyle};
use crate::render::{ScreenScene, Visibility};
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

/// A mark waiting for the hidden-line pass (hidden3d): drawn whole when its probe (edge
/// `probe`, a speck at its node) comes out visible, left out whole when it is hidden, as
/// gnuplot's hidden3d draws a point or not by its vertex alone.
pub(super) struct HiddenMark {
    pub probe: usize,
    pub style: u32,
    pub strokes: Vec<Vec<Point2>>,
}

/// The marks (the surface's point type) at the defined nodes of `s` inside the z range `clip`, on the
/// screen: laid out in page millimetres through `to_page` when it is known. With `hidden`
/// (hidden3d) each mark is returned with a probe edge at its node instead, to be drawn when
/// the probe is visible.
#[allow(clippy::too_many_arguments)]
pub(super) fn add_marks(
    screen: &mut ScreenScene,
    s: &SurfacePlot,
    map: &BoxMap,
    clip: Option<ClipBox<Point3>>,
    to_page: Option<Transform2>,
    tic: f64,
    style: u32,
    hidden: bool,
) -> Vec<HiddenMark> {
    let view = screen.view;
    let kind = s.point_type.unwrap_or(s.item);
    let (nu, nv) = s.grid.size();
    let z_in = |p: &Point3| match &clip {
        Some(slab) => slab.contains(*p),
        None => true,
    };
    // Marks are laid out in page millimetres and brought back to the screen: the map both
    // ways and the size, once.
    let to_page = to_page.map(|m| {
        (
            m,
            m.inverse().unwrap_or(Transform2::IDENTITY),
            mark_size(s, tic),
        )
    });
    let mut strokes = Vec::new();
    let mut pending = Vec::new();
    for j in 0..nv {
        for i in 0..nu {
            let Some(p) = s.grid.point(i, j).filter(z_in) else {
                continue;
            };
            let Some(at) = view.project(map.apply(p)) else {
                continue;
            };
            let at = at.truncate();
            let one: Vec<Vec<Point2>> = match &to_page {
                Some((m, back, size)) => mark(kind, m.apply(at), *size)
                    .into_iter()
                    .map(|stroke| stroke.into_iter().map(|q| back.apply(q)).collect())
                    .collect(),
                None => mark(kind, at, SCREEN_MARK),
            };
            if !hidden {
                strokes.extend(one);
                continue;
            }
            // The probe: a speck of the screen at the node, lifted toward the viewer off the
            // cells the node is a corner of (gnuplot tests a vertex against the polygons it
            // is not a vertex of).
            let a = view.view_to_screen(view.to_view(map.apply(p))) - Point3::new(0.0, 0.0, LIFT);
            let probe = screen.edges.len();
            let edge = ScreenEdge {
                a,
                b: a + Point3::new(PROBE, 0.0, 0.0),
                faces: [NO_FACE; 2],
            };
            screen.push_edge(edge, style, false);
            pending.push(HiddenMark {
                probe,
                style,
                strokes: one,
            });
        }
    }
    if !strokes.is_empty() {
        screen.texts.push((style, strokes));
    }
    pending
}

/// The length of a mark's probe in screen units (the box is about 2 across).
const PROBE: f64 = 1e-5;

/// How far a probe is lifted toward the viewer, in screen depth (the box is about 2 deep).
const LIFT: f64 = 1e-3;

/// The marks of `pending` whose probes `visible` keeps, onto the screen's strokes; the probes
/// themselves are then left out of the drawing.
pub(super) fn place_hidden_marks(
    screen: &mut ScreenScene,
    pending: Vec<HiddenMark>,
    visible: &mut Visibility,
) {
    let Visibility::Split(intervals) = visible else {
        return;
    };
    for m in pending {
        let seen = intervals
            .of(m.probe)
            .iter()
            .any(|(a, b)| *a <= 0.5 && 0.5 <= *b);
        intervals.clear(m.probe);
        if seen {
            screen.texts.push((m.style, m.strokes));
        }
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
