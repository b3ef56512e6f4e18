//! Showing an edited document without respawning the model, when the edit only
//! moved drawings or changed materials, the light, the timeline, the shading
//! settings, the views' paint orders, the groups and parts or the part turns
//! (written by [`crate::editor::part_turns::editing::update_turns_in_place`]):
//! the components are written in place, so the model systems resample and
//! rebuild only the shapes whose contours changed (instead of every shape and
//! the whole orientation space).

use crate::model::{SceneLight, SceneShading, SceneTimeline};
use crate::model::{ScenePaintOrder, SceneViewRules, ShadingMaterial, Shape, ShapeContour};
use crate::scene::LoadedScene;
use crate::scene::format::{MaterialDef, SceneDef, ViewDef};
use bevy::prelude::*;

/// Whether `new` differs from `old` only in what [`update_in_place`] writes:
/// contour paths, material colours and effects, light, timeline, shading
/// settings, paint orders, groups, parts, part turns and the twins given by
/// hand. Compared field by field, without copying either scene (a drag asks
/// once per pointer event).
pub fn updatable_in_place(old: &SceneDef, new: &SceneDef) -> bool {
    // Every field named, so that a new one cannot be forgotten here.
    let SceneDef {
        version,
        name,
        samples,
        views,
        materials,
        shapes,
        parts: _,
        mirror,
        pairs: _,
        range,
        parameters,
        turns: _,
        bindings,
        physics,
        overlaps: _,
        visibility: _,
        complementary: _,
        swap_placement,
        light: _,
        timeline: _,
        shading: _,
        tracking: _,
    } = new;
    let same_views = views.len() == old.views.len()
        && views.iter().zip(&old.views).all(|(view, was)| {
            let ViewDef {
                name,
                pitch,
                yaw,
                order: _,
                variant_orders,
            } = view;
            *name == was.name
                && *pitch == was.pitch
                && *yaw == was.yaw
                && *variant_orders == was.variant_orders
        });
    let same_materials = materials.len() == old.materials.len()
        && materials.iter().zip(&old.materials).all(|(material, was)| {
            let MaterialDef {
                name,
                base_color: _,
                effect: _,
            } = material;
            *name == was.name
        });
    let same_shapes = shapes.len() == old.shapes.len()
        && shapes
            .iter()
            .zip(&old.shapes)
            .all(|(shape, was)| shape.same_but_path_data_and_groups(was));
    *version == old.version
        && *name == old.name
        && *samples == old.samples
        && *swap_placement == old.swap_placement
        && *range == old.range
        && *parameters == old.parameters
        && *bindings == old.bindings
        && *physics == old.physics
        && *mirror == old.mirror
        && same_views
        && same_materials
        && same_shapes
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
    use crate::scene::format::Effect;

    #[test]
    fn drawings_materials_and_light_update_in_place_and_shapes_do_not() {
        let old = crate::editor::app::empty_scene();
        let mut new = old.clone();
        new.light.intensity = 2.0;
        new.materials[0].effect = Effect::Solid;
        assert!(updatable_in_place(&old, &new));
        let square =
            crate::math::contour_path::ContourPath::parse_svg("M 0 0 L 1 0 L 1 1 Z", true).unwrap();
        crate::editor::shapes::commands::add_shape(&mut new, "front", &square, None).unwrap();
        assert!(
            !updatable_in_place(&old, &new),
            "a new shape needs a respawn"
        );
        let mut moved = new.clone();
        let other =
            crate::math::contour_path::ContourPath::parse_svg("M 0 0 L 2 0 L 2 2 Z", true).unwrap();
        crate::editor::shapes::commands::set_contour(&mut moved, "shape", "front", &other).unwrap();
        assert!(updatable_in_place(&new, &moved));
        // A new paint order or a new group is written in place too.
        let mut grouped = moved.clone();
        crate::editor::shapes::order::group_shapes(&mut grouped, &["shape".into()], "Part")
            .unwrap();
        grouped.views[0].order = vec!["shape".into()];
        assert!(updatable_in_place(&moved, &grouped));
    }

    #[test]
    fn views_materials_and_shapes_that_change_otherwise_need_a_respawn() {
        let mut old = crate::editor::app::empty_scene();
        let square =
            crate::math::contour_path::ContourPath::parse_svg("M 0 0 L 1 0 L 1 1 Z", true).unwrap();
        crate::editor::shapes::commands::add_shape(&mut old, "front", &square, None).unwrap();
        assert!(updatable_in_place(&old, &old.clone()));
        let changes: [fn(&mut SceneDef); 5] = [
            |s| s.views[0].pitch = 10.0,
            |s| s.materials[0].name = "wood".into(),
            |s| s.shapes[0].filled = false,
            |s| s.shapes[0].contours.0[0].0 = "side".into(),
            |s| s.samples = 100,
        ];
        for (k, change) in changes.iter().enumerate() {
            let mut new = old.clone();
            change(&mut new);
            assert!(!updatable_in_place(&old, &new), "change {k}");
        }
    }
}
