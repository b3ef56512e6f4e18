//! Secondary motion in the file: pendulums and spring pendulums hung from
//! a point of the model, each writing a parameter or a part's turn (see
//! [`crate::math::physics`] for the equations).

use super::*;

/// Gravity when a driver does not say: 9.81 model units per second² (a
/// model drawn in metres falls as on Earth; the bundled models are about
/// 2 units tall).
pub const DEFAULT_GRAVITY: f64 = 9.81;

/// A physics driver:
/// `(name: "ponytail", input: Pivot("Head/Ponytail"), output: Turn(part: "Head/Ponytail", angle: Roll), length: 0.5)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhysicsDef {
    /// Unique name (for messages and the editor).
    pub name: String,
    /// What hangs from the point. Default: `Pendulum`.
    #[serde(default, skip_serializing_if = "PhysicsKind::is_pendulum")]
    pub kind: PhysicsKind,
    /// The point it hangs from, whose motion on screen moves it.
    pub input: PhysicsInputDef,
    /// What it writes.
    pub output: PhysicsOutputDef,
    /// The rod's length (a spring's rest length), model units, > 0.
    pub length: f64,
    /// Gravity, model units per second², ≥ 0. Default: [`DEFAULT_GRAVITY`].
    #[serde(
        default = "default_gravity",
        skip_serializing_if = "is_default_gravity"
    )]
    pub gravity: f64,
    /// A spring pendulum's frequency, Hz, > 0 (k = (2πf)²). Default: 2.
    #[serde(
        default = "default_frequency",
        skip_serializing_if = "is_default_frequency"
    )]
    pub frequency: f64,
    /// Damping ratio ζ of the swing, ≥ 0 (1: no overshoot). Default: 0.2.
    #[serde(
        default = "default_angle_damping",
        skip_serializing_if = "is_default_angle_damping"
    )]
    pub angle_damping: f64,
    /// Damping ratio of a spring pendulum's length, ≥ 0. Default: 0.5.
    #[serde(
        default = "default_length_damping",
        skip_serializing_if = "is_default_length_damping"
    )]
    pub length_damping: f64,
    /// Degrees from straight down, counter-clockwise on screen, where it
    /// hangs when nothing moves (180: it stands up). Default: 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub rest_angle: f64,
    /// (least, most) swing from the rest angle, degrees, least ≤ 0 ≤ most;
    /// at a limit it stops. Default: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limits: Option<(f64, f64)>,
    /// How the swing is read. Default: `Angle`.
    #[serde(default, skip_serializing_if = "PhysicsMap::is_angle")]
    pub map: PhysicsMap,
    /// Output per unit read (per degree for `Angle`, per model unit for
    /// `X`, `Y`): degrees of turn, or parameter units. Default: 1.
    #[serde(default = "one", skip_serializing_if = "is_one")]
    pub scale: f64,
    /// A constant wind, (x, y), model units per second² on screen. Default: (0, 0).
    #[serde(default, skip_serializing_if = "is_calm")]
    pub wind: (f64, f64),
    /// Keys of the wind's x on the timeline (over `wind`'s x where keyed). Default: none.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub wind_x: Vec<KeyDef>,
    /// Keys of the wind's y on the timeline. Default: none.
    #[serde(default, with = "key_list", skip_serializing_if = "Vec::is_empty")]
    pub wind_y: Vec<KeyDef>,
}

/// What hangs from a driver's point.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum PhysicsKind {
    /// A rigid rod.
    #[default]
    Pendulum,
    /// A spring (`frequency`, `length_damping`).
    SpringPendulum,
}

impl PhysicsKind {
    fn is_pendulum(&self) -> bool {
        *self == Self::Pendulum
    }
}

/// The point a driver hangs from.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum PhysicsInputDef {
    /// A part's pivot (group path), where it meets its parent.
    Pivot(String),
    /// A shape's anchor (shape name).
    Anchor(String),
}

/// What a driver writes: the scene's value (a parameter's rest or keys, a
/// turn's declared angle or keys) plus its output.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum PhysicsOutputDef {
    /// An expression parameter (drawn as variants), clamped to its range.
    Parameter(String),
    /// An angle of a part's turn, degrees.
    Turn {
        /// The part's group path.
        part: String,
        /// The angle written.
        angle: TurnAngle,
    },
}

/// How a driver's swing is read (see [`crate::math::physics::output`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum PhysicsMap {
    /// Its angle from rest, degrees, in its point's frame.
    #[default]
    Angle,
    /// The bob's x from its rest, model units.
    X,
    /// The bob's y from its rest, model units.
    Y,
}

impl PhysicsMap {
    fn is_angle(&self) -> bool {
        *self == Self::Angle
    }
}

fn default_gravity() -> f64 {
    DEFAULT_GRAVITY
}
fn is_default_gravity(x: &f64) -> bool {
    *x == DEFAULT_GRAVITY
}
fn default_frequency() -> f64 {
    2.0
}
fn is_default_frequency(x: &f64) -> bool {
    *x == 2.0
}
fn default_angle_damping() -> f64 {
    0.2
}
fn is_default_angle_damping(x: &f64) -> bool {
    *x == 0.2
}
fn default_length_damping() -> f64 {
    0.5
}
fn is_default_length_damping(x: &f64) -> bool {
    *x == 0.5
}
fn is_calm(w: &(f64, f64)) -> bool {
    *w == (0.0, 0.0)
}

impl PhysicsDef {
    /// A pendulum `length` long named `name`, from `input` to `output`,
    /// every other field its default.
    pub fn new(name: &str, input: PhysicsInputDef, output: PhysicsOutputDef, length: f64) -> Self {
        Self {
            name: name.to_string(),
            kind: PhysicsKind::Pendulum,
            input,
            output,
            length,
            gravity: DEFAULT_GRAVITY,
            frequency: default_frequency(),
            angle_damping: default_angle_damping(),
            length_damping: default_length_damping(),
            rest_angle: 0.0,
            limits: None,
            map: PhysicsMap::Angle,
            scale: 1.0,
            wind: (0.0, 0.0),
            wind_x: Vec::new(),
            wind_y: Vec::new(),
        }
    }
}
