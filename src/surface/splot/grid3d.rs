//! gnuplot's grid on a 3D page (`set grid` with `splot`; graph3d.c's tic callbacks): at each x
//! tic a line across the base plane parallel to y, at each y tic one parallel to x, and at each
//! z tic (`set grid ztics`) a line from the z axis's corner to the back corner and on to the
//! right one, round the back walls; minor tics too when the grid names them. In box space.

use super::border::{base_z, named_corners};
use crate::geom::Point3;
use crate::plot::Grid;
use crate::surface::axes::BoxMap;
use crate::view::View;

/// The grid's segments for the major tics `majors[k]` and minor tics `minors[k]` (data values)
/// of x, y and z.
pub(super) fn grid_segments(
    map: &BoxMap,
    view: &View,
    grid: &Grid,
    majors: &[Vec<f64>; 3],
    minors: &[Vec<f64>; 3],
) -> Vec<[Point3; 2]> {
    let zb = base_z(map);
    let (hx, hy) = (map.half.x, map.half.y);
    let to_box = |k: usize, v: f64| {
        let mut p = map.lo;
        match k {
            0 => p.x = v,
            1 => p.y = v,
            _ => p.z = v,
        }
        let b = map.apply(p);
        [b.x, b.y, b.z][k]
    };
    let values = |k: usize| {
        let pick = |on: bool, values: &'_ [f64]| if on { values.to_vec() } else { Vec::new() };
        let (major, minor) = (
            pick(grid.major[k], &majors[k]),
            pick(grid.minor[k], &minors[k]),
        );
        major
            .iter()
            .chain(&minor)
            .map(|v| to_box(k, *v))
            .filter(|b| b.is_finite())
            .collect::<Vec<f64>>()
    };
    let mut out = Vec::new();
    for x in values(0) {
        out.push([Point3::new(x, -hy, zb), Point3::new(x, hy, zb)]);
    }
    for y in values(1) {
        out.push([Point3::new(-hx, y, zb), Point3::new(hx, y, zb)]);
    }
    let [left, back, right, _] = named_corners(map, view);
    for z in values(2) {
        let at = |(x, y): (f64, f64)| Point3::new(x, y, z);
        out.push([at(left), at(back)]);
        out.push([at(back), at(right)]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Vector3;
    use crate::surface::GnuplotView;

    #[test]
    fn base_lines_and_back_wall_lines() {
        let map = BoxMap {
            lo: Point3::new(-3.0, -3.0, -1.0),
            hi: Point3::new(3.0, 3.0, 1.0),
            scale_z: 1.0 / 1.5,
            ticslevel: 0.5,
            half: Vector3::ONE,
        };
        let view = GnuplotView::default().view(map.centre(), None).unwrap();
        let majors = [vec![-2.0, 0.0, 2.0], vec![0.0], vec![-1.0, 0.0, 1.0]];
        let minors = [vec![-1.0, 1.0], vec![], vec![0.5]];
        let xy = Grid::major_xy();
        let segments = grid_segments(&map, &view, &xy, &majors, &minors);
        assert_eq!(segments.len(), 4);
        let zb = base_z(&map);
        assert!(segments.iter().flatten().all(|p| (p.z - zb).abs() < 1e-12));
        // x = 2 is two thirds of the way from the middle to the box's side.
        assert!((segments[2][0].x - 2.0 / 3.0).abs() < 1e-12);
        let all = Grid {
            major: [true; 3],
            minor: [true, false, true],
            ..Grid::default()
        };
        let segments = grid_segments(&map, &view, &all, &majors, &minors);
        assert_eq!(segments.len(), 5 + 1 + 2 * 4);
        // The z lines meet at the back corner, at their z.
        let [_, back, ..] = named_corners(&map, &view);
        let z_lines = &segments[6..];
        assert!(z_lines
            .chunks(2)
            .all(|pair| pair[0][1] == pair[1][0] && (pair[0][1].x, pair[0][1].y) == back));
    }
}
