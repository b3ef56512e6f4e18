//! What face tracking's numbers become: a head's rotation as yaw, pitch and
//! roll, and a linear map from a tracker's range to a model's.
//!
//! *Head angles*: a unit quaternion q = (x, y, z, w) read as
//! R_y(yaw)·R_x(pitch)·R_z(roll) (Unity's order, which the VMC protocol and
//! OpenSeeFace's Unity receiver use):
//!
//! ```text
//! pitch = asin(2(w·x − y·z))
//! yaw   = atan2(2(x·z + w·y), 1 − 2(x² + y²))
//! roll  = atan2(2(x·y + w·z), 1 − 2(x² + z²))
//! ```
//!
//! *Range map*: `u = (x − in₀)/(in₁ − in₀)` clamped to [0, 1], `1 − u` if
//! inverted, then `out₀ + u·(out₁ − out₀)`.

/// A head's rotation, degrees.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HeadAngles {
    /// About the vertical axis.
    pub yaw: f64,
    /// About the ear-to-ear axis.
    pub pitch: f64,
    /// About the axis out of the face.
    pub roll: f64,
}

impl HeadAngles {
    /// Whether every angle is a finite number.
    pub fn is_finite(&self) -> bool {
        self.yaw.is_finite() && self.pitch.is_finite() && self.roll.is_finite()
    }
}

/// The angles of quaternion (x, y, z, w) as described in the module doc;
/// `None` unless its four numbers are finite with a norm of at least 1e-6
/// (it is normalised first).
pub fn head_angles(x: f64, y: f64, z: f64, w: f64) -> Option<HeadAngles> {
    let norm = (x * x + y * y + z * z + w * w).sqrt();
    if !norm.is_finite() || norm < 1e-6 {
        return None;
    }
    let (x, y, z, w) = (x / norm, y / norm, z / norm, w / norm);
    let pitch = (2.0 * (w * x - y * z)).clamp(-1.0, 1.0).asin();
    let yaw = (2.0 * (x * z + w * y)).atan2(1.0 - 2.0 * (x * x + y * y));
    let roll = (2.0 * (x * y + w * z)).atan2(1.0 - 2.0 * (x * x + z * z));
    Some(HeadAngles {
        yaw: yaw.to_degrees(),
        pitch: pitch.to_degrees(),
        roll: roll.to_degrees(),
    })
}

/// A linear map from a tracker's range to a model's, clamped to the latter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RangeMap {
    /// The tracker's values mapped to the ends of `output`.
    pub input: (f64, f64),
    /// The model's values.
    pub output: (f64, f64),
    /// Map `input.0` to `output.1` and `input.1` to `output.0`.
    pub invert: bool,
}

impl RangeMap {
    /// `x` mapped; a degenerate input range maps everything to `output.0`
    /// (`output.1` if inverted); a non-finite `x` gives `None`.
    pub fn apply(&self, x: f64) -> Option<f64> {
        if !x.is_finite() {
            return None;
        }
        let span = self.input.1 - self.input.0;
        let u = if span.abs() > 0.0 {
            ((x - self.input.0) / span).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let u = if self.invert { 1.0 - u } else { u };
        Some(self.output.0 + u * (self.output.1 - self.output.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use bevy::math::{EulerRot, Quat};

    const TOLERANCE: f64 = 1e-3;

    #[test]
    fn angles_come_back_from_the_quaternion_they_make() {
        for (yaw, pitch, roll) in [
            (0.0, 0.0, 0.0),
            (70.0, 0.0, 0.0),
            (-70.0, 15.0, 0.0),
            (30.0, -20.0, 10.0),
            (120.0, 30.0, -25.0),
        ] {
            let q = Quat::from_euler(
                EulerRot::YXZ,
                f32::to_radians(yaw),
                f32::to_radians(pitch),
                f32::to_radians(roll),
            );
            let a = head_angles(q.x as f64, q.y as f64, q.z as f64, q.w as f64).unwrap();
            assert!((a.yaw - yaw as f64).abs() < TOLERANCE, "{a:?} vs {yaw}");
            assert!((a.pitch - pitch as f64).abs() < TOLERANCE, "{a:?}");
            assert!((a.roll - roll as f64).abs() < TOLERANCE, "{a:?}");
        }
    }

    #[test]
    fn a_quaternion_not_of_unit_length_is_normalised_and_a_null_or_bad_one_refused() {
        let a = head_angles(0.0, 2.0 * (0.5f64).sqrt(), 0.0, 2.0 * (0.5f64).sqrt()).unwrap();
        assert!((a.yaw - 90.0).abs() < TOLERANCE);
        assert_eq!(head_angles(0.0, 0.0, 0.0, 0.0), None);
        assert_eq!(head_angles(f64::NAN, 0.0, 0.0, 1.0), None);
        assert_eq!(head_angles(f64::INFINITY, 0.0, 0.0, 1.0), None);
    }

    #[test]
    fn the_range_map_is_linear_clamped_and_invertible() {
        let m = RangeMap {
            input: (0.2, 0.8),
            output: (0.0, 1.0),
            invert: false,
        };
        for (x, y) in [(0.2, 0.0), (0.5, 0.5), (0.8, 1.0), (-3.0, 0.0), (9.0, 1.0)] {
            assert!((m.apply(x).unwrap() - y).abs() < 1e-12, "{x}");
        }
        let inv = RangeMap { invert: true, ..m };
        assert!((inv.apply(0.2).unwrap() - 1.0).abs() < 1e-12);
        assert_eq!(m.apply(f64::NAN), None);
        let flat = RangeMap {
            input: (1.0, 1.0),
            ..m
        };
        assert_eq!(flat.apply(5.0), Some(0.0));
    }
}
