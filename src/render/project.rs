//! The line front-end of the pipeline: a scene's models and free lines as a [`ScreenScene`] —
//! occluding triangles from every face that hides, drawn edges (all, or feature edges), and the
//! intersection lines of piercing faces when asked for.

use super::screen::{project_view_segment, push_view_face_occluders, ScreenScene};
use super::world::world_models;
use super::{HiddenMode, RenderOptions};
use crate::drawing::Pen;
use crate::error::Result;
use crate::geom::Point3;
use crate::hidden::{self, ScreenEdge, ScreenTriangle, NO_FACE};
use crate::model::Mesh;
use crate::scene::Scene;
use crate::view::View;
use rayon::prelude::*;

/// Faces per parallel chunk when building occluders.
const CHUNK: usize = 4096;

// What became of a drawn edge: drawn, drawn but known hidden (between two back faces), or left
// out.
const SHOWN: u8 = 0;
const BACK: u8 = 1;
const DROPPED: u8 = 2;

/// The place of an edge left out, until it is removed.
const LEFT_OUT: ScreenEdge = ScreenEdge {
    a: Point3::ZERO,
    b: Point3::ZERO,
    faces: [NO_FACE; 2],
};

/// Projects a scene to screen primitives (rotation, view, culling, triangulation, near clip).
///
/// # Errors
/// [`Error::Invalid`](crate::Error::Invalid) for non-finite rotations or an invalid view.
pub fn project_scene(scene: &Scene, options: &RenderOptions) -> Result<ScreenScene> {
    let (rotation, view, models) = world_models(scene, options)?;
    let mut out = ScreenScene::new(view);
    let mut face_base = 0u32;
    for world in &models {
        let (model, mesh) = (world.model, &world.mesh);
        let style = out.style(&model.layer, &model.pen);
        let all_edges = world.all_edges();
        let cull = options.cull && model.closed;
        // Back faces of a closed, consistently oriented solid seen from outside never hide
        // anything its front faces do not hide already: leave them out of the occluders (and
        // mark the edges between two of them hidden) without changing the result. `closed` is
        // what `Model::new` computed (`weld::is_closed`), or what the caller declared, as for
        // culling.
        let skip_back =
            cull || (model.closed && model.hides && solid_seen_from_outside(mesh, &view));
        let culled = |f: u32| skip_back && !world.front[f as usize];
        // A wire frame (`HiddenMode::None`) hides nothing: no occluders to build, unless the
        // intersection lines of piercing faces are asked for.
        let occluders_needed = options.hidden != HiddenMode::None || options.intersections;
        // Every vertex in view space once (a vertex is shared by about six triangles).
        let in_view: Vec<Point3> = mesh
            .vertices()
            .par_iter()
            .map(|&p| view.to_view(p))
            .collect();
        let face_count = mesh.faces().len();
        let face_indices = |f: usize| mesh.faces().get(f).unwrap_or_default();
        // One triangle a face, none culled, none clipped (all triangles, nothing culled, every
        // vertex in front of the near plane): written straight into the list, in parallel.
        let one_each = || {
            !skip_back
                && mesh.faces().indices().len() == 3 * face_count
                && in_view.par_iter().all(|&v| view.in_front(v))
        };
        if model.hides && occluders_needed && one_each() {
            out.triangles
                .par_extend((0..face_count).into_par_iter().map(|f| {
                    let corner =
                        |k: usize| view.view_to_screen(in_view[face_indices(f)[k] as usize]);
                    ScreenTriangle {
                        v: [corner(0), corner(1), corner(2)],
                        face: face_base + f as u32,
                    }
                }));
        } else if model.hides && occluders_needed {
            // Chunks of faces in parallel, concatenated in face order: deterministic.
            let chunks: Vec<Vec<ScreenTriangle>> = (0..face_count.div_ceil(CHUNK))
                .into_par_iter()
                .map_init(Vec::new, |pts, c| {
                    let faces = c * CHUNK..((c + 1) * CHUNK).min(face_count);
                    let mut tris = Vec::with_capacity(faces.len() * 2);
                    for f in faces {
                        if !culled(f as u32) {
                            pts.clear();
                            pts.extend(face_indices(f).iter().map(|&i| in_view[i as usize]));
                            push_view_face_occluders(&view, pts, face_base + f as u32, &mut tris);
                        }
                    }
                    tris
                })
                .collect();
            out.triangles
                .reserve(chunks.iter().map(Vec::len).sum::<usize>());
            for chunk in chunks {
                out.triangles.extend_from_slice(&chunk);
            }
        }
        let drawn = world.drawn_edges(all_edges);
        // In parallel and in order (each thread writes its own part of the list); an edge left
        // out — culled, or clipped away whole — is marked, and removed after.
        let (mut edges, mut kinds) = (Vec::new(), Vec::new());
        drawn
            .par_iter()
            .map(|e| {
                let own = &e.faces[..e.face_count.min(2) as usize];
                let back = e.face_count <= 2 && own.iter().all(|&f| culled(f));
                let faces = e
                    .faces
                    .map(|f| if f == NO_FACE { NO_FACE } else { face_base + f });
                let (a, b) = (in_view[e.a as usize], in_view[e.b as usize]);
                match project_view_segment(&view, a, b, faces) {
                    Some(edge) if !(back && cull) => (edge, if back { BACK } else { SHOWN }),
                    _ => (LEFT_OUT, DROPPED),
                }
            })
            .unzip_into_vecs(&mut edges, &mut kinds);
        drop(drawn);
        if kinds.contains(&DROPPED) {
            let mut kind = kinds.iter().copied();
            edges.retain(|_| kind.next() != Some(DROPPED));
            kinds.retain(|&k| k != DROPPED);
        }
        out.append_edges(edges, style, kinds.iter().map(|&k| k == BACK));
        face_base += mesh.faces().len() as u32;
    }
    if options.intersections {
        let tol = hidden::scene_tolerance(&out.edges, &out.triangles);
        let cuts = hidden::intersections::intersection_edges(&out.triangles, &tol);
        if !cuts.is_empty() {
            let pen = scene
                .models
                .first()
                .map_or_else(Pen::default, |m| m.pen.clone());
            let style = out.style("intersections", &pen);
            for cut in cuts {
                out.push_edge(cut, style, false);
            }
        }
    }
    for line in &scene.lines {
        let style = out.style(&line.layer, &line.pen);
        let points: Vec<Point3> = line.points.iter().map(|p| rotation.apply(*p)).collect();
        for w in points.windows(2) {
            out.push_segment(w[0], w[1], [NO_FACE; 2], style);
        }
    }
    Ok(out)
}

/// Whether the closed `mesh` bounds a solid — its declared winding agreeing with its signed
/// volume — and the eye is outside its bounding box.
fn solid_seen_from_outside(mesh: &Mesh, view: &View) -> bool {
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
    let volume: f64 = (0..mesh.faces().len())
        .map(|f| {
            let face = &mesh.faces()[f];
            let c = face
                .iter()
                .fold(Point3::ZERO, |a, &i| a + mesh.vertices()[i as usize])
                / face.len() as f64;
            mesh.face_normal(f).dot(c - centre)
        })
        .sum();
    volume > 0.0
}
