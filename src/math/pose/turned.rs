//! The model posed with turned parts (see [`crate::math::part_turn`]).
//!
//! Every shape is posed in the frame of the innermost turned part around it
//! (the model's own frame for the others): blended at that frame's
//! orientation, with the view rules' visibility there, and placed by the
//! frame's map. **Depth:** a turned part sorts among its parent's units at
//! its depth in the parent's frame (its pivot side of the model, as the
//! drawn orders say at the parent's orientation); the units inside it sort
//! among themselves at their depths in its own frame. The overlap rules act
//! at the model's orientation.

use super::*;
use crate::math::part_turn::{PartTurn, TurnFrame, part_frames};

/// [`pose_model_expressed_into`] with `turns`; `clamp` moves each part's
/// orientation into the model's range. Without turns it is exactly
/// [`pose_model_expressed_into`].
pub fn pose_model_turned_into(
    space: &OrientationSpace,
    rules: &ViewRules,
    orientation: Orientation,
    weights: &[f64],
    turns: &[PartTurn],
    clamp: &dyn Fn(Orientation) -> Orientation,
    pose: &mut ModelPose,
) {
    if turns.is_empty() {
        pose_model_expressed_into(space, rules, orientation, weights, pose);
        return;
    }
    let orientation = orientation.normalized();
    let order = space.depth_order();
    let parts = order.parts();
    let frames = part_frames(parts, orientation, turns, clamp);
    let shape_frame = |s: usize| {
        parts
            .shape_parts
            .get(s)
            .copied()
            .flatten()
            .and_then(|p| frames[p])
    };
    // The model's frame first, leaving the turned parts' shapes to theirs.
    pose_unsorted_into(
        space,
        rules,
        orientation,
        weights,
        &|s| shape_frame(s).is_some(),
        pose,
    );
    // Each distinct turned frame, with its blend, rules and depths.
    let mut turned: Vec<Turned> = Vec::new();
    let frame_index =
        |frame: &TurnFrame, turned: &[Turned]| turned.iter().position(|t| t.frame == *frame);
    for frame in frames.iter().flatten() {
        if frame_index(frame, &turned).is_none() {
            let blend = space.blend_at(frame.orientation);
            let held = space.order_blend_at(frame.orientation, &blend);
            let mut visibility = Vec::new();
            rules.visibility_into(frame.orientation, space.shape_count(), &mut visibility);
            let mut depths = Vec::new();
            order.blended_depths_into(&held.pairs(), &mut depths);
            turned.push(Turned {
                frame: *frame,
                held,
                visibility,
                depths,
            });
        }
    }
    for s in 0..space.shape_count() {
        let Some(frame) = shape_frame(s) else {
            continue;
        };
        let Some(here) = frame_index(&frame, &turned).map(|f| &turned[f]) else {
            continue;
        };
        let posed = &mut pose.shapes[s];
        let blended = space.blend_shape_beyond_into(
            s,
            &here.held,
            frame.orientation,
            weights,
            &mut posed.points,
        );
        for p in &mut posed.points {
            *p = frame.place(*p + blended.center);
        }
        posed.center = frame.place(blended.center);
        posed.visibility = match here.visibility.get(s) {
            Some(RuleVisibility::Shown) => 1.0,
            Some(RuleVisibility::Hidden) => 0.0,
            _ => blended.visibility,
        };
        posed.depth = here.depths.get(s).copied().unwrap_or(posed.depth);
        pose.unit_depths[s] = posed.depth;
    }
    // A part unit inside a turned part sorts at its depth in that part's
    // frame; a turned part itself keeps its depth in its parent's.
    let shapes = space.shape_count();
    for (p, parent) in parts.part_parents.iter().enumerate() {
        let Some(frame) = parent.and_then(|q| frames[q]) else {
            continue;
        };
        if let Some(f) = frame_index(&frame, &turned)
            && let Some(&d) = turned[f].depths.get(shapes + p)
            && let Some(slot) = pose.unit_depths.get_mut(shapes + p)
        {
            *slot = d;
        }
    }
    sort_pose(space, rules, weights, pose);
}

/// One turned frame and what the pose reads at its orientation.
struct Turned {
    frame: TurnFrame,
    /// The node weights at the frame's orientation, held beyond the hull
    /// (see [`crate::math::orientation_space::OrderBlend`]).
    held: crate::math::orientation_space::OrderBlend,
    /// What the view rules say there, per shape.
    visibility: Vec<RuleVisibility>,
    /// Every unit's depth there.
    depths: Vec<f64>,
}
