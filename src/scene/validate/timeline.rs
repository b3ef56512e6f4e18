//! The scene's timeline checked: fps and duration, keys in time order,
//! finite values, light directions with a length, pitch keys within ±90°
//! and without a yaw path.

use super::*;
use crate::scene::format::TimelineDef;

/// The timeline: fps and duration, keys in time order, finite values,
/// pitch keys within ±90° and without a yaw path.
pub(super) fn validate_timeline(scene: &SceneDef, problems: &mut Problems) {
    let timeline = &scene.timeline;
    if not_finite(timeline.fps).is_some() || timeline.fps <= 0.0 {
        problems.report(
            vec![Field("timeline"), Field("fps")],
            format!(
                "timeline fps must be a positive number, got {}",
                timeline.fps
            ),
        );
    }
    if not_finite(timeline.duration).is_some() || timeline.duration < 0.0 {
        problems.report(
            vec![Field("timeline"), Field("duration")],
            format!(
                "timeline duration must be a number ≥ 0, got {}",
                timeline.duration
            ),
        );
    }
    check_key_times(
        problems,
        "pitch",
        timeline.pitch.iter().map(|k| k.time).collect(),
    );
    check_key_times(
        problems,
        "yaw",
        timeline.yaw.iter().map(|k| k.time).collect(),
    );
    check_key_times(
        problems,
        "roll",
        timeline.roll.iter().map(|k| k.time).collect(),
    );
    check_key_times(
        problems,
        "light",
        timeline.light.iter().map(|k| k.time).collect(),
    );
    check_light_directions(timeline, problems);
    check_angle_keys(timeline, problems);
}

/// `track`'s key `times`: finite, each after the one before.
fn check_key_times(problems: &mut Problems, track: &'static str, times: Vec<f64>) {
    for (k, &time) in times.iter().enumerate() {
        let here = vec![Field("timeline"), Field(track), Index(k), Field("time")];
        if let Some(problem) = not_finite(time) {
            problems.report(here, format!("{track} key {k}: time is {problem}"));
        } else if k > 0 && time <= times[k - 1] {
            problems.report(
                here,
                format!(
                    "{track} key {k}: time {time} is not after the previous key's {}",
                    times[k - 1]
                ),
            );
        }
    }
}

/// The light keys' directions: finite, with a length.
fn check_light_directions(timeline: &TimelineDef, problems: &mut Problems) {
    for (k, key) in timeline.light.iter().enumerate() {
        let (x, y, z) = key.direction;
        let here = vec![
            Field("timeline"),
            Field("light"),
            Index(k),
            Field("direction"),
        ];
        if [x, y, z].iter().any(|v| !v.is_finite()) {
            problems.report(
                here,
                format!("light key {k}: direction ({x}, {y}, {z}) is not finite"),
            );
        } else if x == 0.0 && y == 0.0 && z == 0.0 {
            problems.report(
                here,
                format!("light key {k}: direction (0, 0, 0) has no length"),
            );
        }
    }
}

/// The pitch, yaw and roll keys: a `path` on yaw keys only, finite values,
/// pitch within ±90°.
fn check_angle_keys(timeline: &TimelineDef, problems: &mut Problems) {
    for (track, keys) in [
        ("pitch", &timeline.pitch),
        ("yaw", &timeline.yaw),
        ("roll", &timeline.roll),
    ] {
        for (k, key) in keys.iter().enumerate() {
            let here = |field| vec![Field("timeline"), Field(track), Index(k), Field(field)];
            if track != "yaw" && !key.path.is_shortest() {
                problems.report(
                    here("path"),
                    format!("{track} key {k}: `path` is for yaw keys only"),
                );
            }
            if let Some(problem) = not_finite(key.value) {
                problems.report(
                    here("value"),
                    format!("{track} key {k}: value is {problem}"),
                );
            } else if track == "pitch" && !(-90.0..=90.0).contains(&key.value) {
                problems.report(
                    here("value"),
                    format!("pitch key {k}: pitch {} is outside [-90, 90]", key.value),
                );
            }
        }
    }
}
