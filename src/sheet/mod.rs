//! Technical drawing sheets: standard views of a model at one true scale on an ISO 5457 sheet
//! with an ISO 7200 title block, lines after ISO 128.
//!
//! ```text
//! Scene ─▶ for each view: render::project_scene ─▶ split_screen ─▶ assemble_mapped (true scale)
//!        └▶ layout: grid cells by projection method, one scale (ISO 5455), even gaps
//! frame (ISO 5457) + title block (ISO 7200) + views ─▶ Drawing with layers
//!   visible (0.5 mm), hidden (0.25 mm, dashed 3 / 0.75 mm), frame (0.7 mm), title (0.35 mm)
//! ```
//!
//! Line types after ISO 128-2 / 128-20: visible edges are continuous wide lines, hidden edges
//! dashed narrow lines (type 02: dashes 12 d long with gaps of 3 d, d the line width), the frame
//! and the title block's outline wide (0.7 mm) and the title block's dividers and lettering
//! narrow. Each line type has its own layer, so that a plotter takes one pen for each. Where a
//! hidden piece lies along a visible line (the back edges of a box seen face-on) the visible line
//! has priority and the hidden piece is left out, as ISO 128 asks.

mod frame;
mod overlap;
mod title_block;
mod views;

pub use frame::{SheetFormat, SheetSize};
pub use title_block::{TitleBlock, TitleFields};
pub use views::{parse_views, Method, ViewName};

use crate::drawing::scale::{self, Scale, ScaleChoice, Units};
use crate::drawing::{Color, Drawing, Pen, Polyline};
use crate::error::{Error, Result};
use crate::geom::{Point2, Point3, Transform2};
use crate::render::{self, HiddenMode, RenderOptions, RenderStats};
use crate::scene::Scene;
use crate::view::View;

/// Smallest gap between two views and between a view and the drawing area's edge, mm.
pub const MIN_GAP: f64 = 10.0;

/// Options of [`make_sheet`].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct SheetOptions {
    /// The views, in any order (default front, top, the side view and iso).
    pub views: Vec<ViewName>,
    /// First- or third-angle placement. Default: `Method::First`.
    pub method: Method,
    /// The scale of every view. Default: `ScaleChoice::Auto`.
    pub scale: ScaleChoice,
    /// Units of the model's coordinates. Default: `Units::Millimetre`.
    pub units: Units,
    /// Sheet size and orientation. Default: `SheetFormat::standard(SheetSize::A3)`.
    pub format: SheetFormat,
    /// Draw hidden edges (dashed) on the `hidden` layer. Default: `true`.
    pub hidden: bool,
    /// The title block's fields. Default: `TitleFields::default()`.
    pub fields: TitleFields,
    /// The pictorial (isometric) view's own scale, lettered below it (ISO 5455 allows a view
    /// its own stated scale); `None`: the scale of the other views. Default: `None`.
    pub iso_scale: Option<Scale>,
}

/// One builder a field, for the fields no other method sets.
impl SheetOptions {
    /// With [`SheetOptions::views`].
    #[must_use]
    pub fn with_views(mut self, views: Vec<ViewName>) -> Self {
        self.views = views;
        self
    }

    /// With [`SheetOptions::method`].
    #[must_use]
    pub fn with_method(mut self, method: Method) -> Self {
        self.method = method;
        self
    }

    /// With [`SheetOptions::scale`].
    #[must_use]
    pub fn with_scale(mut self, scale: ScaleChoice) -> Self {
        self.scale = scale;
        self
    }

    /// With [`SheetOptions::units`].
    #[must_use]
    pub fn with_units(mut self, units: Units) -> Self {
        self.units = units;
        self
    }

    /// With [`SheetOptions::format`].
    #[must_use]
    pub fn with_format(mut self, format: SheetFormat) -> Self {
        self.format = format;
        self
    }

    /// With [`SheetOptions::hidden`].
    #[must_use]
    pub fn with_hidden(mut self, hidden: bool) -> Self {
        self.hidden = hidden;
        self
    }

    /// With [`SheetOptions::fields`].
    #[must_use]
    pub fn with_fields(mut self, fields: TitleFields) -> Self {
        self.fields = fields;
        self
    }

    /// With [`SheetOptions::iso_scale`].
    #[must_use]
    pub fn with_iso_scale(mut self, iso_scale: Option<Scale>) -> Self {
        self.iso_scale = iso_scale;
        self
    }
}

impl Default for SheetOptions {
    /// Front, top, left (side) and isometric in first angle, auto scale, mm, A3 landscape,
    /// hidden edges dashed.
    fn default() -> Self {
        Self {
            views: vec![
                ViewName::Front,
                ViewName::Top,
                ViewName::Left,
                ViewName::Iso,
            ],
            method: Method::First,
            scale: ScaleChoice::Auto,
            units: Units::Millimetre,
            format: SheetFormat::standard(SheetSize::A3),
            hidden: true,
            fields: TitleFields::default(),
            iso_scale: None,
        }
    }
}

/// The pens of the sheet's layers: visible, hidden, frame, title.
pub fn pens() -> [(&'static str, Pen); 4] {
    let pen = |number, width| Pen {
        number,
        color: Color::BLACK,
        width,
    };
    [
        ("visible", pen(1, 0.5)),
        ("hidden", pen(2, 0.25)),
        ("frame", pen(3, 0.7)),
        ("title", pen(4, 0.35)),
    ]
}

/// The ISO 128-2 dashed line (type 02) for a line of width `d`: dash 12 d, gap 3 d.
pub fn iso_dash(d: f64) -> Vec<f64> {
    vec![12.0 * d, 3.0 * d]
}

/// One view as placed on the sheet.
#[derive(Debug, Clone, PartialEq)]
pub struct PlacedView {
    /// Which view.
    pub name: ViewName,
    /// Its (column, row) cell: the front view is (0, 0), rows grow downward.
    pub cell: (i32, i32),
    /// The model's outline box on paper, mm.
    pub paper_box: (Point2, Point2),
    /// The screen-to-paper map used.
    pub map: Transform2,
    /// Counts of its hidden-line pass.
    pub stats: RenderStats,
}

/// A finished sheet.
#[derive(Debug, Clone, PartialEq)]
pub struct Sheet {
    /// The page drawing.
    pub drawing: Drawing,
    /// The scale of the views.
    pub scale: Scale,
    /// The views.
    pub views: Vec<PlacedView>,
    /// Notes for the user (shrunk title fields, missing glyphs).
    pub notes: Vec<String>,
    /// Hidden length left out because a visible line covers it, mm.
    pub hidden_under_visible: f64,
}

/// Height of a view's own stated scale, mm (ISO 3098).
pub const STATED_SCALE_HEIGHT: f64 = 3.5;

/// A view's own scale lettered centred below its box (`paper_box`), 2.5 mm under it: inside the
/// gap of at least [`MIN_GAP`] that separates it from the next view or the area's edge.
fn stated_scale(scale: Scale, (lo, hi): (Point2, Point2)) -> Result<Vec<Polyline>> {
    use crate::text::{Anchor, HAlign, StrokeFont, VAlign};
    let at = Point2::new(0.5 * (lo.x + hi.x), lo.y - 2.5);
    let strokes = StrokeFont::roman_simplex().layout(
        &scale.to_string(),
        STATED_SCALE_HEIGHT,
        at,
        Anchor::new(HAlign::Centre, VAlign::Top),
        0.0,
    )?;
    Ok(strokes.into_iter().map(Polyline::open).collect())
}

/// World-space points of a scene: model vertices after their transforms, and free lines.
fn world_points(scene: &Scene) -> Vec<Point3> {
    let mut out = Vec::new();
    for m in &scene.models {
        out.extend(m.mesh.vertices().iter().map(|v| m.transform.apply(*v)));
    }
    out.extend(scene.lines.iter().flat_map(|l| l.points.iter().copied()));
    out
}

fn box_of(points: impl Iterator<Item = Point2>) -> Option<(Point2, Point2)> {
    points.fold(None, |acc, p| match acc {
        None => Some((p, p)),
        Some((lo, hi)) => Some((lo.min(p), hi.max(p))),
    })
}

/// Draws the sheet.
///
/// ```
/// use trazo::geom::Transform3;
/// use trazo::model::unit_cube;
/// use trazo::scene::{Model, Scene};
/// use trazo::sheet::{make_sheet, SheetOptions};
///
/// // A 40 mm cube: front, top, left and isometric views on A3, at the largest standard scale.
/// let cube = Model::new("cube", unit_cube()).with_transform(Transform3::scale(40.0, 40.0, 40.0));
/// let sheet = make_sheet(&Scene::new().with_model(cube), &SheetOptions::default())?;
/// assert_eq!(sheet.scale.to_string(), "2:1");
/// let front = &sheet.views[0];
/// let width = front.paper_box.1.x - front.paper_box.0.x;
/// assert!((width - 80.0).abs() < 1e-9, "40 mm at 2:1");
/// assert!(sheet.drawing.layer("hidden").is_some() && sheet.drawing.layer("title").is_some());
/// # Ok::<(), trazo::Error>(())
/// ```
///
/// # Errors
/// [`Error::Invalid`] for a model with no extent, an empty view list, views that do not fit at
/// the requested scale (naming the largest standard scale that fits), or a title block value
/// too long for its field.
pub fn make_sheet(scene: &Scene, options: &SheetOptions) -> Result<Sheet> {
    if options.views.is_empty() {
        return Err(Error::invalid("views", "no views: give at least one"));
    }
    let points = world_points(scene);
    let (lo, hi) = model_extent(&points)?;
    let (frame_lo, frame_hi) = options.format.frame();
    let area_lo = Point2::new(frame_lo.x, frame_lo.y + title_block::HEIGHT);
    let arrangement = Arrangement {
        views: plan_views(&points, lo, hi, options)?,
        iso_f: options.iso_scale.map(|s| s.mm_per_unit(options.units)),
        area_lo,
        area_hi: frame_hi,
    };
    let scale = arrangement.choose_scale(options)?;

    let (w, h) = options.format.dimensions();
    let mut drawing = Drawing::new(w, h);
    for (name, pen) in pens() {
        let layer = drawing.layer_mut(name, pen.clone());
        if name == "hidden" {
            layer.dash = iso_dash(pen.width);
        }
    }
    let (placed, visible_lines, hidden_lines) =
        arrangement.render_views(scene, scale.mm_per_unit(options.units), options)?;
    let (hidden_lines, hidden_under_visible) =
        overlap::drop_covered(&hidden_lines, &visible_lines, 1e-3);
    let mut layer_lines = |name: &str, lines: Vec<Polyline>| {
        if let Some(layer) = drawing.layers.iter_mut().find(|l| l.name == name) {
            layer.polylines = lines;
        }
    };
    layer_lines("visible", visible_lines);
    layer_lines("hidden", hidden_lines);
    layer_lines("frame", options.format.frame_lines());
    let block = TitleBlock {
        fields: options.fields.clone(),
        scale: scale.to_string(),
        size: options.format.size.to_string(),
        units: options.units.to_string(),
        method: options.method,
    };
    let drawn = block.draw(Point2::new(frame_hi.x, frame_lo.y))?;
    let mut title_lines = drawn.lines;
    if let Some(iso_scale) = options.iso_scale {
        for v in placed.iter().filter(|v| v.name.is_pictorial()) {
            title_lines.extend(stated_scale(iso_scale, v.paper_box)?);
        }
    }
    layer_lines("title", title_lines);
    if let Some(frame) = drawing.layers.iter_mut().find(|l| l.name == "frame") {
        frame.polylines.push(drawn.outline);
    }
    if !options.hidden {
        drawing.layers.retain(|l| l.name != "hidden");
    }
    Ok(Sheet {
        drawing,
        scale,
        views: placed,
        notes: drawn.notes,
        hidden_under_visible,
    })
}

/// The model's bounding box; errors for non-finite points, no points or no extent (all the
/// points coincide, relative to their size).
fn model_extent(points: &[Point3]) -> Result<(Point3, Point3)> {
    if points.iter().any(|p| !p.is_finite()) {
        return Err(Error::invalid("model", "non-finite coordinates"));
    }
    let (lo, hi) = points
        .iter()
        .fold(None, |acc: Option<(Point3, Point3)>, p| {
            Some(acc.map_or((*p, *p), |(lo, hi)| (lo.min(*p), hi.max(*p))))
        })
        .ok_or_else(|| {
            Error::invalid(
                "model",
                "the model has no extent (it has no points): nothing to draw",
            )
        })?;
    let size = hi - lo;
    if size.max_element() <= 1e-12 * lo.abs().max(hi.abs()).max_element().max(1.0) {
        return Err(Error::invalid(
            "model",
            "the model has no extent (all its points coincide): nothing to draw at a scale",
        ));
    }
    Ok((lo, hi))
}

/// One view before placing: which, its camera, the model's box on its screen and its cell.
type PlannedView = (ViewName, View, (Point2, Point2), (i32, i32));

/// Each view of `options.views` with its screen box (of the model's `points`) and its cell.
fn plan_views(
    points: &[Point3],
    lo: Point3,
    hi: Point3,
    options: &SheetOptions,
) -> Result<Vec<PlannedView>> {
    let mut planned = Vec::new();
    for &name in &options.views {
        let view = name.view(lo, hi)?;
        let b = box_of(
            points
                .iter()
                .filter_map(|p| view.project(*p))
                .map(|s| s.truncate()),
        )
        .unwrap_or((Point2::ZERO, Point2::ZERO));
        planned.push((
            name,
            view,
            b,
            views::cell(name, options.method, &options.views),
        ));
    }
    Ok(planned)
}

/// Column widths or row heights on paper (mm), by cell column or row, in order.
type Bands = Vec<(i32, f64)>;

/// The planned views and the drawing area they share (inside the frame, above the title
/// block): how much room they need at a scale, and where each goes.
struct Arrangement {
    views: Vec<PlannedView>,
    /// Paper mm per model unit of the pictorial views when they have their own scale.
    iso_f: Option<f64>,
    area_lo: Point2,
    area_hi: Point2,
}

impl Arrangement {
    /// Paper millimetres per model unit of view `name` when the others are drawn at `f`.
    fn factor(&self, name: ViewName, f: f64) -> f64 {
        match self.iso_f {
            Some(k) if name.is_pictorial() => k,
            _ => f,
        }
    }

    /// Column widths and row heights on paper (mm) with the views at `f`: each the largest of
    /// the views in it.
    fn bands(&self, f: f64) -> (Bands, Bands) {
        let mut columns: Bands = Vec::new();
        let mut rows: Bands = Vec::new();
        for (name, _, (a, b), (c, r)) in &self.views {
            let k = self.factor(*name, f);
            let grow =
                |list: &mut Bands, key: i32, v: f64| match list.iter_mut().find(|(k, _)| *k == key)
                {
                    Some(e) => e.1 = e.1.max(v),
                    None => list.push((key, v)),
                };
            grow(&mut columns, *c, (b.x - a.x) * k);
            grow(&mut rows, *r, (b.y - a.y) * k);
        }
        columns.sort_by_key(|(k, _)| *k);
        rows.sort_by_key(|(k, _)| *k);
        (columns, rows)
    }

    /// The width and height the views need at `f`, with [`MIN_GAP`] around each band.
    fn needed(&self, f: f64) -> (f64, f64) {
        let (columns, rows) = self.bands(f);
        let sum = |list: &[(i32, f64)]| list.iter().map(|(_, w)| w).sum::<f64>();
        (
            sum(&columns) + (columns.len() + 1) as f64 * MIN_GAP,
            sum(&rows) + (rows.len() + 1) as f64 * MIN_GAP,
        )
    }

    /// The drawing area's size.
    fn avail(&self) -> Point2 {
        self.area_hi - self.area_lo
    }

    /// Whether a needed size fits the drawing area (within rounding).
    fn fits(&self, (w, h): (f64, f64)) -> bool {
        let avail = self.avail();
        w <= avail.x * (1.0 + 1e-9) + 1e-9 && h <= avail.y * (1.0 + 1e-9) + 1e-9
    }

    /// The scale: the largest standard one that fits, or the one asked for when it fits.
    fn choose_scale(&self, options: &SheetOptions) -> Result<Scale> {
        let largest = scale::standard_scales()
            .into_iter()
            .rev()
            .find(|s| self.fits(self.needed(s.mm_per_unit(options.units))));
        let area_name = format!(
            "the drawing area of {} (inside the frame, above the title block)",
            options.format
        );
        Ok(match options.scale {
            ScaleChoice::Auto => largest.ok_or_else(|| {
                Error::invalid(
                    "scale",
                    format!("no standard scale fits the views in {area_name}"),
                )
            })?,
            ScaleChoice::Fixed(s) => {
                let need = self.needed(s.mm_per_unit(options.units));
                if !self.fits(need) {
                    let avail = self.avail();
                    return Err(scale::too_big_error_naming(
                        s,
                        need,
                        (avail.x, avail.y),
                        &area_name,
                        largest,
                    ));
                }
                s
            }
        })
    }

    /// Renders each view at `f` centred in its cell (the bands spread evenly over the area):
    /// the placed views, then the visible and the hidden lines of all of them on paper.
    fn render_views(
        &self,
        scene: &Scene,
        f: f64,
        options: &SheetOptions,
    ) -> Result<(Vec<PlacedView>, Vec<Polyline>, Vec<Polyline>)> {
        let (columns, rows) = self.bands(f);
        let avail = self.avail();
        let sum_w: f64 = columns.iter().map(|(_, w)| w).sum();
        let sum_h: f64 = rows.iter().map(|(_, h)| h).sum();
        let gap_x = (avail.x - sum_w) / (columns.len() + 1) as f64;
        let gap_y = (avail.y - sum_h) / (rows.len() + 1) as f64;
        let mut placed = Vec::new();
        let mut visible_lines: Vec<Polyline> = Vec::new();
        let mut hidden_lines: Vec<Polyline> = Vec::new();
        for &(name, view, (a, b), cell) in &self.views {
            let cx = band_centre(&columns, cell.0, self.area_lo.x, gap_x, 1.0);
            let cy = band_centre(&rows, cell.1, self.area_hi.y, gap_y, -1.0);
            let mid = (a + b) * 0.5;
            let k = self.factor(name, f);
            let map = Transform2::translation(-mid.x, -mid.y)
                .then(Transform2::scale(k, k))
                .then(Transform2::translation(cx, cy));
            let render_options =
                RenderOptions::default()
                    .with_view(view)
                    .with_hidden(if options.hidden {
                        HiddenMode::Dashed
                    } else {
                        HiddenMode::Remove
                    });
            let screen = render::project_scene(scene, &render_options)?;
            let visible = render::split_screen(&screen, &|_, _| {}).into();
            let rendered = render::assemble_mapped(&screen, &visible, &render_options, &map);
            for layer in rendered.drawing.layers {
                if layer.name == "hidden" {
                    hidden_lines.extend(layer.polylines);
                } else {
                    visible_lines.extend(layer.polylines);
                }
            }
            placed.push(PlacedView {
                name,
                cell,
                paper_box: (map.apply(a), map.apply(b)),
                map,
                stats: rendered.stats,
            });
        }
        Ok((placed, visible_lines, hidden_lines))
    }
}

/// The centre of band `key` in `list`, laid out from `start` in direction `sign` with `gap`
/// before, between and after the bands.
fn band_centre(list: &[(i32, f64)], key: i32, start: f64, gap: f64, sign: f64) -> f64 {
    let mut at = start + sign * gap;
    for (k, w) in list {
        if *k == key {
            return at + sign * w / 2.0;
        }
        at += sign * (w + gap);
    }
    at
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Transform3;
    use crate::model::unit_cube;
    use crate::scene::Model;

    fn cube_scene(edge: f64) -> Scene {
        let cube =
            Model::new("cube", unit_cube()).with_transform(Transform3::scale(edge, edge, edge));
        Scene::new().with_model(cube)
    }

    fn width((lo, hi): (Point2, Point2)) -> f64 {
        hi.x - lo.x
    }

    #[test]
    fn the_isometric_view_takes_its_own_stated_scale() {
        let scene = cube_scene(100.0);
        let base = SheetOptions {
            views: vec![ViewName::Front, ViewName::Iso],
            scale: ScaleChoice::Fixed("1:2".parse().unwrap()),
            format: SheetFormat::standard(SheetSize::A4),
            ..SheetOptions::default()
        };
        let same = make_sheet(&scene, &base).unwrap();
        let own = make_sheet(
            &scene,
            &SheetOptions {
                iso_scale: Some("1:5".parse().unwrap()),
                ..base.clone()
            },
        )
        .unwrap();
        let view = |s: &Sheet, name: ViewName| s.views.iter().find(|v| v.name == name).cloned();
        let (front, iso) = (
            view(&own, ViewName::Front).unwrap(),
            view(&own, ViewName::Iso).unwrap(),
        );
        assert!((width(front.paper_box) - 50.0).abs() < 1e-9);
        let iso_same = view(&same, ViewName::Iso).unwrap();
        let ratio = width(iso.paper_box) / width(iso_same.paper_box);
        assert!((ratio - 0.4).abs() < 1e-9, "1:5 against 1:2: {ratio}");
        assert_eq!(
            own.scale.to_string(),
            "1:2",
            "the title block keeps the views' scale"
        );
        // The stated scale is lettered just below the isometric view, inside its gap.
        let title = |s: &Sheet| s.drawing.layer("title").unwrap().polylines.clone();
        let extra: Vec<Polyline> = title(&own)
            .into_iter()
            .filter(|l| !title(&same).contains(l))
            .collect();
        assert!(extra.len() >= 3, "strokes of '1:5': {}", extra.len());
        let (lo, hi) = iso.paper_box;
        for p in extra.iter().flat_map(|l| l.points.iter()) {
            assert!(p.x > lo.x && p.x < hi.x, "{p:?} beside the view");
            assert!(
                p.y <= lo.y - 2.5 + 1e-9 && p.y >= lo.y - 2.5 - 3.5 - 1e-9,
                "{p:?}"
            );
        }
        assert!(title(&same).len() < title(&own).len());
        // An isometric scale that does not fit is the too-big error.
        let err = make_sheet(
            &scene,
            &SheetOptions {
                iso_scale: Some("5:1".parse().unwrap()),
                ..base
            },
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("at 1:2 the drawing needs"), "{err}");
    }
}
