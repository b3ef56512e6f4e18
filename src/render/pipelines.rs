//! The pipelines of the shape pass, one set per (target format, sample count).
//!
//! Fills are drawn stencil-then-cover: the contour's triangles (the halving
//! decomposition, `math::polygon::halving_triangle`) are drawn
//! into the stencil only, incrementing on counter-clockwise and decrementing
//! on clockwise triangles (non-zero rule: the stencil ends as the winding
//! number, mod 256) or inverting (even-odd rule: non-zero where the winding
//! is odd); then the bounding box is drawn where the stencil is non-zero,
//! painting the fill and zeroing the stencil for the next shape. Strokes are
//! drawn where the stencil is zero and raise it, so every sample is painted
//! once even where stroke triangles overlap; a quad over the stroke then
//! zeroes the stencil again. With MSAA the stencil is per sample, so both
//! fills and strokes come out antialiased. The cover's fragments are shaded
//! (normal field → reference sphere, `shade_fragment`). A shape's fill
//! triangles and stroke are read by the vertex shader from its samples in
//! the contour buffer (`fill_vertex_pulled`, `stroke_segment_vertex`,
//! `stroke_join_vertex`), its boxes from its record (no vertex buffer); a
//! boolean shape's region, which is not in that buffer, is triangulated
//! and stroked on the CPU.

use super::gpu::{GpuViewTransform, fur_vertex_layout, vertex_layout};
use super::shading::shared_layout;
use bevy::platform::collections::HashMap;
use bevy::prelude::*;
use bevy::render::render_resource::binding_types::{
    sampler, storage_buffer_read_only, texture_2d_array, uniform_buffer,
};
use bevy::render::render_resource::{
    BindGroupLayoutDescriptor, BindGroupLayoutEntries, BlendState, CachedRenderPipelineId,
    ColorTargetState, ColorWrites, CompareFunction, DepthStencilState, FragmentState,
    MultisampleState, PipelineCache, PrimitiveState, RenderPipelineDescriptor, SamplerBindingType,
    ShaderStages, StencilFaceState, StencilOperation, StencilState, TextureFormat,
    TextureSampleType, VertexState,
};

/// The stencil buffer's format.
pub const STENCIL_FORMAT: TextureFormat = TextureFormat::Stencil8;

/// What the pipelines depend on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PipelineKey {
    /// The view's main texture format.
    pub format: TextureFormat,
    /// MSAA samples per pixel.
    pub samples: u32,
}

/// The pipeline ids for one key.
#[derive(Clone, Copy, Debug)]
pub struct ShapePipelineIds {
    /// Fan into the stencil, non-zero rule.
    pub stencil_non_zero: CachedRenderPipelineId,
    /// Fan into the stencil, even-odd rule.
    pub stencil_even_odd: CachedRenderPipelineId,
    /// Fill triangles pulled from the contour buffer into the stencil, non-zero rule.
    pub pulled_non_zero: CachedRenderPipelineId,
    /// Fill triangles pulled from the contour buffer into the stencil, even-odd rule.
    pub pulled_even_odd: CachedRenderPipelineId,
    /// Fill colour where the stencil is set, over the record's box; clears it.
    pub cover: CachedRenderPipelineId,
    /// Stroke colour where the stencil is clear; sets it (a boolean
    /// region's stroke, from its vertex buffer).
    pub stroke: CachedRenderPipelineId,
    /// The same, the stroke's segments read from the contour buffer.
    pub stroke_segments: CachedRenderPipelineId,
    /// The same, its round joins and caps (one triangle per sample, cut
    /// to the disc per MSAA sample).
    pub stroke_joins: CachedRenderPipelineId,
    /// Clears the stencil under a stroke (the record's box grown by the
    /// stroke's reach).
    pub stroke_clear: CachedRenderPipelineId,
    /// Fur strands, blended, the stencil untouched.
    pub fur: CachedRenderPipelineId,
}

/// The shader, the bind group layouts and the pipelines queued so far.
#[derive(Resource)]
pub struct ShapePipelines {
    /// Group 0: view transform, normal fields, reference spheres, two samplers.
    pub view_layout: BindGroupLayoutDescriptor,
    shader: Handle<Shader>,
    ids: HashMap<PipelineKey, ShapePipelineIds>,
}

impl ShapePipelines {
    /// Pipelines drawing with `shader`.
    pub fn new(shader: Handle<Shader>) -> Self {
        let view_layout = BindGroupLayoutDescriptor::new(
            "relief_shape_view_layout",
            &BindGroupLayoutEntries::sequential(
                ShaderStages::VERTEX_FRAGMENT,
                (
                    uniform_buffer::<GpuViewTransform>(false),
                    storage_buffer_read_only::<Vec<bevy::math::Vec4>>(false),
                    texture_2d_array(TextureSampleType::Float { filterable: true }),
                    sampler(SamplerBindingType::Filtering),
                    sampler(SamplerBindingType::Filtering),
                ),
            ),
        );
        Self {
            view_layout,
            shader,
            ids: HashMap::default(),
        }
    }

    /// The pipelines for `key`, queued on first use.
    pub fn ids(&mut self, cache: &PipelineCache, key: PipelineKey) -> ShapePipelineIds {
        if let Some(ids) = self.ids.get(&key) {
            return *ids;
        }
        let face = |compare, pass_op| StencilFaceState {
            compare,
            fail_op: StencilOperation::Keep,
            depth_fail_op: StencilOperation::Keep,
            pass_op,
        };
        let always = CompareFunction::Always;
        let set = CompareFunction::NotEqual;
        let clear = CompareFunction::Equal;
        let queue = |label: &'static str, vertex, front, back, fragment: Option<&'static str>| {
            cache.queue_render_pipeline(self.descriptor(key, label, vertex, front, back, fragment))
        };
        let mut fur = self.descriptor(
            key,
            "relief_fur",
            "fur_vertex",
            face(always, StencilOperation::Keep),
            face(always, StencilOperation::Keep),
            Some("fur_fragment"),
        );
        fur.vertex.buffers = vec![fur_vertex_layout()];
        // Vertices read from the contour buffer and the records: no vertex buffer.
        let pulled = |label, vertex, front, back, fragment| {
            let mut d = self.descriptor(key, label, vertex, front, back, fragment);
            d.vertex.buffers = Vec::new();
            cache.queue_render_pipeline(d)
        };
        let ids = ShapePipelineIds {
            stencil_non_zero: queue(
                "relief_stencil_non_zero",
                "fill_vertex",
                face(always, StencilOperation::IncrementWrap),
                face(always, StencilOperation::DecrementWrap),
                None,
            ),
            stencil_even_odd: queue(
                "relief_stencil_even_odd",
                "fill_vertex",
                face(always, StencilOperation::Invert),
                face(always, StencilOperation::Invert),
                None,
            ),
            pulled_non_zero: pulled(
                "relief_pulled_fan_non_zero",
                "fill_vertex_pulled",
                face(always, StencilOperation::IncrementWrap),
                face(always, StencilOperation::DecrementWrap),
                None,
            ),
            pulled_even_odd: pulled(
                "relief_pulled_fan_even_odd",
                "fill_vertex_pulled",
                face(always, StencilOperation::Invert),
                face(always, StencilOperation::Invert),
                None,
            ),
            cover: pulled(
                "relief_cover",
                "cover_vertex",
                face(set, StencilOperation::Zero),
                face(set, StencilOperation::Zero),
                Some("shade_fragment"),
            ),
            stroke: queue(
                "relief_stroke",
                "stroke_vertex",
                face(clear, StencilOperation::IncrementClamp),
                face(clear, StencilOperation::IncrementClamp),
                Some("color_fragment"),
            ),
            stroke_segments: pulled(
                "relief_stroke_segments",
                "stroke_segment_vertex",
                face(clear, StencilOperation::IncrementClamp),
                face(clear, StencilOperation::IncrementClamp),
                Some("color_fragment"),
            ),
            stroke_joins: pulled(
                "relief_stroke_joins",
                "stroke_join_vertex",
                face(clear, StencilOperation::IncrementClamp),
                face(clear, StencilOperation::IncrementClamp),
                Some("join_fragment"),
            ),
            stroke_clear: pulled(
                "relief_stroke_clear",
                "stroke_clear_vertex",
                face(set, StencilOperation::Zero),
                face(set, StencilOperation::Zero),
                None,
            ),
            fur: cache.queue_render_pipeline(fur),
        };
        self.ids.insert(key, ids);
        ids
    }

    /// A pipeline drawing triangles with stencil faces `front`/`back`
    /// (reference 0), painting with fragment entry point `paint` (none:
    /// stencil only).
    fn descriptor(
        &self,
        key: PipelineKey,
        label: &'static str,
        vertex_entry: &'static str,
        front: StencilFaceState,
        back: StencilFaceState,
        paint: Option<&'static str>,
    ) -> RenderPipelineDescriptor {
        RenderPipelineDescriptor {
            label: Some(label.into()),
            layout: vec![self.view_layout.clone(), shared_layout()],
            vertex: VertexState {
                shader: self.shader.clone(),
                shader_defs: Vec::new(),
                entry_point: Some(vertex_entry.into()),
                buffers: vec![vertex_layout()],
            },
            // No culling: clockwise fill triangles count too.
            primitive: PrimitiveState::default(),
            depth_stencil: Some(DepthStencilState {
                format: STENCIL_FORMAT,
                depth_write_enabled: None,
                depth_compare: None,
                stencil: StencilState {
                    front,
                    back,
                    read_mask: 0xff,
                    write_mask: 0xff,
                },
                bias: default(),
            }),
            multisample: MultisampleState {
                count: key.samples,
                mask: !0,
                alpha_to_coverage_enabled: false,
            },
            fragment: Some(FragmentState {
                shader: self.shader.clone(),
                shader_defs: Vec::new(),
                entry_point: Some(paint.unwrap_or("color_fragment").into()),
                targets: vec![Some(ColorTargetState {
                    format: key.format,
                    blend: paint.map(|_| BlendState::ALPHA_BLENDING),
                    write_mask: if paint.is_some() {
                        ColorWrites::ALL
                    } else {
                        ColorWrites::empty()
                    },
                })],
            }),
            ..default()
        }
    }
}
