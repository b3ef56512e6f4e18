//! [`PoseRequest`]: the pose a command asks of the model — orientation,
//! roll, expression parameters and part turns — read once from its options
//! and the scene, and taken as it is by `render`, `pose`, `export` and
//! `view`.

use super::error::CliError;
use super::orientation_args::Angles;
use crate::math::orientation::Orientation;
use crate::scene::LoadedScene;

/// The pose a command asks for.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PoseRequest {
    /// Pitch, yaw and roll, degrees (all 0 for `view`, which has no such options).
    pub angles: Angles,
    /// Every parameter's value, one per parameter in the scene's order:
    /// what `--param` sets, the others at rest.
    pub parameters: Vec<f64>,
    /// The parameters `--param` sets, by name, with their values: these hold
    /// over the timeline (whose keys for them the scene no longer has).
    pub held: Vec<(String, f64)>,
    /// The `--turn-part` specs, applied by [`Self::turn_parts`].
    pub(super) turn_parts: Vec<String>,
}

impl PoseRequest {
    /// The orientation asked for.
    pub fn orientation(&self) -> Orientation {
        self.angles.orientation()
    }

    /// The roll asked for, radians.
    pub fn roll(&self) -> f64 {
        self.angles.roll_radians()
    }

    /// Turns the parts `--turn-part` names in `loaded` (a usage error naming
    /// the culprit).
    pub fn turn_parts(&self, command: &str, loaded: &mut LoadedScene) -> Result<(), CliError> {
        super::turn_parts::apply_turn_parts(command, loaded, &self.turn_parts)
    }
}
