//! Copying what the shape pass draws from the main world, only when it changed.
//!
//! Each frame the extract systems compare every shape's style (colours,
//! stroke width, fill rule: a few bytes) with what the render world holds,
//! and copy its posed contour only when [`ShapePose`] changed or the shape is
//! new; per view they copy the framing and the draw order (one entity per
//! visible shape).

use crate::math::DVec2;
use crate::math::framing::Framing;
use crate::model::{DrawOrder, Outline, ShadingMaterial, Shape, ShapeMaterial, ShapePose};
use crate::scene::color::Color as SceneColor;
use crate::scene::format::FillRule;
use crate::view::{FrameTag, ModelCamera, ModelFraming};
use bevy::ecs::entity::EntityHashMap;
use bevy::math::Vec4;
use bevy::prelude::*;
use bevy::render::Extract;
use bevy::render::sync_world::RenderEntity;

/// Width in pixels of an open curve that has no outline of its own.
pub const OPEN_CURVE_WIDTH: f32 = 2.0;

/// How a shape is painted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShapeStyle {
    /// Fill colour (linear RGBA) and rule; `None` when the inside is not painted.
    pub fill: Option<(Vec4, FillRule)>,
    /// Stroke half-width in pixels and colour (linear RGBA); `None`: no stroke.
    pub stroke: Option<(f32, Vec4)>,
}

impl ShapeStyle {
    /// The style of a shape: closed and filled shapes are filled with their
    /// material's base colour; an outline strokes any shape; an open curve
    /// without one is stroked [`OPEN_CURVE_WIDTH`] pixels wide in the base colour.
    pub fn of(shape: &Shape, base: SceneColor, outline: Option<&Outline>) -> Self {
        let fill = (shape.closed && shape.filled).then(|| (linear(base), shape.fill_rule));
        let stroke = match outline {
            Some(o) if o.width > 0.0 => Some((0.5 * o.width, linear(o.color))),
            Some(_) => None,
            None if !shape.closed => Some((0.5 * OPEN_CURVE_WIDTH, linear(base))),
            None => None,
        };
        Self { fill, stroke }
    }
}

/// Linear RGBA of a scene colour (sRGB bytes).
fn linear(c: SceneColor) -> Vec4 {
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
    /// The contour or stroke width changed since the last upload.
    pub geometry_changed: bool,
    /// The colours changed since the last upload.
    pub style_changed: bool,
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
        )>,
    >,
    materials: Extract<Query<&ShadingMaterial>>,
) {
    let mut seen = 0;
    for (entity, shape, pose, material, outline) in &shapes {
        let base = materials
            .get(material.0)
            .map_or(SceneColor::BLACK, |m| m.base_color);
        let style = ShapeStyle::of(&shape, base, outline);
        seen += 1;
        match extracted.shapes.get_mut(&entity) {
            Some(current) => {
                let width_changed = current.style.stroke.map(|s| s.0) != style.stroke.map(|s| s.0);
                if pose.is_changed() || shape.is_changed() || width_changed {
                    current.points.clone_from(&pose.points);
                    current.closed = shape.closed;
                    current.geometry_changed = true;
                }
                if current.style != style {
                    current.style = style;
                    current.style_changed = true;
                }
            }
            None => {
                extracted.shapes.insert(
                    entity,
                    ExtractedShape {
                        style,
                        closed: shape.closed,
                        points: pose.points.clone(),
                        geometry_changed: true,
                        style_changed: true,
                    },
                );
            }
        }
    }
    if seen != extracted.shapes.len() {
        extracted.shapes.retain(|e, _| shapes.contains(*e));
        extracted.removed = true;
    }
}

/// Copies each model camera's framing, draw order and tag to its render entity.
pub fn extract_model_views(
    mut commands: Commands,
    cameras: Extract<Query<(RenderEntity, &ModelCamera, &ModelFraming, Option<&FrameTag>)>>,
    roots: Extract<Query<&DrawOrder>>,
) {
    for (render_entity, camera, framing, tag) in &cameras {
        let draw_order = roots.get(camera.root).map_or(Vec::new(), |o| o.0.clone());
        commands.entity(render_entity).insert(ExtractedModelView {
            draw_order,
            framing: framing.0,
            tag: tag.map_or(0, |t| t.0),
        });
    }
}
