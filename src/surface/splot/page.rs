//! The page side of [`splot`](super::splot): tic labels and the contour key in stroke text,
//! and the walk from visible intervals to a fitted page [`Drawing`].

use super::{SplotOptions, Splotted, AXES, LABELS};
use crate::drawing::{Drawing, Pen};
use crate::error::Result;
use crate::geom::{Point2, Point3, Transform2, Vector3};
use crate::hidden::NO_FACE;
use crate::plot::{AxisTics, TicStep};
use crate::render::{
    assemble, page_map_for_extent, Assembly, RenderOptions, ScreenScene, Visibility,
};
use crate::surface::axes::{axes, axes_with_geometry, screen_direction, BoxMap, TicGeometry};
use crate::text::{Anchor, HAlign, StrokeFont, VAlign};

const LABEL_HEIGHT: f64 = 0.06;
/// Cap height of tic labels and key entries on a page placed as gnuplot's, mm (the cap height
/// of gnuplot's 12 pt svg font).
pub(super) const LABEL_MM: f64 = 2.3;

/// Alignment of a label pushed along direction `d` (unit) from its anchor point.
fn anchor_for(d: Point2) -> Anchor {
    let h = if d.x > 0.35 {
        HAlign::Left
    } else if d.x < -0.35 {
        HAlign::Right
    } else {
        HAlign::Centre
    };
    let v = if d.y > 0.5 {
        VAlign::Baseline
    } else if d.y < -0.5 {
        VAlign::Top
    } else {
        VAlign::Middle
    };
    Anchor::new(h, v)
}

/// Strokes laid out on the page (mm) carried back to screen units, for the page map to place.
pub(super) fn page_text_to_screen(
    strokes: Vec<Vec<Point2>>,
    to_page: &Transform2,
) -> Vec<Vec<Point2>> {
    let back = to_page.inverse().unwrap_or(Transform2::IDENTITY);
    strokes
        .into_iter()
        .map(|s| s.into_iter().map(|p| back.apply(p)).collect())
        .collect()
}

/// Box edges, tics and tic labels. With `to_page` (gnuplot's placement) the labels are laid out
/// in page millimetres; otherwise in screen units, to be fitted with the rest. With
/// `gnuplot_tics`, the tics of x, y and z follow their settings, automatic tics being the
/// multiples of the steps given (none for `None`); otherwise 1–2–5 steps.
pub(super) fn add_axes(
    screen: &mut ScreenScene,
    map: &BoxMap,
    pen: &Pen,
    placement: Option<&AxisLabelPlacement>,
    gnuplot_tics: Option<([Option<TicStep>; 3], &[AxisTics; 3])>,
) -> Result<()> {
    let view = screen.view;
    let to_page = placement.map(|p| p.to_page);
    let a = match gnuplot_tics {
        Some((steps, settings)) => {
            let tics = |k: usize, lo: f64, hi: f64| {
                let auto = |lo: f64, hi: f64| steps[k].map_or_else(Vec::new, |s| s.tics(lo, hi));
                let label = |v: f64| crate::plot::tick_label(v);
                settings[k].tics(lo, hi, &auto, &label)
            };
            let geometry = gnuplot_geometry(map, placement, settings, &tics);
            axes_with_geometry(map, &view, &tics, &geometry)
        }
        None => axes(map, &view),
    };
    let style = screen.style(AXES, pen);
    // With gnuplot's tics the box edges and the z axis come from the border settings instead
    // (`border.rs`): segments between two corners of the box are left out here.
    let (hx, hy) = (map.half.x, map.half.y);
    let at_corner = |p: Point3| p.x.abs() == hx && p.y.abs() == hy;
    for [p, q] in a.segments {
        if gnuplot_tics.is_some() && at_corner(p) && at_corner(q) {
            continue;
        }
        screen.push_segment(p, q, [NO_FACE; 2], style);
    }
    let label_style = screen.style(LABELS, pen);
    let font = StrokeFont::roman_simplex();
    for l in &a.labels {
        let Some(at) = view.project(l.at) else {
            continue;
        };
        let d = screen_direction(&view, l.at, l.outward);
        let strokes = match &to_page {
            None => {
                let origin = at.truncate() + d * (1.2 * LABEL_HEIGHT);
                font.layout(&l.text, LABEL_HEIGHT, origin, anchor_for(d), 0.0)?
            }
            Some(m) => {
                let (origin, anchor, angle) = match (placement, gnuplot_tics) {
                    (Some(p), Some((_, settings))) => {
                        gnuplot_label_place(&view, l, at.truncate(), p, settings)
                    }
                    _ => {
                        let d = m.apply_vector(d).normalize_or_zero();
                        let origin = m.apply(at.truncate()) + d * (1.5 * LABEL_MM);
                        (origin, anchor_for(d), 0.0)
                    }
                };
                let strokes = font.layout(&l.text, LABEL_MM, origin, anchor, angle)?;
                page_text_to_screen(strokes, m)
            }
        };
        screen.texts.push((label_style, strokes));
    }
    Ok(())
}

/// gnuplot's tic marks for a page placed as gnuplot's: lengths from its tic and scalers, the
/// looks of the settings, x and y mirrored unless `nomirror`, minor tics (on log axes by
/// default, or `set mxtics`) at the minor values of each axis's major `tics`.
fn gnuplot_geometry(
    map: &BoxMap,
    placement: Option<&AxisLabelPlacement>,
    settings: &[AxisTics; 3],
    tics: &dyn Fn(usize, f64, f64) -> Vec<(f64, String)>,
) -> TicGeometry {
    let mut g = match placement {
        Some(p) => TicGeometry::gnuplot(p.tic, p.scalers, p.scale),
        None => TicGeometry::default(),
    };
    let ranges = [
        (map.lo.x, map.hi.x),
        (map.lo.y, map.hi.y),
        (map.lo.z, map.hi.z),
    ];
    for (k, t) in settings.iter().enumerate() {
        g.looks[k] = t.look;
        if !t.on {
            continue;
        }
        let (lo, hi) = ranges[k];
        let majors: Vec<f64> = tics(k, lo, hi).into_iter().map(|(v, _)| v).collect();
        let listed = !t.list.is_empty() && !t.add;
        if !listed {
            g.minor[k] = crate::plot::minor_tics(t.minor, &majors, lo, hi, None);
        }
        g.minor[k].extend(t.minor_list.iter().filter(|v| **v >= lo && **v <= hi));
    }
    g.mirror = [settings[0].mirror, settings[1].mirror];
    g
}

/// Where gnuplot writes a tic label on a 3D page (graph3d.c's tic callbacks), page mm: an x or
/// y label back from its tic by a character across the base (`across` mapped to the page,
/// over `xyscaler`, times the character width and height), left, centred or right as that
/// direction points, further out by the mark when the marks point out; a z label two tics
/// left of the axis, right-justified; each moved by its `offset` in characters. On a map (seen
/// straight from above) x and y labels turn by their `rotate` angle (radians out), as
/// gnuplot turns them there only.
fn gnuplot_label_place(
    view: &crate::view::View,
    l: &crate::surface::axes::TicLabel,
    at: Point2,
    p: &AxisLabelPlacement,
    settings: &[AxisTics; 3],
) -> (Point2, Anchor, f64) {
    let k = if l.across == Vector3::ZERO {
        2
    } else if l.across.x == 0.0 {
        0
    } else {
        1
    };
    let look = settings[k].look;
    let tic_at = p.to_page.apply(at);
    let out = if look.inward { 0.0 } else { look.scale.0 };
    let offset = Point2::new(look.offset.0 * p.char.0, look.offset.1 * p.char.1);
    if k == 2 {
        let origin = tic_at - Point2::new((2.0 + out) * p.tic, 0.0) + offset;
        return (origin, Anchor::RIGHT_MIDDLE, 0.0);
    }
    let across = match (
        view.project(Point3::ZERO),
        view.project(Point3::ZERO + l.across),
    ) {
        (Some(a), Some(b)) => p.to_page.apply_vector((b - a).truncate()),
        _ => Point2::ZERO,
    };
    let xyscaler = (p.scalers.0 * p.scalers.1).sqrt();
    let unit = across / xyscaler;
    let back = Point2::new(unit.x * p.char.0, unit.y * p.char.1) + unit * (out * p.tic);
    let h = if unit.x < -0.9 {
        HAlign::Left
    } else if unit.x < 0.9 {
        HAlign::Centre
    } else {
        HAlign::Right
    };
    let map = view.toward_viewer(Point3::ZERO).z.abs() > 1.0 - 1e-9;
    let angle = if map { look.rotate.to_radians() } else { 0.0 };
    (
        tic_at - back + offset,
        Anchor::new(h, VAlign::Middle),
        angle,
    )
}

/// What gnuplot's axis labels are placed by: its `xscaler`/`yscaler` (mm), tic and character
/// sizes (mm), the view's scale and the screen-to-page map.
pub(super) struct AxisLabelPlacement {
    pub scalers: (f64, f64),
    pub tic: f64,
    pub char: (f64, f64),
    pub scale: f64,
    pub to_page: Transform2,
    pub page: (f64, f64),
}

/// gnuplot's x, y and z axis labels on a 3D page (graph3d.c): the x label at the middle of the
/// x axis's edge of the base, pushed outward by ten tics along the projected y edge (in units
/// of `xyscaler`), the y label likewise, the z label seven characters left of the z axis's
/// middle; centred, each moved by its offset (characters), left out when that puts it off
/// the page.
pub(super) fn add_axis_labels(
    screen: &mut ScreenScene,
    map: &BoxMap,
    labels: &[Option<(String, (f64, f64))>; 3],
    p: &AxisLabelPlacement,
) -> Result<()> {
    if labels.iter().all(Option::is_none) {
        return Ok(());
    }
    let view = screen.view;
    let style = screen.style(LABELS, &Pen::default());
    let font = StrokeFont::roman_simplex();
    let zb = -(1.0 + 2.0 * map.ticslevel) * map.z_half();
    let (hx, hy) = (map.half.x, map.half.y);
    let toward = view.toward_viewer(map.centre());
    // The edges carrying the tics (as in `axes`): the nearer y edge for x, the nearer x edge
    // for y.
    let y_edge = if Vector3::new(0.0, -hy, 0.0).dot(toward) >= 0.0 {
        -hy
    } else {
        hy
    };
    let x_edge = if Vector3::new(-hx, 0.0, 0.0).dot(toward) >= 0.0 {
        -hx
    } else {
        hx
    };
    let (xs, ys) = p.scalers;
    let xy = (xs * ys).sqrt();
    let page = |b: Point3| view.project(b).map(|s| p.to_page.apply(s.truncate()));
    // Moves page point `at` out by `ten tics` along the projection of box vector `edge`
    // (gnuplot normalises by xyscaler, then scales x by xscaler and y by yscaler).
    let pushed = |at: Point2, from: Point3, edge: Vector3| -> Option<Point2> {
        let a = view.project(from)?;
        let b = view.project(from + edge)?;
        let d = (b - a).truncate() * (0.5 * p.scale);
        let k = 10.0 * p.tic / xy;
        Some(Point2::new(at.x - k * d.x * xs, at.y - k * d.y * ys))
    };
    let mut place = |(text, (dx, dy)): &(String, (f64, f64)), at: Option<Point2>| -> Result<()> {
        if let Some(at) = at {
            let at = at + Point2::new(dx * p.char.0, dy * p.char.1);
            // gnuplot leaves out a label whose anchor is off the page.
            if !(0.0..=p.page.0).contains(&at.x) || !(0.0..=p.page.1).contains(&at.y) {
                return Ok(());
            }
            let strokes = font.layout(text, LABEL_MM, at, Anchor::CENTRE, 0.0)?;
            screen
                .texts
                .push((style, page_text_to_screen(strokes, &p.to_page)));
        }
        Ok(())
    };
    if let Some(text) = &labels[0] {
        let mid = Point3::new(0.0, y_edge, zb);
        let at = page(mid).and_then(|at| pushed(at, mid, Vector3::new(0.0, -2.0 * y_edge, 0.0)));
        place(text, at)?;
    }
    if let Some(text) = &labels[1] {
        let mid = Point3::new(x_edge, 0.0, zb);
        let at = page(mid).and_then(|at| pushed(at, mid, Vector3::new(-2.0 * x_edge, 0.0, 0.0)));
        place(text, at)?;
    }
    if let Some(text) = &labels[2] {
        // The z axis stands at the base corner leftmost on the page.
        let corner = [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
            .into_iter()
            .filter_map(|(x, y)| page(Point3::new(x, y, zb)).map(|q| (q.x, x, y)))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        let at = corner
            .and_then(|(_, x, y)| page(Point3::new(x, y, 0.0)))
            .map(|q| Point2::new(q.x - 7.0 * p.char.0, q.y));
        place(text, at)?;
    }
    Ok(())
}

/// The style of the contour layer of `level`.
pub(super) fn level_style(screen: &ScreenScene, level: f64) -> u32 {
    screen
        .styles
        .find_layer(&format!("contour {}", crate::expr::format_g(level, 6)))
        .unwrap_or(0)
}

/// A key: for each level a line sample on its layer and the level value, right of the plot.
pub(super) fn add_key(screen: &mut ScreenScene, levels: &[f64]) -> Result<()> {
    let font = StrokeFont::roman_simplex();
    let label_style = screen.style(LABELS, &Pen::default());
    let (lo, hi) = screen.edge_bounds().unwrap_or((Point2::ZERO, Point2::ONE));
    let x0 = hi.x + 0.15;
    for (k, level) in levels.iter().enumerate().rev() {
        let row = (levels.len() - 1 - k) as f64;
        let y = hi.y - row * 1.8 * LABEL_HEIGHT;
        if y < lo.y {
            break;
        }
        let style = level_style(screen, *level);
        let line = vec![Point2::new(x0, y), Point2::new(x0 + 0.2, y)];
        screen.texts.push((style, vec![line]));
        let text = crate::expr::format_g(*level, 6);
        let strokes = font.layout(
            &text,
            LABEL_HEIGHT,
            Point2::new(x0 + 0.27, y),
            Anchor::new(HAlign::Left, VAlign::Middle),
            0.0,
        )?;
        screen.texts.push((label_style, strokes));
    }
    Ok(())
}

/// The page drawing: the screen fitted to the page (text included), then scaled about the page
/// centre by the view's scale; or, with a true scale, `data_per_box_unit` data units per screen
/// unit placed at that scale in the page's margins (text included). Iso-line pieces joined into
/// runs, empty layers left out.
///
/// # Errors
/// As [`crate::render::page_map_for_extent`]: the plot does not fit the page at the scale.
pub(super) fn page_drawing(
    screen: ScreenScene,
    visible: &Visibility,
    map: BoxMap,
    levels: Vec<f64>,
    options: &SplotOptions,
    data_per_box_unit: f64,
    to_page: Option<Transform2>,
) -> Result<Splotted> {
    let bounds = screen.bounds_with_text();
    let fit = match (to_page, options.scale) {
        (Some(m), _) => m,
        (None, Some(scale)) => {
            let in_data = Transform2::scale(data_per_box_unit, data_per_box_unit);
            let extent = bounds.map(|(lo, hi)| (in_data.apply(lo), in_data.apply(hi)));
            let how = RenderOptions {
                page: options.page,
                scale: Some(scale),
                ..RenderOptions::default()
            };
            in_data.then(page_map_for_extent(extent, &how)?)
        }
        (None, None) => {
            let (lo, hi) = bounds.unwrap_or((Point2::ZERO, Point2::ONE));
            let (w, h) = options.page.dimensions();
            options.page.fit(lo, hi).then(
                Transform2::translation(-w / 2.0, -h / 2.0)
                    .then(Transform2::scale(options.view.scale, options.view.scale))
                    .then(Transform2::translation(w / 2.0, h / 2.0)),
            )
        }
    };
    let how = Assembly {
        join_runs: true,
        drop_empty_layers: true,
        ..Assembly::new(fit)
    };
    let (drawing, stats) = assemble(&screen, visible, Drawing::for_page(&options.page), &how);
    Ok(Splotted {
        drawing,
        stats,
        view: screen.view,
        map,
        fit,
        levels,
    })
}
