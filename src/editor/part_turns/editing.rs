//! Part turns in the editor: the selected part (it follows the shape
//! selection to the innermost part of the shape chosen), the turn the
//! model shows for each part at the playhead, the Parts panel's and the
//! turn tool's edits of it, and each pivot as the model finds it.
//!
//! A part the timeline does not key is turned in the scene (`turns`),
//! each edit one undo step. A part the timeline keys is posed at the
//! playhead as an expression parameter is (a view state, no undo): the
//! pose holds until the playhead moves, and Key turn writes it as keys
//! there ([`pose_turns`] keeps the model at the poses).

use crate::editor::edit_error::EditError;
use crate::editor::part_turns::commands::{
    TurnAngles, check_turn, innermost_part, is_turn_keyed, key_part_turn, part_pivot, part_turn,
    set_part_lag, set_part_pivot, set_part_turn,
};
use crate::editor::part_turns::pivot_plane::PivotPlane;
use crate::editor::part_turns::state::{DefaultPivots, pivot_key};
use crate::editor::state::EditorState;
use crate::math::DVec3;
use crate::math::orientation::Orientation;
use crate::math::part_turn::SceneTurn;
use crate::math::part_turn::{PartTurn, TurnFrame, bound_turns, part_frames};
use crate::math::timeline::sample_track;
use crate::model::{PartTurns, SceneTurns};
use crate::scene::SceneDef;
use crate::view::SceneTime;
use bevy::prelude::*;

impl EditorState {
    /// Selects part `part` (or none).
    pub fn select_part(&mut self, part: Option<&str>) {
        self.parts.selected = part.map(str::to_string);
        self.parts.error = None;
    }

    /// When the shape selection changed, selects the innermost part of
    /// its first shape that lies in one.
    pub fn follow_selection(&mut self) {
        if self.parts.followed == self.selection {
            return;
        }
        self.parts.followed = self.selection.clone();
        let scene = self.document.scene();
        if let Some(part) = self
            .selection
            .iter()
            .find_map(|shape| innermost_part(scene, shape))
        {
            self.select_part(Some(&part));
        }
    }

    /// The part the turn edits work on: the selected one, or why there is none.
    pub fn part_to_turn(&self) -> Result<String, String> {
        let scene = self.document.scene();
        if scene.parts.is_empty() {
            return Err(
                "the scene has no parts to turn: group shapes into a part first \
                 (Shapes panel, Group)"
                    .into(),
            );
        }
        match &self.parts.selected {
            None => Err("select a part to turn first (Parts panel, or a shape of it)".into()),
            Some(p) if !scene.parts.contains(p) => Err(format!("there is no part called `{p}`")),
            Some(p) => Ok(p.clone()),
        }
    }

    /// The turn the model shows for `part` at `time`: its pose, else its
    /// keyed angles there over the scene's turn.
    pub fn shown_turn(&self, part: &str, time: f64) -> TurnAngles {
        if let Some(pose) = self.parts.poses.get(part) {
            return *pose;
        }
        let scene = self.document.scene();
        let mut angles = part_turn(scene, part);
        if let Some(keys) = scene.timeline.turns.get(part) {
            for angle in TurnAngles::ANGLES {
                if let Some(v) = sample_track(
                    crate::editor::part_turns::commands::angle_keys(keys, angle),
                    time,
                ) {
                    angles = angles.with(angle, v);
                }
            }
        }
        angles
    }

    /// Says in the status bar and the Parts panel why `what` was not done.
    pub fn refuse_turn(&mut self, what: &str, why: String) {
        self.message = format!("{what}: {why}");
        self.parts.error = Some(why);
    }

    /// Applies a turn edit of the scene as one undo step (a refusal is
    /// kept for the panel).
    fn edit_turns(
        &mut self,
        what: &str,
        edit: impl FnOnce(&mut SceneDef) -> Result<(), EditError>,
    ) -> bool {
        match self.document.apply(edit) {
            Ok(()) => {
                self.message = what.to_string();
                self.parts.error = None;
                true
            }
            Err(e) => {
                self.refuse_turn(what, e.to_string());
                false
            }
        }
    }

    /// Turns `part` to `angles`: in the scene (one undo step, or part of
    /// the gesture under way), or, when the timeline keys it, as its pose
    /// at the playhead.
    pub fn turn_part(&mut self, part: &str, angles: TurnAngles) -> bool {
        let what = format!(
            "{part} turned to pitch {:.1}°, yaw {:.1}°, roll {:.1}°",
            angles.pitch, angles.yaw, angles.roll
        );
        if is_turn_keyed(self.document.scene(), part) {
            if let Err(e) = check_turn(self.document.scene(), part, angles) {
                self.refuse_turn(&what, e.to_string());
                return false;
            }
            self.parts.poses.insert(part.to_string(), angles);
            self.message = format!(
                "{what} at the playhead: its turn is keyed, so Key turn keys it there \
                 (moving the playhead drops it)"
            );
            self.parts.error = None;
            return true;
        }
        self.edit_turns(&what, |scene| set_part_turn(scene, part, angles))
    }

    /// Puts `part` back to no turn (see [`Self::turn_part`]).
    pub fn reset_turn(&mut self, part: &str) -> bool {
        self.turn_part(part, TurnAngles::default())
    }

    /// Gives `part` the pivot `pivot`, or with `None` the default one (one undo step).
    pub fn set_pivot(&mut self, part: &str, pivot: Option<DVec3>) -> bool {
        let what = match pivot {
            Some(p) => format!("{part}'s pivot at ({:.3}, {:.3}, {:.3})", p.x, p.y, p.z),
            None => format!("{part}'s pivot back to its default"),
        };
        self.edit_turns(&what, |scene| set_part_pivot(scene, part, pivot))
    }

    /// Makes `part` trail its parent by `lag` seconds on the timeline (one
    /// undo step; see [`set_part_lag`]).
    pub fn set_lag(&mut self, part: &str, lag: f64) -> bool {
        let what = if lag > 0.0 {
            format!("{part} trails its parent by {lag:.2} s")
        } else {
            format!("{part} follows its parent at once")
        };
        self.edit_turns(&what, |scene| set_part_lag(scene, part, lag))
    }

    /// Whether Key (K) keys the selected part's turn rather than the
    /// model's orientation: the Turn part tool is in use with a part selected.
    pub fn keys_part_turn(&self) -> bool {
        self.tool == crate::editor::state::Tool::TurnPart && self.parts.selected.is_some()
    }

    /// Keys the selected part's turn as shown at `time` there (one undo
    /// step; a key at that time takes the new angles).
    pub fn key_turn(&mut self, time: f64) -> bool {
        let part = match self.part_to_turn() {
            Ok(p) => p,
            Err(why) => {
                self.refuse_turn("key turn", why);
                return false;
            }
        };
        let angles = self.shown_turn(&part, time);
        let what = format!(
            "keyed {part}'s turn at {time:.2} s (pitch {:.1}°, yaw {:.1}°, roll {:.1}°)",
            angles.pitch, angles.yaw, angles.roll
        );
        let done = self.edit_turns(&what, |scene| key_part_turn(scene, &part, time, angles));
        if done {
            self.parts.poses.remove(&part);
        }
        done
    }

    /// `part`'s pivot and whether the scene gives it (else the model's default).
    pub fn part_pivot(&mut self, part: &str) -> Result<(DVec3, bool), String> {
        if let Some(p) = part_pivot(self.document.scene(), part) {
            return Ok((p, true));
        }
        let index = crate::editor::part_turns::commands::require_part(self.document.scene(), part)
            .map_err(|e| e.to_string())?;
        let found = self.default_pivots()?;
        Ok((
            found.pivots.get(index).copied().unwrap_or(DVec3::ZERO),
            false,
        ))
    }

    /// The model's default pivots for the document as it is (found again
    /// only when what they depend on changed, and not during a gesture: a
    /// drag of a contour would build the model once a frame, so the pivots
    /// found before it stand until it ends).
    fn default_pivots(&mut self) -> Result<&DefaultPivots, String> {
        let revision = self.document.revision();
        let scene = self.document.scene();
        let dragging = self.document.in_gesture() && self.parts.pivots.is_some();
        let fresh = dragging
            || self
                .parts
                .pivots
                .as_ref()
                .is_some_and(|p| p.revision == revision || p.key == pivot_key(scene));
        if !fresh {
            self.parts.pivots = Some(DefaultPivots::find(scene, revision)?);
        }
        let found = self
            .parts
            .pivots
            .as_mut()
            .ok_or_else(|| "the pivots were not found".to_string())?;
        if !dragging {
            found.revision = revision;
        }
        Ok(found)
    }

    /// Every part's turn as the model shows it at orientation `o` and
    /// `time` (the bound parameters' angles added), with its pivot, and
    /// each part's frame.
    fn turn_frames(&mut self, o: Orientation, time: f64) -> Result<Vec<Option<TurnFrame>>, String> {
        let parts = self.document.scene().parts.clone();
        let mut turns = Vec::with_capacity(parts.len());
        for (i, part) in parts.iter().enumerate() {
            let a = self.shown_turn(part, time);
            let (pivot, _) = self.part_pivot(part)?;
            turns.push(PartTurn::new(
                i,
                [a.pitch, a.yaw, a.roll].map(f64::to_radians),
                pivot,
            ));
        }
        let values: Vec<f64> = self
            .document
            .scene()
            .parameters
            .iter()
            .map(|p| self.parameter_value(&p.name))
            .collect();
        let found = self.default_pivots()?;
        let mut bound = Vec::new();
        bound_turns(&turns, &found.bindings, &values, &mut bound);
        let range = found.range;
        Ok(part_frames(&found.paint, o, &bound, &|o| range.clamp(o)))
    }

    /// `part`'s pivot as seen at orientation `o` and `time` (see [`PivotPlane`]).
    pub fn pivot_plane(
        &mut self,
        part: &str,
        o: Orientation,
        time: f64,
    ) -> Result<PivotPlane, String> {
        let index = crate::editor::part_turns::commands::require_part(self.document.scene(), part)
            .map_err(|e| e.to_string())?;
        let (pivot, _) = self.part_pivot(part)?;
        let frames = self.turn_frames(o, time)?;
        let parent = self
            .default_pivots()?
            .paint
            .part_parents
            .get(index)
            .copied()
            .flatten();
        let frame = parent
            .and_then(|p| frames.get(p).copied().flatten())
            .unwrap_or(TurnFrame::root(o));
        Ok(PivotPlane::in_frame(pivot, &frame))
    }
}

/// Puts `part`'s turn in `turns` at `a`, only when it moves.
fn put_turn(turns: &mut Mut<PartTurns>, part: &str, a: TurnAngles) {
    let Some(index) = turns.parts.iter().position(|p| p == part) else {
        return;
    };
    let radians = (
        a.pitch.to_radians(),
        a.yaw.to_radians(),
        a.roll.to_radians(),
    );
    let same = turns
        .turns
        .iter()
        .find(|t| t.part == index)
        .is_some_and(|t| (t.pitch, t.yaw, t.roll) == radians);
    if !same {
        let _ = turns.set(part, a.pitch, a.yaw, a.roll);
    }
}

/// `part`'s turn in `turns`, degrees (zero when it has none).
fn model_turn(turns: &PartTurns, part: &str) -> TurnAngles {
    let index = turns.parts.iter().position(|p| p == part);
    turns
        .turns
        .iter()
        .find(|t| Some(t.part) == index)
        .map_or_else(TurnAngles::default, |t| TurnAngles {
            pitch: t.pitch.to_degrees(),
            yaw: t.yaw.to_degrees(),
            roll: t.roll.to_degrees(),
        })
}

/// Keeps the model at the keyed parts' poses. When the playhead moves
/// the poses are dropped: the timeline has just put the keyed angles, and
/// the others go back to the scene's.
pub fn pose_turns(
    mut state: ResMut<EditorState>,
    time: Option<Res<SceneTime>>,
    mut models: Query<&mut PartTurns>,
) {
    let Some(mut turns) = state.shown.root.and_then(|r| models.get_mut(r).ok()) else {
        return;
    };
    if time.is_some_and(|t| t.is_changed()) && !state.parts.poses.is_empty() {
        let dropped: Vec<String> = std::mem::take(&mut state.parts.poses).into_keys().collect();
        let scene = state.document.scene();
        for part in dropped {
            let timeline = model_turn(&turns, &part);
            let mut angles = part_turn(scene, &part);
            if let Some(keys) = scene.timeline.turns.get(&part) {
                for angle in TurnAngles::ANGLES {
                    if !crate::editor::part_turns::commands::angle_keys(keys, angle).is_empty() {
                        angles = angles.with(angle, timeline.get(angle));
                    }
                }
            }
            put_turn(&mut turns, &part, angles);
        }
    }
    for (part, pose) in &state.parts.poses {
        put_turn(&mut turns, part, *pose);
    }
}

/// Writes the scene's turns into the model's `turns` (the bound parts'
/// too, as a respawn would); a part the timeline turns keeps the angles
/// it has (the timeline's), taking only its pivot.
pub fn update_turns_in_place(
    state: &EditorState,
    turns: &mut Mut<PartTurns>,
    scene_turns: Option<Mut<SceneTurns>>,
) {
    use crate::scene::part_turns::{resolve_bindings, resolve_turns, with_bound_parts};
    let scene = state.document.scene();
    let bindings = resolve_bindings(scene).unwrap_or_default();
    let resolved = with_bound_parts(resolve_turns(scene).unwrap_or_default(), &bindings);
    // What the timeline's follow-through starts from (it applies again).
    if let Some(mut scene_turns) = scene_turns
        && scene_turns.0 != resolved
    {
        scene_turns.0 = resolved.clone();
    }
    let timed = |part: usize| {
        scene
            .parts
            .get(part)
            .is_some_and(|name| scene.timeline.turns.get(name).is_some())
    };
    let mut next: Vec<_> = resolved
        .iter()
        .map(|r| match turns.turns.iter().find(|t| t.part == r.part) {
            Some(now) if timed(r.part) => SceneTurn {
                pivot: r.pivot,
                ..*now
            },
            _ => *r,
        })
        .collect();
    let kept: Vec<SceneTurn> = turns
        .turns
        .iter()
        .filter(|t| timed(t.part) && !next.iter().any(|n| n.part == t.part))
        .map(|t| SceneTurn { pivot: None, ..*t })
        .collect();
    next.extend(kept);
    if turns.turns != next {
        turns.turns = next;
    }
}
