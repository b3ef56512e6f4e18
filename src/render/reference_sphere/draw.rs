//! Drawing the dirty layers of the sphere array, each its own render pass
//! into the top-left square of its layer.

use super::ReferenceSpheres;
use bevy::prelude::*;
use bevy::render::diagnostic::RecordDiagnostics;
use bevy::render::render_resource::{
    LoadOp, Operations, PipelineCache, RenderPassColorAttachment, RenderPassDescriptor, StoreOp,
};
use bevy::render::renderer::RenderContext;

/// Draws the dirty layers (before the cameras, in the render graph).
pub fn draw_reference_spheres(
    mut spheres: ResMut<ReferenceSpheres>,
    pipeline_cache: Res<PipelineCache>,
    mut ctx: RenderContext,
) {
    if spheres.dirty.is_empty() {
        return;
    }
    let (Some(pipeline), Some(bind_group)) = (
        pipeline_cache.get_render_pipeline(spheres.pipeline),
        spheres.bind_group.as_ref(),
    ) else {
        return;
    };
    let diagnostics = ctx.diagnostic_recorder();
    let diagnostics = diagnostics.as_deref();
    let encoder = ctx.command_encoder();
    let span = diagnostics.time_span(encoder, "relief_reference_spheres");
    for &layer in &spheres.dirty {
        let Some(view) = spheres.layer_views.get(layer as usize) else {
            continue;
        };
        let mut pass = encoder.begin_render_pass(&RenderPassDescriptor {
            label: Some("relief_reference_sphere"),
            color_attachments: &[Some(RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: Operations {
                    load: LoadOp::Clear(Default::default()),
                    store: StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        let side = spheres.layer_side(layer).max(1) as f32;
        pass.set_viewport(0.0, 0.0, side, side, 0.0, 1.0);
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, bind_group, &[]);
        pass.draw(0..3, layer..layer + 1);
    }
    span.end(encoder);
    let drawn = spheres.dirty.len() as u64;
    spheres.renders += drawn;
    spheres.dirty.clear();
}
