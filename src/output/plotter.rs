//! The plotter's rules about the page: a fitted drawing's margin grows until it lies within the
//! plotter's range ([`plotter_page`]); a page that may not shrink must fit it
//! ([`check_fixed_page`]).

use super::OutputOptions;
use crate::backend::{Format, HpglOptions};
use crate::device::PlotterMap;
use crate::drawing::{Drawing, PageSetup};
use crate::error::{Error, Result};

/// For a plotter's format (HPGL), `setup` with the margin raised, if needed, until the fitted
/// drawing lies within the plotter's range, and a note saying so; `setup` itself for the other
/// formats. Every front end that fits a drawing to a page calls this for its page.
///
/// # Errors
/// [`Error::Invalid`] for an unknown device or paper, or a raised margin that leaves no room.
pub fn plotter_page(
    setup: PageSetup,
    format: Format,
    options: &OutputOptions,
) -> Result<(PageSetup, Option<String>)> {
    if format != Format::Hpgl {
        return Ok((setup, None));
    }
    margin_for_range(setup, &options.backend_options(format)?.hpgl)
}

/// For HPGL output of a drawing whose page is fixed (a drawing sheet, which no margin may
/// shrink): an error unless every line lies within the plotter's range, so that a frame is
/// never clipped; `what` names the drawing in the message. Nothing to check for other formats.
///
/// # Errors
/// [`Error::Invalid`] when the drawing does not fit, naming the device and its paper.
pub fn check_fixed_page(
    drawing: &Drawing,
    format: Format,
    options: &OutputOptions,
    what: &str,
) -> Result<()> {
    if format != Format::Hpgl {
        return Ok(());
    }
    let hpgl = options.backend_options(format)?.hpgl;
    let paper = hpgl.device.paper(hpgl.paper.as_deref())?;
    let (w, h) = (drawing.page.width, drawing.page.height);
    let map = PlotterMap::new(&hpgl.device, paper, w, h, hpgl.turns_page(paper, w, h));
    let Some((lo, hi)) = drawing.bounds() else {
        return Ok(());
    };
    if map.range.contains(map.apply(lo)) && map.range.contains(map.apply(hi)) {
        return Ok(());
    }
    Err(Error::invalid(
        "device",
        format!(
            "the {what} ({w} × {h} mm) does not fit the plotting range of {} {} paper; \
             choose larger paper (--paper) or another --device",
            hpgl.device.name, paper.name
        ),
    ))
}

/// The page setup for plotting with `hpgl`: the margin raised, if needed, until the fitted
/// drawing lies within the plotter's range, so that a plot is never clipped by default; with a
/// note saying so. Only a page that fits on the paper is brought within the range by its margin:
/// a larger page (A3 on A4 paper) is the user's choice, and is clipped with a warning.
///
/// # Errors
/// [`Error::Invalid`] for an unknown paper, or a raised margin that leaves no drawing area.
pub(super) fn margin_for_range(
    setup: PageSetup,
    hpgl: &HpglOptions,
) -> Result<(PageSetup, Option<String>)> {
    let paper = hpgl.device.paper(hpgl.paper.as_deref())?;
    let (w, h) = setup.dimensions();
    let rotate = hpgl.turns_page(paper, w, h);
    let (pw, ph) = if rotate { (h, w) } else { (w, h) };
    let fits = pw <= paper.width_mm + 1e-6 && ph <= paper.height_mm + 1e-6;
    let needed = PlotterMap::new(&hpgl.device, paper, w, h, rotate)
        .margin_to_fit(w, h)
        .filter(|_| fits);
    match needed.filter(|m| *m > setup.margin) {
        Some(m) => {
            let m = (m * 100.0).ceil() / 100.0;
            let raised = setup.with_margin(m);
            raised.validate()?;
            let note = format!(
                "margin raised to {m} mm to fit the {} {} range",
                hpgl.device.name, paper.name
            );
            Ok((raised, Some(note)))
        }
        None => Ok((setup, None)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drawing::PaperSize;

    #[test]
    fn the_margin_grows_to_the_plotting_range() {
        let hpgl = HpglOptions::default();
        let a4 = PageSetup::default()
            .with_size("A4".parse::<PaperSize>().unwrap())
            .with_margin(0.0);
        let (raised, note) = margin_for_range(a4, &hpgl).unwrap();
        assert!(raised.margin > 0.0, "{raised:?}");
        assert!(note.unwrap().starts_with("margin raised to"));
        let (kept, note) = margin_for_range(a4.with_margin(40.0), &hpgl).unwrap();
        assert_eq!(kept.margin, 40.0);
        assert!(note.is_none());
    }
}
