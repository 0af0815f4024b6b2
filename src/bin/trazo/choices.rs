//! Enumerated options that exist only on the command line (`clap::ValueEnum`, so `--help`
//! lists their values); the library's own option enums implement `ValueEnum` themselves.

use clap::ValueEnum;
use trazo::scene::EdgeSelection;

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
