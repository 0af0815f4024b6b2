//! Options shared by every command that writes a drawing, and the write itself.

use clap::Args;
use std::io::Write;
use std::path::PathBuf;
use trazo::backend::png::{write_png, PngOptions};
use trazo::backend::{write_file_atomic, write_svg, Format, SvgOptions};
use trazo::drawing::{Drawing, PageSetup, PaperSize};
use trazo::Result;

/// Page and output options.
#[derive(Args, Debug, Clone)]
pub struct OutputArgs {
    /// Output file; the format follows its extension (.svg, .png for the raster preview). `-` writes SVG to standard output.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Paper: A3, A4, A5, letter, legal, tabloid, or WxH in mm.
    #[arg(long, default_value = "A4")]
    pub page: String,
    /// Landscape orientation.
    #[arg(long)]
    pub landscape: bool,
    /// Margin on every side, mm.
    #[arg(long, default_value_t = 10.0)]
    pub margin: f64,
    /// Decimals in output coordinates (mm).
    #[arg(long, default_value_t = 3)]
    pub precision: u32,
    /// Resolution of a .png preview, dots per inch.
    #[arg(long, default_value_t = 96.0)]
    pub dpi: f64,
}

impl OutputArgs {
    /// The page setup these options describe.
    pub fn page_setup(&self) -> Result<PageSetup> {
        let size: PaperSize = self.page.parse()?;
        let setup = PageSetup::default()
            .with_size(size)
            .with_landscape(self.landscape)
            .with_margin(self.margin);
        setup.validate()?;
        Ok(setup)
    }

    /// Writes the drawing where `-o` says, atomically for files.
    pub fn write(&self, drawing: &Drawing) -> Result<()> {
        let svg = SvgOptions::default().with_precision(self.precision);
        if self.output.as_os_str() == "-" {
            let stdout = std::io::stdout();
            let mut lock = stdout.lock();
            write_svg(drawing, &svg, &mut lock)?;
            lock.flush()?;
            return Ok(());
        }
        let is_png = self
            .output
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("png"));
        if is_png {
            let png = PngOptions::default().with_dpi(self.dpi);
            return write_file_atomic(&self.output, |w| write_png(drawing, &png, w));
        }
        match Format::from_path(&self.output)? {
            Format::Svg => write_file_atomic(&self.output, |w| write_svg(drawing, &svg, w)),
        }
    }
}
