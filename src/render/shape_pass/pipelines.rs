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
//! (normal field → reference sphere, `shade_fragment`), by one of several
//! cover pipelines, each compiled for one kind of shape ([`CoverKind`]). A shape's fill
//! triangles and stroke are read by the vertex shader from its samples in
//! the contour buffer (`fill_vertex_pulled`, `stroke_segment_vertex`,
//! `stroke_join_vertex`), its boxes from its record (no vertex buffer); a
//! boolean shape's region, which is not in that buffer, is triangulated
//! and stroked on the CPU.

use crate::render::gpu::{
    FLAG_NEAREST, FLAG_PER_PIXEL, FLAG_SCREEN_HATCH, FLAG_TINTED, GpuShapeRecord, GpuViewTransform,
    fur_vertex_layout, vertex_layout,
};
use crate::render::shading::shared_layout;
use crate::scene::format::FillRule;
use crate::view::ViewOutput;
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
use bevy::shader::ShaderDefVal;

/// The stencil buffer's format.
pub const STENCIL_FORMAT: TextureFormat = TextureFormat::Stencil8;

/// What the pipelines depend on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PipelineKey {
    /// The view's main texture format.
    pub format: TextureFormat,
    /// MSAA samples per pixel.
    pub samples: u32,
    /// What the view draws: the picture, its normal map or its depth map.
    pub output: ViewOutput,
}

impl PipelineKey {
    /// The shader defs of what the view draws (a branch on the view's
    /// uniform would make a software rasteriser run every output's path):
    /// `OUTPUT_NORMALS`, `OUTPUT_DEPTH`, and `ENCODE_SRGB` where the
    /// target stores sRGB-encoded values and does not encode them itself.
    pub fn shader_defs(self) -> Vec<&'static str> {
        let mut defs = Vec::new();
        if !self.format.is_srgb() {
            defs.push("ENCODE_SRGB");
        }
        match self.output {
            ViewOutput::Color => {}
            ViewOutput::Normals { .. } => defs.push("OUTPUT_NORMALS"),
            ViewOutput::Depth => defs.push("OUTPUT_DEPTH"),
        }
        defs
    }
}

/// Which cover pipeline paints a shape: `shade_fragment` compiled with only
/// the path this kind of shape takes. A branch on per-shape data is
/// divergent to the shader compiler; a software rasteriser (lavapipe) then
/// runs every side of it for every fragment, so one general cover made a
/// solid fill pay for the grid lookup, two sphere reads and the hatching.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CoverKind {
    /// No sphere: the fill colour (its normals, in a normal or depth map,
    /// by eq. 1–3 per fragment).
    pub flat: bool,
    /// Normals by eq. 1–3 per fragment, not from the grid.
    pub per_pixel: bool,
    /// The sphere read with nearest sampling (cel).
    pub nearest: bool,
    /// Screen-space hatching over the sphere's tone.
    pub screen_hatch: bool,
    /// The sphere tinted by its derivative: a view's own fill colour.
    pub tinted: bool,
}

impl CoverKind {
    /// The kind of the shape with this record in a view drawing `output`.
    /// A normal or depth map reads no sphere: only where its normals come
    /// from counts.
    pub fn of(record: &GpuShapeRecord, output: ViewOutput) -> Self {
        if output != ViewOutput::Color {
            return Self {
                flat: false,
                per_pixel: record.layer < 0 || record.flags & FLAG_PER_PIXEL != 0,
                nearest: false,
                screen_hatch: false,
                tinted: false,
            };
        }
        if record.layer < 0 {
            return Self {
                flat: true,
                per_pixel: true,
                nearest: false,
                screen_hatch: false,
                tinted: false,
            };
        }
        Self {
            flat: false,
            per_pixel: record.flags & FLAG_PER_PIXEL != 0,
            nearest: record.flags & FLAG_NEAREST != 0,
            screen_hatch: record.flags & FLAG_SCREEN_HATCH != 0,
            tinted: record.flags & FLAG_TINTED != 0 && record.flags & FLAG_SCREEN_HATCH == 0,
        }
    }

    /// Every kind a record can have in a view drawing `output`.
    pub fn all(output: ViewOutput) -> Vec<Self> {
        let mut kinds: Vec<Self> = Vec::new();
        for (layer, flags) in std::iter::once((-1, 0)).chain((0..16).map(|f| (0, f))) {
            let record = GpuShapeRecord {
                layer,
                flags,
                ..default()
            };
            let kind = Self::of(&record, output);
            if !kinds.contains(&kind) {
                kinds.push(kind);
            }
        }
        kinds
    }

    /// The shader defs that select this kind's path in `shade_fragment`.
    pub fn shader_defs(self) -> Vec<&'static str> {
        [
            (self.flat, "COVER_FLAT"),
            (self.per_pixel, "COVER_PER_PIXEL"),
            (self.nearest, "COVER_NEAREST"),
            (self.screen_hatch, "COVER_SCREEN_HATCH"),
            (self.tinted, "COVER_TINTED"),
        ]
        .into_iter()
        .filter_map(|(on, name)| on.then_some(name))
        .collect()
    }
}

/// A stencil face that compares with `compare` against the reference (0)
/// and does `pass_op` where it passes.
fn face(compare: CompareFunction, pass_op: StencilOperation) -> StencilFaceState {
    StencilFaceState {
        compare,
        fail_op: StencilOperation::Keep,
        depth_fail_op: StencilOperation::Keep,
        pass_op,
    }
}

/// Where a pipeline's vertices come from.
enum Vertices {
    /// The shape's vertex buffer (a boolean region's).
    Buffer,
    /// Read from the contour buffer and the records: no vertex buffer.
    Pulled,
    /// The fur's strand vertices.
    Strands,
}

/// How one of a key's pipelines draws: its label, vertex entry point,
/// stencil faces (reference 0), fragment entry point (none: stencil
/// only) and vertices.
struct DrawSpec {
    label: &'static str,
    vertex: &'static str,
    front: StencilFaceState,
    back: StencilFaceState,
    paint: Option<&'static str>,
    vertices: Vertices,
}

impl DrawSpec {
    /// Fill triangles into the stencil only: counting the winding number,
    /// up on counter-clockwise and down on clockwise triangles (non-zero
    /// rule), or inverting (even-odd rule).
    fn fill(label: &'static str, vertex: &'static str, rule: FillRule, vertices: Vertices) -> Self {
        let always = CompareFunction::Always;
        let (front, back) = match rule {
            FillRule::NonZero => (
                face(always, StencilOperation::IncrementWrap),
                face(always, StencilOperation::DecrementWrap),
            ),
            FillRule::EvenOdd => (
                face(always, StencilOperation::Invert),
                face(always, StencilOperation::Invert),
            ),
        };
        Self {
            label,
            vertex,
            front,
            back,
            paint: None,
            vertices,
        }
    }

    /// Stroke colour (fragment entry point `paint`) where the stencil is
    /// clear; sets it.
    fn stroke(
        label: &'static str,
        vertex: &'static str,
        paint: &'static str,
        vertices: Vertices,
    ) -> Self {
        let clear = face(CompareFunction::Equal, StencilOperation::IncrementClamp);
        Self {
            label,
            vertex,
            front: clear,
            back: clear,
            paint: Some(paint),
            vertices,
        }
    }

    /// Clears the stencil under a stroke (the record's box grown by the
    /// stroke's reach).
    fn stroke_clear() -> Self {
        let set = face(CompareFunction::NotEqual, StencilOperation::Zero);
        Self {
            label: "relief_stroke_clear",
            vertex: "stroke_clear_vertex",
            front: set,
            back: set,
            paint: None,
            vertices: Vertices::Pulled,
        }
    }

    /// Fur strands, blended, the stencil untouched.
    fn fur() -> Self {
        let keep = face(CompareFunction::Always, StencilOperation::Keep);
        Self {
            label: "relief_fur",
            vertex: "fur_vertex",
            front: keep,
            back: keep,
            paint: Some("fur_fragment"),
            vertices: Vertices::Strands,
        }
    }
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
    covers: HashMap<(PipelineKey, CoverKind), CachedRenderPipelineId>,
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
            covers: HashMap::default(),
        }
    }

    /// The pipelines for `key`, queued on first use.
    pub fn ids(&mut self, cache: &PipelineCache, key: PipelineKey) -> ShapePipelineIds {
        if let Some(ids) = self.ids.get(&key) {
            return *ids;
        }
        let queue = |spec: DrawSpec| self.queue(cache, key, spec);
        let (non_zero, even_odd) = (FillRule::NonZero, FillRule::EvenOdd);
        let ids = ShapePipelineIds {
            stencil_non_zero: queue(DrawSpec::fill(
                "relief_stencil_non_zero",
                "fill_vertex",
                non_zero,
                Vertices::Buffer,
            )),
            stencil_even_odd: queue(DrawSpec::fill(
                "relief_stencil_even_odd",
                "fill_vertex",
                even_odd,
                Vertices::Buffer,
            )),
            pulled_non_zero: queue(DrawSpec::fill(
                "relief_pulled_fan_non_zero",
                "fill_vertex_pulled",
                non_zero,
                Vertices::Pulled,
            )),
            pulled_even_odd: queue(DrawSpec::fill(
                "relief_pulled_fan_even_odd",
                "fill_vertex_pulled",
                even_odd,
                Vertices::Pulled,
            )),
            stroke: queue(DrawSpec::stroke(
                "relief_stroke",
                "stroke_vertex",
                "color_fragment",
                Vertices::Buffer,
            )),
            stroke_segments: queue(DrawSpec::stroke(
                "relief_stroke_segments",
                "stroke_segment_vertex",
                "color_fragment",
                Vertices::Pulled,
            )),
            stroke_joins: queue(DrawSpec::stroke(
                "relief_stroke_joins",
                "stroke_join_vertex",
                "join_fragment",
                Vertices::Pulled,
            )),
            stroke_clear: queue(DrawSpec::stroke_clear()),
            fur: queue(DrawSpec::fur()),
        };
        self.ids.insert(key, ids);
        ids
    }

    /// Queues the pipeline for `key` that draws as `spec` says.
    fn queue(
        &self,
        cache: &PipelineCache,
        key: PipelineKey,
        spec: DrawSpec,
    ) -> CachedRenderPipelineId {
        let mut d = self.descriptor(
            key,
            spec.label,
            spec.vertex,
            spec.front,
            spec.back,
            spec.paint,
        );
        match spec.vertices {
            Vertices::Buffer => {}
            Vertices::Pulled => d.vertex.buffers = Vec::new(),
            Vertices::Strands => d.vertex.buffers = vec![fur_vertex_layout()],
        }
        cache.queue_render_pipeline(d)
    }

    /// The cover pipeline of `kind` for `key`, queued on first use: the
    /// fill colour where the stencil is set, over the record's box; clears
    /// the stencil.
    pub fn cover(
        &mut self,
        cache: &PipelineCache,
        key: PipelineKey,
        kind: CoverKind,
    ) -> CachedRenderPipelineId {
        if let Some(id) = self.covers.get(&(key, kind)) {
            return *id;
        }
        let set = face(CompareFunction::NotEqual, StencilOperation::Zero);
        let mut d = self.descriptor(
            key,
            "relief_cover",
            "cover_vertex",
            set,
            set,
            Some("shade_fragment"),
        );
        d.vertex.buffers = Vec::new();
        let kind_defs = kind.shader_defs().into_iter().map(ShaderDefVal::from);
        d.vertex.shader_defs.extend(kind_defs.clone());
        if let Some(fragment) = d.fragment.as_mut() {
            fragment.shader_defs.extend(kind_defs);
        }
        let id = cache.queue_render_pipeline(d);
        self.covers.insert((key, kind), id);
        id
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
        let defs: Vec<ShaderDefVal> = key.shader_defs().into_iter().map(Into::into).collect();
        RenderPipelineDescriptor {
            label: Some(label.into()),
            layout: vec![self.view_layout.clone(), shared_layout()],
            vertex: VertexState {
                shader: self.shader.clone(),
                shader_defs: defs.clone(),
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
                shader_defs: defs,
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
