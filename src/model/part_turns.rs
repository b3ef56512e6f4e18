//! Part turns in the model: the scene's turns with their pivots (given,
//! or each part's default, [`crate::math::part_turn::default_pivot`]), and
//! the component that holds them on a root.

use crate::math::orientation_space::{OrientationSpace, ShapeViews};
use crate::math::paint_order::PaintOrder;
use crate::math::part_turn::{PartTurn, PivotView, default_pivot};
use crate::scene::part_turns::ResolvedTurn;
use bevy::prelude::*;

/// The parts turned relative to their parents (on the root), from the
/// scene's `turns`, with the scene's part names (`.1`, the index of each
/// turn's part); a game or the timeline may change them.
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct PartTurns(pub Vec<ResolvedTurn>, pub Vec<String>);

impl PartTurns {
    /// Turns part `name` by (pitch, yaw, roll) degrees relative to its
    /// parent, keeping its pivot; an unknown part is refused with the
    /// scene's parts named.
    pub fn set(&mut self, name: &str, pitch: f64, yaw: f64, roll: f64) -> Result<(), String> {
        let Some(part) = self.1.iter().position(|p| p == name) else {
            return Err(crate::scene::unknown_name::unknown_name(
                "part",
                "parts",
                name,
                self.1.iter().map(String::as_str),
            ));
        };
        let pivot = self.0.iter().find(|t| t.part == part).and_then(|t| t.pivot);
        self.0.retain(|t| t.part != part);
        self.0.push(ResolvedTurn {
            part,
            pitch: pitch.to_radians(),
            yaw: yaw.to_radians(),
            roll: roll.to_radians(),
            pivot,
        });
        Ok(())
    }
}

/// The parameters that drive part turns (on the root), from the scene's
/// `bindings`.
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct TurnBindings(pub Vec<crate::math::part_turn::TurnBinding>);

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
    turns: &[ResolvedTurn],
) -> Vec<PartTurn> {
    let views = space.key_orientations();
    turns
        .iter()
        .map(|turn| {
            let pivot = turn.pivot.unwrap_or_else(|| {
                let count = space.shape_count().min(inputs.len());
                let parent = paint.part_parents.get(turn.part).copied().flatten();
                let inside = |s: &usize| in_part(paint, *s, turn.part);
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
            });
            PartTurn {
                part: turn.part,
                pitch: turn.pitch,
                yaw: turn.yaw,
                roll: turn.roll,
                pivot,
            }
        })
        .collect()
}
