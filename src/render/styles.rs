//! The output styles of a screen scene: each (layer, pen) pair once, in order of first use.

use crate::drawing::Pen;

/// A style index: where a primitive goes in the drawing (its layer and pen).
pub type StyleId = u32;

/// The (layer, pen) pairs of a scene, each once, in order of first use. Every front-end (line
/// renderer, painter, `splot`) registers its styles here, so layers come out in the same order
/// whatever builds the scene.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Styles {
    list: Vec<(String, Pen)>,
}

impl Styles {
    /// The index of `(layer, pen)`, added at the end when new.
    pub fn index(&mut self, layer: &str, pen: &Pen) -> StyleId {
        match self.list.iter().position(|(l, p)| l == layer && p == pen) {
            Some(i) => i as StyleId,
            None => {
                self.list.push((layer.to_string(), pen.clone()));
                (self.list.len() - 1) as StyleId
            }
        }
    }

    /// The first style drawn on `layer`, if any.
    pub fn find_layer(&self, layer: &str) -> Option<StyleId> {
        self.list
            .iter()
            .position(|(l, _)| l == layer)
            .map(|i| i as StyleId)
    }

    /// The layer and pen of a style.
    ///
    /// # Panics
    /// When `id` was not returned by [`Styles::index`] of this set.
    pub fn get(&self, id: StyleId) -> (&str, &Pen) {
        let (l, p) = &self.list[id as usize];
        (l, p)
    }

    /// Every style in order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, &Pen)> {
        self.list.iter().map(|(l, p)| (l.as_str(), p))
    }

    /// How many styles.
    pub fn len(&self) -> usize {
        self.list.len()
    }

    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.list.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_pair_once_in_order_of_first_use() {
        let mut s = Styles::default();
        let thin = Pen::default();
        let wide = Pen {
            width: 0.7,
            ..Pen::default()
        };
        assert_eq!(s.index("a", &thin), 0);
        assert_eq!(s.index("b", &thin), 1);
        assert_eq!(s.index("a", &thin), 0);
        assert_eq!(s.index("a", &wide), 2, "another pen is another style");
        assert_eq!(s.find_layer("a"), Some(0));
        assert_eq!(s.find_layer("c"), None);
        assert_eq!(s.get(1).0, "b");
        assert_eq!(s.len(), 3);
    }
}
