//! Spawning a loaded scene as entities, and respawning it when the asset changes.
//!
//! A [`ReliefScene`] entity holding a handle becomes the model's root: when the
//! asset finishes loading (or is modified, e.g. hot-reloaded), the root's
//! children are despawned and the views, materials and shapes spawned again,
//! so a reload never leaks entities.

use super::view_styles::resolve_shape_styles;
use super::{
    Fur, KeyView, ModelRoot, Outline, ScenePaintOrder, SceneRange, SceneViewRules,
    ShadingConstraint, ShadingMaterial, Shape, ShapeBoolean, ShapeContour, ShapeMaterial,
};
use crate::math::orientation::Orientation;
use crate::scene::format::{LightDef, ShadingDef, ShapeDef, TimelineDef};
use crate::scene::validate::ParsedShape;
use crate::scene::{SceneAsset, SceneDef};
use bevy::prelude::*;

/// The root of a model spawned from a scene asset.
#[derive(Component, Clone, Debug)]
#[require(ModelRoot)]
pub struct ReliefScene(pub Handle<SceneAsset>);

/// The scene's light (on the root).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct SceneLight(pub LightDef);

/// The scene's shading settings (on the root).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct SceneShading(pub ShadingDef);

/// The scene's animation keys (on the root).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct SceneTimeline(pub TimelineDef);

/// Respawns the children of every [`ReliefScene`] whose asset was loaded or
/// modified, and spawns newly added roots whose asset is already there.
pub fn spawn_loaded_scenes(
    mut commands: Commands,
    mut events: MessageReader<AssetEvent<SceneAsset>>,
    roots: Query<(Entity, Ref<ReliefScene>)>,
    assets: Res<Assets<SceneAsset>>,
) {
    let updated: Vec<AssetId<SceneAsset>> = events
        .read()
        .filter_map(|e| match e {
            AssetEvent::LoadedWithDependencies { id } | AssetEvent::Modified { id } => Some(*id),
            _ => None,
        })
        .collect();
    for (root, scene) in &roots {
        let id = scene.0.id();
        if !(updated.contains(&id) || scene.is_added()) {
            continue;
        }
        let Some(asset) = assets.get(id) else {
            continue;
        };
        commands.entity(root).despawn_related::<Children>();
        spawn_scene_children(&mut commands, root, asset);
    }
}

/// Spawns the views, materials and shapes of `asset` as children of `root`.
pub fn spawn_scene_children(commands: &mut Commands, root: Entity, asset: &SceneAsset) {
    let def = &asset.scene.def;
    let parsed = &asset.scene.parsed;
    insert_scene_root(commands, root, asset);
    spawn_key_views(commands, root, def);
    let materials = spawn_materials(commands, root, def);
    for (index, (shape, parsed)) in def.shapes.iter().zip(&parsed.shapes).enumerate() {
        let shape_entity = spawn_shape(commands, root, asset, index, (shape, parsed), &materials);
        spawn_shape_drawings(commands, shape_entity, parsed);
    }
}

/// Inserts the scene-wide components of `asset` (name, light, shading,
/// timeline, paint order, rules, range, expressions, turns) on `root`.
fn insert_scene_root(commands: &mut Commands, root: Entity, asset: &SceneAsset) {
    let def = &asset.scene.def;
    let parsed = &asset.scene.parsed;
    let name = if def.name.is_empty() {
        asset.scene.file.clone()
    } else {
        def.name.clone()
    };
    let bindings = crate::scene::part_turns::resolve_bindings(def).unwrap_or_default();
    let turns = crate::scene::part_turns::with_bound_parts(
        crate::scene::part_turns::resolve_turns(def).unwrap_or_default(),
        &bindings,
    );
    commands.entity(root).insert((
        Name::new(name),
        SceneLight(def.light.clone()),
        SceneShading(def.shading.clone()),
        SceneTimeline(def.timeline.clone()),
        ScenePaintOrder(parsed.paint.clone()),
        SceneViewRules(parsed.rules.clone()),
        SceneRange(crate::scene::range::orientation_range(def)),
        super::SceneExpressions {
            parameters: def.parameters.clone(),
            expressions: parsed.expressions.clone(),
        },
        super::SceneTurns(turns.clone()),
        super::PartTurns {
            turns,
            parts: def.parts.clone(),
        },
        super::part_turns::TurnBindings(bindings),
    ));
    let drivers = crate::scene::physics::resolve_physics(def, &parsed.paint).unwrap_or_default();
    commands
        .entity(root)
        .insert(super::physics::PhysicsDrivers(drivers));
}

/// Spawns one [`KeyView`] child of `root` per view of `def`, in order.
fn spawn_key_views(commands: &mut Commands, root: Entity, def: &SceneDef) {
    for (index, view) in def.views.iter().enumerate() {
        commands.spawn((
            Name::new(view.name.clone()),
            KeyView {
                index,
                orientation: Orientation::from_degrees(view.pitch, view.yaw),
            },
            ChildOf(root),
        ));
    }
}

/// Spawns one [`ShadingMaterial`] child of `root` per material of `def`;
/// returns their entities, in order.
fn spawn_materials(commands: &mut Commands, root: Entity, def: &SceneDef) -> Vec<Entity> {
    def.materials
        .iter()
        .map(|m| {
            commands
                .spawn((
                    Name::new(m.name.clone()),
                    ShadingMaterial {
                        base_color: m.base_color,
                        effect: m.effect.clone(),
                    },
                    ChildOf(root),
                ))
                .id()
        })
        .collect()
}

/// Spawns shape `index` (its definition and parsed form) as a child of
/// `root`, with its material, fur, boolean, styles and outline; returns it.
fn spawn_shape(
    commands: &mut Commands,
    root: Entity,
    asset: &SceneAsset,
    index: usize,
    (shape, parsed): (&ShapeDef, &ParsedShape),
    materials: &[Entity],
) -> Entity {
    let def = &asset.scene.def;
    let mut entity = commands.spawn((
        Name::new(shape.name.clone()),
        Shape {
            index,
            closed: shape.closed,
            filled: shape.filled,
            open_fill: shape.open_fill,
            fill_rule: shape.fill_rule,
            symmetric: shape.symmetric,
            anchored: shape.anchored,
            samples: parsed.samples,
        },
        ChildOf(root),
    ));
    if let Some(&material) = materials.get(parsed.material) {
        entity.insert(ShapeMaterial(material));
    }
    if let Some(fur) = &shape.fur {
        entity.insert(Fur(fur.clone()));
    }
    if let Some(boolean) = &parsed.boolean {
        entity.insert(ShapeBoolean(boolean.clone()));
    }
    if let Some(styles) = resolve_shape_styles(def, &asset.scene.parsed, index) {
        entity.insert(styles);
    }
    if let Some(outline) = &shape.outline {
        entity.insert(Outline {
            width: outline.width as f32,
            color: outline.color,
            units: outline.units,
        });
    }
    entity.id()
}

/// Spawns the contours, variants and shading constraints of `parsed` as
/// children of `shape_entity`, in that order.
fn spawn_shape_drawings(commands: &mut Commands, shape_entity: Entity, parsed: &ParsedShape) {
    for (view, contour) in parsed.contours.iter().enumerate() {
        if let Some(contour) = contour {
            commands.spawn((
                ShapeContour {
                    view,
                    path: contour.path.clone(),
                    hidden: contour.hidden,
                },
                ChildOf(shape_entity),
            ));
        }
    }
    for variant in &parsed.variants {
        commands.spawn((
            super::ShapeVariant {
                view: variant.view,
                channel: variant.channel,
                path: variant.path.clone(),
                hidden: variant.hidden,
            },
            ChildOf(shape_entity),
        ));
    }
    for constraint in &parsed.constraints {
        commands.spawn((
            ShadingConstraint {
                view: constraint.view,
                kind: constraint.kind,
                path: constraint.path.clone(),
                strength: constraint.strength,
            },
            ChildOf(shape_entity),
        ));
    }
}
