//! What a driver writes: its swing read in the frame of the point it hangs
//! from, before the scene's scale.
//!
//! With φ the roll on screen of that frame (the camera's roll and the
//! rolls of the parts around the point), the bob's offset from the pivot
//! `r·u(θ)` and its rest offset `r₀·u(θ₀)` (see [`super::pendulum`]):
//!
//! - `Angle`: `θ − θ₀ − φ` in degrees: 0 at rest, positive swung
//!   counter-clockwise; a head rolled by φ leaves a hanging ponytail at
//!   −φ relative to the head, so it still hangs down;
//! - `X`, `Y`: the x or y of `R(−φ)·r·u(θ) − r₀·u(θ₀)`, model units: how
//!   far the bob is from where it rests, along the frame's axes.

use super::driver::DriverParams;
use super::driver::DriverState;
use super::pendulum::bob_direction;
use crate::math::orientation::rotation_matrix;

/// How a driver's swing becomes its output.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum OutputMap {
    /// The swing's angle, degrees.
    #[default]
    Angle,
    /// The bob's x from its rest, model units.
    X,
    /// The bob's y from its rest, model units.
    Y,
}

/// `state` read by `map` in a frame rolled by `frame_roll` radians (see
/// the module docs).
pub fn mapped_output(
    params: &DriverParams,
    state: &DriverState,
    map: OutputMap,
    frame_roll: f64,
) -> f64 {
    match map {
        OutputMap::Angle => (state.angle - params.rest_angle - frame_roll).to_degrees(),
        OutputMap::X | OutputMap::Y => {
            let offset = rotation_matrix(-frame_roll) * (state.length * bob_direction(state.angle));
            let rest = params.rest_length() * bob_direction(params.rest_angle);
            let d = offset - rest;
            if map == OutputMap::X { d.x } else { d.y }
        }
    }
}
