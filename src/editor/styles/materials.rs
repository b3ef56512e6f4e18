//! Edits of the scene's materials: add one from the library, give it to
//! shapes, change its colour and its effect.

use crate::editor::edit_error::EditError;
use crate::editor::scene_lookup::{shape_mut, unique_name};
use crate::scene::SceneDef;
use crate::scene::format::{Effect, MaterialDef};

fn material_mut<'a>(scene: &'a mut SceneDef, name: &str) -> Result<&'a mut MaterialDef, EditError> {
    scene
        .materials
        .iter_mut()
        .find(|m| m.name == name)
        .ok_or_else(|| EditError::no_such("material", name))
}

/// Adds a copy of `preset` to the scene, renamed `NAME 2`, `NAME 3`, … when
/// its name is taken; returns the name it got.
pub fn add_material(scene: &mut SceneDef, preset: &MaterialDef) -> Result<String, EditError> {
    let name = unique_name(
        &preset.name,
        scene.materials.iter().map(|m| m.name.as_str()),
    );
    scene.materials.push(MaterialDef {
        name: name.clone(),
        ..preset.clone()
    });
    Ok(name)
}

/// Gives the shapes in `names` the material `material`.
pub fn assign_material(
    scene: &mut SceneDef,
    names: &[String],
    material: &str,
) -> Result<(), EditError> {
    material_mut(scene, material)?;
    for n in names {
        shape_mut(scene, n)?.material = material.to_string();
    }
    Ok(())
}

/// Sets `material`'s base colour (sRGB, 0–255); its alpha stays.
pub fn set_base_color(scene: &mut SceneDef, material: &str, rgb: [u8; 3]) -> Result<(), EditError> {
    let c = &mut material_mut(scene, material)?.base_color;
    (c.r, c.g, c.b) = (rgb[0], rgb[1], rgb[2]);
    Ok(())
}

/// Sets `material`'s effect.
pub fn set_effect(scene: &mut SceneDef, material: &str, effect: Effect) -> Result<(), EditError> {
    material_mut(scene, material)?.effect = effect;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::editor::document::empty_scene;

    #[test]
    fn a_library_material_is_added_under_a_free_name_and_edited_by_name() {
        let mut s = empty_scene();
        let clay = s.materials[0].clone();
        assert_eq!(add_material(&mut s, &clay).unwrap(), "clay 2");
        assert_eq!(add_material(&mut s, &clay).unwrap(), "clay 3");
        assert_eq!(s.materials.len(), 3);
        set_base_color(&mut s, "clay 2", [1, 2, 3]).unwrap();
        let c = s.materials[1].base_color;
        assert_eq!((c.r, c.g, c.b, c.a), (1, 2, 3, 255));
        assert_eq!(
            s.materials[0].base_color, clay.base_color,
            "only the named one changes"
        );
        set_effect(&mut s, "clay 3", Effect::Solid).unwrap();
        assert_eq!(s.materials[2].effect, Effect::Solid);
        assert!(
            set_base_color(&mut s, "wood", [0, 0, 0]).unwrap_err()
                == EditError::no_such("material", "wood")
        );
        assert!(assign_material(&mut s, &[], "wood").is_err());
        assert!(crate::editor::document::checked(&s, "t").is_ok());
    }
}
