//! Showing an edited document without respawning the model, when the edit
//! only moved drawings or changed materials, the light, the timeline, the
//! shading settings, the views' paint orders or the groups and parts: the
//! components are written in place, so the model
//! systems resample and rebuild only the shapes whose contours changed
//! (instead of every shape and the whole orientation space).

use crate::model::{SceneLight, SceneShading, SceneTimeline};
use crate::model::{ScenePaintOrder, SceneViewRules, ShadingMaterial, Shape, ShapeContour};
use crate::scene::LoadedScene;
use crate::scene::format::{Effect, SceneDef};
use bevy::prelude::*;

/// Whether `new` differs from `old` only in what [`update_in_place`]
/// writes: contour paths, material colours and effects, light, timeline,
/// shading settings, paint orders, groups and parts.
pub fn updatable_in_place(old: &SceneDef, new: &SceneDef) -> bool {
    let blank = |scene: &SceneDef| {
        let mut s = scene.clone();
        for shape in &mut s.shapes {
            for (_, data) in &mut shape.contours.0 {
                data.clear();
            }
        }
        for m in &mut s.materials {
            m.base_color = crate::scene::color::Color::BLACK;
            m.effect = Effect::Solid;
        }
        s.light = Default::default();
        s.timeline = Default::default();
        s.shading = Default::default();
        s.parts.clear();
        s.overlaps.clear();
        s.visibility.clear();
        s.complementary.clear();
        for view in &mut s.views {
            view.order.clear();
        }
        for shape in &mut s.shapes {
            shape.groups.clear();
        }
        s
    };
    blank(old) == blank(new)
}

/// The model's parts the in-place update writes.
pub type RootParts<'a> = (
    &'a mut SceneLight,
    &'a mut SceneTimeline,
    &'a mut SceneShading,
    &'a mut ScenePaintOrder,
    &'a mut SceneViewRules,
    &'a Children,
);

/// Writes `scene` into the model under `root` (spawned from a scene that
/// [`updatable_in_place`] says matches); only what differs is written, so
/// only that is marked changed.
pub fn update_in_place(
    scene: &LoadedScene,
    root: Entity,
    roots: &mut Query<RootParts>,
    shapes: &Query<(&Shape, &Children)>,
    contours: &mut Query<&mut ShapeContour>,
    materials: &mut Query<&mut ShadingMaterial>,
) {
    let Ok((mut light, mut timeline, mut shading, mut paint, mut rules, children)) =
        roots.get_mut(root)
    else {
        return;
    };
    if paint.0 != scene.parsed.paint {
        paint.0 = scene.parsed.paint.clone();
    }
    if rules.0 != scene.parsed.rules {
        rules.0 = scene.parsed.rules.clone();
    }
    let def = &scene.def;
    if light.0 != def.light {
        light.0 = def.light.clone();
    }
    if timeline.0 != def.timeline {
        timeline.0 = def.timeline.clone();
    }
    if shading.0 != def.shading {
        shading.0 = def.shading.clone();
    }
    let mut material_index = 0;
    for &child in children {
        if let Ok(mut m) = materials.get_mut(child) {
            if let Some(d) = def.materials.get(material_index)
                && (m.base_color != d.base_color || m.effect != d.effect)
            {
                m.base_color = d.base_color;
                m.effect = d.effect.clone();
            }
            material_index += 1;
        }
        let Ok((shape, parts)) = shapes.get(child) else {
            continue;
        };
        let Some(parsed) = scene.parsed.shapes.get(shape.index) else {
            continue;
        };
        for &part in parts {
            if let Ok(mut contour) = contours.get_mut(part)
                && let Some(Some(new)) = parsed.contours.get(contour.view)
                && contour.path != new.path
            {
                contour.path = new.path.clone();
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drawings_materials_and_light_update_in_place_and_shapes_do_not() {
        let old = super::super::app::empty_scene();
        let mut new = old.clone();
        new.light.intensity = 2.0;
        new.materials[0].effect = Effect::Solid;
        assert!(updatable_in_place(&old, &new));
        let square =
            crate::math::contour_path::ContourPath::parse_svg("M 0 0 L 1 0 L 1 1 Z", true).unwrap();
        super::super::commands::add_shape(&mut new, "front", &square, None).unwrap();
        assert!(
            !updatable_in_place(&old, &new),
            "a new shape needs a respawn"
        );
        let mut moved = new.clone();
        let other =
            crate::math::contour_path::ContourPath::parse_svg("M 0 0 L 2 0 L 2 2 Z", true).unwrap();
        super::super::commands::set_contour(&mut moved, "shape", "front", &other).unwrap();
        assert!(updatable_in_place(&new, &moved));
        // A new paint order or a new group is written in place too.
        let mut grouped = moved.clone();
        super::super::commands::group_shapes(&mut grouped, &["shape".into()], "Part").unwrap();
        grouped.views[0].order = vec!["shape".into()];
        assert!(updatable_in_place(&moved, &grouped));
    }
}
