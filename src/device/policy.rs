//! Plotter policy shared by the CLI, scene files and library users, so that they all get the same
//! HPGL: which device a `--device` spec names and which of the device's pens plots a layer (how
//! far a page's margin must grow for the plotter's range is [`crate::output`]'s rule).

use super::{builtin, find, load_profiles, DeviceProfile};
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
}
