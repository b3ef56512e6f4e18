//! `--turn-part PART=PITCH,YAW[,ROLL]` (repeatable) on `render`, `pose`,
//! `export` and `view`: the part (a group path of the scene's `parts`)
//! turned by those degrees relative to its parent, over the scene's own
//! turn of it.

use super::error::CliError;
use crate::math::part_turn::turn_keeping_pivot;
use crate::scene::LoadedScene;
use crate::scene::part_turns::find_part;

/// Applies every `--turn-part` to the scene, or a usage error naming the
/// culprit.
pub fn apply_turn_parts(
    command: &str,
    loaded: &mut LoadedScene,
    specs: &[String],
) -> Result<(), CliError> {
    for spec in specs {
        let bad = |why: &str| {
            CliError::usage(
                command,
                format!(
                    "--turn-part {spec}: {why}; expected PART=PITCH,YAW[,ROLL] in degrees, e.g. Head=0,30"
                ),
            )
        };
        let (part, angles) = spec.rsplit_once('=').ok_or_else(|| bad("no '='"))?;
        let numbers: Vec<f64> = angles
            .split(',')
            .map(|a| a.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect::<Option<_>>()
            .ok_or_else(|| bad("the angles are not numbers"))?;
        let (pitch, yaw, roll) = match numbers[..] {
            [pitch, yaw] => (pitch, yaw, 0.0),
            [pitch, yaw, roll] => (pitch, yaw, roll),
            _ => return Err(bad("give two or three angles")),
        };
        let part = part.trim();
        find_part(&loaded.def, part)
            .map_err(|m| CliError::usage(command, format!("--turn-part: {m}")))?;
        turn_keeping_pivot(&mut loaded.def.turns, part, [pitch, yaw, roll]);
    }
    Ok(())
}
