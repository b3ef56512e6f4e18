//! The shape pass system: clears the view and draws its shapes back to
//! front, each shape's fill (stencil, then the shaded cover), its stroke
//! and its fur.

use super::pipelines::{CoverKind, ShapePipelineIds};
use super::progress::ShapePassProgress;
use super::views::ShapeViewResources;
use crate::render::extract::ExtractedModelView;
use crate::render::fur::FurBuffers;
use crate::render::prepare::{GpuShape, GpuShapes};
use crate::render::reference_sphere::ReferenceSpheres;
use crate::render::shading::ShadingBuffers;
use crate::render::straight_alpha::StraightAlphaView;
use crate::scene::format::FillRule;
use crate::view::ViewOutput;
use bevy::prelude::*;
use bevy::render::camera::ExtractedCamera;
use bevy::render::diagnostic::RecordDiagnostics;
use bevy::render::render_phase::TrackedRenderPass;
use bevy::render::render_resource::{
    CachedRenderPipelineId, LoadOp, Operations, PipelineCache, RenderPassColorAttachment,
    RenderPassDepthStencilAttachment, RenderPassDescriptor, RenderPipeline, StoreOp,
};
use bevy::render::renderer::{RenderContext, ViewQuery};
use bevy::render::view::ViewTarget;

/// The shape pass's pipelines, once all are compiled.
struct Pipelines<'a> {
    stencil_non_zero: &'a RenderPipeline,
    stencil_even_odd: &'a RenderPipeline,
    pulled_non_zero: &'a RenderPipeline,
    pulled_even_odd: &'a RenderPipeline,
    stroke: &'a RenderPipeline,
    stroke_segments: &'a RenderPipeline,
    stroke_joins: &'a RenderPipeline,
    stroke_clear: &'a RenderPipeline,
    fur: &'a RenderPipeline,
}

impl<'a> Pipelines<'a> {
    fn get(cache: &'a PipelineCache, ids: &ShapePipelineIds) -> Option<Self> {
        Some(Self {
            stencil_non_zero: cache.get_render_pipeline(ids.stencil_non_zero)?,
            stencil_even_odd: cache.get_render_pipeline(ids.stencil_even_odd)?,
            pulled_non_zero: cache.get_render_pipeline(ids.pulled_non_zero)?,
            pulled_even_odd: cache.get_render_pipeline(ids.pulled_even_odd)?,
            stroke: cache.get_render_pipeline(ids.stroke)?,
            stroke_segments: cache.get_render_pipeline(ids.stroke_segments)?,
            stroke_joins: cache.get_render_pipeline(ids.stroke_joins)?,
            stroke_clear: cache.get_render_pipeline(ids.stroke_clear)?,
            fur: cache.get_render_pipeline(ids.fur)?,
        })
    }
}

/// Where the shape pass draws: the view's main texture (resolved into it
/// with MSAA), or with `direct` (the clear colour, see
/// [`super::views::direct_output`]) the camera's target itself,
/// cleared to that colour; the MSAA samples are then not kept.
fn colour_attachment(target: &ViewTarget, direct: Option<Color>) -> RenderPassColorAttachment<'_> {
    let (Some(clear), Some(out)) = (direct, target.out_texture()) else {
        return target.get_color_attachment();
    };
    let load = LoadOp::Clear(LinearRgba::from(clear).into());
    match target.sampled_main_texture_view() {
        Some(samples) => RenderPassColorAttachment {
            view: samples,
            depth_slice: None,
            resolve_target: Some(out),
            ops: Operations {
                load,
                store: StoreOp::Discard,
            },
        },
        None => RenderPassColorAttachment {
            view: out,
            depth_slice: None,
            resolve_target: None,
            ops: Operations {
                load,
                store: StoreOp::Store,
            },
        },
    }
}

/// The components of the view the shape pass draws.
type ShapeViewQuery = (
    &'static ExtractedCamera,
    &'static ViewTarget,
    Option<&'static ExtractedModelView>,
    Option<&'static ShapeViewResources>,
    Option<&'static StraightAlphaView>,
);

/// Clears the view's main colour target and draws its shapes into it.
pub fn shape_pass(
    view: ViewQuery<ShapeViewQuery>,
    gpu: Res<GpuShapes>,
    shading: Res<ShadingBuffers>,
    spheres: Res<ReferenceSpheres>,
    fur: Res<FurBuffers>,
    pipeline_cache: Res<PipelineCache>,
    progress: Res<ShapePassProgress>,
    mut ctx: RenderContext,
) {
    let (camera, target, model_view, resources, straight) = view.into_inner();
    let direct = resources.and_then(|r| r.direct);
    let ready = model_view
        .zip(resources)
        .and_then(|(model_view, resources)| {
            Pipelines::get(&pipeline_cache, &resources.pipelines)
                .map(|pipelines| (model_view, resources, pipelines))
        });
    let Some((model_view, resources, pipelines)) = ready else {
        // Nothing to draw yet (no model, or pipelines compiling): the view
        // is still cleared, as no other pass of its schedule clears it.
        ctx.begin_tracked_render_pass(RenderPassDescriptor {
            label: Some("relief_shape_pass"),
            color_attachments: &[Some(colour_attachment(target, direct))],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        return;
    };
    let diagnostics = ctx.diagnostic_recorder();
    let diagnostics = diagnostics.as_deref();
    let mut pass = begin_pass(&mut ctx, target, direct, resources);
    let span = diagnostics.pass_span(&mut pass, "relief_shapes");
    if let Some(viewport) = camera.viewport.as_ref() {
        pass.set_camera_viewport(viewport);
    }
    pass.set_bind_group(0, &resources.bind_group, &[]);
    pass.set_bind_group(1, &resources.shared, &[]);
    pass.set_stencil_reference(0);
    // Complete only when every grid and sphere this frame reads is up to date.
    // and the straight-alpha pass after it can run.
    let straight_ready =
        straight.is_none_or(|s| pipeline_cache.get_render_pipeline(s.pipeline).is_some());
    let mut complete = shading.pending.is_empty()
        && spheres.dirty.is_empty()
        && fur.pending.is_empty()
        && straight_ready;
    let draws = ShapeDraws {
        shading: &shading,
        fur: &fur,
        pipeline_cache: &pipeline_cache,
        pipelines,
        covers: &resources.covers,
        output: model_view.output,
    };
    for entity in &model_view.draw_order {
        let Some(shape) = gpu.shapes.get(entity) else {
            complete = false;
            continue;
        };
        complete &= draws.draw(&mut pass, *entity, shape);
    }
    span.end(&mut pass);
    if complete {
        progress.record_complete(model_view.tag);
    }
}

/// Begins the pass over the view's colour target and its stencil, the
/// stencil cleared.
fn begin_pass<'a>(
    ctx: &'a mut RenderContext,
    target: &'a ViewTarget,
    direct: Option<Color>,
    resources: &'a ShapeViewResources,
) -> TrackedRenderPass<'a> {
    let color = colour_attachment(target, direct);
    ctx.begin_tracked_render_pass(RenderPassDescriptor {
        label: Some("relief_shape_pass"),
        color_attachments: &[Some(color)],
        depth_stencil_attachment: Some(RenderPassDepthStencilAttachment {
            view: &resources.stencil.default_view,
            depth_ops: None,
            stencil_ops: Some(Operations {
                load: LoadOp::Clear(0),
                store: StoreOp::Discard,
            }),
        }),
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}

/// What drawing a view's shapes reads besides the shapes.
struct ShapeDraws<'a> {
    shading: &'a ShadingBuffers,
    fur: &'a FurBuffers,
    pipeline_cache: &'a PipelineCache,
    pipelines: Pipelines<'a>,
    /// The view's cover pipelines, by kind of shape.
    covers: &'a [(CoverKind, CachedRenderPipelineId)],
    /// What the view draws.
    output: ViewOutput,
}

impl<'a> ShapeDraws<'a> {
    /// Draws `shape` (of `entity`): its fill, stroke and fur, in that
    /// order. `false` when its fill was left out (its cover not compiled).
    fn draw(&self, pass: &mut TrackedRenderPass<'a>, entity: Entity, shape: &'a GpuShape) -> bool {
        let instance = shape.slot..shape.slot + 1;
        // A boolean region's fill triangles and stroke are in its vertex buffer.
        if let Some(buffer) = &shape.buffer {
            pass.set_vertex_buffer(0, buffer.slice(..));
        }
        let cover = self.cover(shape);
        let complete = cover.is_some() || shape.fill.is_empty();
        if let (false, Some(cover)) = (shape.fill.is_empty(), cover) {
            self.draw_fill(pass, shape, cover);
        }
        if !shape.stroke_clear.is_empty() {
            self.draw_stroke(pass, shape);
        }
        // Normal and depth maps have no fur.
        let data_map = self.output != ViewOutput::Color;
        if let (Some(range), Some(strands), false) = (
            self.fur.ranges.get(&entity),
            self.fur.vertices.as_ref(),
            data_map,
        ) {
            pass.set_render_pipeline(self.pipelines.fur);
            pass.set_vertex_buffer(0, strands.slice(..));
            pass.draw(range.clone(), instance);
        }
        complete
    }

    /// The cover pipeline of the shape's kind, compiled when the kind
    /// first appeared: until then the fill is left out.
    fn cover(&self, shape: &GpuShape) -> Option<&'a RenderPipeline> {
        self.shading
            .drawn_records
            .get(shape.slot as usize)
            .map(|record| CoverKind::of(record, self.output))
            .and_then(|kind| self.covers.iter().find(|(k, _)| *k == kind))
            .and_then(|(_, id)| self.pipeline_cache.get_render_pipeline(*id))
    }

    /// The fill: its triangles into the stencil by its rule, then the
    /// shaded cover where the stencil is set.
    fn draw_fill(
        &self,
        pass: &mut TrackedRenderPass<'a>,
        shape: &'a GpuShape,
        cover: &'a RenderPipeline,
    ) {
        let instance = shape.slot..shape.slot + 1;
        let pipelines = &self.pipelines;
        pass.set_render_pipeline(match (shape.pulled, shape.fill_rule) {
            (false, FillRule::NonZero) => pipelines.stencil_non_zero,
            (false, FillRule::EvenOdd) => pipelines.stencil_even_odd,
            (true, FillRule::NonZero) => pipelines.pulled_non_zero,
            (true, FillRule::EvenOdd) => pipelines.pulled_even_odd,
        });
        pass.draw(shape.fill.clone(), instance.clone());
        pass.set_render_pipeline(cover);
        pass.draw(shape.cover.clone(), instance);
    }

    /// The stroke: its segments and joins where the stencil is clear, then
    /// the stencil cleared under it.
    fn draw_stroke(&self, pass: &mut TrackedRenderPass<'a>, shape: &'a GpuShape) {
        let instance = shape.slot..shape.slot + 1;
        let pipelines = &self.pipelines;
        if !shape.stroke.is_empty() {
            pass.set_render_pipeline(if shape.pulled {
                pipelines.stroke_segments
            } else {
                pipelines.stroke
            });
            pass.draw(shape.stroke.clone(), instance.clone());
        }
        if !shape.joins.is_empty() {
            pass.set_render_pipeline(pipelines.stroke_joins);
            pass.draw(shape.joins.clone(), instance.clone());
        }
        pass.set_render_pipeline(pipelines.stroke_clear);
        pass.draw(shape.stroke_clear.clone(), instance);
    }
}
