//! gnuplot's 3D border (`set border N`, graph3d.c's `draw_3d_graphbox`), in box space: the
//! corners of the base are named as gnuplot names them — *left* (where the z axis stands, the
//! leftmost on the screen), *right* (opposite it), *front* (the nearer of the other two) and
//! *back* — and each bit of `N` draws one edge: 1 left–front, 2 left–back, 4 right–front,
//! 8 right–back on the base plane; 16, 32, 64, 128 the left, back, right and front verticals
//! from the base to the top of the z range; 256 left–back, 512 right–back, 1024 left–front,
//! 2048 right–front on top. The verticals and the top are drawn only over a drawn surface, as
//! gnuplot does; a corner without its vertical gets a corner pole instead (`super`).

use crate::geom::Point3;
use crate::surface::axes::BoxMap;
use crate::view::View;

/// gnuplot's default border: the base and the left vertical.
pub const DEFAULT_BORDER: u32 = 31;

/// The base corners `[left, back, right, front]` as (x, y) in box space.
pub fn named_corners(map: &BoxMap, view: &View) -> [(f64, f64); 4] {
    let (hx, hy) = (map.half.x, map.half.y);
    let zb = base_z(map);
    let corners = [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)];
    let screen_x = |(x, y): (f64, f64)| view.project(Point3::new(x, y, zb)).map_or(0.0, |s| s.x);
    let left = (0..4)
        .min_by(|&a, &b| screen_x(corners[a]).total_cmp(&screen_x(corners[b])))
        .unwrap_or(0);
    let right = (left + 2) % 4;
    let toward = view.toward_viewer(map.centre());
    let depth = |(x, y): (f64, f64)| x * toward.x + y * toward.y;
    let (a, b) = (corners[(left + 1) % 4], corners[(left + 3) % 4]);
    let (front, back) = if depth(a) >= depth(b) { (a, b) } else { (b, a) };
    [corners[left], back, corners[right], front]
}

/// Box z of the base plane.
pub fn base_z(map: &BoxMap) -> f64 {
    -(1.0 + 2.0 * map.ticslevel) * map.z_half()
}

/// The border's segments for `border` (with `surface_drawn`: the verticals and top edges too).
pub fn border_segments(
    map: &BoxMap,
    view: &View,
    border: u32,
    surface_drawn: bool,
) -> Vec<[Point3; 2]> {
    let [l, b, r, f] = named_corners(map, view);
    let (zb, zt) = (base_z(map), map.z_half());
    // The verticals run from gnuplot's floor: the base, or the bottom of the z range when the
    // base plane cuts the box (`set xyplane at` inside the range).
    let floor = zb.min(-map.z_half());
    let at = |(x, y): (f64, f64), z: f64| Point3::new(x, y, z);
    let mut edges: Vec<(u32, [Point3; 2])> = vec![
        (1, [at(l, zb), at(f, zb)]),
        (2, [at(l, zb), at(b, zb)]),
        (4, [at(r, zb), at(f, zb)]),
        (8, [at(r, zb), at(b, zb)]),
    ];
    if surface_drawn {
        edges.extend([
            (16, [at(l, floor), at(l, zt)]),
            (32, [at(b, floor), at(b, zt)]),
            (64, [at(r, floor), at(r, zt)]),
            (128, [at(f, floor), at(f, zt)]),
            (256, [at(l, zt), at(b, zt)]),
            (512, [at(r, zt), at(b, zt)]),
            (1024, [at(l, zt), at(f, zt)]),
            (2048, [at(r, zt), at(f, zt)]),
        ]);
    }
    edges
        .into_iter()
        .filter(|(bit, _)| border & bit != 0)
        .map(|(_, e)| e)
        .collect()
}

/// Whether the vertical at base corner (x, y) is a border edge of `border`.
pub fn has_vertical(map: &BoxMap, view: &View, border: u32, corner: (f64, f64)) -> bool {
    let names = named_corners(map, view);
    names
        .iter()
        .zip([16, 32, 64, 128])
        .any(|(c, bit)| *c == corner && border & bit != 0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Vector3;
    use crate::surface::GnuplotView;

    #[test]
    fn corners_and_bits_as_gnuplot_names_them() {
        let map = BoxMap {
            lo: Point3::new(-1.0, -1.0, 0.0),
            hi: Point3::new(1.0, 1.0, 1.0),
            scale_z: 1.0,
            ticslevel: 0.5,
            half: Vector3::ONE,
        };
        let view = GnuplotView::default().view(map.centre(), None).unwrap();
        let [l, b, r, f] = named_corners(&map, &view);
        let sx = |(x, y): (f64, f64)| view.project(Point3::new(x, y, -2.0)).unwrap().x;
        assert!(sx(l) < sx(b) && sx(l) < sx(f) && sx(l) < sx(r));
        assert_eq!((r.0, r.1), (-l.0, -l.1));
        assert_ne!(f, b);
        // 31: the base and the left vertical; 4095: all twelve edges; no verticals without a
        // drawn surface.
        assert_eq!(border_segments(&map, &view, 31, true).len(), 5);
        assert_eq!(border_segments(&map, &view, 4095, true).len(), 12);
        assert_eq!(border_segments(&map, &view, 4095, false).len(), 4);
        assert!(has_vertical(&map, &view, 31, l) && !has_vertical(&map, &view, 31, r));
    }
}
