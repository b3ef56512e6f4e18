//! The one-euro filter: a low-pass filter whose cut-off rises with the
//! signal's speed, so a still head stops trembling and a turning one lags
//! little (Casiez, Roussel, Vogel, *1€ Filter: A Simple Speed-based Low-pass
//! Filter for Noisy Input in Interactive Systems*, CHI 2012).
//!
//! For a sample `x` after a step `Δt` (seconds):
//!
//! ```text
//! α(f)  = 1 / (1 + 1 / (2π f Δt))               smoothing factor of cut-off f
//! dx    = α(d_c)·(x − x̂₋)/Δt + (1 − α(d_c))·dx₋  the filtered speed
//! f_c   = f_min + β·|dx|                        the cut-off at that speed
//! x̂     = α(f_c)·x + (1 − α(f_c))·x̂₋
//! ```
//!
//! *Usage*: `min_cutoff` (Hz) sets the jitter left when still (lower: less
//! jitter, more lag), `beta` (per unit of speed) how fast the cut-off opens
//! on a move (higher: less lag when moving). The first sample passes as it is.
//!
//! ```
//! use relief::math::one_euro::{OneEuro, OneEuroSettings};
//! let mut f = OneEuro::new(OneEuroSettings::default());
//! assert_eq!(f.filter(5.0, 1.0 / 60.0), 5.0);
//! let next = f.filter(6.0, 1.0 / 60.0);
//! assert!(next > 5.0 && next < 6.0);
//! ```

use std::f64::consts::TAU;

/// The filter's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OneEuroSettings {
    /// Cut-off when still, Hz, > 0. Default: 1.
    pub min_cutoff: f64,
    /// Cut-off added per unit of speed (units/s), ≥ 0. Default: 0.02
    /// (degrees: a head turning 100°/s opens the cut-off by 2 Hz).
    pub beta: f64,
    /// Cut-off of the speed's own filter, Hz, > 0. Default: 1.
    pub derivative_cutoff: f64,
}

impl Default for OneEuroSettings {
    fn default() -> Self {
        Self {
            min_cutoff: 1.0,
            beta: 0.02,
            derivative_cutoff: 1.0,
        }
    }
}

/// One filtered signal.
#[derive(Clone, Copy, Debug)]
pub struct OneEuro {
    /// Its settings.
    pub settings: OneEuroSettings,
    last: Option<(f64, f64)>,
}

/// The smoothing factor of cut-off `cutoff` Hz over a step of `dt` s.
fn alpha(cutoff: f64, dt: f64) -> f64 {
    let tau = 1.0 / (TAU * cutoff.max(1e-6));
    1.0 / (1.0 + tau / dt)
}

impl OneEuro {
    /// A filter that has seen nothing yet.
    pub fn new(settings: OneEuroSettings) -> Self {
        Self {
            settings,
            last: None,
        }
    }

    /// Forgets the past: the next sample passes as it is.
    pub fn reset(&mut self) {
        self.last = None;
    }

    /// The last value given out, if any.
    pub fn value(&self) -> Option<f64> {
        self.last.map(|(x, _)| x)
    }

    /// Filters `x` arriving `dt` seconds after the previous sample. A
    /// non-finite `x` or a `dt` ≤ 0 leaves the filter as it is and gives
    /// its last value (or `x` if finite and the first).
    pub fn filter(&mut self, x: f64, dt: f64) -> f64 {
        if !x.is_finite() {
            return self.value().unwrap_or(0.0);
        }
        let Some((prev, prev_dx)) = self.last else {
            self.last = Some((x, 0.0));
            return x;
        };
        if !(dt > 0.0 && dt.is_finite()) {
            return prev;
        }
        let s = self.settings;
        let raw_dx = (x - prev) / dt;
        let a_d = alpha(s.derivative_cutoff, dt);
        let dx = a_d * raw_dx + (1.0 - a_d) * prev_dx;
        let cutoff = s.min_cutoff + s.beta * dx.abs();
        let a = alpha(cutoff, dt);
        let out = a * x + (1.0 - a) * prev;
        self.last = Some((out, dx));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rng::Rng;

    const DT: f64 = 1.0 / 60.0;

    /// A Gaussian-ish sample (sum of 12 uniforms − 6: mean 0, σ 1).
    fn noise(rng: &mut Rng) -> f64 {
        (0..12).map(|_| rng.unit()).sum::<f64>() - 6.0
    }

    #[test]
    fn a_constant_signal_passes_unchanged() {
        let mut f = OneEuro::new(OneEuroSettings::default());
        for _ in 0..100 {
            assert!((f.filter(3.5, DT) - 3.5).abs() < 1e-12);
        }
    }

    #[test]
    fn a_step_is_followed_at_the_rate_of_the_minimum_cutoff_once_still() {
        // β = 0: a plain exponential low-pass of cut-off f_min; after n
        // steps the remaining error is (1 − α)ⁿ of the step.
        let settings = OneEuroSettings {
            beta: 0.0,
            ..Default::default()
        };
        let mut f = OneEuro::new(settings);
        f.filter(0.0, DT);
        let a = alpha(settings.min_cutoff, DT);
        let mut y = 0.0;
        for _ in 0..30 {
            y = f.filter(1.0, DT);
        }
        assert!((1.0 - y - (1.0 - a).powi(30)).abs() < 1e-12);
    }

    #[test]
    fn non_finite_samples_and_bad_steps_leave_the_filter_as_it_was() {
        let mut f = OneEuro::new(OneEuroSettings::default());
        f.filter(2.0, DT);
        assert_eq!(f.filter(f64::NAN, DT), 2.0);
        assert_eq!(f.filter(f64::INFINITY, DT), 2.0);
        assert_eq!(f.filter(9.0, 0.0), 2.0);
        assert_eq!(f.filter(9.0, f64::NAN), 2.0);
    }

    /// Jitter (the standard deviation of the filtered signal about the
    /// clean one, while still) and lag (seconds behind on a turn of
    /// 120°/s) of the default settings on a head turn 0 → 70° → 0 with
    /// noise of σ = 1°, at 60 samples/s. Printed with
    /// `cargo test --lib one_euro -- --nocapture`.
    #[test]
    fn the_default_filter_cuts_jitter_fourfold_and_lags_under_forty_milliseconds() {
        for (min_cutoff, beta) in [
            (1.5, 0.05),
            (1.0, 0.02),
            (0.7, 0.02),
            (0.5, 0.01),
            (1.0, 0.0),
        ] {
            let s = OneEuroSettings {
                min_cutoff,
                beta,
                ..Default::default()
            };
            let (a, b, lag) = measure(s, 7);
            println!(
                "one-euro min_cutoff {min_cutoff} Hz, beta {beta}: jitter {a:.3}° → {b:.3}°, lag {:.1} ms",
                lag * 1000.0
            );
        }
        let (jitter_in, jitter_out, lag) = measure(OneEuroSettings::default(), 7);
        println!(
            "one-euro (default): still jitter {jitter_in:.3}° → {jitter_out:.3}°, lag on a 120°/s turn {:.1} ms",
            lag * 1000.0
        );
        assert!(jitter_out < jitter_in / 4.0, "{jitter_out} vs {jitter_in}");
        assert!(lag < 0.040, "{lag}");
    }

    /// (jitter in, jitter out, lag in seconds) on the recording described above.
    fn measure(settings: OneEuroSettings, seed: u64) -> (f64, f64, f64) {
        let mut rng = Rng::new(seed);
        let clean = |t: f64| -> f64 {
            // Still 2 s, ramp 120°/s to 70°, still 2 s, back.
            let ramp = 70.0 / 120.0;
            match t {
                t if t < 2.0 => 0.0,
                t if t < 2.0 + ramp => (t - 2.0) * 120.0,
                t if t < 4.0 + ramp => 70.0,
                t if t < 4.0 + 2.0 * ramp => 70.0 - (t - 4.0 - ramp) * 120.0,
                _ => 0.0,
            }
        };
        let mut f = OneEuro::new(settings);
        let (mut sq_in, mut sq_out, mut still) = (0.0, 0.0, 0);
        let (mut lag_sum, mut lag_n) = (0.0, 0);
        for n in 0..(7.0 / DT) as usize {
            let t = n as f64 * DT;
            let c = clean(t);
            let x = c + noise(&mut rng);
            let y = f.filter(x, DT);
            let ramp = 70.0 / 120.0;
            let in_hold = (1.0..2.0).contains(&t) || (3.0 + ramp..4.0 + ramp).contains(&t);
            if in_hold {
                sq_in += (x - c).powi(2);
                sq_out += (y - c).powi(2);
                still += 1;
            }
            // Mid-ramp: how far behind the clean signal, in time.
            if (2.15..2.0 + ramp - 0.05).contains(&t) {
                lag_sum += (c - y) / 120.0;
                lag_n += 1;
            }
        }
        let s = still as f64;
        (
            (sq_in / s).sqrt(),
            (sq_out / s).sqrt(),
            lag_sum / lag_n as f64,
        )
    }
}
