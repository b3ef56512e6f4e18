//! A scene's orientation range ([`crate::math::orientation_range`]) from its
//! `range` field.

use super::format::{RangeDef, SceneDef};
use crate::math::orientation::Orientation;
use crate::math::orientation_range::OrientationRange;

/// Where `scene`'s model may be turned: its drawn views (with their mirrors
/// when `mirror` is set) widened by the margin, every orientation, or the
/// limits given.
pub fn orientation_range(scene: &SceneDef) -> OrientationRange {
    match &scene.range {
        RangeDef::Everywhere => OrientationRange::EVERYWHERE,
        RangeDef::Limits { pitch, yaw } => OrientationRange::limits(
            (pitch.0.to_radians(), pitch.1.to_radians()),
            (yaw.0.to_radians(), yaw.1.to_radians()),
        ),
        RangeDef::Drawn { margin } => {
            let mut views: Vec<Orientation> = scene
                .views
                .iter()
                .map(|v| Orientation::from_degrees(v.pitch, v.yaw))
                .collect();
            if scene.mirror {
                let mirrors: Vec<Orientation> = views
                    .iter()
                    .map(|v| Orientation { yaw: -v.yaw, ..*v })
                    .collect();
                views.extend(mirrors);
            }
            OrientationRange::of_views(&views, margin.to_radians())
        }
    }
}

/// The range as a user reads it: "pitch −20…90°, yaw −110…110°".
pub fn describe_range(range: &OrientationRange) -> String {
    let pitch = format!(
        "pitch {:.0}…{:.0}°",
        range.pitch.0.to_degrees(),
        range.pitch.1.to_degrees()
    );
    match range.yaw {
        None => format!("{pitch}, every yaw"),
        Some((center, half)) => format!(
            "{pitch}, yaw {:.0}…{:.0}°",
            (center - half).to_degrees(),
            (center + half).to_degrees()
        ),
    }
}
