//! `relief view`: a window showing a scene, turned with the mouse.
//!
//! Left-drag turns the model (pitch clamped to ±90°), the wheel zooms, right-
//! drag pans; keys 1–6 jump to the front, back, left, right, top and bottom
//! views and 0 resets zoom and pan. The title shows the orientation.

pub mod controls;
pub mod held_parameters;
pub mod live;

use crate::ReliefPlugin;
use crate::logging::log_plugin;
use crate::model::ReliefScene;
use crate::render::{ShapeRenderPlugin, antialiasing};
use crate::scene::{LoadedScene, SceneAsset};
use crate::view::ModelCamera;
use bevy::prelude::*;
use bevy::window::{PresentMode, WindowResolution};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// How the viewer runs.
#[derive(Clone, Debug)]
pub struct ViewerOptions {
    /// Shown in the title.
    pub name: String,
    /// Window size in pixels.
    pub size: UVec2,
    /// Instead of waiting for the user: spin the model for this long, without
    /// vsync, then print the frame rate and quit.
    pub benchmark: Option<Duration>,
    /// MSAA samples per pixel (see [`crate::render::MSAA_SAMPLES`]).
    pub msaa: u32,
    /// Expression parameters held at these values while viewing, by name,
    /// over the timeline's keys (see [`held_parameters`]).
    pub parameters: Vec<(String, f64)>,
}

/// Frames drawn and time taken by a benchmark run.
#[derive(Clone, Copy, Debug, Default)]
pub struct ViewerBenchmark {
    /// Frames counted.
    pub frames: u64,
    /// Over this long.
    pub seconds: f64,
}

/// Opens the window; returns when it is closed (or the benchmark is over).
pub fn run_viewer(scene: LoadedScene, options: ViewerOptions) -> Option<ViewerBenchmark> {
    let result = Arc::new(Mutex::new(None));
    let mut app = App::new();
    app.add_plugins(
        DefaultPlugins
            .set(WindowPlugin {
                primary_window: Some(Window {
                    title: format!("Relief — {}", options.name),
                    resolution: WindowResolution::new(options.size.x, options.size.y),
                    present_mode: if options.benchmark.is_some() {
                        PresentMode::AutoNoVsync
                    } else {
                        PresentMode::AutoVsync
                    },
                    ..default()
                }),
                ..default()
            })
            .set(log_plugin()),
    )
    .add_plugins((
        ReliefPlugin,
        ShapeRenderPlugin,
        controls::ViewerControlsPlugin,
        held_parameters::HeldParametersPlugin,
    ))
    .insert_resource(held_parameters::HeldParameters(options.parameters.clone()))
    .insert_resource(controls::ViewerTitle(options.name.clone()))
    .insert_resource(PendingScene(Some((scene, options.msaa))));
    if let Some(duration) = options.benchmark {
        app.insert_resource(controls::Benchmark::new(duration, result.clone()));
    }
    app.add_systems(Startup, spawn_scene_and_camera);
    app.run();
    result.lock().ok().and_then(|r| *r)
}

/// The scene to spawn at start-up, and the camera's MSAA samples.
#[derive(Resource)]
struct PendingScene(Option<(LoadedScene, u32)>);

fn spawn_scene_and_camera(
    mut commands: Commands,
    mut pending: ResMut<PendingScene>,
    mut scenes: ResMut<Assets<SceneAsset>>,
) {
    let Some((scene, msaa)) = pending.0.take() else {
        return;
    };
    let root = commands
        .spawn(ReliefScene(scenes.add(SceneAsset { scene })))
        .id();
    commands.spawn((
        ModelCamera::new(root),
        Camera {
            clear_color: ClearColorConfig::Custom(Color::WHITE),
            ..default()
        },
        antialiasing(msaa),
    ));
}
