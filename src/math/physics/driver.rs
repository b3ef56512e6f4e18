//! One physics driver: a pendulum or a spring pendulum stepped by RK4 in
//! fixed substeps of [`SUBSTEP`] seconds, kept within its angle limits,
//! and refused (reset to rest) when its input or a step is not a finite,
//! sane number.
//!
//! The state is polar about the pivot: the angle θ from straight down
//! (counter-clockwise, radians), its rate, the length r and its rate; a
//! rigid pendulum keeps `r = L`. With limits `(lo, hi)` the deflection
//! `θ − θ₀` is clamped into them after each substep, and a rate that
//! would carry it further out is set to 0 (the bob stops at the limit,
//! as against a stop, with no bounce).

use super::pendulum::pendulum_rates;
use super::rk4::rk4_step;
use super::spring_pendulum::{SHORTEST, spring_rates};
use super::{Forces, SUBSTEP};

/// The largest magnitude any state number may reach; beyond it a step is
/// taken as blown up and refused.
pub const SANE: f64 = 1e9;

/// What hangs from the pivot.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DriverKind {
    /// A rigid rod of its length.
    #[default]
    Pendulum,
    /// A spring of its rest length and frequency.
    SpringPendulum,
}

/// A driver's constants (checked by the scene: finite, length > 0,
/// gravity, frequency and dampings ≥ 0, limits around 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriverParams {
    /// Pendulum or spring pendulum.
    pub kind: DriverKind,
    /// L, model units: the rod's length, or the spring's rest length.
    pub length: f64,
    /// g, model units per second².
    pub gravity: f64,
    /// f, Hz: the spring's frequency (a spring pendulum's only).
    pub frequency: f64,
    /// ζ of the swing (1: critically damped).
    pub angle_damping: f64,
    /// ζ of the spring's length (a spring pendulum's only).
    pub length_damping: f64,
    /// θ₀, radians from straight down, counter-clockwise: where it hangs
    /// when nothing moves.
    pub rest_angle: f64,
    /// Deflection limits `(lo, hi)` from the rest angle, radians, lo ≤ 0 ≤ hi.
    pub limits: Option<(f64, f64)>,
}

impl DriverParams {
    /// A rigid pendulum `length` long under g = 9.81, ζ = 0.
    pub fn pendulum(length: f64) -> Self {
        Self {
            kind: DriverKind::Pendulum,
            length,
            gravity: 9.81,
            frequency: 0.0,
            angle_damping: 0.0,
            length_damping: 0.0,
            rest_angle: 0.0,
            limits: None,
        }
    }

    /// A spring pendulum of rest length `length` and frequency `frequency`.
    pub fn spring_pendulum(length: f64, frequency: f64) -> Self {
        Self {
            kind: DriverKind::SpringPendulum,
            frequency,
            ..Self::pendulum(length)
        }
    }

    /// k = (2πf)², per unit mass.
    pub fn stiffness(&self) -> f64 {
        (std::f64::consts::TAU * self.frequency).powi(2)
    }

    /// The length it hangs at when nothing moves: L, or L + g/k on a spring
    /// (L when the spring has no stiffness, which the scene refuses).
    pub fn rest_length(&self) -> f64 {
        let k = self.stiffness();
        match self.kind {
            DriverKind::SpringPendulum if k > 0.0 => self.length + self.gravity / k,
            _ => self.length,
        }
    }
}

/// Where the bob is relative to its pivot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriverState {
    /// θ, radians from straight down, counter-clockwise.
    pub angle: f64,
    /// θ', radians per second.
    pub angular_velocity: f64,
    /// r, model units.
    pub length: f64,
    /// r', model units per second.
    pub length_velocity: f64,
}

impl DriverState {
    /// At rest: at the rest angle and length, still.
    pub fn rest(params: &DriverParams) -> Self {
        Self {
            angle: params.rest_angle,
            angular_velocity: 0.0,
            length: params.rest_length(),
            length_velocity: 0.0,
        }
    }

    fn as_array(&self) -> [f64; 4] {
        [
            self.angle,
            self.angular_velocity,
            self.length,
            self.length_velocity,
        ]
    }

    fn is_sane(&self) -> bool {
        self.as_array()
            .iter()
            .all(|v| v.is_finite() && v.abs() < SANE)
    }
}

/// Why a step was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refusal {
    /// The forces it was given were not finite (or beyond [`SANE`]).
    BadInput,
    /// The step went non-finite or beyond [`SANE`].
    BlewUp,
}

/// A refused step: why, and whether it is the driver's first (the one to
/// report; later ones are counted only).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Refused {
    /// Why.
    pub why: Refusal,
    /// The first refusal of this driver.
    pub first: bool,
}

/// A driver: its constants and its state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Driver {
    /// Its constants.
    pub params: DriverParams,
    /// Where its bob is.
    pub state: DriverState,
    /// How many steps it refused.
    pub refusals: u32,
}

impl Driver {
    /// A driver at rest.
    pub fn new(params: DriverParams) -> Self {
        Self {
            params,
            state: DriverState::rest(&params),
            refusals: 0,
        }
    }

    /// One substep of [`SUBSTEP`] seconds under `forces` (held over it).
    /// Bad forces or a step that blows up leave the driver at rest and are
    /// refused.
    pub fn step(&mut self, forces: &Forces) -> Result<(), Refused> {
        self.step_by(forces, SUBSTEP)
    }

    /// One step of `h` seconds (the timeline and live stepping use
    /// [`SUBSTEP`]; other lengths are for tests).
    pub fn step_by(&mut self, forces: &Forces, h: f64) -> Result<(), Refused> {
        if !forces.is_sane() {
            return Err(self.refuse(Refusal::BadInput));
        }
        let p = self.params;
        let y = self.state.as_array();
        let next = match p.kind {
            DriverKind::Pendulum => {
                let [theta, omega] =
                    rk4_step([y[0], y[1]], h, |s| pendulum_rates(&p, forces, s[0], s[1]));
                [theta, omega, p.length, 0.0]
            }
            DriverKind::SpringPendulum => rk4_step(y, h, |s| spring_rates(&p, forces, s)),
        };
        let mut state = DriverState {
            angle: next[0],
            angular_velocity: next[1],
            length: next[2].max(SHORTEST * p.length),
            length_velocity: next[3],
        };
        if next[2] < SHORTEST * p.length {
            state.length_velocity = state.length_velocity.max(0.0);
        }
        if let Some((lo, hi)) = p.limits {
            let deflection = state.angle - p.rest_angle;
            if deflection < lo {
                state.angle = p.rest_angle + lo;
                state.angular_velocity = state.angular_velocity.max(0.0);
            } else if deflection > hi {
                state.angle = p.rest_angle + hi;
                state.angular_velocity = state.angular_velocity.min(0.0);
            }
        }
        if !state.is_sane() {
            return Err(self.refuse(Refusal::BlewUp));
        }
        self.state = state;
        Ok(())
    }

    /// Back to rest, one refusal more.
    fn refuse(&mut self, why: Refusal) -> Refused {
        self.state = DriverState::rest(&self.params);
        self.refusals = self.refusals.saturating_add(1);
        Refused {
            why,
            first: self.refusals == 1,
        }
    }
}
