//! Surfaces and gnuplot's `splot`: z = f(x, y), parametric and data-grid surfaces drawn as iso
//! lines with exact hidden-line removal, contour lines, 3D axes (LISTADO 5 and 6 and the seed's
//! GNUPLOT chapter: `splot`, `set hidden3d`, `set contour`, `set isosamples`, `set view`).
//!
//! - [`SurfaceGrid`]: sampling (in parallel, deterministically) and reading grid data; undefined
//!   nodes leave holes. [`SurfaceGrid::to_model`] gives a [`crate::scene::Model`] for
//!   [`crate::render`].
//! - [`contour_lines`] and [`Levels`]: marching triangles, joined polylines.
//! - [`GnuplotView`]: `set view rot_x, rot_z, scale, scale_z` as a camera.
//! - [`splot`]: the whole plot, with [`SplotOptions`].
//! - [`listing_view`]: the axonometry of the seed's LISTADO 5 and 6.
//!
//! The library takes closures (`Fn(f64, f64) -> f64`), not expressions; the command line builds
//! them from [`crate::expr::Compiled`].
//!
//! ```
//! use trazo::surface::{splot, SplotOptions, SurfaceGrid, SurfacePlot};
//! let f = |x: f64, y: f64| (x * x + y * y).sin() / (x * x + y * y);
//! let grid = SurfaceGrid::function(f, (-3.0, 3.0), (-3.0, 3.0), 30, 30)?;
//! let options = SplotOptions::default().with_hidden3d(true);
//! let plot = splot(&[SurfacePlot::new(grid)], &options)?;
//! assert!(plot.stats.visible_pieces > 0);
//! # Ok::<(), trazo::Error>(())
//! ```

mod axes;
mod contour;
mod gnuplot_view;
mod splot;
mod surface_grid;

pub use axes::{axes, Axes, BoxMap, TicLabel};
pub use contour::{contour_lines, contour_lines_split, ContourLine, Diagonal, Levels};
pub use gnuplot_view::GnuplotView;
pub use splot::{
    splot, ContourOptions, ContourPlace, GnuplotFrame, IsoLines, KeyLayout, SplotOptions, Splotted,
    SurfacePlot, ViewEqual,
};
pub use surface_grid::SurfaceGrid;

use crate::geom::{Point3, Vector3};
use crate::view::{Camera, Projection, View};

/// The projection of LISTADO 5 and 6 (`PROYECTA`): `Q1 = (y − x)·cos 30°`,
/// `Q2 = −(x + y)·sin 30° + z`. It is the isometric view from (1, 1, 1), z up, orthographic, at
/// scale √(3/2): screen coordinates of this view times √1.5 are the listing's `Q1, Q2` exactly
/// (the page fit removes the scale).
pub fn listing_view() -> View {
    let camera =
        Camera::new(Point3::ZERO, Vector3::ONE, 1.0, Vector3::Z).expect("a fixed, valid camera");
    View {
        camera,
        projection: Projection::Orthographic,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn listing_view_is_proyecta() {
        let v = listing_view();
        let (c30, s30) = (0.8660254037844387, 0.5);
        for p in [
            Point3::new(1.0, 0.0, 0.0),
            Point3::new(-5.0, 5.0, 0.3),
            Point3::new(2.5, -1.0, -4.0),
        ] {
            let s = v.project(p).unwrap() * 1.5f64.sqrt();
            let (q1, q2) = ((p.y - p.x) * c30, -(p.x + p.y) * s30 + p.z);
            assert!(
                (s.x - q1).abs() < 1e-12 && (s.y - q2).abs() < 1e-12,
                "{p}: {s}"
            );
        }
    }
}
