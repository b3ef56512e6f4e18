//! Edits of the timeline's keyframes: key the current orientation (and light) at a
//! time, move a keyframe, delete it, set how it moves on to the next — on the
//! orientation's and light's tracks, the expression parameters' (keyed by
//! [`crate::editor::parameters::commands::key_parameter`]) and the part turns'
//! (keyed by [`crate::editor::part_turns::commands::key_part_turn`]).

use crate::editor::edit_error::EditError;
use crate::editor::part_turns::commands::{angle_keys, angle_keys_mut, angle_name};
use crate::editor::timeline::put_keyframe::{put_keyframe, put_value_keyframe};
use crate::math::orientation::Orientation;
use crate::scene::SceneDef;
use crate::scene::format::{KeyDef, TurnAngle, TurnKeysDef};

/// A keyed channel of the timeline.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Track {
    /// Pitch keys.
    Pitch,
    /// Yaw keys.
    Yaw,
    /// Roll keys.
    Roll,
    /// Light-direction keys.
    Light,
    /// The keys of the timeline's parameter track `i` (in the timeline's order).
    Parameter(usize),
    /// One angle's keys of the timeline's part turn `i` (in its order).
    Turn(usize, TurnAngle),
}

impl Track {
    /// The orientation's and light's tracks, top to bottom in the panel.
    pub const ALL: [Track; 4] = [Track::Pitch, Track::Yaw, Track::Roll, Track::Light];

    /// Every track of `scene`'s timeline, top to bottom in the panel: the
    /// orientation's and light's, the parameters', then each part's keyed
    /// angles.
    pub fn all(scene: &SceneDef) -> Vec<Track> {
        let parameters = (0..scene.timeline.parameters.len()).map(Track::Parameter);
        let turns = scene
            .timeline
            .turns
            .0
            .iter()
            .enumerate()
            .flat_map(|(i, (_, keys))| {
                crate::editor::part_turns::commands::TurnAngles::ANGLES
                    .into_iter()
                    .filter(|&a| !angle_keys(keys, a).is_empty())
                    .map(move |a| Track::Turn(i, a))
            });
        Self::ALL
            .into_iter()
            .chain(parameters)
            .chain(turns)
            .collect()
    }

    /// The track's name in the panel.
    pub fn label(self, scene: &SceneDef) -> String {
        match self {
            Track::Parameter(i) => scene
                .timeline
                .parameters
                .0
                .get(i)
                .map_or_else(String::new, |(name, _)| name.clone()),
            Track::Turn(i, angle) => scene
                .timeline
                .turns
                .0
                .get(i)
                .map_or_else(String::new, |(part, _)| {
                    format!("{part} {}", angle_name(angle))
                }),
            other => format!("{other:?}"),
        }
    }

    /// A parameter's or a part turn's track's keys.
    fn parameter_keys(self, scene: &SceneDef) -> Option<&Vec<KeyDef>> {
        match self {
            Track::Parameter(i) => scene.timeline.parameters.0.get(i).map(|(_, keys)| keys),
            Track::Turn(i, angle) => scene
                .timeline
                .turns
                .0
                .get(i)
                .map(|(_, keys)| angle_keys(keys, angle)),
            _ => None,
        }
    }

    /// The times of the track's keys.
    pub fn times(self, scene: &SceneDef) -> Vec<f64> {
        let t = &scene.timeline;
        match self {
            Track::Pitch => t.pitch.iter().map(|k| k.time).collect(),
            Track::Yaw => t.yaw.iter().map(|k| k.time).collect(),
            Track::Roll => t.roll.iter().map(|k| k.time).collect(),
            Track::Light => t.light.iter().map(|k| k.time).collect(),
            Track::Parameter(_) | Track::Turn(..) => self
                .parameter_keys(scene)
                .map(|keys| keys.iter().map(|k| k.time).collect())
                .unwrap_or_default(),
        }
    }

    /// How key `index` moves on to the next, if the track has that key.
    pub fn interpolation(
        self,
        scene: &SceneDef,
        index: usize,
    ) -> Option<crate::scene::format::Interpolation> {
        let t = &scene.timeline;
        match self {
            Track::Pitch => t.pitch.get(index).map(|k| k.interpolation),
            Track::Yaw => t.yaw.get(index).map(|k| k.interpolation),
            Track::Roll => t.roll.get(index).map(|k| k.interpolation),
            Track::Light => t.light.get(index).map(|k| k.interpolation),
            Track::Parameter(_) | Track::Turn(..) => self
                .parameter_keys(scene)
                .and_then(|keys| keys.get(index))
                .map(|k| k.interpolation),
        }
    }
}

/// Parameter track `i`'s keys, to change.
fn parameter_keys_mut(scene: &mut SceneDef, i: usize) -> Option<&mut Vec<KeyDef>> {
    scene.timeline.parameters.0.get_mut(i).map(|(_, keys)| keys)
}

/// One angle's keys of part turn track `i`, to change.
fn turn_keys_mut(scene: &mut SceneDef, i: usize, angle: TurnAngle) -> Option<&mut Vec<KeyDef>> {
    scene
        .timeline
        .turns
        .0
        .get_mut(i)
        .map(|(_, keys)| angle_keys_mut(keys, angle))
}

/// Sets the keys at `time` from the current orientation (degrees), roll
/// and light: pitch and yaw always, the roll (degrees) and the light when
/// set; a key already at that time takes the new value, else one is
/// inserted in time order.
pub fn keyframe_at(
    scene: &mut SceneDef,
    time: f64,
    orientation: Orientation,
    roll: Option<f64>,
    light: Option<(f64, f64, f64)>,
) -> Result<(), EditError> {
    use crate::scene::format::LightKeyDef;
    if !time.is_finite() || time < 0.0 {
        return Err(EditError::BadValue(format!("cannot key at time {time}")));
    }
    let o = orientation.normalized();
    let t = &mut scene.timeline;
    put_value_keyframe(&mut t.pitch, time, o.pitch.to_degrees());
    put_value_keyframe(&mut t.yaw, time, o.yaw.to_degrees());
    if let Some(roll) = roll {
        if !roll.is_finite() {
            return Err(EditError::BadValue(format!("cannot key a roll of {roll}")));
        }
        put_value_keyframe(&mut t.roll, time, roll);
    }
    if let Some(direction) = light {
        let light_key = LightKeyDef {
            time,
            direction,
            interpolation: Default::default(),
        };
        put_keyframe(
            &mut t.light,
            |k| k.time,
            light_key,
            |old, new| {
                new.interpolation = old.interpolation;
            },
        );
    }
    if t.duration < time {
        t.duration = time;
    }
    Ok(())
}

/// Moves key `index` of `track` to `time`, kept strictly between its neighbours.
pub fn move_keyframe(
    scene: &mut SceneDef,
    track: Track,
    index: usize,
    time: f64,
) -> Result<(), EditError> {
    let times = track.times(scene);
    if index >= times.len() {
        return Err(EditError::no_such("key", format!("{track:?} {index}")));
    }
    let gap = 1e-3;
    let lo = if index > 0 {
        times[index - 1] + gap
    } else {
        0.0
    };
    let hi = times.get(index + 1).map_or(f64::INFINITY, |t| t - gap);
    let time = time.clamp(lo, hi.max(lo));
    let t = &mut scene.timeline;
    match track {
        Track::Pitch => t.pitch[index].time = time,
        Track::Yaw => t.yaw[index].time = time,
        Track::Roll => t.roll[index].time = time,
        Track::Light => t.light[index].time = time,
        Track::Parameter(i) => {
            if let Some(keys) = parameter_keys_mut(scene, i) {
                keys[index].time = time;
            }
        }
        Track::Turn(i, angle) => {
            if let Some(keys) = turn_keys_mut(scene, i, angle) {
                keys[index].time = time;
            }
        }
    }
    Ok(())
}

/// Deletes key `index` of `track`.
pub fn delete_keyframe(scene: &mut SceneDef, track: Track, index: usize) -> Result<(), EditError> {
    if index >= track.times(scene).len() {
        return Err(EditError::no_such("key", format!("{track:?} {index}")));
    }
    let t = &mut scene.timeline;
    match track {
        Track::Pitch => drop(t.pitch.remove(index)),
        Track::Yaw => drop(t.yaw.remove(index)),
        Track::Roll => drop(t.roll.remove(index)),
        Track::Light => drop(t.light.remove(index)),
        Track::Parameter(i) => {
            if let Some(keys) = parameter_keys_mut(scene, i) {
                keys.remove(index);
            }
            // A track left without keys goes.
            scene
                .timeline
                .parameters
                .0
                .retain(|(_, keys)| !keys.is_empty());
        }
        Track::Turn(i, angle) => {
            if let Some(keys) = turn_keys_mut(scene, i, angle) {
                keys.remove(index);
            }
            // A part left with no keys (and nothing else set) goes.
            let empty = TurnKeysDef::default();
            scene.timeline.turns.0.retain(|(_, keys)| *keys != empty);
        }
    }
    Ok(())
}

/// Sets how key `index` of `track` moves on to the next key.
pub fn set_keyframe_interpolation(
    scene: &mut SceneDef,
    track: Track,
    index: usize,
    interpolation: crate::scene::format::Interpolation,
) -> Result<(), EditError> {
    let t = &mut scene.timeline;
    let slot = match track {
        Track::Pitch => t.pitch.get_mut(index).map(|k| &mut k.interpolation),
        Track::Yaw => t.yaw.get_mut(index).map(|k| &mut k.interpolation),
        Track::Roll => t.roll.get_mut(index).map(|k| &mut k.interpolation),
        Track::Light => t.light.get_mut(index).map(|k| &mut k.interpolation),
        Track::Parameter(i) => t
            .parameters
            .0
            .get_mut(i)
            .and_then(|(_, keys)| keys.get_mut(index))
            .map(|k| &mut k.interpolation),
        Track::Turn(i, angle) => t
            .turns
            .0
            .get_mut(i)
            .and_then(|(_, keys)| angle_keys_mut(keys, angle).get_mut(index))
            .map(|k| &mut k.interpolation),
    };
    *slot.ok_or_else(|| EditError::no_such("key", format!("{track:?} {index}")))? = interpolation;
    Ok(())
}

/// Sets the timeline's frames per second (finite, > 0).
pub fn set_fps(scene: &mut SceneDef, fps: f64) -> Result<(), EditError> {
    if !(fps.is_finite() && fps > 0.0) {
        return Err(EditError::BadValue(format!(
            "frames per second is a number > 0, not {fps}"
        )));
    }
    scene.timeline.fps = fps;
    Ok(())
}

/// Sets the timeline's duration in seconds (finite, ≥ 0).
pub fn set_duration(scene: &mut SceneDef, seconds: f64) -> Result<(), EditError> {
    if !(seconds.is_finite() && seconds >= 0.0) {
        return Err(EditError::BadValue(format!(
            "a duration is a number of seconds ≥ 0, not {seconds}"
        )));
    }
    scene.timeline.duration = seconds;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene() -> SceneDef {
        crate::editor::document::empty_scene()
    }

    #[test]
    fn keys_go_in_time_order_and_a_key_at_the_same_time_is_replaced() {
        let mut s = scene();
        keyframe_at(
            &mut s,
            2.0,
            Orientation::from_degrees(10.0, 30.0),
            None,
            None,
        )
        .unwrap();
        keyframe_at(
            &mut s,
            1.0,
            Orientation::from_degrees(0.0, -20.0),
            Some(12.0),
            Some((0.0, 1.0, 0.0)),
        )
        .unwrap();
        keyframe_at(
            &mut s,
            2.0,
            Orientation::from_degrees(15.0, 40.0),
            None,
            None,
        )
        .unwrap();
        assert_eq!(Track::Roll.times(&s), vec![1.0]);
        assert_eq!(s.timeline.roll[0].value, 12.0);
        assert_eq!(Track::Pitch.times(&s), vec![1.0, 2.0]);
        assert!((s.timeline.pitch[1].value - 15.0).abs() < 1e-9);
        assert!((s.timeline.yaw[0].value + 20.0).abs() < 1e-9);
        assert_eq!(Track::Light.times(&s), vec![1.0]);
        assert_eq!(
            s.timeline.duration, 2.0,
            "the timeline grows to the last key"
        );
        // Moving a key keeps it between its neighbours; the scene stays valid.
        move_keyframe(&mut s, Track::Pitch, 0, 5.0).unwrap();
        assert!(s.timeline.pitch[0].time < s.timeline.pitch[1].time);
        assert!(crate::editor::document::checked(&s, "t").is_ok());
        delete_keyframe(&mut s, Track::Yaw, 0).unwrap();
        assert_eq!(Track::Yaw.times(&s), vec![2.0]);
        assert!(delete_keyframe(&mut s, Track::Yaw, 3).is_err());
    }

    #[test]
    fn fps_and_duration_take_only_numbers_a_timeline_can_hold() {
        let mut s = scene();
        set_fps(&mut s, 30.0).unwrap();
        set_duration(&mut s, 4.5).unwrap();
        assert_eq!((s.timeline.fps, s.timeline.duration), (30.0, 4.5));
        assert!(set_fps(&mut s, 0.0).is_err() && set_fps(&mut s, f64::INFINITY).is_err());
        assert!(set_duration(&mut s, -1.0).is_err() && set_duration(&mut s, f64::NAN).is_err());
        assert_eq!((s.timeline.fps, s.timeline.duration), (30.0, 4.5));
    }
}
