//! Reading OpenSeeFace's UDP packets: one fixed little-endian record of
//! [`RECORD_BYTES`] per tracked face, as its `facetracker.py` packs them:
//!
//! ```text
//! offset  size  field
//!      0     8  time (f64, seconds)
//!      8     4  face id (i32)
//!     12     8  camera width, height (2 × f32)
//!     20     8  right eye, left eye openness (2 × f32, 1 open, 0 shut)
//!     28     1  3D fit succeeded (u8)
//!     29     4  3D fit error (f32)
//!     33    16  head quaternion x, y, z, w (4 × f32, OpenCV's camera frame)
//!     49    12  head Euler angles x, y, z (3 × f32, degrees; x ≈ ±180 and z ≈ 90 facing the camera)
//!     61    12  translation x, y, z (3 × f32)
//!     73   272  68 landmark confidences (f32)
//!    345   544  68 landmarks y, x (2 × f32)
//!    889   840  70 3D points x, −y, −z (3 × f32)
//!   1729    56  14 features (f32): eye_l, eye_r, eyebrow_steepness_l,
//!               eyebrow_updown_l, eyebrow_quirk_l, eyebrow_steepness_r,
//!               eyebrow_updown_r, eyebrow_quirk_r, mouth_corner_updown_l,
//!               mouth_corner_inout_l, mouth_corner_updown_r,
//!               mouth_corner_inout_r, mouth_open, mouth_wide
//! ```
//!
//! Relief reads the first record's Euler angles, re-centred as OpenSeeFace's
//! Unity receiver re-centres them: pitch = wrap(x + 180), yaw = −y,
//! roll = wrap(z − 90), degrees (see docs/live.md for the signs); `blink`
//! = 1 − the eyes' mean openness, and the 14 features by their names.
//! Every read is bounds-checked; NaN and infinities are counted, not used.

use super::events::{PacketCounts, TrackEvent, push_event};
use crate::math::orientation::wrap_angle;
use crate::math::tracking_map::HeadAngles;

/// The port OpenSeeFace sends to by default.
pub const OPENSEEFACE_PORT: u16 = 11573;

/// Bytes of one face's record.
pub const RECORD_BYTES: usize = 8
    + 4
    + 2 * 4
    + 2 * 4
    + 1
    + 4
    + 4 * 4
    + 3 * 4
    + 3 * 4
    + 4 * 68
    + 4 * 2 * 68
    + 4 * 3 * 70
    + 4 * 14;

/// Records in one datagram, at most (OpenSeeFace sends fewer than 40 faces).
pub const MAX_RECORDS: usize = 40;

/// The features' names, in the record's order.
pub const FEATURES: [&str; 14] = [
    "eye_l",
    "eye_r",
    "eyebrow_steepness_l",
    "eyebrow_updown_l",
    "eyebrow_quirk_l",
    "eyebrow_steepness_r",
    "eyebrow_updown_r",
    "eyebrow_quirk_r",
    "mouth_corner_updown_l",
    "mouth_corner_inout_l",
    "mouth_corner_updown_r",
    "mouth_corner_inout_r",
    "mouth_open",
    "mouth_wide",
];

const EYES: usize = 20;
const EULER: usize = 49;
const FEATURES_AT: usize = 1729;

/// The f32 at `at` of `record`, if inside it.
fn f32_at(record: &[u8], at: usize) -> Option<f64> {
    let bytes = record.get(at..at + 4)?;
    Some(f32::from_le_bytes(bytes.try_into().ok()?) as f64)
}

/// Reads one OpenSeeFace datagram (its first face) into `out`, counting
/// into `counts`.
pub fn read_openseeface(bytes: &[u8], out: &mut Vec<TrackEvent>, counts: &mut PacketCounts) {
    counts.packets += 1;
    if bytes.len() > MAX_RECORDS * RECORD_BYTES {
        counts.oversized += 1;
        return;
    }
    if bytes.is_empty() || !bytes.len().is_multiple_of(RECORD_BYTES) {
        counts.malformed += 1;
        return;
    }
    let Some(record) = bytes.get(..RECORD_BYTES) else {
        counts.malformed += 1;
        return;
    };
    let before = out.len();
    let euler = [EULER, EULER + 4, EULER + 8].map(|at| f32_at(record, at));
    match euler {
        [Some(x), Some(y), Some(z)] if x.is_finite() && y.is_finite() && z.is_finite() => {
            let angles = HeadAngles {
                yaw: -y,
                pitch: wrap_degrees(x + 180.0),
                roll: wrap_degrees(z - 90.0),
            };
            push_event(out, TrackEvent::Head(angles), counts);
        }
        _ => counts.non_finite += 1,
    }
    let eyes = [f32_at(record, EYES), f32_at(record, EYES + 4)];
    if let [Some(r), Some(l)] = eyes {
        if r.is_finite() && l.is_finite() {
            push_event(
                out,
                TrackEvent::Blend("blink".into(), 1.0 - 0.5 * (r + l)),
                counts,
            );
        } else {
            counts.non_finite += 1;
        }
    }
    for (k, name) in FEATURES.iter().enumerate() {
        match f32_at(record, FEATURES_AT + 4 * k) {
            Some(v) if v.is_finite() => {
                push_event(out, TrackEvent::Blend((*name).into(), v), counts)
            }
            Some(_) => counts.non_finite += 1,
            None => counts.malformed += 1,
        }
    }
    push_event(out, TrackEvent::ApplyBlends, counts);
    if out.len() > before {
        counts.used += 1;
    }
}

/// `degrees` wrapped to [−180, 180).
fn wrap_degrees(degrees: f64) -> f64 {
    wrap_angle(degrees.to_radians()).to_degrees()
}

/// What one face's record carries that Relief reads (for tests and
/// recordings; everything else is written as zeros).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FaceRecord {
    /// Seconds.
    pub time: f64,
    /// Right and left eye openness.
    pub eyes: [f32; 2],
    /// The raw Euler angles x, y, z, degrees (see the module doc).
    pub euler: [f32; 3],
    /// The 14 features, in [`FEATURES`]' order.
    pub features: [f32; 14],
}

impl FaceRecord {
    /// The raw angles OpenSeeFace sends for a head at Relief's `yaw`,
    /// `pitch` and `roll` (degrees), the inverse of the reading.
    pub fn euler_for(yaw: f32, pitch: f32, roll: f32) -> [f32; 3] {
        [pitch - 180.0, -yaw, roll + 90.0]
    }

    /// The record's bytes.
    pub fn encode(&self) -> Vec<u8> {
        let mut b = vec![0u8; RECORD_BYTES];
        b[0..8].copy_from_slice(&self.time.to_le_bytes());
        b[12..16].copy_from_slice(&640f32.to_le_bytes());
        b[16..20].copy_from_slice(&480f32.to_le_bytes());
        for (k, v) in self.eyes.iter().enumerate() {
            b[EYES + 4 * k..EYES + 4 * k + 4].copy_from_slice(&v.to_le_bytes());
        }
        b[28] = 1;
        b[45..49].copy_from_slice(&1f32.to_le_bytes());
        for (k, v) in self.euler.iter().enumerate() {
            b[EULER + 4 * k..EULER + 4 * k + 4].copy_from_slice(&v.to_le_bytes());
        }
        for (k, v) in self.features.iter().enumerate() {
            let at = FEATURES_AT + 4 * k;
            b[at..at + 4].copy_from_slice(&v.to_le_bytes());
        }
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(bytes: &[u8]) -> (Vec<TrackEvent>, PacketCounts) {
        let (mut out, mut counts) = (Vec::new(), PacketCounts::default());
        read_openseeface(bytes, &mut out, &mut counts);
        (out, counts)
    }

    #[test]
    fn the_record_is_the_size_every_receiver_expects() {
        assert_eq!(RECORD_BYTES, 1785);
        assert_eq!(FEATURES_AT + 14 * 4, RECORD_BYTES);
    }

    #[test]
    fn a_record_gives_the_head_the_eyes_and_the_features() {
        let mut features = [0.0; 14];
        features[12] = 0.75;
        let r = FaceRecord {
            time: 1.0,
            eyes: [0.2, 0.4],
            euler: FaceRecord::euler_for(70.0, -10.0, 5.0),
            features,
        };
        let (events, counts) = read(&r.encode());
        let TrackEvent::Head(a) = events[0] else {
            panic!("{events:?}");
        };
        assert!(
            (a.yaw - 70.0).abs() < 1e-4
                && (a.pitch + 10.0).abs() < 1e-4
                && (a.roll - 5.0).abs() < 1e-4,
            "{a:?}"
        );
        assert_eq!(
            events[1],
            TrackEvent::Blend("blink".into(), 1.0 - 0.5 * (0.2f32 as f64 + 0.4f32 as f64))
        );
        assert!(events.contains(&TrackEvent::Blend("mouth_open".into(), 0.75)));
        assert_eq!(events.last(), Some(&TrackEvent::ApplyBlends));
        assert_eq!(events.len(), 2 + 14 + 1);
        assert_eq!(counts.refused(), 0);
        // Two faces: the first is read.
        let mut two = r.encode();
        two.extend(FaceRecord::default().encode());
        assert_eq!(read(&two).0, events);
    }

    #[test]
    fn truncated_oversized_and_non_finite_records_are_counted() {
        let good = FaceRecord::default().encode();
        let (e, c) = read(&good[..RECORD_BYTES - 1]);
        assert!(e.is_empty() && c.malformed == 1);
        let (e, c) = read(&[]);
        assert!(e.is_empty() && c.malformed == 1);
        let (e, c) = read(&vec![0u8; RECORD_BYTES * (MAX_RECORDS + 1)]);
        assert!(e.is_empty() && c.oversized == 1);
        let mut nan = good.clone();
        nan[EULER..EULER + 4].copy_from_slice(&f32::NAN.to_le_bytes());
        nan[FEATURES_AT..FEATURES_AT + 4].copy_from_slice(&f32::INFINITY.to_le_bytes());
        let (e, c) = read(&nan);
        assert!(!e.iter().any(|e| matches!(e, TrackEvent::Head(_))));
        assert_eq!(c.non_finite, 2);
    }
}
