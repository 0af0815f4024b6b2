//! Wavefront OBJ: reader (through `tobj`) and writer.
//!
//! Read: vertices (`v x y z [w]`, or with a colour `v x y z r g b`), polygon faces of any size
//! (`f i`, `f i/t`, `f i//n`, `f i/t/n`, negative indices counting back from the last vertex),
//! and `o` / `g` groups, each returned as a separate mesh. Texture coordinates, normals,
//! materials, points (`p`) and lines (`l`) are ignored. Faces are **counter-clockwise seen from
//! outside** ([`Winding::CounterClockwise`]), the format's convention.
//!
//! `tobj` does not say where a file is wrong, so a first pass of trazo's own checks every
//! vertex and face line (numbers, finiteness, index ranges, face sizes, degenerate faces,
//! limits) and reports the file, line and what was expected; `tobj` then assembles the groups.
//! `tobj` is used with `triangulate: false` (faces stay polygons), `single_index: false`, and
//! `ignore_points`/`ignore_lines` (its presets' choice too).

use super::load::LoadOptions;
use super::mesh::{Mesh, Winding};
use super::weld::{degenerate, weld};
use crate::error::{Error, Location, Result};
use crate::geom::Point3;
use std::io::Write;
use std::path::Path;

/// Parses OBJ bytes; `source` names them in messages. Returns `(group name, mesh)` for every
/// group that has faces, in file order, each welded with `options.weld_tolerance`.
///
/// # Errors
/// [`Error::Parse`] naming the line and what was expected.
pub fn parse_obj(
    bytes: &[u8],
    source: &Path,
    options: &LoadOptions,
) -> Result<Vec<(String, Mesh)>> {
    let text = crate::input_text::text(bytes, source)?;
    let faces = check(text, source, options)?;
    if faces == 0 {
        return Err(Error::parse(
            Location::new(source, 0),
            "no faces: expected at least one 'f i j k' line",
        ));
    }
    let load = tobj::LoadOptions {
        single_index: false,
        triangulate: false,
        ignore_points: true,
        ignore_lines: true,
    };
    // tobj reads a trailing comment (`v 0 0 0 # c`) as data: it gets the lines without them.
    let uncommented: String = text
        .lines()
        .flat_map(|l| [l.split('#').next().unwrap_or(""), "\n"])
        .collect();
    let mut reader = std::io::Cursor::new(uncommented.as_bytes());
    let (models, _materials) =
        tobj::load_obj_buf(&mut reader, &load, |_| Err(tobj::LoadError::OpenFileFailed))
            .map_err(|e| Error::parse(Location::new(source, 0), format!("OBJ: {e}")))?;
    let mut out = Vec::new();
    for m in models {
        let mesh = &m.mesh;
        let vertices: Vec<Point3> = mesh
            .positions
            .chunks_exact(3)
            .map(|c| Point3::new(c[0], c[1], c[2]))
            .collect();
        let arities: Vec<usize> = if mesh.face_arities.is_empty() {
            vec![3; mesh.indices.len() / 3]
        } else {
            mesh.face_arities.iter().map(|&a| a as usize).collect()
        };
        let mut faces = Vec::with_capacity(arities.len());
        let mut next = 0usize;
        for a in arities {
            let Some(face) = mesh.indices.get(next..next + a) else {
                break;
            };
            next += a;
            let face = face.to_vec();
            if face.iter().any(|&i| i as usize >= vertices.len()) {
                return Err(Error::parse(
                    Location::new(source, 0),
                    format!("OBJ: group '{}': a face index is out of range", m.name),
                ));
            }
            if degenerate(&face, &vertices).is_some() {
                // Only reachable with `skip_degenerate` (the first pass refuses them otherwise).
                continue;
            }
            faces.push(face);
        }
        if faces.is_empty() {
            continue;
        }
        let w = weld(
            &vertices,
            faces.iter().map(Vec::as_slice),
            options.weld_tolerance,
        );
        let mesh = Mesh::new(w.vertices, w.faces, Winding::CounterClockwise).map_err(|e| {
            Error::parse(Location::new(source, 0), format!("group '{}': {e}", m.name))
        })?;
        let name = if m.name.is_empty() || m.name == "unnamed_object" {
            super::load::file_stem(source)
        } else {
            m.name
        };
        out.push((name, mesh));
    }
    Ok(out)
}

/// The first pass: checks every `v` and `f` line; returns the number of faces.
fn check(text: &str, source: &Path, options: &LoadOptions) -> Result<usize> {
    let mut positions: Vec<Point3> = Vec::new();
    let mut faces = 0usize;
    let mut face: Vec<u32> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let at = || Location::new(source, line);
        let content = raw.split('#').next().unwrap_or("");
        let mut words = content.split_whitespace();
        match words.next() {
            Some("v") => {
                let mut v = Vec::with_capacity(3);
                for w in words {
                    let x: f64 = w.parse().map_err(|_| {
                        Error::parse(
                            at(),
                            format!(
                                "'{}' is not a number; expected 'v x y z'",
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
                if !matches!(v.len(), 3 | 4 | 6) {
                    return Err(Error::parse(
                        at(),
                        format!(
                            "expected 'v x y z' (3 coordinates, optionally w or r g b), found {} numbers",
                            v.len()
                        ),
                    ));
                }
                if positions.len() >= options.max_vertices {
                    return Err(Error::parse(
                        at(),
                        format!("more than {} vertices (the limit)", options.max_vertices),
                    ));
                }
                positions.push(Point3::new(v[0], v[1], v[2]));
            }
            Some("f") => {
                faces += 1;
                if faces > options.max_faces {
                    return Err(Error::parse(
                        at(),
                        format!("more than {} faces (the limit)", options.max_faces),
                    ));
                }
                face.clear();
                for w in words {
                    if face.len() >= options.max_face_vertices {
                        return Err(Error::parse(
                            at(),
                            format!(
                                "a face with more than {} vertices (the limit)",
                                options.max_face_vertices
                            ),
                        ));
                    }
                    face.push(index(w, positions.len(), line, source)?);
                }
                if face.len() < 3 {
                    return Err(Error::parse(
                        at(),
                        format!("a face needs at least 3 vertices, found {}", face.len()),
                    ));
                }
                if !options.skip_degenerate {
                    if let Some(why) = degenerate(&face, &positions) {
                        return Err(Error::parse(at(), format!("face {faces}: {why}")));
                    }
                }
            }
            _ => {}
        }
    }
    Ok(faces)
}

/// The 0-based vertex index of a face token `i`, `i/t`, `i//n` or `i/t/n`.
fn index(token: &str, count: usize, line: usize, source: &Path) -> Result<u32> {
    let at = || Location::new(source, line);
    let parts: Vec<&str> = token.split('/').collect();
    if parts.len() > 3 {
        return Err(Error::parse(
            at(),
            format!(
                "'{}' is not a face vertex; expected i, i/t, i//n or i/t/n",
                crate::input_text::quote(token)
            ),
        ));
    }
    for (k, p) in parts.iter().enumerate().skip(1) {
        if !(p.is_empty() && k == 1 || p.parse::<i64>().is_ok_and(|v| v != 0)) {
            return Err(Error::parse(
                at(),
                format!(
                    "'{token_q}': '{p}' is not a texture or normal index",
                    token_q = crate::input_text::quote(token)
                ),
            ));
        }
    }
    let v: i64 = parts[0].parse().map_err(|_| {
        Error::parse(
            at(),
            format!(
                "'{}' is not a face vertex; expected an integer index i, i/t, i//n or i/t/n",
                crate::input_text::quote(token)
            ),
        )
    })?;
    let n = count as i64;
    let resolved = if v > 0 { v - 1 } else { n + v };
    if v == 0 || resolved < 0 || resolved >= n {
        let range = if n == 0 {
            "there are no vertices yet".to_string()
        } else {
            format!("expected 1 to {n} or -1 to -{n}")
        };
        return Err(Error::parse(
            at(),
            format!("vertex index {v} is out of range; {range}"),
        ));
    }
    Ok(resolved as u32)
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
        // tobj numbers vertices in order of first use: compare the faces' corner positions.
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
    }
}
