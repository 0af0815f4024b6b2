//! The screen pipeline every front-end uses: project → hide → assemble.
//!
//! ```text
//! Scene ─ world (rotation, view, facing) ─▶ front-end builds a ScreenScene:
//!   render:  faces ─ triangulate, near clip ─▶ occluders;  edges (all / features) ─▶ edges
//!   splot:   cells ─▶ occluders;  iso lines, contours, axes ─▶ edges;  tic labels ─▶ text
//!   painter: faces ─▶ screen polygons ─▶ BSP order ─▶ fills (its own last step)
//! ScreenScene ─ split_screen (exact hidden lines) ─▶ visible intervals ─ assemble ─▶ Drawing
//! ```
//!
//! - `world`: the scene rotation, the view fitted to it, each model's world mesh and facing.
//! - `screen`: [`ScreenScene`] and the one projection of segments and occluders.
//! - [`project_scene`]: the line front-end for scenes of meshes and lines.
//! - `assemble`: visible intervals → page layers (hidden pieces dashed or dropped).
//! - [`scene_file`]: a render job as JSON (models, camera, rotation, page, hidden mode).

mod assemble;
mod edges;
mod project;
pub mod scene_file;
pub(crate) mod screen;
mod styles;
pub(crate) mod world;

pub use assemble::split_screen;
pub use assemble::Visibility;
pub(crate) use assemble::{assemble, Assembly};
pub use project::project_scene;
pub use screen::ScreenScene;
pub(crate) use styles::Styles;
pub use world::scene_view;
pub(crate) use world::{world_models, WorldModel};

use crate::drawing::scale::{self, ScaleChoice, Units};
use crate::drawing::{Color, Drawing, Layer, PageSetup, Pen};
use crate::error::{Error, Result};
use crate::geom::{Point2, Transform2};
use crate::scene::Scene;
use crate::view::{View, ViewPreset};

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

crate::choice::choices!(HiddenMode, "hidden mode", [
    HiddenMode::Remove => "remove": "Drop hidden pieces",
    HiddenMode::Dashed => "dashed": "Draw hidden pieces dashed on their own layer",
    HiddenMode::None => "none": "Draw every edge (wire frame)",
], display);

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
#[non_exhaustive]
pub struct RenderOptions {
    /// The view (default: isometric).
    pub view: ViewChoice,
    /// Rotations about x, then y, then z, in degrees, applied to the whole scene before viewing
    /// (LISTADO 7's order). Default: `[0.0; 3]`.
    pub rotate_degrees: [f64; 3],
    /// Page, orientation and margins. Default: `PageSetup::default()`.
    pub page: PageSetup,
    /// Hidden-line handling. Default: `HiddenMode::Remove`.
    pub hidden: HiddenMode,
    /// Cull back faces of closed models (the seed's first test). Default: `false`.
    pub cull: bool,
    /// Also draw the lines where faces pierce each other (on the `intersections` layer).
    /// Default: `false`.
    pub intersections: bool,
    /// `None` (default): fit the picture to the page. Otherwise draw it at this scale (the
    /// largest standard one that fits for [`ScaleChoice::Auto`]), model coordinates read in
    /// these units, centred on the page; too big a picture is an error.
    pub scale: Option<(ScaleChoice, Units)>,
}

/// One builder a field, for the fields no other method sets.
impl RenderOptions {
    /// With [`RenderOptions::rotate_degrees`].
    #[must_use]
    pub fn with_rotate_degrees(mut self, rotate_degrees: [f64; 3]) -> Self {
        self.rotate_degrees = rotate_degrees;
        self
    }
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
    let mut screen = project_scene(scene, options)?;
    let map = page_map(&screen, options)?;
    let triangles = screen.triangles.len();
    let visible = match options.hidden {
        HiddenMode::None => Visibility::Whole,
        // Only the edges are needed after the split: the triangles' memory goes to the pieces.
        _ => assemble::split_screen_freeing_triangles(&mut screen, progress).into(),
    };
    let mut rendered = assemble_mapped(&screen, &visible, options, &map);
    rendered.stats.triangles = triangles;
    Ok(rendered)
}

/// The map from screen to page: the fit to `options.page`, or the true scale of
/// `options.scale` centred on the page.
///
/// # Errors
/// [`Error::Invalid`] when the picture does not fit inside the page's margins at the requested
/// scale (naming the largest standard scale that fits), or no standard scale fits.
pub fn page_map(screen: &ScreenScene, options: &RenderOptions) -> Result<Transform2> {
    page_map_for_extent(screen.edge_bounds(), options)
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
            scale::largest_standard_fitting(max_ratio).ok_or_else(|| {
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
    scale::place_at_scale(extent, scale, scale.mm_per_unit(units), area, &name)
}

/// The last step of [`render`]: the visible pieces of a projected scene ([`project_scene`],
/// [`split_screen`]) fitted to the page of `options`, hidden pieces dashed on their own layer
/// when `options.hidden` is [`HiddenMode::Dashed`].
pub fn assemble_render(
    screen: &ScreenScene,
    visible: &Visibility,
    options: &RenderOptions,
) -> Rendered {
    let fit = screen
        .edge_bounds()
        .map(|(lo, hi)| options.page.fit(lo, hi))
        .unwrap_or_default();
    assemble_mapped(screen, visible, options, &fit)
}

/// Turns visible intervals into a page drawing, screen points mapped to the page by `fit`;
/// hidden pieces dashed on their own layer when `options.hidden` is [`HiddenMode::Dashed`].
pub fn assemble_mapped(
    screen: &ScreenScene,
    visible: &Visibility,
    options: &RenderOptions,
    fit: &Transform2,
) -> Rendered {
    let mut how = Assembly::new(*fit);
    if options.hidden == HiddenMode::Dashed {
        how.hidden_layer = Some(Layer::new("hidden", hidden_pen()).with_dash(vec![1.5, 1.0]));
    }
    let (drawing, stats) = assemble(screen, visible, Drawing::for_page(&options.page), &how);
    Rendered {
        drawing,
        stats,
        view: screen.view,
    }
}
