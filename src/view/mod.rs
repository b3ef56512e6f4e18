//! Cameras that show a model: which scene root they look at, the user's
//! zoom and pan, and the [`Framing`](crate::math::framing::Framing) that the
//! renderer draws with. Main world only; the render stage reads
//! [`ModelFraming`] through extraction.

pub mod camera;

pub use camera::{FrameTag, ModelCamera, ModelFraming, ViewOutput, frame_model_cameras, orbit};

use bevy::prelude::*;

/// The scene time in seconds that time-dependent effects (lava) read; set by
/// the timeline or the command line, never taken from the wall clock.
#[derive(Resource, Clone, Copy, Debug, Default, PartialEq)]
pub struct SceneTime(pub f64);

/// Keeps every [`ModelCamera`]'s framing up to date.
pub struct ViewPlugin;

impl Plugin for ViewPlugin {
    fn build(&self, app: &mut App) {
        app.init_resource::<SceneTime>().add_systems(
            PostUpdate,
            frame_model_cameras.after(bevy::camera::CameraUpdateSystems),
        );
    }
}
