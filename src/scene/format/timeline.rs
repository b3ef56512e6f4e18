//! The scene file's timeline: keyed orientation, light, parameters and
//! part turns.

use super::*;

/// Keys of the model's orientation over time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimelineDef {
    /// Frames per second, > 0. Default: 24.
    #[serde(default = "default_fps")]
    pub fps: f64,
    /// Length in seconds, ≥ 0. Default: 0.
    #[serde(default)]
    pub duration: f64,
    /// Pitch keys, degrees, in increasing time.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub pitch: Vec<KeyDef>,
    /// Yaw keys, degrees, in increasing time; from each key to the next
    /// along the shortest arc unless the key says `path: Unwrapped`.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub yaw: Vec<KeyDef>,
    /// Roll keys, degrees (the camera about its view axis, counter-clockwise
    /// on screen), in increasing time; interpolated as plain numbers, so a
    /// roll may wind past ±180°.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub roll: Vec<KeyDef>,
    /// Keys of the light's direction (model space), in increasing time.
    #[serde(
        default,
        with = "direction_key_list",
        skip_serializing_if = "Vec::is_empty"
    )]
    pub light: Vec<LightKeyDef>,
    /// Parameter name → its keys (values, as the parameter's), in
    /// increasing time. Default: none.
    #[serde(
        default,
        with = "crate::scene::timeline_format::parameter_key_lists",
        skip_serializing_if = "OrderedMap::is_empty"
    )]
    pub parameters: OrderedMap<Vec<KeyDef>>,
    /// Part (group path) → keys of its turn's pitch, yaw and roll,
    /// degrees, relative to its parent. Default: none.
    #[serde(default, skip_serializing_if = "OrderedMap::is_empty")]
    pub turns: OrderedMap<TurnKeysDef>,
}

/// The longest follow-through lag a part's turn keys may have, seconds
/// (a longer one is taken as this).
pub const MAX_TURN_LAG: f64 = 10.0;

/// A part turn's tracks: `(yaw: [(time: 0.0, value: 0.0), (time: 1.0, value: 40.0)])`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TurnKeysDef {
    /// Pitch offset keys, degrees.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub pitch: Vec<KeyDef>,
    /// Yaw offset keys, degrees.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub yaw: Vec<KeyDef>,
    /// Roll keys, degrees.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub roll: Vec<KeyDef>,
    /// Follow-through: seconds by which the part trails its parent's turn
    /// (and its own keys), a critically damped spring (see
    /// [`crate::math::spring`]), 0 to [`MAX_TURN_LAG`]; 0: none. Default: 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub lag: f64,
}

impl Default for TimelineDef {
    fn default() -> Self {
        Self {
            fps: default_fps(),
            duration: 0.0,
            pitch: Vec::new(),
            yaw: Vec::new(),
            roll: Vec::new(),
            light: Vec::new(),
            parameters: OrderedMap::default(),
            turns: OrderedMap::default(),
        }
    }
}

impl TimelineDef {
    pub(super) fn is_empty(&self) -> bool {
        *self == Self::default()
    }
}

/// One key of the light's direction track (written as
/// [`crate::scene::timeline_format`] says).
pub use crate::math::timeline::DirectionKey as LightKeyDef;
/// One key of a pitch or yaw track (see [`crate::math::timeline`]).
pub use crate::math::timeline::Key as KeyDef;
pub use crate::math::timeline::{Interpolation, YawPath};
