//! The steps of [`splot`](super::splot) around the surfaces' own primitives: the box fitted
//! to the data and ranges, each surface's styles, then on the screen the point styles, the
//! axes and border, the key, and the dashes of the finished layers.

use super::page::{add_axes, add_axis_labels, add_key, level_style, AxisLabelPlacement};
use super::styles::{self, HiddenMark};
use super::{
    add_grid, border, corner_poles, key, range_of, ticslevel_of, GnuplotFrame, IsoLines,
    SplotOptions, SurfacePlot, ViewEqual, AXES, BACK, GRID, SURFACE,
};
use crate::drawing::Drawing;
use crate::error::{Error, Result};
use crate::geom::clip::ClipBox;
use crate::geom::{Point2, Point3, Transform2, Vector3};
use crate::hidden::NO_FACE;
use crate::plot::{CurveStyle, TicStep};
use crate::render::ScreenScene;
use crate::surface::axes::BoxMap;
use crate::view::View;

/// The box [`plan_box`] fits: its map to box space, the data units per box unit of a true
/// scale (1 without one), gnuplot's tic steps (with its placement) and the z range.
pub(super) struct BoxPlan {
    pub(super) map: BoxMap,
    pub(super) data_per_box_unit: f64,
    pub(super) tic_steps: Option<[Option<TicStep>; 3]>,
    pub(super) z: (f64, f64),
}

/// The box around the surfaces' defined points: the ranges given or autoscaled, the base
/// plane's gap fitted into the box height with gnuplot's placement, `set view equal` and a
/// true scale applied. Errors when no point is defined, for a range that is not finite, and
/// for a true scale with gnuplot's placement or a view scale.
pub(super) fn plan_box(surfaces: &[SurfacePlot], options: &SplotOptions) -> Result<BoxPlan> {
    let data = surfaces
        .iter()
        .filter_map(|s| s.grid.bounds())
        .reduce(|(l1, h1), (l2, h2)| (l1.min(l2), h1.max(h2)))
        .ok_or_else(|| Error::invalid("surface", "no defined point to draw"))?;
    let gnuplot = options.frame.is_some();
    // gnuplot's tic step comes from the range given, or else from the data's extent (before
    // the range is widened to it).
    let step = |given: Option<(f64, f64)>, lo: f64, hi: f64| {
        let (a, b) = given.unwrap_or_else(|| crate::plot::widened(lo, hi));
        TicStep::for_span(b - a)
    };
    let tic_steps = gnuplot.then(|| {
        [
            step(options.xrange, data.0.x, data.1.x),
            step(options.yrange, data.0.y, data.1.y),
            step(options.zrange, data.0.z, data.1.z),
        ]
    });
    let x = range_of(options.xrange, data.0.x, data.1.x, "x range", gnuplot)?;
    let y = range_of(options.yrange, data.0.y, data.1.y, "y range", gnuplot)?;
    let z = range_of(options.zrange, data.0.z, data.1.z, "z range", gnuplot)?;
    let ticslevel = ticslevel_of(options, z);
    // gnuplot fits the z range and the gap below it into the box height together (a plane
    // inside the range adds no gap).
    let scale_z = match options.frame {
        Some(_) => options.view.scale_z / (1.0 + ticslevel.max(0.0)),
        None => options.view.scale_z,
    };
    let map = BoxMap {
        lo: Point3::new(x.0, y.0, z.0),
        hi: Point3::new(x.1, y.1, z.1),
        scale_z,
        ticslevel,
        half: Vector3::ONE,
    };
    if options.scale.is_some() && options.frame.is_some() {
        return Err(Error::invalid(
            "scale",
            "a true scale and gnuplot's page placement exclude each other",
        ));
    }
    let map = match options.equal {
        ViewEqual::Off => map,
        equal => {
            let range = map.hi - map.lo;
            let longer = range.x.abs().max(range.y.abs());
            let mut m = map;
            m.half = Vector3::new(range.x.abs() / longer, range.y.abs() / longer, 1.0);
            if equal == ViewEqual::Xyz {
                // z at the scale of x and y, the ticslevel gap included in gnuplot's box.
                m.scale_z = range.z.abs() / longer;
            }
            m
        }
    };
    let (map, data_per_box_unit) = if options.scale.is_some() {
        if options.view.scale != 1.0 {
            return Err(Error::invalid(
                "view",
                format!(
                    "scale {}: a true --scale fixes the size on paper; leave the view's scale at 1",
                    options.view.scale
                ),
            ));
        }
        map.equal_units()
    } else {
        (map, 1.0)
    };
    Ok(BoxPlan {
        map,
        data_per_box_unit,
        tic_steps,
        z,
    })
}

/// The options' front style, and each surface's front and back styles: its own pens (on its
/// own layers, `surface N` and `surface N back`), or the options'.
pub(super) fn surface_styles(
    screen: &mut ScreenScene,
    surfaces: &[SurfacePlot],
    options: &SplotOptions,
) -> (u32, Vec<[u32; 2]>) {
    let front_style = screen.style(SURFACE, &options.pen);
    let back_style = options
        .back_pen
        .as_ref()
        .map(|p| screen.style(BACK, p))
        .unwrap_or(front_style);
    let styles = surfaces
        .iter()
        .map(|s| match &s.pens {
            Some((front, back)) => {
                let layer = format!("{SURFACE} {}", s.item);
                let f = screen.style(&layer, front);
                let b = if back == front {
                    f
                } else {
                    screen.style(&format!("{layer} back"), back)
                };
                [f, b]
            }
            None => [front_style, back_style],
        })
        .collect();
    (front_style, styles)
}

/// What the screen steps of [`splot`](super::splot) share once the box is fixed.
pub(super) struct Scene<'a> {
    pub(super) surfaces: &'a [SurfacePlot],
    pub(super) options: &'a SplotOptions,
    pub(super) map: &'a BoxMap,
    pub(super) view: View,
    /// The z range's slab, when a z range is given.
    pub(super) clip: Option<ClipBox<Point3>>,
    /// Each surface's front and back styles.
    pub(super) styles: &'a [[u32; 2]],
    /// The screen-to-page map of gnuplot's placement.
    pub(super) to_page: Option<Transform2>,
}

impl Scene<'_> {
    /// The marks of the point styles (points, linespoints, dots; those hidden3d must place
    /// returned) and the impulses, each surface's in its front style; `tic` is gnuplot's tic
    /// length on the page.
    pub(super) fn add_point_styles(&self, screen: &mut ScreenScene, tic: f64) -> Vec<HiddenMark> {
        let mut hidden_marks = Vec::new();
        for (s, [front, _]) in self.surfaces.iter().zip(self.styles) {
            match s.style {
                CurveStyle::Points | CurveStyle::LinesPoints | CurveStyle::Dots => {
                    let hidden = self.options.hidden3d;
                    hidden_marks.extend(styles::add_marks(
                        screen,
                        s,
                        self.map,
                        self.clip,
                        self.to_page,
                        tic,
                        *front,
                        hidden,
                    ));
                }
                CurveStyle::Impulses => {
                    styles::add_impulses(screen, s, self.map, self.clip, *front)
                }
                _ => {}
            }
        }
        hidden_marks
    }

    /// The axes with their tics (gnuplot's, with its steps, under its placement `frame`), the
    /// grid, the axis labels, and with gnuplot's placement the border and the corner poles.
    pub(super) fn add_box_axes(
        &self,
        screen: &mut ScreenScene,
        frame: Option<GnuplotFrame>,
        tic_steps: Option<[Option<TicStep>; 3]>,
    ) -> Result<()> {
        let (options, map, view) = (self.options, self.map, &self.view);
        let (page_w, page_h) = options.page.dimensions();
        let gnuplot_tics = tic_steps.map(|steps| (steps, &options.tics));
        let placement = frame.zip(self.to_page).map(|(f, m)| AxisLabelPlacement {
            scalers: f.scalers(page_w, page_h),
            tic: f.tic,
            char: (f.char_width, f.char_height),
            scale: options.view.scale,
            to_page: m,
            page: (page_w, page_h),
        });
        add_axes(screen, map, &options.pen, placement.as_ref(), gnuplot_tics)?;
        if let Some(steps) = tic_steps.filter(|_| options.grid.is_on()) {
            add_grid(screen, map, view, steps, options);
        }
        if let Some(placement) = &placement {
            add_axis_labels(screen, map, &options.axis_labels, placement)?;
        }
        if options.frame.is_some() {
            let style = screen.style(AXES, &options.pen);
            let drawn = self.surfaces.iter().any(|s| s.lines != IsoLines::None);
            let edges = border::border_segments(map, view, options.border, drawn);
            let poles = corner_poles(self.surfaces, map, view, self.clip.is_some())
                .into_iter()
                .filter(|[p, _]| !border::has_vertical(map, view, options.border, (p.x, p.y)));
            for [p, q] in edges.into_iter().chain(poles) {
                screen.push_segment(p, q, [NO_FACE; 2], style);
            }
        }
        Ok(())
    }

    /// The key: with gnuplot's placement its key of the surfaces' titles, the options' extra
    /// entries (in `front_style`) and the contour `levels` (when keyed per level); else trazo's
    /// key of the levels.
    pub(super) fn add_key(
        &self,
        screen: &mut ScreenScene,
        front_style: u32,
        levels: &[f64],
    ) -> Result<()> {
        let (options, surfaces) = (self.options, self.surfaces);
        let key_levels = match &options.contour {
            Some(c) if c.per_level => levels,
            _ => &[],
        };
        match options.frame.zip(self.to_page) {
            Some((frame, m))
                if !(key_levels.is_empty()
                    && options.key.is_empty()
                    && surfaces.iter().all(|s| s.title.is_none())) =>
            {
                let titles: Vec<(&str, u32, styles::KeySample)> = surfaces
                    .iter()
                    .zip(self.styles)
                    .filter_map(|(s, [front, _])| {
                        let kind = s.point_type.unwrap_or(s.item);
                        let sample = styles::KeySample::of(s, kind, frame.tic);
                        s.title.as_deref().map(|t| (t, *front, sample))
                    })
                    .chain(
                        options
                            .key
                            .iter()
                            .map(|t| (t.as_str(), front_style, styles::KeySample::Line)),
                    )
                    .collect();
                let (w, h) = options.page.dimensions();
                // A map (seen from straight above) has its key in the frame's corner, as a 2D
                // plot.
                let bounds = if options.view.rot_x == 0.0 {
                    self.map_bounds(m)
                } else {
                    frame.plot_bounds(w, h)
                };
                let levels: Vec<(String, u32)> = key_levels
                    .iter()
                    .rev()
                    // gnuplot's contour labels: `%8.3g`.
                    .map(|&l| {
                        let text = format!("{:>8}", crate::expr::format_g(l, 3));
                        (text, level_style(screen, l))
                    })
                    .collect();
                let placing = (&options.key_layout, bounds, (w, h));
                key::add_gnuplot_key(screen, &titles, &levels, (frame, m), placing)?;
            }
            None if !key_levels.is_empty() => add_key(screen, key_levels)?,
            _ => {}
        }
        Ok(())
    }

    /// A map's plot area on the page (by `m`): the bounds `[left, right, bottom, top]` of the
    /// box's top corners.
    fn map_bounds(&self, m: Transform2) -> [f64; 4] {
        let map = self.map;
        let (hx, hy) = (map.half.x, map.half.y);
        let corners: Vec<Point2> = [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
            .into_iter()
            .filter_map(|(x, y)| self.view.project(Point3::new(x, y, map.z_half())))
            .map(|p| m.apply(p.truncate()))
            .collect();
        let lo = corners
            .iter()
            .fold(Point2::splat(f64::INFINITY), |a, p| a.min(*p));
        let hi = corners
            .iter()
            .fold(Point2::splat(f64::NEG_INFINITY), |a, p| a.max(*p));
        [lo.x, hi.x, lo.y, hi.y]
    }
}

/// The dashes of the finished layers: the grid's as the options say, and each surface with
/// its own pens and a dash on its `surface N` layers.
pub(super) fn dash_layers(drawing: &mut Drawing, surfaces: &[SurfacePlot], options: &SplotOptions) {
    if let Some(layer) = drawing.layers.iter_mut().find(|l| l.name == GRID) {
        layer.dash = options.grid.dash.clone();
    }
    for s in surfaces
        .iter()
        .filter(|s| s.pens.is_some() && !s.dash.is_empty())
    {
        let own = format!("{SURFACE} {}", s.item);
        let back = format!("{own} back");
        for layer in drawing.layers.iter_mut() {
            if layer.name == own || layer.name == back {
                layer.dash.clone_from(&s.dash);
            }
        }
    }
}
