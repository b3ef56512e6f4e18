//! Edits of the part turns: a part's pitch, yaw and roll and its pivot
//! (the scene's `turns`), and keys of its turn at a time (the timeline's
//! `turns`); which part a shape lies in, and the part around a part.
//!
//! A part left with no angle and no pivot is taken out of `turns`, so a
//! reset leaves the file as if it had never been turned.

use crate::editor::edit_error::EditError;
use crate::math::DVec3;
use crate::scene::SceneDef;
use crate::scene::format::{KeyDef, MAX_TURN_LAG, PartTurnDef, TurnAngle, TurnKeysDef};
use crate::scene::group_paths::group_path;
use crate::scene::part_turns::find_part;

/// A part's turn relative to its parent, in degrees.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TurnAngles {
    /// Pitch offset.
    pub pitch: f64,
    /// Yaw offset.
    pub yaw: f64,
    /// Roll about the pivot, counter-clockwise on screen.
    pub roll: f64,
}

impl TurnAngles {
    /// The three angles, pitch, yaw and roll.
    pub const ANGLES: [TurnAngle; 3] = [TurnAngle::Pitch, TurnAngle::Yaw, TurnAngle::Roll];

    /// One of the angles.
    pub fn get(self, angle: TurnAngle) -> f64 {
        match angle {
            TurnAngle::Pitch => self.pitch,
            TurnAngle::Yaw => self.yaw,
            TurnAngle::Roll => self.roll,
        }
    }

    /// The angles with `angle` set to `value`.
    pub fn with(mut self, angle: TurnAngle, value: f64) -> Self {
        match angle {
            TurnAngle::Pitch => self.pitch = value,
            TurnAngle::Yaw => self.yaw = value,
            TurnAngle::Roll => self.roll = value,
        }
        self
    }

    fn finite(self) -> Result<Self, EditError> {
        if Self::ANGLES.iter().all(|&a| self.get(a).is_finite()) {
            Ok(self)
        } else {
            Err(EditError::BadValue(format!(
                "a turn's angles are numbers, not {self:?}"
            )))
        }
    }
}

/// An angle's name, lower case, as the panels write it.
pub fn angle_name(angle: TurnAngle) -> &'static str {
    match angle {
        TurnAngle::Pitch => "pitch",
        TurnAngle::Yaw => "yaw",
        TurnAngle::Roll => "roll",
    }
}

/// Refuses a part that `scene` does not list (saying which it has).
pub fn require_part(scene: &SceneDef, part: &str) -> Result<usize, EditError> {
    find_part(scene, part).map_err(EditError::Refused)
}

/// Refuses a turn of `part` to `angles` that `scene` could not hold.
pub fn check_turn(scene: &SceneDef, part: &str, angles: TurnAngles) -> Result<(), EditError> {
    require_part(scene, part)?;
    angles.finite().map(|_| ())
}

/// The turn `scene` gives `part` (zero when it has none).
pub fn part_turn(scene: &SceneDef, part: &str) -> TurnAngles {
    scene
        .turns
        .iter()
        .find(|t| t.part == part)
        .map_or_else(TurnAngles::default, |t| TurnAngles {
            pitch: t.pitch,
            yaw: t.yaw,
            roll: t.roll,
        })
}

/// The pivot `scene` gives `part`, if any (else the model's default).
pub fn part_pivot(scene: &SceneDef, part: &str) -> Option<DVec3> {
    scene
        .turns
        .iter()
        .find(|t| t.part == part)
        .and_then(|t| t.pivot)
        .map(|(x, y, z)| DVec3::new(x, y, z))
}

/// Changes `part`'s entry in `turns` (made when it has none, taken out
/// when `change` leaves it without angles or pivot).
fn change_turn(
    scene: &mut SceneDef,
    part: &str,
    change: impl FnOnce(&mut PartTurnDef),
) -> Result<(), EditError> {
    require_part(scene, part)?;
    let i = match scene.turns.iter().position(|t| t.part == part) {
        Some(i) => i,
        None => {
            scene.turns.push(PartTurnDef {
                part: part.to_string(),
                ..Default::default()
            });
            scene.turns.len() - 1
        }
    };
    change(&mut scene.turns[i]);
    let t = &scene.turns[i];
    if t.pitch == 0.0 && t.yaw == 0.0 && t.roll == 0.0 && t.pivot.is_none() {
        scene.turns.remove(i);
    }
    Ok(())
}

/// Turns `part` to `angles` relative to its parent, keeping its pivot.
pub fn set_part_turn(
    scene: &mut SceneDef,
    part: &str,
    angles: TurnAngles,
) -> Result<(), EditError> {
    let a = angles.finite()?;
    change_turn(scene, part, |t| {
        (t.pitch, t.yaw, t.roll) = (a.pitch, a.yaw, a.roll)
    })
}

/// Gives `part` the pivot `pivot` (model space), or with `None` the
/// model's default one, keeping its angles.
pub fn set_part_pivot(
    scene: &mut SceneDef,
    part: &str,
    pivot: Option<DVec3>,
) -> Result<(), EditError> {
    if let Some(p) = pivot.filter(|p| !p.is_finite()) {
        return Err(EditError::BadValue(format!(
            "a pivot is three numbers, not {p}"
        )));
    }
    change_turn(scene, part, |t| t.pivot = pivot.map(|p| (p.x, p.y, p.z)))
}

/// Makes `part` trail its parent's turn by `lag` seconds on the timeline
/// (its follow-through, 0 to [`MAX_TURN_LAG`]; 0: none). A part whose lag
/// goes to 0 and that has no keys leaves `timeline.turns`.
pub fn set_part_lag(scene: &mut SceneDef, part: &str, lag: f64) -> Result<(), EditError> {
    require_part(scene, part)?;
    if !(lag.is_finite() && (0.0..=MAX_TURN_LAG).contains(&lag)) {
        return Err(EditError::BadValue(format!(
            "a lag is 0 to {MAX_TURN_LAG} seconds, not {lag}"
        )));
    }
    let tracks = &mut scene.timeline.turns.0;
    match tracks.iter().position(|(p, _)| p == part) {
        Some(i) => {
            let keys = &mut tracks[i].1;
            keys.lag = lag;
            if lag == 0.0 && keys.pitch.is_empty() && keys.yaw.is_empty() && keys.roll.is_empty() {
                tracks.remove(i);
            }
        }
        None if lag > 0.0 => tracks.push((
            part.to_string(),
            TurnKeysDef {
                lag,
                ..Default::default()
            },
        )),
        None => {}
    }
    Ok(())
}

/// `part`'s follow-through lag on the timeline, seconds (0: none).
pub fn part_lag(scene: &SceneDef, part: &str) -> f64 {
    scene.timeline.turns.get(part).map_or(0.0, |k| k.lag)
}

/// Whether the timeline keys any angle of `part`'s turn.
pub fn is_turn_keyed(scene: &SceneDef, part: &str) -> bool {
    scene
        .timeline
        .turns
        .get(part)
        .is_some_and(|k| !(k.pitch.is_empty() && k.yaw.is_empty() && k.roll.is_empty()))
}

/// The keys of one angle of a part's turn.
pub fn angle_keys(keys: &TurnKeysDef, angle: TurnAngle) -> &Vec<KeyDef> {
    match angle {
        TurnAngle::Pitch => &keys.pitch,
        TurnAngle::Yaw => &keys.yaw,
        TurnAngle::Roll => &keys.roll,
    }
}

/// [`angle_keys`], to change.
pub fn angle_keys_mut(keys: &mut TurnKeysDef, angle: TurnAngle) -> &mut Vec<KeyDef> {
    match angle {
        TurnAngle::Pitch => &mut keys.pitch,
        TurnAngle::Yaw => &mut keys.yaw,
        TurnAngle::Roll => &mut keys.roll,
    }
}

/// Keys `part`'s pitch, yaw and roll to `angles` at `time`: a key already
/// at that time takes the value (keeping how it moves on), else one is
/// inserted in time order; the timeline grows to the key.
pub fn key_part_turn(
    scene: &mut SceneDef,
    part: &str,
    time: f64,
    angles: TurnAngles,
) -> Result<(), EditError> {
    if !time.is_finite() || time < 0.0 {
        return Err(EditError::BadValue(format!("cannot key at time {time}")));
    }
    let angles = angles.finite()?;
    require_part(scene, part)?;
    let tracks = &mut scene.timeline.turns;
    if tracks.get(part).is_none() {
        tracks.0.push((part.to_string(), TurnKeysDef::default()));
    }
    let Some((_, keys)) = tracks.0.iter_mut().find(|(n, _)| n == part) else {
        return Err(EditError::no_such("turn track", part));
    };
    for angle in TurnAngles::ANGLES {
        crate::editor::timeline::put_keyframe::put_value_keyframe(
            angle_keys_mut(keys, angle),
            time,
            angles.get(angle),
        );
    }
    if scene.timeline.duration < time {
        scene.timeline.duration = time;
    }
    Ok(())
}

/// The innermost part `shape` lies in (a listed group on its path), if any.
pub fn innermost_part(scene: &SceneDef, shape: &str) -> Option<String> {
    let groups = &scene.shapes.iter().find(|s| s.name == shape)?.groups;
    (1..=groups.len())
        .rev()
        .map(|depth| group_path(groups, depth))
        .find(|path| scene.parts.contains(path))
}

/// The part around `part` (the innermost listed prefix of its path), if any.
pub fn parent_part<'a>(scene: &'a SceneDef, part: &str) -> Option<&'a str> {
    let segments: Vec<&str> = part.split('/').collect();
    (1..segments.len())
        .rev()
        .map(|depth| segments[..depth].join("/"))
        .find_map(|path| scene.parts.iter().find(|p| **p == path))
        .map(String::as_str)
}

/// Whether `inner` is `outer` or lies inside it.
pub fn part_within(scene: &SceneDef, inner: &str, outer: &str) -> bool {
    let mut at = Some(inner);
    for _ in 0..=scene.parts.len() {
        match at {
            Some(p) if p == outer => return true,
            Some(p) => at = parent_part(scene, p),
            None => return false,
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    fn character() -> SceneDef {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/assets/scenes/character.scene.ron"
        );
        crate::scene::load_scene_file(std::path::Path::new(path))
            .unwrap()
            .def
    }

    #[test]
    fn a_turn_set_back_to_zero_leaves_turns_as_they_were() {
        let mut s = character();
        let before = s.turns.clone();
        let a = TurnAngles {
            pitch: 5.0,
            yaw: -20.0,
            roll: 0.0,
        };
        set_part_turn(&mut s, "Head", a).unwrap();
        assert_eq!(part_turn(&s, "Head"), a);
        set_part_pivot(&mut s, "Head", Some(DVec3::new(0.0, 0.3, 0.1))).unwrap();
        set_part_turn(&mut s, "Head", TurnAngles::default()).unwrap();
        assert_eq!(part_pivot(&s, "Head"), Some(DVec3::new(0.0, 0.3, 0.1)));
        set_part_pivot(&mut s, "Head", None).unwrap();
        assert_eq!(s.turns, before);
        assert!(set_part_turn(&mut s, "Tail", a).is_err());
        assert!(set_part_pivot(&mut s, "Head", Some(DVec3::NAN)).is_err());
    }

    #[test]
    fn shapes_find_their_innermost_part_and_parts_their_parents() {
        let s = character();
        assert_eq!(
            innermost_part(&s, "Head/Eyes/eye_L").as_deref(),
            Some("Head/Eyes")
        );
        assert_eq!(innermost_part(&s, "Head/nose").as_deref(), Some("Head"));
        assert_eq!(parent_part(&s, "Head/Eyes"), Some("Head"));
        assert_eq!(parent_part(&s, "Head"), None);
        assert!(part_within(&s, "Head/Eyes", "Head") && !part_within(&s, "Head", "Head/Eyes"));
    }

    #[test]
    fn a_key_at_the_same_time_takes_the_new_angles() {
        let mut s = character();
        let a = TurnAngles {
            pitch: 1.0,
            yaw: 2.0,
            roll: 3.0,
        };
        key_part_turn(&mut s, "ArmLeft", 1.5, a).unwrap();
        key_part_turn(&mut s, "ArmLeft", 1.5, a.with(TurnAngle::Roll, -4.0)).unwrap();
        let keys = s.timeline.turns.get("ArmLeft").unwrap();
        assert_eq!(keys.roll.len(), 1);
        assert_eq!((keys.pitch[0].value, keys.roll[0].value), (1.0, -4.0));
        assert!(is_turn_keyed(&s, "ArmLeft") && !is_turn_keyed(&s, "ArmRight"));
        assert!(key_part_turn(&mut s, "ArmLeft", -1.0, a).is_err());
    }
}
