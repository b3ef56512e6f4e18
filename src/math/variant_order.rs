//! Paint orders that change with an expression: a key view drawn at a
//! parameter's key value with two shapes the other way round from its
//! rest drawing (the tongue over the lower teeth once it sticks out, a
//! hand brought in front of the face).
//!
//! Each such pair is a rule "`front` above `behind`" of one channel of the
//! model's expressions ([`crate::math::expression`]), given by one key view.
//! At parameter values x and orientation o the rules of channel c hold
//! when
//!
//! - its weight `w_c(x) ≥ ½`: the order switches halfway between the keys,
//!   where the shapes' contours are half-way between their drawings (a
//!   paint order has no in-between; halfway is where each drawing is the
//!   nearer one), and
//! - among the key views that give channel c an order, theirs is the
//!   nearest o (largest cosine between the view directions; the first on a
//!   tie), as a variant's drawing is carried to views without one.
//!
//! Holding rules act like the artist's overlap rules
//! ([`super::view_rules`]): on the units sorted against each other, over
//! the depth order, so they win over the anchors and the drawn orders; a
//! cycle among active rules is broken at the smallest depth.

use super::orientation::Orientation;
use super::paint_order::{LevelConstraint, PaintOrder};

/// The weight from which a channel's orders hold.
pub const ORDER_SWITCH_WEIGHT: f64 = 0.5;

/// "`front` above `behind`" at channel `channel`'s values, as key view
/// `view` draws them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VariantOrderRule {
    /// The channel (in the model's expressions).
    pub channel: usize,
    /// The orientation of the key view that draws the order.
    pub view: Orientation,
    /// Drawn later (nearer).
    pub front: usize,
    /// Drawn earlier.
    pub behind: usize,
}

/// The `rules` that hold at `orientation` with channel `weights` (empty:
/// at rest, none).
pub fn holding<'a>(
    rules: &'a [VariantOrderRule],
    orientation: Orientation,
    weights: &'a [f64],
) -> impl Iterator<Item = &'a VariantOrderRule> + 'a {
    let toward = orientation.basis().back;
    let closeness = move |r: &VariantOrderRule| r.view.basis().back.dot(toward);
    rules.iter().enumerate().filter_map(move |(i, rule)| {
        if weights
            .get(rule.channel)
            .is_none_or(|&w| w < ORDER_SWITCH_WEIGHT)
        {
            return None;
        }
        let here = closeness(rule);
        // Another view of the same channel nearer (or as near and first).
        let nearer = rules.iter().enumerate().any(|(j, other)| {
            other.channel == rule.channel && other.view != rule.view && {
                let there = closeness(other);
                there > here || (there == here && j < i)
            }
        });
        (!nearer).then_some(rule)
    })
}

/// Appends to `out` the level constraints of the `rules` that hold at
/// `orientation` with channel `weights` ([`holding`]), each with `tag` as
/// its rule index.
pub fn variant_constraints_into(
    rules: &[VariantOrderRule],
    paint: &PaintOrder,
    orientation: Orientation,
    weights: &[f64],
    tag: usize,
    out: &mut Vec<(LevelConstraint, usize)>,
) {
    for rule in holding(rules, orientation, weights) {
        if let Some(c) = paint.level_constraint(rule.behind, rule.front) {
            out.push((c, tag));
        }
    }
}

/// The rules of a model made of the shapes `kept` only (increasing
/// indices); rules about dropped shapes go.
pub fn restricted(rules: &[VariantOrderRule], kept: &[usize]) -> Vec<VariantOrderRule> {
    let new_index = |s: usize| kept.binary_search(&s).ok();
    rules
        .iter()
        .filter_map(|r| {
            Some(VariantOrderRule {
                front: new_index(r.front)?,
                behind: new_index(r.behind)?,
                ..*r
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rule(channel: usize, yaw: f64, front: usize, behind: usize) -> VariantOrderRule {
        VariantOrderRule {
            channel,
            view: Orientation::from_degrees(0.0, yaw),
            front,
            behind,
        }
    }

    fn active(rules: &[VariantOrderRule], yaw: f64, weights: &[f64]) -> Vec<(usize, usize)> {
        let o = Orientation::from_degrees(0.0, yaw);
        holding(rules, o, weights)
            .map(|r| (r.behind, r.front))
            .collect()
    }

    #[test]
    fn an_order_holds_from_half_its_channels_weight_from_its_nearest_view() {
        // Channel 0: the front puts 2 over 1, the side 1 over 2.
        let rules = [rule(0, 0.0, 2, 1), rule(0, 90.0, 1, 2), rule(1, 0.0, 3, 0)];
        assert!(
            active(&rules, 10.0, &[]).is_empty(),
            "at rest nothing holds"
        );
        assert!(active(&rules, 10.0, &[0.49, 0.0]).is_empty());
        assert_eq!(active(&rules, 10.0, &[0.5, 0.0]), vec![(1, 2)]);
        assert_eq!(active(&rules, 80.0, &[1.0, 0.0]), vec![(2, 1)]);
        // Halfway between the views the first view wins.
        assert_eq!(active(&rules, 45.0, &[1.0, 0.0]), vec![(1, 2)]);
        // A channel whose only view is the front holds at the side too.
        assert_eq!(active(&rules, 90.0, &[0.0, 0.7]), vec![(0, 3)]);
    }

    #[test]
    fn restricting_drops_rules_about_dropped_shapes_and_renumbers_the_rest() {
        let rules = [rule(0, 0.0, 2, 1), rule(0, 0.0, 3, 0)];
        assert_eq!(restricted(&rules, &[0, 3]), vec![rule(0, 0.0, 1, 0)]);
    }
}
