//! Scanline polygon fill.

use super::FrameBuffer;
use crate::drawing::Color;
use crate::geom::Point2;

/// Which points a self-intersecting or multi-ring polygon covers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FillRule {
    /// Inside where the winding number is not zero (SVG's and PDF's default; the preview's).
    #[default]
    NonZero,
    /// Inside where a ray crosses the outline an odd number of times (SVG's `fill-rule:
    /// evenodd`; no drawing asks for it yet, the tests do).
    #[cfg_attr(not(test), allow(dead_code))]
    EvenOdd,
}

/// Fills the polygon made of `rings` (each implicitly closed; device coordinates, y up, see the
/// module docs) with `color` at `opacity` (0–1) blended over the buffer.
///
/// A pixel is filled when its centre is inside; each row's centre line `y = j + ½` is cut with
/// the edges (half-open in y, so a vertex on the line is counted once) and the crossings, sorted
/// by x, are walked with the chosen rule. Spans are painted once per row, so a translucent
/// polygon is blended once per pixel even where rings overlap. Non-finite points are skipped.
pub fn fill_polygon(
    fb: &mut FrameBuffer,
    rings: &[&[Point2]],
    rule: FillRule,
    color: Color,
    opacity: f64,
) {
    let mut edges: Vec<(Point2, Point2, i32)> = Vec::new();
    for ring in rings {
        let pts: Vec<Point2> = ring.iter().copied().filter(|p| p.is_finite()).collect();
        if pts.len() < 3 {
            continue;
        }
        for k in 0..pts.len() {
            let (a, b) = (pts[k], pts[(k + 1) % pts.len()]);
            if a.y != b.y {
                let (lo, hi, dir) = if a.y < b.y { (a, b, 1) } else { (b, a, -1) };
                edges.push((lo, hi, dir));
            }
        }
    }
    if edges.is_empty() {
        return;
    }
    let ymin = edges.iter().map(|e| e.0.y).fold(f64::INFINITY, f64::min);
    let ymax = edges
        .iter()
        .map(|e| e.1.y)
        .fold(f64::NEG_INFINITY, f64::max);
    // Rows whose centre j + ½ lies in [ymin, ymax), clipped to the buffer.
    let j0 = (ymin - 0.5).ceil().max(0.0);
    let j1 = (ymax - 0.5).ceil().min(f64::from(fb.height()));
    if j0 >= j1 {
        return;
    }
    let width = f64::from(fb.width());
    let mut crossings: Vec<(f64, i32)> = Vec::new();
    for j in j0 as i64..j1 as i64 {
        let yc = j as f64 + 0.5;
        crossings.clear();
        for (lo, hi, dir) in &edges {
            if lo.y <= yc && yc < hi.y {
                let x = lo.x + (yc - lo.y) * (hi.x - lo.x) / (hi.y - lo.y);
                crossings.push((x, *dir));
            }
        }
        crossings.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut winding = 0;
        for k in 0..crossings.len().saturating_sub(1) {
            winding += match rule {
                FillRule::NonZero => crossings[k].1,
                FillRule::EvenOdd => 1,
            };
            let inside = match rule {
                FillRule::NonZero => winding != 0,
                FillRule::EvenOdd => winding % 2 == 1,
            };
            if inside {
                // Pixels whose centre i + ½ is in [xa, xb).
                let xa = (crossings[k].0 - 0.5).ceil().clamp(0.0, width);
                let xb = (crossings[k + 1].0 - 0.5).ceil().clamp(0.0, width);
                fb.blend_span(j, xa as i64, xb as i64, color, opacity);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn count(fb: &FrameBuffer, c: Color) -> usize {
        (0..fb.height() as i64)
            .flat_map(|j| (0..fb.width() as i64).map(move |i| (i, j)))
            .filter(|&(i, j)| fb.pixel(i, j) == Some(c))
            .count()
    }

    fn square(x0: f64, y0: f64, s: f64, ccw: bool) -> Vec<Point2> {
        let mut v = vec![
            Point2::new(x0, y0),
            Point2::new(x0 + s, y0),
            Point2::new(x0 + s, y0 + s),
            Point2::new(x0, y0 + s),
        ];
        if !ccw {
            v.reverse();
        }
        v
    }

    #[test]
    fn fills_pixel_centres_inside() {
        let mut fb = FrameBuffer::new(20, 20, Color::WHITE).unwrap();
        fill_polygon(
            &mut fb,
            &[&square(2.0, 3.0, 5.0, true)],
            FillRule::NonZero,
            Color::BLACK,
            1.0,
        );
        assert_eq!(count(&fb, Color::BLACK), 25);
        assert_eq!(fb.pixel(2, 3), Some(Color::BLACK));
        assert_eq!(fb.pixel(6, 7), Some(Color::BLACK));
        assert_eq!(fb.pixel(7, 7), Some(Color::WHITE));
        assert_eq!(fb.pixel(6, 8), Some(Color::WHITE));
        // A right triangle of legs 10: about half of 100 pixels.
        let mut fb = FrameBuffer::new(20, 20, Color::WHITE).unwrap();
        let tri = [Point2::ZERO, Point2::new(10.0, 0.0), Point2::new(0.0, 10.0)];
        fill_polygon(&mut fb, &[&tri], FillRule::NonZero, Color::BLACK, 1.0);
        // Row j: centres i + ½ < 9½ − j, so 9 − j pixels for j = 0..8: 45 in all.
        assert_eq!(count(&fb, Color::BLACK), 45);
    }

    #[test]
    fn nonzero_and_even_odd_differ_on_a_nested_ring() {
        let outer = square(0.0, 0.0, 10.0, true);
        let same = square(3.0, 3.0, 4.0, true);
        let reversed = square(3.0, 3.0, 4.0, false);
        let run = |inner: &[Point2], rule| {
            let mut fb = FrameBuffer::new(12, 12, Color::WHITE).unwrap();
            fill_polygon(&mut fb, &[&outer, inner], rule, Color::BLACK, 1.0);
            count(&fb, Color::BLACK)
        };
        assert_eq!(run(&same, FillRule::NonZero), 100, "winding 2 is inside");
        assert_eq!(run(&same, FillRule::EvenOdd), 84, "a hole of 16");
        assert_eq!(
            run(&reversed, FillRule::NonZero),
            84,
            "opposite winding cancels"
        );
    }

    #[test]
    fn opacity_blends_once_per_pixel() {
        let mut fb = FrameBuffer::new(8, 8, Color::WHITE).unwrap();
        let a = square(0.0, 0.0, 8.0, true);
        fill_polygon(&mut fb, &[&a, &a], FillRule::NonZero, Color::BLACK, 0.5);
        assert_eq!(fb.pixel(4, 4), Some(Color::rgb(128, 128, 128)));
        fill_polygon(&mut fb, &[&a], FillRule::NonZero, Color::BLACK, 0.5);
        assert_eq!(fb.pixel(4, 4), Some(Color::rgb(64, 64, 64)));
    }
}
