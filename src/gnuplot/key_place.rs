//! `set key below|under|bmargin|outside|rmargin|horizontal`: where a 2D plot's key goes
//! outside the frame (`plot::KeyOutside`).

use crate::plot::KeyOutside;

/// Applies one placement word of `set key` to the outside placement.
pub(super) fn outside_word(place: &mut Option<KeyOutside>, word: &str) {
    let now = *place;
    let horizontal = matches!(now, Some(KeyOutside::Below { horizontal: true }));
    *place = match word {
        "below" | "under" | "bmargin" => Some(KeyOutside::Below { horizontal }),
        "outside" | "rmargin" => match now {
            // `outside` after `below` keeps it below (gnuplot: `set key below` is `outside
            // below`).
            Some(KeyOutside::Below { .. }) => now,
            _ => Some(KeyOutside::Right),
        },
        "horizontal" => match now {
            Some(KeyOutside::Below { .. }) => Some(KeyOutside::Below { horizontal: true }),
            other => other,
        },
        _ => now,
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn placement_words() {
        let mut p = None;
        outside_word(&mut p, "outside");
        assert_eq!(p, Some(KeyOutside::Right));
        outside_word(&mut p, "bmargin");
        outside_word(&mut p, "horizontal");
        assert_eq!(p, Some(KeyOutside::Below { horizontal: true }));
        outside_word(&mut p, "outside");
        assert_eq!(p, Some(KeyOutside::Below { horizontal: true }));
    }
}
