//! The page side of [`splot`](super::splot): tic labels and the contour key in stroke text,
//! and the walk from visible intervals to a fitted page [`Drawing`].

use super::{Screen, SplotOptions, Splotted, AXES, LABELS};
use crate::drawing::{Drawing, Pen, Polyline};
use crate::error::Result;
use crate::geom::{Point2, Transform2};
use crate::hidden::{ScreenEdge, NO_FACE};
use crate::render::RenderStats;
use crate::surface::axes::{axes, screen_direction, BoxMap};
use crate::text::{Anchor, HAlign, StrokeFont, VAlign};

const LABEL_HEIGHT: f64 = 0.06;

pub(super) fn add_axes(
    screen: &mut Screen,
    map: &BoxMap,
    pen: &Pen,
    texts: &mut Vec<(u32, Vec<Vec<Point2>>)>,
) -> Result<()> {
    let view = screen.view;
    let a = axes(map, &view);
    let style = screen.style(AXES, pen);
    for [p, q] in a.segments {
        screen.segment(p, q, [NO_FACE; 2], style);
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
        texts.push((label_style, strokes));
    }
    Ok(())
}

/// A key: for each level a line sample on its layer and the level value, right of the plot.
pub(super) fn add_key(
    screen: &mut Screen,
    levels: &[f64],
    texts: &mut Vec<(u32, Vec<Vec<Point2>>)>,
) -> Result<()> {
    let (lo, hi) = screen_bounds(&screen.edges).unwrap_or((Point2::ZERO, Point2::ONE));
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
            .iter()
            .position(|(l, _)| *l == format!("contour {}", crate::expr::format_g(*level, 6)))
            .unwrap_or(0) as u32;
        let line = vec![Point2::new(x0, y), Point2::new(x0 + 0.2, y)];
        texts.push((style, vec![line]));
        let text = crate::expr::format_g(*level, 6);
        let strokes = font.layout(
            &text,
            LABEL_HEIGHT,
            Point2::new(x0 + 0.27, y),
            Anchor::new(HAlign::Left, VAlign::Middle),
            0.0,
        )?;
        let label_style = screen.style(LABELS, &Pen::default());
        texts.push((label_style, strokes));
    }
    Ok(())
}

fn screen_bounds(edges: &[ScreenEdge]) -> Option<(Point2, Point2)> {
    edges
        .iter()
        .flat_map(|e| [e.a.truncate(), e.b.truncate()])
        .fold(None, |acc, p| match acc {
            None => Some((p, p)),
            Some((lo, hi)) => Some((lo.min(p), hi.max(p))),
        })
}

pub(super) fn assemble(
    screen: Screen,
    visible: &[Vec<(f64, f64)>],
    texts: Vec<(u32, Vec<Vec<Point2>>)>,
    map: BoxMap,
    levels: Vec<f64>,
    options: &SplotOptions,
) -> Splotted {
    let mut drawing = Drawing::for_page(&options.page);
    let mut stats = RenderStats {
        triangles: screen.triangles.len(),
        edges: screen.edges.len(),
        ..Default::default()
    };
    let text_points = texts.iter().flat_map(|(_, s)| s.iter().flatten().copied());
    let bounds = screen_bounds(&screen.edges)
        .into_iter()
        .flat_map(|(a, b)| [a, b]);
    let (lo, hi) = bounds
        .chain(text_points)
        .fold(None, |acc: Option<(Point2, Point2)>, p| match acc {
            None => Some((p, p)),
            Some((lo, hi)) => Some((lo.min(p), hi.max(p))),
        })
        .unwrap_or((Point2::ZERO, Point2::ONE));
    let (w, h) = options.page.dimensions();
    let fit = options.page.fit(lo, hi).then(
        Transform2::translation(-w / 2.0, -h / 2.0)
            .then(Transform2::scale(options.view.scale, options.view.scale))
            .then(Transform2::translation(w / 2.0, h / 2.0)),
    );
    for (layer, pen) in &screen.styles {
        drawing.layer_mut(layer, pen.clone());
    }
    let mut last_end: Vec<Option<Point2>> = vec![None; screen.styles.len()];
    for (i, e) in screen.edges.iter().enumerate() {
        let style = screen.style[i] as usize;
        let (layer, pen) = &screen.styles[style];
        let (a, b) = (e.a.truncate(), e.b.truncate());
        for &(s, t) in &visible[i] {
            let (p, q) = (fit.apply(a + (b - a) * s), fit.apply(a + (b - a) * t));
            stats.visible_pieces += 1;
            let target = drawing.layer_mut(layer, pen.clone());
            match (last_end[style], target.polylines.last_mut()) {
                (Some(end), Some(line)) if end == p => line.points.push(q),
                _ => target.polylines.push(Polyline::open(vec![p, q])),
            }
            last_end[style] = Some(q);
        }
    }
    for (style, strokes) in texts {
        let (layer, pen) = &screen.styles[style as usize];
        let target = drawing.layer_mut(layer, pen.clone());
        for s in strokes {
            target
                .polylines
                .push(Polyline::open(s.iter().map(|p| fit.apply(*p)).collect()));
        }
    }
    drawing.layers.retain(|l| !l.is_empty());
    Splotted {
        drawing,
        stats,
        view: screen.view,
        map,
        fit,
        levels,
    }
}
