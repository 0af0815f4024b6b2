//! The page side of [`splot`](super::splot): tic labels and the contour key in stroke text,
//! and the walk from visible intervals to a fitted page [`Drawing`].

use super::{SplotOptions, Splotted, AXES, LABELS};
use crate::drawing::{Drawing, Pen};
use crate::error::Result;
use crate::geom::{Point2, Transform2};
use crate::hidden::NO_FACE;
use crate::render::{assemble, page_map_for_extent, Assembly, RenderOptions, ScreenScene};
use crate::surface::axes::{axes, screen_direction, BoxMap};
use crate::text::{Anchor, HAlign, StrokeFont, VAlign};

const LABEL_HEIGHT: f64 = 0.06;

pub(super) fn add_axes(screen: &mut ScreenScene, map: &BoxMap, pen: &Pen) -> Result<()> {
    let view = screen.view;
    let a = axes(map, &view);
    let style = screen.style(AXES, pen);
    for [p, q] in a.segments {
        screen.push_segment(p, q, [NO_FACE; 2], style);
    }
    let label_style = screen.style(LABELS, pen);
    let font = StrokeFont::roman_simplex();
    for l in &a.labels {
        let Some(at) = view.project(l.at) else {
            continue;
        };
        let d = screen_direction(&view, l.at, l.outward);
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
        let origin = at.truncate() + d * (1.2 * LABEL_HEIGHT);
        let strokes = font.layout(&l.text, LABEL_HEIGHT, origin, Anchor::new(h, v), 0.0)?;
        screen.texts.push((label_style, strokes));
    }
    Ok(())
}

/// A key: for each level a line sample on its layer and the level value, right of the plot.
pub(super) fn add_key(screen: &mut ScreenScene, levels: &[f64]) -> Result<()> {
    let (lo, hi) = screen.edge_bounds().unwrap_or((Point2::ZERO, Point2::ONE));
    let x0 = hi.x + 0.15;
    let font = StrokeFont::roman_simplex();
    for (k, level) in levels.iter().enumerate().rev() {
        let row = (levels.len() - 1 - k) as f64;
        let y = hi.y - row * 1.8 * LABEL_HEIGHT;
        if y < lo.y {
            break;
        }
        let style = screen
            .styles
            .find_layer(&format!("contour {}", crate::expr::format_g(*level, 6)))
            .unwrap_or(0);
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
        let label_style = screen.style(LABELS, &Pen::default());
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
    visible: &[Vec<(f64, f64)>],
    map: BoxMap,
    levels: Vec<f64>,
    options: &SplotOptions,
    data_per_box_unit: f64,
) -> Result<Splotted> {
    let bounds = screen.bounds_with_text();
    let fit = match options.scale {
        Some(scale) => {
            let in_data = Transform2::scale(data_per_box_unit, data_per_box_unit);
            let extent = bounds.map(|(lo, hi)| (in_data.apply(lo), in_data.apply(hi)));
            let how = RenderOptions {
                page: options.page,
                scale: Some(scale),
                ..RenderOptions::default()
            };
            in_data.then(page_map_for_extent(extent, &how)?)
        }
        None => {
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
