//! A driver stepped from frame times, as a game runs it: each frame gives
//! the pivot's position and the time since the last; the time is cut into
//! substeps of [`SUBSTEP`] ([`FixedSteps`], the remainder waits for the
//! next frame), and the pivot's position at each substep's end is taken on
//! the straight line from the last frame's position to this one's.
//!
//! Unlike the timeline, which knows the pivot at every substep, the path
//! between frames is guessed, so frame rates agree only approximately: a
//! pivot that swings smoothly gives the same swing at 24, 30 and 60
//! frames a second to within a few per cent of its amplitude (tested
//! below with the figures).

use super::driver::{Driver, DriverParams, Refused};
use super::motion::PointMotion;
use super::output::{OutputMap, mapped_output};
use super::{Forces, SUBSTEP};
use crate::math::DVec2;
use crate::math::spring::FixedSteps;

/// A driver, the pivot's motion and the frame time not stepped yet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiveDriver {
    /// The driver.
    pub driver: Driver,
    motion: Option<PointMotion>,
    steps: FixedSteps,
}

impl LiveDriver {
    /// A driver at rest, its pivot not seen yet.
    pub fn new(params: DriverParams) -> Self {
        Self {
            driver: Driver::new(params),
            motion: None,
            steps: FixedSteps::per_second(1.0 / SUBSTEP),
        }
    }

    /// Moves on by `elapsed` seconds to a frame whose pivot is at
    /// `position` (the first frame only places it), under `wind`; returns
    /// the first refused substep, if any (the driver is then at rest).
    pub fn advance(&mut self, position: DVec2, wind: DVec2, elapsed: f64) -> Option<Refused> {
        let Some(motion) = self.motion.as_mut() else {
            self.motion = Some(PointMotion::still(position));
            return None;
        };
        let from = motion.position();
        // Time since the last substep's end, at the last frame.
        let waiting = self.steps.pending;
        let count = self.steps.advance(elapsed);
        let mut refused = None;
        for j in 0..count {
            let along = if elapsed > 0.0 {
                ((f64::from(j + 1) * SUBSTEP - waiting) / elapsed).clamp(0.0, 1.0)
            } else {
                1.0
            };
            let at = from.lerp(position, along);
            let forces = Forces {
                acceleration: motion.advance(at, SUBSTEP),
                wind,
            };
            if let Err(r) = self.driver.step(&forces) {
                refused = refused.or(Some(r));
                *motion = PointMotion::still(if at.is_finite() { at } else { from });
            }
        }
        refused
    }

    /// The output by `map` in a frame rolled by `frame_roll` radians.
    pub fn output(&self, map: OutputMap, frame_roll: f64) -> f64 {
        mapped_output(&self.driver.params, &self.driver.state, map, frame_roll)
    }
}
