//! Pictures compared as ink masks: SVG pages rendered by rsvg-convert, 2D plot frames found and
//! resampled to one grid, and the ink one picture has that another lacks.

use std::path::Path;
use std::process::Command;

/// An ink mask: width, height, one flag a pixel (or cell).
pub type Mask = (usize, usize, Vec<bool>);

/// The frame of a plot: the outermost rows and columns that are mostly ink.
pub fn frame(mask: &Mask) -> Option<(usize, usize, usize, usize)> {
    let (w, h, ink) = mask;
    let row_ink = |y: usize| (0..*w).filter(|&x| ink[y * w + x]).count();
    let col_ink = |x: usize| (0..*h).filter(|&y| ink[y * w + x]).count();
    let cols: Vec<usize> = (0..*w).filter(|&x| col_ink(x) * 2 > *h).collect();
    let (left, right) = (*cols.first()?, *cols.last()?);
    // A border row reaches both side columns (a key box below the frame does not).
    let reaches =
        |y: usize, x: usize| (x.saturating_sub(1)..=(x + 1).min(w - 1)).any(|x| ink[y * w + x]);
    let rows: Vec<usize> = (0..*h)
        .filter(|&y| row_ink(y) * 2 > *w && reaches(y, left) && reaches(y, right))
        .collect();
    let (top, bottom) = (*rows.first()?, *rows.last()?);
    (bottom > top + 20 && right > left + 20).then_some((left, top, right, bottom))
}

/// The ink strictly inside the frame (its lines and tics left out), on a grid of `cells` ×
/// `0.8 cells` (the frame's data window, whatever its size on the page).
pub fn inside(mask: &Mask, cells: usize) -> Option<Mask> {
    let (l, t, r, b) = frame(mask)?;
    let (w, _, ink) = mask;
    let inset = 6;
    let (x0, x1, y0, y1) = (l + inset, r - inset, t + inset, b - inset);
    // Both frames map the same data window: the same grid for both, whatever their shapes.
    let rows = cells * 4 / 5;
    let mut out = vec![false; cells * rows];
    for y in y0..y1 {
        for x in x0..x1 {
            if ink[y * w + x] {
                let cx = (x - x0) * cells / (x1 - x0);
                let cy = (y - y0) * rows / (y1 - y0);
                out[cy.min(rows - 1) * cells + cx.min(cells - 1)] = true;
            }
        }
    }
    Some((cells, rows, out))
}

/// An SVG rendered by rsvg-convert at 600 × 480 on white (the PNG beside it), as an ink mask.
pub fn png_mask(svg: &Path) -> Mask {
    let png = svg.with_extension("png");
    let out = Command::new("rsvg-convert")
        .args(["-b", "white", "-w", "600", "-h", "480", "-o"])
        .arg(&png)
        .arg(svg)
        .output()
        .unwrap();
    assert!(out.status.success(), "rsvg-convert {}", svg.display());
    super::ink_mask(&std::fs::read(&png).unwrap())
}

/// The fraction of the cells `only` that have ink of `t` within a cell.
pub fn covered(only: &[(usize, usize)], t: &Mask) -> f64 {
    let (w, h, ink) = t;
    let near = |x: usize, y: usize| {
        (y.saturating_sub(1)..=(y + 1).min(h - 1))
            .any(|y| (x.saturating_sub(1)..=(x + 1).min(w - 1)).any(|x| ink[y * w + x]))
    };
    only.iter().filter(|&&(x, y)| near(x, y)).count() as f64 / only.len().max(1) as f64
}

/// The ink of `a` farther than a cell from any ink of `b`.
pub fn only_in(a: &Mask, b: &Mask) -> Vec<(usize, usize)> {
    let (w, h, ink) = a;
    (0..w * h)
        .map(|i| (i % w, i / w))
        .filter(|&(x, y)| ink[y * w + x] && covered(&[(x, y)], b) == 0.0)
        .collect()
}

/// Runs `script` through gnuplot (svg terminal, 600 × 480, to `NAME.svg` in `dir`), returns
/// the SVG's path.
pub fn gnuplot_svg(dir: &Path, name: &str, script: &str) -> std::path::PathBuf {
    let svg = dir.join(format!("{name}.svg"));
    let text = format!("set terminal svg size 600,480\nset output \"{name}.svg\"\n{script}");
    std::fs::write(dir.join(format!("{name}.gp")), text).unwrap();
    let out = Command::new("gnuplot")
        .current_dir(dir)
        .arg(format!("{name}.gp"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "gnuplot {name}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    svg
}

/// Whether gnuplot and rsvg-convert are installed (the picture comparisons need both).
pub fn gnuplot_and_rsvg() -> bool {
    super::tool("gnuplot") && super::tool("rsvg-convert")
}
