//! The drivers against closed forms: period, damped decay, the spring's
//! frequency, limits, the rest angle, bad input, and frame rates live.

use super::*;
use crate::math::rng::Rng;
use std::f64::consts::{PI, TAU};

/// Runs `driver` still for `seconds`, recording (time, state) after every substep.
fn run_still(driver: &mut Driver, seconds: f64) -> Vec<(f64, DriverState)> {
    let steps = (seconds / SUBSTEP).round() as usize;
    (1..=steps)
        .map(|k| {
            driver.step(&Forces::default()).unwrap();
            (k as f64 * SUBSTEP, driver.state)
        })
        .collect()
}

/// The times at which `value` crosses `level` upwards, linearly interpolated.
fn upward_crossings(samples: &[(f64, f64)], level: f64) -> Vec<f64> {
    samples
        .windows(2)
        .filter(|w| w[0].1 < level && w[1].1 >= level)
        .map(|w| {
            let s = (level - w[0].1) / (w[1].1 - w[0].1);
            w[0].0 + s * (w[1].0 - w[0].0)
        })
        .collect()
}

#[test]
fn a_small_swing_has_the_period_two_pi_root_l_over_g_within_one_percent() {
    for (length, gravity) in [(0.5, 9.81), (2.0, 9.81), (0.3, 30.0)] {
        let params = DriverParams {
            gravity,
            ..DriverParams::pendulum(length)
        };
        let mut driver = Driver::new(params);
        driver.state.angle = 0.02;
        let expected = TAU * (length / gravity).sqrt();
        let samples: Vec<(f64, f64)> = run_still(&mut driver, 10.0 * expected)
            .into_iter()
            .map(|(t, s)| (t, s.angle))
            .collect();
        let ups = upward_crossings(&samples, 0.0);
        let periods = (ups.len() - 1) as f64;
        let measured = (ups[ups.len() - 1] - ups[0]) / periods;
        let error = (measured - expected).abs() / expected;
        println!(
            "L {length} g {gravity}: period {measured:.5} s, 2π√(L/g) {expected:.5} s, error {:.4} %",
            100.0 * error
        );
        assert!(error < 0.01, "{measured} vs {expected}");
    }
}

#[test]
fn a_damped_swing_decays_as_the_closed_form() {
    // Small swings are the damped linear oscillator: from θ(0) = A, θ'(0) = 0,
    // θ(t) = A·e^(−ζω t)·(cos ω_d t + ζ/√(1−ζ²)·sin ω_d t), ω_d = ω√(1−ζ²).
    let (length, zeta, a) = (0.8, 0.15, 0.01);
    let params = DriverParams {
        angle_damping: zeta,
        ..DriverParams::pendulum(length)
    };
    let omega = (params.gravity / length).sqrt();
    let damped = omega * (1.0 - zeta * zeta).sqrt();
    let mut driver = Driver::new(params);
    driver.state.angle = a;
    let mut worst: f64 = 0.0;
    for (t, state) in run_still(&mut driver, 6.0) {
        let envelope = a * (-zeta * omega * t).exp();
        let closed = envelope
            * ((damped * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (damped * t).sin());
        worst = worst.max((state.angle - closed).abs() / a);
        // Never outside the envelope's bound √(1/(1−ζ²))·A·e^(−ζωt).
        assert!(state.angle.abs() <= envelope / (1.0 - zeta * zeta).sqrt() + 1e-4 * a);
    }
    println!(
        "damped decay: worst deviation from the closed form {:.2e} of the amplitude",
        worst
    );
    // sin θ ≈ θ − θ³/6: at A = 0.01 the nonlinearity is ~2·10⁻⁵ of A.
    assert!(worst < 1e-3, "{worst}");
}

#[test]
fn a_spring_pendulum_bobs_at_its_frequency() {
    for frequency in [1.5, 3.0, 6.0] {
        let params = DriverParams::spring_pendulum(0.4, frequency);
        let rest = params.rest_length();
        let mut driver = Driver::new(params);
        driver.state.length = rest + 0.01;
        let samples: Vec<(f64, f64)> = run_still(&mut driver, 5.0)
            .into_iter()
            .map(|(t, s)| (t, s.length - rest))
            .collect();
        // It bobs straight: no swing starts.
        assert!(driver.state.angle.abs() < 1e-12);
        let ups = upward_crossings(&samples, 0.0);
        let measured = (ups.len() - 1) as f64 / (ups[ups.len() - 1] - ups[0]);
        let error = (measured - frequency).abs() / frequency;
        println!(
            "spring {frequency} Hz: measured {measured:.4} Hz, error {:.4} %",
            100.0 * error
        );
        assert!(error < 0.01, "{measured} vs {frequency}");
    }
}

#[test]
fn a_limited_swing_stops_at_its_limits() {
    let params = DriverParams {
        limits: Some((-0.2, 0.3)),
        ..DriverParams::pendulum(0.5)
    };
    let mut driver = Driver::new(params);
    let gale = Forces {
        wind: DVec2::new(40.0, 0.0),
        ..Forces::default()
    };
    let mut highest = f64::MIN;
    for _ in 0..200 {
        driver.step(&gale).unwrap();
        highest = highest.max(driver.state.angle);
    }
    assert_eq!(highest, 0.3, "held at the upper limit");
    assert_eq!(driver.state.angular_velocity, 0.0, "stopped there");
    let back = Forces {
        wind: DVec2::new(-40.0, 0.0),
        ..Forces::default()
    };
    for _ in 0..200 {
        driver.step(&back).unwrap();
        assert!(driver.state.angle >= -0.2);
    }
    assert_eq!(driver.state.angle, -0.2);
}

#[test]
fn a_driver_hangs_still_at_its_rest_angle_and_returns_to_it() {
    for kind in [DriverKind::Pendulum, DriverKind::SpringPendulum] {
        let params = DriverParams {
            kind,
            rest_angle: PI * 0.75,
            angle_damping: 0.4,
            length_damping: 0.4,
            frequency: 3.0,
            ..DriverParams::pendulum(0.5)
        };
        let mut driver = Driver::new(params);
        run_still(&mut driver, 2.0);
        let rest = DriverState::rest(&params);
        let off = [
            driver.state.angle - rest.angle,
            driver.state.angular_velocity,
            driver.state.length - rest.length,
            driver.state.length_velocity,
        ];
        assert!(
            off.iter().all(|d| d.abs() < 1e-12),
            "{kind:?} still at rest: {off:?}"
        );
        driver.state.angle += 0.5;
        run_still(&mut driver, 20.0);
        assert!(
            (driver.state.angle - PI * 0.75).abs() < 1e-4,
            "{kind:?}: {:?}",
            driver.state
        );
        let out = mapped_output(&params, &driver.state, OutputMap::Angle, 0.0);
        assert!(out.abs() < 0.01, "{out}");
    }
}

#[test]
fn a_pivot_that_moves_and_stops_sets_the_bob_swinging_behind_it() {
    // The pivot slides right 0.2 in 0.1 s and stops: the bob lags (swings
    // left while it accelerates), then swings on about straight down.
    let mut driver = Driver::new(DriverParams::pendulum(0.5));
    let x = |t: f64| 0.2 * (t / 0.1).clamp(0.0, 1.0);
    let mut motion = PointMotion::still(DVec2::ZERO);
    let mut lowest = 0.0f64;
    let mut highest = 0.0f64;
    for k in 0..300 {
        let next = DVec2::new(x((k + 1) as f64 * SUBSTEP), 0.0);
        let forces = Forces {
            acceleration: motion.advance(next, SUBSTEP),
            wind: DVec2::ZERO,
        };
        driver.step(&forces).unwrap();
        if k < 5 {
            lowest = lowest.min(driver.state.angle);
        } else {
            highest = highest.max(driver.state.angle);
        }
    }
    assert!(lowest < 0.0, "lags behind at first: {lowest}");
    assert!(highest > 0.05, "then swings on: {highest}");
}

#[test]
fn bad_forces_reset_to_rest_and_are_reported_once() {
    let params = DriverParams::spring_pendulum(0.5, 2.0);
    let mut driver = Driver::new(params);
    driver.state.angle = 0.3;
    let nan = Forces {
        acceleration: DVec2::new(f64::NAN, 0.0),
        ..Forces::default()
    };
    let first = driver.step(&nan).unwrap_err();
    assert_eq!(
        first,
        Refused {
            why: Refusal::BadInput,
            first: true
        }
    );
    assert_eq!(driver.state, DriverState::rest(&params));
    let infinite = Forces {
        wind: DVec2::new(0.0, f64::INFINITY),
        ..Forces::default()
    };
    assert!(!driver.step(&infinite).unwrap_err().first, "reported once");
    assert_eq!(driver.refusals, 2);
    driver.step(&Forces::default()).unwrap();
}

#[test]
fn random_drivers_under_random_and_huge_forces_never_give_a_non_finite_output() {
    let mut rng = Rng::new(40);
    let mut refused = 0;
    for case in 0..400u32 {
        let mut r = |scale: f64| scale * (2.0 * rng.unit() - 1.0);
        let params = DriverParams {
            kind: if case.is_multiple_of(2) {
                DriverKind::Pendulum
            } else {
                DriverKind::SpringPendulum
            },
            length: 1e-3 + r(5.0).abs(),
            gravity: r(50.0).abs(),
            frequency: 0.01 + r(20.0).abs(),
            angle_damping: r(3.0).abs(),
            length_damping: r(3.0).abs(),
            rest_angle: r(4.0),
            limits: case
                .is_multiple_of(3)
                .then(|| (-r(2.0).abs(), r(2.0).abs())),
        };
        let mut driver = Driver::new(params);
        for _ in 0..200 {
            let magnitude = [1.0, 1e3, 1e8, 1e12, 1e300][rng.below(5)];
            let special = [f64::NAN, f64::INFINITY, 0.0, 1.0][rng.below(4)];
            let mut pick = |m: f64| {
                if rng.below(20) == 0 {
                    special
                } else {
                    m * (2.0 * rng.unit() - 1.0)
                }
            };
            let forces = Forces {
                acceleration: DVec2::new(pick(magnitude), pick(magnitude)),
                wind: DVec2::new(pick(10.0), pick(10.0)),
            };
            if driver.step(&forces).is_err() {
                refused += 1;
            }
            for map in [OutputMap::Angle, OutputMap::X, OutputMap::Y] {
                let out = mapped_output(&params, &driver.state, map, 0.3);
                assert!(
                    out.is_finite(),
                    "case {case}: {params:?} {:?}",
                    driver.state
                );
            }
        }
    }
    assert!(refused > 0, "the huge forces were refused somewhere");
}

/// A live driver under a head that sways for 2 s and stops, at `fps`:
/// its angle output at every sixth of a second.
fn live_run(fps: f64) -> Vec<f64> {
    let params = DriverParams {
        angle_damping: 0.1,
        ..DriverParams::pendulum(0.4)
    };
    let mut live = LiveDriver::new(params);
    let pivot = |t: f64| DVec2::new(0.15 * (TAU * 0.8 * t.min(2.0)).sin(), 0.0);
    let frames = (4.0 * fps).round() as u32;
    let per_sixth = (fps / 6.0).round() as u32;
    let mut out = Vec::new();
    live.advance(pivot(0.0), DVec2::ZERO, 0.0);
    for n in 1..=frames {
        let t = f64::from(n) / fps;
        assert!(live.advance(pivot(t), DVec2::ZERO, 1.0 / fps).is_none());
        if n.is_multiple_of(per_sixth) {
            out.push(live.output(OutputMap::Angle, 0.0));
        }
    }
    out
}

/// The live stepping's agreement between frame rates, as a share of the
/// swing's largest angle.
pub const LIVE_FPS_TOLERANCE: f64 = 0.05;

#[test]
fn live_at_24_30_and_60_frames_a_second_the_swing_agrees_within_the_tolerance() {
    let (a, b, c) = (live_run(24.0), live_run(30.0), live_run(60.0));
    assert_eq!((a.len(), b.len()), (24, 24));
    let peak = c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(peak > 5.0, "it swings: {peak}°");
    let worst = |x: &[f64]| {
        x.iter()
            .zip(&c)
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max)
    };
    println!(
        "live: peak {peak:.2}°, 24 vs 60 fps {:.3}°, 30 vs 60 fps {:.3}°",
        worst(&a),
        worst(&b)
    );
    assert!(worst(&a) <= LIVE_FPS_TOLERANCE * peak && worst(&b) <= LIVE_FPS_TOLERANCE * peak);
    assert_eq!(live_run(30.0), b, "deterministic");
}
