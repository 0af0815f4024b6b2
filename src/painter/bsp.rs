//! [`BspTree`]: a binary space partition of screen-space polygons and its back-to-front order.
//!
//! Screen space `(x, y, depth)` is a projective image of world space, so every view, perspective
//! included, is a parallel view along +depth there, and the viewer sits at depth −∞. Each node
//! holds one polygon's plane and the polygons lying in it; polygons crossing the plane are split.
//! Painting the far subtree, then the node, then the near subtree gives an order in which
//! nothing is painted before something it hides — for any arrangement, including cyclic
//! overlap and faces that pierce each other (both are split where needed).
//!
//! The splitting plane of a node is chosen among the first [`CANDIDATES`] polygons of the node's
//! list as the one that cuts fewest others (ties: the earliest), which keeps fragments down on
//! meshes at a small constant cost. Build and traversal use explicit stacks (no recursion depth
//! limit), and everything runs in list order, so the result is deterministic.

use super::polygon::{ScreenPolygon, Side, SplitPlane};

/// How many candidate splitters are tried per node.
pub const CANDIDATES: usize = 6;

struct Node {
    plane: SplitPlane,
    coplanar: Vec<ScreenPolygon>,
    front: Option<usize>,
    back: Option<usize>,
}

/// A BSP tree over screen-space polygons.
pub struct BspTree {
    nodes: Vec<Node>,
    root: Option<usize>,
    /// Polygons without area (seen edge-on or degenerate): they hide nothing and are painted
    /// first.
    flat: Vec<ScreenPolygon>,
    splits: usize,
}

impl BspTree {
    /// Builds the tree; `eps` is the distance within which a point counts as on a plane.
    pub fn build(polygons: Vec<ScreenPolygon>, eps: f64) -> Self {
        let mut tree = BspTree {
            nodes: Vec::new(),
            root: None,
            flat: Vec::new(),
            splits: 0,
        };
        let mut planar = Vec::with_capacity(polygons.len());
        for p in polygons {
            match p.plane() {
                Some(plane) => planar.push((p, plane)),
                None => tree.flat.push(p),
            }
        }
        // Work items: a list of polygons and the slot that will point to its subtree.
        enum Slot {
            Root,
            Front(usize),
            Back(usize),
        }
        let mut work = vec![(planar, Slot::Root)];
        while let Some((list, slot)) = work.pop() {
            if list.is_empty() {
                continue;
            }
            let pick = choose_splitter(&list, eps);
            let plane = list[pick].1;
            let mut coplanar = Vec::new();
            let (mut front, mut back) = (Vec::new(), Vec::new());
            for (k, (poly, own)) in list.into_iter().enumerate() {
                if k == pick {
                    coplanar.push(poly);
                    continue;
                }
                match poly.classify(&plane, eps) {
                    Side::Coplanar => coplanar.push(poly),
                    Side::Front => front.push((poly, own)),
                    Side::Back => back.push((poly, own)),
                    Side::Split(f, b) => {
                        tree.splits += 1;
                        front.push((f, own));
                        back.push((b, own));
                    }
                }
            }
            let id = tree.nodes.len();
            tree.nodes.push(Node {
                plane,
                coplanar,
                front: None,
                back: None,
            });
            match slot {
                Slot::Root => tree.root = Some(id),
                Slot::Front(parent) => tree.nodes[parent].front = Some(id),
                Slot::Back(parent) => tree.nodes[parent].back = Some(id),
            }
            // Back pushed last is built first; the order only affects node numbering.
            work.push((front, Slot::Front(id)));
            work.push((back, Slot::Back(id)));
        }
        tree
    }

    /// Number of polygon splits made while building.
    pub fn splits(&self) -> usize {
        self.splits
    }

    /// The polygons (fragments) in painting order: farthest first, for a viewer at depth −∞.
    pub fn back_to_front(self) -> Vec<ScreenPolygon> {
        enum Step {
            Visit(usize),
            Emit(usize),
        }
        let BspTree {
            mut nodes,
            root,
            flat,
            ..
        } = self;
        let mut out = flat;
        let mut stack: Vec<Step> = root.map(Step::Visit).into_iter().collect();
        while let Some(step) = stack.pop() {
            match step {
                Step::Emit(id) => out.append(&mut nodes[id].coplanar),
                Step::Visit(id) => {
                    let node = &nodes[id];
                    // The viewer at depth −∞ is on the negative side when normal.z > 0: then the
                    // front (positive) side is the far one and is painted first.
                    let (far, near) = if node.plane.normal.z >= 0.0 {
                        (node.front, node.back)
                    } else {
                        (node.back, node.front)
                    };
                    // Pushed in reverse: far, then this node, then near.
                    if let Some(n) = near {
                        stack.push(Step::Visit(n));
                    }
                    stack.push(Step::Emit(id));
                    if let Some(f) = far {
                        stack.push(Step::Visit(f));
                    }
                }
            }
        }
        out
    }
}

/// Index of the candidate whose plane splits fewest polygons of `list`.
fn choose_splitter(list: &[(ScreenPolygon, SplitPlane)], eps: f64) -> usize {
    let mut best = (usize::MAX, 0);
    for (k, (_, plane)) in list.iter().enumerate().take(CANDIDATES) {
        let mut cuts = 0;
        for (poly, _) in list {
            if cuts >= best.0 {
                break;
            }
            if crosses(poly, plane, eps) {
                cuts += 1;
            }
        }
        if cuts < best.0 {
            best = (cuts, k);
        }
        if cuts == 0 {
            break;
        }
    }
    best.1
}

fn crosses(poly: &ScreenPolygon, plane: &SplitPlane, eps: f64) -> bool {
    let (mut front, mut back) = (false, false);
    for p in &poly.points {
        let s = plane.eval(*p);
        front |= s > eps;
        back |= s < -eps;
    }
    front && back
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point3;

    fn rect(x0: f64, x1: f64, y0: f64, y1: f64, z: f64, face: u32) -> ScreenPolygon {
        ScreenPolygon::new(
            vec![
                Point3::new(x0, y0, z),
                Point3::new(x1, y0, z),
                Point3::new(x1, y1, z),
                Point3::new(x0, y1, z),
            ],
            face,
        )
    }

    #[test]
    fn parallel_layers_come_out_far_to_near_whatever_the_input_order() {
        let input = vec![
            rect(0.0, 1.0, 0.0, 1.0, 2.0, 2),
            rect(0.0, 1.0, 0.0, 1.0, 5.0, 5),
            rect(0.0, 1.0, 0.0, 1.0, 1.0, 1),
            rect(0.0, 1.0, 0.0, 1.0, 3.0, 3),
        ];
        let tree = BspTree::build(input, 1e-9);
        assert_eq!(tree.splits(), 0);
        let order: Vec<u32> = tree.back_to_front().iter().map(|p| p.face).collect();
        assert_eq!(order, vec![5, 3, 2, 1]);
    }

    #[test]
    fn two_piercing_rectangles_are_split_and_interleaved() {
        // A: horizontal in (x, depth) sloping: depth = x; B: depth = 2 − x, both over x ∈ [0, 2].
        let a = ScreenPolygon::new(
            vec![
                Point3::new(0.0, 0.0, 0.0),
                Point3::new(2.0, 0.0, 2.0),
                Point3::new(2.0, 1.0, 2.0),
                Point3::new(0.0, 1.0, 0.0),
            ],
            0,
        );
        let b = ScreenPolygon::new(
            vec![
                Point3::new(0.0, 0.0, 2.0),
                Point3::new(2.0, 0.0, 0.0),
                Point3::new(2.0, 1.0, 0.0),
                Point3::new(0.0, 1.0, 2.0),
            ],
            1,
        );
        let tree = BspTree::build(vec![a, b], 1e-9);
        assert_eq!(tree.splits(), 1);
        let order = tree.back_to_front();
        assert_eq!(order.len(), 3);
        // Over x < 1, B is farther (depth 2 − x > x): whatever covers x < 1 last must be A.
        let last_left = order
            .iter()
            .rev()
            .find(|p| p.points.iter().any(|q| q.x < 0.5))
            .unwrap();
        assert_eq!(last_left.face, 0);
        let last_right = order
            .iter()
            .rev()
            .find(|p| p.points.iter().any(|q| q.x > 1.5))
            .unwrap();
        assert_eq!(last_right.face, 1);
    }
}
