//! What the shading passes read besides the shapes: the materials, the
//! scene roots (orientation, light, shading settings) and the scene time,
//! copied only when they differ from what the render world holds.

use crate::math::orientation::Orientation;
use crate::model::{ModelOrientation, SceneLight, SceneShading, ShadingMaterial};
use crate::scene::color::Color as SceneColor;
use crate::scene::format::{Effect, LightDef, ShadingDef};
use crate::view::SceneTime;
use bevy::ecs::entity::EntityHashMap;
use bevy::prelude::*;
use bevy::render::Extract;

/// A material as the render world holds it.
#[derive(Clone, Debug, PartialEq)]
pub struct ExtractedMaterial {
    /// Base colour.
    pub base: SceneColor,
    /// The effect and its parameters.
    pub effect: Effect,
    /// The scene root it belongs to.
    pub root: Entity,
}

/// Every material, keyed by main-world entity.
#[derive(Resource, Default)]
pub struct ExtractedMaterials {
    /// The materials.
    pub materials: EntityHashMap<ExtractedMaterial>,
    /// Something changed since the spheres were last drawn.
    pub changed: bool,
}

/// What the shading passes need of a scene root.
#[derive(Clone, Debug, PartialEq)]
pub struct ExtractedRoot {
    /// The model's orientation.
    pub orientation: Orientation,
    /// Its light.
    pub light: LightDef,
    /// Its shading settings.
    pub shading: ShadingDef,
}

/// Every scene root, keyed by main-world entity.
#[derive(Resource, Default)]
pub struct ExtractedRoots {
    /// The roots.
    pub roots: EntityHashMap<ExtractedRoot>,
    /// Something changed since the spheres were last drawn.
    pub changed: bool,
}

/// The scene time (seconds) and whether it changed.
#[derive(Resource, Default)]
pub struct ExtractedTime {
    /// Seconds.
    pub seconds: f64,
    /// Changed since the spheres were last drawn.
    pub changed: bool,
}

/// Copies materials, roots and the scene time when they differ from what
/// the render world holds (a comparison of a few dozen bytes each).
pub fn extract_shading_inputs(
    mut materials: ResMut<ExtractedMaterials>,
    mut roots: ResMut<ExtractedRoots>,
    mut time: ResMut<ExtractedTime>,
    material_query: Extract<Query<(Entity, &ShadingMaterial, &ChildOf)>>,
    root_query: Extract<
        Query<(
            Entity,
            &ModelOrientation,
            Option<&SceneLight>,
            Option<&SceneShading>,
        )>,
    >,
    scene_time: Extract<Option<Res<SceneTime>>>,
) {
    let mut seen = 0;
    for (entity, material, parent) in &material_query {
        seen += 1;
        let next = ExtractedMaterial {
            base: material.base_color,
            effect: material.effect.clone(),
            root: parent.parent(),
        };
        if materials.materials.get(&entity) != Some(&next) {
            materials.materials.insert(entity, next);
            materials.changed = true;
        }
    }
    if seen != materials.materials.len() {
        materials
            .materials
            .retain(|e, _| material_query.contains(*e));
        materials.changed = true;
    }
    let mut seen = 0;
    for (entity, orientation, light, shading) in &root_query {
        seen += 1;
        let next = ExtractedRoot {
            orientation: orientation.0,
            light: light.map_or_else(LightDef::default, |l| l.0.clone()),
            shading: shading.map_or_else(ShadingDef::default, |s| s.0.clone()),
        };
        if roots.roots.get(&entity) != Some(&next) {
            roots.roots.insert(entity, next);
            roots.changed = true;
        }
    }
    if seen != roots.roots.len() {
        roots.roots.retain(|e, _| root_query.contains(*e));
        roots.changed = true;
    }
    let seconds = scene_time.as_ref().map_or(0.0, |t| t.0);
    if seconds != time.seconds {
        time.seconds = seconds;
        time.changed = true;
    }
}
