//! Rendering frames to PNG files without a window.
//!
//! A Bevy app with no window and no event loop (the schedule runner) draws
//! into an image. Every app frame that shows a new orientation raises the
//! camera's [`FrameTag`] and asks for a capture of that very frame;
//! the shape pass reports which tags it drew completely (every pipeline
//! compiled, every shape on the GPU), and a capture whose frame was not
//! complete is rendered again, as is a capture that came back blank. Once
//! capturing, every app frame has a tag of its own, so only the captured
//! frame itself can vouch for a capture. Until the first complete frame
//! (pipelines compile asynchronously) only one orientation is in flight; after that up
//! to [`MAX_IN_FLIGHT`] captures overlap, and a writer thread encodes the
//! PNGs and writes them atomically while the next frames render.

pub mod benchmark;
mod frame_writer;

use crate::ReliefPlugin;
use crate::logging::{first_logging_app, log_plugin};
use crate::math::DVec2;
use crate::math::orientation::Orientation;
use crate::model::ReliefScene;
use crate::model::{ModelBounds, ModelOrientation, ModelParameters, ModelRoll, ModelSystems};
use crate::render::capture::capture_image;
use crate::render::model_image::new_target_image;
use crate::render::{ShapePassProgress, ShapeRenderPlugin, antialiasing};
use crate::scene::color::Color as SceneColor;
use crate::scene::{LoadedScene, SceneAsset};
use crate::timeline::{Playback, TimelineSystems};
use crate::view::{FrameTag, ModelCamera, ModelFraming, SceneTime, ViewOutput};
use bevy::app::{AppExit, ScheduleRunnerPlugin};
use bevy::camera::RenderTarget;
use bevy::core_pipeline::tonemapping::DebandDither;
use bevy::prelude::*;
use bevy::window::ExitCondition;
use bevy::winit::WinitPlugin;
use frame_writer::spawn_writer;
use std::path::PathBuf;
use std::sync::mpsc::Sender;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Captures requested but not yet back, at most.
pub const MAX_IN_FLIGHT: usize = 4;

/// A capture that comes back blank is rendered again this many times at
/// most (then kept: a transparent frame showing nothing is blank too).
const BLANK_RETRIES: u32 = 3;

/// Give up when the renderer makes no progress for this long.
const STALL_TIMEOUT: Duration = Duration::from_secs(120);

/// One picture to render.
#[derive(Clone, Debug)]
pub struct FrameSpec {
    /// The model's orientation (the timeline's keyed channels override it
    /// when [`FrameJob::timeline`] is set).
    pub orientation: Orientation,
    /// The camera's roll, radians (the timeline's roll keys override it).
    pub roll: f64,
    /// Scene time in seconds: animated effects, and the timeline.
    pub time: f64,
    /// The expression parameters' values, one per parameter in the scene's
    /// order (the timeline's keyed ones override them when
    /// [`FrameJob::timeline`] is set); empty: as they are (at rest).
    pub parameters: Vec<f64>,
    /// The PNG to write.
    pub path: PathBuf,
}

/// What to render.
#[derive(Clone, Debug)]
pub struct FrameJob {
    /// Image width and height in pixels.
    pub size: UVec2,
    /// Colour behind the model.
    pub background: SceneColor,
    /// The pictures, in order.
    pub frames: Vec<FrameSpec>,
    /// MSAA samples per pixel (see [`crate::render::MSAA_SAMPLES`]).
    pub msaa: u32,
    /// Magnification over the fitted framing (see [`ModelCamera::zoom`]).
    pub zoom: f64,
    /// Offset in pixels after the zoom (see [`ModelCamera::pan`]).
    pub pan: DVec2,
    /// Let the scene's timeline pose the model at each frame's time.
    pub timeline: bool,
    /// The pictures, or their normal maps.
    pub output: ViewOutput,
}

/// How it went.
#[derive(Clone, Debug, Default)]
pub struct FrameReport {
    /// Frames written.
    pub written: usize,
    /// From the first complete frame to the last file written.
    pub frames_time: Duration,
    /// From app start to the first complete frame (adapter, pipelines, scene).
    pub startup_time: Duration,
    /// What went wrong, if anything.
    pub error: Option<String>,
}

/// Bevy's default plugins without a window or an event loop: rendering to
/// images only. Add a runner (e.g. `ScheduleRunnerPlugin`) or call `update`.
pub fn windowless_plugins() -> bevy::app::PluginGroupBuilder {
    DefaultPlugins
        .set(WindowPlugin {
            primary_window: None,
            exit_condition: ExitCondition::DontExit,
            ..default()
        })
        .disable::<WinitPlugin>()
}

/// Renders `job` for `scene`; blocks until every file is written or an
/// error. `progress(written, total)` is called (on the writer thread) after
/// each file written.
pub fn render_frames(
    scene: LoadedScene,
    job: FrameJob,
    progress: impl FnMut(usize, usize) + Send + 'static,
) -> FrameReport {
    let report = Arc::new(Mutex::new(FrameReport::default()));
    // A normal map keeps its alpha (coverage), as does a picture on a
    // transparent background; the others are written as RGB.
    let alpha = job.output != ViewOutput::Color || job.background.a < 255;
    let (to_writer, writer) = spawn_writer(report.clone(), alpha, job.frames.len(), progress);
    let mut app = frames_app(scene, job, report.clone(), to_writer);
    app.run();
    // The app (and with it the channel's sender) is gone: the writer ends
    // once it has written what it was sent.
    drop(app);
    let _ = writer.join();
    let mut report = report.lock().map(|r| r.clone()).unwrap_or_default();
    if report.written == 0 && report.error.is_none() {
        report.error = Some("the renderer stopped before the first frame".to_string());
    }
    report
}

/// The windowless app that renders `job` for `scene`, sending each capture
/// to `writer` and reporting into `report`.
fn frames_app(
    scene: LoadedScene,
    job: FrameJob,
    report: Arc<Mutex<FrameReport>>,
    writer: Sender<(Image, PathBuf)>,
) -> App {
    let mut app = App::new();
    let plugins = if first_logging_app() {
        windowless_plugins().set(log_plugin())
    } else {
        windowless_plugins().disable::<bevy::log::LogPlugin>()
    };
    app.add_plugins(plugins)
        .add_plugins((
            ScheduleRunnerPlugin::run_loop(Duration::ZERO),
            ReliefPlugin,
            ShapeRenderPlugin,
        ))
        .insert_resource(SceneTime(job.frames.first().map_or(0.0, |f| f.time)))
        .insert_resource(Playback {
            playing: false,
            looping: false,
            drives_model: job.timeline,
        })
        .insert_resource(Driver {
            pending: (0..job.frames.len()).collect(),
            job,
            scene: Some(scene),
            state: State::Loading,
            in_flight: 0,
            report,
            started: Instant::now(),
            last_progress: Instant::now(),
            first_frame: None,
            captured: Arc::new(Mutex::new(Vec::new())),
            writer: Some(writer),
            blank: Default::default(),
        })
        .add_systems(Startup, set_up_stage)
        .add_systems(
            Update,
            drive
                .run_if(resource_exists::<Stage>)
                .before(TimelineSystems::Apply)
                .before(ModelSystems::Pose),
        );
    app
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum State {
    /// Waiting for the model to be built and framed.
    Loading,
    /// The first orientation is set, as tag `.0`; waiting for a complete frame.
    WarmingUp(u64),
    /// One new orientation per app frame, each captured.
    Streaming,
    /// Every capture is back; waiting for the writer.
    Finishing,
}

/// A capture that came back: frame index, tag, picture.
type Capture = (usize, u64, Image);

#[derive(Resource)]
struct Driver {
    job: FrameJob,
    scene: Option<LoadedScene>,
    state: State,
    /// Frames still to capture, in order.
    pending: std::collections::VecDeque<usize>,
    in_flight: usize,
    report: Arc<Mutex<FrameReport>>,
    started: Instant,
    last_progress: Instant,
    first_frame: Option<Instant>,
    captured: Arc<Mutex<Vec<Capture>>>,
    writer: Option<Sender<(Image, PathBuf)>>,
    /// Blank captures so far, per frame.
    blank: std::collections::HashMap<usize, u32>,
}

/// The headless app's objects: the scene root and the camera.
#[derive(Resource, Clone)]
pub(super) struct Stage {
    /// The scene root.
    pub root: Entity,
    /// The camera drawing it.
    pub camera: Entity,
    /// The image it draws into.
    pub target: Handle<Image>,
}

/// Spawns `scene`'s root and a camera drawing it into a new `size` image.
pub(super) fn spawn_stage(
    commands: &mut Commands,
    scenes: &mut Assets<SceneAsset>,
    images: &mut Assets<Image>,
    scene: LoadedScene,
    size: UVec2,
    background: SceneColor,
    msaa: u32,
) -> Stage {
    let root = commands
        .spawn(ReliefScene(scenes.add(SceneAsset { scene })))
        .id();
    let target = new_target_image(images, size);
    let c = background;
    let camera = commands
        .spawn((
            ModelCamera::new(root),
            Camera {
                clear_color: ClearColorConfig::Custom(Color::srgba_u8(c.r, c.g, c.b, c.a)),
                ..default()
            },
            RenderTarget::Image(target.clone().into()),
            DebandDither::Disabled,
            antialiasing(msaa),
            FrameTag(0),
        ))
        .id();
    Stage {
        root,
        camera,
        target,
    }
}

/// Spawns the scene and the camera of the job.
fn set_up_stage(
    mut commands: Commands,
    mut driver: ResMut<Driver>,
    mut scenes: ResMut<Assets<SceneAsset>>,
    mut images: ResMut<Assets<Image>>,
) {
    let Some(scene) = driver.scene.take() else {
        return;
    };
    let job = &driver.job;
    let stage = spawn_stage(
        &mut commands,
        &mut scenes,
        &mut images,
        scene,
        job.size,
        job.background,
        job.msaa,
    );
    commands.entity(stage.camera).insert(ModelCamera {
        zoom: job.zoom,
        pan: job.pan,
        output: job.output,
        // What is composited later gets straight colour.
        straight_alpha: job.background.a < 255,
        ..ModelCamera::new(stage.root)
    });
    commands.insert_resource(stage);
}

/// What the driver sets on the scene root to show a frame.
struct ShownFrame<'a> {
    orientation: Mut<'a, ModelOrientation>,
    roll: Mut<'a, ModelRoll>,
    parameters: Option<Mut<'a, ModelParameters>>,
    time: &'a mut SceneTime,
}

impl ShownFrame<'_> {
    /// Shows `spec`: its time and parameters, and its orientation and roll
    /// unless `keyed` (the timeline sets those from the time; what the
    /// first frame set holds the unkeyed channels).
    fn show(&mut self, spec: &FrameSpec, keyed: bool) {
        if !keyed {
            self.orientation.0 = spec.orientation;
            self.roll.0 = spec.roll;
        }
        set_parameters(self.parameters.as_mut(), &spec.parameters);
        self.time.0 = spec.time;
    }
}

/// Steps through the frames (see the module docs).
fn drive(
    mut commands: Commands,
    mut driver: ResMut<Driver>,
    stage: Res<Stage>,
    progress: Res<ShapePassProgress>,
    mut roots: Query<(
        &mut ModelOrientation,
        &mut ModelRoll,
        Option<&ModelBounds>,
        Option<&mut ModelParameters>,
    )>,
    mut cameras: Query<(&mut FrameTag, Option<&ModelFraming>)>,
    mut time: ResMut<SceneTime>,
    mut exit: MessageWriter<AppExit>,
) {
    let driver = &mut *driver;
    let Some(written) = written_while_healthy(driver) else {
        exit.write(AppExit::error());
        return;
    };
    let (Ok((orientation, roll, bounds, parameters)), Ok((mut tag, framing))) =
        (roots.get_mut(stage.root), cameras.get_mut(stage.camera))
    else {
        return;
    };
    let mut shown = ShownFrame {
        orientation,
        roll,
        parameters,
        time: &mut time,
    };
    match driver.state {
        State::Loading => {
            if bounds.is_some() && framing.is_some() {
                show_first_frame(driver, &mut shown, &mut tag, &mut exit);
            }
            return;
        }
        State::WarmingUp(t) => {
            if !progress.is_complete(t) {
                return;
            }
            start_streaming(driver);
        }
        State::Streaming | State::Finishing => {}
    }
    // Every frame from here on gets a tag of its own: a capture reads the
    // frame it was asked in, so only that frame's drawing may vouch for it,
    // not a later frame that kept the tag.
    tag.0 += 1;
    hand_over_captures(driver, &progress);
    if let Some(frame) = driver.pending.front().copied()
        && driver.in_flight < MAX_IN_FLIGHT
    {
        driver.pending.pop_front();
        shown.show(&driver.job.frames[frame], driver.job.timeline);
        request_capture(&mut commands, driver, &stage, frame, tag.0);
    }
    if driver.pending.is_empty() && driver.in_flight == 0 {
        finish(driver, written, &mut exit);
    }
}

/// The files written so far, or `None` when the writer reported an error
/// or the renderer stalled (recorded in the report): time to exit.
fn written_while_healthy(driver: &Driver) -> Option<usize> {
    let (written, error) = driver
        .report
        .lock()
        .map(|r| (r.written, r.error.clone()))
        .unwrap_or((0, Some("the frame report is poisoned".to_string())));
    if error.is_some() {
        return None;
    }
    if driver.last_progress.elapsed() > STALL_TIMEOUT {
        let what = match driver.state {
            State::Loading => "building the model",
            State::WarmingUp(_) => "drawing (are the GPU pipelines failing to compile?)",
            State::Streaming | State::Finishing => "reading the images back",
        };
        if let Ok(mut r) = driver.report.lock() {
            r.error = Some(format!(
                "the renderer made no progress for {} s while {what}",
                STALL_TIMEOUT.as_secs()
            ));
        }
        return None;
    }
    Some(written)
}

/// Once the model is built and framed: shows the first frame under a new
/// tag and waits for it to be drawn completely (or exits: no frames).
fn show_first_frame(
    driver: &mut Driver,
    shown: &mut ShownFrame,
    tag: &mut FrameTag,
    exit: &mut MessageWriter<AppExit>,
) {
    let Some(&first) = driver.pending.front() else {
        exit.write(AppExit::Success);
        return;
    };
    shown.show(&driver.job.frames[first], false);
    tag.0 += 1;
    driver.state = State::WarmingUp(tag.0);
    driver.last_progress = Instant::now();
}

/// The first frame was drawn completely: notes the start-up time and
/// starts capturing.
fn start_streaming(driver: &mut Driver) {
    driver.first_frame = Some(Instant::now());
    if let Ok(mut r) = driver.report.lock() {
        r.startup_time = driver.started.elapsed();
    }
    // Pipelines are compiled and the model is on the GPU. Capture
    // from now on, each capture under a tag of its own: the frame
    // that reached `t` is not the one a capture would read back.
    driver.state = State::Streaming;
}

/// Hands the captures that came back complete to the writer; queues the
/// others (incomplete, or blank too often) to render again.
fn hand_over_captures(driver: &mut Driver, progress: &ShapePassProgress) {
    let arrived: Vec<Capture> = driver
        .captured
        .lock()
        .map(|mut c| std::mem::take(&mut *c))
        .unwrap_or_default();
    for (frame, t, image) in arrived {
        driver.in_flight -= 1;
        driver.last_progress = Instant::now();
        let mut complete = progress.is_complete(t);
        progress.forget_through(t);
        // Bevy captures an image target through a texture of its own that
        // the camera's output is redirected to that frame. Under load, with
        // Bevy's sprite and text plugins in the build, captures came back
        // all zeros even for frames the shape pass drew completely: the
        // output did not reach that texture (why is not known yet). All
        // zeros, alpha included, is what a drawn frame on an opaque
        // background never is.
        if complete && is_blank(&image) {
            let tries = driver.blank.entry(frame).or_default();
            *tries += 1;
            complete = *tries > BLANK_RETRIES;
        }
        if complete {
            if let Some(writer) = &driver.writer {
                let _ = writer.send((image, driver.job.frames[frame].path.clone()));
            }
        } else {
            driver.pending.push_front(frame);
        }
    }
}

/// Every capture is back: notes the frames' time and exits once the writer
/// has written them all (`written` so far).
fn finish(driver: &mut Driver, written: usize, exit: &mut MessageWriter<AppExit>) {
    driver.state = State::Finishing;
    if let Ok(mut r) = driver.report.lock() {
        r.frames_time = driver.first_frame.map_or(Duration::ZERO, |t| t.elapsed());
    }
    if written == driver.job.frames.len() {
        exit.write(AppExit::Success);
    }
}

/// Writes `values` into the model's parameters where they differ (so an
/// unchanged value re-poses nothing); none when `values` is empty.
fn set_parameters(parameters: Option<&mut Mut<ModelParameters>>, values: &[f64]) {
    let Some(parameters) = parameters else {
        return;
    };
    if values.is_empty() || parameters.values.as_slice() == values {
        return;
    }
    for (current, &value) in parameters.values.iter_mut().zip(values) {
        *current = value;
    }
}

/// Whether every byte of `image` is zero (never drawn into).
fn is_blank(image: &Image) -> bool {
    image
        .data
        .as_ref()
        .is_none_or(|data| data.iter().all(|&b| b == 0))
}

/// Asks for a capture of this app frame (showing `frame` as tag `tag`).
fn request_capture(
    commands: &mut Commands,
    driver: &mut Driver,
    stage: &Stage,
    frame: usize,
    tag: u64,
) {
    let slot = driver.captured.clone();
    capture_image(commands, stage.target.clone(), move |image| {
        if let Ok(mut s) = slot.lock() {
            s.push((frame, tag, image));
        }
    });
    driver.in_flight += 1;
    driver.last_progress = Instant::now();
}
