//! The drawn order: per-node depths that make every key view paint its shapes
//! in the artist's order, and the back-to-front sort of shapes nested in parts.
//!
//! **Units and parts.** A *part* is a group of shapes (and of smaller parts)
//! that sorts as one unit, Rivers et al. §5.2's grouping: the pupil stays on
//! its eye. The things sorted against each other at one level of the tree —
//! the model's top level, or the inside of one part — are *units*: the shapes
//! and parts directly in it. Every unit has an anchor (a shape's own, or its
//! part's; see [`super::orientation_space`]) and a depth at every node of the
//! orientation space.
//!
//! **Node depths.** At key view k, the anchors give each unit a depth dᵤ; the
//! drawing gives a paint order. Two units are *constrained* there when some
//! member of one overlaps some member of the other in the drawing (the
//! order of units that do not overlap is invisible, so it is not imposed);
//! the later one in the drawing must be nearer. Each connected set of
//! constrained units is put in one order that satisfies every constraint
//! ([`linear_extension`], which prefers the anchors' order where the
//! drawing leaves it free), and their depths are corrected by the smallest
//! least-squares change that makes them increase along it, each by at least
//! [`ORDER_MARGIN`] ([`order_corrections`]: isotonic regression by
//! pool-adjacent-violators). Units without any constraint keep their anchor
//! depth. A derived view takes its source's depths: a reverse view sees the
//! top level's negated (it looks the other way, so it paints the model in
//! the reverse order), mirrors and pole rotations keep the source's
//! corrections. Inside a part a reverse view keeps the source's stacking:
//! a part's members are marks stacked on one surface (pupil on iris on
//! white), which keep their stacking from wherever they show; from behind,
//! the part as a whole falls behind the rest.
//!
//! **Between nodes** a unit's depth is the blend Σ wₙ Dₙ of its node depths
//! with the shapes' barycentric weights. Two units therefore swap only where
//! their blended depths cross: the difference is linear inside each triangle
//! of the orientation plane and continuous across its edges, so along a path
//! between two key views it changes sign at most once when the views
//! disagree, never when they agree, and never by a jump.
//!
//! **Sorting** is by levels: the top-level units back to front by depth,
//! and each part replaced by its own units sorted the same way, so a part's
//! members are drawn together, in their own order, wherever the part goes.
//! Depths within [`DEPTH_TIE_TOLERANCE`] keep file order (earlier behind).

use super::DVec3;
use super::mirror_twins::MirrorTwins;
use super::orientation::Orientation;

mod depth_order;
mod drawing_cover;
mod drawing_overlap;
mod level_constraint;
mod overlap_memo;
pub use drawing_cover::{COVER_PROBES, ViewCover, covered_in_view, covered_in_view_bounded};
pub use drawing_overlap::{DrawingBoxes, ShownDrawing, drawings_overlap, shown_drawings_overlap};
pub use level_constraint::LevelConstraint;
pub use overlap_memo::OverlapMemo;
#[cfg(test)]
mod tests;

/// The least depth difference (model units) the corrections leave between
/// two constrained units at a key view: far above the tie tolerance, far
/// below anything visible in placement.
pub const ORDER_MARGIN: f64 = 1e-6;

/// Depths closer than this (model units) count as equal, so that rounding
/// noise in anchors (1e-17 against 0) cannot flip an intended tie.
pub const DEPTH_TIE_TOLERANCE: f64 = 1e-9;

/// The nearest non-decreasing sequence to `values` in least squares
/// (pool-adjacent-violators): adjacent values that decrease are pooled into
/// their mean until no block is above the next.
pub fn isotonic_non_decreasing(values: &[f64]) -> Vec<f64> {
    // Blocks of (sum, count), merged from the right end while out of order.
    let mut blocks: Vec<(f64, usize)> = Vec::with_capacity(values.len());
    for &v in values {
        blocks.push((v, 1));
        while blocks.len() > 1 {
            let (s1, n1) = blocks[blocks.len() - 1];
            let (s0, n0) = blocks[blocks.len() - 2];
            if s0 / n0 as f64 <= s1 / n1 as f64 {
                break;
            }
            blocks.pop();
            let last = blocks.len() - 1;
            blocks[last] = (s0 + s1, n0 + n1);
        }
    }
    blocks
        .iter()
        .flat_map(|&(sum, count)| std::iter::repeat_n(sum / count as f64, count))
        .collect()
}

/// The least-squares smallest corrections δ such that `depths[i] + δ[i]`
/// increases with i by at least `margin`: with cᵢ = dᵢ + δᵢ = eᵢ + i·margin,
/// e is the isotonic regression of dᵢ − i·margin.
pub fn order_corrections(depths: &[f64], margin: f64) -> Vec<f64> {
    let shifted: Vec<f64> = depths
        .iter()
        .enumerate()
        .map(|(i, d)| d - i as f64 * margin)
        .collect();
    isotonic_non_decreasing(&shifted)
        .iter()
        .enumerate()
        .map(|(i, e)| e + i as f64 * margin - depths[i])
        .collect()
}

/// An order of `keys.len()` items in which every pair `(a, b)` of `before`
/// has a before b, preferring the smallest key (then the smallest index)
/// whenever several items are free. Where `before` has a cycle, the
/// smallest key among the items left is taken next, which breaks it.
pub fn linear_extension(keys: &[f64], before: &[(usize, usize)]) -> Vec<usize> {
    use std::cmp::Reverse;
    use std::collections::BinaryHeap;
    let n = keys.len();
    let mut pending = vec![0usize; n];
    let mut after: Vec<Vec<usize>> = vec![Vec::new(); n];
    for &(a, b) in before {
        pending[b] += 1;
        after[a].push(b);
    }
    let item = |i: usize| Reverse((TotalKey(keys[i]), i));
    // The free items (nothing left before them), smallest key on top.
    let mut free: BinaryHeap<Reverse<(TotalKey, usize)>> =
        (0..n).filter(|&i| pending[i] == 0).map(item).collect();
    let mut done = vec![false; n];
    let mut order = Vec::with_capacity(n);
    while order.len() < n {
        let next = match free.pop() {
            Some(Reverse((_, i))) => i,
            // A cycle: the smallest key among the items left breaks it.
            None => {
                let left = (0..n).filter(|&i| !done[i]);
                match left.min_by(|&a, &b| keys[a].total_cmp(&keys[b]).then(a.cmp(&b))) {
                    Some(i) => i,
                    None => break,
                }
            }
        };
        done[next] = true;
        order.push(next);
        for &b in &after[next] {
            if !done[b] && pending[b] > 0 {
                pending[b] -= 1;
                if pending[b] == 0 {
                    free.push(item(b));
                }
            }
        }
    }
    order
}

/// A depth ordered by [`f64::total_cmp`], for a heap.
#[derive(Clone, Copy, Debug)]
struct TotalKey(f64);

impl PartialEq for TotalKey {
    fn eq(&self, other: &Self) -> bool {
        self.0.total_cmp(&other.0).is_eq()
    }
}

impl Eq for TotalKey {}

impl PartialOrd for TotalKey {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for TotalKey {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

/// The shapes' tree of parts and each key view's drawn order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PaintOrder {
    /// Per part: the part it lies in, `None` at the model's top level.
    pub part_parents: Vec<Option<usize>>,
    /// Per shape: the innermost part it lies in, `None` at the top level.
    /// Empty: every shape at the top level.
    pub shape_parts: Vec<Option<usize>>,
    /// Per key view: shapes back to front as drawn there. Empty (or missing):
    /// the view imposes no order.
    pub views: Vec<Vec<usize>>,
    /// Place swaps where the pairs overlap least
    /// ([`crate::math::swap_placement`]) instead of where their depths cross.
    pub least_overlap_swaps: bool,
    /// The model is left/right symmetric with these twins: each key view
    /// gains its mirror (θ, −ψ) where no key view is, showing every shape
    /// as its twin's mirrored drawing ([`super::mirror_twins`]). `None`:
    /// only shapes marked `symmetric` mirror, each its own drawing.
    pub mirror: Option<MirrorTwins>,
}

impl PaintOrder {
    /// The part of shape `s`, if any.
    fn part_of(&self, s: usize) -> Option<usize> {
        self.shape_parts.get(s).copied().flatten()
    }

    /// The order of a model made of the shapes `kept` only (indices into
    /// this order's shapes, increasing): shape i of the result is `kept[i]`.
    pub fn restricted(&self, kept: &[usize]) -> PaintOrder {
        let new_index = |s: usize| kept.iter().position(|&k| k == s);
        PaintOrder {
            least_overlap_swaps: self.least_overlap_swaps,
            mirror: self.mirror.as_ref().map(|m| m.restricted(kept)),
            part_parents: self.part_parents.clone(),
            shape_parts: kept.iter().map(|&s| self.part_of(s)).collect(),
            views: self
                .views
                .iter()
                .map(|order| order.iter().filter_map(|&s| new_index(s)).collect())
                .collect(),
        }
    }

    /// The outermost part around shape `s`, if any (the one whose anchor it moves on).
    pub fn outermost_part(&self, s: usize) -> Option<usize> {
        self.part_of(s).map(|p| self.outermost_of_part(p))
    }

    /// The outermost part around part `part` (itself at the top level).
    pub fn outermost_of_part(&self, mut part: usize) -> usize {
        // A parent chain cannot be longer than the number of parts (parents are prefixes).
        for _ in 0..self.part_parents.len() {
            match self.part_parents[part] {
                Some(parent) => part = parent,
                None => break,
            }
        }
        part
    }
}

/// A shape or a part, as sorted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// Shape with this index.
    Shape(usize),
    /// Part with this index.
    Part(usize),
}

/// How a base node of the orientation space gets its depths.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NodeDepths {
    /// Key view k: the anchors' depths corrected by its drawn order.
    Key(usize),
    /// The anchors' depths at the node plus the corrections of an earlier node.
    Corrected(usize),
    /// The negated depths of an earlier node (a reverse view).
    Negated(usize),
    /// Each unit at its mirror twin's depth at an earlier node (the mirror
    /// of a symmetric model's key view; see [`super::mirror_twins`]).
    Twin(usize),
}

/// A unit whose depth at one node is carried from an earlier node instead
/// of derived as the node's other units are: a shape alone on a symmetric
/// model, at a mirror (see [`crate::math::orientation_space`]). Its depth
/// at `node` is its depth at `from` moved by the mean change of the units
/// `with` between the two nodes, D_n(u) = D_f(u) + mean_v (D_n(v) − D_f(v)),
/// so it keeps its place among them.
#[derive(Clone, Debug, PartialEq)]
pub struct CarriedDepth {
    /// The base node.
    pub node: usize,
    /// The unit's index (shapes, then parts).
    pub unit: usize,
    /// The base node it is carried from (a key view's).
    pub from: usize,
    /// The units it keeps its place among (indices, shapes then parts).
    pub with: Vec<usize>,
}

/// Every unit's depth at every base node, and the levels to sort.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DepthOrder {
    shape_count: usize,
    base_nodes: usize,
    /// Unit u (shapes first, then parts) at base node n: `depths[u * base_nodes + n]`.
    depths: Vec<f64>,
    /// The same units' corrections over their anchor depths, laid out alike.
    corrections: Vec<f64>,
    /// The units of the top level (index 0) and inside each part (1 + p), in file order.
    levels: Vec<Vec<Unit>>,
    /// Smallest shape index in each unit (the tie-break), shapes then parts.
    first_shape: Vec<usize>,
    /// The shapes of each unit, shapes then parts.
    members: Vec<Vec<usize>>,
    /// The tree of parts (no drawn orders): where overlap rules act.
    parts: PaintOrder,
    /// Bumps that move swaps to where pairs overlap least (see
    /// [`crate::math::swap_placement`]); empty until placed.
    bumps: Vec<DepthBump>,
    /// Units whose depth at a node is carried, not derived.
    carried: Vec<CarriedDepth>,
}

/// A bump in one unit's depth over one edge (i, j) of the triangulation:
/// the unit's blended depth gains `bump`·wᵢ·wⱼ, which vanishes at both
/// nodes (every node, and so every key view, keeps its depths) and on the
/// other edges of the edge's two triangles, and shifts where the unit
/// crosses others along the edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DepthBump {
    /// The unit.
    pub unit: Unit,
    /// The edge's two base nodes.
    pub nodes: (usize, usize),
    /// The bump's height at the edge's middle, times 4 (wᵢ·wⱼ ≤ ¼).
    pub bump: f64,
}

/// Reusable buffers of [`DepthOrder::draw_order_into`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SortScratch {
    levels: Vec<Vec<Unit>>,
    stack: Vec<(usize, usize)>,
    ranks: Vec<f64>,
    before: Vec<(usize, usize)>,
}
