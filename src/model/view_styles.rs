//! Per-key-view styles: each view's paint of a shape resolved from the
//! scene (its `styles`, falling back to the shape's own fill and outline),
//! and the style posed at the model's orientation with the contour's
//! weights ([`crate::math::view_style`]).
//!
//! Only shapes whose scene entry has `styles` get a [`ViewStyles`]; every
//! other shape keeps the one style of its material and outline, untouched.

use super::components::{ModelOrientation, ModelSpace, Shape};
use crate::math::DVec3;
use crate::math::view_style::{ViewStyle, blend_view_styles};
use crate::scene::color::{Color, srgb_to_linear};
use crate::scene::format::{SceneDef, ShapeDef};
use bevy::prelude::*;

/// Width in pixels of an open curve that has no outline of its own.
pub const OPEN_CURVE_WIDTH: f32 = 2.0;

/// The paint of a shape that has per-view styles (or whose twin has) in
/// each style slot: each key view's, in view order, then its twin's,
/// linear light (on the shape).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct ViewStyles(pub Vec<ViewStyle>);

/// The style of a shape with [`ViewStyles`] at the current orientation
/// (computed).
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct PosedStyle(pub ViewStyle);

/// The linear RGB of a colour and its alpha in [0, 1].
fn linear(c: Color) -> (DVec3, f64) {
    (
        DVec3::new(
            srgb_to_linear(c.r),
            srgb_to_linear(c.g),
            srgb_to_linear(c.b),
        ),
        f64::from(c.a) / 255.0,
    )
}

/// The shape's own paint, before opacity: its fill colour, whether it is
/// filled (closed and `filled`, or open and `open_fill`), its stroke colour
/// and width, and whether it is stroked (by its outline, or, for an open
/// curve with neither, [`OPEN_CURVE_WIDTH`] pixels in the base colour) —
/// the renderer's single style.
pub fn own_paint(shape: &ShapeDef, base: Color) -> (Color, bool, Color, f64, bool) {
    let filled = shape.paints_fill();
    let (stroke, width, stroked) = match &shape.outline {
        Some(o) => (o.color, o.width, true),
        None if !filled => (base, f64::from(OPEN_CURVE_WIDTH), true),
        None => (base, 0.0, false),
    };
    (base, filled, stroke, width, stroked)
}

/// Each view's style of `shape` (one per view of `scene`), or `None` when
/// the shape has no per-view style. `base` is its material's colour. In a
/// view, a field its style leaves out is the shape's own; an opacity is
/// the one given (else 1 where the shape paints that part, 0 where not)
/// times its colour's alpha.
pub fn resolve_view_styles(scene: &SceneDef, shape: &ShapeDef, base: Color) -> Option<ViewStyles> {
    if shape.styles.is_empty() {
        return None;
    }
    Some(ViewStyles(view_paints(scene, shape, base)))
}

/// Each view's style of `shape`, its own paint where its `styles` are silent.
fn view_paints(scene: &SceneDef, shape: &ShapeDef, base: Color) -> Vec<ViewStyle> {
    let (own_fill, filled, own_stroke, own_width, stroked) = own_paint(shape, base);
    let on = |b: bool| if b { 1.0 } else { 0.0 };
    scene
        .views
        .iter()
        .map(|view| {
            let def = shape.styles.get(&view.name).cloned().unwrap_or_default();
            let (fill, fill_alpha) = linear(def.fill.unwrap_or(own_fill));
            let (stroke, stroke_alpha) = linear(def.stroke.unwrap_or(own_stroke));
            ViewStyle {
                fill,
                fill_opacity: def.fill_opacity.unwrap_or(on(filled)) * fill_alpha,
                stroke,
                stroke_opacity: def.stroke_opacity.unwrap_or(on(stroked)) * stroke_alpha,
                stroke_width: def.stroke_width.unwrap_or(own_width),
            }
        })
        .collect()
}

/// The style slots of shape `s` of a checked scene (see
/// [`crate::math::orientation_space::OrientationSpace::style_weights`]):
/// its style in each view, then, in a symmetric scene, its twin's (shown at
/// the mirrors, where the twin's drawing is), or `None` when neither has
/// per-view styles.
pub fn resolve_shape_styles(
    scene: &SceneDef,
    parsed: &crate::scene::validate::ParsedScene,
    s: usize,
) -> Option<ViewStyles> {
    let base = |i: usize| {
        parsed
            .shapes
            .get(i)
            .and_then(|p| scene.materials.get(p.material))
            .map(|m| m.base_color)
    };
    let shape = scene.shapes.get(s)?;
    let twin = parsed
        .pairing
        .as_ref()
        .map(|p| p.twins.shape(s))
        .filter(|&t| t != s && t < scene.shapes.len());
    let twin_styled = twin.is_some_and(|t| !scene.shapes[t].styles.is_empty());
    if shape.styles.is_empty() && !twin_styled {
        return None;
    }
    let mut slots = view_paints(scene, shape, base(s)?);
    if let Some(t) = twin {
        slots.extend(view_paints(scene, &scene.shapes[t], base(t)?));
    }
    Some(ViewStyles(slots))
}

/// Poses the [`ViewStyles`] of every root whose orientation or space
/// changed into [`PosedStyle`]s, with each shape's key-view weights.
pub fn pose_view_styles(
    mut commands: Commands,
    roots: Query<(Ref<ModelOrientation>, Ref<ModelSpace>)>,
    mut shapes: Query<(&ViewStyles, Option<&mut PosedStyle>), With<Shape>>,
) {
    for (orientation, model) in &roots {
        if !orientation.is_changed() && !model.is_changed() {
            continue;
        }
        let blend = model.space.blend_at(orientation.0);
        for (s, &entity) in model.shapes.iter().enumerate() {
            let Ok((styles, current)) = shapes.get_mut(entity) else {
                continue;
            };
            let weights = model.space.style_weights(s, &blend);
            let posed = blend_view_styles(&styles.0, &weights);
            match current {
                Some(mut current) => {
                    current.set_if_neq(PosedStyle(posed));
                }
                None => {
                    commands.entity(entity).insert(PosedStyle(posed));
                }
            }
        }
    }
}
