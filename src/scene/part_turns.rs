//! The scene's part turns (`turns`) by part index, in radians, checked:
//! the one place a [`PartTurnDef`] becomes a [`SceneTurn`].

use super::format::{PartTurnDef, SceneDef};
use super::unknown_name::unknown_name;
use crate::math::DVec3;
use crate::math::part_turn::{SceneTurn, TurnBinding, TurnChannel, TurnEntry};

impl PartTurnDef {
    /// The turn of part `part` (its index), radians, the pivot as given.
    pub fn to_turn(&self, part: usize) -> SceneTurn {
        let angles = [self.pitch, self.yaw, self.roll].map(f64::to_radians);
        SceneTurn::new(
            part,
            angles,
            self.pivot.map(|(x, y, z)| DVec3::new(x, y, z)),
        )
    }

    /// Whether its angles and pivot are finite numbers.
    pub fn is_finite(&self) -> bool {
        [self.pitch, self.yaw, self.roll]
            .iter()
            .all(|v| v.is_finite())
            && self
                .pivot
                .is_none_or(|(x, y, z)| DVec3::new(x, y, z).is_finite())
    }
}

impl TurnEntry for PartTurnDef {
    type Part = str;

    fn part(&self) -> &str {
        &self.part
    }

    fn unturned(part: &str) -> Self {
        Self {
            part: part.to_string(),
            ..Self::default()
        }
    }

    fn set_angles(&mut self, [pitch, yaw, roll]: [f64; 3]) {
        (self.pitch, self.yaw, self.roll) = (pitch, yaw, roll);
    }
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
pub fn resolve_turns(scene: &SceneDef) -> Result<Vec<SceneTurn>, Vec<(usize, String)>> {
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
        if !turn.is_finite() {
            problems.push((
                i,
                format!(
                    "turns[{i}]: part {:?} has an angle or pivot that is not a finite number",
                    turn.part
                ),
            ));
            continue;
        }
        if turns.iter().any(|t: &SceneTurn| t.part == part) {
            problems.push((
                i,
                format!("turns[{i}]: part {:?} is turned twice", turn.part),
            ));
            continue;
        }
        turns.push(turn.to_turn(part));
    }
    if problems.is_empty() {
        Ok(turns)
    } else {
        Err(problems)
    }
}

/// The scene's `bindings` by index, or (binding index, message) for each bad one.
pub fn resolve_bindings(scene: &SceneDef) -> Result<Vec<TurnBinding>, Vec<(usize, String)>> {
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
pub fn with_bound_parts(mut turns: Vec<SceneTurn>, bindings: &[TurnBinding]) -> Vec<SceneTurn> {
    for binding in bindings {
        if !turns.iter().any(|t| t.part == binding.part) {
            turns.push(SceneTurn::unturned(binding.part));
        }
    }
    turns
}
