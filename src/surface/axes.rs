//! The 3D axes of a surface plot: the base box, the vertical z axis, tic marks and tic labels.
//!
//! Everything here works in the *box space* of [`BoxMap`]: gnuplot's normalised cube, x and y
//! from −1 to 1, z from −1 to 1 times `scale_z` (or, with [`BoxMap::equal_units`], half sizes
//! proportional to the data ranges), with the base plane `ticslevel` z-ranges below
//! the bottom of the z range (gnuplot's `set xyplane relative`, 0.5 by default). Box edges and
//! tic marks are 3D segments that the surface may hide; tic labels are placed after projection.

use crate::curve::nice_ticks;
use crate::expr::format_g;
use crate::geom::{Point2, Point3, Vector3};
use crate::view::View;

/// Maps data coordinates into the normalised plot box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxMap {
    /// Lower corner of the data box (x, y, z ranges).
    pub lo: Point3,
    /// Upper corner.
    pub hi: Point3,
    /// Height of the z range in box units, over 2 (gnuplot's `scale_z`).
    pub scale_z: f64,
    /// Base plane below `lo.z`, in z ranges (gnuplot's `ticslevel`).
    pub ticslevel: f64,
    /// Half sizes of the box along x, y and z (before `scale_z`): 1, 1, 1 is gnuplot's cube;
    /// [`BoxMap::equal_units`] makes them proportional to the data ranges.
    pub half: Vector3,
}

impl BoxMap {
    /// Box coordinates of data point `p`.
    pub fn apply(&self, p: Point3) -> Point3 {
        let n = |v: f64, lo: f64, hi: f64| 2.0 * (v - lo) / (hi - lo) - 1.0;
        Point3::new(
            self.half.x * n(p.x, self.lo.x, self.hi.x),
            self.half.y * n(p.y, self.lo.y, self.hi.y),
            self.z_half() * n(p.z, self.lo.z, self.hi.z),
        )
    }

    /// Half height of the z range in box units (`scale_z` times the z half size).
    pub fn z_half(&self) -> f64 {
        self.scale_z * self.half.z
    }

    /// The box with equal units on every axis (gnuplot's `set view equal xyz`, z then scaled by
    /// `scale_z`): half sizes proportional to the data ranges, the larger of x and y half 1.
    /// Returns the map and the data units in one box unit.
    pub fn equal_units(mut self) -> (Self, f64) {
        let range = self.hi - self.lo;
        let unit = 0.5 * range.x.max(range.y);
        self.half = Vector3::new(range.x, range.y, range.z) * (0.5 / unit);
        (self, unit)
    }

    /// Data z of the base plane.
    pub fn base_z(&self) -> f64 {
        self.lo.z - self.ticslevel * (self.hi.z - self.lo.z)
    }

    /// Centre of the box from the base plane (or the bottom of the z range, when the plane is
    /// above it) to the top, in box coordinates.
    pub fn centre(&self) -> Point3 {
        // A base plane inside the z range (a negative ticslevel) adds nothing below it.
        Point3::new(0.0, 0.0, -self.ticslevel.max(0.0) * self.z_half())
    }
}

/// A tic label: text anchored at a box-space point, pushed outward on the page.
#[derive(Debug, Clone, PartialEq)]
pub struct TicLabel {
    /// The tic's position in box space.
    pub at: Point3,
    /// Box-space direction (from the tic) the label is pushed along, once projected.
    pub outward: Vector3,
    /// The box-space vector across the base from the tic's edge to the far one (gnuplot places
    /// x and y labels by it); zero for z tics.
    pub across: Vector3,
    /// The text.
    pub text: String,
}

/// Box edges, tic marks (box-space segments) and tic labels.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Axes {
    /// Segments to draw (hidden by the surface).
    pub segments: Vec<[Point3; 2]>,
    /// Labels, drawn on top.
    pub labels: Vec<TicLabel>,
}

/// Tic count asked of [`nice_ticks`] on each axis.
const TICS: usize = 7;
/// Tic mark length in box units.
const TIC: f64 = 0.04;

/// The base box at the base plane, the vertical z axis at the corner leftmost on the screen
/// (gnuplot's default `border 31`), and tics: x tics on the x edge nearer the viewer, y tics on
/// the nearer y edge, z tics on the vertical axis, all at nice values of the data ranges.
pub fn axes(map: &BoxMap, view: &View) -> Axes {
    axes_with_tics(map, view, &|_, lo, hi| {
        nice_ticks(lo, hi, TICS)
            .into_iter()
            .map(|v| (v, format_g(v, 6)))
            .collect()
    })
}

/// How the tic marks of a 3D page are drawn: trazo's own short marks ([`TicGeometry::default`])
/// or gnuplot's ([`TicGeometry::gnuplot`], graph3d.c's tic callbacks).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TicGeometry {
    /// An x or y mark's length as a fraction of the box's width across (`None`: trazo's fixed
    /// length in box units): gnuplot's `v_tic / xyscaler`.
    pub across: Option<f64>,
    /// Length of a z mark in box units along the screen's x (`None`: trazo's, toward the box).
    pub z_right: Option<f64>,
    /// In or out and the major/minor scales of x, y and z.
    pub looks: [crate::plot::TicLook; 3],
    /// Marks repeated on the far edge of the base for x and y (`mirror`, gnuplot's default).
    pub mirror: [bool; 2],
    /// Minor tic values of x, y and z.
    pub minor: [Vec<f64>; 3],
}

impl TicGeometry {
    /// gnuplot's marks for tics `v_tic` long (mm) on a page whose `xscaler`, `yscaler` (mm)
    /// and view scale are given: x and y marks `v_tic / xyscaler` of the width across the
    /// base, z marks `h_tic` along the screen's x.
    pub fn gnuplot(tic: f64, scalers: (f64, f64), scale: f64) -> Self {
        let xyscaler = (scalers.0 * scalers.1).sqrt();
        Self {
            across: Some(tic / xyscaler),
            z_right: Some(tic / (scalers.0 * 0.5 * scale)),
            ..Self::default()
        }
    }
}

/// [`axes`] with the tics of each range, values and labels, given by `tics(axis, min, max)`
/// (axis 0, 1, 2 for x, y, z).
pub fn axes_with_tics(
    map: &BoxMap,
    view: &View,
    tics: &dyn Fn(usize, f64, f64) -> Vec<(f64, String)>,
) -> Axes {
    axes_with_geometry(map, view, tics, &TicGeometry::default())
}

/// [`axes_with_tics`] with marks drawn as `geometry` says.
///
/// The base outline, then the x and y tics along the base edges nearer the viewer, then the
/// z axis at the leftmost base corner with its tics.
pub fn axes_with_geometry(
    map: &BoxMap,
    view: &View,
    tics: &dyn Fn(usize, f64, f64) -> Vec<(f64, String)>,
    geometry: &TicGeometry,
) -> Axes {
    let zb = -(1.0 + 2.0 * map.ticslevel) * map.z_half();
    let (hx, hy) = (map.half.x, map.half.y);
    let corner = |sx: f64, sy: f64| Point3::new(sx * hx, sy * hy, zb);
    let base = Base {
        map,
        view,
        geometry,
        zb,
        corners: [
            corner(-1.0, -1.0),
            corner(1.0, -1.0),
            corner(1.0, 1.0),
            corner(-1.0, 1.0),
        ],
    };
    let mut out = Axes::default();
    for k in 0..4 {
        out.segments
            .push([base.corners[k], base.corners[(k + 1) % 4]]);
    }
    base.base_tics(0, tics, &mut out);
    base.base_tics(1, tics, &mut out);
    base.z_axis(tics, &mut out);
    out
}

/// The box's base plane (at `zb`, its `corners`) as [`axes_with_geometry`] draws tics on it.
struct Base<'a> {
    map: &'a BoxMap,
    view: &'a View,
    geometry: &'a TicGeometry,
    zb: f64,
    corners: [Point3; 4],
}

/// Whether 0 lies strictly inside the range between `lo` and `hi`.
fn holds_zero(lo: f64, hi: f64) -> bool {
    lo.min(hi) < 0.0 && 0.0 < lo.max(hi)
}

impl Base<'_> {
    /// Whether the segment `a`–`b` is seen side-on enough for tics: an axis seen (nearly)
    /// end-on would pile all its labels on one spot.
    fn seen(&self, a: Point3, b: Point3) -> bool {
        match (self.view.project(a), self.view.project(b)) {
            (Some(pa), Some(pb)) => (pb - pa).truncate().length() > 0.2 * (b - a).length(),
            _ => false,
        }
    }

    /// Of `a` and `b`, the one nearer the viewer.
    fn nearer(&self, a: Point3, b: Point3) -> Point3 {
        let toward = self.view.toward_viewer(self.map.centre());
        if (a - b).dot(toward) >= 0.0 {
            a
        } else {
            b
        }
    }

    /// The mark of axis `k` at `at` reaching across the base by `across` (the vector from the
    /// tic's edge to the far one, at `edge` on the near one), minor or major; and its mirror on
    /// the far edge.
    fn mark(
        &self,
        k: usize,
        (at, edge): (Point3, Point3),
        across: Vector3,
        minor: bool,
        out: &mut Axes,
    ) {
        let look = self.geometry.looks[k];
        let scale = if minor { look.scale.1 } else { look.scale.0 };
        let sign = if look.inward { 1.0 } else { -1.0 };
        let mark = match self.geometry.across {
            Some(f) => across * (f * scale * sign),
            None => across.normalize_or_zero() * (TIC * scale * sign),
        };
        if mark != Vector3::ZERO {
            out.segments.push([at, at + mark]);
            if self.geometry.mirror[k] {
                out.segments.push([edge + across, edge + across - mark]);
            }
        }
    }

    /// The major (labelled) and minor tics of base axis `k` (0 for x, 1 for y): along the
    /// base edge nearer the viewer, or with `set xtics axis` on the line through 0 of the
    /// other axis when its range holds 0.
    fn base_tics(
        &self,
        k: usize,
        tics: &dyn Fn(usize, f64, f64) -> Vec<(f64, String)>,
        out: &mut Axes,
    ) {
        let (map, zb) = (self.map, self.zb);
        let j = 1 - k;
        // A point of the base, and a vector in it, by their coordinates along and across axis k.
        let on = |along: f64, other: f64| match k {
            0 => Point3::new(along, other, zb),
            _ => Point3::new(other, along, zb),
        };
        let flat = |along: f64, other: f64| match k {
            0 => Vector3::new(along, other, 0.0),
            _ => Vector3::new(other, along, 0.0),
        };
        let (h, h_other) = (map.half[k], map.half[j]);
        let seen = self.seen(on(-h, 0.0), on(h, 0.0));
        let edge = self.nearer(on(0.0, -h_other), on(0.0, h_other))[j];
        let across = flat(0.0, -2.0 * edge);
        let zero = map.apply(Point3::new(0.0, 0.0, 0.0));
        let line = if self.geometry.looks[k].on_axis && holds_zero(map.lo[j], map.hi[j]) {
            zero[j]
        } else {
            edge
        };
        let at = |v: f64| {
            let mut p = map.lo;
            p[k] = v;
            on(map.apply(p)[k], line)
        };
        let ends = |v: f64| {
            let at = at(v);
            (at, on(at[k], edge))
        };
        for (v, text) in tics(k, map.lo[k], map.hi[k]).into_iter().filter(|_| seen) {
            let (at, edge_at) = ends(v);
            self.mark(k, (at, edge_at), across, false, out);
            out.labels.push(TicLabel {
                at,
                outward: flat(0.0, edge.signum()),
                across,
                text,
            });
        }
        for v in self.geometry.minor[k].iter().filter(|_| seen) {
            self.mark(k, ends(*v), across, true, out);
        }
    }

    /// The z axis at the leftmost base corner, from the base plane (or the bottom of the z
    /// range when the plane cuts the box) to the top of the z range, with its major (labelled)
    /// and minor tics — with `set ztics axis` on the line x = y = 0 when both ranges hold 0.
    fn z_axis(&self, tics: &dyn Fn(usize, f64, f64) -> Vec<(f64, String)>, out: &mut Axes) {
        let (map, view, geometry, zb) = (self.map, self.view, self.geometry, self.zb);
        let screen_x = |p: Point3| view.project(p).map_or(0.0, |s| s.x);
        let left = self
            .corners
            .iter()
            .copied()
            .min_by(|a, b| screen_x(*a).total_cmp(&screen_x(*b)))
            .unwrap_or(self.corners[0]);
        let top = Point3::new(left.x, left.y, map.z_half());
        let floor = Point3::new(left.x, left.y, zb.min(-map.z_half()));
        out.segments.push([floor, top]);
        let inward = Vector3::new(-left.x, -left.y, 0.0).normalize_or_zero();
        // gnuplot's z marks run along the screen's x, into the box.
        let z_mark = match geometry.z_right {
            Some(length) => screen_right(view, length),
            None => inward * TIC,
        };
        let z_seen = self.seen(left, top);
        let zero = map.apply(Point3::new(0.0, 0.0, 0.0));
        let z_column = if geometry.looks[2].on_axis
            && holds_zero(map.lo.x, map.hi.x)
            && holds_zero(map.lo.y, map.hi.y)
        {
            (zero.x, zero.y)
        } else {
            (left.x, left.y)
        };
        let z_at = |v: f64| {
            Point3::new(
                z_column.0,
                z_column.1,
                map.apply(Point3::new(map.lo.x, map.lo.y, v)).z,
            )
        };
        let z_mark_at = |at: Point3, minor: bool, out: &mut Axes| {
            let look = geometry.looks[2];
            let scale = if minor { look.scale.1 } else { look.scale.0 };
            let sign = if look.inward { 1.0 } else { -1.0 };
            if scale != 0.0 {
                out.segments.push([at, at + z_mark * (scale * sign)]);
            }
        };
        for (v, text) in tics(2, map.lo.z, map.hi.z).into_iter().filter(|_| z_seen) {
            let at = z_at(v);
            z_mark_at(at, false, out);
            out.labels.push(TicLabel {
                at,
                outward: -inward,
                across: Vector3::ZERO,
                text,
            });
        }
        for v in geometry.minor[2].iter().filter(|_| z_seen) {
            z_mark_at(z_at(*v), true, out);
        }
    }
}

/// A horizontal box-space vector (in the base plane) that projects onto the screen's +x,
/// `length` screen units long (zero when the base is seen edge-on).
fn screen_right(view: &View, length: f64) -> Vector3 {
    let p = |d: Vector3| match (view.project(Point3::ZERO), view.project(Point3::ZERO + d)) {
        (Some(a), Some(b)) => (b - a).truncate(),
        _ => Point2::ZERO,
    };
    let (ex, ey) = (p(Vector3::X), p(Vector3::Y));
    // a·ex + b·ey with no screen y: (a, b) = (ey.y, −ex.y).
    let d = Vector3::new(ey.y, -ex.y, 0.0);
    let on_screen = ex * d.x + ey * d.y;
    if on_screen.x.abs() < 1e-12 {
        return Vector3::ZERO;
    }
    d * (length / on_screen.x)
}

/// The page-space direction (unit) of box-space direction `d` at box point `at`.
pub fn screen_direction(view: &View, at: Point3, d: Vector3) -> Point2 {
    match (view.project(at), view.project(at + d * 1e-3)) {
        (Some(a), Some(b)) => (b - a).truncate().normalize_or_zero(),
        _ => Point2::ZERO,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::surface::GnuplotView;

    #[test]
    fn box_map_normalises_and_places_the_base_below() {
        let m = BoxMap {
            lo: Point3::new(-3.0, -3.0, 0.0),
            hi: Point3::new(3.0, 3.0, 1.0),
            scale_z: 1.0,
            half: Vector3::ONE,
            ticslevel: 0.5,
        };
        assert_eq!(
            m.apply(Point3::new(3.0, -3.0, 0.5)),
            Point3::new(1.0, -1.0, 0.0)
        );
        assert_eq!(m.base_z(), -0.5);
        assert_eq!(m.apply(Point3::new(0.0, 0.0, m.base_z())).z, -2.0);
    }

    #[test]
    fn an_axis_seen_end_on_gets_no_tic_labels() {
        let m = BoxMap {
            lo: Point3::new(-10.0, -10.0, -1.0),
            hi: Point3::new(10.0, 10.0, 1.0),
            scale_z: 1.0,
            half: Vector3::ONE,
            ticslevel: 0.5,
        };
        let count = |view: &str| {
            let v: GnuplotView = view.parse().unwrap();
            let a = axes(&m, &v.view(m.centre(), None).unwrap());
            let z = a
                .labels
                .iter()
                .filter(|l| l.outward.x != 0.0 && l.outward.y != 0.0)
                .count();
            (a.labels.len(), z)
        };
        let (all, z) = count("60,30");
        assert!(z > 0 && all > z, "the default view labels all three axes");
        // view 0,0 looks straight down the z axis: no z labels piled on one corner.
        let (_, z_top) = count("0,0");
        assert_eq!(z_top, 0);
    }

    #[test]
    fn default_view_puts_tics_where_gnuplot_does() {
        let m = BoxMap {
            lo: Point3::new(-10.0, -10.0, -1.0),
            hi: Point3::new(10.0, 10.0, 1.0),
            scale_z: 1.0,
            half: Vector3::ONE,
            ticslevel: 0.5,
        };
        let view = GnuplotView::default().view(m.centre(), None).unwrap();
        let a = axes(&m, &view);
        // x tics on y = ymin (front), y tics on x = xmax (front right), z axis at (−1, −1)
        // (the leftmost corner at 60, 30).
        let x_labels: Vec<&TicLabel> = a.labels.iter().filter(|l| l.outward.y != 0.0).collect();
        assert!(x_labels.iter().all(|l| l.at.y == -1.0));
        assert_eq!(x_labels.first().unwrap().text, "-10");
        let y_labels: Vec<&TicLabel> = a.labels.iter().filter(|l| l.outward.x > 0.0).collect();
        assert!(!y_labels.is_empty() && y_labels.iter().all(|l| l.at.x == 1.0));
        let vertical = a
            .segments
            .iter()
            .find(|s| s[0].z != s[1].z && s[0].x == s[1].x && s[0].y == s[1].y);
        let v = vertical.unwrap();
        assert_eq!((v[0].x, v[0].y, v[0].z, v[1].z), (-1.0, -1.0, -2.0, 1.0));
    }
}
