//! The classical fourth-order Runge–Kutta step for `y' = f(y)` with a
//! state of `N` numbers (the forces held over the step, so `f` does not
//! take the time):
//!
//! `k₁ = f(y)`, `k₂ = f(y + h/2·k₁)`, `k₃ = f(y + h/2·k₂)`, `k₄ = f(y + h·k₃)`,
//!
//! `y(t + h) ≈ y + h/6·(k₁ + 2k₂ + 2k₃ + k₄)`,
//!
//! whose error per step is O(h⁵) (Butcher, *Numerical Methods for
//! Ordinary Differential Equations*, §32).

/// `y` moved on by one RK4 step of `h` seconds along `f`.
pub fn rk4_step<const N: usize>(
    y: [f64; N],
    h: f64,
    f: impl Fn(&[f64; N]) -> [f64; N],
) -> [f64; N] {
    let along = |base: &[f64; N], k: &[f64; N], s: f64| -> [f64; N] {
        std::array::from_fn(|i| base[i] + s * k[i])
    };
    let k1 = f(&y);
    let k2 = f(&along(&y, &k1, h / 2.0));
    let k3 = f(&along(&y, &k2, h / 2.0));
    let k4 = f(&along(&y, &k3, h));
    std::array::from_fn(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponential_decay_matches_the_closed_form_to_fourth_order() {
        // y' = −y: after 1 s in steps of 0.01, e^(−1) to within 1e−10.
        let mut y = [1.0];
        for _ in 0..100 {
            y = rk4_step(y, 0.01, |y| [-y[0]]);
        }
        assert!((y[0] - (-1.0f64).exp()).abs() < 1e-10, "{}", y[0]);
    }

    #[test]
    fn a_harmonic_oscillator_keeps_its_energy() {
        // x'' = −x: (cos t, −sin t); after 2π it is back at (1, 0).
        let mut y = [1.0, 0.0];
        let steps = 1000;
        let h = std::f64::consts::TAU / f64::from(steps);
        for _ in 0..steps {
            y = rk4_step(y, h, |y| [y[1], -y[0]]);
        }
        assert!((y[0] - 1.0).abs() < 1e-9 && y[1].abs() < 1e-9, "{y:?}");
    }
}
