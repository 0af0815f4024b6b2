//! Generic font families mapped to installed ones, as a browser does.
//!
//! An SVG names `font-family="sans-serif"` (Inkscape's default), `serif`, `monospace`,
//! `cursive` or `fantasy` and expects the system's choice. usvg's font database answers those
//! with Windows names (Arial, Times New Roman, Courier New), which a Linux machine seldom has, so
//! such text vanished although fonts were installed. Here each generic family is pointed at an
//! installed family: the first of a list of common ones that is installed (DejaVu, Liberation,
//! Noto … — what fontconfig picks on the usual distributions), else any installed family of the
//! right kind (a name with "Sans", "Serif", a monospaced face), else any family at all, so that
//! text is drawn in some font rather than dropped. The default font (an element without
//! `font-family`) is the serif one, as in browsers.

use usvg::fontdb::Database;

/// A generic family and the installed families tried for it, in order.
struct Generic {
    kind: Kind,
    preferred: &'static [&'static str],
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    SansSerif,
    Serif,
    Monospace,
    Cursive,
    Fantasy,
}

const GENERICS: [Generic; 5] = [
    Generic {
        kind: Kind::SansSerif,
        preferred: &[
            "DejaVu Sans",
            "Liberation Sans",
            "Noto Sans",
            "Arial",
            "Helvetica",
            "Nimbus Sans",
            "FreeSans",
            "Cantarell",
        ],
    },
    Generic {
        kind: Kind::Serif,
        preferred: &[
            "DejaVu Serif",
            "Liberation Serif",
            "Noto Serif",
            "Times New Roman",
            "Nimbus Roman",
            "FreeSerif",
        ],
    },
    Generic {
        kind: Kind::Monospace,
        preferred: &[
            "DejaVu Sans Mono",
            "Liberation Mono",
            "Noto Sans Mono",
            "Courier New",
            "Nimbus Mono PS",
            "FreeMono",
        ],
    },
    Generic {
        kind: Kind::Cursive,
        preferred: &["Comic Sans MS", "URW Chancery L", "Z003"],
    },
    Generic {
        kind: Kind::Fantasy,
        preferred: &["Impact", "URW Bookman"],
    },
];

/// An installed family: its name and whether its faces are monospaced.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Installed {
    name: String,
    monospaced: bool,
}

/// Points each generic family of `db` at an installed family (see the module docs) and returns
/// the serif choice, for the default font; `None` when no font is installed.
pub(crate) fn map_generic_families(db: &mut Database) -> Option<String> {
    let mut installed: Vec<Installed> = db
        .faces()
        .filter_map(|face| {
            let (name, _) = face.families.first()?;
            Some(Installed {
                name: name.clone(),
                monospaced: face.monospaced,
            })
        })
        .collect();
    installed.sort_by(|a, b| a.name.cmp(&b.name));
    installed.dedup_by(|a, b| a.name == b.name);
    let mut serif = None;
    for generic in &GENERICS {
        let Some(name) = choose(&installed, generic) else {
            continue;
        };
        match generic.kind {
            Kind::SansSerif => db.set_sans_serif_family(name.clone()),
            Kind::Serif => {
                db.set_serif_family(name.clone());
                serif = Some(name);
            }
            Kind::Monospace => db.set_monospace_family(name.clone()),
            Kind::Cursive => db.set_cursive_family(name.clone()),
            Kind::Fantasy => db.set_fantasy_family(name.clone()),
        }
    }
    serif
}

/// The installed family for `generic`: a preferred one, else one of its kind, else the first.
fn choose(installed: &[Installed], generic: &Generic) -> Option<String> {
    let has = |name: &str| installed.iter().any(|f| f.name.eq_ignore_ascii_case(name));
    if let Some(name) = generic.preferred.iter().find(|n| has(n)) {
        return Some((*name).to_string());
    }
    let of_kind = |f: &&Installed| {
        let lower = f.name.to_ascii_lowercase();
        match generic.kind {
            Kind::SansSerif => lower.contains("sans") && !f.monospaced,
            Kind::Serif => lower.contains("serif") && !lower.contains("sans") && !f.monospaced,
            Kind::Monospace => f.monospaced || lower.contains("mono"),
            Kind::Cursive | Kind::Fantasy => false,
        }
    };
    installed
        .iter()
        .find(of_kind)
        .or_else(|| installed.first())
        .map(|f| f.name.clone())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fonts(list: &[(&str, bool)]) -> Vec<Installed> {
        list.iter()
            .map(|(name, monospaced)| Installed {
                name: (*name).to_string(),
                monospaced: *monospaced,
            })
            .collect()
    }

    fn pick(installed: &[Installed], kind: Kind) -> Option<String> {
        let generic = GENERICS.iter().find(|g| g.kind == kind).unwrap();
        choose(installed, generic)
    }

    #[test]
    fn the_usual_families_are_preferred() {
        let debian = fonts(&[
            ("Cantarell", false),
            ("DejaVu Sans", false),
            ("DejaVu Sans Mono", true),
            ("DejaVu Serif", false),
        ]);
        assert_eq!(
            pick(&debian, Kind::SansSerif).as_deref(),
            Some("DejaVu Sans")
        );
        assert_eq!(pick(&debian, Kind::Serif).as_deref(), Some("DejaVu Serif"));
        assert_eq!(
            pick(&debian, Kind::Monospace).as_deref(),
            Some("DejaVu Sans Mono")
        );
    }

    #[test]
    fn without_a_usual_family_one_of_the_kind_then_any_is_taken() {
        let odd = fonts(&[
            ("Acme Grotesk", false),
            ("Zed Sans", false),
            ("Type Mono", true),
        ]);
        assert_eq!(pick(&odd, Kind::SansSerif).as_deref(), Some("Zed Sans"));
        assert_eq!(pick(&odd, Kind::Monospace).as_deref(), Some("Type Mono"));
        // No serif installed: text is drawn in the first family rather than dropped.
        assert_eq!(pick(&odd, Kind::Serif).as_deref(), Some("Acme Grotesk"));
        assert_eq!(pick(&odd, Kind::Cursive).as_deref(), Some("Acme Grotesk"));
        assert_eq!(pick(&[], Kind::SansSerif), None);
    }

    #[test]
    fn the_database_answers_generic_names_with_installed_families() {
        let mut db = Database::new();
        db.load_system_fonts();
        if db.faces().next().is_none() {
            assert!(
                std::env::var_os("CI").is_none(),
                "fonts are installed under CI (.ci/run installs fonts-dejavu-core)"
            );
            return;
        }
        let serif = map_generic_families(&mut db).expect("a font is installed");
        for family in [
            usvg::fontdb::Family::SansSerif,
            usvg::fontdb::Family::Serif,
            usvg::fontdb::Family::Monospace,
        ] {
            let query = usvg::fontdb::Query {
                families: &[family],
                ..Default::default()
            };
            assert!(db.query(&query).is_some(), "{family:?} finds a face");
        }
        let name = usvg::fontdb::Family::Name(&serif);
        let query = usvg::fontdb::Query {
            families: &[name],
            ..Default::default()
        };
        assert!(db.query(&query).is_some());
    }
}
