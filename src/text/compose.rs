//! Glyphs composed from a font's own strokes for characters outside its file: `×`, `±`, `°`,
//! the diameter sign, `¿`, `¡` and the accented Latin-1 letters.

use super::glyph::{Glyph, GlyphTable};
use crate::geom::Point2;

#[derive(Clone, Copy)]
enum Accent {
    Acute,
    Grave,
    Circumflex,
    Diaeresis,
    Tilde,
    Cedilla,
}

/// Latin-1 letters composed from a base letter and an accent.
const ACCENTED: &[(char, char, Accent)] = {
    use Accent::*;
    &[
        ('á', 'a', Acute),
        ('é', 'e', Acute),
        ('í', 'i', Acute),
        ('ó', 'o', Acute),
        ('ú', 'u', Acute),
        ('ý', 'y', Acute),
        ('Á', 'A', Acute),
        ('É', 'E', Acute),
        ('Í', 'I', Acute),
        ('Ó', 'O', Acute),
        ('Ú', 'U', Acute),
        ('Ý', 'Y', Acute),
        ('à', 'a', Grave),
        ('è', 'e', Grave),
        ('ì', 'i', Grave),
        ('ò', 'o', Grave),
        ('ù', 'u', Grave),
        ('À', 'A', Grave),
        ('È', 'E', Grave),
        ('Ì', 'I', Grave),
        ('Ò', 'O', Grave),
        ('Ù', 'U', Grave),
        ('â', 'a', Circumflex),
        ('ê', 'e', Circumflex),
        ('î', 'i', Circumflex),
        ('ô', 'o', Circumflex),
        ('û', 'u', Circumflex),
        ('Â', 'A', Circumflex),
        ('Ê', 'E', Circumflex),
        ('Î', 'I', Circumflex),
        ('Ô', 'O', Circumflex),
        ('Û', 'U', Circumflex),
        ('ä', 'a', Diaeresis),
        ('ë', 'e', Diaeresis),
        ('ï', 'i', Diaeresis),
        ('ö', 'o', Diaeresis),
        ('ü', 'u', Diaeresis),
        ('ÿ', 'y', Diaeresis),
        ('Ä', 'A', Diaeresis),
        ('Ë', 'E', Diaeresis),
        ('Ï', 'I', Diaeresis),
        ('Ö', 'O', Diaeresis),
        ('Ü', 'U', Diaeresis),
        ('ñ', 'n', Tilde),
        ('Ñ', 'N', Tilde),
        ('ã', 'a', Tilde),
        ('õ', 'o', Tilde),
        ('Ã', 'A', Tilde),
        ('Õ', 'O', Tilde),
        ('ç', 'c', Cedilla),
        ('Ç', 'C', Cedilla),
    ]
};

pub(super) fn extras(font: &GlyphTable) -> Vec<(char, Glyph)> {
    let mut extra = Vec::new();
    let line = |pts: &[(f64, f64)]| pts.iter().map(|&(x, y)| Point2::new(x, y)).collect();
    let (cap, base) = (font.cap_line(), font.baseline());
    let mid = (cap + base) / 2.0;
    if let Some(plus) = font.direct('+') {
        let (l, r) = (plus.left, plus.right);
        let h = 0.3 * (base - cap);
        extra.push((
            '×',
            Glyph {
                left: l,
                right: r,
                strokes: vec![
                    line(&[(-h, mid - h), (h, mid + h)]),
                    line(&[(h, mid - h), (-h, mid + h)]),
                ],
            },
        ));
        let a = 0.43 * (base - cap);
        extra.push((
            '±',
            Glyph {
                left: l,
                right: r,
                strokes: vec![
                    line(&[(0.0, mid - a), (0.0, mid + 0.33 * a)]),
                    line(&[(-a, mid - 0.33 * a), (a, mid - 0.33 * a)]),
                    line(&[(-a, base), (a, base)]),
                ],
            },
        ));
    }
    let r = 0.15 * (base - cap);
    let circle = |cx: f64, cy: f64, r: f64| -> Vec<Point2> {
        (0..=12)
            .map(|k| {
                let t = std::f64::consts::TAU * f64::from(k % 12) / 12.0;
                Point2::new(cx + r * t.cos(), cy - r * t.sin())
            })
            .collect()
    };
    extra.push((
        '°',
        Glyph {
            left: -2.0 * r - 2.0,
            right: 2.0 * r + 2.0,
            strokes: vec![circle(0.0, cap + r, r)],
        },
    ));
    for (c, base_char) in [('Ø', 'O'), ('ø', 'o'), ('⌀', 'O')] {
        if let Some(o) = font.direct(base_char) {
            let mut g = o.clone();
            let (lo, hi) = ink_box(o);
            g.strokes
                .push(line(&[(lo.x - 1.0, hi.y + 1.0), (hi.x + 1.0, lo.y - 1.0)]));
            extra.push((c, g));
        }
    }
    for (c, base_char) in [('¿', '?'), ('¡', '!')] {
        if let Some(g) = font.direct(base_char) {
            // Half-turn about the middle of the cap height, so it spans the same band.
            let mut turned = g.clone();
            for p in turned.strokes.iter_mut().flatten() {
                *p = Point2::new(-p.x, 2.0 * mid - p.y);
            }
            extra.push((c, turned));
        }
    }
    for &(c, base_char, accent) in ACCENTED {
        if let Some(g) = font.direct(base_char) {
            extra.push((c, accented(font, g, base_char, accent)));
        }
    }
    extra.sort_by_key(|e| e.0);
    extra
}

fn accented(font: &GlyphTable, base: &Glyph, base_char: char, accent: Accent) -> Glyph {
    let mut g = base.clone();
    if base_char == 'i' {
        // Dotless i: keep only the strokes that reach down to the baseline (the stem).
        let near_base = font.baseline() - 1.0;
        g.strokes.retain(|s| s.iter().any(|p| p.y >= near_base));
    }
    let top = g
        .strokes
        .iter()
        .flatten()
        .map(|p| p.y)
        .fold(font.baseline(), f64::min);
    let cx = 0.0;
    let y0 = top - 2.0; // bottom of the accent (y down)
    let line = |pts: &[(f64, f64)]| -> Vec<Point2> {
        pts.iter()
            .map(|&(x, y)| Point2::new(cx + x, y0 + y))
            .collect()
    };
    let dot = |x: f64| {
        line(&[
            (x, -2.0),
            (x - 1.0, -1.0),
            (x, 0.0),
            (x + 1.0, -1.0),
            (x, -2.0),
        ])
    };
    let marks = match accent {
        Accent::Acute => vec![line(&[(-1.0, 0.0), (2.0, -4.0)])],
        Accent::Grave => vec![line(&[(1.0, 0.0), (-2.0, -4.0)])],
        Accent::Circumflex => vec![line(&[(-3.0, 0.0), (0.0, -3.0), (3.0, 0.0)])],
        Accent::Diaeresis => vec![dot(-2.5), dot(2.5)],
        Accent::Tilde => vec![line(&[
            (-4.0, 0.0),
            (-3.0, -2.0),
            (-1.0, -2.0),
            (1.0, 0.0),
            (3.0, 0.0),
            (4.0, -2.0),
        ])],
        Accent::Cedilla => {
            let b = font.baseline();
            vec![[
                (0.0, b),
                (0.0, b + 2.0),
                (1.5, b + 2.5),
                (1.5, b + 3.5),
                (-1.0, b + 4.0),
            ]
            .iter()
            .map(|&(x, y)| Point2::new(x, y))
            .collect()]
        }
    };
    g.strokes.extend(marks);
    g
}

/// Ink bounding box of a glyph (font units); the origin for a glyph without strokes.
fn ink_box(g: &Glyph) -> (Point2, Point2) {
    let mut pts = g.strokes.iter().flatten();
    let Some(first) = pts.next() else {
        return (Point2::ZERO, Point2::ZERO);
    };
    pts.fold((*first, *first), |(lo, hi), p| (lo.min(*p), hi.max(*p)))
}
