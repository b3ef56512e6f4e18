//! Building the node depths of every unit (the corrections at key views,
//! derived views' depths) and sorting a pose back to front, level by level.

use super::LevelConstraint;
use super::overlap_memo::{LevelInputs, ViewConstraints, ViewMemo};
use super::*;
use crate::math::orientation::ViewBasis;
use crate::math::parallel::parallel_map;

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
        let mut memo = OverlapMemo::new(shown.len(), keys.len());
        Self::build_remembering(order, keys, shown, anchors, nodes, &[], &[], &mut memo)
    }

    /// [`Self::build`], reading and filling `memo` for the drawings'
    /// overlaps (laid out anew when it does not fit these shapes and views).
    /// `behind[n]`, where given for a reverse node n, marks the top-level
    /// units that its source hides entirely: at n they go behind every other
    /// unit (depth −max d − margin over the source's depths d) instead of
    /// being negated, so that blending with n never brings them forward.
    /// `carried` lists the units whose depth at a node is carried instead
    /// (see [`CarriedDepth`]).
    #[allow(clippy::too_many_arguments)]
    pub fn build_remembering(
        order: &PaintOrder,
        keys: &[Orientation],
        shown: &[Vec<Option<ShownDrawing>>],
        anchors: &[DVec3],
        nodes: &[(Orientation, NodeDepths)],
        behind: &[Vec<bool>],
        carried: &[CarriedDepth],
        memo: &mut OverlapMemo,
    ) -> Self {
        let shape_count = shown.len();
        if !memo.fits(shape_count, keys.len()) {
            *memo = OverlapMemo::new(shape_count, keys.len());
        }
        let part_count = order.part_parents.len();
        let units = shape_count + part_count;
        let levels = unit_levels(order, shape_count);
        // Members (shapes) of every unit, and the tie-break.
        let members = unit_members(order, shape_count);
        let first_shape = first_shapes(&members);
        let base_nodes = nodes.len();
        // The key views' corrections, each view on its own and the views
        // across the cores: its drawn order's pairs tested (or remembered)
        // and chained level by level.
        let level_units = level_unit_indices(&levels, shape_count);
        let (view_memos, forgotten, same_structure) = memo.start_build(&levels, &members);
        let jobs = key_view_jobs(nodes, view_memos);
        let key_corrections: Vec<(usize, Vec<f64>)> = parallel_map(jobs, |(n, k, view)| {
            let (mut fresh_known, mut fresh_constraints) = (Vec::new(), ViewConstraints::default());
            let view = view.unwrap_or_else(|| {
                fresh_known = vec![0; OverlapMemo::pairs(shape_count)];
                ViewMemo {
                    known: &mut fresh_known,
                    constraints: &mut fresh_constraints,
                }
            });
            let drawn = order.views.get(k);
            let ranks = view_ranks(drawn, shape_count, |s| {
                shown[s].get(k).is_some_and(Option::is_some)
            });
            let inputs = LevelInputs {
                levels: &level_units,
                members: &members,
                ranks: &ranks,
                drawn,
                forgotten: &forgotten,
                same_structure,
            };
            let known = view.known;
            let by_level = view.constraints.level_constraints(&inputs, |a, b| {
                OverlapMemo::remembered(known, a, b, || match (&shown[a][k], &shown[b][k]) {
                    (Some(x), Some(y)) => shown_drawings_overlap(x, y),
                    _ => false,
                })
            });
            let key_basis = keys[k].normalized().basis();
            let corrections =
                chained_corrections(&level_units, &by_level, &key_basis, anchors, units);
            (n, corrections)
        });
        let (corrections, depths) = key_node_depths(nodes, anchors, key_corrections, units);
        let mut built = Self {
            shape_count,
            base_nodes,
            depths,
            corrections,
            levels,
            first_shape,
            members,
            parts: PaintOrder {
                views: Vec::new(),
                ..order.clone()
            },
            bumps: Vec::new(),
            carried: carried.to_vec(),
        };
        built.derive(nodes, anchors, behind);
        built
    }

    /// Puts, at each reverse node n, the top-level units marked in
    /// `behind[n]` behind every other unit (see [`Self::build_remembering`])
    /// and derives every later node again; the key views keep their depths.
    pub fn put_behind_at_reverses(
        &mut self,
        nodes: &[(Orientation, NodeDepths)],
        anchors: &[DVec3],
        behind: &[Vec<bool>],
    ) {
        self.derive(nodes, anchors, behind);
    }

    /// The depths of every derived node from its source's, in node order
    /// (a source always comes first); the key nodes' are set.
    fn derive(
        &mut self,
        nodes: &[(Orientation, NodeDepths)],
        anchors: &[DVec3],
        behind: &[Vec<bool>],
    ) {
        let (units, base_nodes, shape_count) =
            (self.unit_count(), self.base_nodes, self.shape_count);
        if nodes.len() != base_nodes || anchors.len() != units {
            return;
        }
        let mut top_level = vec![false; units];
        for &u in self.levels.first().map_or(&[][..], Vec::as_slice) {
            top_level[self.unit_index(u)] = true;
        }
        let twins = self.parts.mirror.clone();
        let (depths, corrections) = (&mut self.depths, &mut self.corrections);
        for (n, &(orientation, how)) in nodes.iter().enumerate() {
            let basis = orientation.normalized().basis();
            match how {
                NodeDepths::Key(_) => {}
                NodeDepths::Corrected(source) => {
                    for u in 0..units {
                        let delta = corrections[u * base_nodes + source];
                        corrections[u * base_nodes + n] = delta;
                        depths[u * base_nodes + n] = basis.depth(anchors[u]) + delta;
                    }
                }
                NodeDepths::Twin(source) => {
                    // The mirrored model paints as the source with twins swapped.
                    for (u, anchor) in anchors.iter().enumerate() {
                        let twin = twins.as_ref().map_or(u, |m| m.unit(u, shape_count));
                        let to = u * base_nodes + n;
                        depths[to] = depths[twin * base_nodes + source];
                        corrections[to] = depths[to] - basis.depth(*anchor);
                    }
                }
                NodeDepths::Negated(source) => {
                    let hidden = behind.get(n).filter(|h| h.len() == units);
                    let farthest = (0..units)
                        .filter(|&u| top_level[u])
                        .map(|u| -depths[u * base_nodes + source])
                        .fold(f64::INFINITY, f64::min)
                        - ORDER_MARGIN;
                    for u in 0..units {
                        let (from, to) = (u * base_nodes + source, u * base_nodes + n);
                        if top_level[u] && hidden.is_some_and(|h| h[u]) {
                            depths[to] = farthest;
                            corrections[to] = farthest - basis.depth(anchors[u]);
                        } else if top_level[u] {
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
            for carry in self.carried.iter().filter(|c| c.node == n) {
                let (u, from) = (carry.unit, carry.from);
                let valid = |v: usize| v < units && from < base_nodes;
                if !valid(u) || carry.with.is_empty() || !carry.with.iter().all(|&v| valid(v)) {
                    continue;
                }
                let moved = carry
                    .with
                    .iter()
                    .map(|&v| depths[v * base_nodes + n] - depths[v * base_nodes + from])
                    .sum::<f64>()
                    / carry.with.len() as f64;
                let to = u * base_nodes + n;
                depths[to] = depths[u * base_nodes + from] + moved;
                corrections[to] = depths[to] - basis.depth(anchors[u]);
            }
        }
    }

    /// Number of base nodes (seam copies map onto them modulo this).
    pub fn base_nodes(&self) -> usize {
        self.base_nodes
    }

    /// The units sorted against each other at each level (0: the top).
    pub fn levels(&self) -> &[Vec<Unit>] {
        &self.levels
    }

    /// Index of a unit in the depth rows: shapes, then parts.
    pub fn unit_index(&self, u: Unit) -> usize {
        match u {
            Unit::Shape(s) => s,
            Unit::Part(p) => self.shape_count + p,
        }
    }

    /// Depth of unit `u` at base node `n`.
    pub fn node_depth(&self, u: Unit, n: usize) -> f64 {
        self.depths
            .get(self.unit_index(u) * self.base_nodes + n % self.base_nodes.max(1))
            .copied()
            .unwrap_or(0.0)
    }

    /// The unit at row `index` (shapes, then parts).
    pub fn unit_at(&self, index: usize) -> Unit {
        if index < self.shape_count {
            Unit::Shape(index)
        } else {
            Unit::Part(index - self.shape_count)
        }
    }

    /// The shapes of unit `u` (itself, or every shape in the part).
    pub fn members(&self, u: Unit) -> &[usize] {
        self.members
            .get(self.unit_index(u))
            .map_or(&[], Vec::as_slice)
    }

    /// Sets the depth bumps (see [`DepthBump`]).
    pub fn set_depth_bumps(&mut self, bumps: Vec<DepthBump>) {
        self.bumps = bumps;
    }

    /// The depth bumps.
    pub fn depth_bumps(&self) -> &[DepthBump] {
        &self.bumps
    }

    /// The blend's weight on base node `n` (seam copies included).
    fn node_weight(&self, entries: &[(usize, f64)], n: usize) -> f64 {
        entries
            .iter()
            .filter(|(m, _)| m % self.base_nodes == n)
            .map(|(_, w)| w)
            .sum()
    }

    /// The tree of parts the units come from (without drawn orders).
    pub fn parts(&self) -> &PaintOrder {
        &self.parts
    }

    /// Number of units: shapes, then parts.
    pub fn unit_count(&self) -> usize {
        self.first_shape.len()
    }

    /// Every unit's blended depth Σ wₙ Dₙ (plus its depth bumps,
    /// Σ cₑ wᵢ wⱼ), written into `out` (shapes, then parts). `entries` are
    /// (node, weight) pairs; a node index past the base nodes is a seam copy
    /// of node `index % base_nodes`.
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
        for bump in &self.bumps {
            let w =
                self.node_weight(entries, bump.nodes.0) * self.node_weight(entries, bump.nodes.1);
            if w > 0.0
                && let Some(d) = out.get_mut(self.unit_index(bump.unit))
            {
                *d += bump.bump * w;
            }
        }
    }

    /// The visible shapes back to front: each level sorted by depth (ties:
    /// file order), then reordered as little as the `rules` ask (each
    /// constraint's front unit after its behind unit; the depth order kept
    /// wherever they are silent), parts expanded in place. `depths` from
    /// [`Self::blended_depths_into`]; without active rules nothing is
    /// allocated once `scratch` and `out` have held this model.
    pub fn draw_order_into(
        &self,
        depths: &[f64],
        visible: impl Fn(usize) -> bool,
        rules: &[(LevelConstraint, usize)],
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
        for level in 0..scratch.levels.len() {
            if !rules.iter().any(|(c, _)| c.level == level) {
                continue;
            }
            let sorted = &mut scratch.levels[level];
            scratch.before.clear();
            for (c, _) in rules.iter().filter(|(c, _)| c.level == level) {
                let at = |u: Unit| sorted.iter().position(|&x| x == u);
                if let (Some(b), Some(f)) = (at(c.behind), at(c.front)) {
                    scratch.before.push((b, f));
                }
            }
            scratch.ranks.clear();
            scratch.ranks.extend((0..sorted.len()).map(|i| i as f64));
            let chain = linear_extension(&scratch.ranks, &scratch.before);
            let reordered: Vec<Unit> = chain.iter().map(|&i| sorted[i]).collect();
            *sorted = reordered;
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
pub(super) fn view_ranks(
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

/// The units sorted against each other at each level: level 0 the top,
/// level p + 1 the children of part p (shapes first, then parts).
fn unit_levels(order: &PaintOrder, shape_count: usize) -> Vec<Vec<Unit>> {
    let part_count = order.part_parents.len();
    let mut levels: Vec<Vec<Unit>> = vec![Vec::new(); 1 + part_count];
    for s in 0..shape_count {
        levels[order.part_of(s).map_or(0, |p| p + 1)].push(Unit::Shape(s));
    }
    for (p, parent) in order.part_parents.iter().enumerate() {
        levels[parent.map_or(0, |q| q + 1)].push(Unit::Part(p));
    }
    levels
}

/// The shapes of every unit (shapes, then parts): a shape itself, a part
/// every shape inside it at any depth.
fn unit_members(order: &PaintOrder, shape_count: usize) -> Vec<Vec<usize>> {
    let part_count = order.part_parents.len();
    let units = shape_count + part_count;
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
    members
}

/// Each level's units as their indices in the depth rows (shapes, then parts).
fn level_unit_indices(levels: &[Vec<Unit>], shape_count: usize) -> Vec<Vec<usize>> {
    let unit_index = |u: Unit| match u {
        Unit::Shape(s) => s,
        Unit::Part(p) => shape_count + p,
    };
    levels
        .iter()
        .map(|level| level.iter().map(|&u| unit_index(u)).collect())
        .collect()
}

/// Each unit's first member shape (the tie-break; `usize::MAX` when empty).
fn first_shapes(members: &[Vec<usize>]) -> Vec<usize> {
    members
        .iter()
        .map(|m| m.iter().copied().min().unwrap_or(usize::MAX))
        .collect()
}

/// The key nodes in node order, each with its key view and that view's memo
/// (taken out of `view_memos`, so each view's memo goes to one job).
fn key_view_jobs<'a>(
    nodes: &[(Orientation, NodeDepths)],
    view_memos: Vec<ViewMemo<'a>>,
) -> Vec<(usize, usize, Option<ViewMemo<'a>>)> {
    let mut view_memos: Vec<Option<ViewMemo>> = view_memos.into_iter().map(Some).collect();
    nodes
        .iter()
        .enumerate()
        .filter_map(|(n, (_, how))| match *how {
            NodeDepths::Key(k) => Some((n, k, view_memos.get_mut(k).and_then(Option::take))),
            _ => None,
        })
        .collect()
}

/// A key view's correction of each of the `units` units: each level's constrained sets
/// chained by their anchors' depths in `key_basis`, corrected apart.
fn chained_corrections(
    level_units: &[Vec<usize>],
    by_level: &[Vec<(usize, usize)>],
    key_basis: &ViewBasis,
    anchors: &[DVec3],
    units: usize,
) -> Vec<f64> {
    let mut corrections = vec![0.0; units];
    for (units_here, constraints) in level_units.iter().zip(by_level) {
        // A level without constraints is corrected nowhere.
        if constraints.is_empty() {
            continue;
        }
        let anchor_depths: Vec<f64> = units_here
            .iter()
            .map(|&u| key_basis.depth(anchors[u]))
            .collect();
        for (component, before) in components(units_here.len(), constraints) {
            let keys: Vec<f64> = component.iter().map(|&i| anchor_depths[i]).collect();
            let chain = linear_extension(&keys, &before);
            let chained: Vec<f64> = chain.iter().map(|&i| keys[i]).collect();
            for (&i, delta) in chain.iter().zip(order_corrections(&chained, ORDER_MARGIN)) {
                corrections[units_here[component[i]]] = delta;
            }
        }
    }
    corrections
}

/// The corrections and depths (unit-major, `units` × nodes) with the key
/// nodes' filled from `key_corrections` (in node order) and the rest zero.
fn key_node_depths(
    nodes: &[(Orientation, NodeDepths)],
    anchors: &[DVec3],
    key_corrections: Vec<(usize, Vec<f64>)>,
    units: usize,
) -> (Vec<f64>, Vec<f64>) {
    let base_nodes = nodes.len();
    let mut key_corrections = key_corrections.into_iter().peekable();
    let mut corrections = vec![0.0; units * base_nodes];
    let mut depths = vec![0.0; units * base_nodes];
    for (n, &(orientation, how)) in nodes.iter().enumerate() {
        if let NodeDepths::Key(_) = how {
            let basis = orientation.normalized().basis();
            let at_key = key_corrections
                .next_if(|(m, _)| *m == n)
                .map_or_else(|| vec![0.0; units], |(_, c)| c);
            for (u, delta) in at_key.into_iter().enumerate() {
                corrections[u * base_nodes + n] = delta;
                depths[u * base_nodes + n] = basis.depth(anchors[u]) + delta;
            }
        }
    }
    (corrections, depths)
}

/// The connected sets of units with at least one constraint, each with its
/// constraints re-indexed into the set.
pub(super) fn components(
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
    // Each constrained unit's index inside its set.
    let mut local = vec![0; count];
    for (members, _) in &out {
        for (i, &x) in members.iter().enumerate() {
            local[x] = i;
        }
    }
    for &(a, b) in constraints {
        let component = &mut out[slot[find(&mut root, a)]];
        component.1.push((local[a], local[b]));
    }
    out
}
