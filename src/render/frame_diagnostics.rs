//! What a benchmark reads from the render world: its work counters (grids
//! evaluated, spheres drawn), copied out every frame — with pipelined
//! rendering the render world lives on its own thread and is gone when the
//! app ends — and Bevy's GPU timing of every pass that opens a span.

use super::reference_sphere::ReferenceSpheres;
use super::shading::ShadingBuffers;
use bevy::prelude::*;
use bevy::render::{Render, RenderApp, RenderSystems};
use std::sync::{Arc, Mutex};

/// Bevy's render diagnostics: with timestamp queries, the GPU time of each
/// pass that opens a span, as `render/NAME/elapsed_gpu` diagnostics.
pub use bevy::render::diagnostic::RenderDiagnosticsPlugin as GpuPassTimingPlugin;

/// The work the render world did so far.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RenderWork {
    /// Normal-field grids evaluated.
    pub grids_evaluated: u64,
    /// Reference-sphere layers drawn.
    pub spheres_drawn: u64,
}

/// A handle on the render world's [`RenderWork`], shared with the render
/// world by [`RenderWorkPlugin`] and readable after the app is dropped.
#[derive(Resource, Clone, Default)]
pub struct RenderWorkCounters(Arc<Mutex<RenderWork>>);

impl RenderWorkCounters {
    /// The counters as last copied (after the render world's last frame).
    pub fn read(&self) -> RenderWork {
        self.0.lock().map_or(RenderWork::default(), |w| *w)
    }
}

/// Copies the render world's work counters into its [`RenderWorkCounters`]
/// at the end of every render frame.
pub struct RenderWorkPlugin(pub RenderWorkCounters);

impl Plugin for RenderWorkPlugin {
    fn build(&self, app: &mut App) {
        let Some(render) = app.get_sub_app_mut(RenderApp) else {
            return;
        };
        render
            .insert_resource(self.0.clone())
            .add_systems(Render, copy_counters.in_set(RenderSystems::Cleanup));
    }
}

fn copy_counters(
    counters: Res<RenderWorkCounters>,
    shading: Res<ShadingBuffers>,
    spheres: Res<ReferenceSpheres>,
) {
    if let Ok(mut work) = counters.0.lock() {
        *work = RenderWork {
            grids_evaluated: shading.field_evaluations,
            spheres_drawn: spheres.renders,
        };
    }
}
