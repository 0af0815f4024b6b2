//! Contour lines (gnuplot's `set contour`, `set cntrparam levels`): marching triangles over the
//! grid's cell triangles with exact linear interpolation, joined into continuous polylines.
//!
//! Each cell is split into two triangles ([`Diagonal`]); on each, the level set of the linear
//! interpolant of z is a straight segment between two triangle sides. A crossing point is
//! computed once per grid edge (always from its lower-numbered node), so the two triangles
//! sharing an edge meet at the identical point, and segments are chained through those shared
//! edges, as gnuplot's contour.c traces them. A node exactly at the level counts as above it.
//! On [`Diagonal::Main`] the points lie on the surface's triangles (z = level exactly), so
//! contours drawn on the surface are hidden exactly where the surface hides them;
//! [`Diagonal::Anti`] is gnuplot's split and gnuplot's points.

use super::SurfaceGrid;
use crate::curve::nice_ticks;
use crate::error::{Error, Result};
use crate::geom::Point3;
use std::collections::{HashMap, HashSet};
use std::str::FromStr;

/// Which z values get a contour (gnuplot's `set cntrparam levels ...`).
#[derive(Debug, Clone, PartialEq)]
pub enum Levels {
    /// About `n` levels at nice values (1, 2 or 5 × 10^k steps) inside the z range.
    Auto(usize),
    /// Exactly these levels.
    Discrete(Vec<f64>),
    /// `start, start + step, …` up to `end` (inclusive).
    Incremental {
        /// First level.
        start: f64,
        /// Step (positive).
        step: f64,
        /// Last level at most.
        end: f64,
    },
}

impl Default for Levels {
    /// gnuplot's default: `auto 5`.
    fn default() -> Self {
        Levels::Auto(5)
    }
}

impl Levels {
    /// The level values for data spanning `zmin..=zmax`: increasing, finite, each once.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a non-finite value, a non-positive step, or more than 10 000
    /// levels.
    pub fn values(&self, zmin: f64, zmax: f64) -> Result<Vec<f64>> {
        let mut v = match self {
            // About `n` levels at nice values strictly inside the data's range (a level at an
            // extreme would be a point), as gnuplot's `cntrparam levels auto n`.
            Levels::Auto(n) => nice_ticks(zmin, zmax, (*n).max(1) + 2)
                .into_iter()
                .filter(|z| *z > zmin && *z < zmax)
                .collect(),
            Levels::Discrete(list) => list.clone(),
            Levels::Incremental { start, step, end } => {
                if !(start.is_finite() && end.is_finite() && step.is_finite() && *step > 0.0) {
                    return Err(Error::invalid(
                        "contour levels",
                        "incremental needs finite start and end and a positive step",
                    ));
                }
                let count = ((end - start) / step + 1e-9).floor();
                if count > 10_000.0 {
                    return Err(Error::invalid("contour levels", "more than 10000 levels"));
                }
                (0..=count.max(-1.0) as i64)
                    .map(|k| start + step * k as f64)
                    .collect()
            }
        };
        if v.iter().any(|z| !z.is_finite()) || v.len() > 10_000 {
            return Err(Error::invalid(
                "contour levels",
                "levels must be finite, at most 10000",
            ));
        }
        v.sort_by(f64::total_cmp);
        v.dedup();
        Ok(v)
    }
}

impl FromStr for Levels {
    type Err = Error;

    /// `auto:N`, `discrete:z1,z2,…` or `incremental:start,step,end` (also `auto` alone: 5).
    fn from_str(s: &str) -> Result<Self> {
        let bad = |m: &str| Error::invalid("contour levels", format!("'{s}': {m}"));
        let (kind, rest) = s.split_once(':').unwrap_or((s, ""));
        let numbers = || -> Result<Vec<f64>> {
            rest.split(',')
                .map(|t| {
                    t.trim()
                        .parse::<f64>()
                        .ok()
                        .filter(|v| v.is_finite())
                        .ok_or_else(|| bad("expected finite numbers separated by commas"))
                })
                .collect()
        };
        match kind.trim() {
            "auto" if rest.trim().is_empty() => Ok(Levels::Auto(5)),
            "auto" => rest
                .trim()
                .parse::<usize>()
                .ok()
                .filter(|n| (1..=1000).contains(n))
                .map(Levels::Auto)
                .ok_or_else(|| bad("expected auto:N with N from 1 to 1000")),
            "discrete" => Ok(Levels::Discrete(numbers()?)),
            "incremental" => match numbers()?.as_slice() {
                &[start, step, end] => Ok(Levels::Incremental { start, step, end }),
                _ => Err(bad("expected incremental:start,step,end")),
            },
            _ => Err(bad(
                "expected auto:N, discrete:z1,z2,... or incremental:start,step,end",
            )),
        }
    }
}

/// One contour polyline.
#[derive(Debug, Clone, PartialEq)]
pub struct ContourLine {
    /// The level (z of every point).
    pub level: f64,
    /// The points, on grid edges (one point alone where the level only touches a node); a
    /// closed line does not repeat its first point.
    pub points: Vec<Point3>,
    /// Whether the line closes on itself.
    pub closed: bool,
}

/// A grid edge a crossing lies on, by its two node indices (lower first). Each edge belongs
/// to at most two triangles and each triangle holds at most one segment, so chaining through
/// edges (as gnuplot's `trace_contour` does) never meets a fork, even where the level passes
/// through a node and several edges cross it at the same point.
type Key = (usize, usize);

/// The contour lines of `grid` at each level, level by level (in the order given), each level's
/// lines in the order their first segment appears scanning the cells row by row.
pub fn contour_lines(grid: &SurfaceGrid, levels: &[f64]) -> Vec<ContourLine> {
    contour_lines_split(grid, levels, Diagonal::Main)
}

/// Which diagonal splits each grid cell into the two triangles contours are traced on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Diagonal {
    /// `(i, j)–(i+1, j+1)`: [`SurfaceGrid::cell_triangles`], the split of the hidden-line
    /// occluders. Every crossing is kept, the diagonals' too, so contours on the surface lie
    /// exactly on the occluding triangles.
    #[default]
    Main,
    /// `(i+1, j)–(i, j+1)`: gnuplot's (contour.c's `gen_triangle`), so that a saddle's level
    /// closes the way gnuplot's does; and as gnuplot (`trace_contour`: "do not allocate
    /// contour points on diagonal edges") the crossings of the diagonals are passed through
    /// but not kept, so a line runs straight from one cell side to the next. For contours
    /// that no surface hides (on the base, or without hidden3d).
    Anti,
}

impl Diagonal {
    /// The two triangles of cell `(i, j)`, counter-clockwise in `(u, v)`.
    fn triangles(self, i: usize, j: usize) -> [[(usize, usize); 3]; 2] {
        match self {
            Diagonal::Main => SurfaceGrid::cell_triangles(i, j),
            Diagonal::Anti => [
                [(i, j), (i + 1, j), (i, j + 1)],
                [(i + 1, j), (i + 1, j + 1), (i, j + 1)],
            ],
        }
    }
}

/// [`contour_lines`] on cells split along `diagonal`.
///
/// As gnuplot's contour.c: an edge crosses the level when exactly one of its ends is at or
/// above it (a node on the level counts as above); the crossing is interpolated linearly and
/// clamped to the edge; consecutive points closer than 10⁻⁵ of the grid's x and y extents are
/// one. A level that only touches the grid at a node gives a line of one point (gnuplot keeps
/// such a level in its key); a level no edge crosses gives no line.
pub fn contour_lines_split(
    grid: &SurfaceGrid,
    levels: &[f64],
    diagonal: Diagonal,
) -> Vec<ContourLine> {
    let unit = grid.bounds().map_or((1.0, 1.0), |(lo, hi)| {
        let positive = |d: f64| if d > 0.0 { d } else { 1.0 };
        (positive(hi.x - lo.x), positive(hi.y - lo.y))
    });
    levels
        .iter()
        .filter(|l| l.is_finite())
        .flat_map(|&level| level_lines(grid, level, diagonal, unit))
        .collect()
}

fn level_lines(
    grid: &SurfaceGrid,
    level: f64,
    diagonal: Diagonal,
    unit: (f64, f64),
) -> Vec<ContourLine> {
    let (nu, nv) = grid.size();
    let mut points: HashMap<Key, Point3> = HashMap::new();
    let mut skipped: HashSet<Key> = HashSet::new();
    let mut segments: Vec<(Key, Key)> = Vec::new();
    let mut crossing = |a: (usize, usize), b: (usize, usize)| -> Key {
        let (ia, ib) = (grid.node_index(a.0, a.1), grid.node_index(b.0, b.1));
        let (key, pl, ph) = if ia < ib {
            ((ia, ib), grid.point(a.0, a.1), grid.point(b.0, b.1))
        } else {
            ((ib, ia), grid.point(b.0, b.1), grid.point(a.0, a.1))
        };
        if diagonal == Diagonal::Anti && a.0 != b.0 && a.1 != b.1 {
            skipped.insert(key);
        }
        points.entry(key).or_insert_with(|| {
            let (pl, ph) = (pl.unwrap_or_default(), ph.unwrap_or_default());
            let t = ((level - pl.z) / (ph.z - pl.z)).clamp(0.0, 1.0);
            let p = pl + (ph - pl) * t;
            Point3::new(p.x, p.y, level)
        });
        key
    };
    for j in 0..nv - 1 {
        for i in 0..nu - 1 {
            if !grid.cell_defined(i, j) {
                continue;
            }
            for tri in diagonal.triangles(i, j) {
                let z = tri.map(|(a, b)| grid.point(a, b).map_or(0.0, |p| p.z));
                let above = z.map(|v| v >= level);
                // The vertex alone on its side, if any: the segment joins its two sides.
                let lone = match above {
                    [a, b, c] if a == b && b == c => continue,
                    [a, b, _] if a == b => 2,
                    [a, _, c] if a == c => 1,
                    _ => 0,
                };
                let (p, q, r) = (tri[lone], tri[(lone + 1) % 3], tri[(lone + 2) % 3]);
                let (k1, k2) = (crossing(p, q), crossing(r, p));
                // Oriented so that the higher ground is on the left.
                segments.push(if above[lone] { (k1, k2) } else { (k2, k1) });
            }
        }
    }
    chain(&segments, &points, &skipped, level, unit)
}

/// Joins segments sharing end keys into polylines (each segment used once), leaving out the
/// points of `skipped` edges and points that repeat the one before (to 10⁻⁵ of `unit`).
fn chain(
    segments: &[(Key, Key)],
    points: &HashMap<Key, Point3>,
    skipped: &HashSet<Key>,
    level: f64,
    unit: (f64, f64),
) -> Vec<ContourLine> {
    let mut at: HashMap<Key, Vec<usize>> = HashMap::new();
    for (s, &(a, b)) in segments.iter().enumerate() {
        at.entry(a).or_default().push(s);
        at.entry(b).or_default().push(s);
    }
    let mut used = vec![false; segments.len()];
    let next_from = |key: Key, used: &mut Vec<bool>| -> Option<Key> {
        let s = *at.get(&key)?.iter().find(|&&s| !used[s])?;
        used[s] = true;
        let (a, b) = segments[s];
        Some(if a == key { b } else { a })
    };
    let near = |p: &Point3, q: &Point3| {
        ((p.x - q.x) / unit.0).abs() < 1e-5 && ((p.y - q.y) / unit.1).abs() < 1e-5
    };
    let mut lines = Vec::new();
    for s in 0..segments.len() {
        if used[s] {
            continue;
        }
        used[s] = true;
        let (start, second) = segments[s];
        let mut forward = vec![start, second];
        let mut closed = false;
        while let Some(k) = next_from(*forward.last().expect("non-empty"), &mut used) {
            if k == start {
                closed = true;
                break;
            }
            forward.push(k);
        }
        if !closed {
            let mut backward = Vec::new();
            let mut cur = start;
            while let Some(k) = next_from(cur, &mut used) {
                backward.push(k);
                cur = k;
            }
            backward.reverse();
            backward.extend(forward);
            forward = backward;
        }
        let mut pts: Vec<Point3> = Vec::with_capacity(forward.len());
        for k in forward.iter().filter(|k| !skipped.contains(k)) {
            let p = points[k];
            if pts.last().is_none_or(|q| !near(q, &p)) {
                pts.push(p);
            }
        }
        if closed && pts.len() > 1 && near(&pts[0], &pts[pts.len() - 1]) {
            pts.pop();
        }
        if !pts.is_empty() {
            lines.push(ContourLine {
                level,
                closed: closed && pts.len() >= 3,
                points: pts,
            });
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A saddle cell (z = 1 at two opposite corners, −1 at the others): the split decides
    /// which two corners the level 0 keeps together, the main diagonal joining (0,0)–(1,1),
    /// gnuplot's the other pair.
    #[test]
    fn the_diagonal_decides_how_a_saddle_closes() {
        let z = [1.0, -1.0, -1.0, 1.0];
        let points = (0..4)
            .map(|k| Some(Point3::new((k % 2) as f64, (k / 2) as f64, z[k])))
            .collect();
        let grid = SurfaceGrid::new(2, 2, points).unwrap();
        let ends = |d: Diagonal| {
            let lines = contour_lines_split(&grid, &[0.0], d);
            let mut ends: Vec<(f64, f64)> = lines
                .iter()
                .map(|l| {
                    let (a, b) = (l.points[0], l.points[l.points.len() - 1]);
                    (a.x + a.y, b.x + b.y)
                })
                .collect();
            ends.sort_by(|a, b| a.partial_cmp(b).unwrap());
            (lines.len(), ends)
        };
        let (main, anti) = (ends(Diagonal::Main), ends(Diagonal::Anti));
        assert_eq!((main.0, anti.0), (2, 2));
        assert_ne!(
            main.1, anti.1,
            "the two splits join the crossings differently"
        );
    }

    #[test]
    fn circles_of_x2_plus_y2_are_closed_loops_at_the_level() {
        let g =
            SurfaceGrid::function(|x, y| x * x + y * y, (-2.0, 2.0), (-2.0, 2.0), 41, 41).unwrap();
        let lines = contour_lines(&g, &[1.0, 2.0]);
        assert_eq!(lines.len(), 2, "one loop per level");
        let h = 0.1;
        for (line, r2) in lines.iter().zip([1.0, 2.0]) {
            assert!(line.closed);
            assert_eq!(line.level, r2);
            assert!(line.points.len() > 40);
            for p in &line.points {
                assert_eq!(p.z, r2);
                // Linear interpolation overshoots a convex function's level set by O(h²).
                let r = (p.x * p.x + p.y * p.y).sqrt();
                assert!(r <= r2.sqrt() + 1e-12 && r > r2.sqrt() - h * h, "{r}");
            }
            // The loop really closes: last point next to the first, as far as any two others.
            let gap = (line.points[0] - *line.points.last().unwrap()).length();
            assert!(gap < 2.0 * h, "{gap}");
        }
    }

    #[test]
    fn lines_of_x_plus_y_are_exact_and_open() {
        let f = |x: f64, y: f64| x + 2.0 * y;
        let g = SurfaceGrid::function(f, (0.0, 1.0), (0.0, 1.0), 13, 9).unwrap();
        let levels = Levels::Incremental {
            start: 0.25,
            step: 0.5,
            end: 2.9,
        }
        .values(0.0, 3.0)
        .unwrap();
        assert_eq!(levels, vec![0.25, 0.75, 1.25, 1.75, 2.25, 2.75]);
        let lines = contour_lines(&g, &levels);
        assert_eq!(lines.len(), levels.len(), "one straight line per level");
        for l in &lines {
            assert!(!l.closed);
            for p in &l.points {
                assert!((f(p.x, p.y) - l.level).abs() < 1e-9);
            }
            // It runs from border to border.
            let on_border = |p: &Point3| {
                [p.x, p.y]
                    .iter()
                    .any(|c| c.abs() < 1e-12 || (c - 1.0).abs() < 1e-12)
            };
            assert!(on_border(&l.points[0]) && on_border(l.points.last().unwrap()));
        }
    }

    #[test]
    fn undefined_nodes_cut_contours_and_levels_parse() {
        let g = SurfaceGrid::function(
            |x, y| {
                if x.abs() < 0.3 {
                    f64::NAN
                } else {
                    x * x + y * y
                }
            },
            (-2.0, 2.0),
            (-2.0, 2.0),
            21,
            21,
        )
        .unwrap();
        let lines = contour_lines(&g, &[1.0]);
        assert_eq!(lines.len(), 2, "the hole cuts the circle in two arcs");
        assert!(lines
            .iter()
            .all(|l| !l.closed && l.points.iter().all(|p| p.x.abs() > 0.2)));
        assert_eq!("auto:7".parse::<Levels>().unwrap(), Levels::Auto(7));
        assert_eq!(
            "discrete:1,0.5"
                .parse::<Levels>()
                .unwrap()
                .values(0.0, 1.0)
                .unwrap(),
            vec![0.5, 1.0]
        );
        assert!("incremental:1,2".parse::<Levels>().is_err());
        assert!("discrete:1,nan".parse::<Levels>().is_err());
        // The sinc demo's data range: levels every 0.2 inside it, none at or beyond the extremes.
        assert_eq!(
            Levels::Auto(5).values(-0.22, 1.0).unwrap(),
            vec![-0.2, 0.0, 0.2, 0.4, 0.6, 0.8]
        );
        assert_eq!(Levels::Auto(3).values(0.0, 3.0).unwrap(), vec![1.0, 2.0]);
    }
}
