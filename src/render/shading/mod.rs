//! The shapes' shading data on the GPU: one record per shape, every contour
//! with its normals, and the normal-field grids.
//!
//! A shape's grid covers its bounding box; its cells follow the box's size
//! on screen ([`grid_cells`], eight times finer for a shape with shading
//! constraints, [`constrained_grid_cells`]). The grid is evaluated again
//! only when the contour moved or the cell count changed — never for a new
//! light or material parameter, which only redraw the reference spheres.
//!
//! [`grid_cells`]: crate::math::normal_field::grid_cells
//! [`constrained_grid_cells`]: crate::math::normal_field::constrained_grid_cells
//!
//! Shaders: `shaders/shading/shading_common.wgsl` (`relief::shading_common`,
//! the records, contours and eq. 1–3) and `shaders/shading/hatching.wgsl`
//! (`relief::hatching`), imported by the passes.

pub mod records;

use super::PrepareSystems;
use super::extract::{ExtractedMaterials, ExtractedModelView, ExtractedRoots, ExtractedShapes};
use super::gpu::GpuShapeRecord;
use super::prepare::GpuShapes;
use super::reference_sphere::ReferenceSpheres;
use super::shader_sources::SHARED_MODULES;
use bevy::math::Vec4;
use bevy::prelude::*;
use bevy::render::render_resource::binding_types::storage_buffer_read_only;
use bevy::render::render_resource::{
    BindGroup, BindGroupEntries, BindGroupLayoutDescriptor, BindGroupLayoutEntries, Buffer,
    BufferDescriptor, BufferUsages, PipelineCache, ShaderStages, StorageBuffer,
};
use bevy::render::renderer::{RenderDevice, RenderQueue};
use bevy::render::{Render, RenderApp};
use records::{
    RecordInputs, ShapeRecords, constraint_samples, contour_samples_into, packed_sample,
    shape_records,
};

/// The WGSL modules the passes `#import`, held so they stay loaded.
#[derive(Resource)]
pub struct SharedShaderModules(pub Vec<Handle<Shader>>);

/// The shapes' shading data: adds the shared WGSL modules and keeps the
/// records, contours and grids up to date (after the reference spheres,
/// whose layers the records name).
pub struct ShadingPlugin;

impl Plugin for ShadingPlugin {
    fn build(&self, app: &mut App) {
        // The shared modules stay loaded (held here) for the passes' imports.
        let modules = SHARED_MODULES.map(|module| module.add_to(app));
        app.insert_resource(SharedShaderModules(modules.to_vec()));
        let Some(render_app) = app.get_sub_app_mut(RenderApp) else {
            return;
        };
        render_app
            .init_resource::<ShadingBuffers>()
            .add_systems(Render, prepare_shading.in_set(PrepareSystems::Shading));
    }
}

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
    /// Frames that wrote the contour buffer (it holds every shape's
    /// samples, and so its fill triangles and stroke): whole, or only the moved
    /// shapes' samples when the others stay where they were.
    pub contour_uploads: u64,
    /// Contour samples written so far.
    pub contour_samples_written: u64,
    /// Times the records were written.
    pub record_uploads: u64,
}

impl Default for ShadingBuffers {
    fn default() -> Self {
        let mut contours = StorageBuffer::default();
        // Tests read the samples back.
        contours.add_usages(BufferUsages::COPY_SRC);
        Self {
            records: StorageBuffer::default(),
            contours,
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
            contour_uploads: 0,
            contour_samples_written: 0,
            record_uploads: 0,
        }
    }
}

impl ShadingBuffers {
    /// The contour buffer, once written (tests read it back).
    pub fn contour_buffer(&self) -> Option<&Buffer> {
        self.contours.buffer()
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
    let inputs = RecordInputs {
        shapes: &shapes,
        materials: &materials,
        roots: &roots,
        spheres: &spheres,
        pixels_per_unit: ppu,
    };
    let mut records = shape_records(&gpu.slots, &inputs);
    let geometry_changed = !gpu.changed_contours.is_empty() || gpu.slots_changed;
    let mut rebind = false;
    if geometry_changed || buffers.contours.get().is_empty() {
        buffers.contour_uploads += 1;
        if gpu.slots_changed || !write_moved_contours(buffers, &gpu, &shapes, &records, &queue) {
            let contours = gpu
                .slots
                .iter()
                .filter_map(|e| shapes.shapes.get(e))
                .map(|s| (s.points.as_slice(), s.normals.as_slice()));
            contour_samples_into(contours, buffers.contours.get_mut());
            buffers.contours.write_buffer(&device, &queue);
            buffers.contour_samples_written += buffers.contours.get().len() as u64;
            rebind = true;
        }
    }
    if geometry_changed || buffers.constraint_points.get().is_empty() {
        let (points, info) = constraint_samples(&gpu.slots, &shapes);
        buffers.constraint_points.set(points);
        buffers.constraint_points.write_buffer(&device, &queue);
        buffers.constraint_info.set(info);
        buffers.constraint_info.write_buffer(&device, &queue);
        rebind = true;
    }
    schedule_fields(buffers, &gpu, &records, &device);
    if records.records.is_empty() {
        records.records.push(GpuShapeRecord::default());
    }
    if records.records != buffers.drawn_records {
        buffers.records.set(records.records.clone());
        buffers.records.write_buffer(&device, &queue);
        buffers.record_uploads += 1;
        buffers.drawn_records = records.records;
        rebind = true;
    }
    gpu.slots_changed = false;
    if rebind || buffers.bind_group.is_none() {
        bind_shared_group(buffers, &device, &pipeline_cache);
    }
}

/// Writes only the samples of the shapes whose contour changed, in place,
/// when every shape's samples are where they were (same slots, offsets and
/// counts as the records last written); `false` (nothing written) when
/// the whole buffer must be written instead.
fn write_moved_contours(
    buffers: &mut ShadingBuffers,
    gpu: &GpuShapes,
    shapes: &ExtractedShapes,
    records: &ShapeRecords,
    queue: &RenderQueue,
) -> bool {
    let place = |r: &GpuShapeRecord| (r.contour_offset, r.contour_count);
    let same_layout = records.records.len() == buffers.drawn_records.len()
        && records
            .records
            .iter()
            .zip(&buffers.drawn_records)
            .all(|(new, old)| place(new) == place(old));
    let Some(buffer) = buffers.contours.buffer().cloned() else {
        return false;
    };
    if !same_layout {
        return false;
    }
    for entity in &gpu.changed_contours {
        let (Some(shape), Some(slot)) = (shapes.shapes.get(entity), gpu.shapes.get(entity)) else {
            continue;
        };
        let Some(record) = records.records.get(slot.slot as usize) else {
            continue;
        };
        let (offset, count) = (
            record.contour_offset as usize,
            record.contour_count as usize,
        );
        let Some(samples) = buffers.contours.get_mut().get_mut(offset..offset + count) else {
            return false;
        };
        for (sample, (p, n)) in samples
            .iter_mut()
            .zip(shape.points.iter().zip(&shape.normals))
        {
            *sample = packed_sample(*p, *n);
        }
        queue.write_buffer(&buffer, 16 * offset as u64, bytemuck::cast_slice(samples));
        buffers.contour_samples_written += count as u64;
    }
    true
}

/// Grids: a new layout makes a new field buffer and re-evaluates every
/// grid; otherwise only the grids of moved contours. Lists the grids to
/// evaluate (shaded shapes whose field is stale) for the normal-field pass.
fn schedule_fields(
    buffers: &mut ShadingBuffers,
    gpu: &GpuShapes,
    records: &ShapeRecords,
    device: &RenderDevice,
) {
    if records.layout != buffers.layout || buffers.fields.is_none() {
        let size = u64::from(records.field_count.max(1)) * 16;
        buffers.fields = Some(device.create_buffer(&BufferDescriptor {
            label: Some("relief_normal_fields"),
            size,
            // COPY_SRC: tests read the grids back.
            usage: BufferUsages::STORAGE | BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        }));
        buffers.evaluated = vec![false; records.layout.len()];
        buffers.layout = records.layout.clone();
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
    for (slot, needs) in records.needs_field.iter().enumerate() {
        if *needs && !buffers.evaluated[slot] {
            buffers.evaluated[slot] = true;
            if !buffers.pending.contains(&(slot as u32)) {
                buffers.pending.push(slot as u32);
            }
        }
    }
}

/// Group 1 over the current buffers (once all four exist).
fn bind_shared_group(
    buffers: &mut ShadingBuffers,
    device: &RenderDevice,
    pipeline_cache: &PipelineCache,
) {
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
