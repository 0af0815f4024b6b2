//! JSON scene files: models, their transforms and styles, the camera, page and hidden-line mode
//! in one file that `trazo render scene.json` draws.
//!
//! ```json
//! {
//!   "models": [
//!     { "file": "bracket.stl", "weld": 0.001,
//!       "transform": [ { "scale": [2, 2, 2] }, { "rotate": [0, 0, 30] }, { "translate": [10, 0, 0] } ],
//!       "edges": "features", "crease": 40,
//!       "layer": "part", "pen": { "number": 2, "color": "#1e46c8", "width": 0.5 } },
//!     { "name": "tri", "vertices": [[0,0,0], [1,0,0], [0,1,0]], "faces": [[0, 1, 2]],
//!       "winding": "counterclockwise" }
//!   ],
//!   "camera": { "preset": "isometric" },
//!   "rotate": [0, 0, 0],
//!   "page": { "size": "A4", "landscape": false, "margin": 10 },
//!   "hidden": "remove",
//!   "cull": false
//! }
//! ```
//!
//! - `file` paths are relative to the scene file's folder; a file with several OBJ groups gives
//!   several models sharing the entry's settings. Inline models give `vertices` and `faces`
//!   (0-based indices) and a `winding` (default `counterclockwise`).
//! - `transform` steps apply in the order written: `translate [x, y, z]`, `rotate [rx, ry, rz]`
//!   (degrees about x, then y, then z), `scale [sx, sy, sz]`.
//! - `edges`: `all` or `features` (with `crease` in degrees, default 30); absent: the reader's
//!   choice (features for triangle meshes). `hides` and `closed` override the defaults.
//! - `camera`: `{"preset": NAME}` (see [`ViewPreset`]) or the seed's viewing parameters
//!   `{"reference": [..], "normal": [..], "distance": d, "up": [..], "projection": P}` with `P`
//!   one of `"orthographic"`, `"perspective"`, `{"oblique": {"angle": deg, "factor": f}}`,
//!   `{"parallel": [x, y, z]}` (a view-space direction).
//!
//! Unknown fields are errors. Syntax and type errors keep serde_json's line and column.

use crate::drawing::{Color, PageSetup, PaperSize, Pen};
use crate::error::{Error, Location, Result};
use crate::geom::{Point3, Transform3, Vector3};
use crate::model::{LoadOptions, Mesh, Winding};
use crate::render::{HiddenMode, RenderOptions};
use crate::scene::load;
use crate::scene::{EdgeSelection, Model, Scene};
use crate::view::{Camera, Projection, View, ViewPreset};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Largest scene file read (64 MiB).
pub const MAX_SCENE_BYTES: u64 = 64 << 20;

/// A scene file as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// The models.
    pub models: Vec<ModelEntry>,
    /// The camera (default: the isometric preset).
    #[serde(default)]
    pub camera: CameraEntry,
    /// Rotations of the whole scene about x, y, z in degrees (LISTADO 7's order).
    #[serde(default)]
    pub rotate: [f64; 3],
    /// The page.
    #[serde(default)]
    pub page: PageEntry,
    /// `remove` (default), `dashed` or `none`.
    #[serde(default = "default_hidden")]
    pub hidden: String,
    /// Cull back faces of closed models.
    #[serde(default)]
    pub cull: bool,
}

fn default_hidden() -> String {
    "remove".into()
}

/// One model: a file or inline geometry, with its placement and style.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct ModelEntry {
    /// A `.geo`, `.obj` or `.stl` file, relative to the scene file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<PathBuf>,
    /// Name (default: the file's stem, or `model N`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Inline vertices.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertices: Option<Vec<[f64; 3]>>,
    /// Inline faces, 0-based vertex indices.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub faces: Option<Vec<Vec<u32>>>,
    /// Winding of inline faces seen from outside (default counter-clockwise).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub winding: Option<Winding>,
    /// Weld tolerance for a file (default 0: exact).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub weld: f64,
    /// Drop degenerate faces of a file (collinear or repeated vertices) instead of refusing it.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub skip_degenerate: bool,
    /// Transform steps, applied in order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub transform: Vec<Step>,
    /// `all` or `features` (default: the reader's choice).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub edges: Option<EdgesEntry>,
    /// Crease angle for feature edges, degrees (default 30).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crease: Option<f64>,
    /// Output layer (default `visible`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub layer: Option<String>,
    /// Pen of the layer.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pen: Option<PenEntry>,
    /// Whether the faces hide other lines (default true).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hides: Option<bool>,
    /// Whether the mesh is closed, so back faces may be culled (default: as read).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closed: Option<bool>,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

/// A transform step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Step {
    /// Move by `[x, y, z]`.
    Translate([f64; 3]),
    /// Turn about x, then y, then z, degrees.
    Rotate([f64; 3]),
    /// Scale by `[sx, sy, sz]` about the origin.
    Scale([f64; 3]),
}

/// Which edges are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EdgesEntry {
    /// Every polygon edge.
    All,
    /// Boundaries, creases and silhouettes.
    Features,
}

/// A pen.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PenEntry {
    /// Plotter pen number (default 1).
    #[serde(default = "one")]
    pub number: u32,
    /// `#rrggbb` or a colour name (default black).
    #[serde(default = "black")]
    pub color: String,
    /// Line width, mm (default 0.35).
    #[serde(default = "default_width")]
    pub width: f64,
}

fn one() -> u32 {
    1
}
fn black() -> String {
    "#000000".into()
}
fn default_width() -> f64 {
    0.35
}

impl From<&Pen> for PenEntry {
    fn from(p: &Pen) -> Self {
        Self {
            number: p.number,
            color: p.color.hex(),
            width: p.width,
        }
    }
}

/// The camera: a preset, or the seed's viewing parameters and a projection.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct CameraEntry {
    /// A preset name (`isometric`, `front`, …).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    /// Reference point.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reference: Option<[f64; 3]>,
    /// View-plane normal, toward the viewer.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub normal: Option<[f64; 3]>,
    /// View distance.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub distance: Option<f64>,
    /// Up vector.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub up: Option<[f64; 3]>,
    /// Projection (default orthographic).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub projection: Option<ProjectionEntry>,
}

/// A projection.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ProjectionEntry {
    /// Along the normal.
    Orthographic,
    /// From the eye.
    Perspective,
    /// Oblique.
    Oblique {
        /// Receding-axis angle, degrees.
        angle: f64,
        /// Receding-axis factor (1 cavalier, ½ cabinet).
        factor: f64,
    },
    /// Along a view-space direction.
    Parallel([f64; 3]),
}

/// The page.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PageEntry {
    /// `A3`, `A4`, `A5`, `letter`, `legal`, `tabloid` or `WxH` in mm (default A4).
    #[serde(default = "a4")]
    pub size: String,
    /// Landscape.
    #[serde(default)]
    pub landscape: bool,
    /// Margin, mm (default 10).
    #[serde(default = "ten")]
    pub margin: f64,
}

fn a4() -> String {
    "A4".into()
}
fn ten() -> f64 {
    10.0
}

impl Default for PageEntry {
    fn default() -> Self {
        Self {
            size: a4(),
            landscape: false,
            margin: ten(),
        }
    }
}

impl From<&PageSetup> for PageEntry {
    fn from(p: &PageSetup) -> Self {
        Self {
            size: p.size.to_string(),
            landscape: p.landscape,
            margin: p.margin,
        }
    }
}

/// Reads and builds a scene file.
///
/// # Errors
/// [`Error::Io`]; [`Error::Parse`] naming the file, line and column for bad JSON, and the file
/// and the model for bad content; the errors of the model readers.
pub fn load_scene(path: &Path) -> Result<(Scene, RenderOptions)> {
    let bytes = crate::input_text::read_bytes(path, MAX_SCENE_BYTES)?;
    let text = crate::input_text::text(&bytes, path)?;
    let base = path.parent().unwrap_or(Path::new(""));
    parse_scene(text, path, Some(base))
}

/// Parses scene text; `source` names it in messages. Model files are looked up in `base`; with
/// `None`, a model `file` is an error (for untrusted text, such as fuzzing).
///
/// # Errors
/// As [`load_scene`].
pub fn parse_scene(
    text: &str,
    source: &Path,
    base: Option<&Path>,
) -> Result<(Scene, RenderOptions)> {
    SceneFile::from_json(text, source)?.build(source, base)
}

impl SceneFile {
    /// Parses the JSON, keeping serde_json's line and column in errors.
    ///
    /// # Errors
    /// [`Error::Parse`].
    pub fn from_json(text: &str, source: &Path) -> Result<Self> {
        serde_json::from_str(text).map_err(|e| {
            let full = e.to_string();
            let suffix = format!(" at line {} column {}", e.line(), e.column());
            let message = full.strip_suffix(&suffix).unwrap_or(&full);
            Error::parse(
                Location::new(source, e.line()),
                format!("column {}: {message}", e.column()),
            )
        })
    }

    /// Pretty JSON (deterministic, exact f64 round trip).
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).unwrap_or_default();
        s.push('\n');
        s
    }

    /// The scene and render options this file describes.
    ///
    /// # Errors
    /// As [`load_scene`].
    pub fn build(&self, source: &Path, base: Option<&Path>) -> Result<(Scene, RenderOptions)> {
        let bad =
            |what: String, e: Error| Error::parse(Location::new(source, 0), format!("{what}: {e}"));
        let mut scene = Scene::new();
        for (k, entry) in self.models.iter().enumerate() {
            let what = format!("models[{k}]");
            // A model file's own parse errors already name that file and line; anything else
            // (a missing file, an invalid inline mesh) is placed in the scene file.
            for m in entry.models(k, base).map_err(|e| match e {
                e @ Error::Parse { .. } => e,
                e => bad(what.clone(), e),
            })? {
                scene.models.push(m);
            }
        }
        let hidden: HiddenMode = self.hidden.parse().map_err(|e| bad("hidden".into(), e))?;
        let size: PaperSize = self.page.size.parse().map_err(|e| bad("page".into(), e))?;
        let page = PageSetup::default()
            .with_size(size)
            .with_landscape(self.page.landscape)
            .with_margin(self.page.margin);
        page.validate().map_err(|e| bad("page".into(), e))?;
        let mut options = RenderOptions::default()
            .with_rotation(self.rotate)
            .with_page(page)
            .with_hidden(hidden)
            .with_cull(self.cull);
        options = match self.camera.view().map_err(|e| bad("camera".into(), e))? {
            Ok(preset) => options.with_preset(preset),
            Err(view) => options.with_view(view),
        };
        Ok((scene, options))
    }
}

impl CameraEntry {
    /// A preset (`Ok`) or an explicit view (`Err`).
    fn view(&self) -> Result<std::result::Result<ViewPreset, View>> {
        let c = self;
        match (&c.preset, c.reference, c.normal, c.distance, c.up) {
            (Some(p), None, None, None, None) if c.projection.is_none() => Ok(Ok(p.parse()?)),
            (None, None, None, None, None) if c.projection.is_none() => Ok(Ok(ViewPreset::Isometric)),
            (None, Some(r), Some(n), Some(d), Some(u)) => {
                let camera = Camera::new(Point3::from(r), Vector3::from(n), d, Vector3::from(u))?;
                let projection = match c.projection.unwrap_or(ProjectionEntry::Orthographic) {
                    ProjectionEntry::Orthographic => Projection::Orthographic,
                    ProjectionEntry::Perspective => Projection::Perspective,
                    ProjectionEntry::Oblique { angle, factor } => Projection::Oblique {
                        angle: angle.to_radians(),
                        factor,
                    },
                    ProjectionEntry::Parallel(d) => Projection::Parallel {
                        direction: Vector3::from(d),
                    },
                };
                Ok(Err(View::new(camera, projection)?))
            }
            _ => Err(Error::invalid(
                "camera",
                "expected either 'preset' alone, or 'reference', 'normal', 'distance' and 'up' (with an optional 'projection')",
            )),
        }
    }
}

impl ModelEntry {
    fn transform(&self) -> Result<Transform3> {
        let mut t = Transform3::IDENTITY;
        for step in &self.transform {
            let (Step::Translate(v) | Step::Rotate(v) | Step::Scale(v)) = *step;
            if !v.iter().all(|x| x.is_finite()) {
                return Err(Error::invalid("transform", "numbers must be finite"));
            }
            let s = match *step {
                Step::Translate(v) => Transform3::translation(Vector3::from(v)),
                Step::Rotate([x, y, z]) => Transform3::rotation_x(x.to_radians())
                    .then(Transform3::rotation_y(y.to_radians()))
                    .then(Transform3::rotation_z(z.to_radians())),
                Step::Scale(v) => {
                    if v.contains(&0.0) {
                        return Err(Error::invalid("transform", "a scale factor is zero"));
                    }
                    Transform3::scale(v[0], v[1], v[2])
                }
            };
            t = t.then(s);
        }
        Ok(t)
    }

    fn models(&self, k: usize, base: Option<&Path>) -> Result<Vec<Model>> {
        let transform = self.transform()?;
        let mut models = match (&self.file, &self.vertices, &self.faces) {
            (Some(file), None, None) => {
                if self.winding.is_some() {
                    return Err(Error::invalid(
                        "model",
                        "'winding' is for inline models; a file's reader knows its winding",
                    ));
                }
                let base = base
                    .ok_or_else(|| Error::invalid("model", "model files are not allowed here"))?;
                let path = base.join(file);
                let options = LoadOptions::default()
                    .with_weld_tolerance(self.weld)
                    .with_skip_degenerate(self.skip_degenerate);
                let mut models = load(&path, &options)?;
                if let Some(name) = &self.name {
                    let several = models.len() > 1;
                    for m in &mut models {
                        m.name = if several {
                            format!("{name}/{}", m.name)
                        } else {
                            name.clone()
                        };
                    }
                }
                models
            }
            (None, Some(v), Some(f)) => {
                // Inline faces are 0-based: say so in the message rather than Mesh's 1-based one.
                for (i, face) in f.iter().enumerate() {
                    if let Some(bad) = face.iter().find(|&&x| x as usize >= v.len()) {
                        return Err(Error::invalid(
                            "mesh",
                            format!("faces[{i}] uses vertex index {bad}, but there are {} vertices (indices start at 0)", v.len()),
                        ));
                    }
                }
                let vertices = v.iter().map(|p| Point3::from(*p)).collect();
                let mesh = Mesh::new(
                    vertices,
                    f.clone(),
                    self.winding.unwrap_or(Winding::CounterClockwise),
                )?;
                let name = self.name.clone().unwrap_or(format!("model {}", k + 1));
                vec![Model::new(name, mesh)]
            }
            _ => {
                return Err(Error::invalid(
                    "model",
                    "expected either 'file', or 'vertices' and 'faces'",
                ))
            }
        };
        let edges = match (self.edges, self.crease) {
            (Some(EdgesEntry::All), None) => Some(EdgeSelection::All),
            (Some(EdgesEntry::All), Some(_)) => {
                return Err(Error::invalid(
                    "crease",
                    "only with \"edges\": \"features\"",
                ))
            }
            (Some(EdgesEntry::Features), c) | (None, c @ Some(_)) => {
                let c = c.unwrap_or(30.0);
                if !(c.is_finite() && (0.0..=180.0).contains(&c)) {
                    return Err(Error::invalid(
                        "crease",
                        format!("{c}: expected 0 to 180 degrees"),
                    ));
                }
                Some(EdgeSelection::Features { crease_degrees: c })
            }
            (None, None) => None,
        };
        let pen = match &self.pen {
            None => None,
            Some(p) => {
                let color: Color = p.color.parse()?;
                if !(p.width.is_finite() && p.width > 0.0) {
                    return Err(Error::invalid(
                        "pen",
                        format!("width {}: expected a positive number", p.width),
                    ));
                }
                Some(Pen {
                    number: p.number,
                    color,
                    width: p.width,
                })
            }
        };
        for m in &mut models {
            m.transform = transform;
            if let Some(e) = edges {
                m.edges = e;
            }
            if let Some(layer) = &self.layer {
                m.layer = layer.clone();
            }
            if let Some(pen) = &pen {
                m.pen = pen.clone();
            }
            if let Some(h) = self.hides {
                m.hides = h;
            }
            if let Some(c) = self.closed {
                m.set_closed(c)?;
            }
        }
        Ok(models)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<(Scene, RenderOptions)> {
        parse_scene(text, Path::new("s.json"), None)
    }

    const TRI: &str =
        r#"{"models": [{"name": "t", "vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,2]]}]"#;

    #[test]
    fn inline_models_cameras_and_transforms() {
        let (scene, options) = parse(&format!("{TRI}}}")).unwrap();
        assert_eq!(scene.models.len(), 1);
        assert_eq!(
            options.view,
            crate::render::ViewChoice::Preset(ViewPreset::Isometric)
        );
        let text = format!(
            r#"{TRI}, "camera": {{"reference": [0,0,0], "normal": [0,0,1], "distance": 5, "up": [0,1,0], "projection": {{"oblique": {{"angle": 45, "factor": 0.5}}}}}}, "hidden": "dashed"}}"#
        );
        let (_, options) = parse(&text).unwrap();
        assert!(matches!(options.view, crate::render::ViewChoice::Custom(_)));
        assert_eq!(options.hidden, HiddenMode::Dashed);
        let text = r#"{"models": [{"vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,2]],
            "transform": [{"scale": [2,2,2]}, {"translate": [1,0,0]}], "edges": "features", "crease": 10,
            "pen": {"color": "red"}}]}"#;
        let (scene, _) = parse(text).unwrap();
        let m = &scene.models[0];
        assert_eq!(m.transform.apply(Point3::X), Point3::new(3.0, 0.0, 0.0));
        assert_eq!(
            m.edges,
            EdgeSelection::Features {
                crease_degrees: 10.0
            }
        );
        assert_eq!(m.pen.color, Color::rgb(220, 30, 30));
        assert_eq!(m.name, "model 1");
    }

    #[test]
    fn errors_keep_line_and_column() {
        let e = parse("{\"models\": [],\n \"colour\": 1}")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("s.json:2: column 9: unknown field `colour`"),
            "{e}"
        );
        let e = parse("{\"models\": [], \"cull\": \"yes\"}")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("s.json:1: column 28: invalid type: string \"yes\", expected a boolean"),
            "{e}"
        );
        let e = parse(r#"{"models": [{"file": "a.stl"}]}"#)
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "s.json: models[0]: invalid model: model files are not allowed here"
        );
        let e = parse(r#"{"models": [], "camera": {"preset": "top", "distance": 3}}"#)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("s.json: camera: invalid camera: expected either"),
            "{e}"
        );
    }

    #[test]
    fn dumps_round_trip() {
        let text = r#"{"models": [{"file": "x.obj", "weld": 0.1, "transform": [{"rotate": [1,2,3]}]}], "rotate": [0.1, 0.2, 0.30000000000000004]}"#;
        let f = SceneFile::from_json(text, Path::new("s.json")).unwrap();
        let again = SceneFile::from_json(&f.to_json(), Path::new("s.json")).unwrap();
        assert_eq!(f, again);
    }
}
