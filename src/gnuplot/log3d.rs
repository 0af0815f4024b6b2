//! `set logscale` on 3D pages: `splot` draws in the logarithms of the log axes. The surfaces'
//! nodes are carried to `log_b` of each log coordinate (a node with a coordinate that is not
//! positive is undefined, as gnuplot's), the ranges to their logarithms (autoscaled ones
//! widened out to powers of the base, as on 2D log axes), and the axis's tics become a list at
//! the logarithms of gnuplot's log tics, labelled with the values. Functions of a log x or y
//! are sampled evenly in its logarithm (`log_sampled`).

use crate::error::{Error, Result};
use crate::geom::Point3;
use crate::plot::{log_autoscale, log_major_tics, tick_label, AxisTics};
use crate::surface::{SurfaceGrid, SurfacePlot};

/// `log_b(v)`, `None` for a value that is not positive; a power of the base within rounding
/// gives its exact exponent (so that tics and range ends at powers agree).
fn log_of(v: f64, base: f64) -> Option<f64> {
    let l = crate::plot::log_of(v, base)?;
    Some(if (l - l.round()).abs() < 1e-12 {
        l.round()
    } else {
        l
    })
}

/// `grid` with its log coordinates (`log[k]` the base of x, y, z) replaced by their logarithms.
///
/// # Errors
/// As [`SurfaceGrid::new`] (never for a valid grid).
pub(super) fn log_grid(grid: &SurfaceGrid, log: [Option<f64>; 3]) -> Result<SurfaceGrid> {
    let (nu, nv) = grid.size();
    let map = |v: f64, k: usize| match log[k] {
        Some(b) => log_of(v, b),
        None => Some(v),
    };
    let points = (0..nv)
        .flat_map(|j| (0..nu).map(move |i| (i, j)))
        .map(|(i, j)| {
            let p = grid.point(i, j)?;
            Some(Point3::new(map(p.x, 0)?, map(p.y, 1)?, map(p.z, 2)?))
        })
        .collect();
    SurfaceGrid::new(nu, nv, points)
}

/// The surfaces in the logarithms of the log axes.
pub(super) fn log_surfaces(
    surfaces: &[SurfacePlot],
    log: [Option<f64>; 3],
) -> Result<Vec<SurfacePlot>> {
    surfaces
        .iter()
        .map(|s| {
            Ok(SurfacePlot {
                grid: log_grid(&s.grid, log)?,
                ..s.clone()
            })
        })
        .collect()
}

/// The range of a log axis in logarithms: `fixed` (both ends positive, or gnuplot's error), or
/// the positive data extent `data` widened out to powers of the base.
pub(super) fn log_range(
    what: &'static str,
    fixed: Option<(f64, f64)>,
    data: Option<(f64, f64)>,
    base: f64,
) -> Result<(f64, f64)> {
    let (a, b) = match fixed {
        Some((a, b)) => {
            if !(a > 0.0 && b > 0.0) {
                return Err(Error::invalid(
                    what,
                    format!("[{a}:{b}]: logscaled axis must have positive range"),
                ));
            }
            (a, b)
        }
        None => data
            .and_then(|(lo, hi)| log_autoscale(lo, hi, base))
            .ok_or_else(|| Error::invalid(what, "all points undefined on the logscaled axis"))?,
    };
    match (log_of(a, base), log_of(b, base)) {
        (Some(la), Some(lb)) => Ok((la, lb)),
        _ => Err(Error::invalid(
            what,
            "logscaled axis must have positive range",
        )),
    }
}

/// The tics of a log axis spanning `lo..hi` (logarithms) as a list at the logarithms of
/// gnuplot's log tics (powers of the base) or of the listed tics, labelled with the values
/// (`set format` applied); off stays off.
pub(super) fn log_tics(tics: &AxisTics, lo: f64, hi: f64, base: f64) -> AxisTics {
    if !tics.on {
        return tics.clone();
    }
    let label = |v: f64| {
        tics.format
            .as_ref()
            .map_or_else(|| tick_label(v), |f| f.apply(v))
    };
    let (vlo, vhi) = (base.powf(lo.min(hi)), base.powf(lo.max(hi)));
    let mut list: Vec<(f64, Option<String>)> = Vec::new();
    // A series on a log axis steps by a factor (`set xtics 1, 10`), as on 2D pages.
    let majors = match tics.series {
        Some(series) => crate::plot::log_series(series, vlo, vhi, base),
        None => log_major_tics(vlo, vhi, base),
    };
    if tics.list.is_empty() || tics.add {
        for v in majors.iter().copied() {
            if let Some(l) = log_of(v, base) {
                list.push((l, Some(label(v))));
            }
        }
    }
    for (v, text) in &tics.list {
        if let Some(l) = log_of(*v, base) {
            list.retain(|(w, _)| (w - l).abs() > 1e-9);
            list.push((l, Some(text.clone().unwrap_or_else(|| label(*v)))));
        }
    }
    // gnuplot's minor tics of the log axis (2…9 × 10^k by default), at their logarithms.
    let minor = crate::plot::minor_tics(tics.minor, &majors, vlo, vhi, Some(base));
    AxisTics {
        series: None,
        list,
        add: false,
        format: None,
        minor: crate::plot::MinorTics::Off,
        minor_list: tics
            .minor_list
            .iter()
            .chain(&minor)
            .filter_map(|v| log_of(*v, base))
            .collect(),
        ..tics.clone()
    }
}

/// The data extent of `surfaces` on axis `k` (already in logarithms).
pub(super) fn extent(surfaces: &[SurfacePlot], k: usize) -> Option<(f64, f64)> {
    surfaces
        .iter()
        .filter_map(|s| s.grid.bounds())
        .map(|(lo, hi)| ([lo.x, lo.y, lo.z][k], [hi.x, hi.y, hi.z][k]))
        .reduce(|(a, b), (c, d)| (a.min(c), b.max(d)))
}

/// z = f(x, y) sampled evenly in the logarithms of the log axes among x and y: the nodes at
/// `b^u` for u evenly from `log_b x0` to `log_b x1` (the values themselves in the grid).
///
/// # Errors
/// As [`SurfaceGrid::parametric`], and gnuplot's error for a log range that is not positive.
pub(super) fn log_sampled(
    f: &(dyn Fn(f64, f64) -> f64 + Sync),
    x: (f64, f64),
    y: (f64, f64),
    log: [Option<f64>; 2],
    counts: (usize, usize),
) -> Result<SurfaceGrid> {
    let to_log = |(a, b): (f64, f64), base: Option<f64>, what: &'static str| match base {
        Some(base) => log_range(what, Some((a, b)), None, base),
        None => Ok((a, b)),
    };
    let (u, v) = (to_log(x, log[0], "x range")?, to_log(y, log[1], "y range")?);
    let back = |t: f64, base: Option<f64>| base.map_or(t, |b| b.powf(t));
    SurfaceGrid::parametric(
        |a, b| {
            let (xv, yv) = (back(a, log[0]), back(b, log[1]));
            Point3::new(xv, yv, f(xv, yv))
        },
        u,
        v,
        counts.0,
        counts.1,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_ranges_and_tics_in_logarithms() {
        let grid = SurfaceGrid::function(|x, y| x * y, (1.0, 100.0), (-1.0, 1.0), 3, 3).unwrap();
        let logged = log_grid(&grid, [Some(10.0), None, Some(10.0)]).unwrap();
        // x * y is not positive at y ≤ 0: those nodes are undefined.
        assert!(logged.point(0, 0).is_none() && logged.point(0, 1).is_none());
        let p = logged.point(2, 2).unwrap();
        assert!((p.x - 2.0).abs() < 1e-12 && (p.z - 2.0).abs() < 1e-12);
        assert_eq!(
            log_range("x", None, Some((0.013, 9000.0)), 10.0).unwrap(),
            (-2.0, 4.0)
        );
        assert!(log_range("x", Some((-1.0, 10.0)), None, 10.0)
            .unwrap_err()
            .to_string()
            .contains("logscaled axis must have positive range"));
        let t = log_tics(&AxisTics::default(), 0.0, 2.0, 10.0);
        let listed: Vec<(f64, String)> = t
            .list
            .iter()
            .map(|(v, l)| (*v, l.clone().unwrap()))
            .collect();
        assert_eq!(
            listed,
            [(0.0, "1".into()), (1.0, "10".into()), (2.0, "100".into())]
        );
        let by_hundreds = AxisTics {
            series: Some(crate::plot::TicSeries {
                start: Some(1.0),
                incr: 100.0,
                end: None,
            }),
            ..AxisTics::default()
        };
        let t = log_tics(&by_hundreds, 0.0, 4.0, 10.0);
        let at: Vec<f64> = t.list.iter().map(|(v, _)| *v).collect();
        assert_eq!(at, [0.0, 2.0, 4.0], "1, 100, 10000");
        let sampled = log_sampled(
            &|x, _| x,
            (1.0, 100.0),
            (0.0, 1.0),
            [Some(10.0), None],
            (3, 2),
        )
        .unwrap();
        assert!(
            (sampled.point(1, 0).unwrap().x - 10.0).abs() < 1e-12,
            "evenly in log x"
        );
    }
}
