//! The turn tool: a drag in the viewport turns the selected part as a
//! trackball turns. A drag of `d` points right yaws it by −0.4°·d, down
//! pitches it by +0.4°·d (the model's own drag rule,
//! [`DEGREES_PER_PIXEL`]; pitch held within ±90°); with Shift held at the
//! press it rolls about its pivot instead, by the angle the pointer sweeps
//! round the pivot's image. A press on the pivot's handle drags the pivot
//! in the screen plane; a press on a shape of another part selects that
//! part first. One drag is one undo step (a keyed part's drag is its pose
//! at the playhead, see [`super::part_turns`]); Escape puts back what the
//! drag changed.
//!
//! The tool is fed pointer positions in the image plane of the current
//! orientation (model units, y up, the camera's roll taken out), with a
//! [`TurnView`] saying how the viewport shows them.

use super::commands::{TurnAngles, innermost_part, is_turn_keyed, part_within};
use super::part_turns::PivotPlane;
use super::select::shape_at;
use super::state::EditorState;
use super::tool_input::{PickShape, PointerEvent};
use crate::math::DVec2;
use crate::math::orientation::Orientation;
use crate::view::camera::DEGREES_PER_PIXEL;

/// How the viewport shows what the turn tool is fed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TurnView {
    /// The model's orientation.
    pub orientation: Orientation,
    /// The playhead, seconds.
    pub time: f64,
    /// Points (the drag's unit for angles) per model unit.
    pub points_per_unit: f64,
    /// How near the pointer must be to grab the pivot, in model units.
    pub reach: f64,
}

/// A drag under way.
#[derive(Clone, Debug, PartialEq)]
enum Drag {
    /// Turning a part.
    Turn {
        part: String,
        /// Its turn when the drag began.
        start: TurnAngles,
        /// Its turn now.
        angles: TurnAngles,
        /// Where the drag began and where the pointer was last.
        from: DVec2,
        last: DVec2,
        /// Rolling about this point (the pivot's image), else pitch and yaw.
        roll_about: Option<DVec2>,
        /// The view's points per model unit.
        points_per_unit: f64,
        /// A keyed part: its pose when the drag began (put back by Escape);
        /// `None`: the part is turned in the scene, in a gesture.
        keyed: Option<Option<TurnAngles>>,
    },
    /// Moving a part's pivot in the screen plane.
    Pivot {
        part: String,
        plane: PivotPlane,
        from: DVec2,
    },
}

/// The turn tool's state.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TurnTool {
    drag: Option<Drag>,
}

impl TurnTool {
    /// Whether a drag is under way.
    pub fn busy(&self) -> bool {
        self.drag.is_some()
    }

    /// Whether the drag under way moves a pivot.
    pub fn moving_pivot(&self) -> bool {
        matches!(self.drag, Some(Drag::Pivot { .. }))
    }
}

/// `start` turned by a drag of `d` model units shown at `points_per_unit`:
/// right yaws by −[`DEGREES_PER_PIXEL`] a point, down (−y) pitches by +.
pub fn dragged_turn(start: TurnAngles, d: DVec2, points_per_unit: f64) -> TurnAngles {
    let points = d * points_per_unit;
    TurnAngles {
        pitch: (start.pitch - points.y * DEGREES_PER_PIXEL).clamp(-90.0, 90.0),
        yaw: start.yaw - points.x * DEGREES_PER_PIXEL,
        roll: start.roll,
    }
}

/// The angle in degrees, counter-clockwise (y up), from `a` to `b` round
/// `centre`; 0 when either is at the centre.
pub fn swept_angle(centre: DVec2, a: DVec2, b: DVec2) -> f64 {
    let (u, v) = (a - centre, b - centre);
    if u.length_squared() < 1e-18 || v.length_squared() < 1e-18 {
        return 0.0;
    }
    u.perp_dot(v).atan2(u.dot(v)).to_degrees()
}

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
