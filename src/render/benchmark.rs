//! Timing frames without a window: the scene spun a few degrees every frame
//! (so that every contour, grid, sphere and strand is recomputed — the
//! interactive worst case), wall-clock time between frames once the first
//! frame was drawn completely and a warm-up has passed.
//!
//! Wall-clock per frame, not GPU timestamp queries: with pipelined rendering
//! the main and render worlds overlap, so the interval between frames is the
//! throughput an interactive session gets (CPU and GPU together).

use super::headless::{LOG_FILTER, windowless_plugins};
use super::{ShapePassProgress, ShapeRenderPlugin};
use crate::ReliefPlugin;
use crate::math::orientation::Orientation;
use crate::model::{ModelOrientation, ModelSystems};
use crate::scene::color::Color as SceneColor;
use crate::scene::{LoadedScene, SceneAsset};
use crate::view::FrameTag;
use bevy::app::{AppExit, ScheduleRunnerPlugin};
use bevy::log::LogPlugin;
use bevy::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Whether an app of this process has installed the log subscriber.
static LOGGING: AtomicBool = AtomicBool::new(false);

/// Yaw added every frame, degrees.
const SPIN_DEGREES: f64 = 5.0;

/// Give up when no frame completes for this long.
const STALL: Duration = Duration::from_secs(120);

/// What to time.
#[derive(Clone, Copy, Debug)]
pub struct BenchJob {
    /// Image size in pixels.
    pub size: UVec2,
    /// Frames timed.
    pub frames: usize,
    /// Frames drawn first and not timed.
    pub warmup: usize,
    /// MSAA samples.
    pub msaa: u32,
    /// Pitch of the spin, degrees.
    pub pitch: f64,
}

/// Milliseconds per timed frame, or what went wrong.
pub fn time_frames(scene: LoadedScene, job: BenchJob) -> Result<Vec<f64>, String> {
    let result: Arc<Mutex<Result<Vec<f64>, String>>> = Arc::new(Mutex::new(Err(
        "the renderer stopped before the first frame".into(),
    )));
    let mut app = App::new();
    // The log subscriber is global: only the first app of the process sets it.
    let plugins = if LOGGING.swap(true, Ordering::SeqCst) {
        windowless_plugins().disable::<LogPlugin>()
    } else {
        windowless_plugins().set(LogPlugin {
            filter: LOG_FILTER.to_string(),
            ..default()
        })
    };
    app.add_plugins(plugins)
        .add_plugins((
            ScheduleRunnerPlugin::run_loop(Duration::ZERO),
            ReliefPlugin,
            ShapeRenderPlugin,
        ))
        .insert_resource(FrameTimer {
            job,
            scene: Some(scene),
            stage: None,
            started: Instant::now(),
            first_tag: None,
            drawn: 0,
            last: None,
            times: Vec::new(),
            result: result.clone(),
        })
        .add_systems(Update, time_a_frame.before(ModelSystems::Pose));
    app.run();
    drop(app);
    result
        .lock()
        .map(|r| r.clone())
        .unwrap_or_else(|_| Err("poisoned".into()))
}

#[derive(Resource)]
struct FrameTimer {
    job: BenchJob,
    scene: Option<LoadedScene>,
    stage: Option<super::headless::Stage>,
    started: Instant,
    first_tag: Option<u64>,
    drawn: usize,
    last: Option<Instant>,
    times: Vec<f64>,
    result: Arc<Mutex<Result<Vec<f64>, String>>>,
}

fn time_a_frame(
    mut commands: Commands,
    mut timer: ResMut<FrameTimer>,
    mut scenes: ResMut<Assets<SceneAsset>>,
    mut images: ResMut<Assets<Image>>,
    progress: Res<ShapePassProgress>,
    mut roots: Query<&mut ModelOrientation>,
    mut tags: Query<&mut FrameTag>,
    mut exit: MessageWriter<AppExit>,
) {
    let timer = &mut *timer;
    if let Some(scene) = timer.scene.take() {
        let white = SceneColor::rgb(255, 255, 255);
        let (size, msaa) = (timer.job.size, timer.job.msaa);
        timer.stage = Some(super::headless::spawn_stage(
            &mut commands,
            &mut scenes,
            &mut images,
            scene,
            size,
            white,
            msaa,
        ));
        return;
    }
    let Some(stage) = timer.stage.clone() else {
        return;
    };
    let (Ok(mut orientation), Ok(mut tag)) =
        (roots.get_mut(stage.root), tags.get_mut(stage.camera))
    else {
        return;
    };
    // Wait until a frame is drawn completely: pipelines compiled, all uploaded.
    match timer.first_tag {
        None => {
            tag.0 += 1;
            timer.first_tag = Some(tag.0);
            return;
        }
        Some(t) if timer.drawn == 0 && !progress.is_complete(t) => {
            if timer.started.elapsed() > STALL {
                if let Ok(mut r) = timer.result.lock() {
                    *r = Err("no frame was drawn completely in 120 s".into());
                }
                exit.write(AppExit::error());
            }
            return;
        }
        _ => {}
    }
    let now = Instant::now();
    if timer.drawn > timer.job.warmup
        && let Some(last) = timer.last
    {
        timer.times.push((now - last).as_secs_f64() * 1e3);
    }
    timer.last = Some(now);
    timer.drawn += 1;
    let o = orientation.0;
    orientation.0 = Orientation::from_degrees(timer.job.pitch, o.yaw.to_degrees() + SPIN_DEGREES);
    if timer.times.len() >= timer.job.frames {
        if let Ok(mut r) = timer.result.lock() {
            *r = Ok(std::mem::take(&mut timer.times));
        }
        exit.write(AppExit::Success);
    }
}
