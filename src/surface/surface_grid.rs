//! [`SurfaceGrid`]: a surface sampled on a rectangular grid of nodes (gnuplot's "grid data"),
//! from a function z = f(x, y), a parametric surface, or a data file (read by `gnuplot`).
//!
//! Node `(i, j)` is the `i`-th point of the `j`-th iso line: `i` runs along u (x for z = f(x, y)),
//! `j` along v (y). A node may be *undefined* (the function was not finite there, or the data
//! file had `?`); cells touching an undefined node are dropped and so are iso-line segments
//! ending at one, which leaves holes rather than spikes.

use crate::error::{Error, Result};
use crate::geom::Point3;
use crate::model::{Mesh, Winding};
use crate::scene::{EdgeSelection, Model};
use rayon::prelude::*;

/// A surface sampled at `nu × nv` nodes, some of which may be undefined.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceGrid {
    nu: usize,
    nv: usize,
    points: Vec<Option<Point3>>,
}

/// `n` values from `lo` to `hi`, both ends exact.
fn steps(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| {
            if k + 1 == n {
                hi
            } else {
                lo + (hi - lo) * (k as f64 / (n - 1) as f64)
            }
        })
        .collect()
}

fn check_range(what: &'static str, (lo, hi): (f64, f64)) -> Result<()> {
    if lo.is_finite() && hi.is_finite() && lo != hi {
        Ok(())
    } else {
        Err(Error::invalid(
            what,
            format!("[{lo}:{hi}]: expected two different finite numbers"),
        ))
    }
}

fn check_count(what: &'static str, n: usize) -> Result<()> {
    if (2..=100_000).contains(&n) {
        Ok(())
    } else {
        Err(Error::invalid(what, format!("{n}: expected 2 to 100000")))
    }
}

impl SurfaceGrid {
    /// A grid from its nodes, `points[j * nu + i]`; `None` marks an undefined node.
    ///
    /// # Errors
    /// [`Error::Invalid`] when `nu` or `nv` is below 2, the point count is not `nu · nv`, or a
    /// defined point is not finite.
    pub fn new(nu: usize, nv: usize, points: Vec<Option<Point3>>) -> Result<Self> {
        if nu < 2 || nv < 2 || nu.checked_mul(nv) != Some(points.len()) {
            return Err(Error::invalid(
                "surface grid",
                format!(
                    "{} points for a {nu} × {nv} grid (at least 2 × 2)",
                    points.len()
                ),
            ));
        }
        if let Some(k) = points
            .iter()
            .position(|p| p.is_some_and(|p| !p.is_finite()))
        {
            return Err(Error::invalid(
                "surface grid",
                format!("node ({}, {}) is not finite", k % nu, k / nu),
            ));
        }
        Ok(Self { nu, nv, points })
    }

    /// z = f(x, y) at `nx × ny` nodes spanning `x` and `y` (ends included), sampled in parallel;
    /// non-finite values are undefined nodes.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a non-finite or empty range or fewer than 2 (more than 100 000)
    /// nodes a side.
    pub fn function<F>(f: F, x: (f64, f64), y: (f64, f64), nx: usize, ny: usize) -> Result<Self>
    where
        F: Fn(f64, f64) -> f64 + Sync,
    {
        check_range("x range", x)?;
        check_range("y range", y)?;
        check_count("samples", nx)?;
        check_count("samples", ny)?;
        let (xs, ys) = (steps(x.0, x.1, nx), steps(y.0, y.1, ny));
        let points = ys
            .par_iter()
            .flat_map_iter(|&yv| {
                let f = &f;
                xs.iter().map(move |&xv| {
                    let z = f(xv, yv);
                    z.is_finite().then(|| Point3::new(xv, yv, z))
                })
            })
            .collect();
        Self::new(nx, ny, points)
    }

    /// The parametric surface `(x(u, v), y(u, v), z(u, v))` at `nu × nv` nodes, sampled in
    /// parallel; a node where any coordinate is not finite is undefined.
    ///
    /// # Errors
    /// As [`SurfaceGrid::function`] for the u and v ranges and counts.
    pub fn parametric<F>(xyz: F, u: (f64, f64), v: (f64, f64), nu: usize, nv: usize) -> Result<Self>
    where
        F: Fn(f64, f64) -> Point3 + Sync,
    {
        check_range("u range", u)?;
        check_range("v range", v)?;
        check_count("samples", nu)?;
        check_count("samples", nv)?;
        let (us, vs) = (steps(u.0, u.1, nu), steps(v.0, v.1, nv));
        let points = vs
            .par_iter()
            .flat_map_iter(|&vv| {
                let xyz = &xyz;
                us.iter().map(move |&uv| {
                    let p = xyz(uv, vv);
                    p.is_finite().then_some(p)
                })
            })
            .collect();
        Self::new(nu, nv, points)
    }

    /// Nodes along u and along v.
    pub fn size(&self) -> (usize, usize) {
        (self.nu, self.nv)
    }

    /// Node `(i, j)`, `None` when undefined or out of the grid.
    pub fn point(&self, i: usize, j: usize) -> Option<Point3> {
        if i < self.nu && j < self.nv {
            self.points[j * self.nu + i]
        } else {
            None
        }
    }

    /// Index of node `(i, j)` in `points`.
    pub fn node_index(&self, i: usize, j: usize) -> usize {
        j * self.nu + i
    }

    /// Whether cell `(i, j)` (between nodes `i..=i+1`, `j..=j+1`) has four defined corners.
    pub fn cell_defined(&self, i: usize, j: usize) -> bool {
        i + 1 < self.nu
            && j + 1 < self.nv
            && [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)]
                .iter()
                .all(|&(a, b)| self.point(a, b).is_some())
    }

    /// The two triangles of cell `(i, j)` as node coordinates, split along the diagonal
    /// `(i, j)–(i+1, j+1)`; both run counter-clockwise in `(u, v)`. Contours and the hidden-line
    /// occluders use the same split, so surface contours lie exactly on the occluding planes.
    pub fn cell_triangles(i: usize, j: usize) -> [[(usize, usize); 3]; 2] {
        [
            [(i, j), (i + 1, j), (i + 1, j + 1)],
            [(i, j), (i + 1, j + 1), (i, j + 1)],
        ]
    }

    /// Bounding box of the defined nodes, `None` when none is defined.
    pub fn bounds(&self) -> Option<(Point3, Point3)> {
        self.points.iter().flatten().fold(None, |acc, p| match acc {
            None => Some((*p, *p)),
            Some((lo, hi)) => Some((lo.min(*p), hi.max(*p))),
        })
    }

    /// The defined cells as a quad mesh (vertices: every node, undefined ones at the origin
    /// and unused). Faces run counter-clockwise seen from the side `∂u × ∂v` points to (the top
    /// of z = f(x, y)).
    pub fn to_mesh(&self) -> Mesh {
        let vertices = self
            .points
            .iter()
            .map(|p| p.unwrap_or(Point3::ZERO))
            .collect();
        let mut faces = Vec::new();
        for j in 0..self.nv - 1 {
            for i in 0..self.nu - 1 {
                if self.cell_defined(i, j) {
                    let k = |a: usize, b: usize| self.node_index(a, b) as u32;
                    faces.push(vec![k(i, j), k(i + 1, j), k(i + 1, j + 1), k(i, j + 1)]);
                }
            }
        }
        Mesh::from_valid_parts(vertices, faces.into(), Winding::CounterClockwise)
    }

    /// The surface as a scene model for [`crate::render`]: every cell edge (the iso lines)
    /// drawn, `closed: false` so that no cell is culled — both sides of an open surface show.
    pub fn to_model(&self, name: impl Into<String>) -> Model {
        Model::new(name, self.to_mesh())
            .with_edges(EdgeSelection::All)
            .open()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn function_nodes_span_the_ranges_exactly_and_holes_are_undefined() {
        let g = SurfaceGrid::function(|x, y| 1.0 / (x * y), (-1.0, 1.0), (0.0, 2.0), 3, 5).unwrap();
        assert_eq!(g.size(), (3, 5));
        assert_eq!(g.point(2, 4).unwrap(), Point3::new(1.0, 2.0, 0.5));
        assert!(
            g.point(1, 2).is_none(),
            "x = 0: 1/0 is infinite, an undefined node"
        );
        assert!(g.point(0, 0).is_none(), "y = 0");
        assert!(!g.cell_defined(0, 1) && !g.cell_defined(1, 2));
        assert!(!g.cell_defined(0, 3), "(1, 3) has x = 0");
        let m = g.to_mesh();
        assert!(m.faces().is_empty(), "every cell touches x = 0 or y = 0");
    }

    #[test]
    fn mesh_faces_point_up_for_z_of_x_y() {
        let g = SurfaceGrid::function(|x, y| x + y, (0.0, 1.0), (0.0, 1.0), 3, 3).unwrap();
        let m = g.to_mesh();
        assert_eq!(m.faces().len(), 4);
        for f in 0..4 {
            let n = m.face_normal(f);
            assert!(n.z > 0.0, "{n}");
        }
        assert!(!g.to_model("s").closed);
    }

    #[test]
    fn sampling_is_the_same_on_any_thread_count() {
        let f = |x: f64, y: f64| (x * x + y * y).sin();
        let a = SurfaceGrid::function(f, (-3.0, 3.0), (-3.0, 3.0), 57, 41).unwrap();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let b = pool.install(|| SurfaceGrid::function(f, (-3.0, 3.0), (-3.0, 3.0), 57, 41));
        assert_eq!(a, b.unwrap());
    }
}
