//! The one way trazo reads an input file: bounded in size, UTF-8 checked with the line number, a
//! byte-order mark stripped — and the one way an error message quotes what it found.
//!
//! Every file trazo opens (models, scenes, data tables, lighting and device profiles, drawings
//! given to `stats`) goes through [`read_bytes`] / [`read_text`], so an endless file (`/dev/zero`,
//! a symlink to it) or a huge one is refused after reading at most its limit plus one byte, never
//! grown in memory. [`text`] turns bytes into text the same way for every reader: a UTF-8 BOM is
//! dropped (an editor's BOM must not become part of the first token), and text that is not UTF-8
//! is refused naming the first bad line. [`quote`] cuts what a message quotes from the input to a
//! few dozen characters, so a one-token gigabyte file gives a one-line error.

use crate::error::{Error, Location, Result};
use std::io::Read;
use std::path::Path;

/// The size limit of side inputs — data tables (`splot --data`), lighting and device profiles,
/// drawings read by `stats`: 256 MiB.
pub const SIDE_FILE_LIMIT: u64 = 256 << 20;

/// The UTF-8 byte-order mark.
const BOM: &[u8] = b"\xEF\xBB\xBF";

/// Most characters of input that a message quotes.
pub const QUOTE_CHARS: usize = 60;

/// Reads a file, refusing it when larger than `max_bytes` (also for endless files such as
/// devices: at most `max_bytes + 1` bytes are read).
///
/// # Errors
/// [`Error::Io`], or [`Error::Parse`] for a file over the limit.
pub fn read_bytes(path: &Path, max_bytes: u64) -> Result<Vec<u8>> {
    let file = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
    let too_big = || {
        Error::parse(
            Location::new(path, 0),
            format!("the file is larger than the limit of {max_bytes} bytes"),
        )
    };
    let metadata = file.metadata().map_err(|e| Error::io(path, e))?;
    if metadata.is_dir() {
        return Err(Error::parse(
            Location::new(path, 0),
            "is a directory: expected a file",
        ));
    }
    if metadata.len() > max_bytes {
        return Err(too_big());
    }
    // A regular file is read into a buffer of its size (growing by doubling would ask for twice
    // the memory of a large file); a device or pipe (length 0) grows as it is read.
    let mut bytes =
        Vec::with_capacity(usize::try_from(metadata.len()).map_or(0, |n| n.saturating_add(1)));
    file.take(max_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| Error::io(path, e))?;
    if bytes.len() as u64 > max_bytes {
        return Err(too_big());
    }
    Ok(bytes)
}

/// Reads a text file: [`read_bytes`], then [`text`].
///
/// # Errors
/// As [`read_bytes`] and [`text`].
pub fn read_text(path: &Path, max_bytes: u64) -> Result<String> {
    let mut bytes = read_bytes(path, max_bytes)?;
    text(&bytes, path)?;
    let bom = if bytes.starts_with(BOM) { BOM.len() } else { 0 };
    bytes.drain(..bom);
    // Checked just above: the bytes after the BOM are UTF-8.
    String::from_utf8(bytes).map_err(|e| utf8_error(e.as_bytes(), e.utf8_error(), path))
}

/// The bytes without a leading UTF-8 byte-order mark.
pub fn strip_bom(bytes: &[u8]) -> &[u8] {
    bytes.strip_prefix(BOM).unwrap_or(bytes)
}

/// The text of `bytes` (a leading BOM dropped), or an error naming the first line of `source`
/// that is not UTF-8.
///
/// # Errors
/// [`Error::Parse`] for bytes that are not UTF-8.
pub fn text<'a>(bytes: &'a [u8], source: &Path) -> Result<&'a str> {
    let bytes = strip_bom(bytes);
    // A NUL byte is never text: a binary or sparse file (`truncate -s 1G`) is refused at its
    // first one, before a gigabyte of it is scanned as tokens.
    // (`contains` is a word-at-a-time scan; the position is looked for only when there is one.)
    if let Some(at) = bytes
        .contains(&0)
        .then(|| bytes.iter().position(|&b| b == 0))
        .flatten()
    {
        let line = 1 + bytes[..at].iter().filter(|&&b| b == b'\n').count();
        return Err(Error::parse(
            Location::new(source, line),
            "a NUL byte: expected text (is it a binary file?)",
        ));
    }
    std::str::from_utf8(bytes).map_err(|e| utf8_error(bytes, e, source))
}

fn utf8_error(bytes: &[u8], e: std::str::Utf8Error, source: &Path) -> Error {
    let line = 1 + bytes[..e.valid_up_to()]
        .iter()
        .filter(|&&b| b == b'\n')
        .count();
    Error::parse(Location::new(source, line), "the file is not UTF-8 text")
}

/// `found` as a message quotes it: at most [`QUOTE_CHARS`] characters, cut with an ellipsis.
pub fn quote(found: &str) -> String {
    match found.char_indices().nth(QUOTE_CHARS) {
        None => found.to_string(),
        Some((end, _)) => format!("{}…", &found[..end]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp(name: &str, bytes: &[u8]) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("trazo-input-text-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        path
    }

    #[test]
    fn a_bom_is_dropped_and_bad_utf8_names_its_line() {
        let path = Path::new("x.obj");
        assert_eq!(text(b"\xEF\xBB\xBFv 0 0 0\n", path).unwrap(), "v 0 0 0\n");
        assert_eq!(text(b"v 0 0 0\n", path).unwrap(), "v 0 0 0\n");
        let e = text(b"a\nb\n\xFF\n", path).unwrap_err().to_string();
        assert_eq!(e, "x.obj:3: the file is not UTF-8 text");
        let e = text(b"a\nb\0\n", path).unwrap_err().to_string();
        assert_eq!(
            e,
            "x.obj:2: a NUL byte: expected text (is it a binary file?)"
        );
        let file = temp("bom.txt", b"\xEF\xBB\xBF1 2\n");
        assert_eq!(read_text(&file, 100).unwrap(), "1 2\n");
    }

    #[test]
    fn endless_and_large_files_are_refused_at_the_limit() {
        let e = read_bytes(Path::new("/dev/zero"), 1000)
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "/dev/zero: the file is larger than the limit of 1000 bytes"
        );
        let file = temp("big.txt", &[b'x'; 101]);
        assert!(read_bytes(&file, 100).is_err());
        assert_eq!(read_bytes(&file, 101).unwrap().len(), 101);
        let dir = std::env::temp_dir();
        let e = read_bytes(&dir, 100).unwrap_err().to_string();
        assert!(e.ends_with("is a directory: expected a file"), "{e}");
    }

    #[test]
    fn quotes_are_cut_with_an_ellipsis() {
        assert_eq!(quote("abc"), "abc");
        let long = "é".repeat(1000);
        let q = quote(&long);
        assert_eq!(q.chars().count(), QUOTE_CHARS + 1);
        assert!(q.ends_with('…'));
        assert_eq!(quote(&"x".repeat(QUOTE_CHARS)), "x".repeat(QUOTE_CHARS));
    }
}
