//! The turn tool: a drag in the viewport turns the selected part as a trackball
//! turns. A drag of `d` points right yaws it by −0.4°·d, down pitches it by
//! +0.4°·d (the model's own drag rule, [`DEGREES_PER_PIXEL`]; pitch held within
//! ±90°); with Shift held at the press it rolls about its pivot instead, by the
//! angle the pointer sweeps round the pivot's image. A press on the pivot's
//! handle drags the pivot in the screen plane; a press on a shape of another
//! part selects that part first. One drag is one undo step (a keyed part's drag
//! is its pose at the playhead, see [`crate::editor::part_turns::editing`]);
//! Escape puts back what the drag changed.
//!
//! The tool is fed pointer positions in the image plane of the current
//! orientation (model units, y up, the camera's roll taken out), with a
//! [`TurnView`] saying how the viewport shows them.

use crate::editor::part_turns::commands::TurnAngles;
use crate::editor::part_turns::pivot_plane::PivotPlane;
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
pub(super) enum Drag {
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
    pub(super) drag: Option<Drag>,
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
