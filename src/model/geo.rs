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
use rayon::prelude::*;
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
/// After the header, the text is cut into pieces of about 256 KiB at line ends and the
/// pieces are read in parallel (points first, then faces, which are checked against the
/// points); the first error in file order is reported, so the result and every message are the
/// same for any number of threads.
///
/// # Errors
/// [`Error::Parse`] naming the line and what was expected.
pub fn parse_geo(text: &str, source: &Path, limits: &GeoLimits) -> Result<Mesh> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let at = |line: usize| Location::new(source, line);
    let Some((hline, header, body, body_line)) = split_header(text) else {
        return Err(Error::parse(
            at(0),
            "the file is empty: expected a header 'points faces count'",
        ));
    };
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
    let chunks = chunks(body, body_line);
    let content: usize = chunks.iter().map(|c| c.content_lines).sum();
    let last_line = || body_line - 1 + chunks.iter().map(|c| c.lines).sum::<usize>();

    // Never trust a count for allocation beyond what the text can hold.
    let mut vertices = Vec::with_capacity(np.min(content));
    let points: Vec<Result<Vec<Point3>>> = chunks
        .par_iter()
        .map(|c| {
            c.content(0..np)
                .map(|(k, line, content)| point(content, line, source, k))
                .collect()
        })
        .collect();
    for part in points {
        vertices.extend(part?);
    }
    if vertices.len() < np {
        return Err(Error::parse(
            at(last_line()),
            format!(
                "unexpected end of file: expected point {} of {np} ('x y z')",
                vertices.len() + 1
            ),
        ));
    }

    let parts: Vec<Result<Faces>> = chunks
        .par_iter()
        .map(|c| {
            let mut faces = Faces::new();
            let mut indices = Vec::new();
            for (k, line, content) in c.content(np..np + ne) {
                if face(
                    content,
                    line,
                    source,
                    k - np,
                    &vertices,
                    limits,
                    &mut indices,
                )? {
                    faces.push(&indices);
                }
            }
            Ok(faces)
        })
        .collect();
    let parts: Vec<Faces> = parts.into_iter().collect::<Result<_>>()?;
    let indices: usize = parts.iter().map(|p| p.indices().len()).sum();
    if u32::try_from(indices).is_err() {
        return Err(Error::parse(
            at(last_line()),
            format!(
                "the faces have {indices} vertex indices in all; at most {} fit",
                u32::MAX
            ),
        ));
    }
    let mut faces = Faces::with_capacity(parts.iter().map(Faces::len).sum(), indices);
    for part in parts {
        faces.extend(&part);
    }
    let read = faces.len();
    let faces_given = content.saturating_sub(np).min(ne);
    if faces_given < ne {
        return Err(Error::parse(
            at(last_line()),
            format!(
                "unexpected end of file: expected face {} of {ne} ('n i1 … in')",
                faces_given + 1
            ),
        ));
    }
    if let Some((_, line, _)) = chunks
        .iter()
        .find_map(|c| c.content(np + ne..usize::MAX).next())
    {
        return Err(Error::parse(
            at(line),
            format!("expected the end of the file after {np} points and {ne} faces"),
        ));
    }
    let degenerate = ne - read;
    Ok(
        Mesh::from_valid_parts(vertices, faces, Winding::Clockwise).with_dropped(Dropped {
            degenerate,
            ..Dropped::default()
        }),
    )
}

/// Pieces of the text after the header are about this long (cut at line ends).
const CHUNK_BYTES: usize = 1 << 18;

/// The lines of a piece of text that hold data — not blank, not a `#` comment — trimmed and
/// numbered from the piece's first line. (Lines end at `\n`; a `\r` before it is white space
/// to the trim, as for `str::lines`.)
struct DataLines<'a> {
    rest: &'a str,
    next_line: usize,
}

impl<'a> DataLines<'a> {
    fn new(text: &'a str, first_line: usize) -> Self {
        Self {
            rest: text,
            next_line: first_line,
        }
    }

    /// The next line, whole, and its number.
    fn raw(&mut self) -> Option<(usize, &'a str)> {
        if self.rest.is_empty() {
            return None;
        }
        // A plain byte scan: data lines are short, and `str::find`'s setup costs more than
        // the scan.
        let (line, rest) = match self.rest.as_bytes().iter().position(|&b| b == b'\n') {
            Some(k) => (&self.rest[..k], &self.rest[k + 1..]),
            None => (self.rest, ""),
        };
        self.rest = rest;
        self.next_line += 1;
        Some((self.next_line - 1, line))
    }

    /// Passes over `n` data lines without trimming them.
    fn skip_data(&mut self, mut n: usize) {
        while n > 0 {
            match self.raw() {
                Some((_, line)) if holds_data(line) => n -= 1,
                Some(_) => {}
                None => return,
            }
        }
    }
}

impl<'a> Iterator for DataLines<'a> {
    type Item = (usize, &'a str);

    fn next(&mut self) -> Option<(usize, &'a str)> {
        loop {
            let (number, line) = self.raw()?;
            if holds_data(line) {
                return Some((number, line.trim()));
            }
        }
    }
}

/// Whether a line is neither blank nor a `#` comment.
fn holds_data(line: &str) -> bool {
    let start = line.trim_start();
    !start.is_empty() && !start.starts_with('#')
}

/// The header's line number and content, the text after it and the number of its first line;
/// `None` when the text holds no data line.
fn split_header(text: &str) -> Option<(usize, &str, &str, usize)> {
    let mut rest = text;
    let mut line = 1;
    while !rest.is_empty() {
        let end = rest.find('\n').map_or(rest.len(), |k| k + 1);
        let (this, after) = rest.split_at(end);
        if let Some((_, content)) = DataLines::new(this, line).next() {
            return Some((line, content, after, line + 1));
        }
        rest = after;
        line += 1;
    }
    None
}

/// A piece of the text after the header, cut at a line end.
struct Chunk<'a> {
    text: &'a str,
    /// The number of its first line in the file.
    first_line: usize,
    /// How many data lines come before it (after the header).
    first_content: usize,
    /// Its lines, and its data lines.
    lines: usize,
    content_lines: usize,
}

impl<'a> Chunk<'a> {
    /// Its data lines whose index (counted over the whole text after the header) is in
    /// `range`: (index, line number, content).
    fn content(
        &self,
        range: std::ops::Range<usize>,
    ) -> impl Iterator<Item = (usize, usize, &'a str)> + '_ {
        let first = self.first_content;
        // A range wholly outside this piece reads none of its lines.
        let outside = range.start >= first + self.content_lines || range.end <= first;
        let text = if outside { "" } else { self.text };
        let mut lines = DataLines::new(text, self.first_line);
        lines.skip_data(range.start.saturating_sub(first));
        let take = range.end.saturating_sub(first.max(range.start));
        lines
            .take(take)
            .enumerate()
            .map(move |(k, (line, content))| (first.max(range.start) + k, line, content))
    }
}

/// `text` cut into pieces of about [`CHUNK_BYTES`] at line ends, with their line counts (made
/// in parallel) summed into where each piece starts.
fn chunks(text: &str, first_line: usize) -> Vec<Chunk<'_>> {
    let mut pieces = Vec::new();
    let mut start = 0;
    while start < text.len() {
        let cut = (start + CHUNK_BYTES).min(text.len());
        let end = text.as_bytes()[cut..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(text.len(), |k| cut + k + 1);
        // A cut just after '\n' (ASCII) is a character boundary.
        pieces.push(&text[start..end]);
        start = end;
    }
    let counts: Vec<(usize, usize)> = pieces
        .par_iter()
        .map(|p| {
            let mut lines = DataLines::new(p, 0);
            let mut data = 0;
            while let Some((_, line)) = lines.raw() {
                data += usize::from(holds_data(line));
            }
            (lines.next_line, data)
        })
        .collect();
    let (mut line, mut content) = (first_line, 0);
    pieces
        .into_iter()
        .zip(counts)
        .map(|(text, (lines, content_lines))| {
            let chunk = Chunk {
                text,
                first_line: line,
                first_content: content,
                lines,
                content_lines,
            };
            line += lines;
            content += content_lines;
            chunk
        })
        .collect()
}

/// The value of a token of at most 19 decimal digits (the indices of every face), without the
/// general parser; `None` for anything else (`+7`, long or bad tokens), which `str::parse`
/// then judges.
fn decimal_digits(token: &str) -> Option<u64> {
    let bytes = token.as_bytes();
    if bytes.is_empty() || bytes.len() > 19 {
        return None;
    }
    bytes.iter().try_fold(0u64, |n, &b| {
        b.is_ascii_digit().then(|| n * 10 + u64::from(b - b'0'))
    })
}

/// Reads point `k` (0-based) from its line.
fn point(content: &str, line: usize, source: &Path, k: usize) -> Result<Point3> {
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
            Location::new(source, line),
            format!(
                "point {}: expected 3 coordinates 'x y z', found {found} numbers",
                k + 1
            ),
        ));
    }
    Ok(Point3::from_array(xyz))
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
                let bytes = rest.as_bytes();
                let separator = |b: u8| b.is_ascii_whitespace() || b == b',';
                let mut start = 0;
                while start < bytes.len() && separator(bytes[start]) {
                    start += 1;
                }
                if start == bytes.len() {
                    return None;
                }
                let mut end = start + 1;
                while end < bytes.len() && !separator(bytes[end]) {
                    end += 1;
                }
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
        decimal_digits(t)
            .map(Ok)
            .unwrap_or_else(|| t.parse::<u64>())
            .map_err(|_| {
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

    /// A strip of `n` quads as triangles, with comments and blank lines between, long enough to
    /// be cut into several pieces.
    fn long_strip(n: usize) -> String {
        let mut t = format!("# a strip\n\n{} {} 0\n", 2 * (n + 1), 2 * n);
        for i in 0..=n {
            t += &format!("{i} 0 0\n{i} 1 0\n");
            if i % 1000 == 0 {
                t += "# a comment\n\n";
            }
        }
        for i in 0..n {
            let (a, b, c, d) = (2 * i + 1, 2 * i + 2, 2 * i + 4, 2 * i + 3);
            t += &format!("3 {a} {c} {b}\n3 {a} {d} {c}\n");
        }
        t
    }

    /// The 1-based number of the line of `text` that starts with `prefix`.
    fn line_of(text: &str, prefix: &str) -> usize {
        text.lines().position(|l| l.starts_with(prefix)).unwrap() + 1
    }

    #[test]
    fn pieces_read_in_parallel_give_the_serial_answer() {
        let text = long_strip(60_000);
        assert!(text.len() > 4 * CHUNK_BYTES, "several pieces");
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let serial = one.install(|| parse(&text)).unwrap();
        let parallel = parse(&text).unwrap();
        assert_eq!(serial.vertices(), parallel.vertices());
        assert_eq!(serial.faces(), parallel.faces());
        assert_eq!(parallel.faces().len(), 120_000);
        assert_eq!(
            parallel.vertices()[119_999],
            Point3::new(59_999.0, 1.0, 0.0)
        );
        assert_eq!(
            parallel.faces().get(119_999),
            Some(&[119_998, 120_000, 120_001][..])
        );

        // Errors in two late pieces: the first in file order is reported, for any thread count.
        let bad = text
            .replacen("50000 1 0\n", "50000 x 0\n", 1)
            .replacen("3 99991 ", "3 0 ", 1);
        let expected = format!(
            "t.geo:{}: 'x' is not a number; expected 'x y z'",
            line_of(&bad, "50000 x 0")
        );
        assert_eq!(err(&bad), expected);
        assert_eq!(one.install(|| err(&bad)), expected);
        let bad_face = text.replacen("3 99991 ", "3 0 ", 1);
        assert_eq!(
            err(&bad_face),
            format!(
                "t.geo:{}: face {}: index 0 is out of range; expected 1 to 120002",
                line_of(&bad_face, "3 0 99994 "),
                2 * 49_995 + 1
            )
        );
        let extra = format!("{text}\n# end\n3 1 2 3\n");
        assert_eq!(
            err(&extra),
            format!(
                "t.geo:{}: expected the end of the file after 120002 points and 120000 faces",
                extra.lines().count()
            )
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
