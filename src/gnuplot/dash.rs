//! gnuplot's dash types (`dt N`, `dt "-."`, `dt (a, b, …)`, `dt solid`) as dash patterns in
//! page millimetres, measured against gnuplot 5.4's svg terminal (its `stroke-dasharray` at
//! `lw 1`, in pixels of 1/96 inch, scaled by the line width as gnuplot scales them).

/// At most this many lengths in a pattern (gnuplot's `DASHPATTERN_LENGTH`).
const MAX: usize = 8;

/// A dash pattern in gnuplot's dash units (one unit is half an svg pixel at `lw 1`); no
/// lengths: a solid line.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct DashType {
    len: usize,
    lengths: [f64; MAX],
}

impl DashType {
    /// A solid line (`dt 1`, `dt solid`).
    pub fn solid() -> Self {
        Self::default()
    }

    fn of(lengths: &[f64]) -> Self {
        let mut d = Self {
            len: lengths.len().min(MAX),
            ..Self::default()
        };
        d.lengths[..d.len].copy_from_slice(&lengths[..d.len]);
        d
    }

    /// gnuplot's dash type `n` (1 solid; 2–5 its four patterns, repeating from 6 on as 1–5;
    /// 0 its dotted axis pattern).
    pub fn numbered(n: usize) -> Self {
        match n {
            0 => Self::of(&[4.0, 8.0]),
            n => match (n - 1) % 5 {
                1 => Self::of(&[5.0, 8.0]),
                2 => Self::of(&[2.0, 4.0]),
                3 => Self::of(&[8.0, 4.0, 2.0, 4.0]),
                4 => Self::of(&[9.0, 4.0, 1.0, 4.0, 1.0, 4.0]),
                _ => Self::solid(),
            },
        }
    }

    /// A pattern string of `.` (a dot and a short gap), `-` (a dash and a gap), `_` (a long
    /// dash and a gap) and spaces (each a longer gap); `None` for any other character, an
    /// empty pattern or one longer than 8 lengths (gnuplot then draws the line solid).
    pub fn from_string(text: &str) -> Option<Self> {
        let mut lengths: Vec<f64> = Vec::new();
        let mut leading_gap = 0.0;
        for ch in text.chars() {
            match ch {
                '.' => lengths.extend([2.0, 5.0]),
                '-' => lengths.extend([10.0, 10.0]),
                '_' => lengths.extend([20.0, 10.0]),
                ' ' => match lengths.last_mut() {
                    Some(gap) => *gap += 10.0,
                    None => leading_gap += 10.0,
                },
                _ => return None,
            }
        }
        if let Some(gap) = lengths.last_mut() {
            *gap += leading_gap;
        }
        (!lengths.is_empty() && lengths.len() <= MAX).then(|| Self::of(&lengths))
    }

    /// `(a, b, …)`: dash and gap lengths in dash units; `None` unless there are 2 to 8 of
    /// them, an even number, none negative and one positive (gnuplot then draws the line
    /// solid).
    pub fn from_lengths(lengths: &[f64]) -> Option<Self> {
        let fine = (2..=MAX).contains(&lengths.len())
            && lengths.len() % 2 == 0
            && lengths.iter().all(|v| v.is_finite() && *v >= 0.0)
            && lengths.iter().any(|v| *v > 0.0);
        fine.then(|| Self::of(lengths))
    }

    /// The pattern in page mm for a line `width` times the default one (empty: solid).
    pub fn mm(&self, width: f64) -> Vec<f64> {
        const UNIT_MM: f64 = 0.5 * 25.4 / 96.0;
        self.lengths[..self.len]
            .iter()
            .map(|v| v * UNIT_MM * width)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The svg terminal's `stroke-dasharray` of gnuplot 5.4 at `lw 1`, in pixels.
    fn px(d: DashType) -> Vec<f64> {
        d.mm(1.0).iter().map(|v| v * 96.0 / 25.4).collect()
    }

    fn close(a: Vec<f64>, b: &[f64]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9)
    }

    #[test]
    fn numbered_types_as_gnuplots_svg() {
        assert!(px(DashType::numbered(1)).is_empty());
        assert!(close(px(DashType::numbered(2)), &[2.5, 4.0]));
        assert!(close(px(DashType::numbered(3)), &[1.0, 2.0]));
        assert!(close(px(DashType::numbered(4)), &[4.0, 2.0, 1.0, 2.0]));
        assert!(close(
            px(DashType::numbered(5)),
            &[4.5, 2.0, 0.5, 2.0, 0.5, 2.0]
        ));
        assert!(px(DashType::numbered(6)).is_empty());
        assert!(close(px(DashType::numbered(7)), &[2.5, 4.0]));
        assert!(close(px(DashType::numbered(0)), &[2.0, 4.0]));
    }

    #[test]
    fn strings_and_lengths_as_gnuplots_svg() {
        let s = |t: &str| px(DashType::from_string(t).unwrap());
        assert!(close(s(".-_"), &[1.0, 2.5, 5.0, 5.0, 10.0, 5.0]));
        assert!(close(s(" - "), &[5.0, 15.0]));
        assert!(close(s("- "), &[5.0, 10.0]));
        assert!(close(s("--"), &[5.0, 5.0, 5.0, 5.0]));
        assert!(close(s("."), &[1.0, 2.5]));
        assert_eq!(DashType::from_string("-x"), None);
        assert_eq!(DashType::from_string(""), None);
        assert_eq!(DashType::from_string("....."), None);
        let l = DashType::from_lengths(&[10.0, 5.0]).unwrap();
        assert!(close(px(l), &[5.0, 2.5]));
        assert!(close(
            DashType::numbered(2).mm(2.0),
            &[5.0 * 25.4 / 96.0, 8.0 * 25.4 / 96.0]
        ));
        assert_eq!(DashType::from_lengths(&[10.0, 5.0, 2.0]), None);
        assert_eq!(DashType::from_lengths(&[0.0, 0.0]), None);
    }
}
