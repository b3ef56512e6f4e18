//! What the depth order remembers between builds: whether two shapes'
//! drawings overlap in each key view, and each view's level constraints.
//!
//! An edit forgets only the edited shapes ([`OverlapMemo::forget`]); the
//! next build then tests the forgotten shapes' pairs alone, and finds each
//! level's constraints again only for the pairs with a forgotten member:
//! O(d·N) pairs per view for d edited units among N, not N²/2.

use super::{DrawingBoxes, Unit};
use crate::math::parallel::parallel_map;
use std::collections::BTreeMap;

/// Whether two shapes' drawings overlap in each key view, computed once per
/// pair and kept between builds, with every view's level constraints as
/// last built. One byte per pair and view (0 unknown, 1 apart, 2
/// overlapping), the pairs of a view as a triangle.
#[derive(Clone, Debug, Default)]
pub struct OverlapMemo {
    shapes: usize,
    views: Vec<Vec<u8>>,
    /// The shapes forgotten since a build last read the memo.
    forgotten: Vec<bool>,
    /// Each view's level constraints, as last built.
    constraints: Vec<ViewConstraints>,
    /// The levels and the units' members those constraints were built for.
    structure: (Vec<Vec<Unit>>, Vec<Vec<usize>>),
    /// Every shape's drawings' boxes, per key view (`None`: not shown).
    boxes: Vec<Vec<Option<DrawingBoxes>>>,
    /// The shapes whose boxes are to be found again.
    boxes_stale: Vec<bool>,
}

/// One key view's level constraints as last built, and what they were
/// built from beyond the overlaps: the view's drawn order and the shapes
/// shown there.
#[derive(Clone, Debug, Default)]
pub(super) struct ViewConstraints {
    built_for: Option<(Option<Vec<usize>>, Vec<bool>)>,
    /// Per level, the pairs (i, j), i < j, of the level's units (indices
    /// into the level) with a constraint: (i behind j, j behind i).
    levels: Vec<BTreeMap<(usize, usize), (bool, bool)>>,
}

/// One view's share of the memo, handed to a build's job for that view.
pub(super) struct ViewMemo<'a> {
    /// The view's overlaps, for [`OverlapMemo::remembered`].
    pub known: &'a mut Vec<u8>,
    /// The view's level constraints.
    pub constraints: &'a mut ViewConstraints,
}

impl OverlapMemo {
    /// Nothing known, for `shapes` shapes in `views` key views.
    pub fn new(shapes: usize, views: usize) -> Self {
        Self {
            shapes,
            views: vec![vec![0; Self::pairs(shapes)]; views],
            forgotten: vec![false; shapes],
            constraints: vec![ViewConstraints::default(); views],
            structure: Default::default(),
            boxes: Vec::new(),
            boxes_stale: vec![true; shapes],
        }
    }

    /// Whether it is laid out for `shapes` shapes in `views` views.
    pub fn fits(&self, shapes: usize, views: usize) -> bool {
        self.shapes == shapes && self.views.len() == views
    }

    /// Forgets every pair of `shape` (its drawings changed).
    pub fn forget(&mut self, shape: usize) {
        for known in &mut self.views {
            for other in 0..self.shapes {
                if other != shape {
                    known[Self::slot(shape, other)] = 0;
                }
            }
        }
        if let Some(f) = self.forgotten.get_mut(shape) {
            *f = true;
        }
        if let Some(f) = self.boxes_stale.get_mut(shape) {
            *f = true;
        }
    }

    /// Every shape's drawings' boxes for `shapes` shapes, taken out of the
    /// memo (give them back with [`Self::keep_boxes`]): those kept, and
    /// `boxes_of(s)` for the shapes forgotten since (all of them when the
    /// memo holds another number of shapes), across the cores.
    pub fn take_boxes(
        &mut self,
        shapes: usize,
        boxes_of: impl Fn(usize) -> Vec<Option<DrawingBoxes>> + Sync,
    ) -> Vec<Vec<Option<DrawingBoxes>>> {
        let mut boxes = std::mem::take(&mut self.boxes);
        let all = boxes.len() != shapes || self.boxes_stale.len() != shapes;
        if all {
            boxes = vec![Vec::new(); shapes];
        }
        let stale: Vec<usize> = (0..shapes)
            .filter(|&s| all || self.boxes_stale[s])
            .collect();
        let found = parallel_map(stale.clone(), &boxes_of);
        for (s, b) in stale.into_iter().zip(found) {
            boxes[s] = b;
        }
        self.boxes_stale = vec![false; shapes];
        boxes
    }

    /// Keeps `boxes` (from [`Self::take_boxes`]) for the next build.
    pub fn keep_boxes(&mut self, boxes: Vec<Vec<Option<DrawingBoxes>>>) {
        if boxes.len() != self.boxes_stale.len() {
            self.boxes_stale = vec![false; boxes.len()];
        }
        self.boxes = boxes;
    }

    /// Pairs of `shapes` shapes: one view's triangle.
    pub(super) fn pairs(shapes: usize) -> usize {
        shapes * shapes.saturating_sub(1) / 2
    }

    /// Index of the pair {a, b}, a ≠ b: row max(a, b) of the triangle.
    fn slot(a: usize, b: usize) -> usize {
        let (i, j) = (a.min(b), a.max(b));
        j * (j - 1) / 2 + i
    }

    /// Starts a build over `levels` of units with `members`: each view's
    /// share, the shapes forgotten since the last build (which the build
    /// then knows again), and whether the constraints kept were built for
    /// the same levels and members.
    pub(super) fn start_build(
        &mut self,
        levels: &[Vec<Unit>],
        members: &[Vec<usize>],
    ) -> (Vec<ViewMemo<'_>>, Vec<bool>, bool) {
        let same = self.structure.0 == levels && self.structure.1 == members;
        if !same {
            self.structure = (levels.to_vec(), members.to_vec());
        }
        let forgotten = std::mem::replace(&mut self.forgotten, vec![false; self.shapes]);
        let views = self
            .views
            .iter_mut()
            .zip(&mut self.constraints)
            .map(|(known, constraints)| ViewMemo { known, constraints })
            .collect();
        (views, forgotten, same)
    }

    /// The overlap of a ≠ b in one view's pairs `known`, from `compute` the
    /// first time.
    pub(super) fn remembered(
        known: &mut [u8],
        a: usize,
        b: usize,
        compute: impl FnOnce() -> bool,
    ) -> bool {
        let slot = &mut known[Self::slot(a, b)];
        if *slot == 0 {
            *slot = if compute() { 2 } else { 1 };
        }
        *slot == 2
    }

    /// The overlap of a ≠ b in `view`, from `compute` the first time.
    #[cfg(test)]
    pub(super) fn get(
        &mut self,
        view: usize,
        a: usize,
        b: usize,
        compute: impl FnOnce() -> bool,
    ) -> bool {
        Self::remembered(&mut self.views[view], a, b, compute)
    }
}

/// The inputs of one view's level constraints.
pub(super) struct LevelInputs<'a> {
    /// The units of each level, as unit indices.
    pub levels: &'a [Vec<usize>],
    /// The shapes in each unit.
    pub members: &'a [Vec<usize>],
    /// Each shape's rank in the view's drawn order, where shown.
    pub ranks: &'a [Option<usize>],
    /// The view's drawn order (the ranks' source).
    pub drawn: Option<&'a Vec<usize>>,
    /// The shapes whose drawings changed since the last build.
    pub forgotten: &'a [bool],
    /// Whether the levels and members are those of the last build.
    pub same_structure: bool,
}

impl ViewConstraints {
    /// Every level's constraints (see [`pair_constraint`]), in the order
    /// pairs (i, j), i < j, come by i then j, (i, j) before (j, i); the
    /// pairs none of whose units changed are taken from the last build.
    pub(super) fn level_constraints(
        &mut self,
        inputs: &LevelInputs,
        mut overlap: impl FnMut(usize, usize) -> bool,
    ) -> Vec<Vec<(usize, usize)>> {
        let shown: Vec<bool> = inputs.ranks.iter().map(Option::is_some).collect();
        let reusable = inputs.same_structure
            && self.levels.len() == inputs.levels.len()
            && self
                .built_for
                .as_ref()
                .is_some_and(|(drawn, _)| drawn.as_ref() == inputs.drawn);
        // A shape is stale where its drawings changed or it was shown or
        // hidden since; a unit where any of its members is.
        let stale_shape: Vec<bool> = (0..shown.len())
            .map(|s| {
                inputs.forgotten.get(s).copied().unwrap_or(true)
                    || self
                        .built_for
                        .as_ref()
                        .is_none_or(|(_, was)| was.get(s) != Some(&shown[s]))
            })
            .collect();
        if !reusable {
            self.levels = vec![BTreeMap::new(); inputs.levels.len()];
        }
        let mut out = Vec::with_capacity(inputs.levels.len());
        for (level, pairs) in inputs.levels.iter().zip(&mut self.levels) {
            let stale: Vec<usize> = (0..level.len())
                .filter(|&i| !reusable || inputs.members[level[i]].iter().any(|&s| stale_shape[s]))
                .collect();
            if stale.is_empty() {
                out.push(constraints_of(pairs));
                continue;
            }
            let mut is_stale = vec![false; level.len()];
            for &i in &stale {
                is_stale[i] = true;
            }
            pairs.retain(|&(i, j), _| !is_stale[i] && !is_stale[j]);
            for &i in &stale {
                for (j, &j_stale) in is_stale.iter().enumerate() {
                    // A pair of two stale units is found once, from its first.
                    if j == i || (j_stale && j < i) {
                        continue;
                    }
                    let (a, b) = (i.min(j), i.max(j));
                    let ways = pair_constraint(
                        &inputs.members[level[a]],
                        &inputs.members[level[b]],
                        inputs.ranks,
                        &mut overlap,
                    );
                    if ways != (false, false) {
                        pairs.insert((a, b), ways);
                    }
                }
            }
            out.push(constraints_of(pairs));
        }
        self.built_for = Some((inputs.drawn.cloned(), shown));
        out
    }
}

/// A level's constraints from its pairs, in the pairs' order: (i, j) where
/// i is behind j, then (j, i) where j is behind i.
fn constraints_of(pairs: &BTreeMap<(usize, usize), (bool, bool)>) -> Vec<(usize, usize)> {
    let mut constraints = Vec::new();
    for (&(i, j), &(i_first, j_first)) in pairs {
        if i_first {
            constraints.push((i, j));
        }
        if j_first {
            constraints.push((j, i));
        }
    }
    constraints
}

/// Whether unit i must be behind unit j, and j behind i, for two units of
/// one level with members `first` and `second`: some member of one
/// overlaps some member of the other and is drawn before it.
pub(super) fn pair_constraint(
    first: &[usize],
    second: &[usize],
    ranks: &[Option<usize>],
    overlap: &mut impl FnMut(usize, usize) -> bool,
) -> (bool, bool) {
    let (mut i_first, mut j_first) = (false, false);
    for &a in first {
        let Some(ra) = ranks[a] else { continue };
        for &b in second {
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
    (i_first, j_first)
}
