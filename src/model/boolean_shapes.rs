//! Boolean shapes at the current orientation: each shape with an expression
//! gets the region it shows, from its operands' poses
//! ([`crate::math::boolean_region`]).

use super::components::{BooleanFill, Shape, ShapeBoolean, ShapePose};
use crate::math::boolean_region::Operand;
use crate::scene::format::FillRule;
use bevy::prelude::*;
use std::collections::HashMap;

/// Evaluates every boolean shape whose expression or any operand's pose
/// changed; the result replaces the shape's fill (and, for a union, its
/// contour as the normal field sees it) when drawn.
pub fn evaluate_boolean_shapes(
    mut commands: Commands,
    booleans: Query<(Entity, Ref<ShapeBoolean>, &ChildOf)>,
    shapes: Query<(Entity, &Shape, Ref<ShapePose>, &ChildOf)>,
) {
    if booleans.is_empty() {
        return;
    }
    // Shape file index → (pose, fill rule, changed), per root.
    let mut by_root: HashMap<Entity, HashMap<usize, (&ShapePose, bool, bool)>> = HashMap::new();
    for (_, shape, pose, parent) in &shapes {
        by_root.entry(parent.parent()).or_default().insert(
            shape.index,
            (
                pose.into_inner(),
                shape.fill_rule == FillRule::EvenOdd,
                false,
            ),
        );
    }
    for (_, shape, pose, parent) in &shapes {
        if pose.is_changed()
            && let Some(entry) = by_root
                .get_mut(&parent.parent())
                .and_then(|m| m.get_mut(&shape.index))
        {
            entry.2 = true;
        }
    }
    for (entity, boolean, parent) in &booleans {
        let Some(poses) = by_root.get(&parent.parent()) else {
            continue;
        };
        let operands = boolean.0.shapes();
        let own_changed = shapes.get(entity).is_ok_and(|(_, _, p, _)| p.is_changed());
        let changed = boolean.is_changed()
            || own_changed
            || operands
                .iter()
                .any(|s| poses.get(s).is_some_and(|(_, _, c)| *c));
        if !changed {
            continue;
        }
        let operand = |s: usize| -> Option<Operand> {
            poses
                .get(&s)
                .map(|(pose, even_odd, _)| (pose.points.as_slice(), *even_odd))
        };
        let region = boolean.0.evaluate(&operand);
        commands.entity(entity).insert(BooleanFill {
            region,
            masks: boolean.0.masks(),
        });
    }
}
