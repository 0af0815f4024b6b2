//! The shapes data and curves take before they are drawn: `smooth` (unique, frequency,
//! cumulative, natural cubic splines), the step, box and filled-curve styles, error bars, runs
//! broken at missing points, surface grids from data blocks and matrices, surface tables, and
//! `$3` / `column(3)` in `using` expressions.

use super::data::{Column, DataFile, Values};
use super::settings::Style;
use crate::error::{Error, Result};
use crate::geom::{Point2, Point3};
use crate::surface::SurfaceGrid;

/// `smooth unique|frequency|cumulative|csplines|acsplines|bezier|sbezier` (or one trazo does
/// not apply).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Smooth {
    None,
    Unique,
    Frequency,
    Cumulative,
    CSplines,
    /// The approximation spline, weighted by the third column (`splines::approximation_spline`).
    ACSplines,
    /// The Bézier curve of each run's points as they come.
    Bezier,
    /// The Bézier curve of the points sorted by x, equal x merged (as `unique`).
    SBezier,
}

/// Each run smoothed as gnuplot smooths each curve (a block of the data): its points sorted by
/// x, equal x merged (`unique`: mean y; `frequency`: sum; `cumulative`: running sum), or a
/// natural cubic spline through the merged points at `samples` points (`csplines`), or the
/// Bézier curve of the merged points (`sbezier`) or of the points as they come (`bezier`).
///
/// # Errors
/// gnuplot's message for a `csplines` run of fewer than 3 points.
pub(super) fn smoothed(
    kind: Smooth,
    runs: &[Vec<Point2>],
    samples: usize,
) -> std::result::Result<Vec<Vec<Point2>>, String> {
    runs.iter().map(|r| smooth_run(kind, r, samples)).collect()
}

fn smooth_run(
    kind: Smooth,
    run: &[Point2],
    samples: usize,
) -> std::result::Result<Vec<Point2>, String> {
    if kind == Smooth::Bezier {
        return Ok(super::splines::bezier(run, samples.max(2)));
    }
    let mut pts = run.to_vec();
    pts.sort_by(|a, b| a.x.total_cmp(&b.x));
    let mut merged: Vec<(f64, f64, usize)> = Vec::new();
    for p in pts {
        match merged.last_mut() {
            Some(m) if m.0 == p.x => {
                m.1 += p.y;
                m.2 += 1;
            }
            _ => merged.push((p.x, p.y, 1)),
        }
    }
    let out: Vec<Point2> = match kind {
        Smooth::Frequency => merged.iter().map(|m| Point2::new(m.0, m.1)).collect(),
        Smooth::Cumulative => {
            let mut sum = 0.0;
            merged
                .iter()
                .map(|m| {
                    sum += m.1;
                    Point2::new(m.0, sum)
                })
                .collect()
        }
        _ => merged
            .iter()
            .map(|m| Point2::new(m.0, m.1 / m.2 as f64))
            .collect(),
    };
    Ok(match kind {
        Smooth::CSplines if out.len() < 3 => {
            return Err("Can't calculate splines, need at least 3 points".into())
        }
        Smooth::CSplines => natural_spline(&out, samples.max(2)),
        Smooth::SBezier => super::splines::bezier(&out, samples.max(2)),
        _ => out,
    })
}

/// `smooth acsplines`: each block's points (x, y and the weight, 1 without a third column)
/// sorted by x, equal x merged (mean y, mean weight, as gnuplot), as the approximation spline
/// at `samples` points.
///
/// # Errors
/// gnuplot's messages for a block of fewer than 4 points or a weight not above 0.
pub(super) fn approximated(
    blocks: &[Vec<Values>],
    samples: usize,
) -> std::result::Result<Vec<Vec<Point2>>, String> {
    let mut out = Vec::new();
    for block in blocks {
        let mut pts: Vec<(f64, f64, f64)> = block
            .iter()
            .flatten()
            .map(|v| (v[0], v[1], v.get(2).copied().unwrap_or(1.0)))
            .collect();
        if pts.is_empty() {
            continue;
        }
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut merged: Vec<(f64, f64, f64, usize)> = Vec::new();
        for (x, y, w) in pts {
            match merged.last_mut() {
                Some(m) if m.0 == x => {
                    m.1 += y;
                    m.2 += w;
                    m.3 += 1;
                }
                _ => merged.push((x, y, w, 1)),
            }
        }
        let points: Vec<(Point2, f64)> = merged
            .iter()
            .map(|m| (Point2::new(m.0, m.1 / m.3 as f64), m.2 / m.3 as f64))
            .collect();
        out.push(super::splines::approximation_spline(
            &points,
            samples.max(2),
        )?);
    }
    Ok(out)
}

/// The natural cubic spline through `p` (x increasing), at `n` evenly spaced x.
pub(super) fn natural_spline(p: &[Point2], n: usize) -> Vec<Point2> {
    let k = p.len();
    let h: Vec<f64> = p.windows(2).map(|w| w[1].x - w[0].x).collect();
    // Second derivatives m[0] = m[k-1] = 0; the tridiagonal system by the Thomas algorithm.
    let mut m = vec![0.0; k];
    let mut diag = vec![0.0; k];
    let mut rhs = vec![0.0; k];
    for i in 1..k - 1 {
        diag[i] = 2.0 * (h[i - 1] + h[i]);
        rhs[i] = 6.0 * ((p[i + 1].y - p[i].y) / h[i] - (p[i].y - p[i - 1].y) / h[i - 1]);
        if i > 1 {
            let f = h[i - 1] / diag[i - 1];
            diag[i] -= f * h[i - 1];
            rhs[i] -= f * rhs[i - 1];
        }
    }
    for i in (1..k - 1).rev() {
        let next = if i + 1 < k - 1 { h[i] * m[i + 1] } else { 0.0 };
        m[i] = (rhs[i] - next) / diag[i];
    }
    let xs: Vec<f64> = p.iter().map(|q| q.x).collect();
    let ys: Vec<f64> = p.iter().map(|q| q.y).collect();
    super::splines::spline_at(&xs, &ys, &m, n)
}

/// `$3` and `column(3)` as the parameters `_3`; the columns used.
pub(super) fn columns_to_params(text: &str) -> (String, Vec<usize>) {
    let mut out = String::with_capacity(text.len());
    let mut used = Vec::new();
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let rest = &text[i..];
        let (digits_at, prefix_len, close) = if bytes[i] == b'$' {
            (i + 1, 1, false)
        } else if rest.starts_with("column(") && (i == 0 || !is_name_byte(bytes[i - 1])) {
            (i + 7, 7, true)
        } else {
            out.push(bytes[i] as char);
            i += 1;
            continue;
        };
        let digits: String = text[digits_at..]
            .chars()
            .take_while(|c| c.is_ascii_digit())
            .collect();
        let after = digits_at + digits.len();
        let closes = !close || text[after..].starts_with(')');
        match digits.parse::<usize>() {
            Ok(n) if closes => {
                out.push_str(&format!("_{n}"));
                if !used.contains(&n) {
                    used.push(n);
                }
                i = after + usize::from(close);
            }
            _ => {
                out.push_str(&text[i..i + prefix_len]);
                i += prefix_len;
            }
        }
    }
    (out, used)
}

/// `N` of a `using` entry `(stringcolumn(N))` or `(strcol(N))`: the text of field N (a label's).
pub(super) fn string_column(text: &str) -> Option<usize> {
    let inner = text.trim().strip_prefix('(')?.strip_suffix(')')?.trim();
    let args = ["stringcolumn", "strcol"]
        .iter()
        .find_map(|f| inner.strip_prefix(f))?
        .trim_start()
        .strip_prefix('(')?
        .strip_suffix(')')?;
    args.trim().parse().ok()
}

pub(super) fn is_name_byte(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

/// Points with undefined ones as breaks: runs of finite points.
pub(super) fn split_runs(points: &[(f64, f64)]) -> Vec<Vec<Point2>> {
    let mut runs = vec![Vec::new()];
    for &(x, y) in points {
        let p = Point2::new(x, y);
        if p.is_finite() {
            if let Some(r) = runs.last_mut() {
                r.push(p);
            }
        } else if runs.last().is_some_and(|r| !r.is_empty()) {
            runs.push(Vec::new());
        }
    }
    runs.retain(|r| !r.is_empty());
    runs
}

/// Runs reshaped as `steps`, `fsteps`, `histeps`, `boxes` or `filledcurves` draw them.
pub(super) fn shaped(style: Style, runs: &[Vec<Point2>]) -> Vec<Vec<Point2>> {
    let p = Point2::new;
    let mut out = Vec::new();
    for run in runs {
        match style {
            Style::Steps | Style::FSteps => {
                let mut line = vec![run[0]];
                for w in run.windows(2) {
                    let corner = if style == Style::Steps {
                        p(w[1].x, w[0].y)
                    } else {
                        p(w[0].x, w[1].y)
                    };
                    line.push(corner);
                    line.push(w[1]);
                }
                out.push(line);
            }
            Style::HiSteps | Style::Boxes => {
                // Each point owns the interval half-way to its neighbours.
                let n = run.len();
                let edge = |i: usize| -> (f64, f64) {
                    let left = if i > 0 {
                        (run[i - 1].x + run[i].x) / 2.0
                    } else if n > 1 {
                        run[0].x - (run[1].x - run[0].x) / 2.0
                    } else {
                        run[0].x - 0.5
                    };
                    let right = if i + 1 < n {
                        (run[i].x + run[i + 1].x) / 2.0
                    } else if n > 1 {
                        run[i].x + (run[i].x - run[i - 1].x) / 2.0
                    } else {
                        run[0].x + 0.5
                    };
                    (left, right)
                };
                if style == Style::HiSteps {
                    let mut line = Vec::new();
                    for (i, q) in run.iter().enumerate() {
                        let (l, r) = edge(i);
                        line.push(p(l, q.y));
                        line.push(p(r, q.y));
                    }
                    out.push(line);
                } else {
                    for (i, q) in run.iter().enumerate() {
                        let (l, r) = edge(i);
                        out.push(vec![p(l, 0.0), p(l, q.y), p(r, q.y), p(r, 0.0), p(l, 0.0)]);
                    }
                }
            }
            Style::FilledCurves(base) => {
                let mut line = run.clone();
                let (first, last) = (run[0], run[run.len() - 1]);
                if let Some(y) = base {
                    line.push(p(last.x, y));
                    line.push(p(first.x, y));
                }
                line.push(first);
                out.push(line);
            }
            Style::Curve(_)
            | Style::Labels
            | Style::Pm3d
            | Style::YErrorBars
            | Style::XErrorBars
            | Style::Vectors => out.push(run.clone()),
        }
    }
    out
}

/// A `matrix` data file as a grid: the value in column i of row j is z at (i, j).
pub(super) fn matrix_grid(file: &DataFile) -> Result<SurfaceGrid> {
    let rows: Vec<&super::data::Row> = file.indexes.iter().flatten().flatten().collect();
    let nu = rows.first().map_or(0, |r| r.fields.len());
    let mut points = Vec::with_capacity(nu * rows.len());
    for (j, row) in rows.iter().enumerate() {
        if row.fields.len() != nu {
            return Err(Error::parse(
                crate::Location::new(&file.source, row.line),
                format!(
                    "a matrix row of {} numbers where the first has {nu}",
                    row.fields.len()
                ),
            ));
        }
        for (i, f) in row.fields.iter().enumerate() {
            let z: f64 = f
                .parse()
                .ok()
                .filter(|v: &f64| v.is_finite())
                .ok_or_else(|| {
                    Error::parse(
                        crate::Location::new(&file.source, row.line),
                        format!("matrix value `{f}` is not a number"),
                    )
                })?;
            points.push(Some(Point3::new(i as f64, j as f64, z)));
        }
    }
    SurfaceGrid::new(nu, rows.len(), points)
}

/// gnuplot's default `using`: `1:2` (or `0:1` for one column) for plot, `1:2:3` for splot.
pub(super) fn default_columns(file: &DataFile, wanted: usize) -> Vec<Column> {
    let width = file
        .indexes
        .first()
        .and_then(|i| i.first())
        .and_then(|b| b.first())
        .map_or(wanted, |r| r.fields.len());
    if width == 1 && wanted == 2 {
        vec![Column::Field(0), Column::Field(1)]
    } else if width == 1 {
        vec![Column::Field(0), Column::Block, Column::Field(1)]
    } else {
        (1..=wanted).map(Column::Field).collect()
    }
}

/// One bar a point, as `[point, low end, high end]`: columns x, y, d (y ± d) or x, y, low,
/// high; along y when `vertical`.
pub(super) fn error_bars(blocks: &[Vec<Values>], vertical: bool) -> Vec<Vec<Point2>> {
    blocks
        .iter()
        .flatten()
        .flatten()
        .filter(|v| v.len() >= 3)
        .map(|v| {
            let (x, y) = (v[0], v[1]);
            let (lo, hi) = if v.len() >= 4 {
                (v[2], v[3])
            } else if vertical {
                (y - v[2], y + v[2])
            } else {
                (x - v[2], x + v[2])
            };
            let point = Point2::new(x, y);
            if vertical {
                vec![point, Point2::new(x, lo), Point2::new(x, hi)]
            } else {
                vec![point, Point2::new(lo, y), Point2::new(hi, y)]
            }
        })
        .collect()
}

/// One arrow a point, as `[tail, tip]`: columns x, y, dx, dy (gnuplot's `with vectors`).
pub(super) fn vectors(blocks: &[Vec<Values>]) -> Vec<Vec<Point2>> {
    blocks
        .iter()
        .flatten()
        .flatten()
        .filter(|v| v.len() >= 4)
        .map(|v| {
            let tail = Point2::new(v[0], v[1]);
            vec![tail, tail + Point2::new(v[2], v[3])]
        })
        .collect()
}

/// Data blocks as runs of 2D points, broken at missing values.
pub(super) fn runs_2d(blocks: &[Vec<Values>]) -> Vec<Vec<Point2>> {
    let mut runs = Vec::new();
    for block in blocks {
        let mut run = Vec::new();
        for v in block {
            match v {
                Some(v) => run.push(Point2::new(v[0], v[1])),
                None => {
                    if !run.is_empty() {
                        runs.push(std::mem::take(&mut run));
                    }
                }
            }
        }
        if !run.is_empty() {
            runs.push(run);
        }
    }
    runs
}

/// Data blocks (each one iso line) as a surface grid; missing points leave holes.
pub(super) fn grid_from_blocks(blocks: &[Vec<Values>]) -> Result<SurfaceGrid> {
    let blocks: Vec<&Vec<Values>> = blocks.iter().filter(|b| !b.is_empty()).collect();
    let nu = blocks.first().map_or(0, |b| b.len());
    if let Some(b) = blocks.iter().find(|b| b.len() != nu) {
        return Err(Error::invalid(
            "data grid",
            format!(
                "blocks of {nu} and {} points: every block (iso line) needs the same number",
                b.len()
            ),
        ));
    }
    let mut points: Vec<Option<Point3>> = blocks
        .iter()
        .flat_map(|b| b.iter())
        .map(|v| v.as_ref().map(|v| Point3::new(v[0], v[1], v[2])))
        .collect();
    if blocks.len() == 1 {
        // One block (scattered points, one curve): a grid of that row and an undefined one,
        // drawn as the one line through the points (or its marks), as gnuplot draws it.
        points.extend(std::iter::repeat_n(None, nu));
        return SurfaceGrid::new(nu.max(2), 2, pad_row(points, nu));
    }
    SurfaceGrid::new(nu, blocks.len(), points)
}

/// A two-row grid's nodes padded to at least two columns (a lone point and undefined ones).
fn pad_row(points: Vec<Option<Point3>>, nu: usize) -> Vec<Option<Point3>> {
    if nu >= 2 {
        return points;
    }
    vec![points.first().copied().flatten(), None, None, None]
}

/// A surface as table text: one `Curve N, M points` block an iso line, `x y z` points.
pub(super) fn surface_table(first: usize, grid: &SurfaceGrid, zero: f64) -> String {
    let clean = |v: f64| if v.abs() < zero { 0.0 } else { v };
    let g = |v: f64| crate::expr::format_g(clean(v), 6);
    let (nu, nv) = grid.size();
    let mut out = String::new();
    for j in 0..nv {
        if j > 0 {
            out.push('\n');
        }
        out.push_str(&format!("Curve {}, {nu} points\n", first + j));
        for i in 0..nu {
            match grid.point(i, j) {
                Some(p) => out.push_str(&format!("i x={} y={} z={}\n", g(p.x), g(p.y), g(p.z))),
                None => out.push_str("u x=nan y=nan z=nan\n"),
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn error_bars_from_three_and_four_columns() {
        let blocks = vec![vec![
            Some(vec![1.0, 2.0, 0.5]),
            None,
            Some(vec![3.0, 4.0, 3.5, 5.0]),
        ]];
        let y = error_bars(&blocks, true);
        let p = Point2::new;
        assert_eq!(y[0], vec![p(1.0, 2.0), p(1.0, 1.5), p(1.0, 2.5)]);
        assert_eq!(y[1], vec![p(3.0, 4.0), p(3.0, 3.5), p(3.0, 5.0)]);
        let x = error_bars(&blocks, false);
        assert_eq!(x[0], vec![p(1.0, 2.0), p(0.5, 2.0), p(1.5, 2.0)]);
        let v = vectors(&[vec![Some(vec![1.0, 2.0, 0.5, -1.0]), None]]);
        assert_eq!(v, vec![vec![p(1.0, 2.0), p(1.5, 1.0)]]);
    }

    #[test]
    fn smoothing() {
        let runs = vec![vec![
            Point2::new(2.0, 4.0),
            Point2::new(1.0, 1.0),
            Point2::new(2.0, 6.0),
            Point2::new(3.0, 9.0),
        ]];
        let u = smoothed(Smooth::Unique, &runs, 10).unwrap();
        assert_eq!(
            u[0],
            vec![
                Point2::new(1.0, 1.0),
                Point2::new(2.0, 5.0),
                Point2::new(3.0, 9.0)
            ]
        );
        let f = smoothed(Smooth::Frequency, &runs, 10).unwrap();
        assert_eq!(f[0][1], Point2::new(2.0, 10.0));
        let c = smoothed(Smooth::Cumulative, &runs, 10).unwrap();
        assert_eq!(c[0][2], Point2::new(3.0, 20.0));
        // A spline through points of a line is the line; it passes through every point.
        let line: Vec<Point2> = (0..5)
            .map(|i| Point2::new(i as f64, 2.0 * i as f64 + 1.0))
            .collect();
        for q in natural_spline(&line, 9) {
            assert!((q.y - (2.0 * q.x + 1.0)).abs() < 1e-12, "{q}");
        }
        let bumpy =
            [(0.0, 0.0), (1.0, 2.0), (2.5, -1.0), (4.0, 3.0)].map(|(x, y)| Point2::new(x, y));
        let s = natural_spline(&bumpy, 9);
        assert!((s[0].y).abs() < 1e-12 && (s[8].y - 3.0).abs() < 1e-12);
        let at = |x: f64| natural_spline(&bumpy, 2001)[(x / 4.0 * 2000.0).round() as usize].y;
        assert!((at(1.0) - 2.0).abs() < 1e-9 && (at(2.5) + 1.0).abs() < 1e-9);
    }

    #[test]
    fn shaped_styles() {
        let run = vec![vec![
            Point2::new(0.0, 1.0),
            Point2::new(1.0, 2.0),
            Point2::new(2.0, 0.5),
        ]];
        let steps = shaped(Style::Steps, &run);
        assert_eq!(
            steps[0],
            [(0.0, 1.0), (1.0, 1.0), (1.0, 2.0), (2.0, 2.0), (2.0, 0.5)]
                .map(|(x, y)| Point2::new(x, y))
        );
        let f = shaped(Style::FSteps, &run);
        assert_eq!(f[0][1], Point2::new(0.0, 2.0));
        let h = shaped(Style::HiSteps, &run);
        assert_eq!(h[0][0], Point2::new(-0.5, 1.0));
        assert_eq!(h[0][5], Point2::new(2.5, 0.5));
        let b = shaped(Style::Boxes, &run);
        assert_eq!(b.len(), 3);
        assert_eq!(b[1][1], Point2::new(0.5, 2.0));
        let fc = shaped(Style::FilledCurves(Some(0.0)), &run);
        assert_eq!(fc[0].first(), fc[0].last());
        assert_eq!(fc[0].len(), 6);
        assert_eq!(fc[0][3], Point2::new(2.0, 0.0));
        let closed = shaped(Style::FilledCurves(None), &run);
        assert_eq!(closed[0].len(), 4);
    }

    #[test]
    fn column_references_become_parameters() {
        assert_eq!(
            columns_to_params("$1*2+sqrt($12)"),
            ("_1*2+sqrt(_12)".to_string(), vec![1, 12])
        );
        assert_eq!(string_column("(stringcolumn(3))"), Some(3));
        assert_eq!(string_column("( strcol( 12 ) )"), Some(12));
        assert_eq!(string_column("(column(3))"), None);
        assert_eq!(
            columns_to_params("column(3)/mycolumn(2)"),
            ("_3/mycolumn(2)".to_string(), vec![3])
        );
    }
}
