//! A symmetric model's twins in the editor: the model's `mirror` switch,
//! and pairing or unpairing shapes by hand (the scene's `pairs`).

use crate::editor::edit_error::EditError;
use crate::editor::scene_lookup::shape_mut;
use crate::scene::SceneDef;
use crate::scene::mirror_pairs::Pairing;
use crate::scene::parts::resolve_paint_order;

/// Sets the scene's `mirror`.
pub fn set_mirror(scene: &mut SceneDef, on: bool) -> Result<(), EditError> {
    if scene.mirror == on {
        return Err(EditError::Refused(format!(
            "the model is already {}",
            if on { "symmetric" } else { "not symmetric" }
        )));
    }
    scene.mirror = on;
    Ok(())
}

/// The twin of shape `name` as the scene pairs it now, by name, by hand or
/// by geometry (itself when unpaired); `None` when the model is not
/// symmetric or there is no such shape.
pub fn twin_of(scene: &SceneDef, name: &str) -> Option<String> {
    let s = scene.shapes.iter().position(|x| x.name == name)?;
    let pairing = match crate::scene::validate::validate(scene) {
        Ok(parsed) => parsed.pairing,
        // A scene that does not check: its pairs by name alone.
        Err(_) => resolve_paint_order(scene).1,
    };
    let t = pairing?.twins.shape(s);
    scene.shapes.get(t).map(|x| x.name.clone())
}

/// What shape `name` is at the mirrored views of a symmetric scene paired
/// as `pairing`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MirrorRole {
    /// Shown as this twin's mirrored drawing; found by geometry or not.
    Twin { twin: String, by_geometry: bool },
    /// Its own mirror image.
    Own,
    /// Alone: kept on its side, turned as its own drawings say.
    Alone,
}

/// The role of shape `name` under `pairing`, if it is a shape.
pub fn mirror_role(scene: &SceneDef, pairing: &Pairing, name: &str) -> Option<MirrorRole> {
    let s = scene.shapes.iter().position(|x| x.name == name)?;
    let t = pairing.twins.shape(s);
    Some(if t != s {
        MirrorRole::Twin {
            twin: scene.shapes.get(t)?.name.clone(),
            by_geometry: pairing
                .by_geometry
                .iter()
                .any(|&(a, b)| (a, b) == (s, t) || (b, a) == (s, t)),
        }
    } else if pairing.twins.is_lone(s) {
        MirrorRole::Alone
    } else {
        MirrorRole::Own
    })
}

/// Drops the hand-given pairs that name any of `names`.
fn forget_pairs(scene: &mut SceneDef, names: &[&str]) {
    scene
        .pairs
        .retain(|(a, b)| !names.contains(&a.as_str()) && !names.contains(&b.as_str()));
}

/// Pairs shapes `a` and `b` as twins, undoing any pair either was in.
pub fn pair_shapes(scene: &mut SceneDef, a: &str, b: &str) -> Result<(), EditError> {
    if a == b {
        return Err(EditError::Refused(format!(
            "{a:?} cannot be its own twin; unpair it instead"
        )));
    }
    shape_mut(scene, a)?;
    shape_mut(scene, b)?;
    let olds: Vec<String> = [a, b].iter().filter_map(|n| twin_of(scene, n)).collect();
    let mut names: Vec<&str> = vec![a, b];
    names.extend(olds.iter().map(String::as_str));
    forget_pairs(scene, &names);
    // Their old twins are now their own mirrors, not re-paired by name.
    for old in &olds {
        if old != a && old != b {
            scene.pairs.push((old.clone(), old.clone()));
        }
    }
    scene.pairs.push((a.to_string(), b.to_string()));
    Ok(())
}

/// Makes shape `a` (and its twin) each its own mirror.
pub fn unpair_shape(scene: &mut SceneDef, a: &str) -> Result<(), EditError> {
    shape_mut(scene, a)?;
    let twin = twin_of(scene, a).unwrap_or_else(|| a.to_string());
    if twin == a {
        return Err(EditError::Refused(format!("{a:?} has no twin")));
    }
    forget_pairs(scene, &[a, twin.as_str()]);
    scene.pairs.push((a.to_string(), a.to_string()));
    scene.pairs.push((twin.clone(), twin));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::format::ShapeDef;
    use crate::scene::ordered_map::OrderedMap;

    fn scene() -> SceneDef {
        let mut def = crate::editor::document::empty_scene();
        def.mirror = true;
        for name in ["eye_L", "eye_R", "nose"] {
            def.shapes.push(ShapeDef {
                contours: OrderedMap(vec![(
                    def.views[0].name.clone(),
                    "M 0 0 L 1 0 L 0 1 Z".into(),
                )]),
                ..ShapeDef::new(name, def.materials[0].name.clone())
            });
        }
        def
    }

    #[test]
    fn shapes_pair_and_unpair_by_hand_over_their_names() {
        let mut def = scene();
        assert_eq!(twin_of(&def, "eye_L").as_deref(), Some("eye_R"), "by name");
        unpair_shape(&mut def, "eye_L").unwrap();
        assert_eq!(twin_of(&def, "eye_L").as_deref(), Some("eye_L"));
        assert_eq!(twin_of(&def, "eye_R").as_deref(), Some("eye_R"));
        assert!(unpair_shape(&mut def, "eye_L").is_err());
        pair_shapes(&mut def, "eye_L", "nose").unwrap();
        assert_eq!(twin_of(&def, "nose").as_deref(), Some("eye_L"));
        assert_eq!(twin_of(&def, "eye_R").as_deref(), Some("eye_R"));
        pair_shapes(&mut def, "eye_L", "eye_R").unwrap();
        assert_eq!(twin_of(&def, "eye_L").as_deref(), Some("eye_R"));
        assert_eq!(
            twin_of(&def, "nose").as_deref(),
            Some("nose"),
            "its old twin is its own"
        );
        assert!(crate::scene::validate_scene(def.clone(), "test").is_ok());
        set_mirror(&mut def, false).unwrap();
        assert_eq!(twin_of(&def, "eye_L"), None);
    }
}
