//! The screen scene: what every front-end (line renderer, `splot`, sheets) hands the hidden-line
//! stage — drawn edges, occluding triangles and stroke text in screen space `(x, y, depth)`,
//! each tagged with its output style.
//!
//! The builders here are the one place where world geometry is projected for line output: a
//! segment is taken to view space, clipped at the near plane, projected, and in perspective
//! clipped to the field of view; an occluding polygon is triangulated, near-clipped and
//! projected. Depth is affine along a screen segment, so cutting by parameter keeps it exact.

use super::styles::{StyleId, Styles};
use crate::drawing::Pen;
use crate::geom::clip::Rect;
use crate::geom::{Point2, Point3};
use crate::hidden::{triangulate::triangulate, ScreenEdge, ScreenTriangle};
use crate::view::View;

/// Stroke text in screen coordinates: never hidden, drawn on its style's layer.
pub type ScreenText = (StyleId, Vec<Vec<Point2>>);

/// Screen-space primitives of a scene, before hiding.
#[derive(Debug, Clone, PartialEq)]
pub struct ScreenScene {
    /// The view everything was projected with.
    pub view: View,
    /// Drawn edges ([`ScreenScene::edges`]); with `edge_style` and `known_hidden` one entry an
    /// edge, kept in step by [`ScreenScene::push_edge`] and [`ScreenScene::append_edges`].
    pub(crate) edges: Vec<ScreenEdge>,
    /// For each edge, its style.
    pub(crate) edge_style: Vec<StyleId>,
    /// For each edge, whether it is known to be hidden without testing (it lies between two
    /// back faces of a closed solid seen from outside).
    pub(crate) known_hidden: Vec<bool>,
    /// Occluders.
    pub triangles: Vec<ScreenTriangle>,
    /// Stroke text (tic labels, keys), placed in screen units.
    pub texts: Vec<ScreenText>,
    /// Output styles.
    pub styles: Styles,
}

impl ScreenScene {
    /// The drawn edges, in order.
    pub fn edges(&self) -> &[ScreenEdge] {
        &self.edges
    }

    /// Each edge's style, one an edge.
    pub fn edge_styles(&self) -> &[StyleId] {
        &self.edge_style
    }

    /// For each edge, whether it is known to be hidden without testing.
    pub fn known_hidden(&self) -> &[bool] {
        &self.known_hidden
    }

    /// An empty scene seen through `view`.
    pub fn new(view: View) -> Self {
        Self {
            view,
            edges: Vec::new(),
            edge_style: Vec::new(),
            known_hidden: Vec::new(),
            triangles: Vec::new(),
            texts: Vec::new(),
            styles: Styles::default(),
        }
    }

    /// The style of `(layer, pen)`.
    pub fn style(&mut self, layer: &str, pen: &Pen) -> StyleId {
        self.styles.index(layer, pen)
    }

    /// Appends a projected edge.
    pub fn push_edge(&mut self, edge: ScreenEdge, style: StyleId, known_hidden: bool) {
        self.edges.push(edge);
        self.edge_style.push(style);
        self.known_hidden.push(known_hidden);
    }

    /// Appends projected edges of one style, with whether each is known to be hidden.
    pub fn append_edges(
        &mut self,
        edges: Vec<ScreenEdge>,
        style: StyleId,
        known_hidden: impl Iterator<Item = bool>,
    ) {
        let n = edges.len();
        if self.edges.is_empty() {
            self.edges = edges;
        } else {
            self.edges.extend(edges);
        }
        self.edge_style.extend(std::iter::repeat_n(style, n));
        self.known_hidden.extend(known_hidden);
        debug_assert_eq!(self.known_hidden.len(), self.edges.len());
    }

    /// Projects the world segment `a → b` (`project_segment`) and appends what is left of it.
    pub fn push_segment(&mut self, a: Point3, b: Point3, faces: [u32; 2], style: StyleId) {
        if let Some(e) = project_segment(&self.view, a, b, faces) {
            self.push_edge(e, style, false);
        }
    }

    /// The screen bounding box of the edges (x, y).
    pub fn edge_bounds(&self) -> Option<(Point2, Point2)> {
        bounds(
            self.edges
                .iter()
                .flat_map(|e| [e.a.truncate(), e.b.truncate()]),
        )
    }

    /// The screen bounding box of the edges and the text.
    pub fn bounds_with_text(&self) -> Option<(Point2, Point2)> {
        let text = self.texts.iter().flat_map(|(_, s)| s.iter().flatten());
        bounds(
            self.edges
                .iter()
                .flat_map(|e| [e.a.truncate(), e.b.truncate()])
                .chain(text.copied()),
        )
    }
}

/// The bounding box of some points.
pub(crate) fn bounds(points: impl Iterator<Item = Point2>) -> Option<(Point2, Point2)> {
    points.fold(None, |acc, p| match acc {
        None => Some((p, p)),
        Some((lo, hi)) => Some((lo.min(p), hi.max(p))),
    })
}

/// The world segment `a → b` in screen space: clipped at the near plane and, in perspective,
/// to the field of view — the square of half-size twice the view distance on the view plane,
/// about 127° across — so that geometry running past the eye does not stretch the picture to
/// infinity. `None` when nothing is left.
pub fn project_segment(view: &View, a: Point3, b: Point3, faces: [u32; 2]) -> Option<ScreenEdge> {
    project_view_segment(view, view.to_view(a), view.to_view(b), faces)
}

/// [`project_segment`] for a segment already in view space.
pub fn project_view_segment(
    view: &View,
    a: Point3,
    b: Point3,
    faces: [u32; 2],
) -> Option<ScreenEdge> {
    let (va, vb) = view.clip_view_segment(a, b)?;
    let (mut sa, mut sb) = (view.view_to_screen(va), view.view_to_screen(vb));
    if view.is_perspective() {
        let limit = 2.0 * view.camera.distance;
        let field = Rect {
            min: Point2::splat(-limit),
            max: Point2::splat(limit),
        };
        let (t0, t1) = field.params(sa.truncate(), sb.truncate())?;
        let d = sb - sa;
        (sa, sb) = (sa + d * t0, sa + d * t1);
    }
    Some(ScreenEdge {
        a: sa,
        b: sb,
        faces,
    })
}

/// Appends the screen triangles of a view-space triangle: clipped at the near plane (a fan of
/// what is left), projected.
pub fn push_view_triangle(view: &View, v: [Point3; 3], face: u32, out: &mut Vec<ScreenTriangle>) {
    if v.iter().all(|p| view.in_front(*p)) {
        // Nothing to clip (always so in parallel projections): no allocation.
        out.push(ScreenTriangle {
            v: v.map(|p| view.view_to_screen(p)),
            face,
        });
        return;
    }
    let c = view.clip_view_polygon(&v);
    for k in 1..c.len().saturating_sub(1) {
        out.push(ScreenTriangle {
            v: [c[0], c[k], c[k + 1]].map(|p| view.view_to_screen(p)),
            face,
        });
    }
}

/// Appends the occluding triangles of a polygon (a face) given in view space: triangulated when
/// it has more than three corners, near-clipped, projected.
pub fn push_view_face_occluders(
    view: &View,
    face: &[Point3],
    id: u32,
    out: &mut Vec<ScreenTriangle>,
) {
    if let [a, b, c] = *face {
        push_view_triangle(view, [a, b, c], id, out);
        return;
    }
    for tri in triangulate(face) {
        push_view_triangle(view, tri.map(|k| face[k]), id, out);
    }
}
