//! Enumerated options: those that exist only on the command line (`clap::ValueEnum`, so
//! `--help` lists their values), and [`choice`], the value parser of the library's own option
//! enums (every [`trazo::Choice`]), with the same help and refusals.

use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::ValueEnum;
use trazo::scene::EdgeSelection;
use trazo::Choice;

/// The value parser of a library option enum: `--help` lists each value with its help (later
/// names of the same value are aliases, hidden from the list), and any other word is refused
/// with the list of names.
pub fn choice<T: Choice + Send + Sync>() -> impl TypedValueParser<Value = T> {
    let mut values: Vec<PossibleValue> = Vec::new();
    let mut seen: Vec<T> = Vec::new();
    for (value, name, help) in T::choices() {
        if seen.contains(value) {
            let at = seen.iter().position(|v| v == value).expect("seen");
            values[at] = values[at].clone().alias(*name);
        } else {
            seen.push(*value);
            values.push(PossibleValue::new(*name).help(*help));
        }
    }
    PossibleValuesParser::new(values).try_map(|name| name.parse::<T>())
}

/// `--edges`: which mesh edges are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EdgesArg {
    /// Feature edges for triangle meshes, every edge for polygon meshes.
    Auto,
    /// Every polygon edge.
    All,
    /// Boundaries, creases and silhouettes.
    Features,
}

impl EdgesArg {
    /// The library's selection (`None` leaves it to the reader), creases at `crease_degrees`.
    pub fn selection(self, crease_degrees: f64) -> Option<EdgeSelection> {
        match self {
            EdgesArg::Auto => None,
            EdgesArg::All => Some(EdgeSelection::All),
            EdgesArg::Features => Some(EdgeSelection::Features { crease_degrees }),
        }
    }
}

/// `trazo sheet --hidden`: hidden edges of the views.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SheetHidden {
    /// Dashed, on their own layer (ISO 128 line type 02).
    Dashed,
    /// Left out.
    None,
}

/// `trazo plot --aspect`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AspectArg {
    /// The frame fills the page (gnuplot's default).
    Fill,
    /// The same scale on x and y (LISTADO 2 and 3).
    Equal,
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;
    use trazo::view::ViewPreset;

    #[derive(Parser)]
    struct Probe {
        #[arg(long, value_parser = choice::<ViewPreset>(), ignore_case = true,
              default_value_t = ViewPreset::Isometric)]
        view: ViewPreset,
    }

    #[test]
    fn library_choices_parse_with_aliases_and_case() {
        let parse = |args: &[&str]| Probe::try_parse_from(args).map(|p| p.view);
        assert_eq!(parse(&["p"]).unwrap(), ViewPreset::Isometric);
        assert_eq!(parse(&["p", "--view", "TOP"]).unwrap(), ViewPreset::Top);
        assert_eq!(
            parse(&["p", "--view", "perspective3"]).unwrap(),
            ViewPreset::Perspective
        );
        let e = parse(&["p", "--view", "sideways"])
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("front") && e.contains("perspective2"), "{e}");
        assert!(
            !e.contains("perspective3"),
            "aliases stay out of the list: {e}"
        );
    }
}
