//! The artist's rules over ranges of orientations (Rivers et al. §4.2–4.3):
//! "A above B" in a region (overlap rules) and "shown" or "hidden" in a
//! region (visibility rules), with complementary sets of which exactly one
//! member shows at every orientation.
//!
//! **Overlap.** An active rule (its region holds the orientation) puts its
//! front shape after its behind shape in the draw order. Rules act on the
//! units that are sorted against each other ([`super::paint_order`]): a rule
//! between shapes of two different parts orders the parts, at the level
//! where their paths part. At each level the rules are applied over the
//! depth order as a linear extension that keeps the depth order wherever
//! no rule speaks, so rules win over anchors and the drawn order. A cycle
//! of active rules at some orientation is a conflict
//! ([`ViewRules::first_conflict`]).
//!
//! **Visibility.** A shape hidden by an active `Hidden` rule is hidden.
//! Otherwise, a shape with `Shown` rules shows exactly where one of their
//! regions holds the orientation, whatever its drawings say; a shape
//! without rules shows as drawn (its blended visibility, per-view `hidden`
//! included).

use super::orientation::Orientation;
use super::orientation_region::OrientationRegion;
pub use super::paint_order::LevelConstraint;
use super::paint_order::{PaintOrder, Unit};
use super::variant_order::VariantOrderRule;
use std::collections::HashSet;

/// "`front` above `behind`" wherever `region` holds.
#[derive(Clone, Debug, PartialEq)]
pub struct OverlapRule {
    /// Shape drawn later (nearer).
    pub front: usize,
    /// Shape drawn earlier.
    pub behind: usize,
    /// Where the rule holds.
    pub region: OrientationRegion,
}

/// Whether a visibility rule shows or hides its shapes in its region.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VisibilityKind {
    /// Shown inside the region (and, absent other `Shown` rules, hidden outside).
    Shown,
    /// Hidden inside the region.
    Hidden,
}

/// Shapes shown or hidden over a region.
#[derive(Clone, Debug, PartialEq)]
pub struct VisibilityRule {
    /// The shapes it applies to (a shape, or every shape of a group).
    pub shapes: Vec<usize>,
    /// Shows or hides.
    pub kind: VisibilityKind,
    /// Where.
    pub region: OrientationRegion,
}

/// What the rules say of one shape at one orientation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RuleVisibility {
    /// No rule speaks: as drawn.
    Drawn,
    /// Shown by a rule.
    Shown,
    /// Hidden by a rule.
    Hidden,
}

/// Every rule of a model, by shape index.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ViewRules {
    /// Overlap rules.
    pub overlaps: Vec<OverlapRule>,
    /// Visibility rules.
    pub visibility: Vec<VisibilityRule>,
    /// Complementary sets: each member a set of shapes (a shape or a group);
    /// exactly one member shows at every orientation.
    pub complementary: Vec<Vec<Vec<usize>>>,
    /// Paint orders that change with an expression ([`super::variant_order`]).
    pub variant_orders: Vec<VariantOrderRule>,
}

/// Active overlap rules that contradict each other.
#[derive(Clone, Debug, PartialEq)]
pub struct OverlapConflict {
    /// An orientation where they are all active.
    pub orientation: Orientation,
    /// The rules (indices into [`ViewRules::overlaps`]) along the cycle.
    pub rules: Vec<usize>,
}

/// Why a complementary set fails somewhere.
#[derive(Clone, Debug, PartialEq)]
pub struct ComplementFailure {
    /// Index of the set in [`ViewRules::complementary`].
    pub set: usize,
    /// An orientation where it fails.
    pub orientation: Orientation,
    /// The members (indices into the set) shown there; a member left to its
    /// drawings is listed in `undecided`.
    pub shown: Vec<usize>,
    /// Members no rule decides there.
    pub undecided: Vec<usize>,
}

/// The grid of orientations the checks visit: every `step` degrees of yaw
/// in [−180, 180) and of pitch in [−90, 90], the equator first and then
/// rows further from it (so a problem is reported where it is easiest to
/// look at), yaw 0 outwards within a row.
pub fn check_orientations(step: f64) -> impl Iterator<Item = Orientation> {
    let half_yaws = (180.0 / step).round() as i64;
    let half_pitches = (90.0 / step).round() as i64;
    let outwards = |half: i64| (0..=half).flat_map(|k| if k == 0 { vec![0] } else { vec![k, -k] });
    outwards(half_pitches).flat_map(move |j| {
        outwards(half_yaws)
            .filter(move |&i| i != half_yaws)
            .map(move |i| Orientation::from_degrees(j as f64 * step, i as f64 * step))
    })
}

/// Degrees between the orientations the checks visit: regions narrower
/// than this may escape them.
pub const CHECK_STEP_DEGREES: f64 = 1.0;

impl ViewRules {
    /// No rule at all.
    pub fn is_empty(&self) -> bool {
        self.overlaps.is_empty()
            && self.visibility.is_empty()
            && self.complementary.is_empty()
            && self.variant_orders.is_empty()
    }

    /// The rules of a model made of the shapes `kept` only (increasing
    /// indices into this model's shapes); rules about dropped shapes go.
    pub fn restricted(&self, kept: &[usize]) -> Self {
        let new_index = |s: usize| kept.binary_search(&s).ok();
        let shapes = |list: &[usize]| list.iter().filter_map(|&s| new_index(s)).collect();
        Self {
            overlaps: self
                .overlaps
                .iter()
                .filter_map(|r| {
                    Some(OverlapRule {
                        front: new_index(r.front)?,
                        behind: new_index(r.behind)?,
                        region: r.region.clone(),
                    })
                })
                .collect(),
            visibility: self
                .visibility
                .iter()
                .map(|r| VisibilityRule {
                    shapes: shapes(&r.shapes),
                    ..r.clone()
                })
                .collect(),
            complementary: self
                .complementary
                .iter()
                .map(|set| set.iter().map(|m| shapes(m)).collect())
                .collect(),
            variant_orders: super::variant_order::restricted(&self.variant_orders, kept),
        }
    }

    /// What the rules say of every shape at `orientation`, written into
    /// `out` (one per shape of a model of `shape_count`).
    pub fn visibility_into(
        &self,
        orientation: Orientation,
        shape_count: usize,
        out: &mut Vec<RuleVisibility>,
    ) {
        out.clear();
        out.resize(shape_count, RuleVisibility::Drawn);
        for rule in self
            .visibility
            .iter()
            .filter(|r| r.kind == VisibilityKind::Shown)
        {
            let inside = rule.region.contains(orientation);
            for &s in &rule.shapes {
                if let Some(v) = out.get_mut(s)
                    && *v != RuleVisibility::Shown
                {
                    *v = if inside {
                        RuleVisibility::Shown
                    } else {
                        RuleVisibility::Hidden
                    };
                }
            }
        }
        for rule in self
            .visibility
            .iter()
            .filter(|r| r.kind == VisibilityKind::Hidden)
        {
            if rule.region.contains(orientation) {
                for &s in &rule.shapes {
                    if let Some(v) = out.get_mut(s) {
                        *v = RuleVisibility::Hidden;
                    }
                }
            }
        }
    }

    /// The level constraints of the overlap rules active at `orientation`,
    /// with the index of each one's rule, written into `out`.
    pub fn active_constraints_into(
        &self,
        paint: &PaintOrder,
        orientation: Orientation,
        out: &mut Vec<(LevelConstraint, usize)>,
    ) {
        out.clear();
        for (i, rule) in self.overlaps.iter().enumerate() {
            if rule.region.contains(orientation)
                && let Some(c) = paint.level_constraint(rule.behind, rule.front)
            {
                out.push((c, i));
            }
        }
    }

    /// The first orientation of the check grid where the active overlap
    /// rules form a cycle, with the rules along it.
    pub fn first_conflict(&self, paint: &PaintOrder, step: f64) -> Option<OverlapConflict> {
        if self.overlaps.is_empty() {
            return None;
        }
        // Rules expanded from one group rule share their region: test each
        // distinct region once per orientation.
        let mut regions: Vec<&OrientationRegion> = Vec::new();
        for rule in &self.overlaps {
            if !regions.contains(&&rule.region) {
                regions.push(&rule.region);
            }
        }
        let mut seen: HashSet<Vec<bool>> = HashSet::new();
        let mut active = Vec::new();
        for orientation in check_orientations(step) {
            let mask: Vec<bool> = regions.iter().map(|r| r.contains(orientation)).collect();
            if !seen.insert(mask) {
                continue;
            }
            self.active_constraints_into(paint, orientation, &mut active);
            if let Some(rules) = cycle(&active) {
                return Some(OverlapConflict { orientation, rules });
            }
        }
        None
    }

    /// The first complementary set, and orientation of the check grid, where
    /// not exactly one member is shown and the others hidden by the rules.
    pub fn first_complement_failure(
        &self,
        shape_count: usize,
        step: f64,
    ) -> Option<ComplementFailure> {
        if self.complementary.is_empty() {
            return None;
        }
        let mut said = Vec::new();
        for orientation in check_orientations(step) {
            self.visibility_into(orientation, shape_count, &mut said);
            for (set, members) in self.complementary.iter().enumerate() {
                let (mut shown, mut undecided) = (Vec::new(), Vec::new());
                for (m, shapes) in members.iter().enumerate() {
                    let states = shapes.iter().filter_map(|&s| said.get(s));
                    let mut any_shown = false;
                    for state in states {
                        match state {
                            RuleVisibility::Shown => any_shown = true,
                            RuleVisibility::Drawn => {
                                if !undecided.contains(&m) {
                                    undecided.push(m);
                                }
                            }
                            RuleVisibility::Hidden => {}
                        }
                    }
                    if any_shown {
                        shown.push(m);
                    }
                }
                if shown.len() != 1 || !undecided.is_empty() {
                    return Some(ComplementFailure {
                        set,
                        orientation,
                        shown,
                        undecided,
                    });
                }
            }
        }
        None
    }
}

/// A cycle among `constraints` (behind → front edges per level), as the
/// rule indices along it.
pub fn cycle(constraints: &[(LevelConstraint, usize)]) -> Option<Vec<usize>> {
    // Depth-first search with colours; the stack of edges taken gives the cycle.
    let node = |level: usize, u: Unit| (level, u);
    let nodes: Vec<(usize, Unit)> = {
        let mut all: Vec<(usize, Unit)> = Vec::new();
        for (c, _) in constraints {
            for n in [node(c.level, c.behind), node(c.level, c.front)] {
                if !all.contains(&n) {
                    all.push(n);
                }
            }
        }
        all
    };
    let index = |n: (usize, Unit)| nodes.iter().position(|&m| m == n).unwrap_or(0);
    let edges: Vec<(usize, usize, usize)> = constraints
        .iter()
        .map(|(c, rule)| {
            (
                index(node(c.level, c.behind)),
                index(node(c.level, c.front)),
                *rule,
            )
        })
        .collect();
    // 0: unvisited, 1: on the stack, 2: done.
    let mut colour = vec![0u8; nodes.len()];
    for start in 0..nodes.len() {
        if colour[start] != 0 {
            continue;
        }
        // (node, next edge to try), and the edge that entered each stacked node.
        let mut stack: Vec<(usize, usize)> = vec![(start, 0)];
        let mut entered: Vec<usize> = Vec::new();
        colour[start] = 1;
        while let Some(&mut (at, ref mut next)) = stack.last_mut() {
            let Some(e) = (*next..edges.len()).find(|&e| edges[e].0 == at) else {
                colour[at] = 2;
                stack.pop();
                entered.pop();
                continue;
            };
            *next = e + 1;
            let to = edges[e].1;
            match colour[to] {
                0 => {
                    colour[to] = 1;
                    stack.push((to, 0));
                    entered.push(e);
                }
                1 => {
                    // Back edge: the cycle runs from `to` along the stack to here.
                    let from = stack.iter().position(|&(n, _)| n == to).unwrap_or(0);
                    let mut rules: Vec<usize> =
                        entered[from..].iter().map(|&e| edges[e].2).collect();
                    rules.push(edges[e].2);
                    return Some(rules);
                }
                _ => {}
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::DVec2;

    /// All pitches between two yaws, counter-clockwise from `yaw_lo` (with
    /// midpoints, so that a band wider than 180° keeps every edge shorter).
    fn band(yaw_lo: f64, yaw_hi: f64) -> OrientationRegion {
        let mid = 0.5 * (yaw_lo + yaw_hi);
        OrientationRegion::polygon(&[
            DVec2::new(yaw_lo, -90.0),
            DVec2::new(mid, -90.0),
            DVec2::new(yaw_hi, -90.0),
            DVec2::new(yaw_hi, 90.0),
            DVec2::new(mid, 90.0),
            DVec2::new(yaw_lo, 90.0),
        ])
    }

    fn overlap(front: usize, behind: usize, region: OrientationRegion) -> OverlapRule {
        OverlapRule {
            front,
            behind,
            region,
        }
    }

    #[test]
    fn a_rule_between_parts_orders_the_parts_at_the_level_they_part() {
        // Parts: 0 = Head, 1 = Head/Eye (in Head). Shapes: 0 in Eye, 1 in Head, 2 top level.
        let paint = PaintOrder {
            least_overlap_swaps: false,
            mirror: None,
            part_parents: vec![None, Some(0)],
            shape_parts: vec![Some(1), Some(0), None],
            views: Vec::new(),
        };
        assert_eq!(
            paint.level_constraint(0, 1),
            Some(LevelConstraint {
                level: 1,
                behind: Unit::Part(1),
                front: Unit::Shape(1)
            })
        );
        assert_eq!(
            paint.level_constraint(2, 0),
            Some(LevelConstraint {
                level: 0,
                behind: Unit::Shape(2),
                front: Unit::Part(0)
            })
        );
        assert_eq!(paint.level_constraint(1, 1), None);
    }

    #[test]
    fn a_cycle_is_found_only_where_all_its_rules_hold() {
        // 0 above 1 everywhere, 1 above 2 everywhere, 2 above 0 in yaw [60, 120].
        let rules = ViewRules {
            overlaps: vec![
                overlap(0, 1, OrientationRegion::Everywhere),
                overlap(1, 2, OrientationRegion::Everywhere),
                overlap(2, 0, band(60.0, 120.0)),
            ],
            ..ViewRules::default()
        };
        let paint = PaintOrder::default();
        let conflict = rules.first_conflict(&paint, 5.0).expect("a cycle");
        let yaw = conflict.orientation.yaw.to_degrees();
        assert!((60.0..=120.0).contains(&yaw), "at yaw {yaw}");
        let mut found = conflict.rules.clone();
        found.sort();
        assert_eq!(found, vec![0, 1, 2]);
        // Without the third rule's region reaching any orientation, no conflict.
        let mut fine = rules.clone();
        fine.overlaps[2].region = band(60.0, 60.5);
        assert_eq!(fine.first_conflict(&paint, 5.0), None);
    }

    #[test]
    fn shown_rules_decide_and_hidden_rules_win() {
        let rules = ViewRules {
            visibility: vec![
                VisibilityRule {
                    shapes: vec![0],
                    kind: VisibilityKind::Shown,
                    region: band(-45.0, 45.0),
                },
                VisibilityRule {
                    shapes: vec![0, 1],
                    kind: VisibilityKind::Hidden,
                    region: band(30.0, 60.0),
                },
            ],
            ..ViewRules::default()
        };
        let mut out = Vec::new();
        let at = |yaw: f64| Orientation::from_degrees(0.0, yaw);
        rules.visibility_into(at(0.0), 3, &mut out);
        assert_eq!(
            out,
            [
                RuleVisibility::Shown,
                RuleVisibility::Drawn,
                RuleVisibility::Drawn
            ]
        );
        rules.visibility_into(at(40.0), 3, &mut out);
        assert_eq!(out[..2], [RuleVisibility::Hidden, RuleVisibility::Hidden]);
        rules.visibility_into(at(90.0), 3, &mut out);
        assert_eq!(out[..2], [RuleVisibility::Hidden, RuleVisibility::Drawn]);
    }

    #[test]
    fn complementary_members_are_checked_for_exactly_one() {
        let shown = |shapes: Vec<usize>, region| VisibilityRule {
            shapes,
            kind: VisibilityKind::Shown,
            region,
        };
        // Front mouth in yaw [−45, 45], profile mouth (two shapes) elsewhere.
        let front = band(-45.0, 45.0);
        let rest = band(45.0, 315.0);
        let mut rules = ViewRules {
            visibility: vec![shown(vec![0], front), shown(vec![1, 2], rest)],
            complementary: vec![vec![vec![0], vec![1, 2]]],
            ..ViewRules::default()
        };
        assert_eq!(rules.first_complement_failure(3, 1.0), None);
        // A gap between the regions leaves no member shown there.
        rules.visibility[1].region = band(50.0, 310.0);
        let failure = rules.first_complement_failure(3, 1.0).expect("a gap");
        assert!(failure.shown.is_empty());
        let yaw = failure.orientation.yaw.to_degrees();
        assert!((45.0..=50.0).contains(&yaw.abs()), "{yaw}");
        // A member with no rule is undecided everywhere.
        rules.visibility.pop();
        let failure = rules.first_complement_failure(3, 1.0).expect("undecided");
        assert_eq!(failure.undecided, vec![1]);
    }

    #[test]
    fn restricting_drops_rules_about_missing_shapes() {
        let rules = ViewRules {
            overlaps: vec![
                overlap(0, 2, OrientationRegion::Everywhere),
                overlap(1, 2, OrientationRegion::Everywhere),
            ],
            ..ViewRules::default()
        };
        let kept = rules.restricted(&[0, 2]);
        assert_eq!(
            kept.overlaps,
            vec![overlap(0, 1, OrientationRegion::Everywhere)]
        );
    }
}
