//! GPU-side data layouts of the shape pass (mirrored in `shaders/shape.wgsl`).

use bevy::math::Vec2;
use bevy::render::mesh::VertexBufferLayout;
use bevy::render::render_resource::{ShaderType, VertexFormat, VertexStepMode};

/// The view's map from model units to clip space: `clip = (p − center)·scale + offset·pixel`.
#[derive(Clone, Copy, Debug, Default, ShaderType)]
#[repr(C)]
pub struct GpuViewTransform {
    /// Model point at the viewport centre.
    pub center: Vec2,
    /// Clip units per model unit (`2·pixels_per_unit / size`).
    pub scale: Vec2,
    /// Clip units per pixel (`2 / size`).
    pub pixel: Vec2,
    /// 1 when the target stores sRGB-encoded values and the shader must encode.
    pub encode_srgb: f32,
    /// Keeps the struct 16-byte aligned.
    pub padding: f32,
}

/// A shape's colours, linear RGBA with straight alpha.
#[derive(Clone, Copy, Debug, Default, PartialEq, ShaderType)]
#[repr(C)]
pub struct GpuShapeStyle {
    /// Fill colour.
    pub fill: bevy::math::Vec4,
    /// Stroke colour.
    pub stroke: bevy::math::Vec4,
}

/// One vertex: a model-space point and an offset from it in pixels.
pub type GpuVertex = [f32; 4];

/// The vertex buffer layout of [`GpuVertex`]: position at location 0, offset at 1.
pub fn vertex_layout() -> VertexBufferLayout {
    VertexBufferLayout::from_vertex_formats(
        VertexStepMode::Vertex,
        [VertexFormat::Float32x2, VertexFormat::Float32x2],
    )
}
