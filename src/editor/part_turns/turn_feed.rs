//! The turn tool fed pointer events on the editor's state: a press picks the
//! part (or its pivot's handle), a drag turns, rolls or moves the pivot, the
//! release makes it one undo step (see
//! [`crate::editor::part_turns::turn_tool`]).

use crate::editor::part_turns::commands::{TurnAngles, innermost_part, is_turn_keyed, part_within};
use crate::editor::part_turns::turn_tool::*;
use crate::editor::shapes::select::shape_at;
use crate::editor::state::EditorState;
use crate::editor::tool_input::{PickShape, PointerEvent};
use crate::math::DVec2;

impl EditorState {
    /// Feeds the turn tool one pointer event; `shapes` are the model's
    /// shapes as shown, back to front, for picking a part.
    pub fn feed_turn(&mut self, event: PointerEvent, view: &TurnView, shapes: &[PickShape]) {
        match event {
            PointerEvent::Down { at, shift } => self.start_turn(at, shift, view, shapes),
            PointerEvent::Move { at } => self.drag_turn(at),
            PointerEvent::Up { at } => {
                self.drag_turn(at);
                match self.parts.tool.drag.take() {
                    Some(Drag::Turn { keyed: None, .. } | Drag::Pivot { .. }) => {
                        self.document.end_gesture();
                    }
                    Some(Drag::Turn { .. }) | None => {}
                }
            }
        }
    }

    /// A press: the pivot's handle, or else the part, starts a drag.
    fn start_turn(&mut self, at: DVec2, shift: bool, view: &TurnView, shapes: &[PickShape]) {
        if self.parts.tool.busy() {
            return;
        }
        let scene = self.document.scene();
        let picked = shape_at(shapes, at, view.reach).and_then(|s| innermost_part(scene, s));
        if let Some(part) = picked {
            let inside = self.parts.selected.as_deref().is_some_and(|s| {
                scene.parts.iter().any(|p| p == s) && part_within(scene, &part, s)
            });
            if !inside {
                self.select_part(Some(&part));
            }
        }
        let part = match self.part_to_turn() {
            Ok(p) => p,
            Err(why) => return self.refuse_turn("turn part", why),
        };
        let plane = match self.pivot_plane(&part, view.orientation, view.time) {
            Ok(p) => p,
            Err(why) => return self.refuse_turn("turn part", why),
        };
        if (at - plane.image).length() <= view.reach {
            self.document.begin_gesture();
            self.message = format!("moving {part}'s pivot");
            self.parts.tool.drag = Some(Drag::Pivot {
                part,
                plane,
                from: at,
            });
            return;
        }
        let start = self.shown_turn(&part, view.time);
        let keyed = is_turn_keyed(self.document.scene(), &part)
            .then(|| self.parts.poses.get(&part).copied());
        if keyed.is_none() {
            self.document.begin_gesture();
        }
        self.message = if shift {
            format!("rolling {part} about its pivot")
        } else {
            format!("turning {part}: across yaws, up and down pitches (Shift rolls)")
        };
        self.parts.tool.drag = Some(Drag::Turn {
            part,
            start,
            angles: start,
            from: at,
            last: at,
            roll_about: shift.then_some(plane.image),
            points_per_unit: view.points_per_unit,
            keyed,
        });
    }

    /// The pointer at `at` during a drag.
    fn drag_turn(&mut self, at: DVec2) {
        let Some(mut drag) = self.parts.tool.drag.take() else {
            return;
        };
        match &mut drag {
            Drag::Turn {
                part,
                start,
                angles,
                from,
                last,
                roll_about,
                points_per_unit,
                ..
            } => {
                let next = match roll_about {
                    Some(centre) => TurnAngles {
                        roll: angles.roll + swept_angle(*centre, *last, at),
                        ..*angles
                    },
                    None => dragged_turn(*start, at - *from, *points_per_unit),
                };
                *last = at;
                if next != *angles && self.turn_part(part, next) {
                    *angles = next;
                }
            }
            Drag::Pivot { part, plane, from } => {
                let pivot = plane.pivot + plane.unproject(at - *from);
                if at != *from {
                    self.set_pivot(part, Some(pivot));
                }
            }
        }
        self.parts.tool.drag = Some(drag);
    }

    /// Aborts the turn tool's drag: what it changed goes back; `false`
    /// when no drag was under way.
    pub fn cancel_turn(&mut self) -> bool {
        match self.parts.tool.drag.take() {
            Some(Drag::Turn {
                part,
                keyed: Some(pose),
                ..
            }) => {
                match pose {
                    Some(pose) => self.parts.poses.insert(part, pose),
                    None => self.parts.poses.remove(&part),
                };
            }
            Some(_) => {
                self.document.abort_gesture();
            }
            None => return false,
        }
        self.message = "cancelled".into();
        true
    }
}
