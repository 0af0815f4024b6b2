//! The axis options of gnuplot's `set`/`unset` beyond the tics themselves ([`AxesSettings`]):
//! `set grid [[no][m]xtics|ytics|ztics …] [front|back|layerdefault] [lt|lw|dt …]`,
//! `set logscale [axes] [base]`, `set mxtics|mytics|mztics [N|default]` and their `unset`;
//! the ticslevel of `set ticslevel`/`set xyplane`, and `set xyplane at z`; `set angles
//! degrees|radians` (the expression context's flag, polar plots, mappings) and `set mapping
//! cartesian|spherical|cylindrical` (`splot` data).

use super::session::Session;
use super::words::Cursor;
use crate::error::Result;
use crate::plot::{Grid, MinorTics};

/// What `set grid`, `set logscale` and `set m?tics` leave (the minor tics live in the axes'
/// [`AxisTics`](crate::plot::AxisTics)).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AxesSettings {
    /// `set grid`.
    pub grid: Grid,
    /// `set logscale`: the base of x, y and z when logarithmic.
    pub log: [Option<f64>; 3],
    /// `set xyplane at z` (`None`: the plane follows `set ticslevel`).
    pub xyplane_at: Option<f64>,
    /// `set angles degrees` (`false`: radians).
    pub degrees: bool,
    /// `set mapping`: how `splot` reads the three columns of data.
    pub mapping: Mapping,
    /// The view `set view map` replaced, given back by the next `set view a, b` (gnuplot's
    /// `splot_map_deactivate`).
    pub view_before_map: Option<crate::surface::GnuplotView>,
}

/// gnuplot's `set mapping`: data columns of `splot` as coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Mapping {
    /// x, y, z.
    #[default]
    Cartesian,
    /// θ (longitude), φ (latitude), r: `x = r cos θ cos φ`, `y = r sin θ cos φ`, `z = r sin φ`
    /// (two columns: r = 1).
    Spherical,
    /// θ, z, r: `x = r cos θ`, `y = r sin θ`, `z = z`.
    Cylindrical,
}

impl AxesSettings {
    /// An angle in the current units (`set angles`) in radians.
    pub fn radians(&self, angle: f64) -> f64 {
        if self.degrees {
            angle.to_radians()
        } else {
            angle
        }
    }

    /// The point of `splot` data columns `v` (two or more values) under `set mapping`; `None`
    /// for a Cartesian point with fewer than three.
    pub fn mapped(&self, v: &[f64]) -> Option<[f64; 3]> {
        match (self.mapping, v) {
            (Mapping::Cartesian, [x, y, z, ..]) => Some([*x, *y, *z]),
            (Mapping::Spherical, [theta, phi, rest @ ..]) => {
                let r = rest.first().copied().unwrap_or(1.0);
                let (t, p) = (self.radians(*theta), self.radians(*phi));
                Some([r * t.cos() * p.cos(), r * t.sin() * p.cos(), r * p.sin()])
            }
            (Mapping::Cylindrical, [theta, z, r, ..]) => {
                let t = self.radians(*theta);
                Some([r * t.cos(), r * t.sin(), *z])
            }
            _ => None,
        }
    }

    /// `splot` data blocks as x, y, z points under `set mapping` (Cartesian ones as read).
    pub(super) fn mapped_blocks(
        &self,
        blocks: Vec<Vec<super::data::Values>>,
    ) -> Vec<Vec<super::data::Values>> {
        if self.mapping == Mapping::Cartesian {
            return blocks;
        }
        blocks
            .into_iter()
            .map(|b| {
                b.into_iter()
                    .map(|v| v.and_then(|v| self.mapped(&v)).map(|p| p.to_vec()))
                    .collect()
            })
            .collect()
    }
}

/// The axes a `set logscale` word names (`x`, `y`, `z`, `xy`, `xyz`, `x2`, `cb`, …): x, y, z
/// flags, and whether the word names an axis trazo does not draw.
fn log_axes(word: &str) -> Option<([bool; 3], bool)> {
    let mut axes = [false; 3];
    let mut others = false;
    let mut rest = word;
    while !rest.is_empty() {
        if let Some(r) = rest.strip_prefix("cb") {
            others = true;
            rest = r;
            continue;
        }
        let mut chars = rest.chars();
        let c = chars.next()?;
        rest = chars.as_str();
        match c {
            'x' | 'y' if rest.starts_with('2') => {
                others = true;
                rest = &rest[1..];
            }
            'x' => axes[0] = true,
            'y' => axes[1] = true,
            'z' => axes[2] = true,
            'r' => others = true,
            _ => return None,
        }
    }
    Some((axes, others))
}

/// The axis of a minor tics option: `mxtics` 0, `mytics` 1, `mztics` 2.
fn minor_axis(word: &str) -> Option<usize> {
    let is = |spec: &str| super::words::abbreviates(word, spec);
    if is("mxt$ics") {
        Some(0)
    } else if is("myt$ics") {
        Some(1)
    } else if is("mzt$ics") {
        Some(2)
    } else {
        None
    }
}

impl Session {
    /// `set grid|logscale|mxtics …` (the option word `word` already taken); `false` when
    /// `word` is none of them.
    pub(super) fn set_axes_option(&mut self, word: &str, c: &mut Cursor<'_>) -> Result<bool> {
        let is = |spec: &str| super::words::abbreviates(word, spec);
        if is("g$rid") {
            self.set_grid(c)?;
        } else if is("log$scale") {
            self.set_logscale(c)?;
        } else if is("an$gles") {
            let degrees = if c.eat("d$egrees") {
                true
            } else if c.eat("r$adians") || c.at_end() {
                false
            } else {
                return Err(c.error("expected degrees or radians").into());
            };
            c.expect_end()?;
            self.settings.axes.degrees = degrees;
            self.ctx.set_angles_degrees(degrees);
        } else if is("map$ping") {
            let mapping = if c.eat("ca$rtesian") || c.at_end() {
                Mapping::Cartesian
            } else if c.eat("s$pherical") {
                Mapping::Spherical
            } else if c.eat("cy$lindrical") {
                Mapping::Cylindrical
            } else {
                return Err(c
                    .error("expected cartesian, spherical or cylindrical")
                    .into());
            };
            c.expect_end()?;
            self.settings.axes.mapping = mapping;
        } else if let Some(k) = minor_axis(word) {
            let minor = if c.at_end() {
                MinorTics::Auto
            } else if c.eat("def$ault") {
                MinorTics::Default
            } else {
                let at = c.offset();
                let n = self.number(c, false)?;
                if !(n.is_finite() && n > 0.0 && n <= 1000.0) {
                    return Err(c
                        .error_at(at, "expected a number of minor intervals, 1 to 1000")
                        .into());
                }
                MinorTics::Intervals(n)
            };
            c.expect_end()?;
            self.settings.tics[k].minor = minor;
        } else {
            return Ok(false);
        }
        Ok(true)
    }

    /// `unset grid|logscale|mxtics …`; `false` when `word` is none of them.
    pub(super) fn unset_axes_option(&mut self, word: &str, c: &mut Cursor<'_>) -> Result<bool> {
        let is = |spec: &str| super::words::abbreviates(word, spec);
        if is("g$rid") {
            c.expect_end()?;
            let grid = &mut self.settings.axes.grid;
            grid.major = [false; 3];
            grid.minor = [false; 3];
        } else if is("log$scale") {
            let axes = if c.at_end() {
                [true; 3]
            } else {
                let at = c.offset();
                let w = c.ident().unwrap_or_default().to_string();
                let (axes, _) = log_axes(&w).ok_or_else(|| {
                    crate::Error::from(c.error_at(at, "expected axes: x, y, z, xy, …"))
                })?;
                c.pos += 1;
                axes
            };
            c.expect_end()?;
            for (k, on) in axes.iter().enumerate() {
                if *on {
                    self.settings.axes.log[k] = None;
                }
            }
        } else if is("an$gles") {
            c.expect_end()?;
            self.settings.axes.degrees = false;
            self.ctx.set_angles_degrees(false);
        } else if is("map$ping") {
            c.expect_end()?;
            self.settings.axes.mapping = Mapping::Cartesian;
        } else if let Some(k) = minor_axis(word) {
            c.expect_end()?;
            self.settings.tics[k].minor = MinorTics::Off;
        } else {
            return Ok(false);
        }
        Ok(true)
    }

    /// A ticslevel (`set ticslevel t`, `set xyplane [relative] t`): −1 or more (−1 puts the
    /// base plane at the top of the z range).
    pub(super) fn ticslevel(&mut self, c: &mut Cursor<'_>) -> Result<f64> {
        let at = c.offset();
        let v = self.number(c, false)?;
        if !(v.is_finite() && v >= -1.0) {
            return Err(c.error_at(at, "expected a ticslevel of -1 or more").into());
        }
        Ok(v)
    }

    fn set_logscale(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let (axes, others) = match c.ident().and_then(log_axes) {
            Some(found) => {
                c.pos += 1;
                found
            }
            // gnuplot: no axis named means all of them (but r).
            None => ([true; 3], true),
        };
        let base = if c.at_end() {
            10.0
        } else {
            let at = c.offset();
            let b = self.number(c, false)?;
            if !(b.is_finite() && b > 1.0) {
                return Err(c
                    .error_at(at, "log base must be > 1.0; logscale unchanged")
                    .into());
            }
            b
        };
        c.expect_end()?;
        for (k, on) in axes.iter().enumerate() {
            if *on {
                self.settings.axes.log[k] = Some(base);
            }
        }
        if others && axes != [true; 3] {
            self.note("set logscale x2|y2|cb|r: trazo draws no such axis; ignored");
        }
        Ok(())
    }

    fn set_grid(&mut self, c: &mut Cursor<'_>) -> Result<()> {
        let mut grid = self.settings.axes.grid.clone();
        let mut named = false;
        let mut unapplied = Vec::new();
        while !c.at_end() {
            let Some(w) = c.ident().map(str::to_string) else {
                if c.eat_op(",") {
                    // The minor grid's own line properties: trazo draws both with one pen.
                    unapplied.push("minor grid line properties");
                    continue;
                }
                return Err(c.error("expected a grid option").into());
            };
            // gnuplot's `[no][m]x$tics` words (set.c's `grid_match`): `x`, `mxt`, `noy`, …
            let (on, name) = match w.strip_prefix("no") {
                Some(rest) if !rest.is_empty() => (false, rest),
                _ => (true, w.as_str()),
            };
            let ab = |spec: &str| super::words::abbreviates(name, spec);
            let specs = [
                "x$tics", "y$tics", "z$tics", "mx$tics", "my$tics", "mz$tics",
            ];
            let others = [
                "x2$tics", "y2$tics", "mx2$tics", "my2$tics", "cb$tics", "mcb$tics", "r$tics",
                "mr$tics",
            ];
            if let Some(k) = specs.iter().position(|t| ab(t)) {
                c.pos += 1;
                named = true;
                if k < 3 {
                    grid.major[k] = on;
                } else {
                    grid.minor[k - 3] = on;
                }
            } else if others.iter().any(|t| ab(t)) {
                c.pos += 1;
                named = true;
                unapplied.push("x2/y2/cb/r grid");
            } else if c.eat("front") {
                grid.front = true;
            } else if c.eat("back") || c.eat("layerd$efault") {
                grid.front = false;
            } else if c.eat("pol$ar") {
                if !c.at_end() && c.ident().is_none() {
                    self.number(c, false)?;
                }
                unapplied.push("polar");
            } else if c.eat("vert$ical") || c.eat("novert$ical") {
            } else if c.eat("lt") || c.eat("linet$ype") {
                // gnuplot's grid is `lt 0` (dotted, 0.5 wide); another type is solid, width 1.
                let v = self.number(c, false)?;
                if v == 0.0 {
                    grid.dash = crate::plot::Grid::default().dash;
                    grid.width = crate::plot::Grid::default().width;
                } else {
                    grid.dash = Vec::new();
                    grid.width = 2.0 * crate::plot::Grid::default().width;
                }
            } else if c.eat("lw") || c.eat("linew$idth") {
                let at = c.offset();
                let v = self.number(c, false)?;
                if !(v.is_finite() && v >= 0.0) {
                    return Err(c.error_at(at, "expected a line width of 0 or more").into());
                }
                // gnuplot's svg: `lw 1` is one pixel.
                grid.width = v * 25.4 / 96.0;
            } else if c.eat("dt") || c.eat("dasht$ype") {
                if c.eat("solid") {
                    grid.dash = Vec::new();
                } else if c.string().is_some() {
                    grid.dash = crate::plot::Grid::default().dash;
                    unapplied.push("dash pattern");
                } else {
                    let v = self.number(c, false)?;
                    grid.dash = if v == 1.0 {
                        Vec::new()
                    } else {
                        crate::plot::Grid::default().dash
                    };
                }
            } else if c.eat("lc")
                || c.eat("linec$olor")
                || c.eat("tc")
                || c.eat("ls")
                || c.eat("lines$tyle")
            {
                // Colours and styles: the value's words up to the next option or comma.
                while !c.at_end() && !c.is_op(",") && !is_grid_option(c) {
                    c.pos += 1;
                }
                unapplied.push("line colour/style");
            } else {
                return Err(c.error(format!("unknown grid option `{w}`")).into());
            }
        }
        // `set grid` naming no tics turns on the x and y grid when no grid is on yet.
        if !named && !grid.is_on() {
            grid.major[0] = true;
            grid.major[1] = true;
        }
        self.settings.axes.grid = grid;
        if !unapplied.is_empty() {
            unapplied.dedup();
            self.note(&format!(
                "set grid {}: not applied by trazo",
                unapplied.join(", ")
            ));
        }
        Ok(())
    }
}

/// Whether the next word starts another grid option (ending a colour's words).
fn is_grid_option(c: &Cursor<'_>) -> bool {
    [
        "lt",
        "lw",
        "dt",
        "lc",
        "front",
        "back",
        "linewidth",
        "linetype",
        "dashtype",
    ]
    .iter()
    .any(|o| c.is(o))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mappings_as_gnuplots_formulas() {
        let mut a = AxesSettings {
            mapping: Mapping::Spherical,
            degrees: true,
            ..AxesSettings::default()
        };
        let close = |p: [f64; 3], q: [f64; 3]| p.iter().zip(q).all(|(a, b)| (a - b).abs() < 1e-12);
        // Longitude 90°, latitude 0°, r 2: on the y axis; latitude 90°: the north pole.
        assert!(close(a.mapped(&[90.0, 0.0, 2.0]).unwrap(), [0.0, 2.0, 0.0]));
        assert!(close(a.mapped(&[0.0, 90.0]).unwrap(), [0.0, 0.0, 1.0]));
        a.mapping = Mapping::Cylindrical;
        a.degrees = false;
        let half_turn = std::f64::consts::PI;
        assert!(close(
            a.mapped(&[half_turn, 5.0, 2.0]).unwrap(),
            [-2.0, 0.0, 5.0]
        ));
        assert!(a.mapped(&[1.0, 2.0]).is_none());
        a.mapping = Mapping::Cartesian;
        assert_eq!(a.mapped(&[1.0, 2.0, 3.0, 4.0]), Some([1.0, 2.0, 3.0]));
    }

    #[test]
    fn logscale_axis_words() {
        assert_eq!(log_axes("x"), Some(([true, false, false], false)));
        assert_eq!(log_axes("xyz"), Some(([true, true, true], false)));
        assert_eq!(log_axes("x2y"), Some(([false, true, false], true)));
        assert_eq!(log_axes("cb"), Some(([false; 3], true)));
        assert_eq!(log_axes("q"), None);
        assert_eq!(minor_axis("mxt"), Some(0));
        assert_eq!(minor_axis("mztics"), Some(2));
        assert_eq!(minor_axis("mx"), None);
    }
}
