//! World space: the scene's rotation, the view fitted to it, and each model's mesh in world
//! coordinates with the facing of its faces — computed once and shared by the line renderer and
//! the painter.

use super::edges::{mesh_edges, select_edges, MeshEdge};
use super::{RenderOptions, ViewChoice};
use crate::error::{Error, Result};
use crate::geom::{Point3, Transform3};
use crate::hidden::cull;
use crate::model::Mesh;
use crate::scene::{Model, Scene};
use crate::view::View;
use rayon::prelude::*;
use std::borrow::Cow;

/// A model placed in the world: its mesh after its own transform and the scene rotation, and
/// which of its faces face the viewer.
pub struct WorldModel<'a> {
    /// The model (style, flags).
    pub model: &'a Model,
    /// Its mesh in world coordinates (the model's own when nothing moves it).
    pub mesh: Cow<'a, Mesh>,
    /// For each face, whether it faces the viewer.
    pub front: Vec<bool>,
}

impl WorldModel<'_> {
    /// Every polygon edge of the mesh with its faces.
    pub fn all_edges(&self) -> Vec<MeshEdge> {
        mesh_edges(&self.mesh)
    }

    /// The edges the model draws (all, or its feature edges), from `all` (see [`Self::all_edges`]).
    pub fn drawn_edges(&self, all: Vec<MeshEdge>) -> Vec<MeshEdge> {
        select_edges(&self.mesh, all, self.model.edges, &self.front)
    }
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
            let mut add = |w: Point3| {
                bounds = Some(bounds.map_or((w, w), |(lo, hi)| (lo.min(w), hi.max(w))));
            };
            for m in &scene.models {
                let t = m.transform.then(rotation);
                m.mesh.vertices().iter().for_each(|v| add(t.apply(*v)));
            }
            for w in scene.lines.iter().flat_map(|l| &l.points) {
                add(rotation.apply(*w));
            }
            let (lo, hi) = bounds.unwrap_or((Point3::ZERO, Point3::ONE));
            p.view(lo, hi)?
        }
    };
    Ok((rotation, view))
}

/// The scene's models in world space, seen through the view of [`scene_view`].
///
/// # Errors
/// As [`scene_view`].
pub fn world_models<'a>(
    scene: &'a Scene,
    options: &RenderOptions,
) -> Result<(Transform3, View, Vec<WorldModel<'a>>)> {
    let (rotation, view) = scene_view(scene, options)?;
    let models = scene
        .models
        .iter()
        .map(|model| {
            let to_world = model.transform.then(rotation);
            // The identity leaves every coordinate as it is, but for a −0, which it turns into
            // +0: the mesh is borrowed only when it has none, so the result is the same.
            let negative_zero = |v: &Point3| {
                v.to_array()
                    .iter()
                    .any(|c| *c == 0.0 && c.is_sign_negative())
            };
            let mesh = if to_world == Transform3::IDENTITY
                && !model.mesh.vertices().iter().any(negative_zero)
            {
                Cow::Borrowed(&model.mesh)
            } else {
                Cow::Owned(model.mesh.transformed(&to_world))
            };
            let front = front_facing(&mesh, &view);
            WorldModel { model, mesh, front }
        })
        .collect();
    Ok((rotation, view, models))
}

/// For each face of `mesh` (world space), whether it faces the viewer — the seed's back-face
/// test at the face's centroid.
pub fn front_facing(mesh: &Mesh, view: &View) -> Vec<bool> {
    (0..mesh.faces().len())
        .into_par_iter()
        .map_init(Vec::new, |pts, f| {
            pts.clear();
            pts.extend(mesh.face_points(f));
            let centroid = pts.iter().fold(Point3::ZERO, |a, p| a + *p) / pts.len() as f64;
            cull::is_front_facing(pts, mesh.winding(), view.toward_viewer(centroid))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{unit_cube, Winding};

    #[test]
    fn the_mesh_is_borrowed_only_when_nothing_would_change() {
        let options = RenderOptions::default();
        let cube = Scene::new().with_model(Model::new("cube", unit_cube()));
        let (_, _, models) = world_models(&cube, &options).unwrap();
        assert!(
            matches!(models[0].mesh, Cow::Borrowed(_)),
            "identity: borrowed"
        );
        // A −0 coordinate: the transform makes it +0, as before the mesh was borrowed.
        let v = vec![Point3::new(-0.0, 0.0, 0.0), Point3::X, Point3::Y];
        let mesh = Mesh::new(v, vec![vec![0, 1, 2]], Winding::CounterClockwise).unwrap();
        let scene = Scene::new().with_model(Model::new("t", mesh));
        let (_, _, models) = world_models(&scene, &options).unwrap();
        assert!(matches!(models[0].mesh, Cow::Owned(_)));
        assert!(models[0].mesh.vertices()[0].x.is_sign_positive());
        let turned = options.with_rotation([0.0, 0.0, 90.0]);
        let (_, _, models) = world_models(&cube, &turned).unwrap();
        assert!(
            matches!(models[0].mesh, Cow::Owned(_)),
            "a rotation: a copy"
        );
    }
}
