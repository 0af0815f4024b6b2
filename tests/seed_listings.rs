//! The listings' own arithmetic, replayed literally, against trazo's transforms.
//!
//! * LISTADO 7 (C) multiplies `mmat(matr, matp)` — `matp = matr · matp` — after `rota('X')`,
//!   `rota('Y')`, `rota('Z')`, and projects with row vectors `q = p · matp`. So it computes
//!   `p · Rz · Ry · Rx`: the **z rotation acts first**, then y, then x, although the angles are
//!   asked for (and `rota` called) in the order X, Y, Z.
//! * LISTADO 4 (BASIC) builds `MATP = Rx · Rz` the same way but projects with column vectors,
//!   `Q(I) = Σ P(J)·MATP(I, J)`, so each of the text's row-vector rotation matrices acts as its
//!   transpose: the object turns by −30° about z and then by −30° about x.
//!
//! trazo's `--rotate-x/-y/-z` apply x, then y, then z (the order the flags read); the examples
//! `listado4` and `listado7` pass the listings' true composites as model transforms.

use trazo::geom::{Point3, Transform3};

type M4 = [[f64; 4]; 4];

/// The listings' `rota` (the seed's row-vector matrices, as typed in the C and BASIC code).
fn rota(axis: char, degrees: f64) -> M4 {
    let a = degrees * std::f64::consts::PI / 180.0;
    let (s, c) = a.sin_cos();
    match axis {
        'X' => [
            [1.0, 0.0, 0.0, 0.0],
            [0.0, c, s, 0.0],
            [0.0, -s, c, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
        'Y' => [
            [c, 0.0, -s, 0.0],
            [0.0, 1.0, 0.0, 0.0],
            [s, 0.0, c, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
        _ => [
            [c, s, 0.0, 0.0],
            [-s, c, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
    }
}

/// `mmat(a, b)`: `b = a · b`.
fn mmat(a: &M4, b: &mut M4) {
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            for k in 0..4 {
                c[i][j] += a[i][k] * b[k][j];
            }
        }
    }
    *b = c;
}

fn identity() -> M4 {
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

fn close(a: Point3, b: Point3) -> bool {
    (a - b).length() < 1e-12 * (1.0 + a.length())
}

/// The composite LISTADO 7 applies, in trazo's terms.
fn listado7_transform(ax: f64, ay: f64, az: f64) -> Transform3 {
    Transform3::rotation_z(az.to_radians())
        .then(Transform3::rotation_y(ay.to_radians()))
        .then(Transform3::rotation_x(ax.to_radians()))
}

#[test]
fn listado7_turns_about_z_then_y_then_x() {
    let (ax, ay, az) = (-110.0, 25.0, 30.0);
    let mut matp = identity();
    mmat(&rota('X', ax), &mut matp);
    mmat(&rota('Y', ay), &mut matp);
    mmat(&rota('Z', az), &mut matp);
    for p in [Point3::new(1.0, 2.0, 3.0), Point3::new(-4.0, 0.5, 2.0)] {
        // proyecta: q[i] = Σ_j p[j] · matp[j][i]; then q /= q[3].
        let h = [p.x, p.y, p.z, 1.0];
        let q: Vec<f64> = (0..4)
            .map(|i| (0..4).map(|j| h[j] * matp[j][i]).sum())
            .collect();
        let listing = Point3::new(q[0] / q[3], q[1] / q[3], q[2] / q[3]);
        assert!(
            close(listado7_transform(ax, ay, az).apply(p), listing),
            "{p}"
        );
        let flags_order = Transform3::rotation_x(ax.to_radians())
            .then(Transform3::rotation_y(ay.to_radians()))
            .then(Transform3::rotation_z(az.to_radians()));
        assert!(
            !close(flags_order.apply(p), listing),
            "x-then-y-then-z is a different picture"
        );
    }
}

#[test]
fn listado4_turns_by_minus_30_about_z_then_x() {
    let mut matp = identity();
    mmat(&rota('Z', 30.0), &mut matp);
    mmat(&rota('X', 30.0), &mut matp);
    // DIRP 0, 0, 1: the parallel projection along z, MATT · MATP.
    let matt = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    mmat(&matt, &mut matp);
    let ours = Transform3::rotation_z((-30f64).to_radians())
        .then(Transform3::rotation_x((-30f64).to_radians()));
    for p in [Point3::new(1.0, 2.0, 3.0), Point3::new(-4.0, 0.5, 2.0)] {
        // PROYECTA: Q(I) = Σ_J P(J) · MATP(I, J).
        let h = [p.x, p.y, p.z, 1.0];
        let q: Vec<f64> = (0..4)
            .map(|i| (0..4).map(|j| h[j] * matp[i][j]).sum())
            .collect();
        let r = ours.apply(p);
        assert!(
            (r.x - q[0] / q[3]).abs() < 1e-12 && (r.y - q[1] / q[3]).abs() < 1e-12,
            "{p}: {r} vs {q:?}"
        );
    }
}
