//! [`GnuplotFrame`]: where gnuplot 5.4 puts a 3D plot on its terminal's page (graph3d.c's
//! `boundary3d` and the `xscaler`/`yscaler` of its projection), so that a `trazo gnuplot`
//! page overlays gnuplot's own.
//!
//! gnuplot normalises the box to −1…1 on x and y and on z from the base plane (the `ticslevel`
//! gap) to the top of the z range, turns it by the view, scales it by half the view's scale,
//! and maps the result to the terminal with separate horizontal and vertical factors, 4/7 of the
//! plot area's width and height: the picture takes the page's shape. The plot area is the page
//! less two characters and a tic on the left and right, 2.5 lines at the bottom and the title's
//! lines plus 1.5 at the top.

use crate::geom::{Point2, Transform2};

/// One millimetre in the svg terminal's pixels (96 px per inch).
const PX: f64 = 25.4 / 96.0;

/// A gnuplot terminal's character and tic sizes, and the title lines of the page.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GnuplotFrame {
    /// Lines of the title (0: no title).
    pub title_lines: usize,
    /// Average character width, mm (gnuplot's `h_char`).
    pub char_width: f64,
    /// Line height, mm (`v_char`).
    pub char_height: f64,
    /// Tic length, mm (`h_tic`, `v_tic`).
    pub tic: f64,
    /// The plot area cut to a centred square (gnuplot does so for `set view equal`).
    pub square: bool,
}

impl GnuplotFrame {
    /// The svg terminal's default font (12 pt: characters 8.4 px wide, lines 18 px, tics 9 px)
    /// at 96 px per inch.
    pub fn svg(title_lines: usize) -> Self {
        Self {
            title_lines,
            char_width: 8.4 * PX,
            char_height: 18.0 * PX,
            tic: 9.0 * PX,
            square: false,
        }
    }

    /// The plot area on a `width` × `height` mm page: left, right, bottom, top (y up).
    pub fn plot_bounds(&self, width: f64, height: f64) -> [f64; 4] {
        let side = 2.0 * self.char_width + self.tic;
        let top = height - self.char_height * (self.title_lines as f64 + 1.5) - PX;
        let [l, r, b, t] = [side, width - side, 2.5 * self.char_height + PX, top];
        if !self.square {
            return [l, r, b, t];
        }
        let cut = 0.5 * ((r - l) - (t - b));
        if cut > 0.0 {
            [l + cut, r - cut, b, t]
        } else {
            [l, r, b - cut, t + cut]
        }
    }

    /// The map from the view's screen (box units, the box centred at the origin) to the page:
    /// `scale / 2` times 4/7 of the plot area's width horizontally and of its height
    /// vertically, about the area's centre.
    pub fn screen_to_page(&self, width: f64, height: f64, scale: f64) -> Transform2 {
        let [l, r, b, t] = self.plot_bounds(width, height);
        let (kx, ky) = (
            0.5 * scale * (r - l) * 4.0 / 7.0,
            0.5 * scale * (t - b) * 4.0 / 7.0,
        );
        Transform2::scale(kx, ky).then(Transform2::translation(0.5 * (l + r), 0.5 * (b + t)))
    }

    /// gnuplot's `xscaler` and `yscaler` (mm): 4/7 of the plot area's width and height.
    pub fn scalers(&self, width: f64, height: f64) -> (f64, f64) {
        let [l, r, b, t] = self.plot_bounds(width, height);
        ((r - l) * 4.0 / 7.0, (t - b) * 4.0 / 7.0)
    }

    /// Where gnuplot centres the title: the plot area's middle, `title_lines` character widths
    /// above its top.
    pub fn title_at(&self, width: f64, height: f64) -> Point2 {
        let [l, r, _, t] = self.plot_bounds(width, height);
        Point2::new(0.5 * (l + r), t + self.title_lines as f64 * self.char_width)
    }

    /// The top right corner of the key (inside the plot area, one tic in from its corner).
    pub fn key_corner(&self, width: f64, height: f64) -> Point2 {
        let [_, r, _, t] = self.plot_bounds(width, height);
        Point2::new(r - self.tic, t - self.tic)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// gnuplot's svg terminal works in 1/100 px; its integer bounds for a 600 × 480 page with
    /// one title line are 2580…57420 by 4600…43400 and its scalers 31337 and 22171.
    #[test]
    fn the_svg_page_has_gnuplots_plot_area_and_scalers() {
        let f = GnuplotFrame::svg(1);
        let (w, h) = (600.0 * PX, 480.0 * PX);
        let [l, r, b, t] = f.plot_bounds(w, h);
        for (ours, px) in [(l, 25.80), (r, 574.20), (b, 46.0), (t, 434.0)] {
            assert!(
                (ours / PX - px).abs() < 1e-9,
                "{} px, gnuplot {px}",
                ours / PX
            );
        }
        let m = f.screen_to_page(w, h, 1.0);
        let o = m.apply(Point2::ZERO);
        assert!((o.x / PX - 300.0).abs() < 1e-9 && (o.y / PX - 240.0).abs() < 1e-9);
        let unit = m.apply(Point2::new(1.0, 1.0)) - o;
        assert!((2.0 * unit.x / PX - 313.37).abs() < 0.01);
        assert!((2.0 * unit.y / PX - 221.71).abs() < 0.01);
        // Without a title the area grows by a line at the top.
        assert!((GnuplotFrame::svg(0).plot_bounds(w, h)[3] / PX - 452.0).abs() < 1e-9);
    }
}
