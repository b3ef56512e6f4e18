//! Timing frames without a window: the scene spun a few degrees every frame
//! (so that every contour, grid, sphere and strand is recomputed — the
//! interactive worst case), wall-clock time between frames once the first
//! frame was drawn completely and a warm-up has passed.
//!
//! Two clocks. Wall-clock between frames: with pipelined rendering the main
//! and render worlds overlap, so the interval is the throughput an
//! interactive session gets (CPU and GPU together). And, when the adapter
//! has timestamp queries, the GPU time of each frame: Bevy's render
//! diagnostics time every pass that opens a span (Relief's four passes and
//! Bevy's own), summed per frame.

use super::windowless_plugins;
use crate::ReliefPlugin;
use crate::logging::log_plugin;
use crate::math::orientation::Orientation;
use crate::model::SceneLight;
use crate::model::{ModelOrientation, ModelSystems};
use crate::render::frame_diagnostics::{GpuPassTimingPlugin, RenderWorkCounters, RenderWorkPlugin};
use crate::render::{ShapePassProgress, ShapeRenderPlugin};
use crate::scene::color::Color as SceneColor;
use crate::scene::{LoadedScene, SceneAsset};
use crate::timeline::Playback;
use crate::view::FrameTag;
use bevy::app::{AppExit, ScheduleRunnerPlugin};
use bevy::diagnostic::DiagnosticsStore;
use bevy::log::LogPlugin;
use bevy::platform::collections::HashMap;
use bevy::platform::time::Instant;
use bevy::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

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
    /// Time the passes on the GPU too (the adapter must have timestamp queries).
    pub gpu_timestamps: bool,
    /// What turns every frame.
    pub spin: Spin,
}

/// What the benchmark turns every frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spin {
    /// The model's yaw: every contour, grid, sphere and strand is redone.
    Model,
    /// Only the light's direction (about the vertical): the spheres are
    /// redrawn, the contours and normal fields stay.
    Light,
}

/// The timed frames.
#[derive(Clone, Debug, Default)]
pub struct FrameTimes {
    /// Wall-clock milliseconds between consecutive frames.
    pub wall_ms: Vec<f64>,
    /// GPU milliseconds per frame, all passes (empty without timestamps).
    /// Read back a few frames late, so there may be fewer than `wall_ms`.
    pub gpu_ms: Vec<f64>,
    /// GPU milliseconds per pass and frame, by span name.
    pub gpu_passes: Vec<(String, Vec<f64>)>,
    /// Normal-field grids evaluated over the whole run (warm-up included).
    pub grids_evaluated: u64,
    /// Reference spheres drawn over the whole run (warm-up included).
    pub spheres_drawn: u64,
    /// Frames drawn over the whole run.
    pub frames_drawn: usize,
}

/// The timed frames, or what went wrong.
pub fn time_frames(scene: LoadedScene, job: BenchJob) -> Result<FrameTimes, String> {
    let result: Arc<Mutex<Result<FrameTimes, String>>> = Arc::new(Mutex::new(Err(
        "the renderer stopped before the first frame".into(),
    )));
    let mut app = App::new();
    // The log subscriber is global: only the first app of the process sets it.
    let plugins = if LOGGING.swap(true, Ordering::SeqCst) {
        windowless_plugins().disable::<LogPlugin>()
    } else {
        windowless_plugins().set(log_plugin())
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
            times: FrameTimes::default(),
            seen: HashMap::new(),
            drain: 0,
            result: result.clone(),
        })
        // The benchmark turns the model itself; the scene's timeline stays out.
        .insert_resource(Playback {
            drives_model: false,
            ..default()
        })
        .add_systems(Update, time_a_frame.before(ModelSystems::Pose));
    if job.gpu_timestamps {
        app.add_plugins(GpuPassTimingPlugin);
    }
    let counters = RenderWorkCounters::default();
    app.add_plugins(RenderWorkPlugin(counters.clone()));
    app.run();
    drop(app);
    let work = counters.read();
    let mut result = result
        .lock()
        .map(|r| r.clone())
        .unwrap_or_else(|_| Err("poisoned".into()));
    if let Ok(times) = &mut result {
        times.grids_evaluated = work.grids_evaluated;
        times.spheres_drawn = work.spheres_drawn;
    }
    result
}

#[derive(Resource)]
struct FrameTimer {
    job: BenchJob,
    scene: Option<LoadedScene>,
    stage: Option<super::Stage>,
    started: Instant,
    first_tag: Option<u64>,
    drawn: usize,
    last: Option<Instant>,
    times: FrameTimes,
    /// Per GPU span, the time of its last measurement read.
    seen: HashMap<String, Instant>,
    /// Frames drawn since every frame was timed.
    drain: usize,
    result: Arc<Mutex<Result<FrameTimes, String>>>,
}

/// Span name of a GPU pass diagnostic: `render/NAME/elapsed_gpu`.
fn gpu_span(path: &str) -> Option<&str> {
    path.strip_prefix("render/")?.strip_suffix("/elapsed_gpu")
}

/// Adds the GPU measurements that arrived since the last call as one
/// frame (the render world hands over a whole frame's spans at once).
fn read_gpu_times(timer: &mut FrameTimer, store: &DiagnosticsStore) {
    let mut frame = 0.0;
    let mut any = false;
    for diagnostic in store.iter() {
        let (Some(name), Some(m)) = (
            gpu_span(diagnostic.path().as_str()),
            diagnostic.measurement(),
        ) else {
            continue;
        };
        if timer.seen.get(name) == Some(&m.time) {
            continue;
        }
        timer.seen.insert(name.to_string(), m.time);
        if timer.drawn <= timer.job.warmup + 1 {
            continue;
        }
        frame += m.value;
        any = true;
        let passes = &mut timer.times.gpu_passes;
        match passes.iter_mut().find(|(n, _)| n == name) {
            Some((_, v)) => v.push(m.value),
            None => passes.push((name.to_string(), vec![m.value])),
        }
    }
    if any {
        timer.times.gpu_ms.push(frame);
    }
}

fn time_a_frame(
    mut commands: Commands,
    mut timer: ResMut<FrameTimer>,
    mut scenes: ResMut<Assets<SceneAsset>>,
    mut images: ResMut<Assets<Image>>,
    progress: Res<ShapePassProgress>,
    mut roots: Query<(&mut ModelOrientation, &mut SceneLight)>,
    mut tags: Query<&mut FrameTag>,
    store: Option<Res<DiagnosticsStore>>,
    mut exit: MessageWriter<AppExit>,
) {
    let timer = &mut *timer;
    if let Some(store) = store.as_deref() {
        read_gpu_times(timer, store);
    }
    if let Some(scene) = timer.scene.take() {
        let white = SceneColor::rgb(255, 255, 255);
        let (size, msaa) = (timer.job.size, timer.job.msaa);
        timer.stage = Some(super::spawn_stage(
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
    let (Ok((mut orientation, mut light)), Ok(mut tag)) =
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
    if finish_when_timed(timer, &mut exit) {
        return;
    }
    let now = Instant::now();
    if timer.drawn > timer.job.warmup
        && let Some(last) = timer.last
    {
        timer.times.wall_ms.push((now - last).as_secs_f64() * 1e3);
    }
    timer.last = Some(now);
    timer.drawn += 1;
    match timer.job.spin {
        Spin::Model => {
            let o = orientation.0;
            orientation.0 =
                Orientation::from_degrees(timer.job.pitch, o.yaw.to_degrees() + SPIN_DEGREES);
        }
        Spin::Light => {
            let (x, y, z) = light.0.direction;
            let (sin, cos) = SPIN_DEGREES.to_radians().sin_cos();
            light.0.direction = (cos * x + sin * z, y, -sin * x + cos * z);
        }
    }
}

/// Frames drawn after the timed ones while GPU times are still on their way.
const GPU_DRAIN_FRAMES: usize = 12;

/// Once every frame is timed: waits (at most [`GPU_DRAIN_FRAMES`]) for the
/// GPU times of the timed frames, which are read back a few frames late,
/// then hands the result over and quits. `true` once timing is over.
fn finish_when_timed(timer: &mut FrameTimer, exit: &mut MessageWriter<AppExit>) -> bool {
    let timed = timer.times.wall_ms.len();
    if timed < timer.job.frames {
        return false;
    }
    timer.drain += 1;
    let gpu_done = !timer.job.gpu_timestamps || timer.times.gpu_ms.len() >= timed;
    if gpu_done || timer.drain > GPU_DRAIN_FRAMES {
        let times = &mut timer.times;
        times.gpu_ms.truncate(timed);
        for (_, ms) in &mut times.gpu_passes {
            ms.truncate(timed);
        }
        times.frames_drawn = timer.drawn;
        if let Ok(mut r) = timer.result.lock() {
            *r = Ok(std::mem::take(&mut timer.times));
        }
        exit.write(AppExit::Success);
    }
    true
}
