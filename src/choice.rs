//! Option enums named once: [`choices!`] turns one table of `value => "name": "help"` rows
//! into the enum's `FromStr` (for scene files and library users), its list of names, and, with
//! the `cli` feature, its `clap::ValueEnum` — so `--help` shows every value with its meaning
//! and the command line refuses anything else with the list.

/// Joins names as an English list: `a`, `a or b`, `a, b or c`.
pub(crate) fn or_list(names: &[&str]) -> String {
    match names {
        [] => String::new(),
        [one] => (*one).to_string(),
        [rest @ .., last] => format!("{} or {last}", rest.join(", ")),
    }
}

/// Implements `FromStr`, `NAMES` and (with the `cli` feature) `clap::ValueEnum` for a `Copy`
/// enum from one table. `what` names the option in errors (`invalid units: 'ft': expected mm,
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

        #[cfg(feature = "cli")]
        impl clap::ValueEnum for $ty {
            fn value_variants<'a>() -> &'a [Self] {
                &[$($value),+]
            }

            fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
                Self::NAMES
                    .iter()
                    .find(|(v, _, _)| v == self)
                    .map(|(_, n, h)| clap::builder::PossibleValue::new(*n).help(*h))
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
