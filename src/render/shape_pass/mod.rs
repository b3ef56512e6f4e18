//! The shape pass: the first render system of a model camera's schedule
//! ([`ModelViewGraph`]), clearing the view and drawing its shapes back to
//! front ([`pass`]; see [`pipelines`] for how fills and strokes use the
//! stencil), with its per-view resources ([`views`]) and the frames it
//! drew completely ([`progress`]).
//!
//! Shader: `shaders/shape_pass/shape.wgsl` (stencil fills, shaded covers,
//! strokes, fur strands), importing `relief::shading_common`.

pub mod pass;
pub mod pipelines;
pub mod progress;
pub mod views;

pub use pass::shape_pass;
pub use progress::ShapePassProgress;

use super::PrepareSystems;
use super::model_view_graph::{ModelViewGraph, ModelViewSystems};
use super::prepare::{GpuShapes, prepare_shapes};
use super::shader_sources::SHAPE;
use bevy::prelude::*;
use bevy::render::{Render, RenderApp, RenderSystems};
use pipelines::ShapePipelines;
use views::prepare_shape_views;

/// Draws the shapes of every model view: uploads each shape's draws, gives
/// each view its resources, runs the pass in [`ModelViewGraph`]'s main
/// stage and shares the [`ShapePassProgress`] with the main world.
pub struct ShapePassPlugin;

impl Plugin for ShapePassPlugin {
    fn build(&self, app: &mut App) {
        let shader = SHAPE.add_to(app);
        let progress = ShapePassProgress::default();
        app.insert_resource(progress.clone());
        let Some(render_app) = app.get_sub_app_mut(RenderApp) else {
            return;
        };
        render_app
            .insert_resource(progress)
            .insert_resource(ShapePipelines::new(shader))
            .init_resource::<GpuShapes>()
            .add_systems(
                Render,
                (
                    prepare_shapes.in_set(PrepareSystems::Shapes),
                    prepare_shape_views.in_set(RenderSystems::PrepareBindGroups),
                ),
            )
            .add_systems(
                ModelViewGraph,
                shape_pass.in_set(ModelViewSystems::MainPass),
            );
    }
}
