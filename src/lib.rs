//! Relief: interactive shading of 2.5D models.
//!
//! An artist draws a few key views of an object as filled cubic-spline
//! shapes; Relief interpolates them into a 2.5D model that turns to any
//! pitch/yaw with a plausible depth order. See `docs/architecture.md`
//! for how data flows through the modules.

pub mod cli;
pub mod editor;
pub mod headless;
pub mod live;
pub mod logging;
pub mod math;
pub mod model;
pub mod render;
pub mod scene;
pub mod timeline;
pub mod view;
pub mod viewer;

use bevy::app::PluginGroupBuilder;
use bevy::prelude::*;

/// What a Bevy app adds to draw Relief's models: [`ReliefPlugin`] and
/// [`render::ShapeRenderPlugin`], after Bevy's `DefaultPlugins`. See
/// [`render::model_image`] for showing models among an app's own sprites.
///
/// ```no_run
/// use bevy::prelude::*;
/// App::new()
///     .add_plugins((DefaultPlugins, relief::ReliefPlugins))
///     .run();
/// ```
pub struct ReliefPlugins;

impl PluginGroup for ReliefPlugins {
    fn build(self) -> PluginGroupBuilder {
        PluginGroupBuilder::start::<Self>()
            .add(ReliefPlugin)
            .add(render::ShapeRenderPlugin)
    }
}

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
