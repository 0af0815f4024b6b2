//! [`OutputOptions`]: everything about a write that is not the drawing itself — precision,
//! canonical order, the plotter stage, the device and its paper, HPGL's command shape, PNG
//! resolution — and the writers' options they resolve to.

use crate::backend::{self, Format, GcodeOptions, HpglOptions, PngOptions, SvgOptions};
use crate::device;
use crate::error::{Error, Result};
use crate::preview::HtmlOptions;

/// Options of a write through [`crate::output`]; the same for every front end.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct OutputOptions {
    /// Decimals of the text formats' coordinates (SVG, JSON, HTML; mm), 0 to
    /// [`backend::MAX_PRECISION`]. Default: 3.
    pub precision: u32,
    /// Each layer's lines in a fixed direction and sorted first, so the bytes do not depend on
    /// the order in which a model lists its faces (snapshot tests). Default: false.
    pub canonical: bool,
    /// The plotter stage (dedupe, join, simplify, order): `None` runs it for HPGL and G-code
    /// only, `Some(on)` decides for every format. Default: `None`.
    pub optimize: Option<bool>,
    /// Improve the plotter stage's order with 2-opt. Default: false.
    pub improve_order: bool,
    /// The plotter: an HPGL profile (`hp7475a`, `hp7550a`, `roland-dxy`, `hp7585b`), for
    /// G-code a G-code profile (`grbl-servo`, `grbl-z`), or `NAME@FILE.json`. Default: `None`,
    /// `hp7475a` for HPGL and `grbl-servo` for G-code.
    pub device: Option<String>,
    /// The HPGL device's paper by name. Default: `None`, the device's first.
    pub paper: Option<String>,
    /// HPGL relative coordinates (`PR`) instead of absolute. Default: false.
    pub relative: bool,
    /// HPGL: most coordinate pairs in one `PD` command (small plotter buffers). Default: `None`,
    /// no limit.
    pub max_pairs: Option<usize>,
    /// PNG resolution, dots per inch, above 0 and at most 4800. Default: 96.
    pub dpi: f64,
}

impl Default for OutputOptions {
    fn default() -> Self {
        Self {
            precision: 3,
            canonical: false,
            optimize: None,
            improve_order: false,
            device: None,
            paper: None,
            relative: false,
            max_pairs: None,
            dpi: 96.0,
        }
    }
}

impl OutputOptions {
    /// With the text formats' decimals.
    #[must_use]
    pub fn with_precision(mut self, precision: u32) -> Self {
        self.precision = precision;
        self
    }

    /// With canonical line order on or off.
    #[must_use]
    pub fn with_canonical(mut self, canonical: bool) -> Self {
        self.canonical = canonical;
        self
    }

    /// With the plotter stage forced on or off (`None`: the format decides).
    #[must_use]
    pub fn with_optimize(mut self, optimize: Option<bool>) -> Self {
        self.optimize = optimize;
        self
    }

    /// With 2-opt in the plotter stage on or off.
    #[must_use]
    pub fn with_improve_order(mut self, improve: bool) -> Self {
        self.improve_order = improve;
        self
    }

    /// With a device spec (`None`: the format's default device).
    #[must_use]
    pub fn with_device(mut self, device: Option<String>) -> Self {
        self.device = device;
        self
    }

    /// With the HPGL device's paper (`None`: its first).
    #[must_use]
    pub fn with_paper(mut self, paper: Option<String>) -> Self {
        self.paper = paper;
        self
    }

    /// With HPGL relative coordinates on or off.
    #[must_use]
    pub fn with_relative(mut self, relative: bool) -> Self {
        self.relative = relative;
        self
    }

    /// With the most coordinate pairs in one HPGL `PD` command.
    #[must_use]
    pub fn with_max_pairs(mut self, max_pairs: Option<usize>) -> Self {
        self.max_pairs = max_pairs;
        self
    }

    /// With the PNG resolution.
    #[must_use]
    pub fn with_dpi(mut self, dpi: f64) -> Self {
        self.dpi = dpi;
        self
    }

    /// Whether the plotter stage runs for `format`.
    pub fn runs_plotter_stage(&self, format: Format) -> bool {
        self.optimize.unwrap_or(format.is_plotter())
    }

    /// The writers' options these describe for `format` (the device resolved for HPGL or
    /// G-code).
    ///
    /// # Errors
    /// [`Error::Invalid`] for a precision or resolution out of range, an unknown device.
    pub fn backend_options(&self, format: Format) -> Result<backend::Options> {
        let most = backend::MAX_PRECISION;
        if self.precision > most {
            return Err(Error::invalid(
                "precision",
                format!("{}: expected 0 to {most} decimals", self.precision),
            ));
        }
        if !(self.dpi.is_finite() && self.dpi > 0.0 && self.dpi <= 4800.0) {
            return Err(Error::invalid(
                "dpi",
                format!("{}: expected 0 < dpi ≤ 4800", self.dpi),
            ));
        }
        let mut options = backend::Options::default()
            .with_svg(SvgOptions::default().with_precision(self.precision))
            .with_precision(self.precision)
            .with_png(PngOptions::default().with_dpi(self.dpi));
        match format {
            Format::Gcode => {
                let spec = self.device.as_deref().unwrap_or("grbl-servo");
                let profile = device::gcode::resolve(spec)?;
                options = options.with_gcode(GcodeOptions::default().with_device(profile));
            }
            Format::Hpgl => {
                let spec = self.device.as_deref().unwrap_or("hp7475a");
                let mut hpgl = HpglOptions::default()
                    .with_device(device::resolve(spec)?)
                    .with_relative(self.relative);
                hpgl.paper = self.paper.clone();
                hpgl.max_pairs_per_command = self.max_pairs;
                options = options.with_hpgl(hpgl);
            }
            _ => {}
        }
        Ok(options)
    }

    /// The HTML preview's options these describe.
    pub(crate) fn html_options(&self) -> HtmlOptions {
        HtmlOptions::default().with_precision(self.precision)
    }
}
