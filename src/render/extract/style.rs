//! How a shape is painted, as the shape pass reads it: its fill and stroke
//! (linear colours), from its material and outline or its per-view style.

use crate::model::{Outline, PosedStyle, Shape};
use crate::scene::color::Color as SceneColor;
use crate::scene::format::{FillRule, StrokeUnits};
use bevy::math::Vec4;
use bevy::prelude::*;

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

impl ShapeStyle {
    /// The style painted at `opacity` (in [0, 1]): its fill's and stroke's
    /// alphas times it.
    pub fn at_opacity(mut self, opacity: f64) -> Self {
        let a = opacity.clamp(0.0, 1.0) as f32;
        if a < 1.0 {
            if let Some((colour, _)) = &mut self.fill {
                colour.w *= a;
            }
            if let Some((_, _, colour)) = &mut self.stroke {
                colour.w *= a;
            }
        }
        self
    }
}

/// Linear RGBA of a scene colour (sRGB bytes).
pub fn linear(c: SceneColor) -> Vec4 {
    let l = Color::srgba_u8(c.r, c.g, c.b, c.a).to_linear();
    Vec4::new(l.red, l.green, l.blue, l.alpha)
}
