//! [`splot`]: gnuplot's `splot` with exact hidden lines — surfaces drawn as iso lines, hidden
//! by every surface's cell triangles, with contours, 3D axes and a key.
//!
//! ```text
//! grids ─ box map (cube) ─ zrange clip ─▶ cell triangles ─┐ (occluders, hidden3d only)
//!       ─ iso segments (clipped) ───────────────────────┤
//!       ─ contours: on the surface (Line3-like) / base ──┼─▶ hidden::split_edges ─▶ Drawing
//! axes: base box, z axis, tic marks ─────────────────────┘      + tic labels and key (text)
//! ```
//!
//! An iso segment carries the faces of the (up to two) cells beside it, so its own cells never
//! hide it; contours and axes carry none, so the surface hides them where it covers them. Open
//! surfaces are never culled: both sides show. With a back pen, the iso segments whose cells
//! all face away from the viewer go to the `surface back` layer.

use super::axes::BoxMap;
use super::contour::{contour_lines_split, ContourLine, Diagonal, Levels};
use super::{GnuplotView, SurfaceGrid};
use crate::curve::{bspline, bspline_closed, nice_range};
use crate::drawing::scale::{ScaleChoice, Units};
use crate::drawing::{Color, Drawing, PageSetup, Pen};
use crate::error::{Error, Result};
mod border;
mod frame;
mod grid3d;
mod key;
mod page;
mod steps;
mod styles;

pub use crate::plot::KeyLayout;
pub use frame::GnuplotFrame;
use page::page_drawing;

use crate::geom::clip::{clip_segment, ClipBox};
use crate::geom::{Point2, Point3, Transform2};
use crate::hidden::{ScreenEdge, ScreenTriangle, NO_FACE};
use crate::plot::{AxisTics, CurveStyle, TicStep};
use crate::render::screen::{project_segment, push_view_triangle};
use crate::render::{split_screen, RenderStats, ScreenScene, Visibility};
use crate::view::View;
use rayon::prelude::*;

/// Which iso lines of a surface are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum IsoLines {
    /// Lines along u and along v (default).
    #[default]
    Both,
    /// Only the lines along u (one per grid row, v fixed).
    AlongU,
    /// Only the lines along v.
    AlongV,
    /// None (a surface that only hides, or only carries contours).
    None,
}

/// One surface of a plot.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfacePlot {
    /// The sampled surface.
    pub grid: SurfaceGrid,
    /// Which iso lines are drawn.
    pub lines: IsoLines,
    /// Whether its cells hide lines (with `hidden3d`).
    pub hides: bool,
    /// Whether contours are traced on it (when the options ask for contours).
    pub contours: bool,
    /// How its nodes are drawn (gnuplot's `with lines|points|linespoints|dots|impulses`):
    /// iso lines for lines and linespoints, marks at the nodes for points, linespoints and
    /// dots, a vertical from z = 0 to each node for impulses.
    pub style: CurveStyle,
    /// The number of the plot item it draws, from 1: its point type.
    pub item: usize,
    /// Its key entry (with gnuplot's placement), if any: drawn with the style's sample, or
    /// alone when the surface draws nothing (`unset surface`: contours only).
    pub title: Option<String>,
    /// Its own pens, front and back (layers `surface N` and `surface N back`, N its item);
    /// `None`: the options' pens ([`SplotOptions::pen`], [`SplotOptions::back_pen`]).
    pub pens: Option<(Pen, Pen)>,
    /// Its point type (default: its item's number).
    pub point_type: Option<usize>,
    /// The dash pattern of its own pens' layers, in mm (empty: solid; gnuplot's `dt`).
    pub dash: Vec<f64>,
    /// Its marks' size as a multiple of the default (gnuplot's `ps`).
    pub point_size: f64,
}

impl SurfacePlot {
    /// A surface drawing both iso-line families, hiding, with contours.
    pub fn new(grid: SurfaceGrid) -> Self {
        Self {
            grid,
            lines: IsoLines::Both,
            hides: true,
            contours: true,
            style: CurveStyle::Lines,
            item: 1,
            title: None,
            pens: None,
            point_type: None,
            dash: Vec::new(),
            point_size: 1.0,
        }
    }

    /// Drawn in another style (see [`SurfacePlot::style`]).
    #[must_use]
    pub fn with_style(mut self, style: CurveStyle) -> Self {
        self.style = style;
        self
    }

    /// Drawn with its own pens: `front`, and `back` on the cells that face away (with
    /// hidden3d).
    #[must_use]
    pub fn with_pens(mut self, front: Pen, back: Pen) -> Self {
        self.pens = Some((front, back));
        self
    }

    /// As the `item`-th item of the plot (from 1), titled `title` in the key.
    #[must_use]
    pub fn with_item(mut self, item: usize, title: Option<String>) -> Self {
        self.item = item;
        self.title = title;
        self
    }

    /// With another iso-line choice.
    #[must_use]
    pub fn with_lines(mut self, lines: IsoLines) -> Self {
        self.lines = lines;
        self
    }

    /// Hiding or not.
    #[must_use]
    pub fn with_hides(mut self, hides: bool) -> Self {
        self.hides = hides;
        self
    }

    /// With or without contours.
    #[must_use]
    pub fn with_contours(mut self, contours: bool) -> Self {
        self.contours = contours;
        self
    }
}

/// gnuplot's `set view equal`: the same scale on x and y (`Xy`), and on z too (`Xyz`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ViewEqual {
    /// Each axis fills the box (default).
    #[default]
    Off,
    /// x and y at one scale, the longer filling the box.
    Xy,
    /// x, y and z at one scale (the view's `scale_z` no longer applies).
    Xyz,
}

/// Where contours are drawn (gnuplot's `set contour base|surface|both`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ContourPlace {
    /// On the base plane (default).
    #[default]
    Base,
    /// On the surface, hidden where the surface covers them.
    Surface,
    /// Both.
    Both,
}

crate::choice::choices!(ContourPlace, "contour", [
    ContourPlace::Base => "base": "On the base plane",
    ContourPlace::Surface => "surface": "On the surface, hidden where it covers them",
    ContourPlace::Both => "both": "Both",
], display);

/// Contour options.
#[derive(Debug, Clone, PartialEq, Default)]
#[non_exhaustive]
pub struct ContourOptions {
    /// Where. Default: `ContourPlace::default()`.
    pub place: ContourPlace,
    /// Which levels (default `auto 5`).
    pub levels: Levels,
    /// One layer (and pen) per level, with a key; otherwise one `contours` layer for all.
    /// Default: `false`.
    pub per_level: bool,
    /// Smooth base contours with cubic B-splines (surface contours stay on the surface facets,
    /// where a smoothed curve would dip under them and be hidden). Default: `false`.
    pub smooth: bool,
}

/// One builder a field, for the fields no other method sets.
impl ContourOptions {
    /// With [`ContourOptions::place`].
    #[must_use]
    pub fn with_place(mut self, place: ContourPlace) -> Self {
        self.place = place;
        self
    }

    /// With [`ContourOptions::levels`].
    #[must_use]
    pub fn with_levels(mut self, levels: Levels) -> Self {
        self.levels = levels;
        self
    }

    /// With [`ContourOptions::per_level`].
    #[must_use]
    pub fn with_per_level(mut self, per_level: bool) -> Self {
        self.per_level = per_level;
        self
    }

    /// With [`ContourOptions::smooth`].
    #[must_use]
    pub fn with_smooth(mut self, smooth: bool) -> Self {
        self.smooth = smooth;
        self
    }
}

/// Options of [`splot`].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct SplotOptions {
    /// View angles and scales (default 60, 30, 1, 1).
    pub view: GnuplotView,
    /// Central projection from this distance (in half box widths) instead of gnuplot's
    /// orthographic one. Default: `None`.
    pub perspective: Option<f64>,
    /// Remove hidden lines (gnuplot's `set hidden3d`); off: a wire frame. Default: `false`.
    pub hidden3d: bool,
    /// With `hidden3d`, also draw the diagonal of a cell whose two triangles show different
    /// sides to the viewer (gnuplot's `bentover`, its default): the fold of a cell that bends
    /// over. Off (default here): only the iso lines.
    pub bentover: bool,
    /// x range of the box (default: the data's, widened to nice values).
    pub xrange: Option<(f64, f64)>,
    /// y range of the box. Default: `None`.
    pub yrange: Option<(f64, f64)>,
    /// z range; when given, the surfaces are cut exactly at its planes. Default: `None`.
    pub zrange: Option<(f64, f64)>,
    /// Base plane below the z range, in z ranges (gnuplot's default 0.5).
    pub ticslevel: f64,
    /// gnuplot's `set xyplane at z`: the base plane at this z (instead of `ticslevel`); inside
    /// the z range it cuts the box, as gnuplot draws it; above the range it is put at the top.
    /// Default: `None`.
    pub xyplane_at: Option<f64>,
    /// Contours, if any. Default: `None`.
    pub contour: Option<ContourOptions>,
    /// Draw the base box, z axis, tics and labels. Default: `true`.
    pub axes: bool,
    /// Page. Default: `PageSetup::default()`.
    pub page: PageSetup,
    /// Pen of the surface lines. Default: `Pen::default()`.
    pub pen: Pen,
    /// Pen for the iso lines on back-facing cells (own layer `surface back`), if any.
    /// Default: `None`.
    pub back_pen: Option<Pen>,
    /// `None` (default): fit the plot to the page. Otherwise equal units on every axis (the box
    /// proportional to the data ranges, z times the view's `scale_z`) drawn at this scale (the
    /// largest standard one that fits for [`ScaleChoice::Auto`]), data read in these units, so
    /// that a face-on view (`view 0,0`) measures true on paper; too big a plot is an error.
    pub scale: Option<(ScaleChoice, Units)>,
    /// `None` (default): the plot, text included, fitted to the page. `Some`: placed as
    /// gnuplot places it on a terminal of the page's size (the z range and the ticslevel gap
    /// together the box height, the picture taking the page's shape; [`GnuplotFrame`]).
    pub frame: Option<GnuplotFrame>,
    /// Key entries (a title and a line sample each) at the top right, after the surfaces'
    /// titles ([`SurfacePlot::title`]) and above the contour levels; drawn with gnuplot's
    /// placement ([`SplotOptions::frame`]) only. Default: `Vec::new()`.
    pub key: Vec<String>,
    /// Where and how gnuplot's key is laid out (`set key at|title|samplen|…`).
    /// Default: `KeyLayout::default()`.
    pub key_layout: KeyLayout,
    /// `set view equal xy|xyz` (with gnuplot's placement the plot area is also made square).
    /// Default: `ViewEqual::Off`.
    pub equal: ViewEqual,
    /// Tic settings of x, y and z (gnuplot's `set xtics` …), applied with gnuplot's placement:
    /// off, a series, a list. Default: `Default::default()`.
    pub tics: [AxisTics; 3],
    /// Axis labels of x, y and z (`set xlabel` …) with their offsets in characters (x right,
    /// y up), drawn with gnuplot's placement only. Default: `Default::default()`.
    pub axis_labels: [Option<(String, (f64, f64))>; 3],
    /// gnuplot's `set border N` (default 31), applied with gnuplot's placement.
    pub border: u32,
    /// Contour levels in gnuplot's linetype colours, from this linetype up, the highest level
    /// first (gnuplot: the contoured surface's linetype + 1); `None` (default): trazo's
    /// palette, lowest level first.
    pub contour_linetype: Option<usize>,
    /// gnuplot's `set grid` (lines on the base plane and the back walls at the tics), with
    /// gnuplot's placement; the layer `grid`, dashed. Default: `crate::plot::Grid::default()`.
    pub grid: crate::plot::Grid,
}

/// One builder a field, for the fields no other method sets.
impl SplotOptions {
    /// With [`SplotOptions::view`].
    #[must_use]
    pub fn with_view(mut self, view: GnuplotView) -> Self {
        self.view = view;
        self
    }

    /// With [`SplotOptions::perspective`].
    #[must_use]
    pub fn with_perspective(mut self, perspective: Option<f64>) -> Self {
        self.perspective = perspective;
        self
    }

    /// With [`SplotOptions::hidden3d`].
    #[must_use]
    pub fn with_hidden3d(mut self, hidden3d: bool) -> Self {
        self.hidden3d = hidden3d;
        self
    }

    /// With [`SplotOptions::bentover`].
    #[must_use]
    pub fn with_bentover(mut self, bentover: bool) -> Self {
        self.bentover = bentover;
        self
    }

    /// With [`SplotOptions::xrange`].
    #[must_use]
    pub fn with_xrange(mut self, xrange: Option<(f64, f64)>) -> Self {
        self.xrange = xrange;
        self
    }

    /// With [`SplotOptions::yrange`].
    #[must_use]
    pub fn with_yrange(mut self, yrange: Option<(f64, f64)>) -> Self {
        self.yrange = yrange;
        self
    }

    /// With [`SplotOptions::zrange`].
    #[must_use]
    pub fn with_zrange(mut self, zrange: Option<(f64, f64)>) -> Self {
        self.zrange = zrange;
        self
    }

    /// With [`SplotOptions::ticslevel`].
    #[must_use]
    pub fn with_ticslevel(mut self, ticslevel: f64) -> Self {
        self.ticslevel = ticslevel;
        self
    }

    /// With [`SplotOptions::xyplane_at`].
    #[must_use]
    pub fn with_xyplane_at(mut self, xyplane_at: Option<f64>) -> Self {
        self.xyplane_at = xyplane_at;
        self
    }

    /// With [`SplotOptions::contour`].
    #[must_use]
    pub fn with_contour(mut self, contour: Option<ContourOptions>) -> Self {
        self.contour = contour;
        self
    }

    /// With [`SplotOptions::axes`].
    #[must_use]
    pub fn with_axes(mut self, axes: bool) -> Self {
        self.axes = axes;
        self
    }

    /// With [`SplotOptions::page`].
    #[must_use]
    pub fn with_page(mut self, page: PageSetup) -> Self {
        self.page = page;
        self
    }

    /// With [`SplotOptions::pen`].
    #[must_use]
    pub fn with_pen(mut self, pen: Pen) -> Self {
        self.pen = pen;
        self
    }

    /// With [`SplotOptions::back_pen`].
    #[must_use]
    pub fn with_back_pen(mut self, back_pen: Option<Pen>) -> Self {
        self.back_pen = back_pen;
        self
    }

    /// With [`SplotOptions::scale`].
    #[must_use]
    pub fn with_scale(mut self, scale: Option<(ScaleChoice, Units)>) -> Self {
        self.scale = scale;
        self
    }

    /// With [`SplotOptions::frame`].
    #[must_use]
    pub fn with_frame(mut self, frame: Option<GnuplotFrame>) -> Self {
        self.frame = frame;
        self
    }

    /// With [`SplotOptions::key`].
    #[must_use]
    pub fn with_key(mut self, key: Vec<String>) -> Self {
        self.key = key;
        self
    }

    /// With [`SplotOptions::key_layout`].
    #[must_use]
    pub fn with_key_layout(mut self, key_layout: KeyLayout) -> Self {
        self.key_layout = key_layout;
        self
    }

    /// With [`SplotOptions::equal`].
    #[must_use]
    pub fn with_equal(mut self, equal: ViewEqual) -> Self {
        self.equal = equal;
        self
    }

    /// With [`SplotOptions::tics`].
    #[must_use]
    pub fn with_tics(mut self, tics: [AxisTics; 3]) -> Self {
        self.tics = tics;
        self
    }

    /// With [`SplotOptions::axis_labels`].
    #[must_use]
    pub fn with_axis_labels(mut self, axis_labels: [Option<(String, (f64, f64))>; 3]) -> Self {
        self.axis_labels = axis_labels;
        self
    }

    /// With [`SplotOptions::border`].
    #[must_use]
    pub fn with_border(mut self, border: u32) -> Self {
        self.border = border;
        self
    }

    /// With [`SplotOptions::contour_linetype`].
    #[must_use]
    pub fn with_contour_linetype(mut self, contour_linetype: Option<usize>) -> Self {
        self.contour_linetype = contour_linetype;
        self
    }

    /// With [`SplotOptions::grid`].
    #[must_use]
    pub fn with_grid(mut self, grid: crate::plot::Grid) -> Self {
        self.grid = grid;
        self
    }
}

impl Default for SplotOptions {
    fn default() -> Self {
        Self {
            view: GnuplotView::default(),
            perspective: None,
            hidden3d: false,
            bentover: false,
            xrange: None,
            yrange: None,
            zrange: None,
            ticslevel: 0.5,
            xyplane_at: None,
            contour: None,
            axes: true,
            page: PageSetup::default(),
            pen: Pen::default(),
            back_pen: None,
            scale: None,
            frame: None,
            key: Vec::new(),
            key_layout: KeyLayout::default(),
            equal: ViewEqual::Off,
            tics: Default::default(),
            axis_labels: Default::default(),
            border: border::DEFAULT_BORDER,
            contour_linetype: None,
            grid: crate::plot::Grid::default(),
        }
    }
}

/// A finished surface plot.
#[derive(Debug, Clone, PartialEq)]
pub struct Splotted {
    /// The page drawing.
    pub drawing: Drawing,
    /// Counts.
    pub stats: RenderStats,
    /// The view (in box space).
    pub view: View,
    /// The data-to-box map.
    pub map: BoxMap,
    /// Screen-to-page map.
    pub fit: Transform2,
    /// The contour levels drawn.
    pub levels: Vec<f64>,
}

impl Splotted {
    /// Where data point `p` lands on the page (`None` behind the eye).
    pub fn to_page(&self, p: Point3) -> Option<Point2> {
        let s = self.view.project(self.map.apply(p))?;
        Some(self.fit.apply(s.truncate()))
    }
}

/// Layer names.
const SURFACE: &str = "surface";
const BACK: &str = "surface back";
const AXES: &str = "axes";
const LABELS: &str = "labels";

/// The plotted range: the given one or the data's widened to tick values. A given x or y range
/// keeps its order, so `--xrange 2:-2` mirrors the plot as in gnuplot (`reversed`); z is sorted.
fn range_of(
    given: Option<(f64, f64)>,
    lo: f64,
    hi: f64,
    what: &'static str,
    gnuplot: bool,
) -> Result<(f64, f64)> {
    let (a, b) = match given {
        Some((a, b)) if what != "z range" => (a, b),
        Some((a, b)) => (a.min(b), a.max(b)),
        None if gnuplot => crate::plot::gnuplot_autoscale(lo, hi),
        None => nice_range(lo, hi, 7),
    };
    if !(a.is_finite() && b.is_finite()) {
        return Err(Error::invalid(what, "the range is not finite"));
    }
    if a == b {
        let h = if a == 0.0 { 1.0 } else { a.abs() * 0.1 };
        return Ok((a - h, b + h));
    }
    Ok((a, b))
}

const PALETTE: [Color; 6] = [
    Color::rgb(200, 30, 30),
    Color::rgb(30, 130, 50),
    Color::rgb(30, 70, 200),
    Color::rgb(200, 120, 0),
    Color::rgb(140, 40, 160),
    Color::rgb(0, 140, 150),
];

/// Draws surfaces as gnuplot's `splot` does, with exact hidden lines when `hidden3d` is set.
///
/// # Errors
/// [`Error::Invalid`] for a bad view, page, range or level list, or when no surface has a
/// defined node.
pub fn splot(surfaces: &[SurfacePlot], options: &SplotOptions) -> Result<Splotted> {
    check_options(options)?;
    let planned = steps::plan_box(surfaces, options)?;
    let distance = match options.perspective {
        Some(d) if d.is_finite() && d > 1.0 => Some(d),
        Some(d) => {
            return Err(Error::invalid(
                "perspective",
                format!("{d}: expected an eye distance above 1 (half box widths)"),
            ))
        }
        None => None,
    };
    let map = planned.map;
    let view = options.view.view(map.centre(), distance)?;
    let clip = options
        .zrange
        .map(|_| ClipBox::slab_z(planned.z.0, planned.z.1));
    let mut screen = ScreenScene::new(view);
    let (front_style, surface_styles) = steps::surface_styles(&mut screen, surfaces, options);
    let mut face_base = 0u32;
    for (s, styles) in surfaces.iter().zip(&surface_styles) {
        surface_primitives(
            &mut screen,
            s,
            &map,
            clip,
            options.hidden3d,
            options.hidden3d && options.bentover,
            face_base,
            *styles,
        );
        let (nu, nv) = s.grid.size();
        face_base += ((nu - 1) * (nv - 1)) as u32;
    }
    let levels = match &options.contour {
        Some(c) => {
            // gnuplot's split of the cells where no surface hides the lines (placed as
            // gnuplot's); the occluders' own where hidden3d hides contours on the surface.
            let on_hidden_surface = options.hidden3d && c.place != ContourPlace::Base;
            let diagonal = if options.frame.is_some() && !on_hidden_surface {
                Diagonal::Anti
            } else {
                Diagonal::Main
            };
            add_contours(
                &mut screen,
                surfaces,
                &map,
                c,
                (options.frame.is_some(), options.contour_linetype),
                // On a map gnuplot draws the base contours over the surface.
                (diagonal, options.view.rot_x == 0.0),
            )?
        }
        None => Vec::new(),
    };
    // With gnuplot's placement the page map is known before the text is laid out, so text is
    // set in page millimetres (undistorted by the page's shape).
    let frame = options.frame.map(|f| GnuplotFrame {
        square: f.square || options.equal != ViewEqual::Off,
        ..f
    });
    let (page_w, page_h) = options.page.dimensions();
    let scene = steps::Scene {
        surfaces,
        options,
        map: &map,
        view,
        clip,
        styles: &surface_styles,
        to_page: frame.map(|f| f.screen_to_page(page_w, page_h, options.view.scale)),
    };
    let hidden_marks = scene.add_point_styles(&mut screen, frame.map_or(0.0, |f| f.tic));
    if options.axes {
        scene.add_box_axes(&mut screen, frame, planned.tic_steps)?;
    }
    scene.add_key(&mut screen, front_style, &levels)?;
    let to_page = scene.to_page;
    let mut visible = if options.hidden3d {
        split_screen(&screen, &|_, _| {}).into()
    } else {
        Visibility::Whole
    };
    styles::place_hidden_marks(&mut screen, hidden_marks, &mut visible);
    let mut done = page_drawing(
        screen,
        &visible,
        map,
        levels,
        options,
        planned.data_per_box_unit,
        to_page,
    )?;
    steps::dash_layers(&mut done.drawing, surfaces, options);
    Ok(done)
}

/// The checks of the options that come before anything is computed: page, view, ticslevel
/// and `xyplane at`.
fn check_options(options: &SplotOptions) -> Result<()> {
    options.page.validate()?;
    options.view.validate()?;
    if !(options.ticslevel.is_finite() && options.ticslevel >= -1.0) {
        return Err(Error::invalid(
            "ticslevel",
            "expected a number ≥ -1 (-1: the base plane at the top of the z range)",
        ));
    }
    if options.xyplane_at.is_some_and(|z| !z.is_finite()) {
        return Err(Error::invalid("xyplane", "expected a finite z"));
    }
    Ok(())
}

/// The base plane's place in z ranges below the z range `z` (gnuplot's `ticslevel`): given,
/// or from `set xyplane at` (graph3d.c's `base_z`), at most the top of the range.
fn ticslevel_of(options: &SplotOptions, z: (f64, f64)) -> f64 {
    match options.xyplane_at {
        Some(at) if z.1 != z.0 => ((z.0 - at) / (z.1 - z.0)).max(-1.0),
        _ => options.ticslevel,
    }
}

/// The layer of gnuplot's grid.
const GRID: &str = "grid";

/// gnuplot's grid (`set grid`) at the tics of the axes it names, in its own style.
fn add_grid(
    screen: &mut ScreenScene,
    map: &BoxMap,
    view: &View,
    steps: [Option<TicStep>; 3],
    options: &SplotOptions,
) {
    let ranges = [
        (map.lo.x, map.hi.x),
        (map.lo.y, map.hi.y),
        (map.lo.z, map.hi.z),
    ];
    let mut majors: [Vec<f64>; 3] = Default::default();
    let mut minors: [Vec<f64>; 3] = Default::default();
    for k in 0..3 {
        let (lo, hi) = ranges[k];
        let auto = |a: f64, b: f64| steps[k].map_or_else(Vec::new, |s| s.tics(a, b));
        let label = |v: f64| crate::plot::tick_label(v);
        let t = &options.tics[k];
        majors[k] = t
            .tics(lo, hi, &auto, &label)
            .into_iter()
            .map(|(v, _)| v)
            .collect();
        if t.on {
            minors[k] = crate::plot::minor_tics(t.minor, &majors[k], lo, hi, None);
            minors[k].extend(t.minor_list.iter().filter(|v| **v >= lo && **v <= hi));
        }
    }
    let style = screen.style(GRID, &options.grid.layer().pen);
    for [p, q] in grid3d::grid_segments(map, view, &options.grid, &majors, &minors) {
        screen.push_segment(p, q, [NO_FACE; 2], style);
    }
}

#[allow(clippy::too_many_arguments)]
fn surface_primitives(
    screen: &mut ScreenScene,
    s: &SurfacePlot,
    map: &BoxMap,
    clip: Option<ClipBox<Point3>>,
    hidden3d: bool,
    bentover: bool,
    face_base: u32,
    [front_style, back_style]: [u32; 2],
) {
    let g = &s.grid;
    let (nu, nv) = g.size();
    let view = screen.view;
    let face = |i: usize, j: usize| face_base + (j * (nu - 1) + i) as u32;
    // Facing of every cell, from its diagonals in box space.
    let facing: Vec<Option<bool>> = (0..(nu - 1) * (nv - 1))
        .into_par_iter()
        .map(|k| {
            let (i, j) = (k % (nu - 1), k / (nu - 1));
            if !g.cell_defined(i, j) {
                return None;
            }
            let p = |a, b| map.apply(g.point(a, b).unwrap_or_default());
            let (p00, p10, p01, p11) = (p(i, j), p(i + 1, j), p(i, j + 1), p(i + 1, j + 1));
            let n = (p11 - p00).cross(p01 - p10);
            let centre = (p00 + p10 + p01 + p11) * 0.25;
            Some(n.dot(view.toward_viewer(centre)) >= 0.0)
        })
        .collect();
    let cell = |i: usize, j: usize| -> Option<bool> {
        (i + 1 < nu && j + 1 < nv)
            .then(|| facing[j * (nu - 1) + i])
            .flatten()
    };
    // As gnuplot's hidden3d, only surfaces drawn with lines hide (points, dots and impulses
    // are hidden, never hiding).
    if hidden3d && s.hides && s.style.has_lines() {
        let rows: Vec<Vec<ScreenTriangle>> = (0..nv - 1)
            .into_par_iter()
            .map(|j| {
                let mut out = Vec::new();
                for i in 0..nu - 1 {
                    if cell(i, j).is_none() {
                        continue;
                    }
                    for tri in SurfaceGrid::cell_triangles(i, j) {
                        let pts: Vec<Point3> = tri
                            .iter()
                            .map(|&(a, b)| g.point(a, b).unwrap_or_default())
                            .collect();
                        let pts = match &clip {
                            Some(slab) => slab.clip_polygon(&pts),
                            None => pts,
                        };
                        if pts.len() < 3 {
                            continue;
                        }
                        let v: Vec<Point3> =
                            pts.iter().map(|p| view.to_view(map.apply(*p))).collect();
                        // A z-cut cell can be a polygon of up to five corners: a fan of
                        // triangles, each near-clipped.
                        for k in 1..v.len() - 1 {
                            push_view_triangle(&view, [v[0], v[k], v[k + 1]], face(i, j), &mut out);
                        }
                    }
                }
                out
            })
            .collect();
        screen.triangles.extend(rows.into_iter().flatten());
    }
    let iso = s.style.has_lines();
    let along_u = iso && matches!(s.lines, IsoLines::Both | IsoLines::AlongU);
    let along_v = iso && matches!(s.lines, IsoLines::Both | IsoLines::AlongV);
    // One iso segment: its faces and its layer (back only if every cell beside it faces away).
    let seg = |a: (usize, usize), b: (usize, usize), cells: [(usize, usize, bool); 2]| {
        let (pa, pb) = (g.point(a.0, a.1)?, g.point(b.0, b.1)?);
        let (pa, pb) = match &clip {
            Some(slab) => clip_segment(pa, pb, slab)?,
            None => (pa, pb),
        };
        let mut faces = [NO_FACE; 2];
        let mut any = false;
        let mut all_back = true;
        for (k, &(i, j, exists)) in cells.iter().enumerate() {
            if let Some(front) = exists.then(|| cell(i, j)).flatten() {
                faces[k] = face(i, j);
                any = true;
                all_back &= !front;
            }
        }
        let style = if any && all_back {
            back_style
        } else {
            front_style
        };
        let e = project_segment(&view, map.apply(pa), map.apply(pb), faces)?;
        Some((e, style))
    };
    let rows: Vec<Vec<(ScreenEdge, u32)>> = (0..nv)
        .into_par_iter()
        .map(|j| {
            let mut out = Vec::new();
            if along_u {
                for i in 0..nu - 1 {
                    let below = (i, j.wrapping_sub(1), j > 0);
                    out.extend(seg((i, j), (i + 1, j), [below, (i, j, true)]));
                }
            }
            if along_v && j + 1 < nv {
                for i in 0..nu {
                    let left = (i.wrapping_sub(1), j, i > 0);
                    out.extend(seg((i, j), (i, j + 1), [left, (i, j, true)]));
                }
            }
            out
        })
        .collect();
    for (e, style) in rows.into_iter().flatten() {
        screen.push_edge(e, style, false);
    }
    if bentover && iso && s.lines != IsoLines::None {
        for (a, b, faces) in folds(g, map, &view, face) {
            let Some((pa, pb)) = (match &clip {
                Some(slab) => clip_segment(a, b, slab),
                None => Some((a, b)),
            }) else {
                continue;
            };
            if let Some(e) = project_segment(&view, map.apply(pa), map.apply(pb), faces) {
                screen.push_edge(e, front_style, false);
            }
        }
    }
}

/// The folds of a grid: the diagonal `(i, j)–(i+1, j+1)` (the split of
/// [`SurfaceGrid::cell_triangles`]) of every cell whose two triangles face opposite ways from
/// the viewer, with the cell's face (its own triangles never hide it).
fn folds(
    g: &SurfaceGrid,
    map: &BoxMap,
    view: &View,
    face: impl Fn(usize, usize) -> u32,
) -> Vec<(Point3, Point3, [u32; 2])> {
    let (nu, nv) = g.size();
    let mut out = Vec::new();
    for j in 0..nv - 1 {
        for i in 0..nu - 1 {
            if !g.cell_defined(i, j) {
                continue;
            }
            let facing = |tri: [(usize, usize); 3]| {
                let p = tri.map(|(a, b)| map.apply(g.point(a, b).unwrap_or_default()));
                let n = (p[1] - p[0]).cross(p[2] - p[0]);
                n.dot(view.toward_viewer((p[0] + p[1] + p[2]) * (1.0 / 3.0)))
            };
            let [t1, t2] = SurfaceGrid::cell_triangles(i, j);
            let (f1, f2) = (facing(t1), facing(t2));
            if f1 * f2 < 0.0 {
                let (a, b) = (g.point(i, j), g.point(i + 1, j + 1));
                if let (Some(a), Some(b)) = (a, b) {
                    out.push((a, b, [face(i, j), NO_FACE]));
                }
            }
        }
    }
    out
}

/// gnuplot's `cntrparam levels auto n` (contour.c): the step is the tic step gnuplot would
/// choose for the data's z extent aiming at `2 (n + 1)` tics, and the levels are its multiples
/// above the one at or below `zmin`, up to `zmax`.
fn gnuplot_auto_levels(n: usize, zmin: f64, zmax: f64) -> Vec<f64> {
    match TicStep::for_span_aiming(zmax - zmin, 2.0 * (n as f64 + 1.0)) {
        Some(step) => step
            .tics(zmin, zmax)
            .into_iter()
            .filter(|z| *z > zmin)
            .collect(),
        None => Vec::new(),
    }
}

/// gnuplot's corner poles (`draw_3d_graphbox`): at each corner of the base (those with a border
/// vertical are left out by the caller), a vertical from the base plane to the highest surface corner standing over it (box
/// space), when a drawn surface's grid corner lies on that corner of the x and y ranges and in
/// the z range.
fn corner_poles(
    surfaces: &[SurfacePlot],
    map: &BoxMap,
    _view: &View,
    z_clipped: bool,
) -> Vec<[Point3; 2]> {
    let base = map.apply(Point3::new(0.0, 0.0, map.base_z())).z;
    // [x side][y side] → (lowest, highest) box z over that corner, from the base plane.
    let mut extent = [[(base, base); 2]; 2];
    let tol = |lo: f64, hi: f64| 1e-8 * (hi - lo).abs().max(1e-300);
    let side = |v: f64, lo: f64, hi: f64| {
        if (v - lo).abs() <= tol(lo, hi) {
            Some(0)
        } else if (v - hi).abs() <= tol(lo, hi) {
            Some(1)
        } else {
            None
        }
    };
    for s in surfaces.iter().filter(|s| s.lines != IsoLines::None) {
        let (nu, nv) = s.grid.size();
        for (i, j) in [(0, 0), (nu - 1, 0), (0, nv - 1), (nu - 1, nv - 1)] {
            let Some(p) = s.grid.point(i, j) else {
                continue;
            };
            let in_z = (map.lo.z.min(map.hi.z)..=map.lo.z.max(map.hi.z)).contains(&p.z);
            if z_clipped && !in_z {
                continue;
            }
            let (Some(a), Some(b)) = (side(p.x, map.lo.x, map.hi.x), side(p.y, map.lo.y, map.hi.y))
            else {
                continue;
            };
            let z = map.apply(p).z;
            let e = &mut extent[a][b];
            *e = (e.0.min(z), e.1.max(z));
        }
    }
    let corner = |a: usize, b: usize| {
        let c = map.apply(Point3::new(
            [map.lo.x, map.hi.x][a],
            [map.lo.y, map.hi.y][b],
            map.lo.z,
        ));
        (c.x, c.y)
    };
    let corners = [(0, 0), (1, 0), (1, 1), (0, 1)];
    corners
        .iter()
        .filter_map(|&(a, b)| {
            let (lo, hi) = extent[a][b];
            let (x, y) = corner(a, b);
            (hi > lo).then(|| [Point3::new(x, y, lo), Point3::new(x, y, hi)])
        })
        .collect()
}

fn add_contours(
    screen: &mut ScreenScene,
    surfaces: &[SurfacePlot],
    map: &BoxMap,
    c: &ContourOptions,
    (gnuplot_levels, first_linetype): (bool, Option<usize>),
    (diagonal, base_unhidden): (Diagonal, bool),
) -> Result<Vec<f64>> {
    // Automatic levels come from the data's z extent (within the z range), not from the box,
    // which is widened to tick values.
    let (mut zmin, mut zmax) = (f64::INFINITY, f64::NEG_INFINITY);
    for (lo, hi) in surfaces
        .iter()
        .filter(|s| s.contours)
        .filter_map(|s| s.grid.bounds())
    {
        zmin = zmin.min(lo.z);
        zmax = zmax.max(hi.z);
    }
    let (zmin, zmax) = if zmin < zmax {
        (zmin.max(map.lo.z), zmax.min(map.hi.z))
    } else {
        (map.lo.z, map.hi.z)
    };
    let values = match (&c.levels, gnuplot_levels) {
        (Levels::Auto(n), true) => gnuplot_auto_levels(*n, zmin, zmax),
        (levels, _) => levels.values(zmin, zmax)?,
    };
    let values: Vec<f64> = values
        .into_iter()
        .filter(|l| (map.lo.z..=map.hi.z).contains(l))
        .collect();
    let lines: Vec<ContourLine> = surfaces
        .iter()
        .filter(|s| s.contours)
        .flat_map(|s| contour_lines_split(&s.grid, &values, diagonal))
        .collect();
    // As gnuplot's: a level no line is drawn at has no pen and no key entry.
    let levels: Vec<f64> = values
        .into_iter()
        .filter(|l| lines.iter().any(|line| line.level == *l))
        .collect();
    let base_z = map.apply(Point3::new(0.0, 0.0, map.base_z())).z;
    let mut pens = crate::plot::PenBook::default();
    let mut layer = |k: usize| -> (String, Pen) {
        if let (true, Some(lt)) = (c.per_level, first_linetype) {
            let color = crate::plot::linetype_color(lt + levels.len() - 1 - k);
            (
                format!("contour {}", crate::expr::format_g(levels[k], 6)),
                pens.pen(color, 0.25),
            )
        } else if c.per_level {
            (
                format!("contour {}", crate::expr::format_g(levels[k], 6)),
                Pen {
                    number: 2 + k as u32,
                    color: PALETTE[k % PALETTE.len()],
                    width: 0.25,
                },
            )
        } else {
            (
                "contours".into(),
                Pen {
                    number: 2,
                    color: PALETTE[0],
                    width: 0.25,
                },
            )
        }
    };
    let styles: Vec<u32> = (0..levels.len())
        .map(|k| {
            let (name, pen) = layer(k);
            screen.style(&name, &pen)
        })
        .collect();
    for line in lines {
        let k = levels.iter().position(|l| *l == line.level).unwrap_or(0);
        let style = styles[k];
        let pts: Vec<Point3> = line.points.iter().map(|p| map.apply(*p)).collect();
        // `unhidden`: drawn over everything (on the screen as they project), not through the
        // hidden-line pass.
        let mut draw = |pts: &[Point3], closed: bool, unhidden: bool| {
            if unhidden {
                let view = screen.view;
                let mut line: Vec<Point2> = pts
                    .iter()
                    .filter_map(|p| view.project(*p).map(|q| q.truncate()))
                    .collect();
                if closed && line.len() > 2 {
                    line.push(line[0]);
                }
                if line.len() >= 2 {
                    screen.texts.push((style, vec![line]));
                }
                return;
            }
            for w in pts.windows(2) {
                screen.push_segment(w[0], w[1], [NO_FACE; 2], style);
            }
            if closed && pts.len() > 2 {
                screen.push_segment(pts[pts.len() - 1], pts[0], [NO_FACE; 2], style);
            }
        };
        if matches!(c.place, ContourPlace::Surface | ContourPlace::Both) {
            draw(&pts, line.closed, false);
        }
        if matches!(c.place, ContourPlace::Base | ContourPlace::Both) {
            let flat: Vec<Point3> = pts.iter().map(|p| Point3::new(p.x, p.y, base_z)).collect();
            if c.smooth && flat.len() >= 4 {
                let smooth = if line.closed {
                    bspline_closed(&flat, 1e-3)?
                } else {
                    bspline(&flat, 1e-3)?
                };
                draw(&smooth, false, base_unhidden);
            } else {
                draw(&flat, line.closed, base_unhidden);
            }
        }
    }
    Ok(levels)
}

#[cfg(test)]
mod tests;
