//! The rigid pendulum: a bob at length L from a pivot that moves, in the
//! screen plane (y up).
//!
//! The bob sits at `b = p + L·u(θ)` with `u(θ) = (sin θ, −cos θ)`: θ is
//! the angle from straight down, counter-clockwise. Along its path
//! (tangent `τ(θ) = (cos θ, sin θ)`) it feels gravity g pulling towards
//! the rest angle θ₀, the wind w and, in the pivot's frame, the pivot's
//! acceleration a backwards (all per unit mass):
//!
//! `θ'' = −(g/L)·sin(θ − θ₀) + ((w − a)·τ(θ))/L − 2ζ·√(g/L)·θ'`
//!
//! which for θ₀ = 0, a still pivot and no wind is Inochi2D's
//! SimplePhysics pendulum `θ'' = −(g/L)·sin θ − 2ζ√(g/L)·θ'`. Small
//! swings about θ₀ have the period `T = 2π√(L/g)` (undamped) and, damped
//! below ζ = 1, the envelope `e^(−ζ√(g/L)·t)` at the angular frequency
//! `√(g/L)·√(1 − ζ²)`.

use super::{DriverParams, Forces};
use crate::math::DVec2;

/// The unit vector from the pivot towards a bob at angle `theta`.
pub fn bob_direction(theta: f64) -> DVec2 {
    DVec2::new(theta.sin(), -theta.cos())
}

/// The direction the bob moves in as `theta` grows.
pub fn tangent(theta: f64) -> DVec2 {
    DVec2::new(theta.cos(), theta.sin())
}

/// `(θ', θ'')` of the pendulum `params` at angle `theta` turning at
/// `omega` radians a second under `forces`.
pub fn pendulum_rates(params: &DriverParams, forces: &Forces, theta: f64, omega: f64) -> [f64; 2] {
    let length = params.length;
    let natural = (params.gravity / length).sqrt();
    let push = (forces.wind - forces.acceleration).dot(tangent(theta)) / length;
    let fall = -(params.gravity / length) * (theta - params.rest_angle).sin();
    let damping = 2.0 * params.angle_damping * natural * omega;
    [omega, fall + push - damping]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pendulum_at_its_rest_angle_feels_no_pull_and_one_beside_it_is_pulled_back() {
        let params = DriverParams {
            rest_angle: 0.5,
            ..DriverParams::pendulum(1.0)
        };
        let still = Forces::default();
        assert_eq!(pendulum_rates(&params, &still, 0.5, 0.0), [0.0, 0.0]);
        let [_, pull] = pendulum_rates(&params, &still, 0.6, 0.0);
        assert!((pull + params.gravity * 0.1f64.sin()).abs() < 1e-12);
        // A pivot accelerated to the right leaves a hanging bob behind: it
        // swings left (θ'' < 0 at θ = 0).
        let params = DriverParams::pendulum(1.0);
        let pushed = Forces {
            acceleration: DVec2::new(2.0, 0.0),
            ..Forces::default()
        };
        assert_eq!(pendulum_rates(&params, &pushed, 0.0, 0.0), [0.0, -2.0]);
        // Wind to the right pushes it right.
        let windy = Forces {
            wind: DVec2::new(3.0, 0.0),
            ..Forces::default()
        };
        assert_eq!(pendulum_rates(&params, &windy, 0.0, 0.0), [0.0, 3.0]);
    }
}
