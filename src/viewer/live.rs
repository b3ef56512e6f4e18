//! `relief live SCENE`'s window: the model posed by a [`TrackingSource`]
//! ([`LivePlugin`]), on a background of any colour or transparent (for
//! OBS and the like to capture), the tracking's state and the packet
//! counters in the title, refreshed four times a second.

use crate::ReliefPlugin;
use crate::live::{LivePlugin, TrackingSource};
use crate::logging::log_plugin;
use crate::model::ReliefScene;
use crate::render::{ShapeRenderPlugin, antialiasing};
use crate::scene::color::Color as SceneColor;
use crate::scene::{LoadedScene, SceneAsset};
use crate::timeline::TimelineChannels;
use crate::view::ModelCamera;
use bevy::prelude::*;
use bevy::window::{CompositeAlphaMode, PrimaryWindow, WindowResolution};

/// The scene, its source and the background, until start-up spawns them.
#[derive(Resource)]
struct PendingLive(Option<(LoadedScene, TrackingSource)>, SceneColor);

/// The model's name, for the title.
#[derive(Resource)]
struct LiveTitle(String, Timer);

/// Opens the window; returns when it is closed.
pub fn run_live_viewer(
    scene: LoadedScene,
    name: String,
    size: UVec2,
    source: TrackingSource,
    background: SceneColor,
) {
    let transparent = background.a < 255;
    let mut app = App::new();
    app.add_plugins(
        DefaultPlugins
            .set(WindowPlugin {
                primary_window: Some(Window {
                    title: format!("Relief live — {name}"),
                    resolution: WindowResolution::new(size.x, size.y),
                    transparent,
                    composite_alpha_mode: if transparent {
                        CompositeAlphaMode::PostMultiplied
                    } else {
                        CompositeAlphaMode::Auto
                    },
                    ..default()
                }),
                ..default()
            })
            .set(log_plugin()),
    )
    .add_plugins((ReliefPlugin, ShapeRenderPlugin, LivePlugin))
    .insert_resource(PendingLive(Some((scene, source)), background))
    .insert_resource(LiveTitle(
        name,
        Timer::from_seconds(0.25, TimerMode::Repeating),
    ))
    .add_systems(Startup, spawn_live)
    .add_systems(Update, show_status);
    app.run();
}

fn spawn_live(
    mut commands: Commands,
    mut pending: ResMut<PendingLive>,
    mut scenes: ResMut<Assets<SceneAsset>>,
) {
    let background = pending.1;
    let Some((scene, source)) = pending.0.take() else {
        return;
    };
    let root = commands
        .spawn((
            ReliefScene(scenes.add(SceneAsset { scene })),
            source,
            TimelineChannels::NONE,
        ))
        .id();
    let [r, g, b, a] =
        [background.r, background.g, background.b, background.a].map(|c| c as f32 / 255.0);
    commands.spawn((
        ModelCamera::new(root),
        Camera {
            clear_color: ClearColorConfig::Custom(Color::srgba(r, g, b, a)),
            ..default()
        },
        antialiasing(4),
    ));
}

/// The title: `Relief live — NAME — tracking — packets 1200 (used 1198), …`.
fn show_status(
    time: Res<Time>,
    mut title: ResMut<LiveTitle>,
    sources: Query<&TrackingSource>,
    mut windows: Query<&mut Window, With<PrimaryWindow>>,
) {
    if !title.1.tick(time.delta()).just_finished() {
        return;
    }
    let (Ok(source), Ok(mut window)) = (sources.single(), windows.single_mut()) else {
        return;
    };
    let status = source.pose.as_ref().map_or("waiting", |p| p.status.name());
    let latency = source.latency.map_or(String::new(), |d| {
        format!(" — latency {:.1} ms", d.as_secs_f64() * 1000.0)
    });
    window.title = format!(
        "Relief live — {} — {status} — {}{latency}",
        title.0,
        source.counts().summary()
    );
}
