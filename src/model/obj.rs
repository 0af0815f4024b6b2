//! Wavefront OBJ: reader and writer.
//!
//! Read: vertices (`v x y z`, `v x y z w` — divided by `w` — or with a colour `v x y z r g b`),
//! polygon faces of any size (`f i`, `f i/t`, `f i//n`, `f i/t/n`, negative indices counting
//! back from the last vertex), and `o` / `g` groups, each returned as a separate mesh whose
//! vertices are those its faces use, in order of first use. Faces are **counter-clockwise seen
//! from outside** ([`Winding::CounterClockwise`]), the format's convention. Texture coordinates
//! and normals are checked (numbers, and the indices faces give them, against those defined
//! before the face when there are any) but not used; polylines
//! (`l`) are not drawn and are counted in [`Dropped::lines`]; points (`p`), materials
//! (`usemtl`, `mtllib`), smoothing groups (`s`) and other statements are ignored.
//!
//! The text comes through [`crate::input_text`] (size-bounded, UTF-8 checked, a byte-order mark
//! dropped); a `#` starts a comment anywhere on a line, and a line ending in `\` continues on the
//! next. Every error names the file, the line (the first of a continued line) and what was
//! expected there.

use super::mesh::{Dropped, Mesh, Winding};
use super::options::LoadOptions;
use super::weld::{degenerate, weld};
use crate::error::{Error, Location, Result};
use crate::geom::Point3;
use crate::input_text::quote;
use std::io::Write;
use std::path::Path;

/// Parses OBJ bytes; `source` names them in messages. Returns `(group name, mesh)` for every
/// group that has faces, in file order, each welded with `options.weld_tolerance`; what was
/// left out (collapsed or skipped degenerate faces, polylines) is recorded in the meshes'
/// [`Mesh::dropped`].
///
/// # Errors
/// [`Error::Parse`] naming the line and what was expected.
pub fn parse_obj(
    bytes: &[u8],
    source: &Path,
    options: &LoadOptions,
) -> Result<Vec<(String, Mesh)>> {
    let text = crate::input_text::text(bytes, source)?;
    let mut reader = Reader::new(source, options);
    for (line, content) in logical_lines(text) {
        reader.statement(line, content)?;
    }
    reader.finish()
}

/// The lines of `text` with `\`-continued lines joined, comments (from `#`) removed, each with
/// the number of its first physical line.
fn logical_lines(text: &str) -> impl Iterator<Item = (usize, String)> + '_ {
    let mut physical = text.lines().enumerate().peekable();
    std::iter::from_fn(move || {
        let (i, first) = physical.next()?;
        let mut joined = String::new();
        let mut part = first;
        loop {
            let content = part.split('#').next().unwrap_or("");
            match content.strip_suffix('\\') {
                // A comment ends the line, continued or not.
                Some(head) if content.len() == part.len() => {
                    joined.push_str(head);
                    joined.push(' ');
                    match physical.next() {
                        Some((_, next)) => part = next,
                        None => break,
                    }
                }
                _ => {
                    joined.push_str(content);
                    break;
                }
            }
        }
        Some((i + 1, joined))
    })
}

/// The state of a read: every vertex so far, and the faces of the current group.
struct Reader<'a> {
    source: &'a Path,
    options: &'a LoadOptions,
    positions: Vec<Point3>,
    texture_coordinates: usize,
    normals: usize,
    face_lines: usize,
    group: Group,
    out: Vec<(String, Mesh)>,
    /// What was left out of groups that ended with no face, and polylines: recorded on the first
    /// mesh.
    pending: Dropped,
}

/// The group being read: its name and its faces (indices into all the file's vertices).
#[derive(Default)]
struct Group {
    name: String,
    indices: Vec<u32>,
    sizes: Vec<u32>,
    degenerate: usize,
}

impl<'a> Reader<'a> {
    fn new(source: &'a Path, options: &'a LoadOptions) -> Self {
        Self {
            source,
            options,
            positions: Vec::new(),
            texture_coordinates: 0,
            normals: 0,
            face_lines: 0,
            group: Group::default(),
            out: Vec::new(),
            pending: Dropped::default(),
        }
    }

    fn error(&self, line: usize, message: impl Into<String>) -> Error {
        Error::parse(Location::new(self.source, line), message)
    }

    fn statement(&mut self, line: usize, content: String) -> Result<()> {
        let mut words = content.split_whitespace();
        match words.next() {
            Some("v") => self.vertex(line, words),
            Some("vt") => {
                self.numbers(line, words, 1..=3, "'vt u [v [w]]'")?;
                self.texture_coordinates += 1;
                Ok(())
            }
            Some("vn") => {
                self.numbers(line, words, 3..=3, "'vn x y z'")?;
                self.normals += 1;
                Ok(())
            }
            Some("f") => self.face(line, words),
            Some("l") => {
                self.pending.lines += 1;
                Ok(())
            }
            Some("o" | "g") => {
                self.end_group();
                let name = content.trim_start()[1..].trim();
                self.group.name = name.to_string();
                Ok(())
            }
            _ => Ok(()),
        }
    }

    /// Finite numbers, as many as `count` allows.
    fn numbers<'w>(
        &self,
        line: usize,
        words: impl Iterator<Item = &'w str>,
        count: std::ops::RangeInclusive<usize>,
        expected: &str,
    ) -> Result<Vec<f64>> {
        let mut values = Vec::with_capacity(*count.end());
        let mut found = 0usize;
        for w in words {
            let x: f64 = w.parse().map_err(|_| {
                self.error(
                    line,
                    format!("'{}' is not a number; expected {expected}", quote(w)),
                )
            })?;
            if !x.is_finite() {
                return Err(self.error(line, format!("'{}' is not a finite number", quote(w))));
            }
            found += 1;
            if found <= *count.end() {
                values.push(x);
            }
        }
        if !count.contains(&found) {
            return Err(self.error(line, format!("expected {expected}, found {found} numbers")));
        }
        Ok(values)
    }

    fn vertex<'w>(&mut self, line: usize, words: impl Iterator<Item = &'w str>) -> Result<()> {
        let v = self
            .numbers(line, words, 3..=6, "'v x y z' (3 coordinates, optionally w or r g b)")
            .and_then(|v| {
                if v.len() == 5 {
                    Err(self.error(
                        line,
                        "expected 'v x y z' (3 coordinates, optionally w or r g b), found 5 numbers",
                    ))
                } else {
                    Ok(v)
                }
            })?;
        let mut p = Point3::new(v[0], v[1], v[2]);
        if v.len() == 4 {
            if v[3] == 0.0 {
                return Err(self.error(line, "the weight w is 0: expected 'v x y z w' with w ≠ 0"));
            }
            p /= v[3];
            if !p.is_finite() {
                return Err(self.error(line, "x/w, y/w or z/w is not a finite number"));
            }
        }
        if self.positions.len() >= self.options.max_vertices {
            return Err(self.error(
                line,
                format!(
                    "more than {} vertices (the limit)",
                    self.options.max_vertices
                ),
            ));
        }
        self.positions.push(p);
        Ok(())
    }

    fn face<'w>(&mut self, line: usize, words: impl Iterator<Item = &'w str>) -> Result<()> {
        self.face_lines += 1;
        let options = self.options;
        if self.face_lines > options.max_faces {
            return Err(self.error(
                line,
                format!("more than {} faces (the limit)", options.max_faces),
            ));
        }
        let first = self.group.indices.len();
        for w in words {
            if self.group.indices.len() - first >= options.max_face_vertices {
                return Err(self.error(
                    line,
                    format!(
                        "a face with more than {} vertices (the limit)",
                        options.max_face_vertices
                    ),
                ));
            }
            let i = self.face_vertex(w, line)?;
            self.group.indices.push(i);
        }
        let face = &self.group.indices[first..];
        let size = face.len();
        if size < 3 {
            return Err(self.error(
                line,
                format!("a face needs at least 3 vertices, found {size}"),
            ));
        }
        match degenerate(face, &self.positions) {
            None => self.group.sizes.push(size as u32),
            Some(_) if options.skip_degenerate => {
                self.group.indices.truncate(first);
                self.group.degenerate += 1;
            }
            Some(why) => return Err(self.error(line, format!("face {}: {why}", self.face_lines))),
        }
        Ok(())
    }

    /// The 0-based vertex index of a face token `i`, `i/t`, `i//n` or `i/t/n`, each index checked
    /// against what the file has defined so far.
    fn face_vertex(&self, token: &str, line: usize) -> Result<u32> {
        let mut parts = token.split('/');
        let v = parts.next().unwrap_or("");
        let t = parts.next();
        let n = parts.next();
        if parts.next().is_some() {
            return Err(self.error(
                line,
                format!(
                    "'{}' is not a face vertex; expected i, i/t, i//n or i/t/n",
                    quote(token)
                ),
            ));
        }
        let resolve = |part: &str, count: usize, what: &str, plural: &str| -> Result<usize> {
            let i: i64 = part.parse().map_err(|_| {
                if what == "vertex" {
                    return self.error(
                        line,
                        format!(
                            "'{}' is not a face vertex; expected an integer index i, i/t, i//n or i/t/n",
                            quote(token)
                        ),
                    );
                }
                self.error(
                    line,
                    format!(
                        "'{}': '{}' is not an integer {what} index; expected i, i/t, i//n or i/t/n",
                        quote(token),
                        quote(part)
                    ),
                )
            })?;
            let n = count as i64;
            let resolved = if i > 0 { i - 1 } else { n + i };
            if i == 0 || resolved < 0 || resolved >= n {
                let range = if n == 0 {
                    format!("there are no {plural} yet")
                } else {
                    format!("expected 1 to {n} or -1 to -{n}")
                };
                return Err(self.error(line, format!("{what} index {i} is out of range; {range}")));
            }
            Ok(resolved as usize)
        };
        let vertex = resolve(v, self.positions.len(), "vertex", "vertices")?;
        // Texture and normal indices are unused: when the file has defined none (yet), they are
        // only checked to be integers (files that name absent ones were always accepted).
        let check = |part: &str, count: usize, what: &str, plural: &str| -> Result<()> {
            if count > 0 {
                resolve(part, count, what, plural)?;
            } else if !part.parse::<i64>().is_ok_and(|i| i != 0) {
                resolve(part, 1, what, plural)?;
            }
            Ok(())
        };
        if let Some(t) = t.filter(|t| !t.is_empty()) {
            check(
                t,
                self.texture_coordinates,
                "texture coordinate",
                "texture coordinates",
            )?;
        }
        if let Some(n) = n {
            check(n, self.normals, "normal", "normals")?;
        }
        Ok(vertex as u32)
    }

    /// Ends the current group: its mesh (vertices in order of first use, welded), if it has faces.
    fn end_group(&mut self) {
        let group = std::mem::take(&mut self.group);
        if group.sizes.is_empty() {
            self.pending.degenerate += group.degenerate;
            return;
        }
        let mut new_index = vec![u32::MAX; self.positions.len()];
        let mut vertices = Vec::new();
        let local: Vec<u32> = group
            .indices
            .iter()
            .map(|&i| {
                let slot = &mut new_index[i as usize];
                if *slot == u32::MAX {
                    *slot = vertices.len() as u32;
                    vertices.push(self.positions[i as usize]);
                }
                *slot
            })
            .collect();
        let mut faces = Vec::with_capacity(group.sizes.len());
        let mut next = 0usize;
        for &size in &group.sizes {
            faces.push(&local[next..next + size as usize]);
            next += size as usize;
        }
        let w = weld(&vertices, faces, self.options.weld_tolerance);
        let dropped = Dropped {
            collapsed: w.collapsed,
            degenerate: group.degenerate,
            lines: 0,
        };
        // The faces passed the reader's checks and welding keeps three distinct corners.
        let mesh = Mesh::from_valid_parts(w.vertices, w.faces, Winding::CounterClockwise)
            .with_dropped(dropped);
        let name = if group.name.is_empty() {
            super::options::file_stem(self.source)
        } else {
            group.name
        };
        self.out.push((name, mesh));
    }

    fn finish(mut self) -> Result<Vec<(String, Mesh)>> {
        self.end_group();
        if self.face_lines == 0 {
            return Err(Error::parse(
                Location::new(self.source, 0),
                "no faces: expected at least one 'f i j k' line",
            ));
        }
        if let Some((_, first)) = self.out.first_mut() {
            let d = first.dropped();
            *first = std::mem::take(first).with_dropped(Dropped {
                collapsed: d.collapsed + self.pending.collapsed,
                degenerate: d.degenerate + self.pending.degenerate,
                lines: d.lines + self.pending.lines,
            });
        }
        Ok(self.out)
    }
}

/// Writes meshes as OBJ, one `o name` group each, 1-based indices, coordinates with up to 9
/// decimals. A clockwise mesh is written reversed (OBJ is counter-clockwise).
///
/// # Errors
/// [`Error::Write`] when the writer fails.
pub fn write_obj<'a>(
    groups: impl IntoIterator<Item = (&'a str, &'a Mesh)>,
    mut out: impl Write,
) -> Result<()> {
    let num = |x: f64| {
        let s = format!("{:.9}", x + 0.0);
        let s = s.trim_end_matches('0').trim_end_matches('.');
        if s == "-0" {
            "0".to_string()
        } else {
            s.to_string()
        }
    };
    writeln!(out, "# OBJ by trazo")?;
    let mut base = 1usize;
    for (name, mesh) in groups {
        writeln!(out, "o {name}")?;
        for v in mesh.vertices() {
            writeln!(out, "v {} {} {}", num(v.x), num(v.y), num(v.z))?;
        }
        for f in mesh.faces() {
            write!(out, "f")?;
            let mut idx: Vec<u32> = f.to_vec();
            if mesh.winding() == Winding::Clockwise {
                idx.reverse();
            }
            for i in idx {
                write!(out, " {}", i as usize + base)?;
            }
            writeln!(out)?;
        }
        base += mesh.vertices().len();
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Vec<(String, Mesh)>> {
        parse_obj(text.as_bytes(), Path::new("t.obj"), &LoadOptions::default())
    }

    #[test]
    fn polygons_negative_indices_and_groups() {
        let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\no quad\nf 1 2 3 4\n\
                    v 0 0 1\nv 1 0 1\nv 0 1 1\ng tri\nf -3/1 -2//4 -1/2/3\n";
        let groups = parse(text).unwrap();
        assert_eq!(groups.len(), 2);
        assert_eq!(groups[0].0, "quad");
        assert_eq!(groups[0].1.faces().to_nested(), vec![vec![0, 1, 2, 3]]);
        assert_eq!(groups[1].0, "tri");
        assert_eq!(groups[1].1.vertices()[0], Point3::new(0.0, 0.0, 1.0));
        assert_eq!(groups[1].1.winding(), Winding::CounterClockwise);
    }

    #[test]
    fn round_trip_through_the_writer() {
        let v = vec![Point3::ZERO, Point3::X, Point3::Y, Point3::Z];
        let m = Mesh::new(
            v,
            vec![vec![0, 2, 1], vec![0, 1, 3]],
            Winding::CounterClockwise,
        )
        .unwrap();
        let mut out = Vec::new();
        write_obj([("a", &m), ("b", &m)], &mut out).unwrap();
        let back = parse(std::str::from_utf8(&out).unwrap()).unwrap();
        assert_eq!(back.len(), 2);
        // Vertices are numbered in order of first use: compare the faces' corner positions.
        let corners = |m: &Mesh| -> Vec<Vec<Point3>> {
            m.faces()
                .iter()
                .map(|f| f.iter().map(|&i| m.vertices()[i as usize]).collect())
                .collect()
        };
        assert_eq!(corners(&back[1].1), corners(&m));
        assert_eq!(back[1].1.vertices().len(), 4);
    }

    #[test]
    fn errors_name_the_line() {
        let e = |t: &str| parse(t).unwrap_err().to_string();
        assert_eq!(
            e("v 0 0 0\nv 1 0 0\nf 1 2 3\n"),
            "t.obj:3: vertex index 3 is out of range; expected 1 to 2 or -1 to -2"
        );
        assert_eq!(
            e("v 0 0\n"),
            "t.obj:1: expected 'v x y z' (3 coordinates, optionally w or r g b), found 2 numbers"
        );
        assert_eq!(e("v 0 0 inf\n"), "t.obj:1: 'inf' is not a finite number");
        assert_eq!(
            e("v 0 0 0\nf 0 1 1\n"),
            "t.obj:2: vertex index 0 is out of range; expected 1 to 1 or -1 to -1"
        );
        assert_eq!(
            e("v 0 0 0\n"),
            "t.obj: no faces: expected at least one 'f i j k' line"
        );
        // What tobj reported without a line.
        assert_eq!(
            e("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n"),
            "t.obj:5: texture coordinate index 2 is out of range; expected 1 to 1 or -1 to -1"
        );
        assert_eq!(
            e("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//-2 3//1\n"),
            "t.obj:5: normal index -2 is out of range; expected 1 to 1 or -1 to -1"
        );
        assert_eq!(
            e("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//0 3//1\n"),
            "t.obj:4: normal index 0 is out of range; expected 1 to 1 or -1 to -1"
        );
        assert_eq!(
            e("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 x\n"),
            "t.obj:4: 'x' is not a number; expected 'vn x y z'"
        );
        assert_eq!(
            e("v 0 0 0 0\n"),
            "t.obj:1: the weight w is 0: expected 'v x y z w' with w ≠ 0"
        );
        assert_eq!(
            e("v 0 0 0 1 1\n"),
            "t.obj:1: expected 'v x y z' (3 coordinates, optionally w or r g b), found 5 numbers"
        );
        assert_eq!(
            e("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2/x 3\n"),
            "t.obj:4: '2/x': 'x' is not an integer texture coordinate index; expected i, i/t, i//n or i/t/n"
        );
        assert_eq!(
            e("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 \\\n 2 3\n"),
            "t.obj:4: face 1: degenerate, its vertices are collinear"
        );
    }

    #[test]
    fn comments_continuations_bom_weights_and_ignored_statements() {
        let plain = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        let decorated = parse(
            "\u{feff}# exported\nmtllib a.mtl\nv 0 0 0 # origin\nv 2 0 0 2\nv 0 1 0 0.5 0.5 0.5\n\
             vt 0 0\nvn 0 0 1\ns off\nusemtl red\nl 1 2\np 1\nf 1/1/1 \\\n 2//1 3/1 # the face\n",
        )
        .unwrap();
        assert_eq!(decorated.len(), 1);
        assert_eq!(decorated[0].1.vertices(), plain[0].1.vertices());
        assert_eq!(decorated[0].1.faces(), plain[0].1.faces());
        assert_eq!(decorated[0].1.dropped().lines, 1, "the polyline is counted");
    }

    #[test]
    fn groups_take_the_vertices_they_use_in_order_of_first_use() {
        let groups =
            parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\no a\nf 3 2 1\ng\nf 4 1 2\n").unwrap();
        assert_eq!(groups[0].0, "a");
        assert_eq!(
            groups[0].1.vertices(),
            &[Point3::Y, Point3::X, Point3::ZERO][..]
        );
        assert_eq!(groups[1].0, "t", "an unnamed group takes the file's name");
        assert_eq!(
            groups[1].1.vertices(),
            &[Point3::Z, Point3::ZERO, Point3::X][..]
        );
        assert_eq!(groups[1].1.faces().to_nested(), vec![vec![0, 1, 2]]);
    }

    #[test]
    fn dropped_faces_are_counted() {
        let skip = LoadOptions::default().with_skip_degenerate(true);
        let text = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n";
        let m = parse_obj(text.as_bytes(), Path::new("t.obj"), &skip).unwrap();
        assert_eq!(m[0].1.faces().len(), 1);
        assert_eq!(m[0].1.dropped().degenerate, 1);
        let weld = LoadOptions::default().with_weld_tolerance(1.5);
        let m = parse_obj(
            b"v 0 0 0\nv 1 0 0\nv 0 5 0\nv 5 0 0\nf 1 2 3\nf 1 4 3\n",
            Path::new("t.obj"),
            &weld,
        )
        .unwrap();
        assert_eq!(m[0].1.dropped().collapsed, 1);
        assert_eq!(m[0].1.faces().len(), 1);
    }
}
