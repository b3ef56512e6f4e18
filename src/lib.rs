//! Relief: interactive shading of 2.5D models.
//!
//! An artist draws a few key views of an object as filled cubic-spline
//! shapes; Relief interpolates them into a 2.5D model that turns to any
//! pitch/yaw with a plausible depth order. See the README's architecture
//! section for how data flows through the modules.

pub mod cli;
pub mod editor;
pub mod fuzz;
pub mod logging;
pub mod math;
pub mod model;
pub mod render;
pub mod scene;
pub mod timeline;
pub mod view;
pub mod viewer;

use bevy::prelude::*;

/// Everything Relief adds to a Bevy app's main world: scenes as assets and
/// entities, the model systems, the timeline and camera framing. Drawing is
/// [`render::ShapeRenderPlugin`], added by apps that have a renderer.
pub struct ReliefPlugin;

impl Plugin for ReliefPlugin {
    fn build(&self, app: &mut App) {
        app.add_plugins((
            scene::ScenePlugin,
            model::ModelPlugin,
            timeline::TimelinePlugin,
            view::ViewPlugin,
        ));
    }
}
