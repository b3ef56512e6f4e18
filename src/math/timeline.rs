//! Keyframe tracks: a value (or a direction) at any time from keys.
//!
//! Between key k (time tₖ, value vₖ) and key k+1, with u = (t − tₖ)/(tₖ₊₁ − tₖ):
//! - `Linear`: v = vₖ + u·(vₖ₊₁ − vₖ);
//! - `Step`: v = vₖ until tₖ₊₁;
//! - `Smooth`: the cubic Hermite curve through both keys with tangents
//!   mᵢ = (vᵢ₊₁ − vᵢ₋₁)/(tᵢ₊₁ − tᵢ₋₁) (Catmull-Rom for uneven spacing) at
//!   inner keys and 0 at the first and last key (ease in and out), so the
//!   value passes through every key and its derivative is continuous there.
//!
//! Before the first key the track holds the first value, after the last
//! the last. A yaw track moves along the shortest arc from key to key
//! unless the key says [`YawPath::Unwrapped`]: then its value and the
//! next one are read as written, so 0 → 720 is two full turns and
//! 10 → 350 goes the long way round. Directions (the light) move along the
//! great circle (`Linear`), or by the Hermite curve of their components,
//! normalised (`Smooth`).

use super::DVec3;

/// How a key's value moves on to the next key.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Interpolation {
    /// Straight line.
    #[default]
    Linear,
    /// Smooth curve through the keys (cubic Hermite, automatic tangents).
    Smooth,
    /// Hold the value until the next key.
    Step,
}

impl Interpolation {
    /// Whether this is the default, [`Interpolation::Linear`].
    pub fn is_linear(&self) -> bool {
        *self == Self::Linear
    }
}

/// Which way a yaw key turns to the next key.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum YawPath {
    /// Along the shorter arc (at exactly 180°, the positive way).
    #[default]
    Shortest,
    /// By the difference of the values as written: full turns and the long way.
    Unwrapped,
}

impl YawPath {
    /// Whether this is the default, [`YawPath::Shortest`].
    pub fn is_shortest(&self) -> bool {
        *self == Self::Shortest
    }
}

/// One key of a scalar track.
#[derive(Clone, Debug, PartialEq)]
pub struct Key {
    /// Seconds from the start.
    pub time: f64,
    /// The value at that time (degrees for pitch and yaw).
    pub value: f64,
    /// How the value moves on to the next key. Default: `Linear`.
    pub interpolation: Interpolation,
    /// Yaw keys only: which way to turn to the next key. Default: `Shortest`.
    pub path: YawPath,
}

impl Key {
    /// A key of `value` at `time` moving on by `interpolation`, along the
    /// shortest arc if it is a yaw key.
    pub fn new(time: f64, value: f64, interpolation: Interpolation) -> Self {
        Self {
            time,
            value,
            interpolation,
            path: YawPath::Shortest,
        }
    }
}

/// One key of a direction track (the light).
#[derive(Clone, Debug, PartialEq)]
pub struct DirectionKey {
    /// Seconds from the start.
    pub time: f64,
    /// The direction (any length but zero; it is normalised).
    pub direction: (f64, f64, f64),
    /// How the direction moves on to the next key. Default: `Linear`.
    pub interpolation: Interpolation,
}

/// Where a time falls among keys at `times`.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Located {
    /// On or before the first key, or after the last: hold key k.
    Hold(usize),
    /// Between key k and k+1, at parameter u ∈ [0, 1).
    Between(usize, f64),
}

fn locate(count: usize, time_of: impl Fn(usize) -> f64, t: f64) -> Option<Located> {
    if count == 0 {
        return None;
    }
    // A NaN time holds the first key too.
    if t <= time_of(0) || t.is_nan() {
        return Some(Located::Hold(0));
    }
    if t >= time_of(count - 1) {
        return Some(Located::Hold(count - 1));
    }
    // Keys are few: the first key after t, by a linear scan.
    let next = (1..count).find(|&k| time_of(k) > t).unwrap_or(count - 1);
    let k = next - 1;
    let (a, b) = (time_of(k), time_of(next));
    Some(Located::Between(k, (t - a) / (b - a)))
}

/// The automatic tangent at key i: the slope between its neighbours, 0 at the ends.
fn tangent(
    count: usize,
    time_of: &impl Fn(usize) -> f64,
    value_of: &impl Fn(usize) -> f64,
    i: usize,
) -> f64 {
    if i == 0 || i + 1 >= count {
        return 0.0;
    }
    (value_of(i + 1) - value_of(i - 1)) / (time_of(i + 1) - time_of(i - 1))
}

/// The cubic Hermite curve from (v0, m0) to (v1, m1) over a segment `dt` long, at u.
fn hermite(v0: f64, m0: f64, v1: f64, m1: f64, dt: f64, u: f64) -> f64 {
    let (u2, u3) = (u * u, u * u * u);
    (2.0 * u3 - 3.0 * u2 + 1.0) * v0
        + (u3 - 2.0 * u2 + u) * dt * m0
        + (-2.0 * u3 + 3.0 * u2) * v1
        + (u3 - u2) * dt * m1
}

/// A track of `count` keys read through accessors, at time t.
fn sample_with(
    count: usize,
    time_of: impl Fn(usize) -> f64,
    value_of: impl Fn(usize) -> f64,
    interpolation_of: impl Fn(usize) -> Interpolation,
    t: f64,
) -> Option<f64> {
    Some(match locate(count, &time_of, t)? {
        Located::Hold(k) => value_of(k),
        Located::Between(k, u) => {
            let (v0, v1) = (value_of(k), value_of(k + 1));
            match interpolation_of(k) {
                Interpolation::Step => v0,
                Interpolation::Linear => v0 + u * (v1 - v0),
                Interpolation::Smooth => {
                    let m0 = tangent(count, &time_of, &value_of, k);
                    let m1 = tangent(count, &time_of, &value_of, k + 1);
                    hermite(v0, m0, v1, m1, time_of(k + 1) - time_of(k), u)
                }
            }
        }
    })
}

/// The value of a scalar track (pitch) at time `t`; `None` without keys.
pub fn sample_track(keys: &[Key], t: f64) -> Option<f64> {
    sample_with(
        keys.len(),
        |k| keys[k].time,
        |k| keys[k].value,
        |k| keys[k].interpolation,
        t,
    )
}

/// `d` wrapped into (−180, 180].
pub fn shortest_turn(d: f64) -> f64 {
    let w = d.rem_euclid(360.0);
    if w > 180.0 { w - 360.0 } else { w }
}

/// Key k's yaw, unwrapped: the first key's value plus every turn before it.
pub fn unwrapped_yaw(keys: &[Key], k: usize) -> f64 {
    let mut yaw = keys[0].value;
    for j in 0..k.min(keys.len().saturating_sub(1)) {
        let d = keys[j + 1].value - keys[j].value;
        yaw += match keys[j].path {
            YawPath::Shortest => shortest_turn(d),
            YawPath::Unwrapped => d,
        };
    }
    yaw
}

/// The yaw of a yaw track at time `t`, degrees, unwrapped (it may leave
/// [−180, 180) on full turns); `None` without keys.
pub fn sample_yaw(keys: &[Key], t: f64) -> Option<f64> {
    sample_with(
        keys.len(),
        |k| keys[k].time,
        |k| unwrapped_yaw(keys, k),
        |k| keys[k].interpolation,
        t,
    )
}

/// The unit direction of key k, or `None` when it has no length.
fn unit(key: &DirectionKey) -> Option<DVec3> {
    let (x, y, z) = key.direction;
    DVec3::new(x, y, z).try_normalize()
}

/// The unit direction of a direction track at time `t`; `None` without keys
/// (or when the keys have no length).
pub fn sample_direction(keys: &[DirectionKey], t: f64) -> Option<DVec3> {
    let located = locate(keys.len(), |k| keys[k].time, t)?;
    let (k, u) = match located {
        Located::Hold(k) => return unit(&keys[k]),
        Located::Between(k, u) => (k, u),
    };
    let (a, b) = (unit(&keys[k])?, unit(&keys[k + 1])?);
    match keys[k].interpolation {
        Interpolation::Step => Some(a),
        Interpolation::Linear => Some(slerp(a, b, u)),
        Interpolation::Smooth => {
            let component = |c: fn(DVec3) -> f64| {
                sample_with(
                    keys.len(),
                    |j| keys[j].time,
                    |j| unit(&keys[j]).map_or(0.0, c),
                    |_| Interpolation::Smooth,
                    keys[k].time + u * (keys[k + 1].time - keys[k].time),
                )
                .unwrap_or(0.0)
            };
            let v = DVec3::new(component(|v| v.x), component(|v| v.y), component(|v| v.z));
            Some(v.try_normalize().unwrap_or_else(|| slerp(a, b, u)))
        }
    }
}

/// The great-circle path from unit `a` to unit `b` at u (for opposite
/// vectors, through a direction perpendicular to `a`).
pub fn slerp(a: DVec3, b: DVec3, u: f64) -> DVec3 {
    let cos = a.dot(b).clamp(-1.0, 1.0);
    let angle = cos.acos();
    if angle < 1e-9 {
        return a;
    }
    // The unit vector perpendicular to a in the plane of a and b.
    let perpendicular = (b - a * cos)
        .try_normalize()
        .unwrap_or_else(|| a.any_orthonormal_vector());
    a * (angle * u).cos() + perpendicular * (angle * u).sin()
}

/// Frames in a timeline of `duration` seconds at `fps`: frame n shows time
/// n / fps, for n in 0 … count − 1 (the end time itself is not a frame, so
/// a looping animation does not show its first picture twice); at least 1.
pub fn frame_count(duration: f64, fps: f64) -> u32 {
    ((duration * fps).round().max(1.0)).min(u32::MAX as f64) as u32
}

/// The time of frame `n` at `fps`.
pub fn frame_time(n: u32, fps: f64) -> f64 {
    f64::from(n) / fps
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(time: f64, value: f64, interpolation: Interpolation) -> Key {
        Key::new(time, value, interpolation)
    }

    const EPS: f64 = 1e-12;

    #[test]
    fn linear_midpoint_and_holds_outside_the_keys() {
        let keys = [
            key(1.0, 10.0, Interpolation::Linear),
            key(3.0, 30.0, Interpolation::Linear),
        ];
        assert!((sample_track(&keys, 2.0).unwrap() - 20.0).abs() < EPS);
        assert!((sample_track(&keys, 1.5).unwrap() - 15.0).abs() < EPS);
        assert_eq!(sample_track(&keys, 0.0), Some(10.0));
        assert_eq!(sample_track(&keys, 5.0), Some(30.0));
        assert_eq!(sample_track(&[], 1.0), None);
    }

    #[test]
    fn step_holds_until_the_next_key() {
        let keys = [
            key(0.0, 5.0, Interpolation::Step),
            key(1.0, 9.0, Interpolation::Linear),
            key(2.0, 13.0, Interpolation::Linear),
        ];
        assert_eq!(sample_track(&keys, 0.0), Some(5.0));
        assert_eq!(sample_track(&keys, 0.999), Some(5.0));
        assert_eq!(sample_track(&keys, 1.0), Some(9.0));
        assert!((sample_track(&keys, 1.5).unwrap() - 11.0).abs() < EPS);
    }

    #[test]
    fn smooth_passes_through_the_keys_with_a_continuous_derivative() {
        let keys = [
            key(0.0, 0.0, Interpolation::Smooth),
            key(1.0, 20.0, Interpolation::Smooth),
            key(3.0, -10.0, Interpolation::Smooth),
            key(4.0, 5.0, Interpolation::Smooth),
        ];
        for k in &keys {
            assert!((sample_track(&keys, k.time).unwrap() - k.value).abs() < 1e-9);
        }
        let h = 1e-6;
        let slope = |t: f64| {
            (sample_track(&keys, t + h).unwrap() - sample_track(&keys, t - h).unwrap()) / (2.0 * h)
        };
        let left =
            |t: f64| (sample_track(&keys, t).unwrap() - sample_track(&keys, t - h).unwrap()) / h;
        let right =
            |t: f64| (sample_track(&keys, t + h).unwrap() - sample_track(&keys, t).unwrap()) / h;
        // At inner keys the one-sided slopes agree, and equal the Catmull-Rom tangent.
        for (i, k) in keys.iter().enumerate().skip(1).take(2) {
            let expected =
                (keys[i + 1].value - keys[i - 1].value) / (keys[i + 1].time - keys[i - 1].time);
            assert!(
                (left(k.time) - right(k.time)).abs() < 1e-3,
                "kink at key {i}"
            );
            assert!(
                (slope(k.time) - expected).abs() < 1e-4,
                "tangent at key {i}"
            );
        }
        // Ease in and out at the ends.
        assert!(right(0.0).abs() < 1e-3);
        assert!(left(4.0).abs() < 1e-3);
    }

    #[test]
    fn yaw_takes_the_shortest_arc_across_the_seam() {
        let keys = [
            key(0.0, 170.0, Interpolation::Linear),
            key(1.0, -170.0, Interpolation::Linear),
        ];
        // 170 → 190 (= −170): through 180, not back through 0.
        assert!((sample_yaw(&keys, 0.5).unwrap() - 180.0).abs() < EPS);
        assert!((sample_yaw(&keys, 1.0).unwrap() - 190.0).abs() < EPS);
        let back = [
            key(0.0, -170.0, Interpolation::Linear),
            key(1.0, 170.0, Interpolation::Linear),
        ];
        assert!((sample_yaw(&back, 0.5).unwrap() + 180.0).abs() < EPS);
        assert_eq!(shortest_turn(180.0), 180.0);
        assert_eq!(shortest_turn(-180.0), 180.0);
        assert_eq!(shortest_turn(540.0), 180.0);
        assert_eq!(shortest_turn(350.0), -10.0);
    }

    #[test]
    fn unwrapped_yaw_spins_full_turns_and_goes_the_long_way() {
        let mut spin = [
            key(0.0, 0.0, Interpolation::Linear),
            key(2.0, 720.0, Interpolation::Linear),
        ];
        spin[0].path = YawPath::Unwrapped;
        assert!((sample_yaw(&spin, 0.5).unwrap() - 180.0).abs() < EPS);
        assert!((sample_yaw(&spin, 1.0).unwrap() - 360.0).abs() < EPS);
        assert!((sample_yaw(&spin, 1.5).unwrap() - 540.0).abs() < EPS);
        // The same keys along the shortest arc do not move at all.
        spin[0].path = YawPath::Shortest;
        assert_eq!(sample_yaw(&spin, 1.0), Some(0.0));
        // 10 → 350 the long way: through 180.
        let mut long = [
            key(0.0, 10.0, Interpolation::Linear),
            key(1.0, 350.0, Interpolation::Linear),
        ];
        long[0].path = YawPath::Unwrapped;
        assert!((sample_yaw(&long, 0.5).unwrap() - 180.0).abs() < EPS);
        // Turns accumulate over later keys.
        let three = [
            Key {
                path: YawPath::Unwrapped,
                ..key(0.0, 0.0, Interpolation::Linear)
            },
            key(1.0, 360.0, Interpolation::Linear),
            key(2.0, 10.0, Interpolation::Linear),
        ];
        assert!((unwrapped_yaw(&three, 2) - 370.0).abs() < EPS);
    }

    #[test]
    fn directions_follow_the_great_circle() {
        let keys = [
            DirectionKey {
                time: 0.0,
                direction: (1.0, 0.0, 0.0),
                interpolation: Interpolation::Linear,
            },
            DirectionKey {
                time: 1.0,
                direction: (0.0, 0.0, 2.0),
                interpolation: Interpolation::Linear,
            },
        ];
        let mid = sample_direction(&keys, 0.5).unwrap();
        let s = std::f64::consts::FRAC_1_SQRT_2;
        assert!((mid - DVec3::new(s, 0.0, s)).length() < 1e-12);
        let third = sample_direction(&keys, 1.0 / 3.0).unwrap();
        assert!((third.x - (std::f64::consts::PI / 6.0).cos()).abs() < 1e-12);
        assert!((sample_direction(&keys, 9.0).unwrap() - DVec3::Z).length() < EPS);
        // Opposite directions still give unit vectors, a right angle from both halfway.
        let opposite = [
            DirectionKey {
                time: 0.0,
                direction: (0.0, 1.0, 0.0),
                interpolation: Interpolation::Linear,
            },
            DirectionKey {
                time: 1.0,
                direction: (0.0, -1.0, 0.0),
                interpolation: Interpolation::Smooth,
            },
        ];
        let half = sample_direction(&opposite, 0.5).unwrap();
        assert!((half.length() - 1.0).abs() < 1e-12 && half.y.abs() < 1e-12);
        // Smooth keys pass through their directions.
        let smooth = [
            DirectionKey {
                time: 0.0,
                direction: (1.0, 1.0, 0.0),
                interpolation: Interpolation::Smooth,
            },
            DirectionKey {
                time: 1.0,
                direction: (0.0, 1.0, 1.0),
                interpolation: Interpolation::Smooth,
            },
            DirectionKey {
                time: 2.0,
                direction: (-1.0, 1.0, 0.0),
                interpolation: Interpolation::Smooth,
            },
        ];
        let at_key = sample_direction(&smooth, 1.0).unwrap();
        assert!((at_key - DVec3::new(0.0, 1.0, 1.0).normalize()).length() < 1e-12);
        let between = sample_direction(&smooth, 0.5).unwrap();
        assert!((between.length() - 1.0).abs() < 1e-12 && between.x > 0.0 && between.z > 0.0);
    }

    #[test]
    fn frames_cover_the_duration_without_its_end() {
        assert_eq!(frame_count(4.0, 24.0), 96);
        assert_eq!(frame_count(0.0, 24.0), 1);
        assert_eq!(frame_time(48, 24.0), 2.0);
    }
}
