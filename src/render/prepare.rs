//! The shapes on the GPU: each shape's draws (their vertex ranges), the
//! vertex buffers of boolean regions, rebuilt only when a shape's geometry
//! changed, and each shape's slot. Every other vertex is read by the
//! shaders from the contour buffer and the shape records. The per-view resources
//! are in [`super::shape_pass::views`], the shading data (records, contours,
//! normal fields) in [`super::shading`].

use super::extract::{ExtractedShape, ExtractedShapes};
use super::gpu::GpuVertex;
use crate::math::DVec2;
use crate::math::polygon::halving_triangles_into;
use crate::math::stroke::{StrokeScratch, StrokeVertex, stroke_triangles_into};
use crate::scene::format::{FillRule, StrokeUnits};
use bevy::ecs::entity::EntityHashMap;
use bevy::prelude::*;
use bevy::render::render_resource::{Buffer, BufferDescriptor, BufferUsages};
use bevy::render::renderer::{RenderDevice, RenderQueue};
use std::ops::Range;

/// A shape's vertex buffer and the vertex ranges of its four draws.
pub struct GpuShape {
    /// A boolean shape's fill triangles and stroke (the buffer may be larger); `None`
    /// for every other shape, whose vertices are all read from the contour
    /// buffer and its record.
    pub buffer: Option<Buffer>,
    /// Fill triangles into the stencil: vertices of the buffer, or when
    /// `pulled` the vertex indices of the triangles the shader reads from
    /// the contour buffer (`fill_vertex_pulled`, 3 per triangle).
    pub fill: Range<u32>,
    /// The fill triangles and stroke are read from the shape's samples in the contour
    /// buffer: every shape but a boolean one, whose outline is its region.
    pub pulled: bool,
    /// Bounding box of the fill (`cover_vertex`: the record's box).
    pub cover: Range<u32>,
    /// Stroke triangles: vertices of the buffer, or when `pulled` the
    /// vertex indices of `stroke_segment_vertex` (6 per segment).
    pub stroke: Range<u32>,
    /// When `pulled`: the vertex indices of the stroke's round joins and
    /// caps, `stroke_join_vertex` (3 per sample; a boolean region's are in
    /// `stroke`).
    pub joins: Range<u32>,
    /// Bounding box of the stroke (`stroke_clear_vertex`: the record's
    /// box grown by the stroke's reach).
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
    /// Vertex buffers written so far (boolean shapes' only: a measure of
    /// re-uploads).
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
    fill: Vec<DVec2>,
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
        gpu.geometry_uploads += u64::from(!vertices.is_empty());
        gpu.shapes.insert(entity, built);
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

/// The draws of one shape, and the vertices a boolean shape's region needs
/// in `scratch.vertices`: its fill triangles and stroke. Every other
/// shape's fill triangles and
/// stroke, and every cover box, are read by the shaders from the contour
/// buffer and the shape's record. The returned shape has no buffer and
/// slot 0.
fn build_shape(scratch: &mut ShapeScratch, shape: &ExtractedShape) -> GpuShape {
    scratch.vertices.0.clear();
    let mut built = GpuShape {
        buffer: None,
        fill: 0..0,
        pulled: shape.region.is_none(),
        cover: 0..0,
        stroke: 0..0,
        joins: 0..0,
        stroke_clear: 0..0,
        fill_rule: FillRule::NonZero,
        slot: 0,
    };
    let n = shape.points.len() as u32;
    if let Some((_, rule)) = shape.style.fill {
        match &shape.region {
            // The shader pulls the halving triangles from the contour buffer.
            None if n >= 3 => {
                built.fill = 0..3 * (n - 2);
                built.fill_rule = rule;
            }
            None => {}
            // A boolean region: closed contours, always non-zero.
            Some(region) => {
                scratch.fill.clear();
                for contour in region.iter().filter(|c| c.len() >= 3) {
                    halving_triangles_into(contour, &mut scratch.fill);
                }
                let points = scratch.fill.iter().map(|&p| (p, DVec2::ZERO));
                built.fill = scratch.vertices.extend(points);
            }
        }
        if !built.fill.is_empty() {
            built.cover = 0..6;
        }
    }
    if let Some((half_width, units, _)) = shape.style.stroke {
        match &shape.region {
            None if n >= 1 => {
                let segments = match (shape.closed, n) {
                    (true, 1) => 0,
                    (true, _) => n,
                    (false, _) => n - 1,
                };
                built.stroke = 0..6 * segments;
                built.joins = 0..3 * n;
            }
            None => {}
            Some(region) => {
                let ShapeScratch {
                    vertices,
                    stroke,
                    stroke_memory,
                    ..
                } = scratch;
                stroke.clear();
                for contour in region {
                    let h = f64::from(half_width);
                    stroke_triangles_into(contour, true, h, stroke_memory, stroke);
                }
                built.stroke = match units {
                    // Offsets in pixels, placed by the shader: the width holds at any zoom.
                    StrokeUnits::Pixels => {
                        vertices.extend(stroke.iter().map(|v| (v.position, v.offset)))
                    }
                    // Offsets in model units: the stroke scales with the drawing.
                    StrokeUnits::Model => {
                        vertices.extend(stroke.iter().map(|v| (v.position + v.offset, DVec2::ZERO)))
                    }
                };
            }
        }
        if !built.stroke.is_empty() || !built.joins.is_empty() {
            built.stroke_clear = 0..6;
        }
    }
    built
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
