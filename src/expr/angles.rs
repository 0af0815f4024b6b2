//! gnuplot's `set angles degrees`: the trigonometric built-ins taking (`sin`, `cos`, `tan`) or
//! giving (`asin`, `acos`, `atan`, `atan2`, `arg`) angles in degrees instead of radians, as
//! the [`Context`](super::Context) flag [`angles_degrees`](super::Context::angles_degrees)
//! asks. Complex arguments keep radians (the degree versions are real functions).

use super::builtins::{builtin, Builtin};

/// The built-in `name`, in degrees when `degrees` for the functions of angles.
pub(crate) fn builtin_in(name: &str, degrees: bool) -> Option<Builtin> {
    use Builtin::*;
    if !degrees {
        return builtin(name);
    }
    Some(match name {
        "sin" => F1(|x| x.to_radians().sin()),
        "cos" => F1(|x| x.to_radians().cos()),
        "tan" => F1(|x| x.to_radians().tan()),
        "asin" => F1(|x| x.asin().to_degrees()),
        "acos" => F1(|x| x.acos().to_degrees()),
        "atan" => F1(|x| x.atan().to_degrees()),
        "atan2" => F2(|y, x| y.atan2(x).to_degrees()),
        // The argument of a real: 0 or 180 degrees.
        "arg" => F1(|x| if x < 0.0 { 180.0 } else { 0.0 }),
        _ => return builtin(name),
    })
}

/// Whether `name` is one of the built-ins `set angles degrees` changes.
pub(crate) fn takes_angles(name: &str) -> bool {
    matches!(
        name,
        "sin" | "cos" | "tan" | "asin" | "acos" | "atan" | "atan2" | "arg"
    )
}

#[cfg(test)]
mod tests {
    use super::super::Context;

    /// Values gnuplot 5.4 prints after `set angles degrees`: `sin(30)` 0.5, `acos(0)` 90,
    /// `atan2(1,1)` 45; radians again after `set angles radians`.
    #[test]
    fn degrees_as_gnuplot_takes_them() {
        let mut ctx = Context::new();
        ctx.set_angles_degrees(true);
        let eval = |ctx: &mut Context, t: &str| ctx.eval(t).unwrap();
        assert!((eval(&mut ctx, "sin(30)") - 0.5).abs() < 1e-15);
        assert!((eval(&mut ctx, "cos(60)") - 0.5).abs() < 1e-15);
        assert!((eval(&mut ctx, "acos(0)") - 90.0).abs() < 1e-12);
        assert!((eval(&mut ctx, "atan2(1,1)") - 45.0).abs() < 1e-12);
        ctx.define("f(t) = tan(t)").unwrap();
        let f = ctx.compile("f(x)", &["x"]).unwrap();
        assert!((f.eval(&[45.0]) - 1.0).abs() < 1e-12);
        ctx.set_angles_degrees(false);
        assert!((eval(&mut ctx, "sin(pi/2)") - 1.0).abs() < 1e-15);
        assert!(ctx.compile("f(x)", &["x"]).unwrap().eval(&[45.0]) < 1.7);
    }
}
