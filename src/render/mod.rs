//! The render pipeline: scene → view → screen primitives → hidden-line split → page drawing.
//!
//! ```text
//! Scene ─ rotate ─▶ world ─ View ─▶ view space ─ near clip ─▶ screen (x, y, depth)
//!   faces ─ triangulate ─▶ occluding triangles ─┐
//!   edges ─ select (all / features) ───────────┴─▶ hidden::split_edges ─▶ visible pieces ─▶ Drawing
//! ```

mod edges;

pub use edges::{is_closed_oriented, mesh_edges, select_edges, MeshEdge};

use crate::drawing::{Color, Drawing, PageSetup, Pen, Polyline};
use crate::drawing_scale::{self, ScaleChoice, Units};
use crate::error::{Error, Result};
use crate::geom::{Point2, Point3, Transform2, Transform3};
use crate::hidden::{self, cull, triangulate::triangulate, ScreenEdge, ScreenTriangle, NO_FACE};
use crate::model::Mesh;
use crate::scene::Scene;
use crate::view::{View, ViewPreset};
use rayon::prelude::*;
use std::str::FromStr;

/// What happens to hidden lines.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HiddenMode {
    /// Draw every edge (wire frame).
    None,
    /// Drop hidden pieces (default).
    #[default]
    Remove,
    /// Draw hidden pieces dashed on their own `hidden` layer, as in technical drawings.
    Dashed,
}

impl FromStr for HiddenMode {
    type Err = Error;

    fn from_str(s: &str) -> Result<Self> {
        match s {
            "none" => Ok(HiddenMode::None),
            "remove" => Ok(HiddenMode::Remove),
            "dashed" => Ok(HiddenMode::Dashed),
            _ => Err(Error::invalid(
                "hidden mode",
                format!("'{s}': expected remove, dashed or none"),
            )),
        }
    }
}

/// The view: a named preset fitted to the scene, or an explicit camera and projection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ViewChoice {
    /// A preset fitted to the scene's bounding box.
    Preset(ViewPreset),
    /// An explicit view.
    Custom(View),
}

/// Options of [`render`].
#[derive(Debug, Clone, PartialEq)]
pub struct RenderOptions {
    /// The view (default: isometric).
    pub view: ViewChoice,
    /// Rotations about x, then y, then z, in degrees, applied to the whole scene before viewing
    /// (LISTADO 7's order).
    pub rotate_degrees: [f64; 3],
    /// Page, orientation and margins.
    pub page: PageSetup,
    /// Hidden-line handling.
    pub hidden: HiddenMode,
    /// Cull back faces of closed models (the seed's first test).
    pub cull: bool,
    /// Also draw the lines where faces pierce each other (on the `intersections` layer).
    pub intersections: bool,
    /// `None` (default): fit the picture to the page. Otherwise draw it at this scale (the
    /// largest standard one that fits for [`ScaleChoice::Auto`]), model coordinates read in
    /// these units, centred on the page; too big a picture is an error.
    pub scale: Option<(ScaleChoice, Units)>,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            view: ViewChoice::Preset(ViewPreset::Isometric),
            rotate_degrees: [0.0; 3],
            page: PageSetup::default(),
            hidden: HiddenMode::Remove,
            cull: false,
            intersections: false,
            scale: None,
        }
    }
}

impl RenderOptions {
    /// With a view preset.
    #[must_use]
    pub fn with_preset(mut self, preset: ViewPreset) -> Self {
        self.view = ViewChoice::Preset(preset);
        self
    }

    /// With an explicit view.
    #[must_use]
    pub fn with_view(mut self, view: View) -> Self {
        self.view = ViewChoice::Custom(view);
        self
    }

    /// With a hidden-line mode.
    #[must_use]
    pub fn with_hidden(mut self, hidden: HiddenMode) -> Self {
        self.hidden = hidden;
        self
    }

    /// With rotations about x, y, z (degrees).
    #[must_use]
    pub fn with_rotation(mut self, degrees: [f64; 3]) -> Self {
        self.rotate_degrees = degrees;
        self
    }

    /// With a page.
    #[must_use]
    pub fn with_page(mut self, page: PageSetup) -> Self {
        self.page = page;
        self
    }

    /// With or without the intersection lines of piercing faces.
    #[must_use]
    pub fn with_intersections(mut self, intersections: bool) -> Self {
        self.intersections = intersections;
        self
    }

    /// At a true scale instead of fitted to the page.
    #[must_use]
    pub fn with_scale(mut self, scale: ScaleChoice, units: Units) -> Self {
        self.scale = Some((scale, units));
        self
    }

    /// With back-face culling on or off.
    #[must_use]
    pub fn with_cull(mut self, cull: bool) -> Self {
        self.cull = cull;
        self
    }
}

/// Counts from one render.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RenderStats {
    /// Occluding triangles after near clipping.
    pub triangles: usize,
    /// Drawn edges after near clipping.
    pub edges: usize,
    /// Visible pieces written.
    pub visible_pieces: usize,
    /// Hidden pieces (drawn only in dashed mode).
    pub hidden_pieces: usize,
}

/// A finished render.
#[derive(Debug, Clone, PartialEq)]
pub struct Rendered {
    /// The page drawing.
    pub drawing: Drawing,
    /// What went into it.
    pub stats: RenderStats,
    /// The view used.
    pub view: View,
}

/// Screen-space primitives of a scene, before hiding: what [`render`] feeds the splitter.
#[derive(Debug, Clone, PartialEq)]
pub struct ScreenScene {
    /// Drawn edges.
    pub edges: Vec<ScreenEdge>,
    /// For each edge, the index of its (layer, pen) style in `styles`.
    pub edge_style: Vec<u32>,
    /// For each edge, whether it is known to be hidden without testing (it lies between two
    /// back faces of a closed solid seen from outside).
    pub known_hidden: Vec<bool>,
    /// Occluders.
    pub triangles: Vec<ScreenTriangle>,
    /// Output styles: layer name and pen.
    pub styles: Vec<(String, Pen)>,
    /// The view used.
    pub view: View,
}

/// The whole-scene rotation of `options` (about x, then y, then z) and the view (a preset is
/// fitted to the rotated scene, free lines included).
///
/// # Errors
/// [`Error::Invalid`] for non-finite angles or an invalid view.
pub fn scene_view(scene: &Scene, options: &RenderOptions) -> Result<(Transform3, View)> {
    let [rx, ry, rz] = options.rotate_degrees;
    if !(rx.is_finite() && ry.is_finite() && rz.is_finite()) {
        return Err(Error::invalid("rotation", "angles must be finite"));
    }
    let rotation = Transform3::rotation_x(rx.to_radians())
        .then(Transform3::rotation_y(ry.to_radians()))
        .then(Transform3::rotation_z(rz.to_radians()));
    let view = match options.view {
        ViewChoice::Custom(v) => v,
        ViewChoice::Preset(p) => {
            let mut bounds: Option<(Point3, Point3)> = None;
            for m in &scene.models {
                let t = m.transform.then(rotation);
                for v in &m.mesh.vertices {
                    let w = t.apply(*v);
                    bounds = Some(bounds.map_or((w, w), |(lo, hi)| (lo.min(w), hi.max(w))));
                }
            }
            for w in scene.lines.iter().flat_map(|l| &l.points) {
                let w = rotation.apply(*w);
                bounds = Some(bounds.map_or((w, w), |(lo, hi)| (lo.min(w), hi.max(w))));
            }
            let (lo, hi) = bounds.unwrap_or((Point3::ZERO, Point3::ONE));
            p.view(lo, hi)?
        }
    };
    Ok((rotation, view))
}

/// Projects a scene to screen primitives (rotation, view, culling, triangulation, near clip).
///
/// # Errors
/// [`Error::Invalid`] for non-finite rotations or an invalid view.
pub fn project_scene(scene: &Scene, options: &RenderOptions) -> Result<ScreenScene> {
    let (rotation, view) = scene_view(scene, options)?;
    let meshes: Vec<Mesh> = scene
        .models
        .iter()
        .map(|m| m.mesh.transformed(&m.transform.then(rotation)))
        .collect();
    let lines: Vec<Vec<Point3>> = scene
        .lines
        .iter()
        .map(|l| l.points.iter().map(|p| rotation.apply(*p)).collect())
        .collect();
    let mut out = ScreenScene {
        edges: Vec::new(),
        edge_style: Vec::new(),
        known_hidden: Vec::new(),
        triangles: Vec::new(),
        styles: Vec::new(),
        view,
    };
    let mut face_base = 0u32;
    for (model, mesh) in scene.models.iter().zip(&meshes) {
        let style = style_index(&mut out.styles, &model.layer, &model.pen);
        let front = front_facing(mesh, &view);
        let all_edges = mesh_edges(mesh);
        let cull = options.cull && model.closed;
        // Back faces of a closed, consistently oriented solid seen from outside never hide
        // anything its front faces do not hide already: leave them out of the occluders (and
        // mark the edges between two of them hidden) without changing the result.
        let skip_back = cull
            || (model.closed && model.hides && solid_seen_from_outside(mesh, &all_edges, &view));
        let culled = |f: u32| skip_back && !front[f as usize];
        if model.hides {
            // Chunks of faces in parallel, concatenated in face order: deterministic.
            let chunks: Vec<Vec<ScreenTriangle>> = mesh
                .faces
                .par_chunks(4096)
                .enumerate()
                .map(|(c, faces)| {
                    let mut out = Vec::with_capacity(faces.len() * 2);
                    for (k, face) in faces.iter().enumerate() {
                        let f = (c * 4096 + k) as u32;
                        if !culled(f) {
                            occluders(mesh, face, &view, face_base + f, &mut out);
                        }
                    }
                    out
                })
                .collect();
            out.triangles.extend(chunks.into_iter().flatten());
        }
        for e in select_edges(mesh, all_edges, model.edges, &front) {
            let own = &e.faces[..e.face_count.min(2) as usize];
            let back = e.face_count <= 2 && own.iter().all(|&f| culled(f));
            if back && cull {
                continue;
            }
            let faces = e
                .faces
                .map(|f| if f == NO_FACE { NO_FACE } else { face_base + f });
            push_segment(
                &mut out,
                (mesh.vertices[e.a as usize], mesh.vertices[e.b as usize]),
                faces,
                style,
                back,
            );
        }
        face_base += mesh.faces.len() as u32;
    }
    if options.intersections {
        let tol = hidden::scene_tolerance(&out.edges, &out.triangles);
        let cuts = hidden::intersections::intersection_edges(&out.triangles, &tol);
        if !cuts.is_empty() {
            let pen = scene
                .models
                .first()
                .map_or_else(Pen::default, |m| m.pen.clone());
            let style = style_index(&mut out.styles, "intersections", &pen);
            out.edge_style
                .extend(std::iter::repeat_n(style, cuts.len()));
            out.known_hidden
                .extend(std::iter::repeat_n(false, cuts.len()));
            out.edges.extend(cuts);
        }
    }
    for (line, points) in scene.lines.iter().zip(&lines) {
        let style = style_index(&mut out.styles, &line.layer, &line.pen);
        for w in points.windows(2) {
            push_segment(&mut out, (w[0], w[1]), [NO_FACE; 2], style, false);
        }
    }
    Ok(out)
}

/// The screen triangles of one face: triangulated, clipped at the near plane, projected.
fn occluders(mesh: &Mesh, face: &[u32], view: &View, id: u32, out: &mut Vec<ScreenTriangle>) {
    let pts: Vec<Point3> = face
        .iter()
        .map(|&i| view.to_view(mesh.vertices[i as usize]))
        .collect();
    let all_in_front = pts.iter().all(|p| view.in_front(*p));
    let triangles = if pts.len() == 3 {
        vec![[0, 1, 2]]
    } else {
        triangulate(&pts)
    };
    for tri in triangles {
        let v = tri.map(|k| pts[k]);
        if all_in_front {
            out.push(ScreenTriangle {
                v: v.map(|p| view.view_to_screen(p)),
                face: id,
            });
            continue;
        }
        let clipped = view.clip_view_polygon(&v);
        for k in 1..clipped.len().saturating_sub(1) {
            let s = [clipped[0], clipped[k], clipped[k + 1]].map(|p| view.view_to_screen(p));
            out.push(ScreenTriangle { v: s, face: id });
        }
    }
}

/// For each face of `mesh` (world space), whether it faces the viewer — the seed's back-face
/// test at the face's centroid. Shared by the line renderer and the painter.
pub fn front_facing(mesh: &Mesh, view: &View) -> Vec<bool> {
    mesh.faces
        .par_iter()
        .map_init(Vec::new, |pts, f| {
            pts.clear();
            pts.extend(f.iter().map(|&i| mesh.vertices[i as usize]));
            let centroid = pts.iter().fold(Point3::ZERO, |a, p| a + *p) / pts.len() as f64;
            cull::is_front_facing(pts, mesh.winding, view.toward_viewer(centroid))
        })
        .collect()
}

/// Whether `mesh` bounds a solid — closed, consistently oriented, its declared winding agreeing
/// with its signed volume — and the eye is outside its bounding box.
fn solid_seen_from_outside(mesh: &Mesh, edges: &[MeshEdge], view: &View) -> bool {
    if !is_closed_oriented(edges) {
        return false;
    }
    let Some((lo, hi)) = mesh.bounds() else {
        return false;
    };
    if view.is_perspective() {
        let eye = view.camera.eye();
        let margin = (hi - lo).length() * 1e-6;
        if eye.cmpge(lo - margin).all() && eye.cmple(hi + margin).all() {
            return false;
        }
    }
    // Divergence theorem: Σ (outward normal · centroid) is 3 × (2 × volume) > 0 for a solid whose
    // faces are wound as declared.
    let centre = (lo + hi) * 0.5;
    let volume: f64 = (0..mesh.faces.len())
        .map(|f| {
            let face = &mesh.faces[f];
            let c = face
                .iter()
                .fold(Point3::ZERO, |a, &i| a + mesh.vertices[i as usize])
                / face.len() as f64;
            mesh.face_normal(f).dot(c - centre)
        })
        .sum();
    volume > 0.0
}

/// Projects and near-clips a world segment and appends it (unless nothing is left of it). In
/// perspective the segment is also clipped to the field of view — the square of half-size twice
/// the view distance on the view plane, about 127° across — so that geometry running past the eye
/// does not stretch the picture to infinity.
fn push_segment(
    out: &mut ScreenScene,
    (a, b): (Point3, Point3),
    faces: [u32; 2],
    style: u32,
    known_hidden: bool,
) {
    let view = out.view;
    let Some((va, vb)) = view.clip_view_segment(view.to_view(a), view.to_view(b)) else {
        return;
    };
    let (mut sa, mut sb) = (view.view_to_screen(va), view.view_to_screen(vb));
    if view.is_perspective() {
        let limit = 2.0 * view.camera.distance;
        let Some((t0, t1)) = clip_to_square(sa, sb, limit) else {
            return;
        };
        let d = sb - sa;
        (sa, sb) = (sa + d * t0, sa + d * t1);
    }
    out.edges.push(ScreenEdge {
        a: sa,
        b: sb,
        faces,
    });
    out.edge_style.push(style);
    out.known_hidden.push(known_hidden);
}

/// The parameter range of the screen segment `a → b` inside `|x|, |y| ≤ limit` (Liang–Barsky);
/// depth is affine along a screen segment, so cutting by parameter keeps it exact.
fn clip_to_square(a: Point3, b: Point3, limit: f64) -> Option<(f64, f64)> {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    let d = b - a;
    for (p, q) in [
        (-d.x, a.x + limit),
        (d.x, limit - a.x),
        (-d.y, a.y + limit),
        (d.y, limit - a.y),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 < t1).then_some((t0, t1))
}

fn style_index(styles: &mut Vec<(String, Pen)>, layer: &str, pen: &Pen) -> u32 {
    match styles.iter().position(|(l, p)| l == layer && p == pen) {
        Some(i) => i as u32,
        None => {
            styles.push((layer.to_string(), pen.clone()));
            (styles.len() - 1) as u32
        }
    }
}

fn bounds<'a>(points: impl Iterator<Item = &'a Point3>) -> Option<(Point3, Point3)> {
    points.fold(None, |acc, p| match acc {
        None => Some((*p, *p)),
        Some((lo, hi)) => Some((lo.min(*p), hi.max(*p))),
    })
}

/// Joins the hidden pieces into continuous polylines (and merges pieces that lie on top of each
/// other), so that the dash pattern runs on along a hidden outline instead of restarting on every
/// short piece. Page tolerance 1 µm, the SVG writer's default precision.
fn join_dashed(layer: &mut crate::drawing::Layer) {
    use crate::optimize::{join, merge};
    let segments: Vec<merge::Segment> = layer.polylines.iter().flat_map(|p| p.segments()).collect();
    let merged = merge::merge_collinear(&segments, 1e-3);
    let mut joined = join::join(&merged, 1e-3);
    for line in &mut joined {
        join::simplify(line, 1e-3);
    }
    layer.polylines = joined;
}

/// The pen of the dashed `hidden` layer.
pub fn hidden_pen() -> Pen {
    Pen {
        number: 2,
        color: Color::rgb(120, 120, 120),
        width: 0.18,
    }
}

/// Renders a scene to a page drawing.
///
/// # Errors
/// [`Error::Invalid`] for a bad page, rotation or view.
pub fn render(scene: &Scene, options: &RenderOptions) -> Result<Rendered> {
    render_with_progress(scene, options, &|_, _| {})
}

/// [`render`], reporting the hidden-line split's progress as `progress(done, total)` edges.
///
/// # Errors
/// As [`render`].
pub fn render_with_progress(
    scene: &Scene,
    options: &RenderOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Rendered> {
    options.page.validate()?;
    let screen = project_scene(scene, options)?;
    let map = page_map(&screen, options)?;
    let visible = match options.hidden {
        HiddenMode::None => vec![vec![(0.0, 1.0)]; screen.edges.len()],
        _ => split_screen(&screen, progress),
    };
    Ok(assemble_mapped(&screen, &visible, options, &map))
}

/// The map from screen to page: the fit to `options.page`, or the true scale of
/// `options.scale` centred on the page.
///
/// # Errors
/// [`Error::Invalid`] when the picture does not fit inside the page's margins at the requested
/// scale (naming the largest standard scale that fits), or no standard scale fits.
pub fn page_map(screen: &ScreenScene, options: &RenderOptions) -> Result<Transform2> {
    let extent = bounds(screen.edges.iter().flat_map(|e| [&e.a, &e.b]))
        .map(|(lo, hi)| (lo.truncate(), hi.truncate()));
    page_map_for_extent(extent, options)
}

/// [`page_map`] for a picture whose screen extent is `extent` (`None` when empty).
///
/// # Errors
/// As [`page_map`].
pub fn page_map_for_extent(
    extent: Option<(Point2, Point2)>,
    options: &RenderOptions,
) -> Result<Transform2> {
    let Some((choice, units)) = options.scale else {
        return Ok(extent
            .map(|(lo, hi)| options.page.fit(lo, hi))
            .unwrap_or_default());
    };
    let (w, h) = options.page.dimensions();
    let m = options.page.margin;
    let area = (Point2::new(m, m), Point2::new(w - m, h - m));
    let extent = extent.unwrap_or((Point2::ZERO, Point2::ZERO));
    let scale = match choice {
        ScaleChoice::Fixed(s) => s,
        ScaleChoice::Auto => {
            let size = (extent.1 - extent.0) * units.mm();
            let avail = area.1 - area.0;
            let per = |s: f64, a: f64| if s > 0.0 { a / s } else { f64::INFINITY };
            let max_ratio = per(size.x, avail.x).min(per(size.y, avail.y));
            drawing_scale::largest_standard_fitting(max_ratio).ok_or_else(|| {
                Error::invalid("scale", "no standard scale fits the picture on this page")
            })?
        }
    };
    let name = format!(
        "the {} {} page inside its {} mm margins",
        options.page.size,
        if w > h { "landscape" } else { "portrait" },
        m
    );
    drawing_scale::place_at_scale(extent, scale, scale.mm_per_unit(units), area, &name)
}

/// The visible pieces of every edge of a screen scene (edges known to be hidden get none).
pub fn split_screen(
    screen: &ScreenScene,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Vec<Vec<(f64, f64)>> {
    let tol = hidden::scene_tolerance(&screen.edges, &screen.triangles);
    let open: Vec<ScreenEdge> = screen
        .edges
        .iter()
        .zip(&screen.known_hidden)
        .filter(|(_, &k)| !k)
        .map(|(e, _)| *e)
        .collect();
    let mut pieces =
        hidden::split_edges_with_progress(&open, &screen.triangles, &tol, progress).into_iter();
    screen
        .known_hidden
        .iter()
        .map(|&k| {
            if k {
                Vec::new()
            } else {
                pieces.next().unwrap_or_default()
            }
        })
        .collect()
}

/// Turns visible intervals into a page drawing fitted to `options.page`.
pub fn assemble(
    screen: &ScreenScene,
    visible: &[Vec<(f64, f64)>],
    options: &RenderOptions,
) -> Rendered {
    let fit = bounds(screen.edges.iter().flat_map(|e| [&e.a, &e.b]))
        .map(|(lo, hi)| options.page.fit(lo.truncate(), hi.truncate()))
        .unwrap_or_default();
    assemble_mapped(screen, visible, options, &fit)
}

/// Turns visible intervals into a page drawing, screen points mapped to the page by `fit`.
pub fn assemble_mapped(
    screen: &ScreenScene,
    visible: &[Vec<(f64, f64)>],
    options: &RenderOptions,
    fit: &Transform2,
) -> Rendered {
    let mut drawing = Drawing::for_page(&options.page);
    let mut stats = RenderStats {
        triangles: screen.triangles.len(),
        edges: screen.edges.len(),
        ..Default::default()
    };
    let dashed = options.hidden == HiddenMode::Dashed;
    if dashed {
        drawing
            .layers
            .push(crate::drawing::Layer::new("hidden", hidden_pen()).with_dash(vec![1.5, 1.0]));
    }
    for (layer, pen) in &screen.styles {
        drawing.layer_mut(layer, pen.clone());
    }
    let piece = |e: &ScreenEdge, (s, t): (f64, f64)| {
        let (a, b) = (e.a.truncate(), e.b.truncate());
        Polyline::open(vec![fit.apply(a + (b - a) * s), fit.apply(a + (b - a) * t)])
    };
    for (i, e) in screen.edges.iter().enumerate() {
        let (layer, pen) = &screen.styles[screen.edge_style[i] as usize];
        let target = drawing.layer_mut(layer, pen.clone());
        for &iv in &visible[i] {
            target.polylines.push(piece(e, iv));
            stats.visible_pieces += 1;
        }
        if dashed {
            let len = (e.b - e.a).truncate().length();
            for iv in hidden::hidden_from_visible(&visible[i]) {
                if (iv.1 - iv.0) * len > 0.0 {
                    drawing.layers[0].polylines.push(piece(e, iv));
                    stats.hidden_pieces += 1;
                }
            }
        }
    }
    if dashed {
        join_dashed(&mut drawing.layers[0]);
    }
    Rendered {
        drawing,
        stats,
        view: screen.view,
    }
}
