//! The render schedule of a model camera's view, [`ModelViewGraph`], in
//! place of Bevy's 2D one, and the plugin that gives every
//! [`ModelCamera`] that schedule. The features add their passes to its
//! sets ([`ModelViewSystems`]), as Bevy's own add theirs to `Core2d`'s.

use super::shape_pass::views::ShapeViewResources;
use crate::view::ModelCamera;
use bevy::core_pipeline::upscaling::upscaling;
use bevy::ecs::schedule::{ScheduleBuildSettings, ScheduleLabel};
use bevy::prelude::*;
use bevy::render::RenderApp;
use bevy::render::camera::CameraRenderGraph;
use bevy::render::renderer::ViewQuery;

/// The render schedule of a model camera's view, in place of Bevy's 2D one
/// ([`bevy::core_pipeline::schedule::Core2d`]): the shape pass, the
/// straight-alpha pass, the upscaling copy to the target. A model camera
/// draws nothing but its model, so Bevy's 2D main pass only cleared the
/// view and resolved its MSAA samples, a second time before the shape
/// pass's own resolve: with a software rasteriser that was a whole
/// multisampled frame's work, every frame.
#[derive(ScheduleLabel, Debug, Clone, PartialEq, Eq, Hash, Default)]
pub struct ModelViewGraph;

/// The stages of [`ModelViewGraph`], run in this order; Bevy's upscaling
/// copy runs after the last.
#[derive(SystemSet, Debug, Clone, PartialEq, Eq, Hash)]
pub enum ModelViewSystems {
    /// Clears the view and draws its shapes ([`super::shape_pass`]).
    MainPass,
    /// Passes over the drawn picture ([`super::straight_alpha`]).
    PostProcess,
}

impl ModelViewGraph {
    /// The schedule with its stages ordered and no systems yet (no sync
    /// points: its systems only record GPU commands).
    pub fn base_schedule() -> Schedule {
        let mut schedule = Schedule::new(Self);
        schedule.set_build_settings(ScheduleBuildSettings {
            auto_insert_apply_deferred: false,
            ..default()
        });
        schedule
            .configure_sets((ModelViewSystems::MainPass, ModelViewSystems::PostProcess).chain());
        schedule
    }
}

/// Whether the view's picture is copied to its camera's target (Bevy's
/// upscaling pass): unless the shape pass drew straight into the target.
fn copies_to_target(view: ViewQuery<Option<&ShapeViewResources>>) -> bool {
    view.into_inner().is_none_or(|r| r.direct.is_none())
}

/// Makes every [`ModelCamera`] a camera drawn by [`ModelViewGraph`], whose
/// schedule it adds with the upscaling copy at its end. Added before the
/// features that add their passes to the schedule.
pub struct ModelViewGraphPlugin;

impl Plugin for ModelViewGraphPlugin {
    fn build(&self, app: &mut App) {
        // A model camera is a 2D camera drawn by its own schedule.
        app.register_required_components_with::<ModelCamera, CameraRenderGraph>(|| {
            CameraRenderGraph::new(ModelViewGraph)
        });
        let Some(render_app) = app.get_sub_app_mut(RenderApp) else {
            return;
        };
        render_app
            .add_schedule(ModelViewGraph::base_schedule())
            .add_systems(
                ModelViewGraph,
                upscaling
                    .run_if(copies_to_target)
                    .after(ModelViewSystems::PostProcess),
            );
    }
}
