//! The documented bounds on sizes a user can ask for, checked before anything is allocated.
//!
//! A command line is as hostile an input as a file: `--samples 1000000000` or
//! `--isosamples 100000,100000` would allocate gigabytes before the first point is computed. Every
//! size the CLI and the library accept is checked here against a limit that the error message
//! states; the limits are far above what a drawing needs (a 1000 × 1000 surface grid already has
//! more lines than a pen plotter can draw in a day), and a curve has at most [`MAX_SAMPLES`].

use crate::error::{Error, Result};

/// Most grid samples a curve may ask for.
pub const MAX_SAMPLES: usize = 1_000_000;

/// Most points of one sampled surface grid (`splot`: iso lines × samples, or the iso grid of
/// `--hidden3d` and contours), e.g. 1000 × 1000.
pub const MAX_GRID_POINTS: usize = 1_000_000;

/// Checks the size `nu × nv` of a surface grid (the product never overflows here).
///
/// # Errors
/// [`Error::Invalid`] naming `what`, the size and the limit.
pub fn check_grid(what: &'static str, nu: usize, nv: usize) -> Result<()> {
    match nu.checked_mul(nv) {
        Some(n) if n <= MAX_GRID_POINTS => Ok(()),
        _ => Err(Error::invalid(
            what,
            format!("a {nu} × {nv} grid: the limit is {MAX_GRID_POINTS} points a grid"),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_over_the_limits_are_refused_with_the_limit() {
        assert!(check_grid("isosamples", 1000, 1000).is_ok());
        let e = check_grid("isosamples", 3000, 3000)
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "invalid isosamples: a 3000 × 3000 grid: the limit is 1000000 points a grid"
        );
        assert!(check_grid("isosamples", usize::MAX, 3).is_err());
    }
}
