//! The orientations a model may be turned to: a pitch interval and a yaw
//! arc, by default the hull of the views drawn (and mirrored) widened by a
//! margin. Beyond the drawings derived views guess; a turn stops at the
//! range, and an orientation outside it is clamped to its nearest edge.
//!
//! The yaw arc of a set of yaws is the shortest arc holding them all: the
//! complement of the widest gap between neighbours on the circle. Views at
//! a pole (pitch ±90°) have no yaw of their own and count for pitch only.

use super::orientation::{Orientation, wrap_angle};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Pitch and yaw limits, radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrientationRange {
    /// Lowest and highest pitch, within [−π/2, π/2].
    pub pitch: (f64, f64),
    /// The yaw arc as (centre, half width), half width in [0, π); `None`:
    /// every yaw.
    pub yaw: Option<(f64, f64)>,
}

/// Pitches within this of a pole count as the pole.
const POLE_TOLERANCE: f64 = 1e-9;

impl OrientationRange {
    /// Every orientation.
    pub const EVERYWHERE: Self = Self {
        pitch: (-FRAC_PI_2, FRAC_PI_2),
        yaw: None,
    };

    /// Explicit limits: pitch (min, max) and yaw from `yaw.0` going up to
    /// `yaw.1`, radians; a span of a full turn or more is every yaw.
    pub fn limits(pitch: (f64, f64), yaw: (f64, f64)) -> Self {
        let span = yaw.1 - yaw.0;
        Self {
            pitch: (pitch.0.max(-FRAC_PI_2), pitch.1.min(FRAC_PI_2)),
            yaw: (span < TAU).then(|| (wrap_angle(yaw.0 + span / 2.0), span.max(0.0) / 2.0)),
        }
    }

    /// The hull of `views` widened by `margin` radians on every side.
    pub fn of_views(views: &[Orientation], margin: f64) -> Self {
        let views: Vec<Orientation> = views.iter().map(|v| v.normalized()).collect();
        let (low, high) = views
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v.pitch), hi.max(v.pitch))
            });
        if low > high {
            return Self::EVERYWHERE;
        }
        let pitch = (
            (low - margin).max(-FRAC_PI_2),
            (high + margin).min(FRAC_PI_2),
        );
        let mut yaws: Vec<f64> = views
            .iter()
            .filter(|v| FRAC_PI_2 - v.pitch.abs() > POLE_TOLERANCE)
            .map(|v| v.yaw)
            .collect();
        if yaws.is_empty() {
            return Self { pitch, yaw: None };
        }
        yaws.sort_by(f64::total_cmp);
        // The widest gap between neighbours (the last to the first across the seam).
        let (mut gap, mut after) = (yaws[0] + TAU - yaws[yaws.len() - 1], 0);
        for i in 1..yaws.len() {
            if yaws[i] - yaws[i - 1] > gap {
                gap = yaws[i] - yaws[i - 1];
                after = i;
            }
        }
        let half = (TAU - gap) / 2.0 + margin;
        let yaw = (half < PI).then(|| (wrap_angle(yaws[after] + (TAU - gap) / 2.0), half));
        Self { pitch, yaw }
    }

    /// Whether `o` lies in the range (within a hair).
    pub fn contains(&self, o: Orientation) -> bool {
        let (c, o) = (self.clamp(o), o.normalized());
        (c.pitch - o.pitch).abs() < 1e-12 && wrap_angle(c.yaw - o.yaw).abs() < 1e-12
    }

    /// The orientation of the range nearest `o`: pitch clamped, and a yaw
    /// outside the arc moved to the arc's nearer end.
    pub fn clamp(&self, o: Orientation) -> Orientation {
        let o = o.normalized();
        let pitch = o.pitch.clamp(self.pitch.0, self.pitch.1);
        let yaw = match self.yaw {
            None => o.yaw,
            Some((center, half)) => {
                let off = wrap_angle(o.yaw - center);
                if off.abs() <= half {
                    o.yaw
                } else {
                    wrap_angle(center + half * off.signum())
                }
            }
        };
        Orientation { pitch, yaw }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn degrees(o: Orientation) -> (f64, f64) {
        (o.pitch.to_degrees(), o.yaw.to_degrees())
    }

    fn close(a: (f64, f64), b: (f64, f64)) -> bool {
        (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9
    }

    #[test]
    fn the_hull_of_a_front_a_side_and_a_top_widened_by_a_margin() {
        let views = [
            Orientation::from_degrees(0.0, 0.0),
            Orientation::from_degrees(0.0, 90.0),
            Orientation::from_degrees(90.0, 0.0),
        ];
        let range = OrientationRange::of_views(&views, 20f64.to_radians());
        // Pitch 0…90 widened to −20…90; yaw 0…90 (the top has no yaw) to −20…110.
        assert!(close(
            degrees(range.clamp(Orientation::from_degrees(-45.0, 45.0))),
            (-20.0, 45.0)
        ));
        assert!(close(
            degrees(range.clamp(Orientation::from_degrees(10.0, 150.0))),
            (10.0, 110.0)
        ));
        assert!(close(
            degrees(range.clamp(Orientation::from_degrees(10.0, -60.0))),
            (10.0, -20.0)
        ));
        // The back (yaw 180) is 70° past 110 and 160° past −20: the nearer end.
        assert!(close(
            degrees(range.clamp(Orientation::from_degrees(0.0, 180.0))),
            (0.0, 110.0)
        ));
        assert!(range.contains(Orientation::from_degrees(30.0, 100.0)));
        assert!(!range.contains(Orientation::from_degrees(30.0, 120.0)));
        // With the mirrored side (yaw −90) the arc is −110…110.
        let mirrored = [views.as_slice(), &[Orientation::from_degrees(0.0, -90.0)]].concat();
        let range = OrientationRange::of_views(&mirrored, 20f64.to_radians());
        assert!(close(
            degrees(range.clamp(Orientation::from_degrees(0.0, -150.0))),
            (0.0, -110.0)
        ));
    }

    #[test]
    fn the_yaw_arc_crosses_the_seam_and_a_wide_one_is_every_yaw() {
        // Views at 170 and −170: the arc is 20° wide around 180, not 340°.
        let views = [
            Orientation::from_degrees(0.0, 170.0),
            Orientation::from_degrees(0.0, -170.0),
        ];
        let range = OrientationRange::of_views(&views, 0.0);
        assert!(range.contains(Orientation::from_degrees(0.0, 180.0)));
        assert!(!range.contains(Orientation::from_degrees(0.0, 0.0)));
        assert!(close(
            degrees(range.clamp(Orientation::from_degrees(0.0, 150.0))),
            (0.0, 170.0)
        ));
        // Front, side and back span 180°: margins of 95° leave no gap, every yaw.
        let round = [0.0, 90.0, 180.0].map(|y| Orientation::from_degrees(0.0, y));
        assert_eq!(
            OrientationRange::of_views(&round, 95f64.to_radians()).yaw,
            None
        );
        assert!(
            OrientationRange::of_views(&round, 85f64.to_radians())
                .yaw
                .is_some()
        );
        // Explicit limits across the seam: 150 → 210 is the back.
        let back = OrientationRange::limits((0.0, 0.5), (150f64.to_radians(), 210f64.to_radians()));
        assert!(back.contains(Orientation::from_degrees(10.0, -160.0)));
        assert!(!back.contains(Orientation::from_degrees(10.0, 90.0)));
    }
}
