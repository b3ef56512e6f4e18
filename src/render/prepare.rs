//! The shapes on the GPU: per-shape vertex buffers, rebuilt only when a
//! shape's geometry changed, and each shape's slot. The per-view resources
//! are in [`super::shape_views`], the shading data (records, contours,
//! normal fields) in [`super::shading`].

use super::extract::{ExtractedShape, ExtractedShapes};
use super::gpu::GpuVertex;
use crate::math::DVec2;
use crate::math::polygon::{bounding_box, fan_triangles_into};
use crate::math::stroke::{MITER_LIMIT, StrokeScratch, StrokeVertex, stroke_triangles_into};
use crate::scene::format::{FillRule, StrokeUnits};
use bevy::ecs::entity::EntityHashMap;
use bevy::prelude::*;
use bevy::render::render_resource::{Buffer, BufferDescriptor, BufferUsages};
use bevy::render::renderer::{RenderDevice, RenderQueue};
use std::ops::Range;

/// A shape's vertex buffer and the vertex ranges of its four draws.
pub struct GpuShape {
    /// All the shape's vertices (the buffer may be larger); `None` when it
    /// draws nothing.
    pub buffer: Option<Buffer>,
    /// Fan into the stencil: vertices of the buffer, or with `pulled_fan`
    /// the vertex indices of the fan the shader reads from the contour
    /// buffer (3 per triangle).
    pub fan: Range<u32>,
    /// The fan is read from the shape's samples in the contour buffer
    /// (`fan_vertex`): every shape but a boolean one, whose fill is its
    /// region's.
    pub pulled_fan: bool,
    /// Bounding box of the fill.
    pub cover: Range<u32>,
    /// Stroke triangles.
    pub stroke: Range<u32>,
    /// Bounding box of the stroke.
    pub stroke_clear: Range<u32>,
    /// Which stencil pipeline fills it.
    pub fill_rule: FillRule,
    /// Its index in the shape records (the draws' instance index).
    pub slot: u32,
}

/// The shapes on the GPU.
#[derive(Resource, Default)]
pub struct GpuShapes {
    /// Keyed by main-world entity.
    pub shapes: EntityHashMap<GpuShape>,
    /// The entity in each slot.
    pub slots: Vec<Entity>,
    /// Slots were reassigned this frame.
    pub slots_changed: bool,
    /// Shapes whose contour changed this frame (their fields are stale).
    pub changed_contours: Vec<Entity>,
    /// Vertex buffers uploaded so far (a measure of re-uploads).
    pub geometry_uploads: u64,
    /// Vertex buffers created so far (an upload that fits the shape's
    /// buffer writes into it instead).
    pub buffers_created: u64,
    /// Working memory of the vertex building, kept between frames.
    scratch: ShapeScratch,
}

/// Vectors reused from frame to frame, so that rebuilding a shape's
/// vertices allocates nothing once they have held the largest shape.
#[derive(Default)]
struct ShapeScratch {
    vertices: Vertices,
    fan: Vec<DVec2>,
    stroke: Vec<StrokeVertex>,
    stroke_memory: StrokeScratch,
}

/// Uploads the vertex buffers of the shapes whose geometry changed and
/// gives every shape its slot (the instance index of its draws and its
/// index in the shading records).
pub fn prepare_shapes(
    mut extracted: ResMut<ExtractedShapes>,
    mut gpu: ResMut<GpuShapes>,
    device: Res<RenderDevice>,
    queue: Res<RenderQueue>,
) {
    let extracted = &mut *extracted;
    let gpu = &mut *gpu;
    gpu.shapes.retain(|e, _| extracted.shapes.contains_key(e));
    gpu.changed_contours.clear();
    let mut reslot = extracted.removed;
    extracted.removed = false;
    for (&entity, shape) in extracted.shapes.iter_mut() {
        if std::mem::take(&mut shape.contour_changed) {
            gpu.changed_contours.push(entity);
        }
        if !shape.geometry_changed && gpu.shapes.contains_key(&entity) {
            continue;
        }
        shape.geometry_changed = false;
        let old = gpu.shapes.remove(&entity);
        reslot |= old.is_none();
        let mut built = build_shape(&mut gpu.scratch, shape);
        let vertices = &gpu.scratch.vertices.0;
        if let Some(old) = old {
            built.slot = old.slot;
            built.buffer = old.buffer;
        }
        let (buffer, created) = upload(&device, &queue, built.buffer.take(), vertices);
        built.buffer = buffer;
        gpu.buffers_created += u64::from(created);
        gpu.shapes.insert(entity, built);
        gpu.geometry_uploads += 1;
    }
    if reslot {
        let mut entities: Vec<Entity> = gpu.shapes.keys().copied().collect();
        entities.sort();
        for (slot, entity) in entities.iter().enumerate() {
            if let Some(g) = gpu.shapes.get_mut(entity) {
                g.slot = slot as u32;
            }
        }
        gpu.slots = entities;
        gpu.slots_changed = true;
    }
}

/// Bytes of the buffer made for `vertices`: a quarter more than needed, so
/// that a contour growing a little does not need a new buffer.
fn capacity_for(vertices: &[GpuVertex]) -> usize {
    let bytes = std::mem::size_of_val(vertices);
    (bytes + bytes / 4).next_multiple_of(256)
}

/// `vertices` in `buffer` when they fit, else in a new buffer (then
/// `true`); `None` when there are none.
fn upload(
    device: &RenderDevice,
    queue: &RenderQueue,
    buffer: Option<Buffer>,
    vertices: &[GpuVertex],
) -> (Option<Buffer>, bool) {
    if vertices.is_empty() {
        return (None, false);
    }
    let bytes: &[u8] = bytemuck::cast_slice(vertices);
    let (buffer, created) = match buffer {
        Some(b) if b.size() as usize >= bytes.len() => (b, false),
        _ => {
            let b = device.create_buffer(&BufferDescriptor {
                label: Some("relief_shape_vertices"),
                size: capacity_for(vertices) as u64,
                usage: BufferUsages::VERTEX | BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            (b, true)
        }
    };
    queue.write_buffer(&buffer, 0, bytes);
    (Some(buffer), created)
}

/// The vertices of one shape into `scratch.vertices`: fan, cover box,
/// stroke, stroke box. The returned shape has no buffer and slot 0.
fn build_shape(scratch: &mut ShapeScratch, shape: &ExtractedShape) -> GpuShape {
    let ShapeScratch {
        vertices,
        fan: fan_points,
        stroke: stroke_points,
        stroke_memory,
    } = scratch;
    vertices.0.clear();
    let mut fan = 0..0;
    let mut cover = 0..0;
    let mut stroke = 0..0;
    let mut stroke_clear = 0..0;
    let mut fill_rule = FillRule::NonZero;
    let mut pulled_fan = false;
    // The outline: the shape's contour, or a boolean shape's region (closed
    // contours, always non-zero).
    let own = [shape.points.as_slice()];
    let region: Vec<&[DVec2]> = shape
        .region
        .as_ref()
        .map(|r| r.iter().map(Vec::as_slice).collect())
        .unwrap_or_default();
    let (outline, closed): (&[&[DVec2]], bool) = match &shape.region {
        Some(_) => (&region, true),
        None => (&own, shape.closed),
    };
    let bounds = bounding_box_of_all(outline);
    if let (Some((_, rule)), Some((lo, hi))) = (shape.style.fill, bounds) {
        fill_rule = if shape.region.is_some() {
            FillRule::NonZero
        } else {
            rule
        };
        if shape.region.is_none() {
            // The shader pulls the fan (p₀, pᵢ, pᵢ₊₁) from the contour buffer.
            let n = shape.points.len() as u32;
            if n >= 3 {
                fan = 0..3 * (n - 2);
                pulled_fan = true;
            }
        } else {
            fan_points.clear();
            for contour in outline.iter().filter(|c| c.len() >= 3) {
                fan_triangles_into(contour, fan_points);
            }
            if !fan_points.is_empty() {
                fan = vertices.extend(fan_points.iter().map(|&p| (p, DVec2::ZERO)));
            }
        }
        if !fan.is_empty() {
            cover = vertices.extend(box_triangles(lo, hi).map(|p| (p, DVec2::ZERO)));
        }
    }
    if let (Some((half_width, units, _)), Some((lo, hi))) = (shape.style.stroke, bounds) {
        let half_width = f64::from(half_width);
        stroke_points.clear();
        for contour in outline {
            stroke_triangles_into(contour, closed, half_width, stroke_memory, stroke_points);
        }
        // Stroke vertices lie within MITER_LIMIT half-widths of a contour point.
        let reach = MITER_LIMIT * half_width + 1.0;
        let corners = box_triangles(lo, hi);
        match units {
            // Offsets in pixels, placed by the shader: the width holds at any zoom.
            StrokeUnits::Pixels => {
                stroke = vertices.extend(stroke_points.iter().map(|v| (v.position, v.offset)));
                let offsets = box_triangles(DVec2::splat(-reach), DVec2::splat(reach));
                stroke_clear = vertices.extend(corners.into_iter().zip(offsets));
            }
            // Offsets in model units: the stroke scales with the drawing.
            StrokeUnits::Model => {
                stroke = vertices.extend(
                    stroke_points
                        .iter()
                        .map(|v| (v.position + v.offset, DVec2::ZERO)),
                );
                let reach = DVec2::splat(1.01 * MITER_LIMIT * half_width);
                let grown = box_triangles(lo - reach, hi + reach);
                stroke_clear = vertices.extend(grown.map(|p| (p, DVec2::ZERO)));
            }
        }
    }
    GpuShape {
        buffer: None,
        fan,
        pulled_fan,
        cover,
        stroke,
        stroke_clear,
        fill_rule,
        slot: 0,
    }
}

/// The box around every point of `contours`.
fn bounding_box_of_all(contours: &[&[DVec2]]) -> Option<(DVec2, DVec2)> {
    contours
        .iter()
        .filter_map(|c| bounding_box(c))
        .reduce(|(lo, hi), (l, h)| (lo.min(l), hi.max(h)))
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
