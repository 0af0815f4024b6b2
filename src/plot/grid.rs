//! [`Grid`]: gnuplot's `set grid` — lines across the frame at the major and minor tics of the
//! axes it names, in their own dashed grey layer behind the curves (`back`, the default) or in
//! front of them (`front`).

use crate::drawing::{Color, Layer, Pen};

/// gnuplot's grid settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Lines at the major tics of x, y, z (`set grid xtics ytics ztics`).
    pub major: [bool; 3],
    /// Lines at the minor tics (`mxtics`, `mytics`, `mztics`).
    pub minor: [bool; 3],
    /// Drawn after the curves (`front`) instead of before them (`back`).
    pub front: bool,
    /// Line width, mm (gnuplot's svg grid: 0.5 px at 96 px/in).
    pub width: f64,
    /// Dash pattern, mm; empty for solid lines (gnuplot's `lt 0` grid: 2 px on, 4 px off).
    pub dash: Vec<f64>,
}

impl Default for Grid {
    /// No grid lines; gnuplot's grey dotted pen, behind the curves.
    fn default() -> Self {
        Self {
            major: [false; 3],
            minor: [false; 3],
            front: false,
            width: 0.5 * PX,
            dash: gnuplot_dash(),
        }
    }
}

/// A pixel of gnuplot's svg terminal, mm.
const PX: f64 = 25.4 / 96.0;

/// gnuplot's dotted grid pattern (`stroke-dasharray='2,4'` in pixels), mm.
pub(crate) fn gnuplot_dash() -> Vec<f64> {
    vec![2.0 * PX, 4.0 * PX]
}

impl Grid {
    /// gnuplot's `set grid` alone: lines at the major x and y tics.
    pub fn major_xy() -> Self {
        Self {
            major: [true, true, false],
            ..Self::default()
        }
    }

    /// Whether any line is drawn.
    pub fn is_on(&self) -> bool {
        self.major.iter().chain(&self.minor).any(|b| *b)
    }

    /// The empty layer the grid lines go to: `grid`, pen 1 in grey, dashed.
    pub fn layer(&self) -> Layer {
        let pen = Pen {
            number: 1,
            color: Color::rgb(128, 128, 128),
            width: self.width,
        };
        Layer::new("grid", pen).with_dash(self.dash.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_grid_is_off_and_gnuplots_set_grid_is_major_x_and_y() {
        assert!(!Grid::default().is_on());
        let g = Grid::major_xy();
        assert!(g.is_on() && g.major == [true, true, false] && !g.front);
        let layer = g.layer();
        assert_eq!(layer.name, "grid");
        assert!((layer.dash[0] - 0.529).abs() < 1e-3 && (layer.dash[1] - 1.058).abs() < 1e-3);
    }
}
