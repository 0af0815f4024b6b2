//! Helpers shared by the integration tests: external validators and fixture loading.
//!
//! A validator that is not installed skips its check with a notice — except under CI (`CI` set),
//! where `.ci/run` installs them and a missing one is a failure.

#![allow(dead_code)]

pub mod gnuplot_words;
pub mod oracle;
pub mod pictures;
pub mod pty;
pub mod raw_scene;
pub mod svg_paths;

use std::path::{Path, PathBuf};
use std::process::Command;

/// Whether `name` is on the PATH. Under CI a missing tool fails the test.
pub fn tool(name: &str) -> bool {
    let found = Command::new("sh")
        .arg("-c")
        .arg(format!("command -v {name}"))
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        assert!(
            std::env::var_os("CI").is_none(),
            "{name} is required under CI (.ci/run installs it)"
        );
        eprintln!("notice: {name} not installed; skipping its check");
    }
    found
}

/// A fresh scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("trazo-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The repository's root (the tests run from the crate that owns them: the library's at the root,
/// the command line's in `cli/`).
pub fn repo() -> &'static Path {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    if here.join("fixtures").is_dir() {
        here
    } else {
        here.parent().expect("cli/ sits in the repository")
    }
}

/// The path of a bundled fixture.
pub fn fixture(name: &str) -> PathBuf {
    repo().join("fixtures").join(name)
}

/// Renders an SVG with rsvg-convert (`RSVG_LOG=1`, whose log — not its exit code — reports bad
/// path data) and returns the PNG path. Panics on any complaint.
pub fn check_svg(svg: &Path) -> Option<PathBuf> {
    if !tool("rsvg-convert") {
        return None;
    }
    let png = svg.with_extension("rsvg.png");
    let out = Command::new("rsvg-convert")
        .env("RSVG_LOG", "1")
        .arg("-o")
        .arg(&png)
        .arg(svg)
        .output()
        .unwrap();
    let log = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.status.success()
            && !log.contains("could not parse")
            && !log.to_lowercase().contains("error"),
        "{}: {log}",
        svg.display()
    );
    Some(png)
}

/// `qpdf --check` and `mutool draw` (qpdf does not look inside content streams); poppler's
/// `Syntax Error` lines from pdftoppm count as failures too.
pub fn check_pdf(pdf: &Path) {
    if tool("qpdf") {
        let out = Command::new("qpdf")
            .arg("--check")
            .arg(pdf)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "qpdf --check {}: {}",
            pdf.display(),
            String::from_utf8_lossy(&out.stdout)
        );
    }
    if tool("mutool") {
        let png = pdf.with_extension("mu.png");
        let out = Command::new("mutool")
            .arg("draw")
            .arg("-q")
            .arg("-o")
            .arg(&png)
            .arg(pdf)
            .output()
            .unwrap();
        let log = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.success() && !log.contains("error"),
            "mutool draw {}: {log}",
            pdf.display()
        );
    }
    if tool("pdftoppm") {
        let prefix = pdf.with_extension("poppler");
        let out = Command::new("pdftoppm")
            .args(["-r", "20", "-png"])
            .arg(pdf)
            .arg(&prefix)
            .output()
            .unwrap();
        let log = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.success() && !log.contains("Syntax Error"),
            "pdftoppm {}: {log}",
            pdf.display()
        );
    }
}

/// hp2xx, always under a timeout (it hangs on some bad input), requiring `ignored: 0`.
pub fn check_hpgl(hpgl: &Path) {
    if !tool("hp2xx") || !tool("timeout") {
        return;
    }
    let png = hpgl.with_extension("hp2xx.png");
    let out = Command::new("timeout")
        .arg("20")
        .arg("hp2xx")
        .args(["-m", "png", "-f"])
        .arg(&png)
        .arg(hpgl)
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    let log = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success(), "hp2xx {}: {log}", hpgl.display());
    assert!(
        log.contains("ignored: 0"),
        "hp2xx ignored commands in {}: {log}",
        hpgl.display()
    );
}

/// A PNG as an ink mask (any pixel darker than light grey), expanded from palette or grey.
pub fn ink_mask(png_bytes: &[u8]) -> (usize, usize, Vec<bool>) {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(png_bytes));
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    let (w, h) = (info.width as usize, info.height as usize);
    let ink = (0..w * h)
        .map(|i| {
            let px = &buf[i * channels..i * channels + channels.min(3)];
            px.iter().map(|&v| v as u32).sum::<u32>() < 200 * px.len() as u32
        })
        .collect();
    (w, h, ink)
}

/// The mask cropped to its ink and resampled to `cells` columns (a cell has ink when any pixel
/// in it has), so pictures drawn at different scales can be compared.
pub fn normalised(mask: &(usize, usize, Vec<bool>), cells: usize) -> (usize, usize, Vec<bool>) {
    let (w, h, ink) = mask;
    let (mut x0, mut y0, mut x1, mut y1) = (usize::MAX, usize::MAX, 0, 0);
    for y in 0..*h {
        for x in 0..*w {
            if ink[y * w + x] {
                (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x), y1.max(y));
            }
        }
    }
    assert!(x0 <= x1, "an empty picture");
    let scale = (x1 - x0 + 1) as f64 / cells as f64;
    let rows = (((y1 - y0 + 1) as f64 / scale).ceil() as usize).max(1);
    let mut out = vec![false; cells * rows];
    for y in y0..=y1 {
        for x in x0..=x1 {
            if ink[y * w + x] {
                let (cx, cy) = (
                    ((x - x0) as f64 / scale) as usize,
                    ((y - y0) as f64 / scale) as usize,
                );
                out[cy.min(rows - 1) * cells + cx.min(cells - 1)] = true;
            }
        }
    }
    (cells, rows, out)
}

/// The fraction of ink cells of `a` that have ink within one cell in `b`.
pub fn ink_agreement(a: &(usize, usize, Vec<bool>), b: &(usize, usize, Vec<bool>)) -> f64 {
    let (w, h) = (a.0.min(b.0) as i64, a.1.min(b.1) as i64);
    let at = |m: &(usize, usize, Vec<bool>), x: i64, y: i64| {
        x >= 0 && y >= 0 && x < m.0 as i64 && y < m.1 as i64 && m.2[y as usize * m.0 + x as usize]
    };
    let (mut total, mut matched) = (0usize, 0usize);
    for y in 0..h {
        for x in 0..w {
            if at(a, x, y) {
                total += 1;
                if (-1..=1).any(|dy| (-1..=1).any(|dx| at(b, x + dx, y + dy))) {
                    matched += 1;
                }
            }
        }
    }
    matched as f64 / total.max(1) as f64
}

/// Compares `text` with `tests/golden/NAME` (`TRAZO_BLESS=1` rewrites the file instead).
pub fn golden(name: &str, text: &str) {
    let path = repo().join("tests").join("golden").join(name);
    if std::env::var_os("TRAZO_BLESS").is_some() {
        std::fs::write(&path, text).unwrap();
        return;
    }
    let expected = std::fs::read_to_string(&path).unwrap_or_else(|_| {
        panic!(
            "{} is missing: run TRAZO_BLESS=1 cargo test",
            path.display()
        )
    });
    if expected != text {
        let line = expected
            .lines()
            .zip(text.lines())
            .position(|(a, b)| a != b)
            .map_or(0, |i| i + 1);
        panic!("{name} differs from the golden file (first difference at line {line}); rerun with TRAZO_BLESS=1 if the change is intended");
    }
}

/// Whether Python with ezdxf is available (`pip install ezdxf`). Under CI a missing one fails.
pub fn ezdxf() -> bool {
    let found = Command::new("python3")
        .args(["-c", "import ezdxf"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        assert!(
            std::env::var_os("CI").is_none(),
            "python3 with ezdxf is required under CI (.ci/run installs it)"
        );
        eprintln!("notice: ezdxf not installed; skipping its check");
    }
    found
}

/// Runs a Python script with `args` and returns its standard output; panics with its standard
/// error when it fails.
pub fn python(script: &str, args: &[&Path]) -> String {
    let out = Command::new("python3")
        .arg("-c")
        .arg(script)
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "python failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// gnuplot's demo scripts and their data (Debian's `gnuplot-doc`), copied into a fresh scratch
/// directory so that scripts run unmodified beside their data files. `None` (with a notice)
/// when they are not installed; under CI a failure.
pub fn gnuplot_examples(name: &str) -> Option<PathBuf> {
    let src = Path::new("/usr/share/doc/gnuplot/examples");
    if !src.join("simple.dem").exists() {
        assert!(
            std::env::var_os("CI").is_none(),
            "gnuplot-doc's examples are required under CI (.ci/run installs them)"
        );
        eprintln!("notice: gnuplot-doc not installed; skipping the demo scripts");
        return None;
    }
    let dir = scratch(name);
    for entry in std::fs::read_dir(src).unwrap() {
        let path = entry.unwrap().path();
        if path.is_file() {
            std::fs::copy(&path, dir.join(path.file_name().unwrap())).unwrap();
        }
    }
    Some(dir)
}

/// The box ((min x, min y), (max x, max y)) of a layer's path data in a trazo SVG (mm), the
/// paths checked to use only absolute M/L/Z commands.
pub fn svg_layer_box(path: &Path, layer: &str) -> ((f64, f64), (f64, f64)) {
    let text = std::fs::read_to_string(path).unwrap();
    let label = format!("inkscape:label=\"{layer}\"");
    let start = text
        .find(&label)
        .unwrap_or_else(|| panic!("no layer {layer} in {}", path.display()));
    let group = &text[start..start + text[start..].find("</g>").unwrap()];
    let mut points = Vec::new();
    for d in group.split("d=\"").skip(1) {
        let d = &d[..d.find('"').unwrap()];
        assert!(
            d.chars()
                .filter(|c| c.is_ascii_alphabetic())
                .all(|c| "MLZ".contains(c)),
            "only absolute M/L/Z commands: {d}"
        );
        let numbers: Vec<f64> = d
            .split(|c: char| c.is_ascii_alphabetic() || c == ' ' || c == ',')
            .filter(|t| !t.is_empty())
            .map(|t| t.parse().unwrap())
            .collect();
        points.extend(numbers.chunks(2).map(|p| (p[0], p[1])));
    }
    points.into_iter().fold(
        ((f64::MAX, f64::MAX), (f64::MIN, f64::MIN)),
        |((x0, y0), (x1, y1)), (x, y)| ((x0.min(x), y0.min(y)), (x1.max(x), y1.max(y))),
    )
}

/// A headless Chromium screenshot of `page` (an HTML file) with URL `fragment` (without `#`)
/// in a `width × height` window, as RGBA pixels `(width, height, bytes)`. `None` (with a
/// notice) when Chromium is not installed; under CI a failure (`.ci/run` installs `chromium`).
pub fn chromium_screenshot(
    page: &Path,
    fragment: &str,
    size: (u32, u32),
) -> Option<(usize, usize, Vec<u8>)> {
    if !tool("chromium") || !tool("timeout") {
        return None;
    }
    let page = page.canonicalize().unwrap();
    let dir = page.parent().unwrap();
    let stem = format!(
        "shot-{}",
        fragment
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
            .collect::<String>()
    );
    let png = dir.join(format!("{stem}.png"));
    let _ = std::fs::remove_file(&png);
    let out = Command::new("timeout")
        .arg("60")
        .arg("chromium")
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--force-device-scale-factor=1",
            "--no-first-run",
        ])
        .arg(format!(
            "--user-data-dir={}",
            dir.join(format!("{stem}.profile")).display()
        ))
        .arg(format!("--screenshot={}", png.display()))
        .arg(format!("--window-size={},{}", size.0, size.1))
        .arg(format!("file://{}#{fragment}", page.display()))
        .stdin(std::process::Stdio::null())
        .output()
        .unwrap();
    assert!(
        out.status.success() && png.exists(),
        "chromium {}: {}",
        page.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let bytes = std::fs::read(&png).unwrap();
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    let rgba: Vec<u8> = buf[..info.buffer_size()]
        .chunks(channels)
        .flat_map(|p| match channels {
            4 => [p[0], p[1], p[2], p[3]],
            3 => [p[0], p[1], p[2], 255],
            _ => [p[0], p[0], p[0], 255],
        })
        .collect();
    Some((info.width as usize, info.height as usize, rgba))
}
