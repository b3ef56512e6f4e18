//! `relief live SCENE`'s window: the model posed by a [`TrackingSource`]
//! ([`LivePlugin`]), on a background of any colour or transparent (for
//! OBS and the like to capture), the tracking's state and the packet
//! counters in a status line at the bottom of the window (egui; `H` hides
//! it for a clean capture) and in the title, refreshed four times a second.

use crate::ReliefPlugin;
use crate::live::{LivePlugin, TrackingSource};
use crate::logging::log_plugin;
use crate::model::ReliefScene;
use crate::render::{ShapeRenderPlugin, antialiasing, overlay_camera};
use crate::scene::color::Color as SceneColor;
use crate::scene::{LoadedScene, SceneAsset};
use crate::timeline::TimelineChannels;
use crate::view::ModelCamera;
use bevy::camera::visibility::RenderLayers;
use bevy::prelude::*;
use bevy::window::{CompositeAlphaMode, PrimaryWindow, WindowResolution};
use bevy_egui::{
    EguiContexts, EguiGlobalSettings, EguiPlugin, EguiPrimaryContextPass, PrimaryEguiContext, egui,
};

/// The window's alpha mode on a transparent background. Blending onto a
/// target cleared to transparent black leaves premultiplied colours, and
/// X11/Wayland surfaces (lavapipe's, Mesa's) offer `PreMultiplied` and
/// `Inherit` but not `PostMultiplied` (which wgpu refused: the window
/// never drew); macOS's offer `PostMultiplied`, as Bevy's
/// `transparent_window` example picks (and elsewhere, as it does, `Auto`).
#[cfg(target_os = "macos")]
const TRANSPARENT_ALPHA_MODE: CompositeAlphaMode = CompositeAlphaMode::PostMultiplied;
#[cfg(target_os = "linux")]
const TRANSPARENT_ALPHA_MODE: CompositeAlphaMode = CompositeAlphaMode::PreMultiplied;
#[cfg(not(any(target_os = "macos", target_os = "linux")))]
const TRANSPARENT_ALPHA_MODE: CompositeAlphaMode = CompositeAlphaMode::Auto;

/// The scene, its source and the background, until start-up spawns them.
#[derive(Resource)]
struct PendingLive(Option<(LoadedScene, TrackingSource)>, SceneColor);

/// The model's name, for the title, and its refresh timer.
#[derive(Resource)]
struct LiveTitle(String, Timer);

/// The status line: its text, whether tracking is lost (drawn in amber),
/// whether it is shown (`H` toggles).
#[derive(Resource)]
struct StatusLine {
    text: String,
    lost: bool,
    shown: bool,
}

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
                        TRANSPARENT_ALPHA_MODE
                    } else {
                        CompositeAlphaMode::Auto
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
        LivePlugin,
        EguiPlugin::default(),
    ))
    .insert_resource(EguiGlobalSettings {
        auto_create_primary_context: false,
        ..default()
    })
    .insert_resource(StatusLine {
        text: "waiting — no packet yet".into(),
        lost: false,
        shown: true,
    })
    .insert_resource(PendingLive(Some((scene, source)), background))
    .insert_resource(LiveTitle(
        name,
        Timer::from_seconds(0.25, TimerMode::Repeating),
    ))
    .add_systems(Startup, spawn_live)
    .add_systems(Update, (show_status, toggle_status))
    .add_systems(EguiPrimaryContextPass, draw_status);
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
    // egui's own camera, drawn over the model's without clearing it (so a
    // transparent background stays transparent around the status line).
    commands.spawn((
        PrimaryEguiContext,
        Camera2d,
        RenderLayers::none(),
        overlay_camera(1),
    ));
}

/// `H` shows or hides the status line.
fn toggle_status(keys: Res<ButtonInput<KeyCode>>, mut line: ResMut<StatusLine>) {
    if keys.just_pressed(KeyCode::KeyH) {
        line.shown = !line.shown;
    }
}

/// The status line, bottom left: the tracking's state and the counters.
fn draw_status(mut contexts: EguiContexts, line: Res<StatusLine>) -> Result {
    if !line.shown {
        return Ok(());
    }
    let ctx = contexts.ctx_mut()?;
    let colour = if line.lost {
        egui::Color32::from_rgb(255, 190, 60)
    } else {
        egui::Color32::WHITE
    };
    egui::Area::new(egui::Id::new("relief live status"))
        .anchor(egui::Align2::LEFT_BOTTOM, [6.0, -6.0])
        .interactable(false)
        .show(ctx, |ui| {
            egui::Frame::new()
                .fill(egui::Color32::from_black_alpha(170))
                .inner_margin(egui::Margin::symmetric(6, 3))
                .corner_radius(3.0)
                .show(ui, |ui| {
                    let text = egui::RichText::new(&line.text).color(colour).monospace();
                    ui.add(egui::Label::new(text).wrap_mode(egui::TextWrapMode::Extend));
                });
        });
    Ok(())
}

/// The title, `Relief live — NAME — tracking — packets 1200 (used 1198), …`,
/// and the status line (the same without the name, `H` to hide).
fn show_status(
    time: Res<Time>,
    mut title: ResMut<LiveTitle>,
    mut line: ResMut<StatusLine>,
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
    let counts = source.counts().summary();
    window.title = format!("Relief live — {} — {status} — {counts}{latency}", title.0);
    line.text = format!("{status} — {counts}{latency}   (H hides this line)");
    line.lost = status.starts_with("lost");
}
