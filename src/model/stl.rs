//! STL, ASCII and binary: reader and writers.
//!
//! STL stores independent triangles; the reader welds their corners ([`super::weld`]) so that
//! neighbouring triangles share vertices. Triangles are **counter-clockwise seen from outside**
//! ([`Winding::CounterClockwise`]), as the format specifies; the stored facet normals are
//! ignored (they are often wrong or zero) and recomputed from the winding.
//!
//! Which kind a file is: a file whose size is exactly `84 + 50 × count` (the count read at byte
//! 80) is binary, even when its header starts with `solid` (many exporters write that); other
//! files starting with `solid` are ASCII; everything else is binary, and a size that does not
//! match its triangle count is an error naming both sizes. Binary errors give a byte offset,
//! ASCII errors a line. This is trazo's own reader: `stl_io` does not report where a file is
//! wrong, and trusts the triangle count for allocation.

use super::identity::ExactIndex;
use super::mesh::{Dropped, Faces, Mesh, Winding};
use super::options::LoadOptions;
use super::weld::{degenerate, weld};
use crate::error::{Error, Location, Result};
use crate::geom::Point3;
use rayon::prelude::*;
use std::io::Write;
use std::path::Path;

/// Parses STL bytes; `source` names them in messages. Returns `(solid name, mesh)` for every
/// solid (one for binary files; ASCII files may hold several).
///
/// # Errors
/// [`Error::Parse`] naming the line (ASCII) or byte offset (binary) and what was expected.
pub fn parse_stl(
    bytes: &[u8],
    source: &Path,
    options: &LoadOptions,
) -> Result<Vec<(String, Mesh)>> {
    let at = |line| Location::new(source, line);
    if bytes.is_empty() {
        return Err(Error::parse(
            at(0),
            "the file is empty: expected an ASCII STL ('solid name') or a binary STL (80-byte header and a triangle count)",
        ));
    }
    let binary_size = (bytes.len() >= 84).then(|| {
        let count = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]);
        (count, 84 + 50 * count as u64)
    });
    if let Some((count, size)) = binary_size {
        if size == bytes.len() as u64 {
            return Ok(vec![(
                String::new(),
                binary(bytes, count, source, options)?,
            )]);
        }
    }
    // An ASCII STL (an editor's byte-order mark dropped).
    let text = crate::input_text::strip_bom(bytes);
    let trimmed = text.trim_ascii_start();
    if trimmed.len() >= 5 && trimmed[..5].eq_ignore_ascii_case(b"solid") {
        return ascii(text, source, options);
    }
    match binary_size {
        None => Err(Error::parse(
            at(0),
            format!(
                "binary STL: expected at least 84 bytes (80-byte header and triangle count), found {}",
                bytes.len()
            ),
        )),
        Some((count, size)) => Err(Error::parse(
            at(0),
            format!(
                "binary STL: the header says {count} triangles, which take {size} bytes, but the file has {} bytes",
                bytes.len()
            ),
        )),
    }
}

fn binary(bytes: &[u8], count: u32, source: &Path, options: &LoadOptions) -> Result<Mesh> {
    let at = || Location::new(source, 0);
    let n = count as usize;
    if n > options.max_faces || n.saturating_mul(3) > options.max_vertices {
        return Err(Error::parse(
            at(),
            format!(
                "binary STL: {count} triangles; the limits are {} faces and {} vertices",
                options.max_faces, options.max_vertices
            ),
        ));
    }
    let tolerance = options.weld_tolerance;
    if !(tolerance > 0.0 && tolerance.is_finite()) {
        return binary_exact(bytes, n, source, options);
    }
    let mut vertices = Vec::with_capacity(3 * n);
    let mut faces = Vec::with_capacity(n);
    let mut skipped = 0;
    for t in 0..n {
        let base = 84 + 50 * t;
        let corner = corners(bytes, t, source)?;
        let first = vertices.len() as u32;
        vertices.extend_from_slice(&corner);
        let face = vec![first, first + 1, first + 2];
        if let Some(why) = degenerate(&face, &vertices) {
            if options.skip_degenerate {
                vertices.truncate(first as usize);
                skipped += 1;
                continue;
            }
            return Err(Error::parse(
                at(),
                format!("binary STL: triangle {} (byte offset {base}): {why}", t + 1),
            ));
        }
        faces.push(face);
    }
    finish(vertices, faces, skipped, source, options)
}

/// The corners of triangle `t` (counted from 0) of a binary STL whose size has been checked,
/// as stored.
fn stored_corners(bytes: &[u8], t: usize) -> [[f32; 3]; 3] {
    let first = 84 + 50 * t + 12;
    let record: &[u8; 36] = bytes[first..first + 36].try_into().expect("36 bytes");
    let number =
        |o: usize| f32::from_le_bytes([record[o], record[o + 1], record[o + 2], record[o + 3]]);
    std::array::from_fn(|k| std::array::from_fn(|i| number(12 * k + 4 * i)))
}

/// The corners of triangle `t` (counted from 0) of a binary STL whose size has been checked.
///
/// # Errors
/// [`Error::Parse`] naming the triangle and byte offset of a corner that is not finite.
fn corners(bytes: &[u8], t: usize, source: &Path) -> Result<[Point3; 3]> {
    let corner = stored_corners(bytes, t).map(|c| Point3::from(c.map(f64::from)));
    if let Some(k) = corner.iter().position(|c| !c.is_finite()) {
        let off = 84 + 50 * t + 12 + 12 * k;
        return Err(Error::parse(
            Location::new(source, 0),
            format!(
                "binary STL: triangle {} (byte offset {off}): vertex {} is not finite; expected three finite numbers",
                t + 1,
                k + 1
            ),
        ));
    }
    Ok(corner)
}

/// Triangles whose corners [`binary_exact`] numbers together.
const BLOCK: usize = 64;

/// Triangles [`binary_exact`] judges while it welds the ones before.
const STRETCH: usize = 16 * 1024;

/// [`binary`] under the exact weld (a tolerance of 0, the default), welded as it is read.
///
/// Each corner is numbered by an [`ExactIndex`] as it comes, which gives the very mesh that
/// [`finish`] makes of the list of every corner (survivors in order of first appearance, each
/// as first met) without that list — three times the vertices of the mesh, 94 MB for a
/// 1.3M-triangle file — its sort, or a vector per face. No face collapses: a triangle with two
/// corners at the same position is degenerate, refused or skipped before it is welded.
///
/// The weld is one thread's work, in order; which triangles are whole (finite, not degenerate)
/// is judged in parallel, a stretch of triangles ahead of the weld, so that judging costs no
/// time of its own when a second processor is free.
fn binary_exact(bytes: &[u8], n: usize, source: &Path, options: &LoadOptions) -> Result<Mesh> {
    // A closed triangle mesh has about half as many vertices as triangles.
    let mut weld = StlWeld {
        index: ExactIndex::with_capacity(n / 2 + 3),
        faces: Faces::with_capacity(n, 3 * n),
        skipped: 0,
        block: Vec::with_capacity(3 * BLOCK),
        numbers: Vec::with_capacity(3 * BLOCK),
    };
    let judge = |from: usize| -> Vec<bool> {
        (from..n.min(from + STRETCH))
            .into_par_iter()
            .map(|t| corners(bytes, t, source).is_ok_and(|c| degenerate(&[0, 1, 2], &c).is_none()))
            .collect()
    };
    let mut whole = judge(0);
    for from in (0..n).step_by(STRETCH) {
        let ahead = from + STRETCH;
        let (next, welded) = rayon::join(
            || if ahead < n { judge(ahead) } else { Vec::new() },
            || weld.stretch(bytes, from, &whole, source, options),
        );
        welded?;
        whole = next;
    }
    let dropped = Dropped {
        collapsed: 0,
        degenerate: weld.skipped,
        lines: 0,
    };
    Ok(Mesh::from_valid_parts(
        weld.index.into_vertices(),
        weld.faces,
        Winding::CounterClockwise,
    )
    .with_distinct_vertices()
    .with_dropped(dropped))
}

/// The state of [`binary_exact`]'s weld.
struct StlWeld {
    index: ExactIndex,
    faces: Faces,
    /// Degenerate triangles left out (`--skip-degenerate`).
    skipped: usize,
    /// The corners of a block of triangles and their numbers (`ExactIndex::index_all`).
    block: Vec<[f32; 3]>,
    numbers: Vec<u32>,
}

impl StlWeld {
    /// Welds the triangles from `from` on, `whole[i]` telling whether triangle `from + i` is
    /// whole; the first one that is not is refused (its error) or, degenerate under
    /// `--skip-degenerate`, left out.
    fn stretch(
        &mut self,
        bytes: &[u8],
        from: usize,
        whole: &[bool],
        source: &Path,
        options: &LoadOptions,
    ) -> Result<()> {
        for (b, judged) in whole.chunks(BLOCK).enumerate() {
            self.block.clear();
            for (i, &whole) in judged.iter().enumerate() {
                let t = from + b * BLOCK + i;
                if !whole {
                    // The error of a corner that is not finite, or the triangle is degenerate.
                    let corner = corners(bytes, t, source)?;
                    if let Some(why) = degenerate(&[0, 1, 2], &corner) {
                        if options.skip_degenerate {
                            self.skipped += 1;
                            continue;
                        }
                        let base = 84 + 50 * t;
                        return Err(Error::parse(
                            Location::new(source, 0),
                            format!("binary STL: triangle {} (byte offset {base}): {why}", t + 1),
                        ));
                    }
                }
                self.block.extend(stored_corners(bytes, t));
            }
            self.index.index_all(&self.block, &mut self.numbers);
            self.numbers
                .chunks_exact(3)
                .for_each(|face| self.faces.push(face));
        }
        Ok(())
    }
}

/// The mesh of a solid's triangles, welded; `skipped` degenerate triangles were left out.
fn finish(
    vertices: Vec<Point3>,
    faces: Vec<Vec<u32>>,
    skipped: usize,
    source: &Path,
    options: &LoadOptions,
) -> Result<Mesh> {
    let w = weld(
        &vertices,
        faces.iter().map(Vec::as_slice),
        options.weld_tolerance,
    );
    let dropped = Dropped {
        collapsed: w.collapsed,
        degenerate: skipped,
        lines: 0,
    };
    Ok(Mesh::new(w.vertices, w.faces, Winding::CounterClockwise)
        .map_err(|e| Error::parse(Location::new(source, 0), format!("after welding: {e}")))?
        .with_dropped(dropped))
}

/// ASCII grammar, one keyword group per line (as every exporter writes it):
/// `solid [name]`, then per facet `facet normal nx ny nz`, `outer loop`, three `vertex x y z`,
/// `endloop`, `endfacet`, and `endsolid [name]`.
fn ascii(bytes: &[u8], source: &Path, options: &LoadOptions) -> Result<Vec<(String, Mesh)>> {
    let at = |line| Location::new(source, line);
    let mut solids = Vec::new();
    let mut state = State::Outside;
    let mut name = String::new();
    let mut vertices: Vec<Point3> = Vec::new();
    let mut faces: Vec<Vec<u32>> = Vec::new();
    let mut skipped = 0;
    let mut corners: Vec<Point3> = Vec::with_capacity(3);
    let mut facet_line = 0;
    let mut last = 0;
    for (i, raw) in bytes.split(|&b| b == b'\n').enumerate() {
        let line = i + 1;
        let text = std::str::from_utf8(raw)
            .map_err(|_| Error::parse(at(line), "the file is not UTF-8 text"))?;
        let mut words = text.split_whitespace();
        let Some(word) = words.next() else { continue };
        last = line;
        let word = word.to_ascii_lowercase();
        let expect = |what: &str| {
            Error::parse(
                at(line),
                format!(
                    "expected {what}, found '{}'",
                    crate::input_text::quote(text.trim())
                ),
            )
        };
        state = match (state, word.as_str()) {
            (State::Outside, "solid") => {
                name = words.collect::<Vec<_>>().join(" ");
                State::Solid
            }
            (State::Outside, _) => return Err(expect("'solid name'")),
            (State::Solid, "facet") => {
                if words.next().map(str::to_ascii_lowercase).as_deref() != Some("normal") {
                    return Err(expect("'facet normal nx ny nz'"));
                }
                facet_line = line;
                State::Facet
            }
            (State::Solid, "endsolid") => {
                let mesh = finish(
                    std::mem::take(&mut vertices),
                    std::mem::take(&mut faces),
                    std::mem::take(&mut skipped),
                    source,
                    options,
                )?;
                solids.push((std::mem::take(&mut name), mesh));
                State::Outside
            }
            (State::Solid, _) => return Err(expect("'facet normal nx ny nz' or 'endsolid'")),
            (State::Facet, "outer") => {
                if words.next().map(str::to_ascii_lowercase).as_deref() != Some("loop") {
                    return Err(expect("'outer loop'"));
                }
                corners.clear();
                State::Loop
            }
            (State::Facet, _) => return Err(expect("'outer loop'")),
            (State::Loop, "vertex") => {
                if corners.len() == 3 {
                    return Err(expect("'endloop' after three vertices"));
                }
                corners.push(point(words, line, source)?);
                State::Loop
            }
            (State::Loop, "endloop") => {
                if corners.len() != 3 {
                    return Err(Error::parse(
                        at(line),
                        format!("expected 3 vertices in the loop, found {}", corners.len()),
                    ));
                }
                State::EndLoop
            }
            (State::Loop, _) => return Err(expect("'vertex x y z' or 'endloop'")),
            (State::EndLoop, "endfacet") => {
                if faces.len() >= options.max_faces || vertices.len() + 3 > options.max_vertices {
                    return Err(Error::parse(
                        at(facet_line),
                        format!(
                            "too many triangles; the limits are {} faces and {} vertices",
                            options.max_faces, options.max_vertices
                        ),
                    ));
                }
                let first = vertices.len() as u32;
                vertices.extend_from_slice(&corners);
                let face = vec![first, first + 1, first + 2];
                match degenerate(&face, &vertices) {
                    Some(_) if options.skip_degenerate => {
                        vertices.truncate(first as usize);
                        skipped += 1;
                    }
                    Some(why) => return Err(Error::parse(at(facet_line), format!("facet: {why}"))),
                    None => faces.push(face),
                }
                State::Solid
            }
            (State::EndLoop, _) => return Err(expect("'endfacet'")),
        };
    }
    if state != State::Outside {
        return Err(Error::parse(
            at(last),
            format!("unexpected end of file: expected {}", state.expected()),
        ));
    }
    Ok(solids)
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum State {
    Outside,
    Solid,
    Facet,
    Loop,
    EndLoop,
}

impl State {
    fn expected(self) -> &'static str {
        match self {
            State::Outside => "'solid name'",
            State::Solid => "'facet normal' or 'endsolid'",
            State::Facet => "'outer loop'",
            State::Loop => "'vertex x y z' or 'endloop'",
            State::EndLoop => "'endfacet'",
        }
    }
}

fn point<'a>(words: impl Iterator<Item = &'a str>, line: usize, source: &Path) -> Result<Point3> {
    let at = || Location::new(source, line);
    let mut v = Vec::with_capacity(3);
    for w in words {
        let x: f64 = w.parse().map_err(|_| {
            Error::parse(
                at(),
                format!(
                    "'{}' is not a number; expected 'vertex x y z'",
                    crate::input_text::quote(w)
                ),
            )
        })?;
        if !x.is_finite() {
            return Err(Error::parse(
                at(),
                format!("'{}' is not a finite number", crate::input_text::quote(w)),
            ));
        }
        v.push(x);
    }
    if v.len() != 3 {
        return Err(Error::parse(
            at(),
            format!(
                "expected 3 coordinates 'vertex x y z', found {} numbers",
                v.len()
            ),
        ));
    }
    Ok(Point3::new(v[0], v[1], v[2]))
}

/// Triangles of a mesh for STL output: polygons fanned from their first vertex, wound
/// counter-clockwise seen from outside (a clockwise mesh is reversed).
fn triangles(mesh: &Mesh) -> impl Iterator<Item = [Point3; 3]> + '_ {
    mesh.faces().iter().flat_map(move |f| {
        (1..f.len().saturating_sub(1)).map(move |k| {
            let p = |i: u32| mesh.vertices()[i as usize];
            match mesh.winding() {
                Winding::CounterClockwise => [p(f[0]), p(f[k]), p(f[k + 1])],
                Winding::Clockwise => [p(f[0]), p(f[k + 1]), p(f[k])],
            }
        })
    })
}

fn normal(t: &[Point3; 3]) -> Point3 {
    (t[1] - t[0]).cross(t[2] - t[0]).normalize_or_zero()
}

/// Writes a binary STL (coordinates rounded to f32, as the format stores them).
///
/// # Errors
/// [`Error::Write`] when the writer fails; [`Error::Invalid`] for more than `u32::MAX` triangles.
pub fn write_stl_binary(mesh: &Mesh, mut out: impl Write) -> Result<()> {
    let tris: Vec<[Point3; 3]> = triangles(mesh).collect();
    let count = u32::try_from(tris.len())
        .map_err(|_| Error::invalid("mesh", "too many triangles for binary STL"))?;
    let mut header = [b' '; 80];
    header[..20].copy_from_slice(b"binary STL by trazo ");
    out.write_all(&header)?;
    out.write_all(&count.to_le_bytes())?;
    for t in &tris {
        for p in std::iter::once(normal(t)).chain(t.iter().copied()) {
            for c in [p.x, p.y, p.z] {
                out.write_all(&(c as f32).to_le_bytes())?;
            }
        }
        out.write_all(&[0, 0])?;
    }
    Ok(())
}

/// Writes an ASCII STL named `name`, numbers with up to 9 significant digits.
///
/// # Errors
/// [`Error::Write`] when the writer fails.
pub fn write_stl_ascii(mesh: &Mesh, name: &str, mut out: impl Write) -> Result<()> {
    let num = |x: f64| {
        let s = format!("{:.6}", x + 0.0);
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    };
    writeln!(out, "solid {name}")?;
    for t in triangles(mesh) {
        let n = normal(&t);
        writeln!(out, "  facet normal {} {} {}", num(n.x), num(n.y), num(n.z))?;
        writeln!(out, "    outer loop")?;
        for p in t {
            writeln!(out, "      vertex {} {} {}", num(p.x), num(p.y), num(p.z))?;
        }
        writeln!(out, "    endloop")?;
        writeln!(out, "  endfacet")?;
    }
    writeln!(out, "endsolid {name}")?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> Mesh {
        crate::model::unit_cube()
    }

    fn parse(bytes: &[u8]) -> Result<Vec<(String, Mesh)>> {
        parse_stl(bytes, Path::new("t.stl"), &LoadOptions::default())
    }

    #[test]
    fn binary_and_ascii_round_trip_and_weld() {
        let mut bin = Vec::new();
        write_stl_binary(&cube(), &mut bin).unwrap();
        assert_eq!(bin.len(), 84 + 50 * 12);
        let mut asc = Vec::new();
        write_stl_ascii(&cube(), "cube", &mut asc).unwrap();
        for bytes in [&bin, &asc] {
            let solids = parse(bytes).unwrap();
            assert_eq!(solids.len(), 1);
            let m = &solids[0].1;
            assert_eq!(m.vertices().len(), 8, "welded");
            assert_eq!(m.faces().len(), 12);
            assert!(super::super::weld::is_closed(m.faces()));
        }
        assert_eq!(parse(&asc).unwrap()[0].0, "cube");
        // A binary header starting with "solid" is still binary when the size matches.
        bin[..5].copy_from_slice(b"solid");
        assert_eq!(parse(&bin).unwrap()[0].1.faces().len(), 12);
    }

    #[test]
    fn bad_files_say_where() {
        let mut bin = Vec::new();
        write_stl_binary(&cube(), &mut bin).unwrap();
        let e = parse(&bin[..bin.len() - 1]).unwrap_err().to_string();
        assert_eq!(
            e,
            "t.stl: binary STL: the header says 12 triangles, which take 684 bytes, but the file has 683 bytes"
        );
        let e = parse(b"solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n")
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "t.stl:4: unexpected end of file: expected 'vertex x y z' or 'endloop'"
        );
        let e = parse(b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 nan 0\n")
            .unwrap_err()
            .to_string();
        assert_eq!(e, "t.stl:4: 'nan' is not a finite number");
    }
}
