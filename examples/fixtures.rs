//! Writes the mesh fixtures in `fixtures/` (run from the crate root:
//! `cargo run --example fixtures`): a teapot-like closed body (lathe body, swept spout and
//! handle), a CAD-like L bracket with a hole (STL binary and OBJ), and a small cube (STL ASCII
//! and binary). Every solid is checked closed and consistently oriented (counter-clockwise
//! seen from outside, positive signed volume) before it is written.

use std::collections::HashMap;
use std::f64::consts::TAU;
use std::path::Path;
use trazo::geom::{Point3, Vector3};
use trazo::model::is_closed;
use trazo::model::{write_obj, write_stl_ascii, write_stl_binary};
use trazo::model::{Mesh, Winding};

/// A mesh under construction, sharing vertices at equal positions.
#[derive(Default)]
struct Builder {
    vertices: Vec<Point3>,
    faces: Vec<Vec<u32>>,
    index: HashMap<[u64; 3], u32>,
}

impl Builder {
    fn vid(&mut self, p: Point3) -> u32 {
        let key = [p.x, p.y, p.z].map(|c| (c + 0.0).to_bits());
        *self.index.entry(key).or_insert_with(|| {
            self.vertices.push(p);
            (self.vertices.len() - 1) as u32
        })
    }

    /// A planar polygon, flipped if needed so that its normal points along `outward`.
    fn face(&mut self, pts: &[Point3], outward: Vector3) {
        let mut f: Vec<u32> = pts.iter().map(|p| self.vid(*p)).collect();
        let n = (pts[1] - pts[0]).cross(pts[2] - pts[0]);
        if n.dot(outward) < 0.0 {
            f.reverse();
        }
        self.faces.push(f);
    }

    /// A triangle as given (counter-clockwise from outside).
    fn tri(&mut self, a: Point3, b: Point3, c: Point3) {
        let f = vec![self.vid(a), self.vid(b), self.vid(c)];
        self.faces.push(f);
    }

    fn mesh(mut self) -> Mesh {
        let m = Mesh::new(
            self.vertices.clone(),
            self.faces.clone(),
            Winding::CounterClockwise,
        );
        if signed_volume(&m.unwrap()) < 0.0 {
            self.faces.iter_mut().for_each(|f| f.reverse());
        }
        let m = Mesh::new(self.vertices, self.faces, Winding::CounterClockwise).unwrap();
        assert!(is_closed(m.faces()), "not closed");
        assert!(signed_volume(&m) > 0.0);
        m
    }
}

fn signed_volume(m: &Mesh) -> f64 {
    m.faces()
        .iter()
        .flat_map(|f| (1..f.len() - 1).map(move |k| [f[0], f[k], f[k + 1]]))
        .map(|[a, b, c]| {
            let p = |i: u32| m.vertices()[i as usize];
            p(a).dot(p(b).cross(p(c))) / 6.0
        })
        .sum()
}

fn triangulated(m: &Mesh) -> Mesh {
    let faces: Vec<Vec<u32>> = m
        .faces()
        .iter()
        .flat_map(|f| (1..f.len() - 1).map(move |k| vec![f[0], f[k], f[k + 1]]))
        .collect();
    Mesh::new(m.vertices().to_vec(), faces, m.winding()).unwrap()
}

/// Rings of points (each `around` long) joined into a tube, each end closed by a fan to `caps`.
fn tube(b: &mut Builder, rings: &[Vec<Point3>], caps: [Point3; 2]) {
    let n = rings[0].len();
    for w in rings.windows(2) {
        for k in 0..n {
            let (a, bb) = (w[0][k], w[0][(k + 1) % n]);
            let (c, d) = (w[1][(k + 1) % n], w[1][k]);
            b.tri(a, bb, c);
            b.tri(a, c, d);
        }
    }
    let (first, last) = (&rings[0], &rings[rings.len() - 1]);
    for k in 0..n {
        b.tri(caps[0], first[(k + 1) % n], first[k]);
        b.tri(caps[1], last[k], last[(k + 1) % n]);
    }
}

/// Catmull–Rom densification of a polyline (`per` points per span).
fn smooth(p: &[(f64, f64)], per: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for i in 0..p.len() - 1 {
        let p0 = p[i.saturating_sub(1)];
        let (p1, p2) = (p[i], p[i + 1]);
        let p3 = p[(i + 2).min(p.len() - 1)];
        for s in 0..per {
            let t = s as f64 / per as f64;
            let f = |a: f64, b: f64, c: f64, d: f64| {
                0.5 * (2.0 * b
                    + (-a + c) * t
                    + (2.0 * a - 5.0 * b + 4.0 * c - d) * t * t
                    + (-a + 3.0 * b - 3.0 * c + d) * t * t * t)
            };
            out.push((f(p0.0, p1.0, p2.0, p3.0), f(p0.1, p1.1, p2.1, p3.1)));
        }
    }
    out.push(p[p.len() - 1]);
    out
}

fn teapot() -> Vec<(&'static str, Mesh)> {
    // Body: a lathe of a profile (r, z) from the bottom pole to the knob's top pole.
    let profile = [
        (0.0, 0.0),
        (0.8, 0.0),
        (1.0, 0.12),
        (1.15, 0.45),
        (1.15, 0.7),
        (1.05, 0.95),
        (0.85, 1.1),
        (0.62, 1.15),
        (0.55, 1.24),
        (0.35, 1.31),
        (0.12, 1.36),
        (0.1, 1.45),
        (0.18, 1.52),
        (0.12, 1.6),
        (0.0, 1.62),
    ];
    let dense = smooth(&profile, 3);
    let around = 64;
    let rings: Vec<Vec<Point3>> = dense[1..dense.len() - 1]
        .iter()
        .map(|&(r, z)| {
            (0..around)
                .map(|k| {
                    let a = TAU * k as f64 / around as f64;
                    Point3::new(r.max(0.01) * a.cos(), r.max(0.01) * a.sin(), z)
                })
                .collect()
        })
        .collect();
    let mut body = Builder::default();
    tube(
        &mut body,
        &rings,
        [Point3::new(0.0, 0.0, 0.0), Point3::new(0.0, 0.0, 1.62)],
    );
    // Spout and handle: circles swept along curves in the xz plane.
    let sweep = |path: &dyn Fn(f64) -> Point3, radius: &dyn Fn(f64) -> f64, steps: usize| {
        let around = 24;
        let rings: Vec<Vec<Point3>> = (0..=steps)
            .map(|i| {
                let t = i as f64 / steps as f64;
                let c = path(t);
                let tangent = (path((t + 1e-4).min(1.0)) - path((t - 1e-4).max(0.0))).normalize();
                let bin = Vector3::Y;
                let nrm = tangent.cross(bin);
                (0..around)
                    .map(|k| {
                        let a = TAU * k as f64 / around as f64;
                        c + (nrm * a.cos() + bin * a.sin()) * radius(t)
                    })
                    .collect()
            })
            .collect();
        let mut b = Builder::default();
        tube(&mut b, &rings, [path(0.0), path(1.0)]);
        b.mesh()
    };
    let spout = sweep(
        &|t| {
            let x = 0.8 + 1.1 * t;
            Point3::new(x, 0.0, 0.3 + 0.9 * t * t)
        },
        &|t| 0.22 - 0.12 * t,
        20,
    );
    let handle = sweep(
        &|t| {
            let a = std::f64::consts::PI * (0.5 + t);
            Point3::new(-0.85 + 0.7 * a.cos(), 0.0, 0.65 + 0.38 * a.sin())
        },
        &|_| 0.08,
        24,
    );
    vec![("body", body.mesh()), ("spout", spout), ("handle", handle)]
}

fn bracket() -> Mesh {
    let (t, l, d, h) = (1.0, 6.0, 5.0, 5.0);
    let (cx, cy, half, r, n) = ((t + l) / 2.0, d / 2.0, (l - t) / 2.0, 1.0, 32usize);
    let angle = |k: usize| TAU * (k % n) as f64 / n as f64;
    let outer = |k: usize, z: f64| {
        // Exactly on the square (corners and side midpoints snapped), so that the walls and
        // the plate share these vertices bit for bit.
        let (s, c) = angle(k).sin_cos();
        let snap = |x: f64| {
            if (x.abs() - 1.0).abs() < 1e-9 {
                x.signum()
            } else if x.abs() < 1e-9 {
                0.0
            } else {
                x
            }
        };
        let m = c.abs().max(s.abs());
        Point3::new(cx + half * snap(c / m), cy + half * snap(s / m), z)
    };
    let hole = |k: usize, z: f64| {
        let (s, c) = angle(k).sin_cos();
        Point3::new(cx + r * c, cy + r * s, z)
    };
    let p = Point3::new;
    let mut b = Builder::default();
    for k in 0..n {
        b.face(
            &[hole(k, t), outer(k, t), outer(k + 1, t), hole(k + 1, t)],
            Vector3::Z,
        );
        b.face(
            &[
                hole(k, 0.0),
                outer(k, 0.0),
                outer(k + 1, 0.0),
                hole(k + 1, 0.0),
            ],
            -Vector3::Z,
        );
        let mid = (hole(k, 0.0) + hole(k + 1, 0.0)) * 0.5;
        let inward = Point3::new(cx, cy, 0.0) - mid;
        b.face(
            &[hole(k, 0.0), hole(k + 1, 0.0), hole(k + 1, t), hole(k, t)],
            inward,
        );
        // Outer walls of the flange: x = l (k 28..36), y = d (k 4..12), y = 0 (k 20..28).
        let side = match k {
            4..=11 => Some(Vector3::Y),
            20..=27 => Some(-Vector3::Y),
            0..=3 | 28..=31 => Some(Vector3::X),
            _ => None,
        };
        if let Some(out) = side {
            b.face(
                &[
                    outer(k, 0.0),
                    outer(k + 1, 0.0),
                    outer(k + 1, t),
                    outer(k, t),
                ],
                out,
            );
        }
    }
    // The vertical plate x ∈ [0, t], joined to the flange along x = t (k 12..20).
    for k in 12..20 {
        b.face(
            &[p(0.0, 0.0, 0.0), outer(k, 0.0), outer(k + 1, 0.0)],
            -Vector3::Z,
        );
        b.face(&[p(t, 0.0, h), outer(k, t), outer(k + 1, t)], Vector3::X);
    }
    b.face(
        &[p(0.0, 0.0, 0.0), p(0.0, d, 0.0), outer(12, 0.0)],
        -Vector3::Z,
    );
    b.face(&[p(t, 0.0, h), p(t, d, h), outer(12, t)], Vector3::X);
    for (y, out) in [(0.0, -Vector3::Y), (d, Vector3::Y)] {
        b.face(&[p(0.0, y, 0.0), p(t, y, 0.0), p(t, y, t)], out);
        b.face(&[p(0.0, y, 0.0), p(t, y, t), p(t, y, h)], out);
        b.face(&[p(0.0, y, 0.0), p(t, y, h), p(0.0, y, h)], out);
    }
    b.face(
        &[
            p(0.0, 0.0, 0.0),
            p(0.0, d, 0.0),
            p(0.0, d, h),
            p(0.0, 0.0, h),
        ],
        -Vector3::X,
    );
    b.face(
        &[p(0.0, 0.0, h), p(t, 0.0, h), p(t, d, h), p(0.0, d, h)],
        Vector3::Z,
    );
    triangulated(&b.mesh())
}

fn cube() -> Mesh {
    let m = trazo::model::unit_cube();
    assert!(signed_volume(&m) > 0.0);
    triangulated(&m)
}

fn write(path: &Path, f: impl FnOnce(&mut Vec<u8>) -> trazo::Result<()>) {
    let mut bytes = Vec::new();
    f(&mut bytes).unwrap();
    std::fs::write(path, bytes).unwrap();
    println!("wrote {}", path.display());
}

fn main() {
    let dir = Path::new("fixtures");
    let pot = teapot();
    let all = {
        let mut v = Vec::new();
        let mut f = Vec::new();
        for (_, m) in &pot {
            let base = v.len() as u32;
            v.extend_from_slice(m.vertices());
            f.extend(
                m.faces()
                    .iter()
                    .map(|x| x.iter().map(|i| i + base).collect::<Vec<u32>>()),
            );
        }
        Mesh::new(v, f, Winding::CounterClockwise).unwrap()
    };
    println!("teapot: {} triangles", all.faces().len());
    write(&dir.join("teapot.obj"), |w| {
        write_obj(pot.iter().map(|(n, m)| (*n, m)), w)
    });
    write(&dir.join("teapot.stl"), |w| write_stl_binary(&all, w));
    let br = bracket();
    println!("bracket: {} triangles", br.faces().len());
    write(&dir.join("bracket.stl"), |w| write_stl_binary(&br, w));
    write(&dir.join("bracket.obj"), |w| {
        write_obj([("bracket", &br)], w)
    });
    let c = cube();
    write(&dir.join("cube-ascii.stl"), |w| {
        write_stl_ascii(&c, "cube", w)
    });
    write(&dir.join("cube-binary.stl"), |w| write_stl_binary(&c, w));
}
