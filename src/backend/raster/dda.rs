//! The symmetric DDA of the seed's LISTADO 1 (GENERACIÓN DE VECTORES).

/// Generates the pixels of the segment `(x1, y1)–(x2, y2)` exactly as LISTADO 1 does, calling
/// `pset(i, j)` for every pixel it lights, and returns the number of steps.
///
/// ```text
/// ST = INT(MAX(ABS(DX), ABS(DY))) + 1      DXS = DX / ST   DYS = DY / ST
/// X = X1 + .5   Y = Y1 + .5
/// FOR U = 1 TO ST: PSET (INT(X), INT(Y)): X = X + DXS: Y = Y + DYS: NEXT U
/// PSET (INT(X), INT(Y))                    ' final point
/// ```
///
/// `INT` is BASIC's, rounding towards −∞ (`floor`). The same pixel may be set twice (the
/// listing does not avoid it). Pixel centres are at integer coordinates (see the module docs).
/// A non-finite coordinate, or a segment longer than `u32::MAX` pixels, draws nothing and
/// returns 0: callers clip segments to the frame first.
pub fn dda_line(x1: f64, y1: f64, x2: f64, y2: f64, mut pset: impl FnMut(i64, i64)) -> u64 {
    let dx = x2 - x1;
    let dy = y2 - y1;
    let longest = dx.abs().max(dy.abs());
    if !(longest.is_finite() && x1.is_finite() && y1.is_finite()) || longest >= f64::from(u32::MAX)
    {
        return 0;
    }
    let steps = longest.floor() as u64 + 1;
    let dxs = dx / steps as f64;
    let dys = dy / steps as f64;
    let mut x = x1 + 0.5;
    let mut y = y1 + 0.5;
    for _ in 0..steps {
        pset(x.floor() as i64, y.floor() as i64);
        x += dxs;
        y += dys;
    }
    pset(x.floor() as i64, y.floor() as i64);
    steps
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;

    #[test]
    fn listado_1_test_values() {
        // X1 = 0: Y1 = 30: X2 = 320: Y2 = 170.
        let mut calls = Vec::new();
        let steps = dda_line(0.0, 30.0, 320.0, 170.0, |i, j| calls.push((i, j)));
        assert_eq!(steps, 321, "INT(MAX(320, 140)) + 1");
        assert_eq!(
            calls.len(),
            322,
            "ST pixels in the loop plus the final point"
        );
        // Independent computation in exact integers: after k steps X = 1/2 + 320k/321 and
        // Y = 30 + 1/2 + 140k/321, so INT(X) = floor((321 + 640k) / 642), likewise for Y.
        // (Neither is ever an exact integer, so float accumulation cannot cross a boundary.)
        let expected: Vec<(i64, i64)> = (0..=321i64)
            .map(|k| ((321 + 640 * k) / 642, (60 * 321 + 321 + 280 * k) / 642))
            .collect();
        assert_eq!(calls, expected);
        assert_eq!(calls[0], (0, 30));
        assert_eq!(calls[321], (320, 170));
        // By hand: k = 160 gives X = 160.0016, Y = 100.28; k = 161 gives X = 160.5 − 161/321,
        // i.e. 160.4984 → the same pixel (160, 100) again.
        assert_eq!(calls[160], (160, 100));
        assert_eq!(calls[161], (160, 100));
        let set: BTreeSet<_> = calls.iter().copied().collect();
        assert_eq!(set.len(), 321, "one pixel is set twice");
        // One pixel per column.
        let columns: BTreeSet<_> = set.iter().map(|p| p.0).collect();
        assert_eq!(columns.len(), 321);
    }

    #[test]
    fn steep_and_reversed_lines_have_no_gaps() {
        let cases = [
            (3.2, 0.7, 10.9, 250.3),
            (10.0, 200.0, 9.0, -35.5),
            (-4.0, 7.25, 90.5, 13.0),
            (0.0, 0.0, -33.3, -33.3),
        ];
        for (x1, y1, x2, y2) in cases {
            let mut px = Vec::new();
            dda_line(x1, y1, x2, y2, |i, j| px.push((i, j)));
            for w in px.windows(2) {
                assert!(
                    (w[1].0 - w[0].0).abs() <= 1 && (w[1].1 - w[0].1).abs() <= 1,
                    "8-connected: {w:?}"
                );
            }
            let rows: BTreeSet<i64> = px.iter().map(|p| p.1).collect();
            let (lo, hi) = (
                (y1.min(y2) + 0.5).floor() as i64,
                (y1.max(y2) + 0.5).floor() as i64,
            );
            assert!(
                (lo..=hi).all(|j| rows.contains(&j)),
                "every row has a pixel"
            );
            assert_eq!(
                px[0],
                ((x1 + 0.5).floor() as i64, (y1 + 0.5).floor() as i64)
            );
        }
    }

    #[test]
    fn degenerate_input() {
        let mut n = 0;
        assert_eq!(dda_line(2.0, 2.0, 2.0, 2.0, |_, _| n += 1), 1);
        assert_eq!(n, 2, "a point: loop once plus the final point");
        assert_eq!(dda_line(f64::NAN, 0.0, 1.0, 1.0, |_, _| n += 1), 0);
        assert_eq!(dda_line(0.0, 0.0, 1e300, 1.0, |_, _| n += 1), 0);
        assert_eq!(n, 2);
    }
}
