//! The normal-field pass: a compute shader evaluating eq. 1–3 at the grid
//! vertices of the shapes listed in [`ShadingBuffers::pending`], before the
//! cameras draw.
//!
//! Shader: `shaders/normal_field/normal_field.wgsl`.

use super::compute_jobs::ComputeJobs;
use super::shader_sources::NORMAL_FIELD;
use super::shading::{ShadingBuffers, shared_layout};
use bevy::core_pipeline::schedule::camera_driver;
use bevy::prelude::*;
use bevy::render::render_resource::binding_types::{storage_buffer, storage_buffer_read_only};
use bevy::render::render_resource::{
    BindGroupEntries, BindGroupLayoutDescriptor, BindGroupLayoutEntries, CachedComputePipelineId,
    ComputePipelineDescriptor, PipelineCache, ShaderStages,
};
use bevy::render::renderer::{RenderContext, RenderDevice, RenderGraph, RenderGraphSystems};
use bevy::render::{RenderApp, RenderStartup};

/// Evaluates the normal-field grids the shading lists, in the render graph
/// before the cameras draw.
pub struct NormalFieldPlugin;

impl Plugin for NormalFieldPlugin {
    fn build(&self, app: &mut App) {
        let shader = NORMAL_FIELD.add_to(app);
        let Some(render_app) = app.get_sub_app_mut(RenderApp) else {
            return;
        };
        render_app
            .insert_resource(NormalFieldShader(shader))
            .add_systems(RenderStartup, init_normal_field_pipeline)
            .add_systems(
                RenderGraph,
                evaluate_normal_fields
                    .in_set(RenderGraphSystems::Render)
                    .before(camera_driver),
            );
    }
}

/// The pass's shader, for its pipeline queued at render start-up.
#[derive(Resource)]
struct NormalFieldShader(Handle<Shader>);

/// Queues the [`NormalFieldPipeline`].
fn init_normal_field_pipeline(
    mut commands: Commands,
    shader: Res<NormalFieldShader>,
    cache: Res<PipelineCache>,
) {
    commands.insert_resource(NormalFieldPipeline::new(&cache, shader.0.clone()));
}

/// Grid vertices per workgroup (the shader's `@workgroup_size`).
const WORKGROUP: u32 = 64;

/// The compute pipeline.
#[derive(Resource)]
pub struct NormalFieldPipeline {
    layout: BindGroupLayoutDescriptor,
    pipeline: CachedComputePipelineId,
}

impl NormalFieldPipeline {
    /// Queues the pipeline with `shader`.
    pub fn new(cache: &PipelineCache, shader: Handle<Shader>) -> Self {
        let layout = BindGroupLayoutDescriptor::new(
            "relief_normal_field_layout",
            &BindGroupLayoutEntries::sequential(
                ShaderStages::COMPUTE,
                (
                    storage_buffer::<Vec<bevy::math::Vec4>>(false),
                    storage_buffer_read_only::<Vec<u32>>(false),
                ),
            ),
        );
        let pipeline = cache.queue_compute_pipeline(ComputePipelineDescriptor {
            label: Some("relief_normal_field".into()),
            layout: vec![layout.clone(), shared_layout()],
            shader,
            entry_point: Some("evaluate_grid".into()),
            ..default()
        });
        Self { layout, pipeline }
    }
}

/// Evaluates the pending grids, one workgroup row per shape.
pub fn evaluate_normal_fields(
    mut buffers: ResMut<ShadingBuffers>,
    pipeline: Res<NormalFieldPipeline>,
    pipeline_cache: Res<PipelineCache>,
    device: Res<RenderDevice>,
    mut ctx: RenderContext,
) {
    if buffers.pending.is_empty() {
        return;
    }
    let (Some(compute), Some(fields), Some(shared)) = (
        pipeline_cache.get_compute_pipeline(pipeline.pipeline),
        buffers.fields.as_ref(),
        buffers.bind_group.as_ref(),
    ) else {
        return;
    };
    let layout = pipeline_cache.get_bind_group_layout(&pipeline.layout);
    let most = buffers
        .pending
        .iter()
        .filter_map(|&slot| buffers.layout.get(slot as usize))
        .map(|&(_, cells)| cells + 1)
        .max()
        .unwrap_or(1);
    ComputeJobs {
        label: "relief_normal_fields",
        pipeline: compute,
        jobs: &buffers.pending,
        columns: (most * most).div_ceil(WORKGROUP),
        shared,
    }
    .dispatch(&mut ctx, &device, |jobs| {
        device.create_bind_group(
            "relief_normal_field",
            &layout,
            &BindGroupEntries::sequential((fields.as_entire_binding(), jobs.as_entire_binding())),
        )
    });
    buffers.field_evaluations += buffers.pending.len() as u64;
    buffers.pending.clear();
}
