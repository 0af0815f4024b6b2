//! Option enums named once: [`choices!`] turns one table of `value => "name": "help"` rows
//! into the enum's `FromStr` (for scene files and library users), `Display`, its list of names
//! and the [`Choice`] trait, from which a command line builds its value parser — so `--help`
//! shows every value with its meaning and refuses anything else with the list.

/// An option with a fixed set of named values (a view preset, a hidden-line mode, units …).
///
/// A front end (the `trazo` command line) lists [`Choice::choices`] in its help and parses a
/// name with `FromStr`; the library never depends on a particular argument parser.
///
/// # Examples
///
/// ```
/// use trazo::{Choice, HiddenMode};
///
/// let names: Vec<&str> = HiddenMode::choices().iter().map(|(_, name, _)| *name).collect();
/// assert_eq!(names, ["remove", "dashed", "none"]);
/// assert_eq!("dashed".parse::<HiddenMode>()?, HiddenMode::Dashed);
/// # Ok::<(), trazo::Error>(())
/// ```
pub trait Choice:
    Copy + PartialEq + std::fmt::Display + std::str::FromStr<Err = crate::Error> + 'static
{
    /// Every value with its name and a line of help, in the order a help text lists them. A
    /// value listed again under another name has an alias (the first name is the one written).
    fn choices() -> &'static [(Self, &'static str, &'static str)];
}

/// Joins names as an English list: `a`, `a or b`, `a, b or c`.
pub(crate) fn or_list(names: &[&str]) -> String {
    match names {
        [] => String::new(),
        [one] => (*one).to_string(),
        [rest @ .., last] => format!("{} or {last}", rest.join(", ")),
    }
}

/// Implements `FromStr`, `NAMES` and [`Choice`] for a `Copy` enum from one table (`Display`
/// is the enum's own, or [`choices!`]'s with `display` after the table). `what` names the option in errors (`invalid units: 'ft': expected mm,
/// cm, m or in`).
macro_rules! choices {
    ($ty:ty, $what:literal, [$($value:expr => $name:literal: $help:literal),+ $(,)?]) => {
        impl $ty {
            /// Every value with its name and a line of help, in the order `--help` lists them.
            pub const NAMES: &'static [($ty, &'static str, &'static str)] =
                &[$(($value, $name, $help)),+];

            /// The name this value is written with.
            pub fn name(&self) -> &'static str {
                Self::NAMES
                    .iter()
                    .find(|(v, _, _)| v == self)
                    .map_or("", |(_, n, _)| n)
            }
        }

        impl std::str::FromStr for $ty {
            type Err = $crate::Error;

            fn from_str(s: &str) -> $crate::Result<Self> {
                Self::NAMES
                    .iter()
                    .find(|(_, n, _)| *n == s)
                    .map(|(v, _, _)| *v)
                    .ok_or_else(|| {
                        let names: Vec<&str> = Self::NAMES.iter().map(|(_, n, _)| *n).collect();
                        $crate::Error::invalid(
                            $what,
                            format!("'{s}': expected {}", $crate::choice::or_list(&names)),
                        )
                    })
            }
        }

        impl $crate::choice::Choice for $ty {
            fn choices() -> &'static [(Self, &'static str, &'static str)] {
                Self::NAMES
            }
        }
    };
    ($ty:ty, $what:literal, [$($rows:tt)+], display) => {
        $crate::choice::choices!($ty, $what, [$($rows)+]);

        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}

pub(crate) use choices;

#[cfg(test)]
mod tests {
    use super::or_list;

    #[test]
    fn lists_read_as_english() {
        assert_eq!(or_list(&["a"]), "a");
        assert_eq!(or_list(&["a", "b"]), "a or b");
        assert_eq!(or_list(&["mm", "cm", "m", "in"]), "mm, cm, m or in");
    }
}
