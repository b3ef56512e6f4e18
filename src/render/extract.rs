//! Copying what the shape pass draws from the main world, only when it changed.
//!
//! Each frame the extract systems copy every shape's style (colours, stroke
//! width, fill rule: a few bytes) and its posed contour only when
//! [`ShapePose`] changed or the shape is new; materials, roots and the scene
//! time only when they differ; per view the framing and the draw order (one
//! entity per visible shape).

use crate::math::DVec2;
use crate::math::framing::Framing;
use crate::math::normal_field::FieldConstraint;
use crate::math::orientation::Orientation;
use crate::math::polygon::bounding_box;
use crate::math::pose::polyline_normals;
use crate::model::{
    BooleanFill, DrawOrder, Fur, ModelBounds, ModelOrientation, Outline, PlacedConstraints,
    PosedStyle, ShadingMaterial, Shape, ShapeMaterial, ShapePose, ViewStyles,
};
use crate::model::{SceneLight, SceneShading};
use crate::scene::color::Color as SceneColor;
use crate::scene::format::{Effect, FillRule, FurDef, LightDef, ShadingDef, StrokeUnits};
use crate::view::{FrameTag, ModelCamera, ModelFraming, SceneTime, ViewOutput};
use bevy::ecs::entity::EntityHashMap;
use bevy::math::Vec4;
use bevy::prelude::*;
use bevy::render::Extract;
use bevy::render::sync_world::RenderEntity;

pub use crate::model::OPEN_CURVE_WIDTH;

/// How a shape is painted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShapeStyle {
    /// Fill colour (linear RGBA) and rule; `None` when the inside is not painted.
    pub fill: Option<(Vec4, FillRule)>,
    /// Stroke half-width, its unit and colour (linear RGBA); `None`: no stroke.
    pub stroke: Option<(f32, StrokeUnits, Vec4)>,
}

impl ShapeStyle {
    /// The style of a shape: closed and filled shapes (and open ones with
    /// `open_fill`) are filled with their material's base colour; an outline
    /// strokes any shape; an open curve with neither is stroked
    /// [`OPEN_CURVE_WIDTH`] pixels wide in the base colour.
    pub fn of(shape: &Shape, base: SceneColor, outline: Option<&Outline>) -> Self {
        let filled = shape.paints_fill();
        let fill = filled.then(|| (linear(base), shape.fill_rule));
        let stroke = match outline {
            Some(o) if o.width > 0.0 => Some((0.5 * o.width, o.units, linear(o.color))),
            Some(_) => None,
            None if !filled => Some((0.5 * OPEN_CURVE_WIDTH, StrokeUnits::Pixels, linear(base))),
            None => None,
        };
        Self { fill, stroke }
    }

    /// The style of a shape with per-view styles, posed (`posed`): its fill
    /// where the shape can be filled (closed, or open with `open_fill`)
    /// and the posed fill shows; its stroke, in the outline's units (pixels
    /// without one), where the posed stroke shows.
    pub fn posed(shape: &Shape, posed: &PosedStyle, outline: Option<&Outline>) -> Self {
        let p = &posed.0;
        let fillable = shape.closed || shape.open_fill;
        let rgba = |c: crate::math::DVec3, a: f64| {
            Vec4::new(c.x as f32, c.y as f32, c.z as f32, a.clamp(0.0, 1.0) as f32)
        };
        let fill = (fillable && p.fill_opacity > 0.0)
            .then(|| (rgba(p.fill, p.fill_opacity), shape.fill_rule));
        let units = outline.map_or(StrokeUnits::Pixels, |o| o.units);
        let stroke = (p.stroke_opacity > 0.0 && p.stroke_width > 0.0).then(|| {
            (
                0.5 * p.stroke_width as f32,
                units,
                rgba(p.stroke, p.stroke_opacity),
            )
        });
        Self { fill, stroke }
    }
}

/// Linear RGBA of a scene colour (sRGB bytes).
pub fn linear(c: SceneColor) -> Vec4 {
    let l = Color::srgba_u8(c.r, c.g, c.b, c.a).to_linear();
    Vec4::new(l.red, l.green, l.blue, l.alpha)
}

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
    /// [`super::reference_sphere`]); `None` for every other shape.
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

/// What a view draws this frame (on the render-world camera entity).
#[derive(Component, Clone, Debug)]
pub struct ExtractedModelView {
    /// Main-world shape entities, back to front.
    pub draw_order: Vec<Entity>,
    /// Model units to pixels.
    pub framing: Framing,
    /// The camera's [`FrameTag`].
    pub tag: u64,
    /// The picture or its normal map.
    pub output: ViewOutput,
    /// Straighten the premultiplied pixels after the shapes.
    pub straight_alpha: bool,
    /// The depth map's range: the depth of the model's bounding sphere's
    /// centre at this orientation, and its radius (model units).
    pub depth_range: (f64, f64),
}

/// Brings [`ExtractedShapes`] up to date.
pub fn extract_shapes(
    mut extracted: ResMut<ExtractedShapes>,
    shapes: Extract<
        Query<(
            Entity,
            Ref<Shape>,
            Ref<ShapePose>,
            &ShapeMaterial,
            Option<&Outline>,
            &ChildOf,
            Option<Ref<PlacedConstraints>>,
            Option<&Fur>,
            Option<Ref<BooleanFill>>,
            Option<&PosedStyle>,
            Option<&ViewStyles>,
        )>,
    >,
    materials: Extract<Query<&ShadingMaterial>>,
) {
    let mut seen = 0;
    for (
        entity,
        shape,
        pose,
        material,
        outline,
        parent,
        placed,
        fur,
        boolean,
        posed_style,
        view_styles,
    ) in &shapes
    {
        let base = materials
            .get(material.0)
            .map_or(SceneColor::BLACK, |m| m.base_color);
        let style = match posed_style {
            Some(posed) => ShapeStyle::posed(&shape, posed, outline),
            None => ShapeStyle::of(&shape, base, outline),
        };
        let tint = posed_style
            .zip(view_styles)
            .and_then(|(posed, styles)| view_fill_tint(styles, posed, base));
        seen += 1;
        match extracted.shapes.get_mut(&entity) {
            Some(current) => {
                // What the draws depend on: whether it is filled (and how), the stroke's width.
                let width = |s: &ShapeStyle| {
                    (
                        s.fill.map(|(_, rule)| rule),
                        s.stroke.map(|(w, units, _)| (w, units)),
                    )
                };
                let width_changed = width(&current.style) != width(&style);
                let boolean_changed = boolean.as_ref().is_some_and(|b| b.is_changed());
                if pose.is_changed() || shape.is_changed() || boolean_changed {
                    current.points.clone_from(&pose.points);
                    current.normals.clone_from(&pose.normals);
                    current.bounds = points_bounds(&current.points);
                    current.depth = pose.depth;
                    current.closed = shape.closed;
                    current.region = None;
                    if let Some(b) = &boolean {
                        apply_region(current, b);
                    }
                    current.contour_changed = true;
                }
                if let Some(placed) = placed.as_ref().filter(|p| p.is_changed()) {
                    current.constraints.clone_from(&placed.0);
                    current.contour_changed = true;
                }
                current.geometry_changed |= current.contour_changed || width_changed;
                current.material = material.0;
                current.style = style;
                current.fur = fur.map(|f| f.0.clone());
                current.tint = tint;
            }
            None => {
                let mut new = ExtractedShape {
                    style,
                    closed: shape.closed,
                    points: pose.points.clone(),
                    normals: pose.normals.clone(),
                    bounds: points_bounds(&pose.points),
                    depth: pose.depth,
                    region: None,
                    constraints: placed.map_or(Vec::new(), |p| p.0.clone()),
                    fur: fur.map(|f| f.0.clone()),
                    material: material.0,
                    root: parent.parent(),
                    geometry_changed: true,
                    contour_changed: true,
                    tint,
                };
                if let Some(b) = &boolean {
                    apply_region(&mut new, b);
                }
                extracted.shapes.insert(entity, new);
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

/// Copies each model camera's framing, draw order and tag to its render entity.
pub fn extract_model_views(
    mut commands: Commands,
    cameras: Extract<Query<(RenderEntity, &ModelCamera, &ModelFraming, Option<&FrameTag>)>>,
    roots: Extract<Query<(&DrawOrder, &ModelOrientation, Option<&ModelBounds>)>>,
) {
    for (render_entity, camera, framing, tag) in &cameras {
        let root = roots.get(camera.root).ok();
        let draw_order = root.map_or(Vec::new(), |(o, _, _)| o.0.clone());
        let depth_range = root
            .and_then(|(_, o, b)| b.map(|b| (o.0.basis().depth(b.0.center), b.0.radius)))
            .unwrap_or((0.0, 1.0));
        commands.entity(render_entity).insert(ExtractedModelView {
            draw_order,
            framing: framing.0,
            tag: tag.map_or(0, |t| t.0),
            output: camera.output,
            straight_alpha: camera.straight_alpha,
            depth_range,
        });
    }
}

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
