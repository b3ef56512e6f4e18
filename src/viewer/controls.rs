//! Mouse and keyboard control of the viewer's orientation, zoom and pan.

use super::ViewerBenchmark;
use crate::math::DVec2;
use crate::math::orientation::Orientation;
use crate::model::SceneTimeline;
use crate::model::{ModelOrientation, ModelRoll, ModelSystems};
use crate::timeline::{Playback, TimelineSystems, is_animated, stepped_time, timeline_frames};
use crate::view::camera::PIXELS_PER_LINE;
use crate::view::camera::{DragKind, drag_kind, roll_by_drag, unrolled_drag};
use crate::view::{ModelCamera, SceneTime, orbit};
use bevy::app::AppExit;
use bevy::input::mouse::{AccumulatedMouseMotion, AccumulatedMouseScroll, MouseScrollUnit};
use bevy::prelude::*;
use bevy::window::PrimaryWindow;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Benchmark spin, degrees of yaw per frame.
const BENCHMARK_DEGREES_PER_FRAME: f64 = 3.0;
/// Frames spun before the benchmark clock starts (pipelines compile meanwhile).
const BENCHMARK_WARM_UP_FRAMES: u32 = 10;

/// The named views on keys 1–6, (pitch, yaw) in degrees.
pub const NAMED_VIEWS: [(KeyCode, &str, f64, f64); 6] = [
    (KeyCode::Digit1, "front", 0.0, 0.0),
    (KeyCode::Digit2, "back", 0.0, 180.0),
    (KeyCode::Digit3, "left", 0.0, -90.0),
    (KeyCode::Digit4, "right", 0.0, 90.0),
    (KeyCode::Digit5, "top", 90.0, 0.0),
    (KeyCode::Digit6, "bottom", -90.0, 0.0),
];

/// The scene name in the window title.
#[derive(Resource, Clone, Debug)]
pub struct ViewerTitle(pub String);

/// A timed spin that counts frames (see [`super::ViewerOptions::benchmark`]).
#[derive(Resource)]
pub struct Benchmark {
    duration: Duration,
    warm_up: u32,
    started: Option<Instant>,
    frames: u64,
    result: Arc<Mutex<Option<ViewerBenchmark>>>,
}

impl Benchmark {
    /// Spins for `duration` once the model is on screen; writes the count to `result`.
    pub fn new(duration: Duration, result: Arc<Mutex<Option<ViewerBenchmark>>>) -> Self {
        Self {
            duration,
            warm_up: BENCHMARK_WARM_UP_FRAMES,
            started: None,
            frames: 0,
            result,
        }
    }
}

/// Orbit, zoom, pan, named views, window title.
pub struct ViewerControlsPlugin;

impl Plugin for ViewerControlsPlugin {
    fn build(&self, app: &mut App) {
        app.add_systems(
            Update,
            (
                (turn_with_mouse_and_keys, spin_for_benchmark).before(ModelSystems::Pose),
                play_with_keys.before(TimelineSystems::Advance),
                show_orientation_in_title.after(ModelSystems::Pose),
            ),
        );
    }
}

/// Turns the model (left drag inside the trackball, keys 1–6), rolls it
/// (left drag that starts outside the ball; R resets), zooms (wheel) and
/// pans (right drag).
#[allow(clippy::too_many_arguments)]
pub fn turn_with_mouse_and_keys(
    buttons: Res<ButtonInput<MouseButton>>,
    keys: Res<ButtonInput<KeyCode>>,
    motion: Res<AccumulatedMouseMotion>,
    scroll: Res<AccumulatedMouseScroll>,
    windows: Query<&Window, With<PrimaryWindow>>,
    mut cameras: Query<(&mut ModelCamera, &Camera)>,
    mut roots: Query<(&mut ModelOrientation, &mut ModelRoll)>,
    mut drag: Local<Option<DragKind>>,
) {
    let cursor = windows
        .single()
        .ok()
        .and_then(|w| w.physical_cursor_position())
        .map(|p| DVec2::new(f64::from(p.x), f64::from(p.y)));
    if !buttons.pressed(MouseButton::Left) {
        *drag = None;
    }
    for (mut camera, view) in &mut cameras {
        let Ok((mut orientation, mut roll)) = roots.get_mut(camera.root) else {
            continue;
        };
        let size = view
            .physical_viewport_size()
            .map_or(DVec2::ONE, |s| DVec2::new(f64::from(s.x), f64::from(s.y)));
        let delta = DVec2::new(f64::from(motion.delta.x), f64::from(motion.delta.y));
        if buttons.just_pressed(MouseButton::Left)
            && let Some(at) = cursor
        {
            *drag = Some(drag_kind(at, size));
        }
        if buttons.pressed(MouseButton::Left) && delta != DVec2::ZERO {
            match (*drag, cursor) {
                (Some(DragKind::Roll), Some(at)) => {
                    roll.0 = roll_by_drag(roll.0, at - delta, at, size);
                }
                _ => orientation.0 = orbit(orientation.0, unrolled_drag(delta, roll.0)),
            }
        }
        if keys.just_pressed(KeyCode::KeyR) && roll.0 != 0.0 {
            roll.0 = 0.0;
        }
        if buttons.pressed(MouseButton::Right) && delta != DVec2::ZERO {
            camera.pan += DVec2::new(delta.x, -delta.y);
        }
        let lines = f64::from(scroll.delta.y)
            / match scroll.unit {
                MouseScrollUnit::Line => 1.0,
                MouseScrollUnit::Pixel => PIXELS_PER_LINE,
            };
        if lines != 0.0 {
            camera.zoom_by_lines(lines);
        }
        for (key, _, pitch, yaw) in NAMED_VIEWS {
            if keys.just_pressed(key) {
                orientation.0 = Orientation::from_degrees(pitch, yaw);
            }
        }
        if keys.just_pressed(KeyCode::Digit0) {
            camera.zoom = 1.0;
            camera.pan = DVec2::ZERO;
        }
    }
}

/// The timeline from the keyboard: Space plays or pauses, ← and → step
/// one frame back or on (and pause), Home goes to the start.
pub fn play_with_keys(
    keys: Res<ButtonInput<KeyCode>>,
    mut playback: ResMut<Playback>,
    mut time: ResMut<SceneTime>,
    timelines: Query<&SceneTimeline>,
) {
    let Some(timeline) = timelines.iter().find(|t| is_animated(&t.0)) else {
        return;
    };
    if keys.just_pressed(KeyCode::Space)
        && let Some(start) = playback.toggle(time.0, timeline.0.duration)
    {
        time.0 = start;
    }
    for (key, step) in [(KeyCode::ArrowRight, 1), (KeyCode::ArrowLeft, -1)] {
        if keys.just_pressed(key) {
            playback.playing = false;
            time.0 = stepped_time(&timeline.0, time.0, step);
        }
    }
    if keys.just_pressed(KeyCode::Home) {
        time.0 = 0.0;
    }
}

/// The title: scene name, pitch, yaw and zoom (and the timeline's frame
/// when the scene is animated).
pub fn show_orientation_in_title(
    title: Res<ViewerTitle>,
    cameras: Query<&ModelCamera>,
    roots: Query<(Ref<ModelOrientation>, Option<&ModelRoll>, &SceneTimeline)>,
    playback: Res<Playback>,
    time: Res<SceneTime>,
    mut windows: Query<&mut Window, With<PrimaryWindow>>,
) {
    let (Some(camera), Ok(mut window)) = (cameras.iter().next(), windows.single_mut()) else {
        return;
    };
    let Ok((orientation, roll, timeline)) = roots.get(camera.root) else {
        return;
    };
    let o = orientation.0.normalized();
    let mut text = format!(
        "Relief — {} — pitch {:.0}°, yaw {:.0}°",
        title.0,
        o.pitch.to_degrees(),
        o.yaw.to_degrees(),
    );
    if let Some(r) = roll.filter(|r| r.0 != 0.0) {
        text += &format!(", roll {:.0}°", r.0.to_degrees());
    }
    text += &format!(", zoom {:.2}×", camera.zoom);
    if is_animated(&timeline.0) {
        let frame = (time.0 * timeline.0.fps).round();
        let state = if playback.playing {
            "playing"
        } else {
            "paused"
        };
        text += &format!(
            " — frame {frame:.0}/{} ({:.2} s, {state})",
            timeline_frames(&timeline.0) - 1,
            time.0
        );
    }
    if window.title != text {
        window.title = text;
    }
}

/// Benchmark mode: a new yaw every frame; counts frames and quits when done.
pub fn spin_for_benchmark(
    benchmark: Option<ResMut<Benchmark>>,
    cameras: Query<&ModelCamera>,
    mut roots: Query<&mut ModelOrientation>,
    framed: Query<(), With<crate::view::ModelFraming>>,
    mut exit: MessageWriter<AppExit>,
) {
    let Some(mut benchmark) = benchmark else {
        return;
    };
    if framed.is_empty() {
        return;
    }
    for camera in &cameras {
        if let Ok(mut orientation) = roots.get_mut(camera.root) {
            let o = orientation.0;
            orientation.0 = Orientation {
                pitch: o.pitch,
                yaw: o.yaw + BENCHMARK_DEGREES_PER_FRAME.to_radians(),
            }
            .normalized();
        }
    }
    if benchmark.warm_up > 0 {
        benchmark.warm_up -= 1;
        return;
    }
    let started = *benchmark.started.get_or_insert_with(Instant::now);
    benchmark.frames += 1;
    let seconds = started.elapsed().as_secs_f64();
    if seconds >= benchmark.duration.as_secs_f64() {
        if let Ok(mut r) = benchmark.result.lock() {
            *r = Some(ViewerBenchmark {
                frames: benchmark.frames,
                seconds,
            });
        }
        exit.write(AppExit::Success);
    }
}
