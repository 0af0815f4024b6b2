//! The steps of [`Session::draw_splot`]: each item sampled into its surfaces (pens, title and
//! point type on them), the page's [`SplotOptions`] from the settings, and log axes applied.

use super::{default_title, first_row_width, Item, Source, GRID};
use crate::error::{Error, Result};
use crate::geom::Point3;
use crate::gnuplot::data::{read_columns, Column};
use crate::gnuplot::session::Session;
use crate::gnuplot::settings::{Range, Settings, Style};
use crate::gnuplot::shapes::{default_columns, grid_from_blocks, matrix_grid, surface_table};
use crate::gnuplot::words::Cursor;
use crate::plot::{linetype_color, CurveStyle, PenBook};
use crate::surface::{
    ContourOptions, GnuplotFrame, GnuplotView, IsoLines, SplotOptions, SurfaceGrid, SurfacePlot,
};

/// An item's grid at a sample count along each direction (a data grid is the same at any).
type GridSampler = Box<dyn Fn(usize, usize) -> Result<SurfaceGrid>>;

/// What the items of one `splot` command share: its cursor (for errors), the settings, the
/// dummy names, the x and y ranges functions are sampled on and the u and v ranges of
/// parametric ones.
pub(super) struct SplotCommand<'a, 'c> {
    pub(super) c: &'a Cursor<'c>,
    pub(super) s: &'a Settings,
    pub(super) dummy: &'a [String; 2],
    pub(super) x_fun: (f64, f64),
    pub(super) y_fun: (f64, f64),
    pub(super) u: Range,
    pub(super) v: Range,
}

/// What the items of a `splot` add up to.
pub(super) struct SplotScene {
    pub(super) surfaces: Vec<SurfacePlot>,
    /// Whether an item is a function of x and y (its ranges then fix the box's).
    pub(super) any_function: bool,
    /// The items' tables, when the output is a table.
    pub(super) table_blocks: Vec<String>,
    pens: PenBook,
    /// gnuplot's linetype of the next item.
    line_number: usize,
    /// The linetype of the first item with contours: the contours' first colour.
    pub(super) contour_linetype: Option<usize>,
    /// Text at data points (`with labels`).
    pub(super) labels_3d: Vec<(Point3, String)>,
}

impl Default for SplotScene {
    fn default() -> Self {
        SplotScene {
            surfaces: Vec::new(),
            any_function: false,
            table_blocks: Vec::new(),
            pens: PenBook::default(),
            line_number: 1,
            contour_linetype: None,
            labels_3d: Vec::new(),
        }
    }
}

impl Session {
    /// Adds item `number` to the scene: text at data points, a table block, or its surfaces
    /// (after the check of its style) with its pens, title and point type.
    pub(super) fn add_splot_item(
        &mut self,
        command: &SplotCommand,
        scene: &mut SplotScene,
        number: usize,
        item: &Item,
    ) -> Result<()> {
        let (c, s) = (command.c, command.s);
        let bad = |e: Error| c.placed(item.at, e);
        let point_labels =
            matches!(&item.source, Source::Data { using: Some(u), .. } if u.len() >= 4);
        if item.style == Some(Style::Labels) && point_labels {
            // Text at data points: the points join the box's autoscaling as a surface
            // that draws nothing; the texts are drawn on the page afterwards.
            let (points, texts) = self.label_points(c, item, 3)?;
            if let Some(holder) = crate::gnuplot::labels::label_holder(&points).map_err(bad)? {
                let title = key_title(item);
                scene
                    .surfaces
                    .push(holder.with_item(number + 1, title.filter(|_| s.key)));
            }
            scene.labels_3d.extend(points.into_iter().zip(texts));
            scene.line_number += 1;
            return Ok(());
        }
        let sampler = self.grid_sampler(command, item, &mut scene.any_function)?;
        let (iu, iv) = s.isosamples;
        if self.sink.is_table() || s.table.is_some() {
            let grid = sampler(iu, iv).map_err(bad)?;
            let block = surface_table(scene.table_blocks.len(), &grid, s.zero);
            scene.table_blocks.push(block);
            return Ok(());
        }
        match item.style {
            Some(Style::Labels) => {
                self.note("with labels: contour labels are not drawn yet; item left out");
                return Ok(());
            }
            Some(Style::Pm3d) => {
                self.note("with pm3d: drawn as the surface's iso lines");
            }
            Some(Style::Curve(_)) | None => {}
            Some(_) => {
                return Err(c
                    .error_at(
                        item.at,
                        "splot draws lines, points and pm3d; not this style",
                    )
                    .into())
            }
        }
        let first = scene.surfaces.len();
        let surfaces = item_surfaces(s, item, &sampler).map_err(bad)?;
        scene.surfaces.extend(surfaces);
        self.dress_surfaces(s, scene, first, number, item);
        Ok(())
    }

    /// The item's grid sampler: a function of x and y (sampled evenly in the logarithm of a
    /// log axis), a parametric function of u and v, a matrix, or data columns `X:Y:Z` (mapped
    /// as `set mapping` says). Sets `any_function` for a function of x and y.
    fn grid_sampler(
        &self,
        command: &SplotCommand,
        item: &Item,
        any_function: &mut bool,
    ) -> Result<GridSampler> {
        let (c, s, dummy) = (command.c, command.s, command.dummy);
        let (x_fun, y_fun) = (command.x_fun, command.y_fun);
        let bad = |e: Error| c.placed(item.at, e);
        Ok(match &item.source {
            Source::Functions(exprs) if exprs.len() == 1 => {
                *any_function = true;
                let names = [dummy[0].as_str(), dummy[1].as_str()];
                let (text, at) = &exprs[0];
                let f = self.compile(c, text, *at, &names)?;
                let log = [s.axes.log[0], s.axes.log[1]];
                Box::new(move |nx, ny| {
                    crate::limits::check_grid(GRID, nx, ny)?;
                    let z = |a: f64, b: f64| f.eval(&[a, b]);
                    if log.iter().any(Option::is_some) {
                        // gnuplot samples a log axis evenly in its logarithm.
                        return crate::gnuplot::log3d::log_sampled(&z, x_fun, y_fun, log, (nx, ny));
                    }
                    SurfaceGrid::function(z, x_fun, y_fun, nx, ny)
                })
            }
            Source::Functions(exprs) => {
                let names = [dummy[0].as_str(), dummy[1].as_str()];
                let f = exprs
                    .iter()
                    .map(|(t, at)| self.compile(c, t, *at, &names))
                    .collect::<Result<Vec<_>>>()?;
                let u = command.u.both().unwrap_or((-5.0, 5.0));
                let v = command.v.both().unwrap_or((-5.0, 5.0));
                Box::new(move |nu, nv| {
                    crate::limits::check_grid(GRID, nu, nv)?;
                    let xyz = |a: f64, b: f64| {
                        let args = [a, b];
                        Point3::new(f[0].eval(&args), f[1].eval(&args), f[2].eval(&args))
                    };
                    SurfaceGrid::parametric(xyz, u, v, nu, nv)
                })
            }
            Source::Data {
                file, matrix: true, ..
            } => {
                let grid = matrix_grid(file).map_err(bad)?;
                Box::new(move |_, _| Ok(grid.clone()))
            }
            Source::Data {
                file,
                using,
                index,
                every,
                ..
            } => {
                let spherical = s.axes.mapping == crate::gnuplot::axes_settings::Mapping::Spherical;
                let wanted = if spherical && first_row_width(file) == Some(2) {
                    2
                } else {
                    3
                };
                let mut cols = using
                    .clone()
                    .unwrap_or_else(|| default_columns(file, wanted));
                if cols.len() == 1 {
                    cols.splice(0..0, [Column::Field(0), Column::Block]);
                }
                if cols.len() < 3 && !(spherical && cols.len() == 2) {
                    return Err(c
                        .error_at(item.at, "splot of data needs three columns: using X:Y:Z")
                        .into());
                }
                let blocks = read_columns(file, *index, every, &cols).map_err(bad)?;
                let blocks = s.axes.mapped_blocks(blocks);
                let grid = grid_from_blocks(&blocks).map_err(bad)?;
                Box::new(move |_, _| Ok(grid.clone()))
            }
        })
    }

    /// The item's number, pens and point type on each of its surfaces (from `first` on):
    /// gnuplot's linetype colours, with hidden3d the underside in the next linetype's (as
    /// `set hidden3d offset 1`), its title on the first. Moves the scene's linetype on.
    fn dress_surfaces(
        &self,
        s: &Settings,
        scene: &mut SplotScene,
        first: usize,
        number: usize,
        item: &Item,
    ) {
        let contours = s.contour.is_some();
        let titled = key_title(item).filter(|_| s.key);
        let own_line = scene.line_number;
        let linetype = item.props.linetype_of(own_line);
        let width = 0.25 * item.props.width_factor();
        let front = scene.pens.pen(item.props.color_of(own_line), width);
        let back = if s.hidden3d {
            scene.pens.pen(linetype_color(linetype + 1), width)
        } else {
            front.clone()
        };
        if contours
            && scene.contour_linetype.is_none()
            && scene.surfaces[first..].iter().any(|s| s.contours)
        {
            scene.contour_linetype = Some(linetype + 1);
        }
        // plot3d.c: the next item's linetype is one on, one more with contours, one more
        // with hidden3d (its underside's).
        scene.line_number += 1 + usize::from(contours) + usize::from(s.hidden3d);
        for (k, surface) in scene.surfaces.iter_mut().enumerate().skip(first) {
            surface.item = number + 1;
            surface.title = if k == first { titled.clone() } else { None };
            surface.pens = (!self.layout.page_pens).then(|| (front.clone(), back.clone()));
            surface.point_type = Some(item.props.point_type.unwrap_or(own_line));
            surface.dash = item.props.dash_mm();
            surface.point_size = item.props.point_size.unwrap_or(1.0);
        }
    }

    /// The page's options from the settings `s`: view (a map view at gnuplot's 1.425 times its
    /// scale), box ranges `ranges` (x, y, z), tics, labels, contours and their first linetype,
    /// key and frame, as the front end's layout adjusts them. Notes that `set key at` keeps
    /// its corner on 3D pages.
    pub(super) fn splot_page(
        &mut self,
        s: &Settings,
        [xrange, yrange, zrange]: [Option<(f64, f64)>; 3],
        contour_linetype: Option<usize>,
    ) -> SplotOptions {
        // gnuplot's map view is drawn at 1.425 times `set view map scale`.
        let view = if s.view_map {
            GnuplotView {
                scale: 1.425 * s.view.scale,
                ..s.view
            }
        } else {
            s.view
        };
        let options = SplotOptions {
            view,
            equal: s.view_equal,
            tics: s.tics.clone(),
            border: s.border,
            axis_labels: [&s.xlabel, &s.ylabel, &s.zlabel]
                .into_iter()
                .zip(s.axis_label_offsets)
                .map(|(l, offset)| l.clone().map(|l| (l, offset)))
                .collect::<Vec<_>>()
                .try_into()
                .unwrap_or_default(),
            perspective: None,
            hidden3d: s.hidden3d,
            bentover: s.bentover,
            xrange,
            yrange,
            zrange,
            ticslevel: s.ticslevel,
            grid: s.axes.grid.clone(),
            xyplane_at: s.axes.xyplane_at,
            contour: s.contour.map(|place| ContourOptions {
                place,
                levels: s.levels.clone(),
                per_level: true,
                smooth: s.smooth_contours,
            }),
            axes: true,
            page: self.sink.page_setup(),
            frame: Some(GnuplotFrame::svg(usize::from(s.title.is_some()))),
            contour_linetype,
            key_layout: s.key_layout(),
            ..SplotOptions::default()
        };
        if matches!(
            s.key_layout.at,
            Some(crate::plot::KeyAt::Graph(..) | crate::plot::KeyAt::First(..))
        ) {
            self.note("set key at graph|first: placed so on 2D pages; on 3D ones the key keeps its corner");
        }
        self.layout.splot_options(options)
    }

    /// The surfaces on the log axes of `set logscale`: their points in the logarithm, and
    /// each log axis's range and tics in `options` fitted to them.
    pub(super) fn log_axes(
        &mut self,
        s: &Settings,
        surfaces: &[SurfacePlot],
        options: &mut SplotOptions,
    ) -> Result<Vec<SurfacePlot>> {
        use crate::gnuplot::log3d;
        let log = s.axes.log;
        let surfaces = log3d::log_surfaces(surfaces, log)?;
        let names = ["x range", "y range", "z range"];
        for (k, base) in log.iter().enumerate() {
            let Some(base) = *base else { continue };
            let slot = match k {
                0 => &mut options.xrange,
                1 => &mut options.yrange,
                _ => &mut options.zrange,
            };
            let data = log3d::extent(&surfaces, k).map(|(a, b)| (base.powf(a), base.powf(b)));
            let range = log3d::log_range(names[k], *slot, data, base)?;
            *slot = Some(range);
            options.tics[k] = log3d::log_tics(&s.tics[k], range.0, range.1, base);
        }
        if log[2].is_some() && s.contour.is_some() {
            self.note("contours on a log z axis: levels are chosen in log z");
        }
        Ok(surfaces)
    }
}

/// The item's title in the key: its own, none for `notitle`, else the default.
fn key_title(item: &Item) -> Option<String> {
    match &item.title {
        None => Some(default_title(item)),
        Some(t) if t.is_empty() => None,
        Some(t) => Some(t.clone()),
    }
}

/// The surfaces of one item from its grid sampler: with `nosurface` (or `unset surface`) only
/// the grid its contours are traced on; under hidden3d one grid (a function with base
/// contours also its contour grid); a function without hidden3d its two iso-line families
/// and its contour grid.
fn item_surfaces(s: &Settings, item: &Item, sampler: &GridSampler) -> Result<Vec<SurfacePlot>> {
    let (iu, iv) = s.isosamples;
    let (su, sv) = s.samples;
    let contours = s.contour.is_some();
    let is_data = matches!(item.source, Source::Data { .. });
    let style = match item.style {
        Some(Style::Curve(cs)) => cs,
        _ => CurveStyle::Lines,
    };
    let mut surfaces = Vec::new();
    if !s.surface || item.nosurface {
        if contours {
            // The grid gnuplot contours: `samples` along x without hidden3d.
            let nx = if s.hidden3d { iu } else { su };
            surfaces.push(
                SurfacePlot::new(sampler(nx, iv)?)
                    .with_lines(IsoLines::None)
                    .with_hides(false),
            );
        }
    } else if s.hidden3d
        && !is_data
        && !s.view_map
        && s.contour == Some(crate::surface::ContourPlace::Base)
    {
        // gnuplot traces a function's base contours on its samples-by-isosamples
        // grid under hidden3d too (but on a map on its iso grid); contours on the
        // surface stay on its own cells.
        surfaces.push(SurfacePlot::new(sampler(iu, iv)?).with_contours(false));
        surfaces.push(
            SurfacePlot::new(sampler(su, iv)?)
                .with_lines(IsoLines::None)
                .with_hides(false),
        );
    } else if s.hidden3d || is_data {
        surfaces.push(SurfacePlot::new(sampler(iu, iv)?).with_style(style));
    } else {
        surfaces.push(
            SurfacePlot::new(sampler(su, iv)?)
                .with_lines(IsoLines::AlongU)
                .with_contours(false)
                .with_style(style),
        );
        surfaces.push(
            SurfacePlot::new(sampler(iu, sv)?)
                .with_lines(IsoLines::AlongV)
                .with_contours(false)
                .with_style(style),
        );
        if contours {
            // gnuplot traces the contours of a function on its first iso-line family:
            // `samples` points along x on each of the `isosamples` lines of y.
            surfaces.push(SurfacePlot::new(sampler(su, iv)?).with_lines(IsoLines::None));
        }
    }
    Ok(surfaces)
}
