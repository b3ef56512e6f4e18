//! Rendering frames to PNG files without a window.
//!
//! A Bevy app with no window and no event loop (the schedule runner) draws
//! into an image. For each frame it sets the orientation and raises the
//! camera's [`FrameTag`]; once the shape pass reports that tag drawn
//! completely it asks for a [`Screenshot`] of the image, and when that comes
//! back writes the PNG (atomically) and moves to the next frame. Nothing
//! changes between the complete frame and the capture, so every file shows
//! exactly its orientation, with all shapes.

use super::{ShapePassProgress, ShapeRenderPlugin};
use crate::ReliefPlugin;
use crate::math::orientation::Orientation;
use crate::model::{ModelBounds, ModelOrientation, ModelSystems};
use crate::scene::color::Color as SceneColor;
use crate::scene::file::write_atomically;
use crate::scene::{LoadedScene, ReliefScene, SceneAsset};
use crate::view::{FrameTag, ModelCamera, ModelFraming};
use bevy::app::{AppExit, ScheduleRunnerPlugin};
use bevy::camera::RenderTarget;
use bevy::core_pipeline::tonemapping::DebandDither;
use bevy::log::LogPlugin;
use bevy::prelude::*;
use bevy::render::render_resource::{TextureFormat, TextureUsages};
use bevy::render::view::screenshot::{Screenshot, ScreenshotCaptured};
use bevy::window::ExitCondition;
use bevy::winit::WinitPlugin;
use std::path::PathBuf;
use std::sync::atomic::Ordering;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Give up when the renderer makes no progress for this long.
const STALL_TIMEOUT: Duration = Duration::from_secs(120);

/// Log filter of the command-line apps: warnings and errors, without the
/// renderer's note that a software adapter is slow.
pub const LOG_FILTER: &str = "warn,bevy_render::renderer=error,wgpu=error,naga=warn,winit=error";

/// What to render.
#[derive(Clone, Debug)]
pub struct FrameJob {
    /// Image width and height in pixels.
    pub size: UVec2,
    /// Colour behind the model.
    pub background: SceneColor,
    /// One PNG per orientation.
    pub frames: Vec<(Orientation, PathBuf)>,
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

/// Renders `job` for `scene`; blocks until every file is written or an error.
pub fn render_frames(scene: LoadedScene, job: FrameJob) -> FrameReport {
    let report = Arc::new(Mutex::new(FrameReport::default()));
    let mut app = App::new();
    app.add_plugins(
        DefaultPlugins
            .set(WindowPlugin {
                primary_window: None,
                exit_condition: ExitCondition::DontExit,
                ..default()
            })
            .set(LogPlugin {
                filter: LOG_FILTER.to_string(),
                ..default()
            })
            .disable::<WinitPlugin>(),
    )
    .add_plugins((
        ScheduleRunnerPlugin::run_loop(Duration::ZERO),
        ReliefPlugin,
        ShapeRenderPlugin,
    ))
    .insert_resource(Driver {
        job,
        scene: Some(scene),
        next: 0,
        state: State::Loading,
        report: report.clone(),
        started: Instant::now(),
        last_progress: Instant::now(),
        first_frame: None,
        captured: Arc::new(Mutex::new(None)),
    })
    .add_systems(Startup, set_up_stage)
    .add_systems(
        Update,
        drive
            .run_if(resource_exists::<Stage>)
            .before(ModelSystems::Pose),
    );
    app.run();
    report.lock().map(|r| r.clone()).unwrap_or_default()
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum State {
    /// Waiting for the model to be built and framed.
    Loading,
    /// Waiting for the shape pass to draw tag `.0` completely.
    Drawing(u64),
    /// Waiting for the screenshot.
    Capturing,
}

#[derive(Resource)]
struct Driver {
    job: FrameJob,
    scene: Option<LoadedScene>,
    next: usize,
    state: State,
    report: Arc<Mutex<FrameReport>>,
    started: Instant,
    last_progress: Instant,
    first_frame: Option<Instant>,
    captured: Arc<Mutex<Option<Image>>>,
}

/// The headless app's objects: the scene root and the camera.
#[derive(Resource, Clone)]
struct Stage {
    root: Entity,
    camera: Entity,
    target: Handle<Image>,
}

/// Spawns the scene root and a camera drawing into a new target image.
fn set_up_stage(
    mut commands: Commands,
    mut driver: ResMut<Driver>,
    mut scenes: ResMut<Assets<SceneAsset>>,
    mut images: ResMut<Assets<Image>>,
) {
    let Some(scene) = driver.scene.take() else {
        return;
    };
    let root = commands
        .spawn(ReliefScene(scenes.add(SceneAsset { scene })))
        .id();
    let size = driver.job.size;
    let mut image = Image::new_target_texture(size.x, size.y, TextureFormat::Rgba8UnormSrgb, None);
    image.texture_descriptor.usage |= TextureUsages::COPY_SRC;
    let target = images.add(image);
    let c = driver.job.background;
    let camera = commands
        .spawn((
            ModelCamera::new(root),
            Camera {
                clear_color: ClearColorConfig::Custom(Color::srgba_u8(c.r, c.g, c.b, c.a)),
                ..default()
            },
            RenderTarget::Image(target.clone().into()),
            DebandDither::Disabled,
            FrameTag(0),
        ))
        .id();
    commands.insert_resource(Stage {
        root,
        camera,
        target,
    });
}

/// Steps through the frames (see the module docs).
fn drive(
    mut commands: Commands,
    mut driver: ResMut<Driver>,
    stage: Res<Stage>,
    progress: Res<ShapePassProgress>,
    mut roots: Query<(&mut ModelOrientation, Option<&ModelBounds>)>,
    mut cameras: Query<(&mut FrameTag, Option<&ModelFraming>)>,
    mut exit: MessageWriter<AppExit>,
) {
    let driver = &mut *driver;
    let fail = |driver: &mut Driver, exit: &mut MessageWriter<AppExit>, message: String| {
        if let Ok(mut r) = driver.report.lock() {
            r.error = Some(message);
        }
        exit.write(AppExit::error());
    };
    if driver.last_progress.elapsed() > STALL_TIMEOUT {
        let what = match driver.state {
            State::Loading => "building the model",
            State::Drawing(_) => "drawing (are the GPU pipelines failing to compile?)",
            State::Capturing => "reading the image back",
        };
        let message = format!(
            "the renderer made no progress for {} s while {what}",
            STALL_TIMEOUT.as_secs()
        );
        fail(driver, &mut exit, message);
        return;
    }
    let (Ok((mut orientation, bounds)), Ok((mut tag, framing))) =
        (roots.get_mut(stage.root), cameras.get_mut(stage.camera))
    else {
        return;
    };
    match driver.state {
        State::Loading => {
            if bounds.is_none() || framing.is_none() {
                return;
            }
            let Some((o, _)) = driver.job.frames.get(driver.next) else {
                exit.write(AppExit::Success);
                return;
            };
            orientation.0 = *o;
            tag.0 += 1;
            driver.state = State::Drawing(tag.0);
            driver.last_progress = Instant::now();
        }
        State::Drawing(t) => {
            if progress.0.load(Ordering::SeqCst) < t {
                return;
            }
            if driver.first_frame.is_none() {
                driver.first_frame = Some(Instant::now());
                if let Ok(mut r) = driver.report.lock() {
                    r.startup_time = driver.started.elapsed();
                }
            }
            let slot = driver.captured.clone();
            commands
                .spawn(Screenshot::image(stage.target.clone()))
                .observe(move |captured: On<ScreenshotCaptured>| {
                    if let Ok(mut s) = slot.lock() {
                        *s = Some(captured.image.clone());
                    }
                });
            driver.state = State::Capturing;
            driver.last_progress = Instant::now();
        }
        State::Capturing => {
            let Some(image) = driver.captured.lock().ok().and_then(|mut s| s.take()) else {
                return;
            };
            let path = driver.job.frames[driver.next].1.clone();
            if let Err(message) = write_png(&image, &path) {
                fail(driver, &mut exit, message);
                return;
            }
            driver.next += 1;
            if let Ok(mut r) = driver.report.lock() {
                r.written = driver.next;
                r.frames_time = driver.first_frame.map_or(Duration::ZERO, |t| t.elapsed());
            }
            driver.last_progress = Instant::now();
            match driver.job.frames.get(driver.next) {
                Some((o, _)) => {
                    orientation.0 = *o;
                    tag.0 += 1;
                    driver.state = State::Drawing(tag.0);
                }
                None => {
                    exit.write(AppExit::Success);
                }
            }
        }
    }
}

/// Writes `image` as an 8-bit RGB PNG, atomically.
fn write_png(image: &Image, path: &std::path::Path) -> Result<(), String> {
    let rgb = image
        .clone()
        .try_into_dynamic()
        .map_err(|e| format!("{}: cannot convert the frame: {e}", path.display()))?
        .to_rgb8();
    let mut bytes = Vec::new();
    rgb.write_to(
        &mut std::io::Cursor::new(&mut bytes),
        image::ImageFormat::Png,
    )
    .map_err(|e| format!("{}: cannot encode the PNG: {e}", path.display()))?;
    write_atomically(path, &bytes)
        .map_err(|e| format!("{}: cannot write the picture: {e}", path.display()))
}
