//! GPU resources of the shape pass: per-shape vertex buffers (rebuilt only
//! when a shape's geometry changed), the style buffer (rewritten only when a
//! colour changed or shapes came or went), and per view the transform, the
//! bind group, the stencil texture and the pipelines.

use super::extract::{ExtractedModelView, ExtractedShape, ExtractedShapes};
use super::gpu::{GpuShapeStyle, GpuVertex, GpuViewTransform};
use super::pipelines::{PipelineKey, STENCIL_FORMAT, ShapePipelineIds, ShapePipelines};
use crate::math::DVec2;
use crate::math::polygon::{bounding_box, fan_triangles};
use crate::math::stroke::{MITER_LIMIT, stroke_triangles};
use crate::scene::format::FillRule;
use bevy::ecs::entity::EntityHashMap;
use bevy::math::{Vec2, Vec4};
use bevy::prelude::*;
use bevy::render::render_resource::{
    BindGroup, BindGroupEntries, Buffer, BufferInitDescriptor, BufferUsages, Extent3d,
    PipelineCache, StorageBuffer, TextureDescriptor, TextureDimension, TextureUsages,
    UniformBuffer,
};
use bevy::render::renderer::{RenderDevice, RenderQueue};
use bevy::render::texture::{CachedTexture, TextureCache};
use bevy::render::view::{Msaa, ViewTarget};
use std::ops::Range;

/// A shape's vertex buffer and the vertex ranges of its four draws.
pub struct GpuShape {
    /// All the shape's vertices; `None` when it draws nothing.
    pub buffer: Option<Buffer>,
    /// Fan into the stencil.
    pub fan: Range<u32>,
    /// Bounding box of the fill.
    pub cover: Range<u32>,
    /// Stroke triangles.
    pub stroke: Range<u32>,
    /// Bounding box of the stroke.
    pub stroke_clear: Range<u32>,
    /// Which stencil pipeline fills it.
    pub fill_rule: FillRule,
    /// Index of its style in the style buffer (the draw's instance index).
    pub slot: u32,
}

/// The shapes on the GPU.
#[derive(Resource, Default)]
pub struct GpuShapes {
    /// Keyed by main-world entity.
    pub shapes: EntityHashMap<GpuShape>,
    /// One style per shape, indexed by [`GpuShape::slot`].
    pub styles: StorageBuffer<Vec<GpuShapeStyle>>,
    /// Vertex buffers built so far (a measure of re-uploads).
    pub geometry_uploads: u64,
    /// Times the style buffer was rewritten.
    pub style_uploads: u64,
}

/// Per-view resources of the shape pass.
#[derive(Component)]
pub struct ShapeViewResources {
    /// View transform and styles.
    pub bind_group: BindGroup,
    /// The stencil, as many samples as the colour target.
    pub stencil: CachedTexture,
    /// The pipelines for this view's target.
    pub pipelines: ShapePipelineIds,
}

/// Uploads the shapes whose geometry changed and the styles if any changed.
pub fn prepare_shapes(
    mut extracted: ResMut<ExtractedShapes>,
    mut gpu: ResMut<GpuShapes>,
    device: Res<RenderDevice>,
    queue: Res<RenderQueue>,
) {
    let extracted = &mut *extracted;
    let gpu = &mut *gpu;
    gpu.shapes.retain(|e, _| extracted.shapes.contains_key(e));
    let mut restyle = std::mem::take(&mut extracted.removed);
    for (&entity, shape) in extracted.shapes.iter_mut() {
        restyle |= std::mem::take(&mut shape.style_changed);
        if !shape.geometry_changed && gpu.shapes.contains_key(&entity) {
            continue;
        }
        shape.geometry_changed = false;
        let slot = gpu.shapes.get(&entity).map(|g| g.slot);
        restyle |= slot.is_none();
        let built = build_shape(&device, shape, slot.unwrap_or(0));
        gpu.shapes.insert(entity, built);
        gpu.geometry_uploads += 1;
    }
    if !restyle {
        return;
    }
    let mut entities: Vec<Entity> = gpu.shapes.keys().copied().collect();
    entities.sort();
    let mut styles = Vec::with_capacity(entities.len());
    for (slot, entity) in entities.iter().enumerate() {
        let style = &extracted.shapes[entity].style;
        styles.push(GpuShapeStyle {
            fill: style.fill.map_or(Vec4::ZERO, |f| f.0),
            stroke: style.stroke.map_or(Vec4::ZERO, |s| s.1),
        });
        if let Some(g) = gpu.shapes.get_mut(entity) {
            g.slot = slot as u32;
        }
    }
    if styles.is_empty() {
        // A storage binding cannot be empty.
        styles.push(GpuShapeStyle::default());
    }
    gpu.styles.set(styles);
    gpu.styles.write_buffer(&device, &queue);
    gpu.style_uploads += 1;
}

/// The vertices of one shape: fan, cover box, stroke, stroke box.
fn build_shape(device: &RenderDevice, shape: &ExtractedShape, slot: u32) -> GpuShape {
    let mut vertices = Vertices::default();
    let mut fan = 0..0;
    let mut cover = 0..0;
    let mut stroke = 0..0;
    let mut stroke_clear = 0..0;
    let mut fill_rule = FillRule::NonZero;
    let bounds = bounding_box(&shape.points);
    if let (Some((_, rule)), Some((lo, hi)), true) = (
        shape.style.fill,
        bounds,
        shape.closed && shape.points.len() >= 3,
    ) {
        fill_rule = rule;
        fan = vertices.extend(
            fan_triangles(&shape.points)
                .into_iter()
                .map(|p| (p, DVec2::ZERO)),
        );
        cover = vertices.extend(box_triangles(lo, hi).map(|p| (p, DVec2::ZERO)));
    }
    if let (Some((half_width, _)), Some((lo, hi))) = (shape.style.stroke, bounds) {
        let half_width = f64::from(half_width);
        stroke = vertices.extend(
            stroke_triangles(&shape.points, shape.closed, half_width)
                .into_iter()
                .map(|v| (v.position, v.offset)),
        );
        // Stroke vertices lie within MITER_LIMIT half-widths of a contour point.
        let reach = MITER_LIMIT * half_width + 1.0;
        let offsets = box_triangles(DVec2::splat(-reach), DVec2::splat(reach));
        let corners = box_triangles(lo, hi);
        stroke_clear = vertices.extend(corners.into_iter().zip(offsets));
    }
    let buffer = (!vertices.0.is_empty()).then(|| {
        device.create_buffer_with_data(&BufferInitDescriptor {
            label: Some("relief_shape_vertices"),
            contents: bytemuck::cast_slice(&vertices.0),
            usage: BufferUsages::VERTEX,
        })
    });
    GpuShape {
        buffer,
        fan,
        cover,
        stroke,
        stroke_clear,
        fill_rule,
        slot,
    }
}

/// A growing vertex list.
#[derive(Default)]
struct Vertices(Vec<GpuVertex>);

impl Vertices {
    /// Appends (position, pixel offset) pairs; returns their index range.
    fn extend(&mut self, items: impl IntoIterator<Item = (DVec2, DVec2)>) -> Range<u32> {
        let start = self.0.len() as u32;
        self.0.extend(
            items
                .into_iter()
                .map(|(p, o)| [p.x as f32, p.y as f32, o.x as f32, o.y as f32]),
        );
        start..self.0.len() as u32
    }
}

/// The box `lo`–`hi` as two triangles.
fn box_triangles(lo: DVec2, hi: DVec2) -> [DVec2; 6] {
    let (a, b, c, d) = (lo, DVec2::new(hi.x, lo.y), hi, DVec2::new(lo.x, hi.y));
    [a, b, c, a, c, d]
}

/// Per view: the transform, the bind group, the stencil texture and the pipelines.
pub fn prepare_shape_views(
    mut commands: Commands,
    views: Query<(Entity, &ExtractedModelView, &ViewTarget, &Msaa)>,
    gpu: Res<GpuShapes>,
    mut pipelines: ResMut<ShapePipelines>,
    pipeline_cache: Res<PipelineCache>,
    mut texture_cache: ResMut<TextureCache>,
    device: Res<RenderDevice>,
    queue: Res<RenderQueue>,
) {
    let Some(styles) = gpu.styles.binding() else {
        return;
    };
    for (entity, view, target, msaa) in &views {
        let size = target.main_texture().size();
        let (w, h) = (size.width.max(1) as f32, size.height.max(1) as f32);
        let ppu = view.framing.pixels_per_unit as f32;
        let format = target.main_texture_format();
        let mut transform = UniformBuffer::from(GpuViewTransform {
            center: Vec2::new(view.framing.center.x as f32, view.framing.center.y as f32),
            scale: Vec2::new(2.0 * ppu / w, 2.0 * ppu / h),
            pixel: Vec2::new(2.0 / w, 2.0 / h),
            encode_srgb: if format.is_srgb() { 0.0 } else { 1.0 },
            padding: 0.0,
        });
        transform.write_buffer(&device, &queue);
        let Some(transform) = transform.binding() else {
            continue;
        };
        let layout = pipeline_cache.get_bind_group_layout(&pipelines.layout);
        let bind_group = device.create_bind_group(
            "relief_shape_bind_group",
            &layout,
            &BindGroupEntries::sequential((transform, styles.clone())),
        );
        let stencil = texture_cache.get(
            &device,
            TextureDescriptor {
                label: Some("relief_shape_stencil"),
                size: Extent3d {
                    width: size.width,
                    height: size.height,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: msaa.samples(),
                dimension: TextureDimension::D2,
                format: STENCIL_FORMAT,
                usage: TextureUsages::RENDER_ATTACHMENT,
                view_formats: &[],
            },
        );
        let key = PipelineKey {
            format,
            samples: msaa.samples(),
        };
        commands.entity(entity).insert(ShapeViewResources {
            bind_group,
            stencil,
            pipelines: pipelines.ids(&pipeline_cache, key),
        });
    }
}
