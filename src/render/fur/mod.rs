//! Fur (paper §4.6, Fig. 10): strands grown by a compute pass
//! (`shaders/fur/fur.wgsl`) over every shape with [`FurDef`], drawn by the shape
//! pass right after the shape's fill and outline.
//!
//! Roots lie on a lattice of `cell`-sized squares over the shape's bounding
//! box, `density` strands per cell (the fraction as a probability), so the
//! count per unit of area does not change with the zoom; a shape with more
//! than [`MAX_STRANDS_PER_SHAPE`] strand slots gets larger cells. Strands are
//! grown again only when the shape's contour or its fur changed.
//!
//! Shader: `shaders/fur/fur.wgsl` (the compute pass and the strands' drawing).

use super::PrepareSystems;
use super::compute_jobs::ComputeJobs;
use super::extract::ExtractedShapes;
use super::gpu::{FUR_VERTEX_BYTES, FUR_VERTICES_PER_STRAND, GpuFurRecord, GpuFurVertex};
use super::prepare::GpuShapes;
use super::shader_sources::FUR;
use super::shading::{ShadingBuffers, shared_layout};
use crate::math::polygon::bounding_box;
use crate::scene::format::FurDef;
use crate::scene::fur::MAX_STRANDS_PER_SHAPE;
use bevy::core_pipeline::schedule::camera_driver;
use bevy::ecs::entity::EntityHashMap;
use bevy::math::Vec2;
use bevy::prelude::*;
use bevy::render::render_resource::binding_types::{storage_buffer, storage_buffer_read_only};
use bevy::render::render_resource::{
    BindGroupEntries, BindGroupLayoutDescriptor, BindGroupLayoutEntries, Buffer, BufferDescriptor,
    BufferUsages, CachedComputePipelineId, ComputePipelineDescriptor, PipelineCache, ShaderStages,
    StorageBuffer,
};
use bevy::render::renderer::{
    RenderContext, RenderDevice, RenderGraph, RenderGraphSystems, RenderQueue,
};
use bevy::render::{Render, RenderApp, RenderStartup};
use std::ops::Range;

/// Grows and lays out the fur: the strand lattices prepared after the
/// shading records, the strands grown in the render graph before the
/// cameras draw (the shape pass draws them).
pub struct FurPlugin;

impl Plugin for FurPlugin {
    fn build(&self, app: &mut App) {
        let shader = FUR.add_to(app);
        let Some(render_app) = app.get_sub_app_mut(RenderApp) else {
            return;
        };
        render_app
            .insert_resource(FurShader(shader))
            .init_resource::<FurBuffers>()
            .add_systems(RenderStartup, init_fur_pipeline)
            .add_systems(Render, prepare_fur.in_set(PrepareSystems::Fur))
            .add_systems(
                RenderGraph,
                grow_fur
                    .in_set(RenderGraphSystems::Render)
                    .before(camera_driver),
            );
    }
}

/// The compute pass's shader, for its pipeline queued at render start-up.
#[derive(Resource)]
struct FurShader(Handle<Shader>);

/// Queues the [`FurPipeline`].
fn init_fur_pipeline(mut commands: Commands, shader: Res<FurShader>, cache: Res<PipelineCache>) {
    commands.insert_resource(FurPipeline::new(&cache, shader.0.clone()));
}

/// Strand slots per workgroup (the shader's `@workgroup_size`).
const WORKGROUP: u32 = 64;

/// The strand buffers and what is pending.
#[derive(Resource, Default)]
pub struct FurBuffers {
    records: StorageBuffer<Vec<GpuFurRecord>>,
    /// Strand vertices of every furry shape (vertex + storage).
    pub vertices: Option<Buffer>,
    /// Per strand slot: root.xy, 1 when it grows (storage, copyable for tests).
    pub roots: Option<Buffer>,
    /// Per shape entity: the vertex range of its strands.
    pub ranges: EntityHashMap<Range<u32>>,
    /// The records as last laid out, with each shape's entity and fur.
    layout: Vec<(Entity, GpuFurRecord, FurDef)>,
    /// Record indices to grow (the fur pass empties it).
    pub pending: Vec<u32>,
    /// Shapes grown so far (a measure of regeneration).
    pub growths: u64,
}

/// The strand compute pipeline.
#[derive(Resource)]
pub struct FurPipeline {
    layout: BindGroupLayoutDescriptor,
    pipeline: CachedComputePipelineId,
}

impl FurPipeline {
    /// Queues the pipeline with `shader`.
    pub fn new(cache: &PipelineCache, shader: Handle<Shader>) -> Self {
        let layout = BindGroupLayoutDescriptor::new(
            "relief_fur_layout",
            &BindGroupLayoutEntries::sequential(
                ShaderStages::COMPUTE,
                (
                    storage_buffer::<Vec<GpuFurVertex>>(false),
                    storage_buffer::<Vec<bevy::math::Vec4>>(false),
                    storage_buffer_read_only::<Vec<GpuFurRecord>>(false),
                    storage_buffer_read_only::<Vec<u32>>(false),
                ),
            ),
        );
        let pipeline = cache.queue_compute_pipeline(ComputePipelineDescriptor {
            label: Some("relief_fur".into()),
            layout: vec![layout.clone(), shared_layout()],
            shader,
            entry_point: Some("grow".into()),
            ..default()
        });
        Self { layout, pipeline }
    }
}

/// The lattice of one shape's fur: (record, effective cell).
fn lattice(points: &[crate::math::DVec2], fur: &FurDef, slot: u32) -> Option<GpuFurRecord> {
    let (lo, hi) = bounding_box(points)?;
    let size = hi - lo;
    let per_cell = fur.density.floor() as u32;
    let extra = (fur.density - fur.density.floor()) as f32;
    let slots_per_cell = f64::from(per_cell + 1);
    let mut cell = fur.cell;
    let cells = |cell: f64| {
        (
            (size.x / cell).ceil().max(1.0),
            (size.y / cell).ceil().max(1.0),
        )
    };
    let (mut columns, mut rows) = cells(cell);
    let wanted = columns * rows * slots_per_cell;
    if wanted > f64::from(MAX_STRANDS_PER_SHAPE) {
        cell *= (wanted / f64::from(MAX_STRANDS_PER_SHAPE)).sqrt() * 1.01;
        (columns, rows) = cells(cell);
    }
    Some(GpuFurRecord {
        origin: Vec2::new(lo.x as f32, lo.y as f32),
        cell: cell as f32,
        length: fur.length as f32,
        gravity: fur.gravity as f32,
        randomness: fur.randomness as f32,
        extra,
        columns: columns as u32,
        rows: rows as u32,
        per_cell,
        strand_capacity: (columns * rows * slots_per_cell) as u32,
        seed: fur.seed,
        shape: slot,
        ..default()
    })
}

/// Lays out the strands of every furry shape; lists the shapes to grow.
pub fn prepare_fur(
    mut fur: ResMut<FurBuffers>,
    shapes: Res<ExtractedShapes>,
    gpu: Res<GpuShapes>,
    device: Res<RenderDevice>,
    queue: Res<RenderQueue>,
) {
    let fur = &mut *fur;
    let mut layout = Vec::new();
    let mut offset = 0u32;
    for (slot, entity) in gpu.slots.iter().enumerate() {
        let Some(shape) = shapes.shapes.get(entity) else {
            continue;
        };
        let (Some(def), true) = (&shape.fur, shape.closed) else {
            continue;
        };
        if let Some(mut record) = lattice(&shape.points, def, slot as u32) {
            record.strand_offset = offset;
            offset += record.strand_capacity;
            layout.push((*entity, record, def.clone()));
        }
    }
    let same_sizes = layout.len() == fur.layout.len()
        && layout
            .iter()
            .zip(&fur.layout)
            .all(|(a, b)| a.0 == b.0 && a.1.strand_capacity == b.1.strand_capacity);
    if !same_sizes || fur.vertices.is_none() {
        let strands = u64::from(offset.max(1));
        fur.vertices = Some(device.create_buffer(&BufferDescriptor {
            label: Some("relief_fur_vertices"),
            size: strands * u64::from(FUR_VERTICES_PER_STRAND) * FUR_VERTEX_BYTES,
            usage: BufferUsages::STORAGE | BufferUsages::VERTEX,
            mapped_at_creation: false,
        }));
        fur.roots = Some(device.create_buffer(&BufferDescriptor {
            label: Some("relief_fur_roots"),
            size: strands * 16,
            usage: BufferUsages::STORAGE | BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        }));
        fur.pending = (0..layout.len() as u32).collect();
    } else {
        for (i, (entity, record, def)) in layout.iter().enumerate() {
            let before = &fur.layout[i];
            let moved =
                gpu.changed_contours.contains(entity) || before.1 != *record || before.2 != *def;
            if moved && !fur.pending.contains(&(i as u32)) {
                fur.pending.push(i as u32);
            }
        }
    }
    fur.ranges = layout
        .iter()
        .map(|(entity, record, _)| {
            let start = record.strand_offset * FUR_VERTICES_PER_STRAND;
            (
                *entity,
                start..start + record.strand_capacity * FUR_VERTICES_PER_STRAND,
            )
        })
        .collect();
    let mut records: Vec<GpuFurRecord> = layout.iter().map(|l| l.1).collect();
    if records.is_empty() {
        // A storage binding cannot be empty.
        records.push(GpuFurRecord::default());
    }
    if records != *fur.records.get() || fur.records.buffer().is_none() {
        fur.records.set(records);
        fur.records.write_buffer(&device, &queue);
    }
    fur.layout = layout;
}

/// Grows the pending shapes' strands (before the cameras, after the grids).
pub fn grow_fur(
    mut fur: ResMut<FurBuffers>,
    shading: Res<ShadingBuffers>,
    pipeline: Res<FurPipeline>,
    pipeline_cache: Res<PipelineCache>,
    device: Res<RenderDevice>,
    mut ctx: RenderContext,
) {
    if fur.pending.is_empty() {
        return;
    }
    let (Some(compute), Some(vertices), Some(roots), Some(records), Some(shared)) = (
        pipeline_cache.get_compute_pipeline(pipeline.pipeline),
        fur.vertices.as_ref(),
        fur.roots.as_ref(),
        fur.records.binding(),
        shading.bind_group.as_ref(),
    ) else {
        return;
    };
    let layout = pipeline_cache.get_bind_group_layout(&pipeline.layout);
    let most = fur
        .pending
        .iter()
        .filter_map(|&i| fur.layout.get(i as usize))
        .map(|l| l.1.strand_capacity)
        .max()
        .unwrap_or(1);
    ComputeJobs {
        label: "relief_fur",
        pipeline: compute,
        jobs: &fur.pending,
        columns: most.div_ceil(WORKGROUP),
        shared,
    }
    .dispatch(&mut ctx, &device, |jobs| {
        device.create_bind_group(
            "relief_fur",
            &layout,
            &BindGroupEntries::sequential((
                vertices.as_entire_binding(),
                roots.as_entire_binding(),
                records,
                jobs.as_entire_binding(),
            )),
        )
    });
    fur.growths += fur.pending.len() as u64;
    fur.pending.clear();
}

/// Slots (record index) of every furry shape, for tests: (entity, record).
pub fn fur_layout(fur: &FurBuffers) -> Vec<(Entity, GpuFurRecord)> {
    fur.layout.iter().map(|l| (l.0, l.1)).collect()
}
