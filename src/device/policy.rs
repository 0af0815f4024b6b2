//! Plotter policy shared by the CLI, scene files and library users, so that they all get the same
//! HPGL: which device a `--device` spec names, how far the page margin must grow for a drawing to
//! stay within the plotter's range, and which of the device's pens plots a layer.

use super::{builtin, find, load_profiles, DeviceProfile, PlotterMap};
use crate::backend::HpglOptions;
use crate::drawing::PageSetup;
use crate::error::{Error, Result};
use std::path::Path;

/// The device a spec names: a built-in profile (`hp7475a`) or `NAME@FILE.json` (a profile from a
/// user's JSON list).
///
/// # Errors
/// [`Error::Invalid`] for an unknown name; the errors of [`load_profiles`] for the file.
pub fn resolve(spec: &str) -> Result<DeviceProfile> {
    match spec.split_once('@') {
        Some((name, file)) => find(&load_profiles(Path::new(file))?, name),
        None => builtin(spec),
    }
}

/// The page setup for plotting with `hpgl`: the margin raised, if needed, until the fitted
/// drawing lies within the plotter's range, so that a plot is never clipped by default; with a
/// note saying so. Only a page that fits on the paper is brought within the range by its margin:
/// a larger page (A3 on A4 paper) is the user's choice, and is clipped with a warning.
///
/// # Errors
/// [`Error::Invalid`] for an unknown paper, or a raised margin that leaves no drawing area.
pub fn plotter_page(setup: PageSetup, hpgl: &HpglOptions) -> Result<(PageSetup, Option<String>)> {
    let paper = hpgl.device.paper(hpgl.paper.as_deref())?;
    let (w, h) = setup.dimensions();
    let rotate = hpgl
        .rotate
        .unwrap_or_else(|| PlotterMap::auto_rotate(paper, w, h));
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

/// The pen of `device` that plots a layer asking for pen `wanted`: the same pen when the device
/// has it, otherwise the pens are cycled (pen 7 on a 6-pen plotter is pen 1), with a note.
///
/// # Errors
/// [`Error::Invalid`] for pen 0 (no pen).
pub fn pen_on_device(
    layer: &str,
    wanted: u32,
    device: &DeviceProfile,
) -> Result<(u32, Option<String>)> {
    if wanted == 0 {
        return Err(Error::invalid(
            "pen",
            format!(
                "layer '{layer}': pen 0; expected 1 to {} on {}",
                device.pens, device.name
            ),
        ));
    }
    if wanted <= device.pens {
        return Ok((wanted, None));
    }
    let pen = (wanted - 1) % device.pens + 1;
    let note = format!(
        "layer '{layer}': pen {wanted} plotted with pen {pen} ({} has pens 1 to {})",
        device.name, device.pens
    );
    Ok((pen, Some(note)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drawing::PaperSize;

    #[test]
    fn specs_name_builtin_or_file_profiles() {
        assert_eq!(resolve("hp7475a").unwrap().name, "hp7475a");
        assert!(resolve("nope").is_err());
        let e = resolve("d@/no/such/file.json").unwrap_err().to_string();
        assert!(e.starts_with("/no/such/file.json"), "{e}");
    }

    #[test]
    fn pens_the_device_lacks_are_cycled_with_a_note() {
        let dev = builtin("hp7475a").unwrap();
        assert_eq!(pen_on_device("a", 3, &dev).unwrap(), (3, None));
        let (pen, note) = pen_on_device("contour 7", 7, &dev).unwrap();
        assert_eq!(pen, 1);
        assert_eq!(
            note.unwrap(),
            "layer 'contour 7': pen 7 plotted with pen 1 (hp7475a has pens 1 to 6)"
        );
        assert_eq!(pen_on_device("b", 12, &dev).unwrap().0, 6);
        assert!(pen_on_device("c", 0, &dev).is_err());
    }

    #[test]
    fn the_margin_grows_to_the_plotting_range() {
        let hpgl = HpglOptions::default();
        let a4 = PageSetup::default()
            .with_size("A4".parse::<PaperSize>().unwrap())
            .with_margin(0.0);
        let (raised, note) = plotter_page(a4, &hpgl).unwrap();
        assert!(raised.margin > 0.0, "{raised:?}");
        assert!(note.unwrap().starts_with("margin raised to"));
        let (kept, note) = plotter_page(a4.with_margin(40.0), &hpgl).unwrap();
        assert_eq!(kept.margin, 40.0);
        assert!(note.is_none());
    }
}
