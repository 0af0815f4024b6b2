//! The brute-force hidden-line oracle, written separately from the fast path
//! (`trazo::hidden::split_edges`): no grid, no per-triangle intervals. For each edge it collects
//! every candidate breakpoint (crossings with every triangle side, the points where the edge
//! pierces every triangle's plane), then classifies the midpoint of each sub-interval against
//! every triangle with a point-in-triangle test and the plane depth computed from the plane's
//! normal. Shared by `tests/hidden_lines.rs` and `tests/sheet.rs`.

use trazo::geom::{Point3, Vector3};
use trazo::hidden::{ScreenEdge, ScreenTriangle};

pub fn oracle(
    edges: &[ScreenEdge],
    triangles: &[ScreenTriangle],
    depth_eps: f64,
    inside_eps: f64,
) -> Vec<Vec<(f64, f64)>> {
    edges
        .iter()
        .map(|e| oracle_edge(e, triangles, depth_eps, inside_eps))
        .collect()
}

fn cross2(ax: f64, ay: f64, bx: f64, by: f64) -> f64 {
    ax * by - ay * bx
}

fn oracle_edge(
    e: &ScreenEdge,
    triangles: &[ScreenTriangle],
    depth_eps: f64,
    inside_eps: f64,
) -> Vec<(f64, f64)> {
    let (ax, ay, bx, by) = (e.a.x, e.a.y, e.b.x, e.b.y);
    let len = ((bx - ax).powi(2) + (by - ay).powi(2)).sqrt();
    if len < 1e-12 {
        return Vec::new();
    }
    let mut cuts = vec![0.0, 1.0];
    let relevant: Vec<&ScreenTriangle> = triangles
        .iter()
        .filter(|t| t.face != e.faces[0] && t.face != e.faces[1])
        .collect();
    for t in &relevant {
        for k in 0..3 {
            let (p, q) = (t.v[k], t.v[(k + 1) % 3]);
            // Solve a + s(b − a) = p + u(q − p).
            let den = cross2(bx - ax, by - ay, q.x - p.x, q.y - p.y);
            if den.abs() > 1e-300 {
                let s = cross2(p.x - ax, p.y - ay, q.x - p.x, q.y - p.y) / den;
                let u = cross2(p.x - ax, p.y - ay, bx - ax, by - ay) / den;
                if (0.0..=1.0).contains(&s) && (-1e-12..=1.0 + 1e-12).contains(&u) {
                    cuts.push(s);
                }
            }
        }
        if let Some(s) = pierce(e, t) {
            if (0.0..=1.0).contains(&s) {
                cuts.push(s);
            }
        }
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let mut visible: Vec<(f64, f64)> = Vec::new();
    for w in cuts.windows(2) {
        if (w[1] - w[0]) * len < 1e-9 * len.max(1.0) {
            continue;
        }
        let m = 0.5 * (w[0] + w[1]);
        let pm = e.a + (e.b - e.a) * m;
        let hidden = relevant
            .iter()
            .any(|t| covers(t, pm, depth_eps, inside_eps));
        if !hidden {
            match visible.last_mut() {
                Some(last) if (last.1 - w[0]).abs() * len < 1e-6 => last.1 = w[1],
                _ => visible.push((w[0], w[1])),
            }
        }
    }
    visible
}

/// The plane of a triangle as `n · p = d` with `n` from the cross product.
fn plane(t: &ScreenTriangle) -> (Vector3, f64) {
    let n = (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]);
    (n, n.dot(t.v[0]))
}

fn pierce(e: &ScreenEdge, t: &ScreenTriangle) -> Option<f64> {
    let (n, d) = plane(t);
    let den = n.dot(e.b - e.a);
    (den.abs() > 1e-300).then(|| (d - n.dot(e.a)) / den)
}

fn covers(t: &ScreenTriangle, p: Point3, depth_eps: f64, inside_eps: f64) -> bool {
    let (n, d) = plane(t);
    if n.z.abs() < 1e-300 {
        return false; // seen edge-on
    }
    let signs: Vec<f64> = (0..3)
        .map(|k| {
            let (a, b) = (t.v[k], t.v[(k + 1) % 3]);
            let side = ((b.x - a.x).powi(2) + (b.y - a.y).powi(2)).sqrt();
            cross2(b.x - a.x, b.y - a.y, p.x - a.x, p.y - a.y) / side.max(1e-300)
        })
        .collect();
    let inside = signs.iter().all(|s| *s >= -inside_eps) || signs.iter().all(|s| *s <= inside_eps);
    if !inside {
        return false;
    }
    let plane_depth = (d - n.x * p.x - n.y * p.y) / n.z;
    p.z > plane_depth + depth_eps
}

pub fn total_length(edges: &[ScreenEdge], pieces: &[Vec<(f64, f64)>]) -> f64 {
    edges
        .iter()
        .zip(pieces)
        .map(|(e, p)| {
            p.iter()
                .map(|(s, t)| (t - s) * (e.b - e.a).truncate().length())
                .sum::<f64>()
        })
        .sum()
}
