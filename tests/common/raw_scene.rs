//! The oracle's own input: a scene's faces and edges projected and triangulated here, from the
//! raw models, without the renderer's culling, triangulation, edge selection or tolerances — so
//! that agreement with the oracle checks the whole line pipeline, not only the splitter.
//!
//! Only what defines the picture is shared with trazo: the view (camera and projection, tested
//! on their own) and, for surfaces, which diagonal splits a cell.

use trazo::geom::{Point2, Point3, Transform3};
use trazo::hidden::{ScreenEdge, ScreenTriangle, NO_FACE};
use trazo::scene::Scene;
use trazo::view::View;

/// Every polygon edge of every model once (with the up-to-two faces that have it, which never
/// hide it) and every face as triangles, all in screen space. Faces are numbered across models.
pub fn raw_screen(
    scene: &Scene,
    rotation: Transform3,
    view: &View,
) -> (Vec<ScreenEdge>, Vec<ScreenTriangle>) {
    let mut edges: Vec<ScreenEdge> = Vec::new();
    let mut triangles = Vec::new();
    let mut face_id = 0u32;
    for model in &scene.models {
        let t = model.transform.then(rotation);
        let mesh = &model.mesh;
        let world: Vec<Point3> = mesh.vertices().iter().map(|v| t.apply(*v)).collect();
        let screen: Vec<Point3> = world
            .iter()
            .map(|w| {
                view.project(*w)
                    .expect("the oracle's scenes lie in front of the eye")
            })
            .collect();
        // Edges keyed by their end positions (duplicated vertices are one).
        let key = |i: u32| world[i as usize].to_array().map(f64::to_bits);
        let mut seen: std::collections::HashMap<([u64; 3], [u64; 3]), usize> = Default::default();
        for face in mesh.faces().iter() {
            for k in 0..face.len() {
                let (a, b) = (face[k], face[(k + 1) % face.len()]);
                let (ka, kb) = (key(a), key(b));
                if ka == kb {
                    continue;
                }
                let pair = if ka < kb { (ka, kb) } else { (kb, ka) };
                match seen.get(&pair) {
                    Some(&e) => {
                        if edges[e].faces[1] == NO_FACE && edges[e].faces[0] != face_id {
                            edges[e].faces[1] = face_id;
                        }
                    }
                    None => {
                        seen.insert(pair, edges.len());
                        edges.push(ScreenEdge {
                            a: screen[a as usize],
                            b: screen[b as usize],
                            faces: [face_id, NO_FACE],
                        });
                    }
                }
            }
            let corners: Vec<Point3> = face.iter().map(|&i| world[i as usize]).collect();
            for [p, q, r] in ear_clip(&corners) {
                triangles.push(ScreenTriangle {
                    v: [p, q, r].map(|k| screen[face[k] as usize]),
                    face: face_id,
                });
            }
            face_id += 1;
        }
    }
    (edges, triangles)
}

/// The oracle's tolerances `(depth, inside)`: a billionth of the screen extent.
pub fn oracle_tolerances(edges: &[ScreenEdge], triangles: &[ScreenTriangle]) -> (f64, f64) {
    let points = edges
        .iter()
        .flat_map(|e| [e.a, e.b])
        .chain(triangles.iter().flat_map(|t| t.v));
    let (mut lo, mut hi) = (Point3::splat(f64::MAX), Point3::splat(f64::MIN));
    for p in points {
        lo = lo.min(p);
        hi = hi.max(p);
    }
    let extent = (hi - lo).length().max(1e-300);
    (1e-9 * extent, 1e-9 * extent)
}

/// Triangles of a planar polygon (any winding, convex or not) by ear clipping in the plane it is
/// seen best in; corner indices into `polygon`.
fn ear_clip(polygon: &[Point3]) -> Vec<[usize; 3]> {
    let n = polygon.len();
    if n < 3 {
        return Vec::new();
    }
    // The polygon's normal by summing the cross products of a fan, then the axis to drop.
    let mut normal = Point3::ZERO;
    for k in 1..n - 1 {
        normal += (polygon[k] - polygon[0]).cross(polygon[k + 1] - polygon[0]);
    }
    let a = normal.abs();
    let flat = |p: Point3| -> Point2 {
        if a.z >= a.x && a.z >= a.y {
            Point2::new(p.x, p.y)
        } else if a.x >= a.y {
            Point2::new(p.y, p.z)
        } else {
            Point2::new(p.z, p.x)
        }
    };
    let pts: Vec<Point2> = polygon.iter().map(|p| flat(*p)).collect();
    let cross = |o: Point2, p: Point2, q: Point2| (p - o).perp_dot(q - o);
    let mut area = 0.0;
    for k in 0..n {
        area += pts[k].perp_dot(pts[(k + 1) % n]);
    }
    // Walk the polygon counter-clockwise in that plane.
    let mut left: Vec<usize> = (0..n).collect();
    if area < 0.0 {
        left.reverse();
    }
    let mut out = Vec::new();
    let mut guard = 0;
    while left.len() > 3 && guard < 10 * n * n {
        guard += 1;
        let m = left.len();
        let mut clipped = false;
        for k in 0..m {
            let (i, j, l) = (left[(k + m - 1) % m], left[k], left[(k + 1) % m]);
            if cross(pts[i], pts[j], pts[l]) <= 0.0 {
                continue; // reflex or flat corner
            }
            let blocked = left.iter().any(|&o| {
                o != i
                    && o != j
                    && o != l
                    && cross(pts[i], pts[j], pts[o]) >= 0.0
                    && cross(pts[j], pts[l], pts[o]) >= 0.0
                    && cross(pts[l], pts[i], pts[o]) >= 0.0
            });
            if !blocked {
                out.push([i, j, l]);
                left.remove(k);
                clipped = true;
                break;
            }
        }
        if !clipped {
            break;
        }
    }
    if left.len() == 3 {
        out.push([left[0], left[1], left[2]]);
    }
    out
}
