//! Where pages go: the command line's `-o` pattern, or gnuplot's `set terminal` and
//! `set output`. A page is written atomically as soon as it is made, except pages bound for one
//! multi-page PDF, which are written when the output changes or the session ends. Every page is
//! written through [`crate::output`] with the session's [`OutputOptions`], as any other drawing
//! is: the plotter stage for HPGL, the margin rule of the plotter's range, the writer's warnings.

use crate::backend::Format;
use crate::drawing::{Drawing, PageSetup, PaperSize};
use crate::error::{Error, Result};
use crate::output::{self, OutputOptions, Report, Target};
use std::path::{Path, PathBuf};

/// The terminals trazo draws on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Terminal {
    /// `svg` (gnuplot's default page 600 × 480 px).
    Svg,
    /// `pdf`, `pdfcairo` (5 × 3 in); all pages until `set output` changes go in one file.
    Pdf,
    /// `png`, `pngcairo` (640 × 480 px).
    Png,
    /// `hpgl` (A4 landscape).
    Hpgl,
    /// `table`: the points as text instead of a drawing.
    Table,
}

impl Terminal {
    fn from_name(name: &str) -> Option<Terminal> {
        Some(match name {
            "svg" => Terminal::Svg,
            "pdf" | "pdfcairo" => Terminal::Pdf,
            "png" | "pngcairo" => Terminal::Png,
            "hpgl" | "hp7550" | "hp7475" => Terminal::Hpgl,
            "table" => Terminal::Table,
            _ => return None,
        })
    }

    fn name(&self) -> &'static str {
        match self {
            Terminal::Svg => "svg",
            Terminal::Pdf => "pdf",
            Terminal::Png => "png",
            Terminal::Hpgl => "hpgl",
            Terminal::Table => "table",
        }
    }

    fn format(&self) -> Format {
        match self {
            Terminal::Svg | Terminal::Table => Format::Svg,
            Terminal::Pdf => Format::Pdf,
            Terminal::Png => Format::Png,
            Terminal::Hpgl => Format::Hpgl,
        }
    }

    /// The default page, mm.
    fn default_size(&self) -> (f64, f64) {
        let px = 25.4 / 96.0;
        match self {
            Terminal::Svg | Terminal::Table => (600.0 * px, 480.0 * px),
            Terminal::Pdf => (5.0 * 25.4, 3.0 * 25.4),
            Terminal::Png => (640.0 * px, 480.0 * px),
            Terminal::Hpgl => (297.0, 210.0),
        }
    }

    /// mm per unit of `set terminal … size W,H` without a unit.
    fn size_unit(&self) -> f64 {
        match self {
            Terminal::Pdf | Terminal::Hpgl => 25.4,
            _ => 25.4 / 96.0,
        }
    }
}

/// Pages and their destinations.
#[derive(Debug)]
pub struct PageSink {
    pattern: Option<PathBuf>,
    terminal: Terminal,
    size: Option<(f64, f64)>,
    output: Option<String>,
    pending: Vec<Drawing>,
    pending_path: Option<PathBuf>,
    pages: usize,
    override_noted: bool,
    multiplot: Option<Multiplot>,
    /// [`PageSink::kept`]: the page every plot is laid out on, and the pages made.
    kept: Option<(PageSetup, Vec<Drawing>)>,
    /// How pages are written.
    writing: OutputOptions,
}

/// A page being composed by `set multiplot`: plots overlaid, or one a cell of a layout.
#[derive(Debug)]
struct Multiplot {
    layout: Option<(usize, usize)>,
    plots: usize,
    page: Option<Drawing>,
}

impl PageSink {
    /// A sink with the `-o` pattern, if any, and gnuplot's start: the svg terminal, no output;
    /// pages written with `writing`.
    pub fn new(pattern: Option<PathBuf>, writing: OutputOptions) -> Self {
        Self {
            pattern,
            terminal: Terminal::Svg,
            size: None,
            output: None,
            pending: Vec::new(),
            pending_path: None,
            pages: 0,
            override_noted: false,
            multiplot: None,
            kept: None,
            writing,
        }
    }

    /// A sink that keeps its pages in memory, every one laid out on `page` (the subcommands
    /// write them with their own output options): [`take_kept`](Self::take_kept).
    pub fn kept(page: PageSetup) -> Self {
        Self {
            kept: Some((page, Vec::new())),
            ..Self::new(None, OutputOptions::default())
        }
    }

    /// The pages a [`kept`](Self::kept) sink holds, taken out of it.
    pub fn take_kept(&mut self) -> Vec<Drawing> {
        self.kept
            .as_mut()
            .map(|(_, pages)| std::mem::take(pages))
            .unwrap_or_default()
    }

    /// Pages made so far.
    pub fn pages(&self) -> usize {
        self.pages
    }

    /// The terminal's name for `show terminal`.
    pub fn terminal_name(&self) -> &'static str {
        self.terminal.name()
    }

    /// The output for `show output`.
    pub fn output_name(&self) -> String {
        match (&self.pattern, &self.output) {
            (Some(p), _) => format!("\"{}\" (from -o)", p.display()),
            (None, Some(o)) => format!("\"{o}\""),
            (None, None) => "STDOUT".to_string(),
        }
    }

    /// Whether plots print tables instead of drawing (`set terminal table`).
    pub fn is_table(&self) -> bool {
        self.terminal == Terminal::Table
    }

    /// Where the table terminal writes: `set output`'s file, if any.
    pub fn table_output(&self) -> Option<String> {
        self.output.clone()
    }

    /// `set multiplot [layout R,C]`: the next plots share one page.
    ///
    /// # Errors
    /// When already in multiplot mode (as gnuplot).
    pub fn begin_multiplot(
        &mut self,
        layout: Option<(usize, usize)>,
    ) -> std::result::Result<(), String> {
        if self.multiplot.is_some() {
            return Err("already in multiplot mode".into());
        }
        self.multiplot = Some(Multiplot {
            layout,
            plots: 0,
            page: None,
        });
        Ok(())
    }

    /// `unset multiplot`: writes the composed page (if any plot was made).
    ///
    /// # Errors
    /// When writing fails.
    pub fn end_multiplot(&mut self) -> Result<Vec<String>> {
        match self.multiplot.take() {
            Some(Multiplot {
                page: Some(page), ..
            }) => self.page(page),
            _ => Ok(Vec::new()),
        }
    }

    /// The page the next plot is laid out on (a cell of it in a multiplot layout).
    pub fn page_setup(&self) -> PageSetup {
        let whole = self.whole_page();
        match &self.multiplot {
            Some(Multiplot {
                layout: Some((rows, cols)),
                ..
            }) => {
                let (w, h) = whole.dimensions();
                PageSetup::default()
                    .with_size(PaperSize::Custom {
                        width: w / *cols as f64,
                        height: h / *rows as f64,
                    })
                    .with_margin(whole.margin)
            }
            _ => whole,
        }
    }

    fn whole_page(&self) -> PageSetup {
        if let Some((page, _)) = &self.kept {
            return *page;
        }
        let terminal = self.drawing_terminal();
        let (width, height) = match (&self.pattern, self.size) {
            (None, Some(s)) => s,
            _ => terminal.default_size(),
        };
        let page = PageSetup::default()
            .with_size(PaperSize::Custom { width, height })
            .with_margin(2.0);
        // On a plotter the margin grows until the page lies within its range, as for every
        // other drawing (a bad device is reported when the page is written).
        output::plotter_page(page, terminal.format(), &self.writing).map_or(page, |(p, _)| p)
    }

    /// The terminal pages are drawn for: the one `-o`'s extension names, else `set terminal`'s.
    fn drawing_terminal(&self) -> Terminal {
        match (&self.pattern, self.terminal) {
            (Some(p), _) => match Format::from_path(p) {
                Ok(Format::Pdf) => Terminal::Pdf,
                Ok(Format::Hpgl) => Terminal::Hpgl,
                Ok(Format::Png) => Terminal::Png,
                _ => Terminal::Svg,
            },
            (None, t) => t,
        }
    }

    /// `set terminal NAME [size W,H[unit]]`; `unit` 0 is the terminal's own unit.
    ///
    /// # Errors
    /// A terminal trazo does not have, or a bad size (as a message).
    pub fn set_terminal(
        &mut self,
        name: &str,
        size: Option<(f64, f64, f64)>,
    ) -> std::result::Result<Vec<String>, String> {
        let Some(t) = Terminal::from_name(name) else {
            if matches!(
                name,
                "x11" | "qt" | "wxt" | "dumb" | "unknown" | "push" | "pop" | "aqua" | "windows"
            ) {
                return Ok(vec![format!(
                    "set terminal {name}: no screen here; pages stay on the current terminal ({})",
                    self.terminal.name()
                )]);
            }
            return Err(format!(
                "unknown terminal `{name}`: trazo has svg, pdf, pdfcairo, png, pngcairo, hpgl, table"
            ));
        };
        let size = match size {
            None => None,
            Some((w, h, unit)) => {
                let unit = if unit > 0.0 { unit } else { t.size_unit() };
                let (w, h) = (w * unit, h * unit);
                if !(w.is_finite()
                    && h.is_finite()
                    && w > 5.0
                    && h > 5.0
                    && w < 5000.0
                    && h < 5000.0)
                {
                    return Err("the terminal size must be between 5 mm and 5 m".into());
                }
                Some((w, h))
            }
        };
        self.terminal = t;
        self.size = size;
        let mut notes = Vec::new();
        if self.pattern.is_some() && t != Terminal::Table {
            notes.push(format!(
                "set terminal {name}: ignored, pages go where -o says"
            ));
        }
        Ok(notes)
    }

    /// `set output ["file"]`: ends a pending multi-page PDF.
    ///
    /// # Errors
    /// When writing the pending PDF fails.
    pub fn set_output(&mut self, file: Option<String>) -> Result<Vec<String>> {
        let mut notes = Vec::new();
        if self.pattern.is_none() {
            self.flush_pending()?;
        } else if !self.override_noted && file.is_some() {
            self.override_noted = true;
            notes.push("set output: ignored, pages go where -o says".to_string());
        }
        self.output = file;
        Ok(notes)
    }

    /// Writes one page. Returns notes for standard error.
    ///
    /// # Errors
    /// When the file cannot be written.
    pub fn page(&mut self, drawing: Drawing) -> Result<Vec<String>> {
        let (w, h) = self.whole_page().dimensions();
        if let Some(m) = &mut self.multiplot {
            let offset = match m.layout {
                Some((rows, cols)) => {
                    let cell = m.plots % (rows * cols);
                    let (r, col) = (cell / cols, cell % cols);
                    let (cw, ch) = (w / cols as f64, h / rows as f64);
                    crate::geom::Point2::new(col as f64 * cw, h - (r + 1) as f64 * ch)
                }
                None => crate::geom::Point2::ZERO,
            };
            m.plots += 1;
            let page = m.page.get_or_insert_with(|| Drawing::new(w, h));
            for mut layer in drawing.layers {
                for line in &mut layer.polylines {
                    for p in &mut line.points {
                        *p += offset;
                    }
                }
                for fill in &mut layer.fills {
                    for p in &mut fill.points {
                        *p += offset;
                    }
                }
                layer.name = format!("plot {}: {}", m.plots, layer.name);
                page.layers.push(layer);
            }
            return Ok(Vec::new());
        }
        // One pen a colour, the lowest numbers first (a plotter with few pens holds them all).
        let mut drawing = drawing;
        crate::plot::compact_pens(&mut drawing);
        self.pages += 1;
        if let Some((_, pages)) = &mut self.kept {
            pages.push(drawing);
            return Ok(Vec::new());
        }
        let n = self.pages;
        let mut notes = Vec::new();
        if let Some(pattern) = self.pattern.clone() {
            let text = pattern.to_string_lossy().to_string();
            let format = Format::from_path(&pattern)?;
            if let Some(path) = numbered(&text, n) {
                notes.extend(self.write_page(Path::new(&path), format, &drawing)?);
            } else if format == Format::Pdf {
                self.pending_path = Some(pattern);
                self.pending.push(drawing);
            } else if n == 1 {
                notes.extend(self.write_page(&pattern, format, &drawing)?);
            } else {
                let path = insert_number(&pattern, n);
                notes.push(format!(
                    "page {n} written to {} (give -o a %d to number pages)",
                    path.display()
                ));
                notes.extend(self.write_page(&path, format, &drawing)?);
            }
            return Ok(notes);
        }
        let format = self.terminal.format();
        match self.output.clone() {
            Some(out) if self.terminal == Terminal::Pdf => {
                let path = PathBuf::from(out);
                if self.pending_path.as_ref() != Some(&path) {
                    self.flush_pending()?;
                    self.pending_path = Some(path);
                }
                self.pending.push(drawing);
            }
            Some(out) => notes.extend(self.write_page(Path::new(&out), format, &drawing)?),
            None => {
                let ext = match format {
                    Format::Pdf => "pdf",
                    Format::Png => "png",
                    Format::Hpgl => "hpgl",
                    _ => "svg",
                };
                let path = PathBuf::from(format!("gnuplot-{n:03}.{ext}"));
                notes.push(format!(
                    "no `set output`: page {n} written to {}",
                    path.display()
                ));
                notes.extend(self.write_page(&path, format, &drawing)?);
            }
        }
        Ok(notes)
    }

    fn flush_pending(&mut self) -> Result<()> {
        if self.pending.is_empty() {
            return Ok(());
        }
        let path = self
            .pending_path
            .take()
            .ok_or_else(|| Error::invalid("output", "pending pages without a file"))?;
        let pages = std::mem::take(&mut self.pending);
        output::write_pages(&pages, &Target::File(path), &self.writing)?;
        Ok(())
    }

    /// Writes one page to `path` in `format` (the terminal's, whatever the file's name), and
    /// returns the notes of the write: the plotter stage's figures, the writer's warnings.
    fn write_page(&self, path: &Path, format: Format, drawing: &Drawing) -> Result<Vec<String>> {
        let target = Target::File(path.to_path_buf());
        let report = output::prepare_in(drawing, &target, format, &self.writing)?.commit()?;
        Ok(report_notes(&report))
    }

    /// Writes what is pending.
    ///
    /// # Errors
    /// When writing fails.
    pub fn finish(&mut self) -> Result<Vec<String>> {
        let notes = self.end_multiplot()?;
        self.flush_pending()?;
        Ok(notes)
    }
}

/// What a session says of a written page: the report's notes, then its warnings.
fn report_notes(report: &Report) -> Vec<String> {
    let warnings = report.warnings.iter().map(|w| format!("warning: {w}"));
    report.notes().into_iter().chain(warnings).collect()
}

/// `pattern` with its first `%d` / `%0Nd` / `%Nd` replaced by `n`; `None` without one.
fn numbered(pattern: &str, n: usize) -> Option<String> {
    let at = pattern.find('%')?;
    let rest = &pattern[at + 1..];
    let digits: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
    if !rest[digits.len()..].starts_with('d') {
        return None;
    }
    let width: usize = digits.parse().unwrap_or(0);
    let number = if digits.starts_with('0') {
        format!("{n:0width$}")
    } else {
        format!("{n:width$}")
    };
    Some(format!(
        "{}{number}{}",
        &pattern[..at],
        &rest[digits.len() + 1..]
    ))
}

/// `out.svg` → `out-2.svg`.
fn insert_number(path: &Path, n: usize) -> PathBuf {
    let stem = path
        .file_stem()
        .map_or_else(String::new, |s| s.to_string_lossy().to_string());
    let name = match path.extension() {
        Some(e) => format!("{stem}-{n}.{}", e.to_string_lossy()),
        None => format!("{stem}-{n}"),
    };
    path.with_file_name(name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn page_numbers_in_patterns() {
        assert_eq!(numbered("p-%d.svg", 3).as_deref(), Some("p-3.svg"));
        assert_eq!(numbered("p-%03d.svg", 3).as_deref(), Some("p-003.svg"));
        assert_eq!(numbered("p-%02d.svg", 123).as_deref(), Some("p-123.svg"));
        assert_eq!(numbered("p.svg", 1), None);
        assert_eq!(numbered("p%s.svg", 1), None);
        assert_eq!(
            insert_number(Path::new("a/b.svg"), 2),
            PathBuf::from("a/b-2.svg")
        );
    }

    #[test]
    fn terminal_sizes() {
        let mut s = PageSink::new(None, OutputOptions::default());
        s.set_terminal("svg", Some((800.0, 600.0, 0.0))).unwrap();
        let (w, h) = s.page_setup().dimensions();
        assert!((w - 800.0 * 25.4 / 96.0).abs() < 1e-9 && (h - 600.0 * 25.4 / 96.0).abs() < 1e-9);
        s.set_terminal("pdfcairo", Some((4.0, 3.0, 0.0))).unwrap();
        assert_eq!(s.page_setup().dimensions(), (4.0 * 25.4, 3.0 * 25.4));
        assert!(s.set_terminal("nosuch", None).is_err());
        assert!(s.set_terminal("svg", Some((0.0, 1.0, 0.0))).is_err());
    }
}
