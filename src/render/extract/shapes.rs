//! Every shape as the render world holds it: its style each frame, its
//! posed contour, region and constraints only when they changed.

use super::style::{ShapeStyle, linear};
use crate::math::DVec2;
use crate::math::normal_field::FieldConstraint;
use crate::math::polygon::bounding_box;
use crate::math::pose::polyline_normals;
use crate::model::{
    BooleanFill, Fur, Outline, PlacedConstraints, PosedStyle, ShadingMaterial, Shape,
    ShapeMaterial, ShapePose, ViewStyles,
};
use crate::scene::color::Color as SceneColor;
use crate::scene::format::FurDef;
use bevy::ecs::entity::EntityHashMap;
use bevy::ecs::query::QueryData;
use bevy::math::Vec4;
use bevy::prelude::*;
use bevy::render::Extract;

/// A shape as the render world holds it.
#[derive(Clone, Debug)]
pub struct ExtractedShape {
    /// How it is painted.
    pub style: ShapeStyle,
    /// Whether the contour is closed.
    pub closed: bool,
    /// The posed contour (model units, y up).
    pub points: Vec<DVec2>,
    /// Its unit outward normals.
    pub normals: Vec<DVec2>,
    /// The bounding box of `points` (model units): min, max.
    pub bounds: (DVec2, DVec2),
    /// Its depth in the model's depth order (model units, larger is nearer).
    pub depth: f64,
    /// A boolean shape's region (closed contours, non-zero): filled and
    /// outlined instead of `points`, which then hold the contour the normal
    /// field reads (the shape's own when it masks, the region's for a union).
    pub region: Option<Vec<Vec<DVec2>>>,
    /// Its shading constraints, placed on the pose.
    pub constraints: Vec<FieldConstraint>,
    /// Its fur, if any.
    pub fur: Option<FurDef>,
    /// The material entity.
    pub material: Entity,
    /// The scene root it belongs to.
    pub root: Entity,
    /// The contour or stroke width changed since the last upload.
    pub geometry_changed: bool,
    /// The contour itself changed (its normal field is stale).
    pub contour_changed: bool,
    /// For a shape some key view fills in another colour than its
    /// material's: its fill less the material's base colour (linear RGB,
    /// 0), by which a shaded effect's sphere is tinted (see
    /// [`crate::render::reference_sphere`]); `None` for every other shape.
    pub tint: Option<Vec4>,
}

/// The tint of a shape with per-view `styles` posed as `posed` on a
/// material of colour `base` (see [`ExtractedShape::tint`]): `None` unless
/// some view fills it in another colour.
fn view_fill_tint(styles: &ViewStyles, posed: &PosedStyle, base: SceneColor) -> Option<Vec4> {
    let b = linear(base);
    let base = crate::math::DVec3::new(f64::from(b.x), f64::from(b.y), f64::from(b.z));
    let differs = styles
        .0
        .iter()
        .any(|s| s.fill_opacity > 0.0 && (s.fill - base).abs().max_element() > 1e-4);
    differs.then(|| {
        let d = posed.0.fill - base;
        Vec4::new(d.x as f32, d.y as f32, d.z as f32, 0.0)
    })
}

/// Every shape of every model, keyed by main-world entity.
#[derive(Resource, Default)]
pub struct ExtractedShapes {
    /// The shapes.
    pub shapes: EntityHashMap<ExtractedShape>,
    /// Shapes disappeared since the last upload.
    pub removed: bool,
}

/// A shape's components, as [`extract_shapes`] reads them.
#[derive(QueryData)]
pub struct ShapeComponents {
    entity: Entity,
    shape: Ref<'static, Shape>,
    pose: Ref<'static, ShapePose>,
    material: &'static ShapeMaterial,
    outline: Option<&'static Outline>,
    parent: &'static ChildOf,
    placed: Option<Ref<'static, PlacedConstraints>>,
    fur: Option<&'static Fur>,
    boolean: Option<Ref<'static, BooleanFill>>,
    posed_style: Option<&'static PosedStyle>,
    view_styles: Option<&'static ViewStyles>,
}

/// How a shape is painted this frame: its style, and its tint (see
/// [`ExtractedShape::tint`]), on a material of colour `base`.
fn paint(item: &ShapeComponentsItem, base: SceneColor) -> (ShapeStyle, Option<Vec4>) {
    let style = match item.posed_style {
        Some(posed) => ShapeStyle::posed(&item.shape, posed, item.outline),
        None => ShapeStyle::of(&item.shape, base, item.outline),
    }
    .at_opacity(item.pose.opacity);
    let tint = item
        .posed_style
        .zip(item.view_styles)
        .and_then(|(posed, styles)| view_fill_tint(styles, posed, base));
    (style, tint)
}

/// A shape first seen, everything marked changed.
fn new_shape(item: &ShapeComponentsItem, style: ShapeStyle, tint: Option<Vec4>) -> ExtractedShape {
    let pose = &item.pose;
    let mut new = ExtractedShape {
        style,
        closed: item.shape.closed,
        points: pose.points.clone(),
        normals: pose.normals.clone(),
        bounds: points_bounds(&pose.points),
        depth: pose.depth,
        region: None,
        constraints: item.placed.as_ref().map_or(Vec::new(), |p| p.0.clone()),
        fur: item.fur.map(|f| f.0.clone()),
        material: item.material.0,
        root: item.parent.parent(),
        geometry_changed: true,
        contour_changed: true,
        tint,
    };
    if let Some(b) = &item.boolean {
        apply_region(&mut new, b);
    }
    new
}

/// Brings a shape already held up to date: its contour and region when its
/// pose, the shape or its boolean fill changed, its constraints when they
/// changed, its style, material, fur and tint always; marks what changed.
fn update_shape(
    current: &mut ExtractedShape,
    item: &ShapeComponentsItem,
    style: ShapeStyle,
    tint: Option<Vec4>,
) {
    // What the draws depend on: whether it is filled (and how), the stroke's width.
    let width = |s: &ShapeStyle| {
        (
            s.fill.map(|(_, rule)| rule),
            s.stroke.map(|(w, units, _)| (w, units)),
        )
    };
    let width_changed = width(&current.style) != width(&style);
    let boolean_changed = item.boolean.as_ref().is_some_and(|b| b.is_changed());
    if item.pose.is_changed() || item.shape.is_changed() || boolean_changed {
        current.points.clone_from(&item.pose.points);
        current.normals.clone_from(&item.pose.normals);
        current.bounds = points_bounds(&current.points);
        current.depth = item.pose.depth;
        current.closed = item.shape.closed;
        current.region = None;
        if let Some(b) = &item.boolean {
            apply_region(current, b);
        }
        current.contour_changed = true;
    }
    if let Some(placed) = item.placed.as_ref().filter(|p| p.is_changed()) {
        current.constraints.clone_from(&placed.0);
        current.contour_changed = true;
    }
    current.geometry_changed |= current.contour_changed || width_changed;
    current.material = item.material.0;
    current.style = style;
    current.fur = item.fur.map(|f| f.0.clone());
    current.tint = tint;
}

/// Brings [`ExtractedShapes`] up to date.
pub fn extract_shapes(
    mut extracted: ResMut<ExtractedShapes>,
    shapes: Extract<Query<ShapeComponents>>,
    materials: Extract<Query<&ShadingMaterial>>,
) {
    let mut seen = 0;
    for item in &shapes {
        let base = materials
            .get(item.material.0)
            .map_or(SceneColor::BLACK, |m| m.base_color);
        let (style, tint) = paint(&item, base);
        seen += 1;
        match extracted.shapes.get_mut(&item.entity) {
            Some(current) => update_shape(current, &item, style, tint),
            None => {
                let new = new_shape(&item, style, tint);
                extracted.shapes.insert(item.entity, new);
            }
        }
    }
    if seen != extracted.shapes.len() {
        extracted.shapes.retain(|e, _| shapes.contains(*e));
        extracted.removed = true;
    }
}

/// Gives `shape` its boolean region; a union also becomes the contour the
/// normal field reads (its contours one after another, with their normals
/// and box).
fn apply_region(shape: &mut ExtractedShape, fill: &BooleanFill) {
    shape.region = Some(fill.region.clone());
    if !fill.masks {
        shape.points = fill.region.concat();
        shape.normals = fill
            .region
            .iter()
            .flat_map(|c| polyline_normals(c, true))
            .collect();
        shape.bounds = points_bounds(&shape.points);
    }
}

/// The bounding box of `points`; the unit square when there are none.
fn points_bounds(points: &[DVec2]) -> (DVec2, DVec2) {
    bounding_box(points).unwrap_or((DVec2::ZERO, DVec2::ONE))
}
