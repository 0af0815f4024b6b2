//! The subcommands `trazo plot`, `trazo splot` and `trazo table` as front-ends of the gnuplot
//! session: their flags become [`Settings`] (typed, set by the command line) and
//! [`FrontItem`]s, drawn by the same code as the `plot` and `splot` commands of a script.
//! What gnuplot's pages do not have — a 3D plot fitted to the page, a central projection, a
//! drawing scale, the refinement tolerance — is a [`Layout`], gnuplot's page by default.
//!
//! ```
//! use trazo::drawing::PageSetup;
//! use trazo::gnuplot::{FrontItem, Layout, Session};
//! let mut session = Session::front_end(PageSetup::default(), Layout::default());
//! session.define_all("w = 2")?;
//! session.settings_mut().xrange = session.fixed_range("xrange", "0:pi")?;
//! session.settings_mut().samples = (3, 3);
//! let table = session.table_items(&[FrontItem::Function("sin(w*x)".into())])?;
//! assert!(table.starts_with("Curve 0, 3 points\ni x=0 y=0\n"));
//! let page = session.plot_items(&[FrontItem::Function("sin(w*x)".into())])?;
//! assert!(page.layer("curve 1: sin(w*x)").is_some());
//! # Ok::<(), trazo::Error>(())
//! ```
//!
//! Errors are the flags' own: an expression's message quotes the expression with a caret
//! under the column, a data file's names the file and line.

use super::data::DataFile;
use super::output::PageSink;
use super::plotting::{Item, Source};
use super::script::Script;
use super::session::{Session, SessionOptions};
use super::settings::{Range, Settings};
use super::words::Cursor;
use crate::drawing::scale::{ScaleChoice, Units};
use crate::drawing::{Drawing, PageSetup, Pen};
use crate::error::{Error, Location, Result};
use crate::plot::Sampler;
use crate::surface::SplotOptions;
use std::path::PathBuf;
use std::rc::Rc;

/// Page options of the subcommands that gnuplot's own pages do not have. The default is
/// gnuplot's page (what `trazo gnuplot` draws).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Layout {
    /// 2D curves: the refinement tolerance on the page, mm (the sampler's own when `None`).
    pub tolerance: Option<f64>,
    /// 2D: trazo's 1-2-5 tic steps and autoscaling (`trazo plot`) instead of gnuplot's.
    pub nice_tics: bool,
    /// 3D: the box fitted to the page (`trazo splot`), instead of gnuplot's plot area
    /// inside its terminal margins, with the title and key.
    pub fit_to_page: bool,
    /// 3D: a central projection, the eye distance in half box widths.
    pub perspective: Option<f64>,
    /// 3D: no box, axes or tic labels.
    pub no_axes: bool,
    /// 3D: every contour on one layer, without a key of levels.
    pub single_contour_layer: bool,
    /// 3D: the iso lines of back-facing cells on their own layer with this pen.
    pub back_pen: Option<Pen>,
    /// 3D: a true drawing scale (every axis the same unit) instead of filling the page.
    pub scale: Option<(ScaleChoice, Units)>,
    /// 3D: every surface drawn with the page's pens on the layers `surface` and
    /// `surface back` (`trazo splot`), instead of one layer per item in gnuplot's
    /// linetype colours.
    pub page_pens: bool,
}

impl Layout {
    /// The curve sampler with this layout's tolerance.
    pub(super) fn sampler(&self, sampler: Sampler) -> Sampler {
        match self.tolerance {
            Some(t) => sampler.with_tolerance(t),
            None => sampler,
        }
    }

    /// `options` (made from the settings) with this layout's page options.
    pub(super) fn splot_options(&self, mut options: SplotOptions) -> SplotOptions {
        if self.fit_to_page {
            options.frame = None;
        }
        if self.perspective.is_some() {
            options.perspective = self.perspective;
        }
        if self.no_axes {
            options.axes = false;
        }
        if self.single_contour_layer {
            if let Some(contour) = &mut options.contour {
                contour.per_level = false;
            }
        }
        if self.back_pen.is_some() {
            options.back_pen.clone_from(&self.back_pen);
        }
        if self.scale.is_some() {
            options.scale = self.scale;
        }
        options
    }
}

/// One thing a subcommand draws.
#[derive(Debug, Clone, PartialEq)]
pub enum FrontItem {
    /// A function of x (`plot`, `table`), titled by its text.
    Function(String),
    /// A parametric curve x(t), y(t), titled `x, y`.
    Parametric(String, String),
    /// A surface z = f(x, y) (`splot`).
    Surface(String),
    /// A parametric surface x(u, v), y(u, v), z(u, v) (`splot`).
    ParametricSurface([String; 3]),
    /// A data grid (`splot`): rows of `x y z`, one block an iso line, read with gnuplot's
    /// data-file rules and the size limit of side files.
    Data(PathBuf),
}

fn names(a: &str, b: &str) -> Option<[String; 2]> {
    Some([a.to_string(), b.to_string()])
}

impl Session {
    /// A session for a subcommand: every page laid out on `page` and kept for
    /// [`plot_items`](Self::plot_items) / [`splot_items`](Self::splot_items) to return,
    /// tables kept as text, `layout` for what gnuplot's pages do not have.
    pub fn front_end(page: PageSetup, layout: Layout) -> Self {
        let mut session = Session::new(SessionOptions::default().with_capture(true));
        session.sink = PageSink::kept(page);
        session.layout = layout;
        session
    }

    /// The settings, for a front-end to set from its flags.
    pub fn settings_mut(&mut self) -> &mut Settings {
        &mut self.settings
    }

    /// Runs definitions (`w = 2; f(x) = sin(w*x)`), as the subcommands' `--define`.
    ///
    /// # Errors
    /// [`Error::Expression`] quoting the definitions.
    pub fn define_all(&mut self, text: &str) -> Result<()> {
        self.ctx.define_all(text)
    }

    /// A range flag `min:max` (or `[min:max]`), its ends expressions of the definitions.
    ///
    /// # Errors
    /// [`Error::Expression`] quoting the flag's text, or [`Error::Invalid`] named `what`.
    pub fn fixed_range(&mut self, what: &'static str, text: &str) -> Result<Range> {
        let (min, max) = crate::expr::parse_range(what, text, &mut self.ctx)?;
        Ok(Range::fixed(min, max))
    }

    /// gnuplot's `plot` of `items` with the settings: the page it makes. Functions are curves
    /// of x, parametric curves of t; [`Settings::parametric`] is set when there are any.
    ///
    /// # Errors
    /// An expression that does not compile, a plot with nothing defined to draw.
    pub fn plot_items(&mut self, items: &[FrontItem]) -> Result<Drawing> {
        self.settings.parametric = items.iter().any(|i| matches!(i, FrontItem::Parametric(..)));
        let table = self.settings.table.take();
        let drawn = self.draw_items("trazo plot", items, false);
        self.settings.table = table;
        drawn?;
        self.take_page("plot")
    }

    /// The table gnuplot's `plot` prints for `items` with `set table` (the seed's format):
    /// one `Curve N, M points` block an item.
    ///
    /// # Errors
    /// As [`plot_items`](Self::plot_items).
    pub fn table_items(&mut self, items: &[FrontItem]) -> Result<String> {
        let table = self.settings.table.replace(None);
        let drawn = self.draw_items("trazo table", items, false);
        self.settings.table = table;
        drawn?;
        Ok(self.take_stdout())
    }

    /// gnuplot's `splot` of `items` with the settings (functions of x, y; parametric surfaces
    /// of u, v; data grids): the page it makes.
    ///
    /// # Errors
    /// An expression that does not compile; a data file that cannot be read or is not a grid
    /// (naming the file, and its line where there is one).
    pub fn splot_items(&mut self, items: &[FrontItem]) -> Result<Drawing> {
        let file = items.iter().find_map(|i| match i {
            FrontItem::Data(path) => Some(path.clone()),
            _ => None,
        });
        self.draw_items("trazo splot", items, true)
            .map_err(|e| match (e, &file) {
                // The grid's shape and values are the file's: name it.
                (
                    e @ Error::Invalid {
                        what: "data grid" | "surface grid" | "surface",
                        ..
                    },
                    Some(path),
                ) => Error::parse(Location::new(path, 0), e.to_string()),
                (e, _) => e,
            })?;
        self.take_page("splot")
    }

    fn take_page(&mut self, what: &'static str) -> Result<Drawing> {
        self.sink
            .take_kept()
            .pop()
            .ok_or_else(|| Error::invalid(what, "nothing was drawn"))
    }

    fn draw_items(&mut self, name: &str, items: &[FrontItem], splot: bool) -> Result<()> {
        let script = Rc::new(Script::flags(name));
        let c = Cursor::new(&script, 0, 0)?;
        let mut built = Vec::with_capacity(items.len());
        for item in items {
            built.push(self.item_from_flags(item)?);
        }
        let parametric_surface = items
            .iter()
            .any(|i| matches!(i, FrontItem::ParametricSurface(_)));
        let dummy = match (splot, parametric_surface) {
            (true, true) => ["u".to_string(), "v".to_string()],
            _ => ["x".to_string(), "y".to_string()],
        };
        if splot {
            self.draw_splot(&c, &Vec::new(), &dummy, built)
        } else {
            self.draw_plot(&c, &Vec::new(), &dummy, built)
        }
    }

    fn item_from_flags(&self, item: &FrontItem) -> Result<Item> {
        Ok(match item {
            FrontItem::Function(f) => {
                Item::from_flags(Source::expressions(&[f]), f.trim(), names("x", "y"))
            }
            FrontItem::Parametric(x, y) => Item::from_flags(
                Source::expressions(&[x, y]),
                &format!("{}, {}", x.trim(), y.trim()),
                names("t", "y"),
            ),
            FrontItem::Surface(f) => Item::from_flags(Source::expressions(&[f]), f.trim(), None),
            FrontItem::ParametricSurface([x, y, z]) => Item::from_flags(
                Source::expressions(&[x, y, z]),
                &format!("{}, {}, {}", x.trim(), y.trim(), z.trim()),
                None,
            ),
            FrontItem::Data(path) => {
                let name = path.to_string_lossy();
                let file = DataFile::read(&name)?;
                // Checked before the grid is made, naming the line where a block differs.
                let blocks: Vec<&Vec<super::data::Row>> = file.indexes.iter().flatten().collect();
                let (nu, nv) = (blocks.first().map_or(0, |b| b.len()), blocks.len());
                if let Some(b) = blocks.iter().find(|b| b.len() != nu) {
                    return Err(Error::parse(
                        Location::new(path, b[0].line),
                        format!(
                            "this block (iso line) has {} points, the first one {nu}: every block needs the same number",
                            b.len()
                        ),
                    ));
                }
                crate::limits::check_grid("data", nu, nv)?;
                Item::from_flags(Source::data_file(file), &format!("\"{name}\""), None)
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drawing::PaperSize;

    fn page() -> PageSetup {
        PageSetup::default()
            .with_size(PaperSize::Custom {
                width: 200.0,
                height: 150.0,
            })
            .with_margin(5.0)
    }

    fn session(layout: Layout) -> Session {
        Session::front_end(page(), layout)
    }

    /// What the script's own command draws in a session with the same page.
    fn from_script(script: &str) -> (Drawing, Settings) {
        let mut s = session(Layout::default());
        s.run_text("t.gp", script).unwrap();
        let mut pages = s.sink.take_kept();
        assert_eq!(pages.len(), 1, "{script}");
        (pages.remove(0), s.settings().clone())
    }

    #[test]
    fn items_draw_what_the_scripts_commands_draw() {
        let f = |t: &str| FrontItem::Function(t.into());
        let cases: Vec<(&str, Vec<FrontItem>, bool)> = vec![
            (
                "set zeroaxis; plot [-2:3] sin(x), x**2/4",
                vec![f("sin(x)"), f("x**2/4")],
                false,
            ),
            (
                "set parametric; set trange [0:2*pi]; plot cos(t), sin(t)",
                vec![FrontItem::Parametric("cos(t)".into(), "sin(t)".into())],
                false,
            ),
            (
                "set hidden3d; set contour both; set isosamples 12; splot x*y",
                vec![FrontItem::Surface("x*y".into())],
                true,
            ),
            (
                "set contour base; set cntrparam levels 3; splot x**2-y**2",
                vec![FrontItem::Surface("x**2-y**2".into())],
                true,
            ),
            (
                "set parametric; set hidden3d; splot cos(u)*cos(v), sin(u)*cos(v), sin(v)",
                vec![FrontItem::ParametricSurface([
                    "cos(u)*cos(v)".into(),
                    "sin(u)*cos(v)".into(),
                    "sin(v)".into(),
                ])],
                true,
            ),
        ];
        for (script, items, splot) in cases {
            let (want, settings) = from_script(script);
            let mut s = session(Layout::default());
            *s.settings_mut() = settings;
            if !splot {
                // The command's own range, as a setting.
                if script.contains("[-2:3]") {
                    s.settings_mut().xrange = Range::fixed(-2.0, 3.0);
                }
            }
            let got = if splot {
                s.splot_items(&items).unwrap()
            } else {
                s.plot_items(&items).unwrap()
            };
            assert!(got.layers.iter().map(|l| l.polylines.len()).sum::<usize>() > 10);
            assert_eq!(got, want, "{script}");
        }
    }

    #[test]
    fn tables_are_the_scripts_tables() {
        let mut s = session(Layout::default());
        s.run_text("t.gp", "set samples 5; set table; plot [0:1] x**2, exp(x)")
            .unwrap();
        let want = s.take_stdout();
        let mut s = session(Layout::default());
        s.settings_mut().samples = (5, 5);
        s.settings_mut().xrange = s.fixed_range("xrange", "0:1").unwrap();
        let items = [
            FrontItem::Function("x**2".into()),
            FrontItem::Function("exp(x)".into()),
        ];
        assert_eq!(s.table_items(&items).unwrap(), want);
        assert!(want.starts_with("Curve 0, 5 points\ni x=0 y=0\ni x=0.25 y=0.0625\n"));
        // A drawing after the table is a drawing again.
        assert!(s.plot_items(&items).is_ok());
    }

    #[test]
    fn a_plot_mixes_curves_of_x_and_of_t() {
        let mut s = session(Layout::default());
        let page = s
            .plot_items(&[
                FrontItem::Function("sin(x)".into()),
                FrontItem::Parametric("cos(t)".into(), "sin(t)".into()),
            ])
            .unwrap();
        assert!(page.layer("curve 1: sin(x)").is_some());
        assert!(page.layer("curve 2: cos(t), sin(t)").is_some());
        // Both are named by their own variable: `t` in a function of x is an error.
        let e = s
            .plot_items(&[FrontItem::Function("sin(t)".into())])
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "unknown variable `t` at column 5\n  sin(t)\n      ^"
        );
    }

    /// The drawing's extent: its lower left and upper right corners.
    fn extent(d: &Drawing) -> (f64, f64, f64, f64) {
        let (lo, hi) = d.bounds().expect("something drawn");
        (lo.x, lo.y, hi.x, hi.y)
    }

    #[test]
    fn the_layout_fits_a_3d_plot_to_the_page() {
        let items = [FrontItem::Surface("x*y".into())];
        let gnuplot_page = session(Layout::default()).splot_items(&items).unwrap();
        let fitted = session(Layout {
            fit_to_page: true,
            ..Layout::default()
        })
        .splot_items(&items)
        .unwrap();
        assert_ne!(gnuplot_page, fitted);
        // Fitted: the picture touches the margins on two opposite sides and stays inside.
        let (x0, y0, x1, y1) = extent(&fitted);
        let eps = 1e-6;
        assert!(x0 >= 5.0 - eps && y0 >= 5.0 - eps && x1 <= 195.0 + eps && y1 <= 145.0 + eps);
        let touches_x = (x0 - 5.0).abs() < 1e-3 && (x1 - 195.0).abs() < 1e-3;
        let touches_y = (y0 - 5.0).abs() < 1e-3 && (y1 - 145.0).abs() < 1e-3;
        assert!(touches_x || touches_y, "{:?}", extent(&fitted));
        // No axes: only the surface (and nothing named axes or labels).
        let bare = session(Layout {
            fit_to_page: true,
            no_axes: true,
            page_pens: true,
            ..Layout::default()
        })
        .splot_items(&items)
        .unwrap();
        assert!(fitted.layer("axes").is_some() && fitted.layer("labels").is_some());
        let names: Vec<&str> = bare.layers.iter().map(|l| l.name.as_str()).collect();
        assert_eq!(names, ["surface"]);
    }

    #[test]
    fn data_grids_are_read_with_gnuplots_rules_and_errors_name_the_line() {
        let dir = std::env::temp_dir().join(format!("trazo-front-end-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let splot = |name: &str, text: &str| {
            let path = dir.join(name);
            std::fs::write(&path, text).unwrap();
            let mut s = session(Layout {
                fit_to_page: true,
                page_pens: true,
                ..Layout::default()
            });
            s.splot_items(&[FrontItem::Data(path)])
                .map_err(|e| e.to_string())
        };
        // Comments, `?` and `nan` (missing), two blank lines between blocks: one grid.
        let grid = "# x y z\n0 0 1\n1 0 2\n\n\n0 1 ?\n1 1 nan\n\n0 2 3\n1 2 4\n";
        assert!(splot("ok.dat", grid).is_ok());
        let e = splot("bad.dat", "0 0 1\n1 0 2\n\n0 1 3\n1 1 zz\n").unwrap_err();
        assert!(
            e.ends_with("bad.dat:5: column 3 is `zz`, not a number"),
            "{e}"
        );
        let e = splot("short.dat", "0 0 1\n1 0 2\n\n0 1 3\n").unwrap_err();
        assert!(
            e.ends_with("short.dat:4: this block (iso line) has 1 points, the first one 2: every block needs the same number"),
            "{e}"
        );
        let e = splot("two.dat", "0 0\n1 0\n").unwrap_err();
        assert!(
            e.ends_with("two.dat:1: using column 3, but this line has 2 columns"),
            "{e}"
        );
        // One block is one iso line: drawn as a curve, as gnuplot's splot draws it.
        let one = splot("one.dat", "0 0 1\n1 0 2\n").unwrap();
        let lines = &one.layer("surface").expect("the surface layer").polylines;
        assert_eq!(lines.len(), 1);
        assert_eq!(lines[0].points.len(), 2);
        let e = splot("missing.dat", "").unwrap_err();
        assert!(e.contains("missing.dat"), "{e}");
        std::fs::remove_dir_all(&dir).ok();
    }
}
