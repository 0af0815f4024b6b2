//! The one parser of a gnuplot range, shared by `plot`, `table` and `splot`: `min:max` or
//! `[min:max]`, each bound an expression (`-2*pi:2*pi`, `[0:pi]`, `x>0 ? 1 : 2:5`).

use super::Context;
use crate::error::{Error, Result};

/// Splits `min:max` at the colon that is not part of a `?:` or inside parentheses, evaluates
/// both bounds in `ctx`. An expression error points at its column in the whole range text.
pub fn parse_range(what: &'static str, text: &str, ctx: &mut Context) -> Result<(f64, f64)> {
    let inner = text
        .trim()
        .strip_prefix('[')
        .and_then(|t| t.strip_suffix(']'))
        .map(|inner| (inner, text.find('[').map_or(0, |i| i + 1)))
        .unwrap_or((text, 0));
    let (body, offset) = inner;
    let (mut depth, mut questions) = (0i32, 0usize);
    let mut split = None;
    for (i, c) in body.char_indices() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            '?' => questions += 1,
            ':' if questions > 0 => questions -= 1,
            ':' if depth == 0 => {
                split = Some(i);
                break;
            }
            _ => {}
        }
    }
    let Some(colon) = split else {
        return Err(Error::invalid(
            what,
            format!("'{text}': expected min:max, for example -2*pi:2*pi"),
        ));
    };
    let eval = |ctx: &mut Context, part: &str, start: usize| -> Result<f64> {
        let value = ctx.eval(part).map_err(|e| match e {
            Error::Expression {
                column, message, ..
            } => {
                let before = text[..offset + start].chars().count();
                Error::expression(text, before + column, message)
            }
            other => other,
        })?;
        if value.is_finite() {
            Ok(value)
        } else {
            Err(Error::invalid(
                what,
                format!("'{}' is {value}, not a finite number", part.trim()),
            ))
        }
    };
    let min = eval(ctx, &body[..colon], 0)?;
    let max = eval(ctx, &body[colon + 1..], colon + 1)?;
    Ok((min, max))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_split_at_the_right_colon() {
        let mut ctx = Context::new();
        let pi = std::f64::consts::PI;
        assert_eq!(
            parse_range("x", "-2*pi:2*pi", &mut ctx).unwrap(),
            (-2.0 * pi, 2.0 * pi)
        );
        assert_eq!(parse_range("x", "[0:pi]", &mut ctx).unwrap(), (0.0, pi));
        assert_eq!(
            parse_range("x", "pi>3 ? 1 : 2:5", &mut ctx).unwrap(),
            (1.0, 5.0)
        );
        assert_eq!(parse_range("x", "(1?2:3):4", &mut ctx).unwrap(), (2.0, 4.0));
        assert!(parse_range("x", "1", &mut ctx).is_err());
        assert!(parse_range("x", "0:1/0", &mut ctx).is_err());
        match parse_range("x", "[0:pj]", &mut ctx) {
            Err(Error::Expression { column, .. }) => assert_eq!(column, 4),
            other => panic!("{other:?}"),
        }
    }
}
