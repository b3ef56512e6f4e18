//! The shapes' shading data on the GPU: one record per shape, every contour
//! with its normals, and the normal-field grids.
//!
//! A shape's grid covers its bounding box; its cells follow the box's size
//! on screen ([`grid_cells`], eight times finer for a shape with shading
//! constraints, [`constrained_grid_cells`]). The grid is evaluated again only when the
//! contour moved or the cell count changed — never for a new light or
//! material parameter, which only redraw the reference spheres.

use super::extract::{
    ExtractedMaterials, ExtractedModelView, ExtractedRoots, ExtractedShapes, linear,
};
use super::gpu::{
    FLAG_NEAREST, FLAG_PER_PIXEL, FLAG_SCREEN_HATCH, GpuShapeRecord, constraint_kind,
};
use super::prepare::GpuShapes;
use super::reference_sphere::ReferenceSpheres;
use crate::math::DVec2;
use crate::math::normal_field::{ConstraintEffect, constrained_grid_cells, grid_cells};
use crate::math::polygon::bounding_box;
use crate::scene::format::{Effect, HatchSpace, NormalFieldMode};
use bevy::math::Vec4;
use bevy::prelude::*;
use bevy::render::render_resource::binding_types::storage_buffer_read_only;
use bevy::render::render_resource::{
    BindGroup, BindGroupEntries, BindGroupLayoutDescriptor, BindGroupLayoutEntries, Buffer,
    BufferDescriptor, BufferUsages, PipelineCache, ShaderStages, StorageBuffer,
};
use bevy::render::renderer::{RenderDevice, RenderQueue};

/// Group 1 of the shape and normal-field pipelines.
pub fn shared_layout() -> BindGroupLayoutDescriptor {
    BindGroupLayoutDescriptor::new(
        "relief_shading_shared_layout",
        &BindGroupLayoutEntries::sequential(
            ShaderStages::VERTEX_FRAGMENT | ShaderStages::COMPUTE,
            (
                storage_buffer_read_only::<Vec<GpuShapeRecord>>(false),
                storage_buffer_read_only::<Vec<Vec4>>(false),
                storage_buffer_read_only::<Vec<Vec4>>(false),
                storage_buffer_read_only::<Vec<Vec4>>(false),
            ),
        ),
    )
}

/// The shading buffers.
#[derive(Resource)]
pub struct ShadingBuffers {
    records: StorageBuffer<Vec<GpuShapeRecord>>,
    contours: StorageBuffer<Vec<Vec4>>,
    constraint_points: StorageBuffer<Vec<Vec4>>,
    constraint_info: StorageBuffer<Vec<Vec4>>,
    /// Grid normals of every shape (vec4 per vertex).
    pub fields: Option<Buffer>,
    /// (first vertex, cells) per slot.
    pub layout: Vec<(u32, u32)>,
    /// Slots whose field has been evaluated for their current contour and grid.
    evaluated: Vec<bool>,
    /// Slots to evaluate (the normal-field pass empties it).
    pub pending: Vec<u32>,
    /// Group 1.
    pub bind_group: Option<BindGroup>,
    shared_layout: BindGroupLayoutDescriptor,
    /// The records as last uploaded, by slot.
    pub drawn_records: Vec<GpuShapeRecord>,
    /// Grid evaluations so far, one per shape (a measure of recomputation).
    pub field_evaluations: u64,
}

impl Default for ShadingBuffers {
    fn default() -> Self {
        Self {
            records: StorageBuffer::default(),
            contours: StorageBuffer::default(),
            constraint_points: StorageBuffer::default(),
            constraint_info: StorageBuffer::default(),
            fields: None,
            layout: Vec::new(),
            evaluated: Vec::new(),
            pending: Vec::new(),
            bind_group: None,
            shared_layout: shared_layout(),
            drawn_records: Vec::new(),
            field_evaluations: 0,
        }
    }
}

/// Brings records, contours and the field layout up to date and lists the
/// grids to evaluate.
pub fn prepare_shading(
    mut buffers: ResMut<ShadingBuffers>,
    mut gpu: ResMut<GpuShapes>,
    shapes: Res<ExtractedShapes>,
    materials: Res<ExtractedMaterials>,
    roots: Res<ExtractedRoots>,
    spheres: Res<ReferenceSpheres>,
    views: Query<&ExtractedModelView>,
    device: Res<RenderDevice>,
    queue: Res<RenderQueue>,
    pipeline_cache: Res<PipelineCache>,
) {
    let buffers = &mut *buffers;
    let ppu = views
        .iter()
        .map(|v| v.framing.pixels_per_unit)
        .fold(0.0, f64::max);
    let ppu = if ppu > 0.0 { ppu } else { 1.0 };
    let slots = gpu.slots.clone();
    let mut records = Vec::with_capacity(slots.len());
    let mut layout = Vec::with_capacity(slots.len());
    let mut needs_field = Vec::with_capacity(slots.len());
    let mut contour_count = 0u32;
    let mut constraint_offset = 0u32;
    let mut field_count = 0u32;
    for entity in &slots {
        let Some(shape) = shapes.shapes.get(entity) else {
            continue;
        };
        let root = roots.roots.get(&shape.root);
        let shading = root.map(|r| r.shading.clone()).unwrap_or_default();
        let material = materials.materials.get(&shape.material);
        let effect = material.map_or(&Effect::Solid, |m| &m.effect);
        let (lo, hi) = bounding_box(&shape.points).unwrap_or((DVec2::ZERO, DVec2::ONE));
        // Half a pixel of margin: antialiased edge samples stay on the grid.
        let margin = DVec2::splat(0.5 / ppu);
        let (lo, hi) = (lo - margin, hi + margin);
        let longest = (hi - lo).max_element() * ppu;
        let cells = if shape.constraints.is_empty() {
            grid_cells(longest, shading.grid_cell_pixels)
        } else {
            constrained_grid_cells(longest, shading.grid_cell_pixels)
        };
        layout.push((field_count, cells));
        field_count += (cells + 1) * (cells + 1);
        let shaded = !effect.is_solid() && shape.closed && shape.style.fill.is_some();
        let mut flags = 0;
        if shading.normal_field == NormalFieldMode::PerPixel {
            flags |= FLAG_PER_PIXEL;
        }
        if matches!(effect, Effect::Cel { .. }) {
            flags |= FLAG_NEAREST;
        }
        let (mut hatch, mut ink) = (Vec4::ZERO, Vec4::ZERO);
        if let Effect::Hatching {
            space: HatchSpace::Screen,
            density,
            ink: ink_color,
        } = effect
        {
            flags |= FLAG_SCREEN_HATCH;
            // Strokes move with the orientation: a surface point at the
            // box's half-diagonal moves that far per radian of turn.
            let o = root.map_or(crate::math::orientation::Orientation::FRONT, |r| {
                r.orientation
            });
            let reach = 0.5 * (hi - lo).length() * ppu;
            hatch = Vec4::new(
                (o.yaw * reach) as f32,
                (o.pitch * reach) as f32,
                *density as f32,
                0.0,
            );
            ink = linear(*ink_color);
        }
        needs_field.push(shaded && flags & FLAG_PER_PIXEL == 0);
        let layer = match (shaded, spheres.layer_of.get(&shape.material)) {
            (true, Some(&layer)) => layer as i32,
            _ => -1,
        };
        records.push(GpuShapeRecord {
            fill: shape.style.fill.map_or(Vec4::ZERO, |f| f.0),
            stroke: shape.style.stroke.map_or(Vec4::ZERO, |s| s.2),
            bounds: Vec4::new(lo.x as f32, lo.y as f32, hi.x as f32, hi.y as f32),
            hatch,
            ink,
            fur: shape.fur.as_ref().map_or(Vec4::ZERO, |f| {
                Vec4::new(f.width as f32, f.tip_fade as f32, 0.0, 0.0)
            }),
            contour_offset: contour_count,
            contour_count: shape.points.len() as u32,
            constraint_offset,
            constraint_count: shape
                .constraints
                .iter()
                .map(|c| c.points.len() as u32)
                .sum(),
            field_offset: layout.last().map_or(0, |l| l.0),
            field_cells: cells,
            layer,
            flags,
        });
        contour_count += shape.points.len() as u32;
        constraint_offset += records.last().map_or(0, |r| r.constraint_count);
    }
    let geometry_changed = !gpu.changed_contours.is_empty() || gpu.slots_changed;
    let mut rebind = false;
    if geometry_changed || buffers.contours.get().is_empty() {
        let mut contours = Vec::with_capacity(contour_count.max(1) as usize);
        for entity in &slots {
            if let Some(shape) = shapes.shapes.get(entity) {
                contours.extend(
                    shape
                        .points
                        .iter()
                        .zip(&shape.normals)
                        .map(|(p, n)| Vec4::new(p.x as f32, p.y as f32, n.x as f32, n.y as f32)),
                );
            }
        }
        if contours.is_empty() {
            contours.push(Vec4::ZERO);
        }
        buffers.contours.set(contours);
        buffers.contours.write_buffer(&device, &queue);
        rebind = true;
    }
    if geometry_changed || buffers.constraint_points.get().is_empty() {
        // Per sample: (point, normal) and (reach², strength, first sample of
        // its curve, 4 × its sample count + kind), the curve for the closed
        // curves' inside test.
        let (mut points, mut info) = (Vec::new(), Vec::new());
        for entity in &slots {
            let Some(shape) = shapes.shapes.get(entity) else {
                continue;
            };
            for c in &shape.constraints {
                let start = points.len() as f32;
                let kind = match c.effect {
                    ConstraintEffect::Ridge => constraint_kind::RIDGE,
                    ConstraintEffect::Valley => constraint_kind::VALLEY,
                    ConstraintEffect::Bump => constraint_kind::BUMP,
                    ConstraintEffect::Dent => constraint_kind::DENT,
                } as f32;
                for (p, n) in c.points.iter().zip(&c.normals) {
                    points.push(Vec4::new(p.x as f32, p.y as f32, n.x as f32, n.y as f32));
                    let count_and_kind =
                        constraint_kind::KINDS as f32 * c.points.len() as f32 + kind;
                    info.push(Vec4::new(
                        (c.reach * c.reach) as f32,
                        c.strength as f32,
                        start,
                        count_and_kind,
                    ));
                }
            }
        }
        if points.is_empty() {
            points.push(Vec4::ZERO);
            info.push(Vec4::ZERO);
        }
        buffers.constraint_points.set(points);
        buffers.constraint_points.write_buffer(&device, &queue);
        buffers.constraint_info.set(info);
        buffers.constraint_info.write_buffer(&device, &queue);
        rebind = true;
    }
    // Grids: a new layout re-evaluates everything; otherwise only moved contours.
    if layout != buffers.layout || buffers.fields.is_none() {
        let size = u64::from(field_count.max(1)) * 16;
        buffers.fields = Some(device.create_buffer(&BufferDescriptor {
            label: Some("relief_normal_fields"),
            size,
            // COPY_SRC: tests read the grids back.
            usage: BufferUsages::STORAGE | BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        }));
        buffers.evaluated = vec![false; layout.len()];
        buffers.layout = layout;
        buffers.pending.clear();
    } else {
        for entity in &gpu.changed_contours {
            if let Some(slot) = gpu.shapes.get(entity).map(|g| g.slot as usize)
                && let Some(e) = buffers.evaluated.get_mut(slot)
            {
                *e = false;
            }
        }
    }
    for (slot, needs) in needs_field.iter().enumerate() {
        if *needs && !buffers.evaluated[slot] {
            buffers.evaluated[slot] = true;
            if !buffers.pending.contains(&(slot as u32)) {
                buffers.pending.push(slot as u32);
            }
        }
    }
    if records.is_empty() {
        records.push(GpuShapeRecord::default());
    }
    if records != buffers.drawn_records {
        buffers.records.set(records.clone());
        buffers.records.write_buffer(&device, &queue);
        buffers.drawn_records = records;
        rebind = true;
    }
    gpu.slots_changed = false;
    if rebind || buffers.bind_group.is_none() {
        let (Some(a), Some(b), Some(c), Some(d)) = (
            buffers.records.binding(),
            buffers.contours.binding(),
            buffers.constraint_points.binding(),
            buffers.constraint_info.binding(),
        ) else {
            return;
        };
        let layout = pipeline_cache.get_bind_group_layout(&buffers.shared_layout);
        buffers.bind_group = Some(device.create_bind_group(
            "relief_shading_shared",
            &layout,
            &BindGroupEntries::sequential((a, b, c, d)),
        ));
    }
}
