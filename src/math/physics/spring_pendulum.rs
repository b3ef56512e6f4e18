//! The spring pendulum: a bob on a spring of rest length L and stiffness
//! `k = (2πf)²` (per unit mass) hanging from a pivot that moves, in the
//! screen plane (y up).
//!
//! In polar form about the pivot — angle θ from straight down,
//! counter-clockwise, length r — with the total force per unit mass
//! `F = g·u(θ₀) + w − a` (gravity towards the rest angle θ₀, the wind,
//! the pivot's acceleration backwards) and `u`, `τ` as in
//! [`super::pendulum`]:
//!
//! `r'' = r·θ'² + F·u(θ) − k·(r − L) − 2ζ_len·√k·r'`
//!
//! `θ'' = (F·τ(θ) − 2·r'·θ')/r − 2ζ·√(g/L)·θ'`
//!
//! At rest it hangs at `r = L + g/k`; stretched along its rest direction
//! it bobs at the frequency f (`√k = 2πf`), its swings have the period
//! of a rigid pendulum of its length. The length is kept at least
//! [`SHORTEST`]·L (a spring does not fold through its pivot).

use super::pendulum::{bob_direction, tangent};
use super::{DriverParams, Forces};

/// The shortest a spring pendulum gets, as a share of its rest length.
pub const SHORTEST: f64 = 0.05;

/// `(θ', θ'', r', r'')` of the spring pendulum `params` in polar state
/// `[θ, θ', r, r']` under `forces`.
pub fn spring_rates(params: &DriverParams, forces: &Forces, y: &[f64; 4]) -> [f64; 4] {
    let [theta, omega, r, v] = *y;
    let r = r.max(SHORTEST * params.length);
    let k = params.stiffness();
    let force =
        params.gravity * bob_direction(params.rest_angle) + forces.wind - forces.acceleration;
    let natural = (params.gravity / params.length).sqrt();
    let radial = r * omega * omega + force.dot(bob_direction(theta))
        - k * (r - params.length)
        - 2.0 * params.length_damping * k.sqrt() * v;
    let angular = (force.dot(tangent(theta)) - 2.0 * v * omega) / r
        - 2.0 * params.angle_damping * natural * omega;
    [omega, angular, v, radial]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn at_its_stretched_rest_length_it_feels_no_force() {
        let params = DriverParams::spring_pendulum(0.5, 3.0);
        let rest = params.length + params.gravity / params.stiffness();
        let rates = spring_rates(&params, &Forces::default(), &[0.0, 0.0, rest, 0.0]);
        assert!(rates.iter().all(|r| r.abs() < 1e-12), "{rates:?}");
    }
}
