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

use super::orientation::Orientation;
use super::polygon::{bounding_box, winding_number};
use super::{DVec2, DVec3};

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
    let n = keys.len();
    let mut pending = vec![0usize; n];
    for &(_, b) in before {
        pending[b] += 1;
    }
    let mut done = vec![false; n];
    let mut order = Vec::with_capacity(n);
    let smallest = |candidates: &mut dyn Iterator<Item = usize>| {
        candidates.min_by(|&a, &b| keys[a].total_cmp(&keys[b]).then(a.cmp(&b)))
    };
    while order.len() < n {
        let next = smallest(&mut (0..n).filter(|&i| !done[i] && pending[i] == 0))
            .or_else(|| smallest(&mut (0..n).filter(|&i| !done[i])));
        let Some(next) = next else { break };
        done[next] = true;
        order.push(next);
        for &(a, b) in before {
            if a == next && !done[b] {
                pending[b] = pending[b].saturating_sub(1);
            }
        }
    }
    order
}

/// Whether two drawings share any area or cross: a closed one is a polygon
/// (non-zero rule), an open one a polyline. Sampled contours are dense, so
/// overlap is tested by the samples of each that lie inside the other, and
/// by crossing segments (which also catches two strokes that cross).
pub fn drawings_overlap(a: &[DVec2], a_closed: bool, b: &[DVec2], b_closed: bool) -> bool {
    let (Some((a_lo, a_hi)), Some((b_lo, b_hi))) = (bounding_box(a), bounding_box(b)) else {
        return false;
    };
    if a_hi.x < b_lo.x || b_hi.x < a_lo.x || a_hi.y < b_lo.y || b_hi.y < a_lo.y {
        return false;
    }
    let inside = |points: &[DVec2], polygon: &[DVec2], lo: DVec2, hi: DVec2| {
        points.iter().any(|p| {
            p.x >= lo.x
                && p.x <= hi.x
                && p.y >= lo.y
                && p.y <= hi.y
                && winding_number(polygon, *p) != 0
        })
    };
    (b_closed && inside(a, b, b_lo, b_hi))
        || (a_closed && inside(b, a, a_lo, a_hi))
        || polylines_cross(a, a_closed, b, b_closed)
}

/// Whether any segment of one polyline crosses or touches a segment of the other.
fn polylines_cross(a: &[DVec2], a_closed: bool, b: &[DVec2], b_closed: bool) -> bool {
    fn segments(p: &[DVec2], closed: bool) -> impl Iterator<Item = (DVec2, DVec2)> + '_ {
        let n = p.len();
        let count = if closed { n } else { n.saturating_sub(1) };
        (0..count).map(move |i| (p[i], p[(i + 1) % n]))
    }
    let b_segments: Vec<(DVec2, DVec2)> = segments(b, b_closed).collect();
    segments(a, a_closed).any(|(p, q)| {
        b_segments.iter().any(|&(r, s)| {
            if p.x.max(q.x) < r.x.min(s.x)
                || r.x.max(s.x) < p.x.min(q.x)
                || p.y.max(q.y) < r.y.min(s.y)
                || r.y.max(s.y) < p.y.min(q.y)
            {
                return false;
            }
            let d1 = (q - p).perp_dot(r - p);
            let d2 = (q - p).perp_dot(s - p);
            let d3 = (s - r).perp_dot(p - r);
            let d4 = (s - r).perp_dot(q - r);
            // Crossing or touching, not both on one line.
            d1 * d2 <= 0.0 && d3 * d4 <= 0.0 && !(d1 == 0.0 && d2 == 0.0)
        })
    })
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
}

/// One key drawing as the order sees it: shown, with its samples.
#[derive(Clone, Copy, Debug)]
pub struct ShownDrawing<'a> {
    /// Samples in the view.
    pub points: &'a [DVec2],
    /// Closed region or open stroke.
    pub closed: bool,
}

/// Every unit's depth at every base node, and the levels to sort.
#[derive(Clone, Debug, Default)]
pub struct DepthOrder {
    shape_count: usize,
    base_nodes: usize,
    /// Unit u (shapes first, then parts) at base node n: `depths[u * base_nodes + n]`.
    depths: Vec<f64>,
    /// The units of the top level (index 0) and inside each part (1 + p), in file order.
    levels: Vec<Vec<Unit>>,
    /// Smallest shape index in each unit (the tie-break), shapes then parts.
    first_shape: Vec<usize>,
}

/// Reusable buffers of [`DepthOrder::draw_order_into`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SortScratch {
    levels: Vec<Vec<Unit>>,
    stack: Vec<(usize, usize)>,
}

impl DepthOrder {
    /// Node depths for every unit. `anchors` holds each unit's anchor,
    /// shapes then parts; `shown[s][k]` shape s's drawing in key view k when
    /// it is shown there; `nodes` the base nodes in order (sources first),
    /// with their orientations.
    pub fn build(
        order: &PaintOrder,
        keys: &[Orientation],
        shown: &[Vec<Option<ShownDrawing>>],
        anchors: &[DVec3],
        nodes: &[(Orientation, NodeDepths)],
    ) -> Self {
        let shape_count = shown.len();
        let part_count = order.part_parents.len();
        let units = shape_count + part_count;
        let unit_index = |u: Unit| match u {
            Unit::Shape(s) => s,
            Unit::Part(p) => shape_count + p,
        };
        let mut levels: Vec<Vec<Unit>> = vec![Vec::new(); 1 + part_count];
        for s in 0..shape_count {
            levels[order.part_of(s).map_or(0, |p| p + 1)].push(Unit::Shape(s));
        }
        for (p, parent) in order.part_parents.iter().enumerate() {
            levels[parent.map_or(0, |q| q + 1)].push(Unit::Part(p));
        }
        // Members (shapes) of every unit, and the tie-break.
        let mut members: Vec<Vec<usize>> = (0..units)
            .map(|u| if u < shape_count { vec![u] } else { Vec::new() })
            .collect();
        for s in 0..shape_count {
            let mut part = order.part_of(s);
            for _ in 0..=part_count {
                let Some(p) = part else { break };
                members[shape_count + p].push(s);
                part = order.part_parents[p];
            }
        }
        let first_shape: Vec<usize> = members
            .iter()
            .map(|m| m.iter().copied().min().unwrap_or(usize::MAX))
            .collect();
        let mut top_level = vec![false; units];
        for &u in &levels[0] {
            top_level[unit_index(u)] = true;
        }
        let base_nodes = nodes.len();
        let mut corrections = vec![0.0; units * base_nodes];
        let mut depths = vec![0.0; units * base_nodes];
        for (n, &(orientation, how)) in nodes.iter().enumerate() {
            let basis = orientation.normalized().basis();
            match how {
                NodeDepths::Key(k) => {
                    let key_basis = keys[k].normalized().basis();
                    let ranks = view_ranks(order.views.get(k), shape_count, |s| {
                        shown[s].get(k).copied().flatten().is_some()
                    });
                    let mut overlaps = OverlapCache::new(shape_count);
                    for level in &levels {
                        let level_units: Vec<usize> =
                            level.iter().map(|&u| unit_index(u)).collect();
                        let anchor_depths: Vec<f64> = level_units
                            .iter()
                            .map(|&u| key_basis.depth(anchors[u]))
                            .collect();
                        let constraints =
                            level_constraints(&level_units, &members, &ranks, |a, b| {
                                overlaps.get(a, b, || match (shown[a][k], shown[b][k]) {
                                    (Some(x), Some(y)) => {
                                        drawings_overlap(x.points, x.closed, y.points, y.closed)
                                    }
                                    _ => false,
                                })
                            });
                        for (component, before) in components(level_units.len(), &constraints) {
                            let keys: Vec<f64> =
                                component.iter().map(|&i| anchor_depths[i]).collect();
                            let chain = linear_extension(&keys, &before);
                            let chained: Vec<f64> = chain.iter().map(|&i| keys[i]).collect();
                            for (&i, delta) in
                                chain.iter().zip(order_corrections(&chained, ORDER_MARGIN))
                            {
                                corrections[level_units[component[i]] * base_nodes + n] = delta;
                            }
                        }
                    }
                    for u in 0..units {
                        depths[u * base_nodes + n] =
                            basis.depth(anchors[u]) + corrections[u * base_nodes + n];
                    }
                }
                NodeDepths::Corrected(source) => {
                    for u in 0..units {
                        let delta = corrections[u * base_nodes + source];
                        corrections[u * base_nodes + n] = delta;
                        depths[u * base_nodes + n] = basis.depth(anchors[u]) + delta;
                    }
                }
                NodeDepths::Negated(source) => {
                    for u in 0..units {
                        let (from, to) = (u * base_nodes + source, u * base_nodes + n);
                        if top_level[u] {
                            corrections[to] = -corrections[from];
                            depths[to] = -depths[from];
                        } else {
                            // Inside a part the stacking is kept (see the module docs).
                            corrections[to] = corrections[from];
                            depths[to] = basis.depth(anchors[u]) + corrections[from];
                        }
                    }
                }
            }
        }
        Self {
            shape_count,
            base_nodes,
            depths,
            levels,
            first_shape,
        }
    }

    /// Number of units: shapes, then parts.
    pub fn unit_count(&self) -> usize {
        self.first_shape.len()
    }

    /// Every unit's blended depth Σ wₙ Dₙ, written into `out` (shapes, then
    /// parts). `entries` are (node, weight) pairs; a node index past the base
    /// nodes is a seam copy of node `index % base_nodes`.
    pub fn blended_depths_into(&self, entries: &[(usize, f64)], out: &mut Vec<f64>) {
        out.clear();
        if self.base_nodes == 0 {
            out.resize(self.unit_count(), 0.0);
            return;
        }
        for u in 0..self.unit_count() {
            let row = &self.depths[u * self.base_nodes..(u + 1) * self.base_nodes];
            out.push(
                entries
                    .iter()
                    .map(|&(node, w)| w * row[node % self.base_nodes])
                    .sum(),
            );
        }
    }

    /// The visible shapes back to front: each level sorted by depth (ties:
    /// file order), parts expanded in place. `depths` from
    /// [`Self::blended_depths_into`]; nothing is allocated once `scratch`
    /// and `out` have held this model.
    pub fn draw_order_into(
        &self,
        depths: &[f64],
        visible: impl Fn(usize) -> bool,
        scratch: &mut SortScratch,
        out: &mut Vec<usize>,
    ) {
        out.clear();
        if depths.len() != self.unit_count() {
            return;
        }
        let index = |u: Unit| match u {
            Unit::Shape(s) => s,
            Unit::Part(p) => self.shape_count + p,
        };
        let key = |u: Unit| {
            let i = index(u);
            (
                (depths[i] / DEPTH_TIE_TOLERANCE).round() as i64,
                self.first_shape[i],
            )
        };
        scratch.levels.resize_with(self.levels.len(), Vec::new);
        for (sorted, level) in scratch.levels.iter_mut().zip(&self.levels) {
            sorted.clone_from(level);
            sorted.sort_unstable_by_key(|&u| key(u));
        }
        scratch.stack.clear();
        scratch.stack.push((0, 0));
        while let Some(&mut (level, ref mut next)) = scratch.stack.last_mut() {
            let Some(&unit) = scratch.levels[level].get(*next) else {
                scratch.stack.pop();
                continue;
            };
            *next += 1;
            match unit {
                Unit::Shape(s) => {
                    if visible(s) {
                        out.push(s);
                    }
                }
                Unit::Part(p) => scratch.stack.push((p + 1, 0)),
            }
        }
    }
}

/// Each shape's position in a view's drawn order, for shapes shown there.
fn view_ranks(
    order: Option<&Vec<usize>>,
    shape_count: usize,
    shown: impl Fn(usize) -> bool,
) -> Vec<Option<usize>> {
    let mut ranks = vec![None; shape_count];
    for (rank, &s) in order.into_iter().flatten().enumerate() {
        if s < shape_count && shown(s) && ranks[s].is_none() {
            ranks[s] = Some(rank);
        }
    }
    ranks
}

/// The pairs (i, j) of a level's units (indices into `units`) where unit i
/// must be behind unit j: some member of i overlaps some member of j and is
/// drawn before it.
fn level_constraints(
    units: &[usize],
    members: &[Vec<usize>],
    ranks: &[Option<usize>],
    mut overlap: impl FnMut(usize, usize) -> bool,
) -> Vec<(usize, usize)> {
    let mut constraints = Vec::new();
    for i in 0..units.len() {
        for j in i + 1..units.len() {
            let (mut i_first, mut j_first) = (false, false);
            for &a in &members[units[i]] {
                let Some(ra) = ranks[a] else { continue };
                for &b in &members[units[j]] {
                    let Some(rb) = ranks[b] else { continue };
                    if (ra < rb && i_first) || (rb < ra && j_first) || !overlap(a, b) {
                        continue;
                    }
                    if ra < rb {
                        i_first = true;
                    } else {
                        j_first = true;
                    }
                }
            }
            if i_first {
                constraints.push((i, j));
            }
            if j_first {
                constraints.push((j, i));
            }
        }
    }
    constraints
}

/// The connected sets of units with at least one constraint, each with its
/// constraints re-indexed into the set.
fn components(
    count: usize,
    constraints: &[(usize, usize)],
) -> Vec<(Vec<usize>, Vec<(usize, usize)>)> {
    let mut root: Vec<usize> = (0..count).collect();
    fn find(root: &mut [usize], mut i: usize) -> usize {
        while root[i] != i {
            root[i] = root[root[i]];
            i = root[i];
        }
        i
    }
    for &(a, b) in constraints {
        let (ra, rb) = (find(&mut root, a), find(&mut root, b));
        root[ra.max(rb)] = ra.min(rb);
    }
    let mut out: Vec<(Vec<usize>, Vec<(usize, usize)>)> = Vec::new();
    let mut slot = vec![usize::MAX; count];
    let mut constrained = vec![false; count];
    for &(a, b) in constraints {
        constrained[a] = true;
        constrained[b] = true;
    }
    for (i, _) in constrained.iter().enumerate().filter(|(_, c)| **c) {
        let r = find(&mut root, i);
        if slot[r] == usize::MAX {
            slot[r] = out.len();
            out.push((Vec::new(), Vec::new()));
        }
        out[slot[r]].0.push(i);
    }
    for &(a, b) in constraints {
        let component = &mut out[slot[find(&mut root, a)]];
        let local = |x: usize| component.0.iter().position(|&y| y == x).unwrap_or(0);
        let pair = (local(a), local(b));
        component.1.push(pair);
    }
    out
}

/// Overlap of two shapes in one view, computed once per pair.
struct OverlapCache {
    count: usize,
    known: Vec<Option<bool>>,
}

impl OverlapCache {
    fn new(count: usize) -> Self {
        Self {
            count,
            known: vec![None; count * count],
        }
    }

    fn get(&mut self, a: usize, b: usize, compute: impl FnOnce() -> bool) -> bool {
        let (i, j) = (a.min(b), a.max(b));
        let slot = &mut self.known[i * self.count + j];
        *slot.get_or_insert_with(compute)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TOLERANCE: f64 = 1e-12;

    fn close(a: &[f64], b: &[f64]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < TOLERANCE)
    }

    #[test]
    fn pool_adjacent_violators_pools_decreasing_runs_into_their_means() {
        let cases: &[(&[f64], &[f64])] = &[
            (&[], &[]),
            (&[1.0, 2.0, 3.0], &[1.0, 2.0, 3.0]),
            (&[1.0, 3.0, 2.0], &[1.0, 2.5, 2.5]),
            (&[3.0, 2.0, 1.0], &[2.0, 2.0, 2.0]),
            // 4 3 pool to 3.5, then 3.5 3.5 0 pool to 7/3.
            (
                &[4.0, 3.0, 0.0, 5.0],
                &[7.0 / 3.0, 7.0 / 3.0, 7.0 / 3.0, 5.0],
            ),
            (
                &[0.0, 5.0, 1.0, 2.0, 6.0],
                &[0.0, 8.0 / 3.0, 8.0 / 3.0, 8.0 / 3.0, 6.0],
            ),
        ];
        for (input, expected) in cases {
            let got = isotonic_non_decreasing(input);
            assert!(
                close(&got, expected),
                "{input:?} → {got:?}, expected {expected:?}"
            );
        }
    }

    #[test]
    fn corrections_are_zero_when_the_order_already_holds_and_minimal_otherwise() {
        let margin = 0.1;
        // Already increasing by more than the margin: nothing changes.
        assert!(close(
            &order_corrections(&[0.0, 1.0, 5.0], margin),
            &[0.0, 0.0, 0.0]
        ));
        // Two in the wrong order meet in the middle, a margin apart.
        assert!(close(
            &order_corrections(&[1.0, 0.0], margin),
            &[-0.55, 0.55]
        ));
        // Equal depths are spread by the margin about their mean.
        assert!(close(
            &order_corrections(&[2.0, 2.0, 2.0], margin),
            &[-0.1, 0.0, 0.1]
        ));
        // Every corrected sequence increases by at least the margin.
        let depths = [3.0, -1.0, 0.5, 0.5, 7.0, 2.0];
        let corrected: Vec<f64> = depths
            .iter()
            .zip(order_corrections(&depths, margin))
            .map(|(d, c)| d + c)
            .collect();
        assert!(
            corrected
                .windows(2)
                .all(|w| w[1] - w[0] >= margin - TOLERANCE),
            "{corrected:?}"
        );
    }

    #[test]
    fn a_linear_extension_keeps_every_pair_and_otherwise_follows_the_keys() {
        // 3 must precede 0; the rest by key.
        let order = linear_extension(&[0.0, 1.0, 2.0, 3.0], &[(3, 0)]);
        assert_eq!(order, vec![1, 2, 3, 0]);
        // A chain against the keys.
        assert_eq!(
            linear_extension(&[0.0, 1.0, 2.0], &[(2, 1), (1, 0)]),
            vec![2, 1, 0]
        );
        // A cycle is broken at the smallest key; every item appears once.
        let order = linear_extension(&[5.0, 1.0, 3.0], &[(0, 1), (1, 2), (2, 0)]);
        assert_eq!(order, vec![1, 2, 0]);
    }

    fn square(x: f64, y: f64, side: f64) -> Vec<DVec2> {
        let n = 40;
        (0..n)
            .map(|i| {
                let t = i as f64 / n as f64 * 4.0;
                let (edge, f) = (t.floor(), t.fract());
                let p = match edge as i32 {
                    0 => DVec2::new(f, 0.0),
                    1 => DVec2::new(1.0, f),
                    2 => DVec2::new(1.0 - f, 1.0),
                    _ => DVec2::new(0.0, 1.0 - f),
                };
                DVec2::new(x, y) + p * side
            })
            .collect()
    }

    /// Closed drawings, each shown in the one key view.
    fn shown_in_one_view(drawings: &[Vec<DVec2>]) -> Vec<Vec<Option<ShownDrawing<'_>>>> {
        drawings
            .iter()
            .map(|d| {
                vec![Some(ShownDrawing {
                    points: d,
                    closed: true,
                })]
            })
            .collect()
    }

    #[test]
    fn overlap_is_shared_area_or_a_crossing() {
        let a = square(0.0, 0.0, 1.0);
        assert!(drawings_overlap(&a, true, &square(0.5, 0.5, 1.0), true));
        assert!(
            drawings_overlap(&a, true, &square(0.2, 0.2, 0.3), true),
            "inside"
        );
        assert!(
            !drawings_overlap(&a, true, &square(1.5, 0.0, 1.0), true),
            "apart"
        );
        assert!(
            !drawings_overlap(&a, true, &square(1.05, 1.05, 1.0), true),
            "corners near"
        );
        // A thin bar across the square's middle, its samples all outside it.
        let bar = [DVec2::new(-0.5, 0.5), DVec2::new(1.5, 0.5)];
        assert!(drawings_overlap(&a, true, &bar, false), "a stroke across");
        let beside = [DVec2::new(1.5, 0.0), DVec2::new(1.5, 1.0)];
        assert!(!drawings_overlap(&a, true, &beside, false));
    }

    #[test]
    fn parts_sort_as_units_and_keep_their_members_together() {
        // Shapes 0, 1 in part 0; shape 2 on its own; one node, no corrections.
        let order = PaintOrder {
            part_parents: vec![None],
            shape_parts: vec![Some(0), Some(0), None],
            views: vec![],
        };
        let anchors = [
            DVec3::new(0.0, 0.0, 0.5),
            DVec3::new(0.0, 0.0, 0.5),
            DVec3::new(0.0, 0.0, 0.2),
            DVec3::new(0.0, 0.0, 0.5), // the part
        ];
        let shown = vec![vec![None]; 3];
        let nodes = [(Orientation::FRONT, NodeDepths::Key(0))];
        let depth_order =
            DepthOrder::build(&order, &[Orientation::FRONT], &shown, &anchors, &nodes);
        let mut depths = Vec::new();
        depth_order.blended_depths_into(&[(0, 1.0)], &mut depths);
        let mut scratch = SortScratch::default();
        let mut out = Vec::new();
        // Shape 2 (depth 0.2) is behind the part (0.5); the part's members keep file order.
        depth_order.draw_order_into(&depths, |_| true, &mut scratch, &mut out);
        assert_eq!(out, vec![2, 0, 1]);
        depth_order.draw_order_into(&depths, |s| s != 0, &mut scratch, &mut out);
        assert_eq!(out, vec![2, 1]);
    }

    #[test]
    fn near_equal_depths_keep_file_order() {
        let order = PaintOrder::default();
        let shown = vec![vec![None]; 4];
        let anchors = [
            DVec3::new(0.0, 0.0, 1e-17),
            DVec3::ZERO,
            DVec3::new(0.0, 0.0, -0.5),
            DVec3::new(0.0, 0.0, -1.0),
        ];
        let nodes = [(Orientation::FRONT, NodeDepths::Key(0))];
        let depth_order =
            DepthOrder::build(&order, &[Orientation::FRONT], &shown, &anchors, &nodes);
        let mut depths = Vec::new();
        depth_order.blended_depths_into(&[(0, 1.0)], &mut depths);
        let mut out = Vec::new();
        // Shape 3 is hidden; 0 and 1 tie despite the noise, so file order holds.
        depth_order.draw_order_into(&depths, |s| s != 3, &mut SortScratch::default(), &mut out);
        assert_eq!(out, vec![2, 0, 1]);
    }

    #[test]
    fn a_key_view_paints_overlapping_shapes_in_its_drawn_order_and_leaves_the_rest() {
        // Three unit squares: 0 and 1 overlap, 2 lies apart. The anchors put 0
        // in front of 1; the drawing paints 0 first (behind) and 2 before both.
        let drawings = [
            square(0.0, 0.0, 1.0),
            square(0.5, 0.0, 1.0),
            square(5.0, 0.0, 1.0),
        ];
        let shown = shown_in_one_view(&drawings);
        let anchors = [
            DVec3::new(0.0, 0.0, 0.3),
            DVec3::new(0.0, 0.0, 0.1),
            DVec3::new(0.0, 0.0, 0.7),
        ];
        let order = PaintOrder {
            views: vec![vec![2, 0, 1]],
            ..PaintOrder::default()
        };
        let back = Orientation::from_degrees(0.0, 180.0);
        let nodes = [
            (Orientation::FRONT, NodeDepths::Key(0)),
            (back, NodeDepths::Negated(0)),
        ];
        let depth_order =
            DepthOrder::build(&order, &[Orientation::FRONT], &shown, &anchors, &nodes);
        let mut depths = Vec::new();
        depth_order.blended_depths_into(&[(0, 1.0)], &mut depths);
        // 0 and 1 meet at their mean 0.2, a margin apart; 2 keeps its anchor depth.
        let m = ORDER_MARGIN;
        assert!(
            close(&depths, &[0.2 - m / 2.0, 0.2 + m / 2.0, 0.7]),
            "{depths:?}"
        );
        let mut out = Vec::new();
        let mut scratch = SortScratch::default();
        depth_order.draw_order_into(&depths, |_| true, &mut scratch, &mut out);
        assert_eq!(out, vec![0, 1, 2]);
        // The reverse view (a seam copy's index too) paints in the reverse order.
        depth_order.blended_depths_into(&[(1 + 2, 1.0)], &mut depths);
        depth_order.draw_order_into(&depths, |_| true, &mut scratch, &mut out);
        assert_eq!(out, vec![2, 1, 0]);
    }

    #[test]
    fn a_reverse_view_reverses_the_model_but_keeps_the_stacking_inside_a_part() {
        // 0 and 1 (a part, anchored at 0.5) overlap; 2 (at 0.2) overlaps 0 and is drawn first.
        let drawings = [
            square(0.0, 0.0, 1.0),
            square(0.5, 0.0, 1.0),
            square(-0.5, 0.0, 1.0),
        ];
        let shown = shown_in_one_view(&drawings);
        let z = |z: f64| DVec3::new(0.0, 0.0, z);
        let anchors = [z(0.5), z(0.5), z(0.2), z(0.5)];
        let order = PaintOrder {
            part_parents: vec![None],
            shape_parts: vec![Some(0), Some(0), None],
            views: vec![vec![2, 0, 1]],
        };
        let nodes = [
            (Orientation::FRONT, NodeDepths::Key(0)),
            (
                Orientation::from_degrees(0.0, 180.0),
                NodeDepths::Negated(0),
            ),
        ];
        let depth_order =
            DepthOrder::build(&order, &[Orientation::FRONT], &shown, &anchors, &nodes);
        let (mut depths, mut out, mut scratch) = (Vec::new(), Vec::new(), SortScratch::default());
        depth_order.blended_depths_into(&[(0, 1.0)], &mut depths);
        depth_order.draw_order_into(&depths, |_| true, &mut scratch, &mut out);
        assert_eq!(out, vec![2, 0, 1]);
        depth_order.blended_depths_into(&[(1, 1.0)], &mut depths);
        depth_order.draw_order_into(&depths, |_| true, &mut scratch, &mut out);
        assert_eq!(out, vec![0, 1, 2], "the part behind, its stacking kept");
    }
}
