//! Part turns in the model: the scene's turns with their pivots (given,
//! or each part's default, [`crate::math::part_turn::default_pivot`]), and
//! the component that holds them on a root.

use crate::math::orientation_space::{OrientationSpace, ShapeViews};
use crate::math::paint_order::PaintOrder;
use crate::math::part_turn::turn_keeping_pivot;
use crate::math::part_turn::{PartTurn, PivotView, SceneTurn, TurnBinding, default_pivot};
use bevy::prelude::*;

/// The parts turned relative to their parents (on the root), from the
/// scene's `turns`; a game or the timeline may change them.
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct PartTurns {
    /// The turns of the moment.
    pub turns: Vec<SceneTurn>,
    /// The scene's part names, by the index each turn's `part` holds.
    pub parts: Vec<String>,
}

impl PartTurns {
    /// Turns part `name` by (pitch, yaw, roll) degrees relative to its
    /// parent, keeping its pivot; an unknown part is refused with the
    /// scene's parts named.
    pub fn set(&mut self, name: &str, pitch: f64, yaw: f64, roll: f64) -> Result<(), String> {
        let Some(part) = self.parts.iter().position(|p| p == name) else {
            return Err(crate::scene::unknown_name::unknown_name(
                "part",
                "parts",
                name,
                self.parts.iter().map(String::as_str),
            ));
        };
        let angles = [pitch, yaw, roll].map(f64::to_radians);
        turn_keeping_pivot(&mut self.turns, &part, angles);
        Ok(())
    }
}

/// The parameters that drive part turns (on the root), from the scene's
/// `bindings`.
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct TurnBindings(pub Vec<TurnBinding>);

/// Whether shape `s` lies in part `part` or in a part inside it.
pub fn in_part(paint: &PaintOrder, s: usize, part: usize) -> bool {
    let mut at = paint.shape_parts.get(s).copied().flatten();
    for _ in 0..=paint.part_parents.len() {
        match at {
            Some(p) if p == part => return true,
            Some(p) => at = paint.part_parents.get(p).copied().flatten(),
            None => return false,
        }
    }
    false
}

/// `turns` with every pivot: the one given, else the part's default
/// ([`default_pivot`]): where its shapes' drawings in the key views
/// (`inputs`, by space shape index) meet those of what it hangs
/// from — its parent part's other shapes, or every other shape for a
/// top-level part — about its anchor in `space`.
pub fn with_pivots(
    space: &OrientationSpace,
    inputs: &[ShapeViews],
    paint: &PaintOrder,
    turns: &[SceneTurn],
) -> Vec<PartTurn> {
    let views = space.key_orientations();
    turns
        .iter()
        .map(|turn| {
            let pivot = turn
                .pivot
                .unwrap_or_else(|| part_default_pivot(space, inputs, paint, &views, turn.part));
            turn.with_pivot(pivot)
        })
        .collect()
}

/// Part `part`'s default pivot ([`default_pivot`]) in the key `views`
/// (space view index, orientation); see [`with_pivots`].
fn part_default_pivot(
    space: &OrientationSpace,
    inputs: &[ShapeViews],
    paint: &PaintOrder,
    views: &[(usize, crate::math::orientation::Orientation)],
    part: usize,
) -> bevy::math::DVec3 {
    let count = space.shape_count().min(inputs.len());
    let parent = paint.part_parents.get(part).copied().flatten();
    let inside = |s: &usize| in_part(paint, *s, part);
    let shapes: Vec<usize> = (0..count).filter(inside).collect();
    let others: Vec<usize> = (0..count)
        .filter(|s| !inside(s) && parent.is_none_or(|q| in_part(paint, *s, q)))
        .collect();
    let anchor = shapes
        .first()
        .map_or(bevy::math::DVec3::ZERO, |&s| space.anchor(s).position);
    let drawn = |s: usize, v: usize| {
        inputs[s]
            .drawings
            .get(v)
            .and_then(|d| d.as_ref())
            .map(|d| d.points.as_slice())
    };
    let pivot_views: Vec<PivotView> = views
        .iter()
        .map(|&(v, orientation)| PivotView {
            orientation,
            part: shapes.iter().filter_map(|&s| drawn(s, v)).collect(),
            others: others
                .iter()
                .filter_map(|&s| drawn(s, v).map(|d| (d, inputs[s].closed)))
                .collect(),
        })
        .collect();
    default_pivot(anchor, &pivot_views)
}
