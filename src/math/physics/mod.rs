//! Secondary motion: pendulums and spring pendulums hung from a point of
//! the model, which swing as the point moves on screen (hair, ears, a
//! ponytail following the head), after Inochi2D's SimplePhysics and
//! Live2D's physics.
//!
//! Everything happens in the screen plane, model units, y up, gravity
//! straight down (turned to the rest angle θ₀). A driver ([`driver`]) is
//! fed, every substep of [`SUBSTEP`] seconds, the acceleration of its
//! pivot ([`motion`]: the second difference of the pivot's positions at
//! the substeps' ends) and the wind; it is integrated by RK4 ([`rk4`]) as
//! a rigid pendulum ([`pendulum`]) or a spring pendulum
//! ([`spring_pendulum`]), and read as an output by its angle or the bob's
//! x or y ([`output`]). A run depends on the substeps' inputs only, so the
//! timeline, which samples them at the substeps' ends from t = 0, gives
//! the same motion at any frame rate; [`live`] steps it from frame times,
//! the pivot's path between two frames taken as straight.

pub mod driver;
pub mod live;
pub mod motion;
pub mod output;
pub mod pendulum;
pub mod rk4;
pub mod spring_pendulum;

#[cfg(test)]
mod tests;

pub use driver::{Driver, DriverKind, DriverParams, DriverState, Refusal, Refused};
pub use live::LiveDriver;
pub use motion::PointMotion;
pub use output::{OutputMap, mapped_output};

use crate::math::DVec2;

/// Seconds per substep: every driver is stepped at 100 Hz, whatever the
/// frame rate.
pub const SUBSTEP: f64 = 0.01;

/// What pushes a bob over one substep, per unit mass, model units per
/// second², screen plane, y up.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Forces {
    /// The pivot's acceleration (felt backwards by the bob).
    pub acceleration: DVec2,
    /// The wind's push.
    pub wind: DVec2,
}

impl Forces {
    /// Whether both are finite and below [`driver::SANE`].
    pub fn is_sane(&self) -> bool {
        [self.acceleration, self.wind]
            .iter()
            .all(|v| v.is_finite() && v.abs().max_element() < driver::SANE)
    }
}
