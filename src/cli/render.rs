//! `relief render SCENE --out FILE.png | --out DIR --orbit N | --out DIR
//! --timeline [--frames A..B]`: frames rendered without a window.

use super::animation::{self, AnimatedFormat};
use super::error::{CliError, CliResult};
use super::folders::create_folder;
use super::frame_range::{FrameSet, parse_frames, timeline_frame_set};
use super::image_size::SizeArgs;
use super::orientation_args::{Angles, OrientationArgs};
use super::pose_request::PoseRequest;
use super::progress::Progress;
use super::scene_options::{PreparedScene, SceneOptions, numbers};
use super::value_parsers::{NormalY, parse_msaa, parse_normal_y, parse_zoom};
use crate::headless::{FrameJob, FrameReport, FrameSpec, render_frames};
use crate::math::DVec2;
use crate::math::orientation::Orientation;
use crate::math::timeline::frame_time;
use crate::render::adapter::probe_adapter;
use crate::scene::LoadedScene;
use crate::scene::color::Color;
use crate::scene::file::write_atomically;
use crate::scene::format::TimelineDef;
use crate::timeline::sample_timeline;
use crate::view::ViewOutput;
use clap::Args;
use std::path::PathBuf;

#[derive(Args, Debug)]
pub struct RenderArgs {
    /// The scene file (*.scene.ron).
    scene: PathBuf,
    /// The PNG file to write; with --orbit or --timeline, the folder for
    /// frame_0000.png, frame_0001.png, …, or one animated file: FILE.gif or
    /// FILE.apng (looping, at the timeline's fps), FILE.mp4 or FILE.webm
    /// (through ffmpeg).
    #[arg(long, value_name = "FILE.png|DIR")]
    out: PathBuf,
    #[command(flatten)]
    image: SizeArgs,
    #[command(flatten)]
    orientation: OrientationArgs,
    /// Also write the frame's normal map to this PNG: every visible shape's
    /// normal field in screen space, RGB = n·½+½, alpha = coverage, as drawn.
    #[arg(long, value_name = "FILE.png")]
    normals: Option<PathBuf>,
    /// Also write the frame's depth map to this PNG: grey = ½ + (z − z_c)/2R,
    /// white nearest, z each visible shape's depth plus its rounded height.
    #[arg(long, value_name = "FILE.png")]
    depth: Option<PathBuf>,
    /// The normal map's green channel: up (OpenGL style: Godot 4, Unity, Blender)
    /// or down (DirectX style: Unreal).
    #[arg(long, default_value = "up", value_name = "up|down", value_parser = parse_normal_y)]
    normal_y: NormalY,
    /// Background colour, #RRGGBB or #RRGGBBAA.
    #[arg(long, default_value = "#FFFFFF", value_name = "#RRGGBB", value_parser = parse_color)]
    background: Color,
    /// Write N frames turning the yaw through 360° at the given pitch.
    #[arg(long, value_name = "N")]
    orbit: Option<u32>,
    /// Magnification about the image centre over the framing that fits the
    /// model at every orientation (1: the model fits; 2: twice as large).
    #[arg(long, default_value_t = 1.0, value_name = "FACTOR", value_parser = parse_zoom)]
    zoom: f64,
    /// Moves the picture by X,Y pixels (x right, y up) after the zoom.
    #[arg(long, default_value = "0,0", value_name = "X,Y", value_parser = parse_pan, allow_hyphen_values = true)]
    pan: DVec2,
    /// Antialiasing: MSAA samples per pixel, 4 or 1 (off).
    #[arg(long, default_value_t = 4, value_parser = parse_msaa)]
    msaa: u32,
    #[command(flatten)]
    scene_options: SceneOptions,
    /// Scene time in seconds for animated effects (lava).
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "SECONDS",
        allow_negative_numbers = true
    )]
    time: f64,
    /// Render the scene's timeline into the folder --out: frame N (time N / fps)
    /// to DIR/frame_NNNN.png; keyed pitch, yaw, roll and light override the options.
    #[arg(long, conflicts_with_all = ["orbit", "time"])]
    timeline: bool,
    /// With --timeline, only these frames: N, A..B or A-B (both ends
    /// included), or a comma list of them (1,5,10-12).
    #[arg(long, value_name = "A..B", value_parser = parse_frames, requires = "timeline")]
    frames: Option<FrameSet>,
    /// With --timeline or --orbit into a folder, leave the frames already
    /// written there (a farm's re-queued task resumes where it stopped).
    #[arg(long)]
    skip_existing: bool,
}

fn parse_pan(text: &str) -> Result<DVec2, String> {
    match numbers(text).as_deref() {
        Some(&[x, y]) if x.is_finite() && y.is_finite() => Ok(DVec2::new(x, y)),
        _ => Err(format!("`{text}` is not two numbers X,Y")),
    }
}

fn parse_color(text: &str) -> Result<Color, String> {
    text.parse()
}

/// A map `--normals` or `--depth` asks for: the file, the output, what it is called.
struct MapOutput {
    path: PathBuf,
    output: ViewOutput,
    what: &'static str,
}

pub fn run(args: &RenderArgs) -> CliResult {
    let angles = args.orientation.angles("render")?;
    let frames = planned_frames(args, angles)?;
    if !args.time.is_finite() {
        return Err(CliError::usage(
            "render",
            format!("--time {} is not a finite number", args.time),
        ));
    }
    check_maps(args)?;
    check_skip_existing(args)?;
    let (prepared, mut frames) = load_and_plan(args, angles, frames)?;
    if args.skip_existing {
        let asked = frames.len();
        frames.retain(|f| !f.path.exists());
        if frames.is_empty() {
            println!(
                "{}: all {asked} frames were already written",
                frames_folder(args).display()
            );
            return Ok(());
        }
    }
    let PreparedScene {
        loaded, request, ..
    } = prepared;
    let maps = map_outputs(args);
    let map_scene = (!maps.is_empty()).then(|| loaded.clone());
    if animated(args) == Some(AnimatedFormat::Video) {
        // Before any frame is rendered.
        animation::require_ffmpeg(&args.out).map_err(|m| CliError::failed("render", m))?;
    }
    create_output_folder(args)?;
    probe_adapter().map_err(|message| CliError::failed("render", message))?;
    let count = frames.len();
    let report = render_pictures(args, loaded, frames)?;
    say_written(args, count, &report);
    if let Some(loaded) = map_scene {
        for map in maps {
            write_map(args, &request, loaded.clone(), map)?;
        }
    }
    Ok(())
}

/// Refuses `--skip-existing` where no folder of frames is written.
fn check_skip_existing(args: &RenderArgs) -> CliResult {
    let folder = (args.timeline || args.orbit.is_some()) && animated(args).is_none();
    if args.skip_existing && !folder {
        return Err(CliError::usage(
            "render",
            "--skip-existing keeps the frames of a folder: use it with --timeline or --orbit and an --out folder",
        ));
    }
    Ok(())
}

/// Refuses `--normals` and `--depth` with many frames or a file that is not a PNG.
fn check_maps(args: &RenderArgs) -> CliResult {
    for (option, map) in [("--normals", &args.normals), ("--depth", &args.depth)] {
        let Some(map) = map else {
            continue;
        };
        if args.orbit.is_some() || args.timeline {
            return Err(CliError::usage(
                "render",
                format!("{option} writes the map of one frame; for many frames use relief export"),
            ));
        }
        if !map
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("png"))
        {
            return Err(CliError::usage(
                "render",
                format!("{option} {} must end in .png", map.display()),
            ));
        }
    }
    Ok(())
}

/// The maps `--normals` and `--depth` ask for, in that order.
fn map_outputs(args: &RenderArgs) -> Vec<MapOutput> {
    let normals = args.normals.as_ref().map(|path| MapOutput {
        path: path.clone(),
        output: ViewOutput::Normals {
            y_down: args.normal_y == NormalY::Down,
        },
        what: "normal map",
    });
    let depth = args.depth.as_ref().map(|path| MapOutput {
        path: path.clone(),
        output: ViewOutput::Depth,
        what: "depth map",
    });
    normals.into_iter().chain(depth).collect()
}

/// Renders `frames` of `loaded` into their files and, when `--out` asks
/// for one, the animated file; how it went, or why it failed.
fn render_pictures(
    args: &RenderArgs,
    loaded: LoadedScene,
    frames: Vec<FrameSpec>,
) -> Result<FrameReport, CliError> {
    let count = frames.len();
    let fps = loaded.def.timeline.fps;
    let paths: Vec<PathBuf> = frames.iter().map(|f| f.path.clone()).collect();
    let mut progress = (count > 1).then(|| Progress::new(count));
    let report = render_frames(
        loaded,
        FrameJob {
            size: args.image.size,
            background: args.background,
            frames,
            msaa: args.msaa,
            zoom: args.zoom,
            pan: args.pan,
            timeline: args.timeline,
            output: ViewOutput::Color,
        },
        move |written, _| {
            if let Some(p) = progress.as_mut() {
                p.frame_written(written);
            }
        },
    );
    if (report.error.is_some() || report.written != count) && animated(args).is_some() {
        // No animation comes of it: leave no frames' folder behind.
        let _ = std::fs::remove_dir_all(frames_folder(args));
    }
    if let Some(error) = report.error {
        return Err(CliError::failed("render", error));
    }
    if report.written != count {
        return Err(CliError::failed(
            "render",
            format!(
                "the renderer stopped after {} of {count} frames",
                report.written
            ),
        ));
    }
    if let Some(format) = animated(args) {
        let first = if args.timeline {
            args.frames.as_ref().map_or(0, FrameSet::first)
        } else {
            0
        };
        write_animation(args, format, &paths, first, fps)?;
    }
    Ok(report)
}

/// Prints the line saying how many frames were written where, how fast.
fn say_written(args: &RenderArgs, count: usize, report: &FrameReport) {
    let seconds = report.frames_time.as_secs_f64();
    let rate = if count > 1 && seconds > 0.0 {
        format!(", {:.1} frames/s", count as f64 / seconds)
    } else {
        String::new()
    };
    say!(
        "{}: wrote {count} frame{} of {}x{} to {} in {seconds:.2} s{rate} (start-up {:.2} s)",
        args.scene.display(),
        if count == 1 { "" } else { "s" },
        args.image.size.x,
        args.image.size.y,
        args.out.display(),
        report.startup_time.as_secs_f64(),
    );
}

/// Renders the one frame's normal or depth `map` at the `request`ed pose
/// (another headless run, on a transparent background).
fn write_map(
    args: &RenderArgs,
    request: &PoseRequest,
    loaded: LoadedScene,
    map: MapOutput,
) -> CliResult {
    let MapOutput { path, output, what } = map;
    create_folder(path.parent().filter(|p| !p.as_os_str().is_empty()))?;
    let report = render_frames(
        loaded,
        FrameJob {
            size: args.image.size,
            background: Color {
                r: 0,
                g: 0,
                b: 0,
                a: 0,
            },
            frames: vec![FrameSpec {
                orientation: request.orientation(),
                roll: request.roll(),
                time: args.time,
                parameters: request.parameters.clone(),
                path: path.clone(),
            }],
            msaa: args.msaa,
            zoom: args.zoom,
            pan: args.pan,
            timeline: false,
            output,
        },
        |_, _| {},
    );
    match (report.error, report.written) {
        (Some(error), _) => Err(CliError::failed("render", error)),
        (None, 1) => {
            say!(
                "{}: wrote the {what} to {}",
                args.scene.display(),
                path.display()
            );
            Ok(())
        }
        (None, _) => Err(CliError::failed(
            "render",
            format!("the {what} was not written"),
        )),
    }
}

/// `DIR/frame_NNNN.png`.
fn frame_file(args: &RenderArgs, k: u32) -> PathBuf {
    frames_folder(args).join(format!("frame_{k:04}.png"))
}

/// The animated file `--out` asks for (with `--orbit` or `--timeline`), if any.
fn animated(args: &RenderArgs) -> Option<AnimatedFormat> {
    (args.orbit.is_some() || args.timeline)
        .then(|| AnimatedFormat::of(&args.out))
        .flatten()
}

/// Where the frames go: `--out` itself, or for an animated file a hidden
/// folder beside it (`.NAME.frames`), removed once the file is written.
fn frames_folder(args: &RenderArgs) -> PathBuf {
    match animated(args) {
        Some(_) => {
            let name = args.out.file_name().map_or_else(
                || "animation".to_string(),
                |n| n.to_string_lossy().to_string(),
            );
            args.out.with_file_name(format!(".{name}.frames"))
        }
        None => args.out.clone(),
    }
}

/// Encodes the rendered `frames` into the animated file `--out` (atomically;
/// a video through ffmpeg) at `fps`, and removes the frames' folder.
fn write_animation(
    args: &RenderArgs,
    format: AnimatedFormat,
    frames: &[PathBuf],
    first: u32,
    fps: f64,
) -> CliResult {
    let folder = frames_folder(args);
    let result = match format {
        AnimatedFormat::Video => animation::video(&folder, first, fps, &args.out),
        _ => animation::encode(format, frames, fps).and_then(|bytes| {
            write_atomically(&args.out, &bytes)
                .map_err(|e| format!("{}: cannot write the animation: {e}", args.out.display()))
        }),
    };
    let _ = std::fs::remove_dir_all(&folder);
    result.map_err(|message| CliError::failed("render", message))
}

/// The frames the options ask for: one picture, or an orbit of N frames
/// turning the yaw through 360°; none yet for a timeline (its frames need
/// the scene's fps and duration). Their parameters come with the scene.
fn planned_frames(args: &RenderArgs, angles: Angles) -> Result<Vec<FrameSpec>, CliError> {
    let at = |orientation, path| FrameSpec {
        orientation,
        roll: angles.roll_radians(),
        time: args.time,
        parameters: Vec::new(),
        path,
    };
    match args.orbit {
        Some(0) => Err(CliError::usage("render", "--orbit needs at least 1 frame")),
        Some(n) => Ok((0..n)
            .map(|k| {
                let yaw = angles.yaw + 360.0 * f64::from(k) / f64::from(n);
                at(angles.at_yaw(yaw), frame_file(args, k))
            })
            .collect()),
        None if args.timeline => Ok(Vec::new()),
        None => {
            let is_png = args
                .out
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("png"));
            if !is_png {
                return Err(CliError::usage(
                    "render",
                    format!(
                        "--out {} must end in .png (or add --orbit N or --timeline to write a folder of frames)",
                        args.out.display()
                    ),
                ));
            }
            Ok(vec![at(angles.orientation(), args.out.clone())])
        }
    }
}

/// The scene with the options' changes and the pose they ask for, checked
/// to build, and the frames to render: `frames`, or the timeline's, each
/// with the request's parameters.
fn load_and_plan(
    args: &RenderArgs,
    angles: Angles,
    frames: Vec<FrameSpec>,
) -> Result<(PreparedScene, Vec<FrameSpec>), CliError> {
    let plan = |loaded: &LoadedScene, request: &PoseRequest| {
        let mut frames = if args.timeline {
            timeline_frames_of(args, request, &loaded.def.timeline)?
        } else {
            frames
        };
        for frame in &mut frames {
            frame.parameters.clone_from(&request.parameters);
        }
        Ok(frames)
    };
    let asked = |loaded: &LoadedScene, frames: &Vec<FrameSpec>| {
        asked_orientations(args, angles, &loaded.def.timeline, frames)
    };
    args.scene_options
        .load("render", &args.scene, angles, plan, asked)
}

/// The orientations `frames` show: with `--timeline`, each frame's keyed
/// pitch and yaw (the unkeyed from `angles`).
fn asked_orientations(
    args: &RenderArgs,
    angles: Angles,
    timeline: &TimelineDef,
    frames: &[FrameSpec],
) -> Vec<Orientation> {
    if !args.timeline {
        return frames.iter().map(|f| f.orientation).collect();
    }
    frames
        .iter()
        .map(|f| {
            let keyed = sample_timeline(timeline, f.time);
            Orientation::from_degrees(
                keyed.pitch.unwrap_or(angles.pitch),
                keyed.yaw.unwrap_or(angles.yaw),
            )
        })
        .collect()
}

/// The timeline's frames `--frames A..B` (all by default): frame n at time
/// n / fps, the request's orientation holding the unkeyed channels.
fn timeline_frames_of(
    args: &RenderArgs,
    request: &PoseRequest,
    timeline: &TimelineDef,
) -> Result<Vec<FrameSpec>, CliError> {
    let frames = timeline_frame_set("render", args.frames.as_ref(), timeline)?;
    if animated(args) == Some(AnimatedFormat::Video) && !frames.is_contiguous() {
        return Err(CliError::usage(
            "render",
            format!("--frames {frames}: a video's frames are one range (A..B)"),
        ));
    }
    Ok(frames
        .frames()
        .map(|n| FrameSpec {
            orientation: request.orientation(),
            roll: request.roll(),
            time: frame_time(n, timeline.fps),
            parameters: Vec::new(),
            path: frame_file(args, n),
        })
        .collect())
}

/// The folder the frames go in (`--out` for a folder of frames, the hidden
/// folder beside an animated file, else the picture's folder), made if need be.
fn create_output_folder(args: &RenderArgs) -> CliResult {
    let frames = frames_folder(args);
    let folder = if args.orbit.is_some() || args.timeline {
        Some(frames.as_path())
    } else {
        args.out.parent().filter(|p| !p.as_os_str().is_empty())
    };
    create_folder(folder)
}
