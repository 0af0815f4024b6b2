//! Reader for James Hurt's `.jhf` Hershey font format.
//!
//! Each glyph is one record: a 5-column glyph number, a 3-column vertex count, then that many
//! coordinate pairs written as two characters each, offset from `'R'` (so `'R'` is 0, `'F'` is −12,
//! `'['` is 9). The first pair holds the left and right bearing; the pair `" R"` lifts the pen and
//! counts as a vertex. Coordinates are y-down. Records may wrap onto following lines (files from
//! some sources break them at 72 columns); a continuation line holds pair characters only.

use crate::error::{Error, Location, Result};

/// One glyph as stored in the file: font units, y down.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct RawGlyph {
    /// The number in the first five columns (often a dummy such as 12345).
    pub number: u32,
    /// Left bearing (x where the glyph's advance starts).
    pub left: i32,
    /// Right bearing (x where the advance ends).
    pub right: i32,
    /// Pen-down strokes.
    pub strokes: Vec<Vec<(i32, i32)>>,
}

/// Parses a whole `.jhf` text; `source` names it in errors.
pub(crate) fn parse(text: &str, source: &str) -> Result<Vec<RawGlyph>> {
    let lines: Vec<&str> = text.split('\n').map(|l| l.trim_end_matches('\r')).collect();
    let mut glyphs = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i];
        let start = i + 1;
        i += 1;
        if line.trim().is_empty() {
            continue;
        }
        let err = |msg: String| Error::parse(Location::new(source, start), msg);
        if !line.is_ascii() {
            return Err(err("non-ASCII character in a glyph record".into()));
        }
        if line.len() < 8 {
            return Err(err(format!(
                "'{line}': expected a 5-column glyph number and a 3-column vertex count"
            )));
        }
        let number: u32 = line[..5]
            .trim()
            .parse()
            .map_err(|_| err(format!("'{}': expected a glyph number", &line[..5])))?;
        let count: usize = line[5..8]
            .trim()
            .parse()
            .map_err(|_| err(format!("'{}': expected a vertex count", &line[5..8])))?;
        if count == 0 {
            return Err(err(
                "vertex count 0: expected at least the bearing pair".into()
            ));
        }
        let mut data = line[8..].to_string();
        while data.len() < 2 * count && i < lines.len() && !lines[i].trim().is_empty() {
            if !lines[i].is_ascii() {
                return Err(Error::parse(
                    Location::new(source, i + 1),
                    "non-ASCII character in a glyph record",
                ));
            }
            data.push_str(lines[i]);
            i += 1;
        }
        if data.len() < 2 * count {
            return Err(err(format!(
                "glyph {number}: {count} vertices announced, {} characters of coordinates found",
                data.len()
            )));
        }
        if !data[2 * count..].trim().is_empty() {
            return Err(err(format!(
                "glyph {number}: more coordinates than the {count} vertices announced"
            )));
        }
        glyphs.push(decode(number, &data.as_bytes()[..2 * count]).map_err(err)?);
    }
    Ok(glyphs)
}

fn decode(number: u32, pairs: &[u8]) -> std::result::Result<RawGlyph, String> {
    let coord = |c: u8| -> std::result::Result<i32, String> {
        if c.is_ascii_graphic() {
            Ok(i32::from(c) - i32::from(b'R'))
        } else {
            Err(format!(
                "glyph {number}: '{}' is not a coordinate character",
                c as char
            ))
        }
    };
    let left = coord(pairs[0])?;
    let right = coord(pairs[1])?;
    let mut strokes: Vec<Vec<(i32, i32)>> = Vec::new();
    let mut current = Vec::new();
    for pair in pairs[2..].chunks_exact(2) {
        if pair == b" R" {
            if !current.is_empty() {
                strokes.push(std::mem::take(&mut current));
            }
        } else {
            current.push((coord(pair[0])?, coord(pair[1])?));
        }
    }
    if !current.is_empty() {
        strokes.push(current);
    }
    Ok(RawGlyph {
        number,
        left,
        right,
        strokes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_exclamation_mark() {
        // '!' of Roman Simplex: 9 vertices = bearing + 2 + pen-up + 5.
        let g = parse("12345  9MWRFRT RRYQZR[SZRY\n", "t").unwrap();
        assert_eq!(g.len(), 1);
        assert_eq!((g[0].left, g[0].right), (-5, 5));
        assert_eq!(g[0].strokes.len(), 2);
        assert_eq!(g[0].strokes[0], vec![(0, -12), (0, 2)]);
        assert_eq!(g[0].strokes[1].len(), 5);
        assert_eq!(g[0].strokes[1][2], (0, 9));
    }

    #[test]
    fn joins_wrapped_records_and_keeps_trailing_pen_up() {
        // The record wraps right after a pen-up marker's space.
        let wrapped = "  501  9MWRFRT\n RRYQZR[SZRY\n   32  1JZ\n";
        let g = parse(wrapped, "t").unwrap();
        assert_eq!(g.len(), 2);
        assert_eq!(g[0].number, 501);
        assert_eq!(g[0].strokes.len(), 2);
        assert_eq!(g[1].strokes.len(), 0);
        assert_eq!((g[1].left, g[1].right), (-8, 8));
    }

    #[test]
    fn reports_bad_records_with_line_numbers() {
        let e = parse("12345  1JZ\n12345  5MW\n", "f.jhf")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("f.jhf:2:"), "{e}");
        assert!(parse("1234", "t").is_err());
        assert!(parse("12345 x1JZ", "t").is_err());
        assert!(parse("12345  1JZRR", "t").is_err());
        assert!(parse("12345  2JZ\u{7f}R", "t").is_err());
        assert!(parse("12345  2JZé", "t").is_err());
    }
}
