//! The scene: models with their transforms, edge choice and style, plus free 3D polylines.

mod load;

pub use load::{load, load_bytes};

use crate::drawing::{Color, Pen};
use crate::geom::{Point3, Transform3};
use crate::model::Mesh;

/// Which edges of a model are drawn (what hides is always the model's faces).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EdgeSelection {
    /// Every polygon edge (default for `.geo` models). Triangulation diagonals are never drawn.
    All,
    /// Feature edges for smooth or triangulated meshes: boundary and non-manifold edges, creases
    /// whose dihedral angle exceeds `crease_degrees`, and silhouettes (between a front- and a
    /// back-facing face).
    Features {
        /// Crease threshold in degrees (angle between the two face normals).
        crease_degrees: f64,
    },
}

impl EdgeSelection {
    /// Feature edges with the default 30° crease threshold.
    pub const FEATURES: EdgeSelection = EdgeSelection::Features {
        crease_degrees: 30.0,
    };
}

/// A mesh placed in the scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// Name (used in messages and, with `layer`, to group output).
    pub name: String,
    /// The geometry, in model coordinates.
    pub mesh: Mesh,
    /// Model-to-world transform.
    pub transform: Transform3,
    /// Which edges are drawn.
    pub edges: EdgeSelection,
    /// Whether its faces hide other lines (false: a wire model that hides nothing).
    pub hides: bool,
    /// Whether the mesh is closed and consistently oriented, so that back faces may be culled
    /// ([`Model::closed`]): found from the mesh, never by assumption.
    pub(crate) closed: bool,
    /// Output layer of its visible lines.
    pub layer: String,
    /// Pen of that layer.
    pub pen: Pen,
    /// Fill colour for filled output.
    pub fill: Color,
    /// Opacity of its faces in filled output (1 = opaque).
    pub opacity: f64,
}

impl Model {
    /// A model drawing all its edges on the `visible` layer with the default pen; closed (its back
    /// faces may be culled) when the mesh is — every edge shared by exactly two faces running
    /// through it in opposite directions — never by assumption.
    ///
    /// # Examples
    ///
    /// ```
    /// use trazo::model::unit_cube;
    /// use trazo::{Model, Pen};
    ///
    /// let cube = Model::new("cube", unit_cube()).with_layer("part", Pen::default());
    /// assert!(cube.closed(), "a cube's mesh is closed: its back faces may be culled");
    /// assert_eq!(cube.layer, "part");
    /// ```
    pub fn new(name: impl Into<String>, mesh: Mesh) -> Self {
        let closed = crate::model::is_closed(mesh.faces());
        Self {
            name: name.into(),
            mesh,
            transform: Transform3::IDENTITY,
            edges: EdgeSelection::All,
            hides: true,
            closed,
            layer: "visible".into(),
            pen: Pen::default(),
            fill: Color::rgb(235, 235, 235),
            opacity: 1.0,
        }
    }

    /// With a transform.
    #[must_use]
    pub fn with_transform(mut self, transform: Transform3) -> Self {
        self.transform = transform;
        self
    }

    /// With an edge selection.
    #[must_use]
    pub fn with_edges(mut self, edges: EdgeSelection) -> Self {
        self.edges = edges;
        self
    }

    /// On another layer, with another pen.
    #[must_use]
    pub fn with_layer(mut self, layer: impl Into<String>, pen: Pen) -> Self {
        self.layer = layer.into();
        self.pen = pen;
        self
    }

    /// The model treated as open: its back faces are never culled (a floor, a wire model).
    #[must_use]
    pub fn open(mut self) -> Self {
        self.closed = false;
        self
    }

    /// Whether the mesh is closed and consistently oriented (every edge shared by two faces that
    /// run through it in opposite directions), so that its back faces may be culled.
    pub fn closed(&self) -> bool {
        self.closed
    }

    /// Marks the mesh open (its back faces never culled), or closed — which it must be: a
    /// claim of closed for an open mesh would cull faces that show.
    ///
    /// # Errors
    /// [`Error::Invalid`](crate::Error::Invalid) when `closed` is claimed for a mesh that is
    /// not closed and consistently oriented.
    ///
    /// # Examples
    ///
    /// ```
    /// use trazo::model::unit_cube;
    /// use trazo::Model;
    ///
    /// let cube = Model::new("cube", unit_cube());
    /// assert!(cube.closed(), "found from the mesh");
    /// let open = cube.open();
    /// assert!(!open.closed());
    /// assert!(open.with_closed(true)?.closed(), "the cube is closed");
    /// let sheet = trazo::Mesh::new(
    ///     vec![[0.0, 0.0, 0.0].into(), [1.0, 0.0, 0.0].into(), [0.0, 1.0, 0.0].into()],
    ///     vec![vec![0, 1, 2]],
    ///     trazo::model::Winding::CounterClockwise,
    /// )?;
    /// assert!(Model::new("sheet", sheet).with_closed(true).is_err());
    /// # Ok::<(), trazo::Error>(())
    /// ```
    pub fn with_closed(mut self, closed: bool) -> crate::Result<Self> {
        self.set_closed(closed)?;
        Ok(self)
    }

    /// [`Model::with_closed`] in place.
    pub(crate) fn set_closed(&mut self, closed: bool) -> crate::Result<()> {
        if closed && !crate::model::is_closed(self.mesh.faces()) {
            return Err(crate::Error::invalid(
                "closed",
                format!(
                    "model '{}': its mesh is not closed and consistently oriented, so its back \
                     faces cannot be culled",
                    self.name
                ),
            ));
        }
        self.closed = closed;
        Ok(())
    }
}

/// A 3D polyline that is drawn (and hidden by faces) but hides nothing itself.
#[derive(Debug, Clone, PartialEq)]
pub struct Line3 {
    /// Vertices in world coordinates.
    pub points: Vec<Point3>,
    /// Output layer.
    pub layer: String,
    /// Pen of that layer.
    pub pen: Pen,
}

/// Everything to draw: meshes (which hide what is behind them) and free 3D polylines.
///
/// ```
/// use trazo::prelude::*;
///
/// // A 10 mm cube and a 30 mm line passing behind it, drawn from the front at 1:1.
/// let cube = unit_cube().transformed(&Transform3::scale(10.0, 10.0, 10.0));
/// let line = Line3 {
///     points: vec![Point3::new(-10.0, 30.0, 5.0), Point3::new(20.0, 30.0, 5.0)],
///     layer: "line".into(),
///     pen: Pen::default(),
/// };
/// let mut scene = Scene::new().with_model(Model::new("cube", cube));
/// scene.lines.push(line);
/// let options = RenderOptions::default()
///     .with_preset(ViewPreset::Front)
///     .with_scale(ScaleChoice::Fixed(Scale::new(1.0, 1.0)?), Units::Millimetre);
/// let rendered = render(&scene, &options)?;
/// // The cube hides the 10 mm of the line behind it, in the middle: two pieces are left.
/// let pieces = &rendered.drawing.layer("line").unwrap().polylines;
/// let drawn: f64 = pieces.iter().map(|p| p.length()).sum();
/// assert_eq!(pieces.len(), 2);
/// assert!((drawn - 20.0).abs() < 1e-9);
/// # Ok::<(), trazo::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Scene {
    /// Meshes.
    pub models: Vec<Model>,
    /// Free polylines.
    pub lines: Vec<Line3>,
}

impl Scene {
    /// An empty scene.
    ///
    /// # Examples
    ///
    /// ```
    /// use trazo::model::unit_cube;
    /// use trazo::{Model, Scene};
    ///
    /// let scene = Scene::new().with_model(Model::new("cube", unit_cube()));
    /// assert_eq!(scene.models.len(), 1);
    /// assert!(scene.lines.is_empty());
    /// ```
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a model.
    #[must_use]
    pub fn with_model(mut self, model: Model) -> Self {
        self.models.push(model);
        self
    }
}
