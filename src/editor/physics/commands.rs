//! Edits of the scene's physics drivers (`physics`), each a function of
//! the [`SceneDef`]: add a pendulum swinging a part, change one of its
//! numbers, its kind or its map, take it out. The scene's checks then
//! refuse what the file would refuse (a length of 0, an unknown part).

use crate::editor::edit_error::EditError;
use crate::scene::SceneDef;
use crate::scene::format::{
    PhysicsDef, PhysicsInputDef, PhysicsKind, PhysicsMap, PhysicsOutputDef, TurnAngle,
};
use crate::scene::part_turns::find_part;

/// A driver's number the panel tunes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DriverNumber {
    /// Its length, model units.
    Length,
    /// Gravity, model units per second².
    Gravity,
    /// A spring's frequency, Hz.
    Frequency,
    /// Damping ratio of the swing.
    AngleDamping,
    /// Damping ratio of a spring's length.
    LengthDamping,
    /// Rest angle, degrees.
    RestAngle,
    /// Output per unit read.
    Scale,
}

impl DriverNumber {
    /// Every number, in the panel's order.
    pub const ALL: [DriverNumber; 7] = [
        Self::Length,
        Self::Gravity,
        Self::Frequency,
        Self::AngleDamping,
        Self::LengthDamping,
        Self::RestAngle,
        Self::Scale,
    ];

    /// Its label in the panel.
    pub fn label(self) -> &'static str {
        match self {
            Self::Length => "length",
            Self::Gravity => "gravity",
            Self::Frequency => "frequency Hz",
            Self::AngleDamping => "damping",
            Self::LengthDamping => "length damping",
            Self::RestAngle => "rest angle °",
            Self::Scale => "scale",
        }
    }

    /// Its value in `def`.
    pub fn get(self, def: &PhysicsDef) -> f64 {
        match self {
            Self::Length => def.length,
            Self::Gravity => def.gravity,
            Self::Frequency => def.frequency,
            Self::AngleDamping => def.angle_damping,
            Self::LengthDamping => def.length_damping,
            Self::RestAngle => def.rest_angle,
            Self::Scale => def.scale,
        }
    }

    fn slot(self, def: &mut PhysicsDef) -> &mut f64 {
        match self {
            Self::Length => &mut def.length,
            Self::Gravity => &mut def.gravity,
            Self::Frequency => &mut def.frequency,
            Self::AngleDamping => &mut def.angle_damping,
            Self::LengthDamping => &mut def.length_damping,
            Self::RestAngle => &mut def.rest_angle,
            Self::Scale => &mut def.scale,
        }
    }
}

/// The driver called `name`, or a refusal naming it.
fn driver_mut<'a>(scene: &'a mut SceneDef, name: &str) -> Result<&'a mut PhysicsDef, EditError> {
    scene
        .physics
        .iter_mut()
        .find(|d| d.name == name)
        .ok_or_else(|| EditError::no_such("physics driver", name))
}

/// Adds a pendulum hung from `part`'s pivot that swings the part (its
/// roll), 0.4 units long, lightly damped, named after the part; returns
/// its name. Refused when a driver swings that part's roll already.
pub fn add_pendulum(scene: &mut SceneDef, part: &str) -> Result<String, EditError> {
    find_part(scene, part).map_err(EditError::Refused)?;
    let output = PhysicsOutputDef::Turn {
        part: part.to_string(),
        angle: TurnAngle::Roll,
    };
    if let Some(other) = scene.physics.iter().find(|d| d.output == output) {
        return Err(EditError::Refused(format!(
            "driver `{}` swings {part} already",
            other.name
        )));
    }
    let short = part.rsplit('/').next().unwrap_or(part);
    let name = (1..)
        .map(|n| {
            if n == 1 {
                format!("{short} swing")
            } else {
                format!("{short} swing {n}")
            }
        })
        .find(|n| scene.physics.iter().all(|d| d.name != *n))
        .unwrap_or_default();
    let input = PhysicsInputDef::Pivot(part.to_string());
    scene
        .physics
        .push(PhysicsDef::new(&name, input, output, 0.4));
    Ok(name)
}

/// Sets `number` of driver `name` to `value`.
pub fn set_number(
    scene: &mut SceneDef,
    name: &str,
    number: DriverNumber,
    value: f64,
) -> Result<(), EditError> {
    if !value.is_finite() {
        return Err(EditError::BadValue(format!(
            "{} is a number, not {value}",
            number.label()
        )));
    }
    *number.slot(driver_mut(scene, name)?) = value;
    Ok(())
}

/// Makes driver `name` a pendulum or a spring pendulum.
pub fn set_kind(scene: &mut SceneDef, name: &str, kind: PhysicsKind) -> Result<(), EditError> {
    driver_mut(scene, name)?.kind = kind;
    Ok(())
}

/// Sets how driver `name`'s swing is read.
pub fn set_map(scene: &mut SceneDef, name: &str, map: PhysicsMap) -> Result<(), EditError> {
    driver_mut(scene, name)?.map = map;
    Ok(())
}

/// Sets driver `name`'s angle limits (degrees from its rest), or none.
pub fn set_limits(
    scene: &mut SceneDef,
    name: &str,
    limits: Option<(f64, f64)>,
) -> Result<(), EditError> {
    driver_mut(scene, name)?.limits = limits;
    Ok(())
}

/// Takes driver `name` out.
pub fn remove_driver(scene: &mut SceneDef, name: &str) -> Result<(), EditError> {
    let before = scene.physics.len();
    scene.physics.retain(|d| d.name != name);
    if scene.physics.len() == before {
        return Err(EditError::no_such("physics driver", name));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::editor::document::Document;

    fn ponytail() -> SceneDef {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/assets/scenes/ponytail.scene.ron"
        );
        crate::scene::load_scene_file(std::path::Path::new(path))
            .unwrap()
            .def
    }

    #[test]
    fn a_pendulum_added_to_a_part_swings_its_roll_and_a_second_is_refused() {
        let mut scene = ponytail();
        scene.physics.clear();
        let name = add_pendulum(&mut scene, "Head/Ponytail").unwrap();
        assert_eq!(name, "Ponytail swing");
        let added = &scene.physics[0];
        assert_eq!(added.input, PhysicsInputDef::Pivot("Head/Ponytail".into()));
        assert!(crate::scene::validate::validate(&scene).is_ok());
        let again = add_pendulum(&mut scene, "Head/Ponytail").unwrap_err();
        assert!(
            again.to_string().contains("swings Head/Ponytail already"),
            "{again}"
        );
        let unknown = add_pendulum(&mut scene, "Tail").unwrap_err();
        assert!(
            unknown.to_string().contains("unknown part \"Tail\""),
            "{unknown}"
        );
    }

    #[test]
    fn tuning_is_undoable_and_a_bad_length_is_refused_by_the_checks() {
        let mut document = Document::new(ponytail(), None);
        let name = document.scene().physics[0].name.clone();
        document
            .apply(|s| set_number(s, &name, DriverNumber::Length, 0.7))
            .unwrap();
        document
            .apply(|s| set_kind(s, &name, PhysicsKind::SpringPendulum))
            .unwrap();
        assert_eq!(document.scene().physics[0].length, 0.7);
        let refused = document
            .apply(|s| set_number(s, &name, DriverNumber::Length, 0.0))
            .unwrap_err();
        assert!(
            refused
                .to_string()
                .contains("length 0 must be a number > 0"),
            "{refused}"
        );
        assert_eq!(
            document.scene().physics[0].length,
            0.7,
            "a refused edit changes nothing"
        );
        assert!(document.undo());
        assert_eq!(document.scene().physics[0].kind, PhysicsKind::Pendulum);
        assert!(document.undo());
        assert_eq!(document.scene().physics[0].length, 0.45);
        document.apply(|s| remove_driver(s, &name)).unwrap();
        assert!(document.scene().physics.is_empty());
        assert!(document.undo());
        assert_eq!(document.scene().physics.len(), 1);
    }
}
