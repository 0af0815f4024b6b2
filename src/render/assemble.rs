//! The last two steps of the pipeline: the hidden-line split of a [`ScreenScene`], and the walk
//! from visible intervals to a page [`Drawing`].

use super::screen::ScreenScene;
use super::RenderStats;
use crate::drawing::{join, merge, Drawing, Layer, Polyline};
use crate::geom::{Point2, Transform2};
use crate::hidden::{self, Intervals};
use std::borrow::Cow;

/// The visible pieces of every edge of a screen scene as parameter intervals (edges known to be
/// hidden get none), in edge order.
pub fn split_screen(screen: &ScreenScene, progress: &(dyn Fn(usize, usize) + Sync)) -> Intervals {
    split(screen, Cow::Borrowed(&screen.triangles), progress)
}

/// [`split_screen`] that frees the occluding triangles once the splitter has its own copy of
/// them (`screen.triangles` is left empty): for a caller that needs only the edges afterwards.
pub(crate) fn split_screen_freeing_triangles(
    screen: &mut ScreenScene,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Intervals {
    let triangles = std::mem::take(&mut screen.triangles);
    split(screen, Cow::Owned(triangles), progress)
}

/// The split of `screen`'s edges by `triangles` (its own, borrowed or taken).
fn split(
    screen: &ScreenScene,
    triangles: Cow<[hidden::ScreenTriangle]>,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Intervals {
    let tol = hidden::scene_tolerance(&screen.edges, &triangles);
    hidden::split_edges_except(
        &screen.edges,
        &screen.known_hidden,
        triangles,
        &tol,
        progress,
    )
}

/// Which parameter intervals of each edge of a screen scene are visible.
#[derive(Debug, Clone, PartialEq)]
pub enum Visibility {
    /// Every edge whole: a wire frame (nothing is allocated per edge).
    Whole,
    /// Edge `i` is visible on `intervals.of(i)` (from [`split_screen`]).
    Split(Intervals),
}

impl Visibility {
    /// The visible intervals of edge `edge`.
    pub fn of(&self, edge: usize) -> &[(f64, f64)] {
        match self {
            Visibility::Whole => &[(0.0, 1.0)],
            Visibility::Split(intervals) => intervals.of(edge),
        }
    }
}

impl From<Intervals> for Visibility {
    fn from(intervals: Intervals) -> Self {
        Visibility::Split(intervals)
    }
}

/// How visible intervals become page polylines.
#[derive(Debug, Clone, PartialEq)]
pub struct Assembly {
    /// Screen to page.
    pub fit: Transform2,
    /// The layer that receives the hidden pieces (dashed in technical drawings); `None` drops
    /// them. It is the drawing's first layer.
    pub hidden_layer: Option<Layer>,
    /// Join a piece to the previous one of the same style when it starts where that one ended
    /// (an iso line of a surface becomes one polyline); otherwise every piece is its own line.
    pub join_runs: bool,
    /// Leave out the layers that received nothing.
    pub drop_empty_layers: bool,
}

impl Assembly {
    /// Every piece its own polyline, hidden pieces dropped, empty layers kept.
    pub fn new(fit: Transform2) -> Self {
        Self {
            fit,
            hidden_layer: None,
            join_runs: false,
            drop_empty_layers: false,
        }
    }
}

/// Turns the visible intervals of `screen`'s edges, and its text, into the layers of `drawing`
/// (an empty drawing of the right page), in style order.
pub fn assemble(
    screen: &ScreenScene,
    visible: &Visibility,
    mut drawing: Drawing,
    how: &Assembly,
) -> (Drawing, RenderStats) {
    let mut stats = RenderStats {
        triangles: screen.triangles.len(),
        edges: screen.edges.len(),
        ..Default::default()
    };
    let fit = &how.fit;
    let hidden = how.hidden_layer.is_some();
    if let Some(layer) = &how.hidden_layer {
        drawing.layers.push(layer.clone());
    }
    // Each style's layer, found once (styles of one name share a layer).
    let layer_of: Vec<usize> = screen
        .styles
        .iter()
        .map(|(layer, pen)| drawing.layer_index(layer, pen))
        .collect();
    if !how.join_runs {
        // Every visible piece is a polyline: room for all of them at once.
        let mut pieces = vec![0usize; drawing.layers.len()];
        for (i, &style) in screen.edge_style.iter().enumerate() {
            pieces[layer_of[style as usize]] += visible.of(i).len();
        }
        for (layer, n) in drawing.layers.iter_mut().zip(pieces) {
            layer.polylines.reserve(n);
        }
    }
    let mut last_end: Vec<Option<Point2>> = vec![None; screen.styles.len()];
    for (i, e) in screen.edges.iter().enumerate() {
        let style = screen.edge_style[i];
        let (a, b) = (e.a.truncate(), e.b.truncate());
        let at = |s: f64| fit.apply(a + (b - a) * s);
        let target = &mut drawing.layers[layer_of[style as usize]];
        for &(s, t) in visible.of(i) {
            let (p, q) = (at(s), at(t));
            stats.visible_pieces += 1;
            let end = &mut last_end[style as usize];
            match target.polylines.last_mut() {
                Some(line) if how.join_runs && *end == Some(p) => line.points.push(q),
                _ => target.polylines.push(Polyline::open(vec![p, q])),
            }
            *end = Some(q);
        }
        if hidden {
            let len = (b - a).length();
            for (s, t) in hidden::hidden_from_visible(visible.of(i)) {
                if (t - s) * len > 0.0 {
                    drawing.layers[0]
                        .polylines
                        .push(Polyline::open(vec![at(s), at(t)]));
                    stats.hidden_pieces += 1;
                }
            }
        }
    }
    for (style, strokes) in &screen.texts {
        let (layer, pen) = screen.styles.get(*style);
        let target = drawing.layer_mut(layer, pen.clone());
        for s in strokes {
            target
                .polylines
                .push(Polyline::open(s.iter().map(|p| fit.apply(*p)).collect()));
        }
    }
    if hidden {
        join_hidden(&mut drawing.layers[0]);
    }
    if how.drop_empty_layers {
        drawing.layers.retain(|l| !l.is_empty());
    }
    (drawing, stats)
}

/// Joins the hidden pieces into continuous polylines (and merges pieces that lie on top of each
/// other), so that the dash pattern runs on along a hidden outline instead of restarting on every
/// short piece. Page tolerance 1 µm, the SVG writer's default precision.
///
/// The pieces are made canonical first — ends snapped to 1 nm (a corner reached along two edges
/// can differ in its last bits, which would change which pieces the join picks), each running
/// from its lower end, sorted — so the chains do not depend on the order in which the model
/// lists its faces, edges or vertices.
fn join_hidden(layer: &mut Layer) {
    let snap = |p: Point2| Point2::new(snap_nm(p.x), snap_nm(p.y));
    let mut segments: Vec<merge::Segment> = layer
        .polylines
        .iter()
        .flat_map(|p| p.segments())
        .map(|(a, b)| (snap(a), snap(b)))
        .map(|(a, b)| {
            if point_order(b, a).is_lt() {
                (b, a)
            } else {
                (a, b)
            }
        })
        .collect();
    segments.sort_by(|s, t| point_order(s.0, t.0).then(point_order(s.1, t.1)));
    let merged = merge::merge_collinear(&segments, 1e-3);
    let mut joined = join::join(&merged, 1e-3);
    for line in &mut joined {
        join::simplify(line, 1e-3);
    }
    layer.polylines = joined;
}

/// `v` mm rounded to whole nanometres (`-0` made `0`).
fn snap_nm(v: f64) -> f64 {
    (v * 1e6).round() / 1e6 + 0.0
}

/// Points by x, then y (a total order; the drawing's coordinates are finite).
fn point_order(p: Point2, q: Point2) -> std::cmp::Ordering {
    p.x.total_cmp(&q.x).then(p.y.total_cmp(&q.y))
}
