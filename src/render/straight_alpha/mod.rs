//! The straight-alpha pass: turns a view's premultiplied pixels into
//! straight colour (c = (c·a) / a) after the shapes, for views drawn on a
//! transparent background that others composite — sprites in a game's
//! camera, RGBA PNG frames and sprite sheets.
//!
//! Shader: `shaders/straight_alpha/straight_alpha.wgsl`.

use super::extract::ExtractedModelView;
use super::model_view_graph::{ModelViewGraph, ModelViewSystems};
use super::shader_sources::STRAIGHT_ALPHA;
use bevy::core_pipeline::FullscreenShader;
use bevy::platform::collections::HashMap;
use bevy::prelude::*;
use bevy::render::render_resource::binding_types::texture_2d;
use bevy::render::render_resource::{
    BindGroupEntries, BindGroupLayoutDescriptor, BindGroupLayoutEntries, CachedRenderPipelineId,
    ColorTargetState, ColorWrites, FragmentState, Operations, PipelineCache,
    RenderPassColorAttachment, RenderPassDescriptor, RenderPipelineDescriptor, ShaderStages,
    TextureFormat, TextureSampleType,
};
use bevy::render::renderer::{RenderContext, ViewQuery};
use bevy::render::view::ViewTarget;
use bevy::render::{Render, RenderApp, RenderStartup, RenderSystems};

/// Straightens the pixels of the views that ask for it: their pipelines
/// prepared with the bind groups, the pass in [`ModelViewGraph`]'s
/// post-process stage (after the shape pass).
pub struct StraightAlphaPlugin;

impl Plugin for StraightAlphaPlugin {
    fn build(&self, app: &mut App) {
        let shader = STRAIGHT_ALPHA.add_to(app);
        let Some(render_app) = app.get_sub_app_mut(RenderApp) else {
            return;
        };
        render_app
            .insert_resource(StraightAlphaShader(shader))
            .add_systems(RenderStartup, init_straight_alpha_pipelines)
            .add_systems(
                Render,
                prepare_straight_alpha_views.in_set(RenderSystems::PrepareBindGroups),
            )
            .add_systems(
                ModelViewGraph,
                straight_alpha_pass.in_set(ModelViewSystems::PostProcess),
            );
    }
}

/// The pass's shader, for its pipelines made at render start-up.
#[derive(Resource)]
struct StraightAlphaShader(Handle<Shader>);

/// Makes the pass's [`StraightAlphaPipelines`] (Bevy's full-screen
/// triangle is known once the render app starts).
fn init_straight_alpha_pipelines(
    mut commands: Commands,
    shader: Res<StraightAlphaShader>,
    fullscreen: Res<FullscreenShader>,
) {
    commands.insert_resource(StraightAlphaPipelines::new(
        fullscreen.clone(),
        shader.0.clone(),
    ));
}

/// The pass's shader and layout, and its pipelines queued so far (one per
/// main texture format).
#[derive(Resource)]
pub struct StraightAlphaPipelines {
    layout: BindGroupLayoutDescriptor,
    fullscreen: FullscreenShader,
    shader: Handle<Shader>,
    ids: HashMap<TextureFormat, CachedRenderPipelineId>,
}

impl StraightAlphaPipelines {
    /// Pipelines running `shader` over Bevy's full-screen triangle.
    pub fn new(fullscreen: FullscreenShader, shader: Handle<Shader>) -> Self {
        let layout = BindGroupLayoutDescriptor::new(
            "relief_straight_alpha_layout",
            &BindGroupLayoutEntries::single(
                ShaderStages::FRAGMENT,
                texture_2d(TextureSampleType::Float { filterable: false }),
            ),
        );
        Self {
            layout,
            fullscreen,
            shader,
            ids: HashMap::default(),
        }
    }

    /// The pipeline writing `format`, queued on first use.
    pub fn id(&mut self, cache: &PipelineCache, format: TextureFormat) -> CachedRenderPipelineId {
        if let Some(id) = self.ids.get(&format) {
            return *id;
        }
        let id = cache.queue_render_pipeline(RenderPipelineDescriptor {
            label: Some("relief_straight_alpha".into()),
            layout: vec![self.layout.clone()],
            vertex: self.fullscreen.to_vertex_state(),
            fragment: Some(FragmentState {
                shader: self.shader.clone(),
                shader_defs: Vec::new(),
                entry_point: Some("straighten".into()),
                targets: vec![Some(ColorTargetState {
                    format,
                    blend: None,
                    write_mask: ColorWrites::ALL,
                })],
            }),
            ..default()
        });
        self.ids.insert(format, id);
        id
    }
}

/// A view's straight-alpha pipeline, on the views that ask for the pass
/// ([`ExtractedModelView::straight_alpha`]); the pass skips the others.
#[derive(Component)]
pub struct StraightAlphaView {
    /// The pipeline writing the view's main texture format.
    pub pipeline: CachedRenderPipelineId,
}

/// Gives each model view that asks for straight alpha its pipeline (and
/// takes it from one that no longer asks).
pub fn prepare_straight_alpha_views(
    mut commands: Commands,
    views: Query<(Entity, &ExtractedModelView, &ViewTarget)>,
    mut pipelines: ResMut<StraightAlphaPipelines>,
    pipeline_cache: Res<PipelineCache>,
) {
    for (entity, view, target) in &views {
        let mut entity = commands.entity(entity);
        if view.straight_alpha {
            let pipeline = pipelines.id(&pipeline_cache, target.main_texture_format());
            entity.insert(StraightAlphaView { pipeline });
        } else {
            entity.remove::<StraightAlphaView>();
        }
    }
}

/// Straightens the view's pixels (views with a [`StraightAlphaView`]),
/// reading the main texture and writing its twin.
pub fn straight_alpha_pass(
    view: ViewQuery<(&ViewTarget, &StraightAlphaView)>,
    pipelines: Res<StraightAlphaPipelines>,
    pipeline_cache: Res<PipelineCache>,
    mut ctx: RenderContext,
) {
    let (target, straight) = view.into_inner();
    let Some(pipeline) = pipeline_cache.get_render_pipeline(straight.pipeline) else {
        return;
    };
    let post = target.post_process_write();
    let bind_group = ctx.render_device().create_bind_group(
        "relief_straight_alpha_bind_group",
        &pipeline_cache.get_bind_group_layout(&pipelines.layout),
        &BindGroupEntries::single(post.source),
    );
    let mut pass = ctx
        .command_encoder()
        .begin_render_pass(&RenderPassDescriptor {
            label: Some("relief_straight_alpha"),
            color_attachments: &[Some(RenderPassColorAttachment {
                view: post.destination,
                depth_slice: None,
                resolve_target: None,
                ops: Operations::default(),
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
    pass.set_pipeline(pipeline);
    pass.set_bind_group(0, &bind_group, &[]);
    pass.draw(0..3, 0..1);
}
