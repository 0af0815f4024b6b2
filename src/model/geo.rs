//! The seed's `.geo` object format (LISTADO 4 and 7).
//!
//! ```text
//! NP NE NV          header: number of points, number of faces (elements), a third count
//! x y z             NP lines, one point each
//! n i1 i2 … in      NE lines, one face each: vertex count, then n 1-based point indices
//! ```
//!
//! The third header count is read and ignored, as both listings do (LISTADO 4 calls it `DUMMY`,
//! LISTADO 7 overwrites it). Numbers may be separated by spaces, tabs or commas (BASIC's `INPUT`
//! accepts both). Blank lines and lines starting with `#` are skipped. Faces follow the seed's
//! convention: **clockwise seen from outside** ([`Winding::Clockwise`]).
//!
//! Every error names the file, the line and what was expected there. Counts are checked against
//! [`GeoLimits`] before anything is allocated for them.

use super::mesh::{Dropped, Faces, Mesh, Winding};
use crate::error::{Error, Location, Result};
use crate::geom::Point3;
use std::path::Path;

/// Limits on what a `.geo` file may ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GeoLimits {
    /// Most points accepted (default 10 million).
    pub max_points: usize,
    /// Most faces accepted (default 10 million).
    pub max_faces: usize,
    /// Most vertices in one face (default 65 536).
    pub max_face_vertices: usize,
    /// Drop degenerate faces instead of refusing the file (default false).
    pub skip_degenerate: bool,
}

impl Default for GeoLimits {
    fn default() -> Self {
        Self {
            max_points: 10_000_000,
            max_faces: 10_000_000,
            max_face_vertices: 65_536,
            skip_degenerate: false,
        }
    }
}

/// Reads a `.geo` file.
///
/// # Errors
/// [`Error::Io`] if the file cannot be read; [`Error::Parse`] naming the line for bad content,
/// including text that is not UTF-8.
pub fn read_geo(path: &Path, limits: &GeoLimits) -> Result<Mesh> {
    let bytes =
        crate::input_text::read_bytes(path, crate::model::LoadOptions::default().max_bytes)?;
    parse_geo(crate::input_text::text(&bytes, path)?, path, limits)
}

/// Parses `.geo` text; `source` names it in error messages.
///
/// # Errors
/// [`Error::Parse`] naming the line and what was expected.
pub fn parse_geo(text: &str, source: &Path, limits: &GeoLimits) -> Result<Mesh> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let at = |line: usize| Location::new(source, line);
    let last_line = || text.lines().count();

    let (hline, header) = lines.next().ok_or_else(|| {
        Error::parse(
            at(0),
            "the file is empty: expected a header 'points faces count'",
        )
    })?;
    let h: Vec<u64> = integers(header, hline, source, "the header 'points faces count'")
        .collect::<Result<_>>()?;
    if h.len() != 3 {
        return Err(Error::parse(
            at(hline),
            format!(
                "header: expected 3 counts (points, faces, vertices), found {}",
                h.len()
            ),
        ));
    }
    let (np, ne) = (h[0], h[1]);
    if np > limits.max_points as u64 {
        return Err(Error::parse(
            at(hline),
            format!(
                "header asks for {np} points; the limit is {}",
                limits.max_points
            ),
        ));
    }
    if ne > limits.max_faces as u64 {
        return Err(Error::parse(
            at(hline),
            format!(
                "header asks for {ne} faces; the limit is {}",
                limits.max_faces
            ),
        ));
    }
    let (np, ne) = (np as usize, ne as usize);
    // Never trust a count for allocation beyond what the text can hold.
    let mut vertices = Vec::with_capacity(np.min(text.len() / 6 + 1));
    for k in 0..np {
        let (line, content) = lines.next().ok_or_else(|| {
            Error::parse(
                at(last_line()),
                format!(
                    "unexpected end of file: expected point {} of {np} ('x y z')",
                    k + 1
                ),
            )
        })?;
        let mut xyz = [0.0; 3];
        let mut found = 0;
        for value in numbers(content, line, source) {
            if found < 3 {
                xyz[found] = value?;
            }
            found += 1;
        }
        if found != 3 {
            return Err(Error::parse(
                at(line),
                format!(
                    "point {}: expected 3 coordinates 'x y z', found {found} numbers",
                    k + 1
                ),
            ));
        }
        vertices.push(Point3::from_array(xyz));
    }
    let mut faces = Faces::with_capacity(ne.min(text.len() / 8 + 1), 0);
    let mut indices = Vec::new();
    for k in 0..ne {
        let (line, content) = lines.next().ok_or_else(|| {
            Error::parse(
                at(last_line()),
                format!(
                    "unexpected end of file: expected face {} of {ne} ('n i1 … in')",
                    k + 1
                ),
            )
        })?;
        if face(content, line, source, k, &vertices, limits, &mut indices)? {
            faces.push(&indices);
        }
    }
    if let Some((line, _)) = lines.next() {
        return Err(Error::parse(
            at(line),
            format!("expected the end of the file after {np} points and {ne} faces"),
        ));
    }
    let degenerate = ne - faces.len();
    Ok(
        Mesh::from_valid_parts(vertices, faces, Winding::Clockwise).with_dropped(Dropped {
            degenerate,
            ..Dropped::default()
        }),
    )
}

/// Reads face `k` (`n i1 … in`, 1-based) into `indices` (0-based), checking it.
fn face(
    content: &str,
    line: usize,
    source: &Path,
    k: usize,
    vertices: &[Point3],
    limits: &GeoLimits,
    indices: &mut Vec<u32>,
) -> Result<bool> {
    let at = || Location::new(source, line);
    let mut values = integers(content, line, source, "a face 'n i1 … in'");
    let n = values
        .next()
        .ok_or_else(|| Error::parse(at(), "expected a face 'n i1 … in'"))??;
    if n < 3 {
        return Err(Error::parse(
            at(),
            format!(
                "face {}: a face needs at least 3 vertices, the count is {n}",
                k + 1
            ),
        ));
    }
    if n > limits.max_face_vertices as u64 {
        return Err(Error::parse(
            at(),
            format!(
                "face {}: {n} vertices; the limit is {}",
                k + 1,
                limits.max_face_vertices
            ),
        ));
    }
    indices.clear();
    let mut found = 0u64;
    for i in values {
        let i = i?;
        found += 1;
        if found > n {
            continue; // counted below
        }
        if i == 0 || i as usize > vertices.len() {
            return Err(Error::parse(
                at(),
                format!(
                    "face {}: index {i} is out of range; expected 1 to {}",
                    k + 1,
                    vertices.len()
                ),
            ));
        }
        indices.push(i as u32 - 1);
    }
    if found != n {
        return Err(Error::parse(
            at(),
            format!(
                "face {}: the count says {n} vertices but {found} indices follow",
                k + 1,
            ),
        ));
    }
    if let Some(why) = crate::model::weld::degenerate(indices, vertices) {
        if limits.skip_degenerate {
            return Ok(false);
        }
        return Err(Error::parse(at(), format!("face {}: {why}", k + 1)));
    }
    Ok(true)
}

/// The tokens of a line, separated by white space or commas: a byte scan for ASCII lines, the
/// usual case; Unicode white space also separates in other lines.
fn tokens(content: &str) -> Tokens<'_> {
    if content.is_ascii() {
        Tokens::Ascii(content)
    } else {
        Tokens::Unicode(Box::new(
            content
                .split(|c: char| c.is_whitespace() || c == ',')
                .filter(|t| !t.is_empty()),
        ))
    }
}

/// The iterator of [`tokens`].
enum Tokens<'a> {
    /// What is left of an ASCII line.
    Ascii(&'a str),
    /// A line with other characters.
    Unicode(Box<dyn Iterator<Item = &'a str> + 'a>),
}

impl<'a> Iterator for Tokens<'a> {
    type Item = &'a str;

    fn next(&mut self) -> Option<&'a str> {
        match self {
            Tokens::Ascii(rest) => {
                let separator = |b: &u8| b.is_ascii_whitespace() || *b == b',';
                let bytes = rest.as_bytes();
                let start = bytes.iter().position(|b| !separator(b))?;
                let end = bytes[start..]
                    .iter()
                    .position(separator)
                    .map_or(bytes.len(), |n| start + n);
                // Separators are ASCII: the cuts fall on character boundaries.
                let token = &rest[start..end];
                *rest = &rest[end..];
                Some(token)
            }
            Tokens::Unicode(tokens) => tokens.next(),
        }
    }
}

fn numbers<'a>(
    content: &'a str,
    line: usize,
    source: &'a Path,
) -> impl Iterator<Item = Result<f64>> + 'a {
    tokens(content).map(move |t| {
        let value: f64 = t.parse().map_err(|_| {
            Error::parse(
                Location::new(source, line),
                format!(
                    "'{}' is not a number; expected 'x y z'",
                    crate::input_text::quote(t)
                ),
            )
        })?;
        if !value.is_finite() {
            return Err(Error::parse(
                Location::new(source, line),
                format!("'{}' is not a finite number", crate::input_text::quote(t)),
            ));
        }
        Ok(value)
    })
}

fn integers<'a>(
    content: &'a str,
    line: usize,
    source: &'a Path,
    expected: &'a str,
) -> impl Iterator<Item = Result<u64>> + 'a {
    tokens(content).map(move |t| {
        t.parse::<u64>().map_err(|_| {
            Error::parse(
                Location::new(source, line),
                format!(
                    "'{t_q}' is not a non-negative integer; expected {expected}",
                    t_q = crate::input_text::quote(t)
                ),
            )
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Mesh> {
        parse_geo(text, Path::new("t.geo"), &GeoLimits::default())
    }

    fn err(text: &str) -> String {
        parse(text).unwrap_err().to_string()
    }

    const TETRA: &str = "4 4 12\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 1 2 3\n3 1 4 2\n3 2 4 3\n3 3 4 1\n";

    #[test]
    fn tokens_split_at_white_space_and_commas() {
        fn all(t: &str) -> Vec<&str> {
            tokens(t).collect()
        }
        assert_eq!(all(" 1, 2\t3,,4 "), ["1", "2", "3", "4"]);
        assert_eq!(all(",, \t"), Vec::<&str>::new());
        // Another script's white space (no-break space) separates too, and a letter is kept.
        assert_eq!(all("1\u{a0}2 é,3"), ["1", "2", "é", "3"]);
    }

    #[test]
    fn reads_the_seed_format() {
        let m = parse(TETRA).unwrap();
        assert_eq!(m.vertices().len(), 4);
        assert_eq!(
            m.faces().to_nested(),
            vec![vec![0, 1, 2], vec![0, 3, 1], vec![1, 3, 2], vec![2, 3, 0]]
        );
        assert_eq!(m.edges().len(), 6);
        let commas = parse("3,1,0\n0,0,0\n1,0,0\n0,1,0\n3,1,2,3\n").unwrap();
        assert_eq!(commas.faces().len(), 1);
    }

    #[test]
    fn every_bad_case_names_its_line() {
        assert_eq!(
            err(""),
            "t.geo: the file is empty: expected a header 'points faces count'"
        );
        assert_eq!(
            err("4 4\n"),
            "t.geo:1: header: expected 3 counts (points, faces, vertices), found 2"
        );
        assert_eq!(
            err("1000000000000 1 0\n"),
            "t.geo:1: header asks for 1000000000000 points; the limit is 10000000"
        );
        assert_eq!(
            err("3 1 0\n0 0 0\n1 0\n0 1 0\n3 1 2 3\n"),
            "t.geo:3: point 2: expected 3 coordinates 'x y z', found 2 numbers"
        );
        assert_eq!(
            err("3 1 0\n0 0 0\n1 0 0 7\n0 1 0\n3 1 2 3\n"),
            "t.geo:3: point 2: expected 3 coordinates 'x y z', found 4 numbers"
        );
        assert_eq!(
            err("3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 1 2 3\n"),
            "t.geo:3: 'nan' is not a finite number"
        );
        assert_eq!(
            err("3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 1 2 3\n"),
            "t.geo:3: 'inf' is not a finite number"
        );
        assert_eq!(
            err("3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 1 2 3\n"),
            "t.geo:3: 'x' is not a number; expected 'x y z'"
        );
        assert_eq!(
            err("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 1 2 4\n"),
            "t.geo:5: face 1: index 4 is out of range; expected 1 to 3"
        );
        assert_eq!(
            err("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 2 3\n"),
            "t.geo:5: face 1: index 0 is out of range; expected 1 to 3"
        );
        assert_eq!(
            err("3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 1 2\n"),
            "t.geo:5: face 1: a face needs at least 3 vertices, the count is 2"
        );
        assert_eq!(
            err("3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 1 2 3\n"),
            "t.geo:5: face 1: the count says 4 vertices but 3 indices follow"
        );
        assert_eq!(
            err("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 1 2 3 1\n"),
            "t.geo:5: face 1: the count says 3 vertices but 4 indices follow"
        );
        assert_eq!(
            err("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 1 2 2\n"),
            "t.geo:5: face 1: fewer than 3 distinct vertices"
        );
        assert_eq!(
            err("3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 1 2 3\n"),
            "t.geo:5: face 1: degenerate, its vertices are collinear"
        );
        assert_eq!(
            err("3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 1 2 3\n"),
            "t.geo:5: unexpected end of file: expected face 2 of 2 ('n i1 … in')"
        );
        assert_eq!(
            err("4 1 0\n0 0 0\n1 0 0\n"),
            "t.geo:3: unexpected end of file: expected point 3 of 4 ('x y z')"
        );
        assert_eq!(
            err("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 1 2 3\n3 1 2 3\n"),
            "t.geo:6: expected the end of the file after 3 points and 1 faces"
        );
        assert_eq!(
            err("3 -1 0\n"),
            "t.geo:1: '-1' is not a non-negative integer; expected the header 'points faces count'"
        );
    }

    #[test]
    fn huge_counts_allocate_nothing() {
        // 10 million points asked for, three given: fails at the end of the text, quickly.
        let e = err("10000000 0 0\n0 0 0\n");
        assert!(e.contains("expected point 2 of 10000000"), "{e}");
    }

    #[test]
    fn non_utf8_is_reported_with_its_line() {
        let dir = std::env::temp_dir().join(format!("trazo-geo-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("bad.geo");
        std::fs::write(&path, b"3 1 0\n0 0 0\n1 \xff 0\n").unwrap();
        let e = read_geo(&path, &GeoLimits::default())
            .unwrap_err()
            .to_string();
        assert!(e.ends_with("bad.geo:3: the file is not UTF-8 text"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
