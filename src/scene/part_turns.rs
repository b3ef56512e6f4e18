//! The scene's part turns (`turns`) by part index, in radians, checked.

use super::format::SceneDef;
use super::unknown_name::unknown_name;
use crate::math::DVec3;

/// One turn with its part resolved; angles in radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ResolvedTurn {
    /// Index of the part in the scene's `parts`.
    pub part: usize,
    /// Pitch offset, radians.
    pub pitch: f64,
    /// Yaw offset, radians.
    pub yaw: f64,
    /// Roll, radians.
    pub roll: f64,
    /// The pivot given, if any.
    pub pivot: Option<DVec3>,
}

/// The index of part `name` in `scene`, or a message naming it and the parts.
pub fn find_part(scene: &SceneDef, name: &str) -> Result<usize, String> {
    scene.parts.iter().position(|p| p == name).ok_or_else(|| {
        unknown_name(
            "part",
            "parts",
            name,
            scene.parts.iter().map(String::as_str),
        )
    })
}

/// Every turn of `scene` resolved, or (turn index, message) for each bad one.
pub fn resolve_turns(scene: &SceneDef) -> Result<Vec<ResolvedTurn>, Vec<(usize, String)>> {
    let mut turns = Vec::with_capacity(scene.turns.len());
    let mut problems = Vec::new();
    for (i, turn) in scene.turns.iter().enumerate() {
        let part = match find_part(scene, &turn.part) {
            Ok(p) => p,
            Err(m) => {
                problems.push((i, format!("turns[{i}]: {m}")));
                continue;
            }
        };
        let pivot = turn.pivot.map(|(x, y, z)| DVec3::new(x, y, z));
        let finite = [turn.pitch, turn.yaw, turn.roll]
            .iter()
            .all(|v| v.is_finite())
            && pivot.is_none_or(|p| p.is_finite());
        if !finite {
            problems.push((
                i,
                format!(
                    "turns[{i}]: part {:?} has an angle or pivot that is not a finite number",
                    turn.part
                ),
            ));
            continue;
        }
        if turns.iter().any(|t: &ResolvedTurn| t.part == part) {
            problems.push((
                i,
                format!("turns[{i}]: part {:?} is turned twice", turn.part),
            ));
            continue;
        }
        turns.push(ResolvedTurn {
            part,
            pitch: turn.pitch.to_radians(),
            yaw: turn.yaw.to_radians(),
            roll: turn.roll.to_radians(),
            pivot,
        });
    }
    if problems.is_empty() {
        Ok(turns)
    } else {
        Err(problems)
    }
}

/// The scene's `bindings` by index, or (binding index, message) for each bad one.
pub fn resolve_bindings(
    scene: &SceneDef,
) -> Result<Vec<crate::math::part_turn::TurnBinding>, Vec<(usize, String)>> {
    use crate::math::part_turn::{TurnBinding, TurnChannel};
    use crate::scene::format::TurnAngle;
    let mut bindings = Vec::with_capacity(scene.bindings.len());
    let mut problems = Vec::new();
    for (i, binding) in scene.bindings.iter().enumerate() {
        let parameter = scene
            .parameters
            .iter()
            .position(|p| p.name == binding.parameter);
        let part = find_part(scene, &binding.part);
        match (parameter, part) {
            (None, _) => {
                let known = scene.parameters.iter().map(|p| p.name.as_str());
                problems.push((
                    i,
                    format!(
                        "bindings[{i}]: {}",
                        unknown_name("parameter", "parameters", &binding.parameter, known)
                    ),
                ));
            }
            (_, Err(m)) => problems.push((i, format!("bindings[{i}]: {m}"))),
            (Some(_), Ok(_)) if !binding.scale.is_finite() => {
                problems.push((
                    i,
                    format!(
                        "bindings[{i}]: scale {} is not a finite number",
                        binding.scale
                    ),
                ));
            }
            (Some(parameter), Ok(part)) => bindings.push(TurnBinding {
                parameter,
                part,
                channel: match binding.angle {
                    TurnAngle::Pitch => TurnChannel::Pitch,
                    TurnAngle::Yaw => TurnChannel::Yaw,
                    TurnAngle::Roll => TurnChannel::Roll,
                },
                scale: binding.scale,
            }),
        }
    }
    if problems.is_empty() {
        Ok(bindings)
    } else {
        Err(problems)
    }
}

/// `turns` with a zero turn for every bound part not turned yet (so that
/// its pivot is found and a parameter can turn it).
pub fn with_bound_parts(
    mut turns: Vec<ResolvedTurn>,
    bindings: &[crate::math::part_turn::TurnBinding],
) -> Vec<ResolvedTurn> {
    for binding in bindings {
        if !turns.iter().any(|t| t.part == binding.part) {
            turns.push(ResolvedTurn {
                part: binding.part,
                pitch: 0.0,
                yaw: 0.0,
                roll: 0.0,
                pivot: None,
            });
        }
    }
    turns
}
