//! Filled output by the painter's algorithm (ALGORITMO DEL PINTOR), done so that it is right.
//!
//! Faces become [`Fill`]s painted far to near, each with the outline of its own edges, so every
//! fill covers whatever it hides — outlines included. The seed's LISTADO 7 orders faces by mean
//! depth ([`PaintOrder::MeanDepth`], kept to reproduce it); that order is wrong when a long face's
//! mean is nearer than that of a small face standing on its far end, and no single order exists
//! for cyclic overlap or for faces that pierce each other. The default, [`PaintOrder::Bsp`],
//! builds a BSP tree of the faces in screen space (`bsp`) — where every view, perspective
//! included, is a parallel view along +depth — splitting faces by planes where needed, and
//! paints it back to front.
//!
//! Pipeline per face (world space → screen):
//!
//! 1. back faces of closed models are dropped when [`RenderOptions::cull`] is set;
//! 2. the colour: the model's fill colour, or with a [`Lighting`] the seed's flat shading from
//!    the world-space face normal and centroid (see [`shade`]);
//! 3. a non-planar face is triangulated (its diagonals are not outlined); the face is clipped to
//!    the near plane (the cut side is not outlined) and projected;
//! 4. depth is rescaled to the extent of x, y (an affine change, so planes stay planes and the
//!    order is kept) so one tolerance serves every axis;
//! 5. ordering; then each fragment is written as a fill. A fragment whose sides are all
//!    original is one `Fill` with `outline: true`; a split one is a `Fill` without outline
//!    followed by its runs of original sides, each as a zero-area `Fill` (the run traced there
//!    and back) with `outline: true` — in painter's order, so a later fill covers them too
//!    (a layer's polylines would be drawn after all its fills).
//!
//! Fills go to the model's layer with its pen. When fills of different layers interleave in
//! painter's order, a layer name appears again as a new [`Layer`] after the other (the drawing's
//! layers are painted in order, so this is what keeps the order right); a scene whose models
//! share a layer yields one layer. A model's [`opacity`](crate::scene::Model::opacity) below 1
//! lets what lies behind show through; a model that `hides` nothing is drawn as outlines only
//! (opacity 0). Free 3D polylines of the scene are not drawn here.

pub(crate) mod bsp;
pub(crate) mod polygon;
pub mod shade;

use crate::drawing::{Color, Drawing, Fill, Layer};
use crate::error::{Error, Result};
use crate::geom::{Point2, Point3, Vector3};
use crate::hidden::triangulate::triangulate;
use crate::render::{world_models, RenderOptions, Styles, WorldModel};
use crate::scene::{EdgeSelection, Scene};
use crate::view::View;
use polygon::{ScreenPolygon, Side, SplitPlane};
use shade::Lighting;
use std::collections::HashSet;

/// How faces are ordered for painting.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PaintOrder {
    /// BSP tree in screen space, with splitting: always right (default).
    #[default]
    Bsp,
    /// The seed's LISTADO 7: by mean vertex depth, farthest first; no splitting. Wrong for some
    /// arrangements; kept to reproduce the listing and to compare.
    MeanDepth,
}

/// What one filled render did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct PainterStats {
    /// Faces of the scene.
    pub faces: usize,
    /// Faces culled as back faces.
    pub culled: usize,
    /// Polygons after triangulating non-planar faces and near clipping.
    pub polygons: usize,
    /// Splits made by the BSP tree.
    pub splits: usize,
    /// Fragments painted.
    pub fragments: usize,
}

/// A finished filled render.
#[derive(Debug, Clone, PartialEq)]
pub struct Painted {
    /// The page drawing.
    pub drawing: Drawing,
    /// The view used.
    pub view: View,
    /// Counts.
    pub stats: PainterStats,
}

/// Renders the scene's faces filled, in BSP painter's order (see the module docs). With
/// `lighting`, faces are flat-shaded by the seed's model; without it they take their model's
/// fill colour.
///
/// # Errors
/// [`Error::Invalid`] for a bad page, rotation, view, model opacity or lighting.
pub fn render_filled(
    scene: &Scene,
    options: &RenderOptions,
    lighting: Option<&Lighting>,
) -> Result<Painted> {
    render_filled_ordered(scene, options, lighting, PaintOrder::Bsp)
}

/// As [`render_filled`], with a chosen [`PaintOrder`].
///
/// # Errors
/// As [`render_filled`].
pub fn render_filled_ordered(
    scene: &Scene,
    options: &RenderOptions,
    lighting: Option<&Lighting>,
    order: PaintOrder,
) -> Result<Painted> {
    options.page.validate()?;
    if let Some(l) = lighting {
        l.validate()?;
    }
    let (_, view, models) = world_models(scene, options)?;
    let mut styles = Styles::default();
    let mut faces: Vec<FaceStyle> = Vec::new();
    let mut polygons: Vec<ScreenPolygon> = Vec::new();
    let mut stats = PainterStats::default();
    for world in &models {
        let (model, mesh, front) = (world.model, &world.mesh, &world.front);
        if !(model.opacity.is_finite() && (0.0..=1.0).contains(&model.opacity)) {
            return Err(Error::invalid(
                "opacity",
                format!("model '{}': {}: expected 0 to 1", model.name, model.opacity),
            ));
        }
        let style = styles.index(&model.layer, &model.pen);
        let opacity = if model.hides { model.opacity } else { 0.0 };
        let drawn = drawn_sides(world);
        for (f, face) in mesh.faces().iter().enumerate() {
            stats.faces += 1;
            let pts: Vec<Point3> = face.iter().map(|&i| mesh.vertices()[i as usize]).collect();
            let centroid = pts.iter().fold(Point3::ZERO, |a, p| a + *p) / pts.len() as f64;
            let toward = view.toward_viewer(centroid);
            if options.cull && model.closed && !front[f] {
                stats.culled += 1;
                continue;
            }
            let color = match lighting {
                Some(l) => l.shade(mesh.face_normal(f), centroid, toward, model.fill),
                None => model.fill,
            };
            let id = faces.len() as u32;
            faces.push(FaceStyle {
                style,
                color,
                opacity,
            });
            let sides: Vec<bool> = match &drawn {
                None => vec![true; face.len()],
                Some((canonical, set)) => (0..face.len())
                    .map(|k| {
                        let (a, b) = (
                            canonical[face[k] as usize],
                            canonical[face[(k + 1) % face.len()] as usize],
                        );
                        set.contains(&(a.min(b), a.max(b)))
                    })
                    .collect(),
            };
            for piece in planar_pieces(&pts, &sides, id) {
                if let Some(p) = project(&view, piece) {
                    polygons.push(p);
                }
            }
        }
    }
    stats.polygons = polygons.len();
    let eps = normalise_depth(&mut polygons);
    let ordered = match order {
        PaintOrder::Bsp => {
            let tree = bsp::BspTree::build(polygons, eps);
            stats.splits = tree.splits();
            tree.back_to_front()
        }
        PaintOrder::MeanDepth => {
            let mean = |p: &ScreenPolygon| {
                p.points.iter().map(|q| q.z).sum::<f64>() / p.points.len() as f64
            };
            let mut keyed: Vec<(f64, ScreenPolygon)> =
                polygons.into_iter().map(|p| (mean(&p), p)).collect();
            keyed.sort_by(|a, b| b.0.total_cmp(&a.0));
            keyed.into_iter().map(|(_, p)| p).collect()
        }
    };
    stats.fragments = ordered.len();
    let drawing = assemble(&ordered, &faces, &styles, options)?;
    Ok(Painted {
        drawing,
        view,
        stats,
    })
}

/// Colour, opacity and style of one painted face.
struct FaceStyle {
    style: u32,
    color: Color,
    opacity: f64,
}

/// The face as planar polygons (world space): itself, or its triangles when it is not planar.
///
/// `outlined[k]` tells whether side `k` (from vertex `k` to `k + 1`) is a drawn edge.
fn planar_pieces(pts: &[Point3], outlined: &[bool], face: u32) -> Vec<ScreenPolygon> {
    let mut whole = ScreenPolygon::new(pts.to_vec(), face);
    whole.original = outlined.to_vec();
    let Some(plane) = whole.plane() else {
        return vec![whole]; // no area: a line, drawn as such
    };
    let diameter = pts
        .iter()
        .map(|p| (*p - pts[0]).length())
        .fold(0.0, f64::max);
    if pts.iter().all(|p| plane.eval(*p).abs() <= 1e-9 * diameter) {
        return vec![whole];
    }
    let n = pts.len();
    triangulate(pts)
        .into_iter()
        .map(|t| ScreenPolygon {
            points: t.iter().map(|&k| pts[k]).collect(),
            // Side (i, j) is a polygon edge when j follows i in the face.
            original: (0..3)
                .map(|s| t[(s + 1) % 3] == (t[s] + 1) % n && outlined[t[s]])
                .collect(),
            face,
        })
        .collect()
}

/// Each vertex's canonical index, and the drawn edges as canonical vertex pairs.
type DrawnSides = (Vec<u32>, HashSet<(u32, u32)>);

/// For a model that draws only feature edges: each vertex's canonical index and the set of drawn
/// edges (canonical vertex pairs), so that a triangulated smooth mesh is outlined along its
/// creases, boundaries and silhouettes only, as in line output. `None` when every edge is drawn.
fn drawn_sides(world: &WorldModel<'_>) -> Option<DrawnSides> {
    if world.model.edges == EdgeSelection::All {
        return None;
    }
    let set = world
        .drawn_edges(world.all_edges())
        .into_iter()
        .map(|e| (e.a, e.b))
        .collect();
    Some((world.mesh.canonical_vertices(), set))
}

/// World polygon → clipped to the near plane → screen polygon.
fn project(view: &View, mut poly: ScreenPolygon) -> Option<ScreenPolygon> {
    for p in &mut poly.points {
        *p = view.to_view(*p);
    }
    if view.is_perspective() {
        let limit = view.camera.distance - view.near();
        let near = SplitPlane {
            normal: Vector3::Z,
            offset: limit,
        };
        poly = match poly.classify(&near, 0.0) {
            Side::Back => poly,
            Side::Split(_, kept) => kept,
            Side::Front | Side::Coplanar => return None,
        };
    }
    for p in &mut poly.points {
        *p = view.view_to_screen(*p);
    }
    Some(poly)
}

/// Rescales depth to the x, y extent (affine, order kept) and returns the plane tolerance.
fn normalise_depth(polygons: &mut [ScreenPolygon]) -> f64 {
    let (mut lo, mut hi) = (
        Point3::splat(f64::INFINITY),
        Point3::splat(f64::NEG_INFINITY),
    );
    for p in polygons.iter().flat_map(|p| &p.points) {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    if lo.x > hi.x {
        return 0.0;
    }
    let extent = (hi.x - lo.x).max(hi.y - lo.y);
    let range = hi.z - lo.z;
    if extent > 0.0 && range > 0.0 && range.is_finite() {
        let scale = extent / range;
        for p in polygons.iter_mut().flat_map(|p| p.points.iter_mut()) {
            p.z = (p.z - lo.z) * scale;
        }
    }
    1e-9 * extent.max(range.min(extent)).max(f64::MIN_POSITIVE)
}

/// The fragments, in painting order, as fills on the models' layers.
fn assemble(
    ordered: &[ScreenPolygon],
    faces: &[FaceStyle],
    styles: &Styles,
    options: &RenderOptions,
) -> Result<Drawing> {
    let mut drawing = Drawing::for_page(&options.page);
    let mut lo = Point2::splat(f64::INFINITY);
    let mut hi = Point2::splat(f64::NEG_INFINITY);
    for p in ordered.iter().flat_map(|p| &p.points) {
        lo = lo.min(p.truncate());
        hi = hi.max(p.truncate());
    }
    if lo.x > hi.x {
        return Ok(drawing);
    }
    let fit = crate::render::page_map_for_extent(Some((lo, hi)), options)?;
    let mut current: Option<u32> = None;
    for poly in ordered {
        let face = &faces[poly.face as usize];
        if current != Some(face.style) {
            let (name, pen) = styles.get(face.style);
            drawing.layers.push(Layer::new(name, pen.clone()));
            current = Some(face.style);
        }
        let Some(layer) = drawing.layers.last_mut() else {
            continue;
        };
        let points: Vec<Point2> = poly
            .points
            .iter()
            .map(|p| fit.apply(p.truncate()))
            .collect();
        let whole = poly.is_whole();
        layer.fills.push(Fill {
            points: points.clone(),
            color: face.color,
            opacity: face.opacity,
            outline: whole,
        });
        if !whole {
            for (start, len) in original_runs(&poly.original) {
                let n = points.len();
                let chain: Vec<Point2> = (0..=len).map(|k| points[(start + k) % n]).collect();
                // There and back: no area, so only the stroke shows.
                let mut trace = chain.clone();
                trace.extend(chain.iter().rev().skip(1).take(len.saturating_sub(1)));
                layer.fills.push(Fill {
                    points: trace,
                    color: face.color,
                    opacity: 1.0,
                    outline: true,
                });
            }
        }
    }
    Ok(drawing)
}

/// Maximal cyclic runs of `true` in `flags` as `(first side, number of sides)`; none when every
/// side is original (the caller outlines the whole polygon) or none is.
fn original_runs(flags: &[bool]) -> Vec<(usize, usize)> {
    let n = flags.len();
    let Some(start) = (0..n).find(|&k| flags[k] && !flags[(k + n - 1) % n]) else {
        return Vec::new();
    };
    let mut runs = Vec::new();
    let mut k = start;
    let mut seen = 0;
    while seen < n {
        if flags[k % n] {
            let first = k % n;
            let mut len = 0;
            while seen < n && flags[k % n] {
                len += 1;
                k += 1;
                seen += 1;
            }
            runs.push((first, len));
        } else {
            k += 1;
            seen += 1;
        }
    }
    runs
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_of_original_sides() {
        assert_eq!(original_runs(&[true, true, true]), vec![]);
        assert_eq!(original_runs(&[false, false]), vec![]);
        assert_eq!(
            original_runs(&[true, false, true, true, false]),
            vec![(0, 1), (2, 2)]
        );
        // A run wrapping around the end.
        assert_eq!(original_runs(&[true, false, false, true]), vec![(3, 2)]);
    }

    #[test]
    fn a_non_planar_quad_becomes_two_triangles_without_outlined_diagonal() {
        let quad = [
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(1.0, 1.0, 0.5),
            Point3::new(0.0, 1.0, 0.0),
        ];
        let pieces = planar_pieces(&quad, &[true; 4], 3);
        assert_eq!(pieces.len(), 2);
        let outlined: usize = pieces
            .iter()
            .map(|p| p.original.iter().filter(|&&o| o).count())
            .sum();
        assert_eq!(outlined, 4, "the four edges, not the diagonal");
        let flat = [quad[0], quad[1], Point3::new(1.0, 1.0, 0.0), quad[3]];
        assert_eq!(planar_pieces(&flat, &[true; 4], 0).len(), 1);
    }
}
