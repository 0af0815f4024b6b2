//! Single-stroke vector text: labels, tick labels and titles a pen plotter can draw.
//!
//! Text becomes polylines drawn with the Hershey Roman Simplex font (`futural.jhf` from Debian's
//! `hershey-fonts-data`, committed beside this file with its attribution in `HERSHEY-LICENSE`).
//! The `.jhf` parser is [`StrokeFont::from_jhf`]; the built-in font is parsed once, lazily, by
//! [`StrokeFont::roman_simplex`].
//!
//! ```
//! use trazo::text::{Anchor, StrokeFont};
//! use trazo::geom::Point2;
//! let font = StrokeFont::roman_simplex();
//! let lines = font.layout("x = 2", 3.5, Point2::new(10.0, 20.0), Anchor::CENTRE, 0.0).unwrap();
//! assert!(!lines.is_empty());
//! ```
//!
//! Characters: printable ASCII from the font; see [`StrokeFont::glyph_for`] for the non-ASCII
//! characters that are mapped or composed, and the placeholder used for the rest.

mod anchor;
mod compose;
mod glyph;
mod jhf;
mod stroke_font;

pub use anchor::{Anchor, HAlign, VAlign};
pub use glyph::Glyph;
pub use stroke_font::StrokeFont;
