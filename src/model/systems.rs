//! Thin systems around the pure stages; each reruns only when its inputs changed.

use super::build::{VariantSource, sample_shape, sample_variants, shape_views};
use super::components::*;
use super::parameters::{ModelParameters, SampledVariants, SceneExpressions, ShapeVariant};
use super::part_turns::TurnBindings;
use super::write_pose::{Posable, write_pose};
use crate::math::contour_sampling::sample_contour;
use crate::math::normal_field::{ConstraintEffect, FieldConstraint, place_constraint};
use crate::math::orientation::Orientation;
use crate::math::orientation_space::{OrientationSpace, ShapeViews, SpaceError};
use crate::math::paint_order::PaintOrder;
use crate::math::part_turn::{PartTurn, SceneTurn};
use crate::math::polygon::bounding_box;
use crate::math::pose::{ModelPose, pose_model_turned_into};
use crate::math::swap_placement::place_swaps;
use crate::math::view_rules::ViewRules;
use crate::scene::format::ConstraintKind;
use bevy::ecs::query::ROQueryItem;
use bevy::platform::collections::HashMap;
use bevy::prelude::*;
use bevy::tasks::{ComputeTaskPool, TaskPool};

/// Marks the root entity of one model; its children are the model's views,
/// materials and shapes.
#[derive(Component, Clone, Copy, Debug, Default)]
#[require(ModelOrientation, ModelRoll, DrawOrder)]
pub struct ModelRoot;

/// The model's systems, in the order they run in `Update`.
#[derive(SystemSet, Debug, Clone, PartialEq, Eq, Hash)]
pub enum ModelSystems {
    /// Samples and corresponds the contours of shapes whose contours changed.
    Sample,
    /// Rebuilds a model's orientation space when its views or samples changed.
    BuildSpace,
    /// Poses every shape when the orientation or the space changed.
    Pose,
    /// Places shading constraints on the new poses.
    PlaceConstraints,
}

/// Samples the shapes whose [`ShapeContour`]s or [`Shape`] settings were added or changed.
pub fn sample_changed_shapes(
    mut commands: Commands,
    changed: Query<&ChildOf, Changed<ShapeContour>>,
    changed_variants: Query<&ChildOf, Changed<ShapeVariant>>,
    changed_settings: Query<Entity, Changed<Shape>>,
    shapes: Query<(&Shape, Option<&Name>, &Children, &ChildOf)>,
    contours: Query<&ShapeContour>,
    variants: Query<&ShapeVariant>,
    roots: Query<&Children, With<ModelRoot>>,
    views: Query<&KeyView>,
) {
    // A contour edit, or a change of the shape's settings (e.g. its sample count).
    let mut dirty: Vec<Entity> = changed
        .iter()
        .chain(&changed_variants)
        .map(ChildOf::parent)
        .chain(&changed_settings)
        .collect();
    dirty.sort_unstable();
    dirty.dedup();
    let mut jobs = Vec::with_capacity(dirty.len());
    for entity in dirty {
        let Ok((shape, name, children, parent)) = shapes.get(entity) else {
            continue;
        };
        let view_count = roots
            .get(parent.parent())
            .map_or(0, |c| c.into_iter().filter(|e| views.contains(**e)).count());
        let mut paths = vec![None; view_count];
        let mut varied: Vec<VariantSource> = Vec::new();
        for &child in children {
            if let Ok(contour) = contours.get(child)
                && let Some(slot) = paths.get_mut(contour.view)
            {
                *slot = Some(&contour.path);
            }
            if let Ok(v) = variants.get(child) {
                varied.push((v.view, v.channel, &v.path, v.hidden));
            }
        }
        jobs.push((entity, name, paths, shape.samples, varied));
    }
    // Shapes sample independently: a scene's first load (every shape dirty)
    // uses every core; one edited shape is one task.
    let results = ComputeTaskPool::get_or_init(TaskPool::default).scope(|scope| {
        for (_, _, paths, samples, varied) in &jobs {
            scope.spawn(async move {
                let sampled = sample_shape(paths, *samples)
                    .map_err(|(view, e)| format!("view {view}: {e}"))?;
                let variants = sample_variants(&sampled, varied, *samples)
                    .map_err(|(i, e)| format!("variant {i}: {e}"))?;
                Ok::<_, String>((sampled, variants))
            });
        }
    });
    for ((entity, name, _, _, _), result) in jobs.into_iter().zip(results) {
        match result {
            Ok((sampled, variants)) => {
                commands
                    .entity(entity)
                    .insert((SampledContours(sampled), SampledVariants(variants)));
            }
            Err(e) => {
                let name = name.map_or("?", |n| n.as_str());
                error!("shape {name:?}, {e}; the shape is left out of the model");
                commands.entity(entity).remove::<SampledContours>();
            }
        }
    }
}

/// What [`rebuild_orientation_spaces`] reads of a root.
type SpaceRoot = (
    Entity,
    &'static Children,
    Option<&'static Name>,
    Option<&'static mut ModelSpace>,
    Option<Ref<'static, ScenePaintOrder>>,
    Option<Ref<'static, SceneViewRules>>,
    Option<Ref<'static, SceneExpressions>>,
    Option<Ref<'static, SceneRange>>,
);

/// What a space is built from of a sampled shape.
type SpaceShape = (
    Entity,
    Ref<'static, Shape>,
    Ref<'static, SampledContours>,
    &'static Children,
    Option<&'static SampledVariants>,
);

/// One sampled shape of a root, as a [`SpaceShape`] query gives it.
type SpaceMember<'a> = ROQueryItem<'a, 'static, SpaceShape>;

/// What one root's space is built or updated from, this frame.
struct SpaceBuild {
    orientations: Vec<Orientation>,
    paint: PaintOrder,
    rules: ViewRules,
    holds: bool,
}

/// A root's key views and sampled shapes, each in index order, and whether a child lost samples.
fn root_members<'a>(
    children: &Children,
    views: &'a Query<Ref<KeyView>>,
    shapes: &'a Query<SpaceShape>,
    removed: &[Entity],
) -> (Vec<Ref<'a, KeyView>>, Vec<SpaceMember<'a>>, bool) {
    let mut key_views: Vec<Ref<KeyView>> = Vec::new();
    let mut members = Vec::new();
    let mut structure_changed = false;
    for &child in children {
        if let Ok(view) = views.get(child) {
            key_views.push(view);
        }
        if let Ok(shape) = shapes.get(child) {
            members.push(shape);
        }
        structure_changed |= removed.contains(&child);
    }
    key_views.sort_by_key(|v| v.index);
    members.sort_by_key(|(_, shape, _, _, _)| shape.index);
    (key_views, members, structure_changed)
}

/// One member's drawings as the space takes them, its hidden flags and variants included.
fn member_views(
    (_, shape, sampled, shape_children, variants): &SpaceMember,
    view_count: usize,
    contours: &Query<&ShapeContour>,
) -> ShapeViews {
    let mut hidden = vec![false; view_count];
    for &c in *shape_children {
        if let Ok(contour) = contours.get(c)
            && let Some(h) = hidden.get_mut(contour.view)
        {
            *h = contour.hidden;
        }
    }
    let mut views = shape_views(
        &sampled.0,
        &hidden,
        shape.symmetric,
        shape.closed,
        shape.anchored,
        shape.paints_fill(),
    );
    views.variants = variants.map(|v| v.0.clone()).unwrap_or_default();
    views
}

/// Updates a kept space (over the same shapes) in place, with the `changed` shapes' new drawings.
fn update_space(
    model: &mut Mut<ModelSpace>,
    build: SpaceBuild,
    changed: &[usize],
    views_changed: bool,
    views_of: impl Fn(usize) -> ShapeViews,
) -> Result<(), SpaceError> {
    if model.rules != build.rules {
        model.rules = build.rules;
    }
    // Only changed shapes' drawings are copied again (all when views changed: hidden flags may).
    let model = &mut **model;
    if views_changed {
        model.inputs = (0..model.shapes.len()).map(views_of).collect();
    } else {
        for &i in changed {
            model.inputs[i] = views_of(i);
        }
    }
    let paint = &build.paint;
    let space = &mut model.space;
    let updated = space.update(&build.orientations, &model.inputs, paint, changed);
    updated.map(|()| {
        model.space.set_holds_beyond_hull(build.holds);
        let bumps = if paint.least_overlap_swaps {
            place_swaps(&model.space)
        } else {
            Vec::new()
        };
        model.space.set_depth_bumps(bumps);
    })
}

/// A whole new space over `shapes`, built from every member's drawings.
fn build_space(
    build: SpaceBuild,
    declared: Option<&Ref<SceneExpressions>>,
    shapes: Vec<Entity>,
    views_of: impl Fn(usize) -> ShapeViews,
) -> Result<ModelSpace, SpaceError> {
    let inputs: Vec<_> = (0..shapes.len()).map(views_of).collect();
    let expressions = declared.map(|d| d.expressions.clone()).unwrap_or_default();
    let paint = &build.paint;
    let built = OrientationSpace::build_expressed(&build.orientations, &inputs, paint, expressions);
    built.map(|mut space| {
        space.set_holds_beyond_hull(build.holds);
        if paint.least_overlap_swaps {
            let bumps = place_swaps(&space);
            space.set_depth_bumps(bumps);
        }
        ModelSpace {
            space,
            shapes,
            rules: build.rules,
            inputs,
        }
    })
}

/// Brings the [`ModelSpace`] of every root up to date: only the shapes whose
/// samples or settings changed are rebuilt, unless the views or the set of
/// shapes changed, which rebuilds the whole space.
pub fn rebuild_orientation_spaces(
    mut commands: Commands,
    mut roots: Query<SpaceRoot, With<ModelRoot>>,
    views: Query<Ref<KeyView>>,
    shapes: Query<SpaceShape>,
    contours: Query<&ShapeContour>,
    mut removed_samples: RemovedComponents<SampledContours>,
) {
    let removed: Vec<Entity> = removed_samples.read().collect();
    for (root, children, name, mut existing, paint, rules, declared, range) in &mut roots {
        // A model that reads well from everywhere holds nothing beyond its drawings.
        let holds = range
            .as_ref()
            .is_none_or(|r| r.0 != crate::math::orientation_range::OrientationRange::EVERYWHERE);
        if let Some(model) = existing.as_mut()
            && range.as_ref().is_some_and(|r| r.is_changed())
        {
            model.space.set_holds_beyond_hull(holds);
        }
        let (key_views, members, structure_changed) =
            root_members(children, &views, &shapes, &removed);
        let changed: Vec<usize> = (0..members.len())
            .filter(|&i| members[i].1.is_changed() || members[i].2.is_changed())
            .collect();
        let views_changed = key_views.iter().any(|v| v.is_changed());
        let order_changed = paint.as_ref().is_some_and(|p| p.is_changed());
        let rules_changed = rules.as_ref().is_some_and(|r| r.is_changed());
        let expressions_changed = declared.as_ref().is_some_and(|d| d.is_changed());
        let only_rules = changed.is_empty()
            && !views_changed
            && !structure_changed
            && !order_changed
            && !expressions_changed;
        if only_rules && !rules_changed {
            continue;
        }
        // The order by file index, for the shapes that made it into the model.
        let kept: Vec<usize> = members.iter().map(|(_, shape, ..)| shape.index).collect();
        let rules = rules.map_or_else(ViewRules::default, |r| r.0.restricted(&kept));
        if only_rules {
            // Only the rules changed: the space stands, the poses follow.
            if let Some(mut model) = existing {
                model.rules = rules;
            }
            continue;
        }
        let build = SpaceBuild {
            paint: paint.map_or_else(PaintOrder::default, |p| p.0.restricted(&kept)),
            orientations: key_views.iter().map(|v| v.orientation).collect(),
            rules,
            holds,
        };
        let view_count = build.orientations.len();
        let views_of = |i: usize| member_views(&members[i], view_count, &contours);
        let entities: Vec<Entity> = members.iter().map(|m| m.0).collect();
        let result = match existing {
            Some(mut model) if model.shapes == entities && !expressions_changed => {
                update_space(&mut model, build, &changed, views_changed, views_of)
            }
            _ => build_space(build, declared.as_ref(), entities, views_of).map(|model| {
                commands.entity(root).insert(model);
            }),
        };
        if let Err(e) = result {
            let name = name.map_or("model", |n| n.as_str());
            error!("{name}: cannot build the orientation space: {e}");
            commands.entity(root).remove::<ModelSpace>();
        }
    }
}

/// Moves every root's orientation into its [`SceneRange`], unless the root
/// derives beyond it ([`BeyondRange::Derive`]); written only when it moves,
/// so an orientation inside the range triggers nothing.
pub fn clamp_to_range(
    mut roots: Query<(&mut ModelOrientation, &SceneRange, Option<&BeyondRange>), With<ModelRoot>>,
) {
    for (mut orientation, range, beyond) in &mut roots {
        if beyond.copied().unwrap_or_default() == BeyondRange::Derive {
            continue;
        }
        if !range.0.contains(orientation.0) {
            orientation.0 = range.0.clamp(orientation.0);
        }
    }
}

/// A root's turns with their pivots found, and the pivots the turns gave
/// (`None`: the default), to tell when they must be found again.
#[derive(Default)]
pub struct PivotedTurns {
    turns: Vec<crate::math::part_turn::PartTurn>,
    given: Vec<Option<bevy::math::DVec3>>,
}

/// What [`pose_shapes`] reads of a root: its pose's inputs, and its draw order to write.
type PoseRoot = (
    Entity,
    Ref<'static, ModelOrientation>,
    Ref<'static, ModelSpace>,
    &'static mut DrawOrder,
    Option<Ref<'static, ModelParameters>>,
    (
        Option<Ref<'static, super::PartTurns>>,
        Option<&'static SceneRange>,
        Option<&'static BeyondRange>,
        Option<&'static TurnBindings>,
    ),
);

/// The shapes [`pose_shapes`] writes the poses of.
/// Re-finds a root's pivots on a new space, part or given pivot (the default too); angles keep.
fn refresh_pivots(
    pivoted: &mut HashMap<Entity, PivotedTurns>,
    root: Entity,
    resolved: &[SceneTurn],
    model: &Ref<ModelSpace>,
    turns_changed: bool,
) {
    let same_parts = pivoted.get(&root).is_some_and(|kept| {
        let mut pairs = kept.turns.iter().zip(&kept.given).zip(resolved);
        kept.turns.len() == resolved.len()
            && pairs.all(|((k, given), r)| k.part == r.part && *given == r.pivot)
    });
    if turns_changed
        && same_parts
        && !model.is_changed()
        && let Some(kept) = pivoted.get_mut(&root)
    {
        for (k, r) in kept.turns.iter_mut().zip(resolved) {
            *k = r.with_pivot(k.pivot);
        }
    } else if model.is_changed() || turns_changed || !pivoted.contains_key(&root) {
        let parts = model.space.depth_order().parts();
        let with = super::part_turns::with_pivots(&model.space, &model.inputs, parts, resolved);
        let given = resolved.iter().map(|r| r.pivot).collect();
        pivoted.insert(root, PivotedTurns { turns: with, given });
    }
}

/// Poses a root's space into `pose`, with its parameter values, turns and range.
fn pose_root(
    model: &ModelSpace,
    orientation: Orientation,
    values: &[f64],
    pivots: &[PartTurn],
    (range, beyond, bindings): (
        Option<&SceneRange>,
        Option<&BeyondRange>,
        Option<&TurnBindings>,
    ),
    weights: &mut Vec<f64>,
    pose: &mut ModelPose,
) {
    let space = &model.space;
    space.expressions().weights_into(values, weights);
    let derive = beyond.copied().unwrap_or_default() == BeyondRange::Derive;
    let clamp = |o: Orientation| match range {
        Some(range) if !derive => range.0.clamp(o),
        _ => o,
    };
    let mut bound = Vec::new();
    let part_turns = match bindings.filter(|b| !b.0.is_empty()) {
        Some(b) => {
            crate::math::part_turn::bound_turns(pivots, &b.0, values, &mut bound);
            &bound[..]
        }
        None => pivots,
    };
    let rules = &model.rules;
    pose_model_turned_into(space, rules, orientation, weights, part_turns, &clamp, pose);
}

/// Poses the shapes of every root whose orientation, space or
/// [`ModelParameters`] changed. The poses are written into the shapes'
/// existing [`ShapePose`]s and a kept [`ModelPose`], so a steady-state
/// frame allocates nothing; when only parameters changed, only the shapes
/// they move are written (the others' poses, and what follows from them,
/// stay untouched).
pub fn pose_shapes(
    mut commands: Commands,
    mut roots: Query<PoseRoot, With<ModelRoot>>,
    mut shapes: Posable,
    mut pose: Local<ModelPose>,
    mut pivoted: Local<HashMap<Entity, PivotedTurns>>,
    mut weights: Local<Vec<f64>>,
    mut posed_at: Local<HashMap<Entity, Vec<f64>>>,
) {
    for (root, orientation, model, mut draw_order, parameters, (turns, range, beyond, bindings)) in
        &mut roots
    {
        if model.is_changed() {
            commands
                .entity(root)
                .insert(ModelBounds(model.space.bounding_sphere()));
        }
        let values = parameters.as_ref().map_or(&[][..], |p| p.values.as_slice());
        let parameters_changed = parameters.as_ref().is_some_and(|p| p.is_changed());
        let turns_changed = turns.as_ref().is_some_and(|t| t.is_changed());
        if !orientation.is_changed() && !model.is_changed() && !parameters_changed && !turns_changed
        {
            continue;
        }
        let resolved = turns.as_ref().map_or(&[][..], |t| t.turns.as_slice());
        refresh_pivots(&mut pivoted, root, resolved, &model, turns_changed);
        let only_parameters = !orientation.is_changed() && !model.is_changed() && !turns_changed;
        let before = posed_at.get(&root);
        let moved: Vec<usize> = (0..values.len())
            .filter(|&p| before.and_then(|b| b.get(p)) != Some(&values[p]))
            .collect();
        if only_parameters && moved.is_empty() {
            continue;
        }
        let pivots = pivoted.get(&root).map_or(&[][..], |t| t.turns.as_slice());
        let limits = (range, beyond, bindings);
        pose_root(
            &model,
            orientation.0,
            values,
            pivots,
            limits,
            &mut weights,
            &mut pose,
        );
        let remembered = posed_at.entry(root).or_default();
        remembered.clear();
        remembered.extend_from_slice(values);
        // A parameter that turns a part moves every shape (its part, and
        // the depth order): all are written.
        let turns_a_part =
            bindings.is_some_and(|b| b.0.iter().any(|x| moved.contains(&x.parameter)));
        for posed in &pose.shapes {
            if only_parameters
                && !turns_a_part
                && !moved.iter().any(|&p| model.space.moved_by(posed.shape, p))
            {
                continue;
            }
            write_pose(&mut commands, &mut shapes, model.shapes[posed.shape], posed);
        }
        let order = pose.draw_order.iter().map(|&s| model.shapes[s]);
        draw_order.0.clear();
        draw_order.0.extend(order);
    }
}

/// Samples along each shading-constraint curve.
pub const CONSTRAINT_SAMPLES: usize = 64;

/// A constraint's reach, as a share of its shape's box diagonal.
pub const CONSTRAINT_REACH: f64 = 0.12;

/// Places every posed shape's shading constraints on its pose (see
/// [`place_constraint`]): when the pose or a constraint changed.
pub fn place_shading_constraints(
    mut commands: Commands,
    shapes: Query<(Entity, Ref<ShapePose>, &SampledContours, &Children)>,
    constraints: Query<Ref<ShadingConstraint>>,
    views: Query<&KeyView>,
    orientations: Query<&ModelOrientation>,
    parents: Query<&ChildOf>,
) {
    for (entity, pose, sampled, children) in &shapes {
        let mine: Vec<Ref<ShadingConstraint>> = children
            .iter()
            .filter_map(|c| constraints.get(c).ok())
            .collect();
        if !pose.is_changed() && !mine.iter().any(|c| c.is_changed()) {
            continue;
        }
        let orientation = parents
            .get(entity)
            .ok()
            .and_then(|p| orientations.get(p.parent()).ok())
            .map_or(Orientation::FRONT, |o| o.0);
        let Some(posed_box) = bounding_box(&pose.points) else {
            continue;
        };
        let mut placed = Vec::new();
        for c in &mine {
            let Some(Some(drawing)) = sampled.0.get(c.view) else {
                continue;
            };
            let Some(drawn_box) = bounding_box(&drawing.points) else {
                continue;
            };
            let Ok(curve) = sample_contour(&c.path, CONSTRAINT_SAMPLES) else {
                continue;
            };
            let view = views
                .iter()
                .find(|v| v.index == c.view)
                .map_or(Orientation::FRONT, |v| v.orientation);
            let behind = orientation.basis().back.dot(view.basis().back) < 0.0;
            let (points, normals) =
                place_constraint(&curve.points, &curve.normals, drawn_box, posed_box, behind);
            placed.push(FieldConstraint {
                effect: match c.kind {
                    ConstraintKind::Ridge => ConstraintEffect::Ridge,
                    ConstraintKind::Valley => ConstraintEffect::Valley,
                    ConstraintKind::Bump => ConstraintEffect::Bump,
                    ConstraintKind::Dent => ConstraintEffect::Dent,
                },
                strength: c.strength,
                reach: CONSTRAINT_REACH * (posed_box.1 - posed_box.0).length(),
                points,
                normals,
            });
        }
        commands.entity(entity).insert(PlacedConstraints(placed));
    }
}
