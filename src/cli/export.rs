//! `relief export SCENE --out DIR`: a sprite sheet of orientations (or of
//! the timeline's frames) with its normal map and a TexturePacker JSON.

use super::error::{CliError, CliResult};
use super::folders::create_folder;
use super::frame_range::{FrameSet, parse_frames, timeline_frame_set};
use super::image_size::parse_size;
use super::orientation_args::{Angles, YawRollArgs};
use super::pose_request::PoseRequest;
use super::progress::Progress;
use super::scene_options::{PreparedScene, SceneOptions};
use super::sprite_sheet::{SheetFrame, SheetNames, build_sheet};
use super::value_parsers::{NormalY, parse_msaa, parse_normal_y, parse_zoom};
use crate::headless::{FrameJob, FrameSpec, render_frames};
use crate::math::DVec2;
use crate::math::framing::Framing;
use crate::math::orientation::Orientation;
use crate::math::orientation_space::BoundingSphere;
use crate::math::shelf_packing::pack_in_rows;
use crate::math::timeline::frame_time;
use crate::render::adapter::probe_adapter;
use crate::scene::LoadedScene;
use crate::scene::color::Color;
use crate::scene::file::write_atomically;
use crate::timeline::sample_timeline;
use crate::view::ViewOutput;
use bevy::math::UVec2;
use clap::Args;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// Largest sheet side written, pixels (what GPUs load as one texture).
const MAX_SHEET_SIDE: u32 = 16384;

/// The sheet's files in `--out`.
const SHEET: &str = "sheet.png";
const NORMAL_SHEET: &str = "sheet_normals.png";
const DEPTH_SHEET: &str = "sheet_depth.png";
const DESCRIPTION: &str = "sheet.json";

#[derive(Args, Debug)]
pub struct ExportArgs {
    /// The scene file (*.scene.ron).
    scene: PathBuf,
    /// The folder for sheet.png, sheet_normals.png and sheet.json (made if need be).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Orientations per pitch: the yaw turns through 360° in N even steps from --yaw.
    #[arg(long, default_value_t = 8, value_name = "N")]
    yaws: u32,
    #[command(flatten)]
    yaw_roll: YawRollArgs,
    /// The pitches, degrees in [-90, 90], one row of yaws each: P1,P2,…
    #[arg(long, default_value = "0", value_name = "P1,P2,…", value_parser = parse_pitches, value_delimiter = ',', allow_hyphen_values = true)]
    pitches: Vec<f64>,
    /// A sheet of the scene's timeline instead: frame n at time n / fps,
    /// posed by its keys (unkeyed channels from --pitches' first, --yaw, --roll).
    #[arg(long, conflicts_with = "yaws")]
    timeline: bool,
    /// With --timeline, only these frames: N, A..B or A-B (both ends
    /// included), or a comma list of them (1,5,10-12).
    #[arg(long, value_name = "A..B", value_parser = parse_frames, requires = "timeline")]
    frames: Option<FrameSet>,
    /// Size of each frame before trimming; the model fits it at every orientation.
    #[arg(long, default_value = "256x256", value_name = "WxH", value_parser = parse_size)]
    frame_size: UVec2,
    /// Also write sheet_depth.png: each frame's depth map at the same place
    /// (grey = ½ + (z − z_c)/2R, white nearest; see `relief render --depth`).
    #[arg(long)]
    depth: bool,
    /// Keep every frame whole (a grid of equal cells that Godot's hframes/vframes
    /// or Unity's "Grid By Cell Size" slice without reading the JSON).
    #[arg(long)]
    no_trim: bool,
    /// Transparent pixels between frames and around the sheet.
    #[arg(long, default_value_t = 2, value_name = "PX")]
    padding: u32,
    /// The normal map's green channel: up (OpenGL style: Godot 4, Unity, Blender)
    /// or down (DirectX style: Unreal).
    #[arg(long, default_value = "up", value_name = "up|down", value_parser = parse_normal_y)]
    normal_y: NormalY,
    /// Magnification over the framing that fits the model (frames may then crop it).
    #[arg(long, default_value_t = 1.0, value_name = "FACTOR", value_parser = parse_zoom)]
    zoom: f64,
    /// Antialiasing: MSAA samples per pixel, 4 or 1 (off).
    #[arg(long, default_value_t = 4, value_parser = parse_msaa)]
    msaa: u32,
    #[command(flatten)]
    scene_options: SceneOptions,
    /// Cross the orientations with these values of a parameter,
    /// NAME=V1,V2,… (repeatable; the first given varies slowest, the
    /// orientations fastest); each frame's JSON gives its values.
    #[arg(
        long = "params",
        value_name = "NAME=V1,V2,…",
        allow_hyphen_values = true,
        conflicts_with = "timeline"
    )]
    param_series: Vec<String>,
    /// Scene time in seconds for animated effects (without --timeline).
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "SECONDS",
        allow_negative_numbers = true,
        conflicts_with = "timeline"
    )]
    time: f64,
}

/// `P1,P2,…`: pitches in degrees within [-90, 90].
fn parse_pitches(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(p) if p.is_finite() && (-90.0..=90.0).contains(&p) => Ok(p),
        _ => Err(format!("`{text}` is not a pitch in [-90, 90] degrees")),
    }
}

/// One frame of the sheet, before rendering.
#[derive(Clone, Debug)]
struct PlannedFrame {
    pitch: f64,
    yaw: f64,
    roll: f64,
    time: f64,
    timeline_frame: Option<u32>,
    /// One value per parameter (empty when the scene has none).
    parameters: Vec<f64>,
}

pub fn run(args: &ExportArgs) -> CliResult {
    let pitch = args.pitches.first().copied().unwrap_or(0.0);
    let angles = Angles::checked("export", pitch, args.yaw_roll)?;
    if !args.time.is_finite() {
        return Err(CliError::usage(
            "export",
            format!("--time {} is not a finite number", args.time),
        ));
    }
    if args.yaws == 0 {
        return Err(CliError::usage(
            "export",
            "--yaws needs at least 1 orientation",
        ));
    }
    let plan = |loaded: &LoadedScene, request: &PoseRequest| planned_frames(args, loaded, request);
    let asked = |_: &LoadedScene, planned: &Vec<PlannedFrame>| {
        planned
            .iter()
            .map(|f| Orientation::from_degrees(f.pitch, f.yaw))
            .collect()
    };
    let (prepared, planned) =
        args.scene_options
            .load("export", &args.scene, angles, plan, asked)?;
    check_sheet_bound(args, planned.len())?;
    create_folder(Some(&args.out))?;
    probe_adapter().map_err(|message| CliError::failed("export", message))?;
    let started = Instant::now();
    // Hidden, and named so that no folder of the user's is taken for it.
    let scratch = args.out.join(".relief-export-frames");
    let result = render_and_pack(args, prepared, &planned, &scratch);
    let _ = std::fs::remove_dir_all(&scratch);
    let (w, h) = result?;
    let seconds = started.elapsed().as_secs_f64();
    say!(
        "{}: wrote {} frames of {}x{} into a {w}x{h} sheet in {} ({SHEET}, {NORMAL_SHEET}{}, {DESCRIPTION}) in {seconds:.2} s, {:.0} ms per frame",
        args.scene.display(),
        planned.len(),
        args.frame_size.x,
        args.frame_size.y,
        args.out.display(),
        if args.depth {
            format!(", {DEPTH_SHEET}")
        } else {
            String::new()
        },
        1000.0 * seconds / planned.len() as f64,
    );
    Ok(())
}

/// Refuses, before rendering, `count` frames whose untrimmed sheet could
/// not be written (over [`MAX_SHEET_SIDE`]).
fn check_sheet_bound(args: &ExportArgs, count: usize) -> CliResult {
    let untrimmed = vec![(args.frame_size.x, args.frame_size.y); count];
    let bound = pack_in_rows(&untrimmed, args.padding).size;
    if bound.0 > MAX_SHEET_SIDE || bound.1 > MAX_SHEET_SIDE {
        return Err(CliError::usage(
            "export",
            format!(
                "{count} frames of {}x{} could make a sheet of {}x{}, over the {MAX_SHEET_SIDE} pixels a GPU loads as one texture: use fewer frames or a smaller --frame-size",
                args.frame_size.x, args.frame_size.y, bound.0, bound.1
            ),
        ));
    }
    Ok(())
}

/// The orientations (pitch rows × yaw steps, crossed with `--params`) or
/// the timeline's frames, at the `request`ed pose.
fn planned_frames(
    args: &ExportArgs,
    loaded: &LoadedScene,
    request: &PoseRequest,
) -> Result<Vec<PlannedFrame>, CliError> {
    let base = &request.parameters;
    if args.timeline {
        return timeline_frames(args, loaded, request);
    }
    let series = super::params::parameter_series("export", &loaded.def, &args.param_series)?;
    let combinations = super::params::crossed(base, &series);
    let Angles { yaw, roll, .. } = request.angles;
    Ok(combinations
        .iter()
        .flat_map(|values| {
            args.pitches.iter().flat_map(move |&pitch| {
                (0..args.yaws).map(move |k| PlannedFrame {
                    pitch,
                    yaw: yaw + 360.0 * f64::from(k) / f64::from(args.yaws),
                    roll,
                    time: args.time,
                    timeline_frame: None,
                    parameters: values.clone(),
                })
            })
        })
        .collect())
}

/// The timeline's frames `--frames A..B` (all by default), each posed by
/// its keys, the unkeyed channels and parameters as the `request` asks.
fn timeline_frames(
    args: &ExportArgs,
    loaded: &LoadedScene,
    request: &PoseRequest,
) -> Result<Vec<PlannedFrame>, CliError> {
    let timeline = &loaded.def.timeline;
    let frames = timeline_frame_set("export", args.frames.as_ref(), timeline)?;
    let angles = request.angles;
    Ok(frames
        .frames()
        .map(|n| {
            let time = frame_time(n, timeline.fps);
            let keyed = sample_timeline(timeline, time);
            let mut parameters = request.parameters.clone();
            for (name, value) in crate::timeline::sample_parameters(timeline, time) {
                if let Some(i) = loaded.def.parameters.iter().position(|p| p.name == name) {
                    parameters[i] = value;
                }
            }
            PlannedFrame {
                pitch: keyed.pitch.unwrap_or(angles.pitch),
                yaw: keyed.yaw.unwrap_or(angles.yaw),
                roll: keyed.roll.unwrap_or(angles.roll),
                time,
                timeline_frame: Some(n),
                parameters,
            }
        })
        .collect())
}

/// The passes every frame is rendered in: (file prefix, output).
fn passes(args: &ExportArgs) -> Vec<(&'static str, ViewOutput)> {
    let mut passes = vec![
        ("colour", ViewOutput::Color),
        (
            "normals",
            ViewOutput::Normals {
                y_down: args.normal_y == NormalY::Down,
            },
        ),
    ];
    if args.depth {
        passes.push(("depth", ViewOutput::Depth));
    }
    passes
}

/// The scratch file of frame `k` of pass `kind`.
fn scratch_file(scratch: &Path, kind: &str, k: usize) -> PathBuf {
    scratch.join(format!("{kind}_{k:04}.png"))
}

/// Renders the frames and their normal maps into `scratch`, then trims,
/// packs and writes the sheets and their description; the sheet's size.
fn render_and_pack(
    args: &ExportArgs,
    prepared: PreparedScene,
    planned: &[PlannedFrame],
    scratch: &Path,
) -> Result<(u32, u32), CliError> {
    create_folder(Some(scratch))?;
    let sphere = prepared.model.space.bounding_sphere();
    let names: Vec<String> = prepared
        .loaded
        .def
        .parameters
        .iter()
        .map(|p| p.name.clone())
        .collect();
    render_passes(args, prepared.loaded, planned, scratch)?;
    let frames = read_frames(args, sphere, &names, planned, scratch)?;
    write_sheet(args, &frames)
}

/// Renders every pass of the `planned` frames of `loaded` into `scratch`,
/// with one progress bar over them all.
fn render_passes(
    args: &ExportArgs,
    loaded: LoadedScene,
    planned: &[PlannedFrame],
    scratch: &Path,
) -> CliResult {
    let count = planned.len();
    let passes = passes(args);
    let progress = Arc::new(Mutex::new(Progress::new(passes.len() * count)));
    let specs = |kind: &str| -> Vec<FrameSpec> {
        planned
            .iter()
            .enumerate()
            .map(|(k, f)| FrameSpec {
                orientation: Orientation::from_degrees(f.pitch, f.yaw),
                roll: f.roll.to_radians(),
                time: f.time,
                parameters: f.parameters.clone(),
                path: scratch_file(scratch, kind, k),
            })
            .collect()
    };
    let transparent = Color {
        r: 0,
        g: 0,
        b: 0,
        a: 0,
    };
    for (pass, (kind, output)) in passes.into_iter().enumerate() {
        let progress = progress.clone();
        let report = render_frames(
            loaded.clone(),
            FrameJob {
                size: args.frame_size,
                background: transparent,
                frames: specs(kind),
                msaa: args.msaa,
                zoom: args.zoom,
                pan: DVec2::ZERO,
                timeline: args.timeline,
                output,
            },
            move |written, _| {
                if let Ok(mut p) = progress.lock() {
                    p.frame_written(pass * count + written);
                }
            },
        );
        if let Some(error) = report.error {
            return Err(CliError::failed("export", error));
        }
        if report.written != count {
            return Err(CliError::failed(
                "export",
                format!(
                    "the renderer stopped after {} of {count} {kind} frames",
                    report.written
                ),
            ));
        }
    }
    Ok(())
}

/// Reads the rendered frames back from `scratch`, each with its pivot
/// (the model origin's pixel in the frame) and its pose (`names`: the
/// scene's parameters).
fn read_frames(
    args: &ExportArgs,
    sphere: BoundingSphere,
    names: &[String],
    planned: &[PlannedFrame],
    scratch: &Path,
) -> Result<Vec<SheetFrame>, CliError> {
    let size = DVec2::new(f64::from(args.frame_size.x), f64::from(args.frame_size.y));
    let read = |kind: &str, k: usize| {
        let path = scratch_file(scratch, kind, k);
        image::open(&path).map(|i| i.to_rgba8()).map_err(|e| {
            CliError::failed(
                "export",
                format!("{}: cannot read the frame back: {e}", path.display()),
            )
        })
    };
    let mut frames = Vec::with_capacity(planned.len());
    for (k, f) in planned.iter().enumerate() {
        let orientation = Orientation::from_degrees(f.pitch, f.yaw);
        let pivot = Framing::fit(sphere, orientation, size)
            .rolled(f.roll.to_radians())
            .zoomed_and_panned(args.zoom, DVec2::ZERO)
            .to_pixel(DVec2::ZERO);
        frames.push(SheetFrame {
            name: format!("frame_{k:04}"),
            colour: read("colour", k)?,
            normals: read("normals", k)?,
            depth: if args.depth {
                Some(read("depth", k)?)
            } else {
                None
            },
            pivot,
            pitch: f.pitch,
            yaw: f.yaw,
            roll: f.roll,
            time: f.time,
            timeline_frame: f.timeline_frame,
            parameters: (!names.is_empty())
                .then(|| super::params::parameters_json_named(names, &f.parameters)),
        });
    }
    Ok(frames)
}

/// Trims and packs `frames` and writes the sheets and their description
/// into `--out`; the sheet's size.
fn write_sheet(args: &ExportArgs, frames: &[SheetFrame]) -> Result<(u32, u32), CliError> {
    let scene = args
        .scene
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().to_string());
    let names = SheetNames {
        image: SHEET,
        normal_map: NORMAL_SHEET,
        depth_map: args.depth.then_some(DEPTH_SHEET),
        scene: &scene,
        normal_y: args.normal_y.name(),
    };
    let sheet = build_sheet(frames, args.padding, !args.no_trim, &names);
    write_png(&sheet.colour, &args.out.join(SHEET))?;
    write_png(&sheet.normals, &args.out.join(NORMAL_SHEET))?;
    if let Some(depth) = &sheet.depth {
        write_png(depth, &args.out.join(DEPTH_SHEET))?;
    }
    let text = serde_json::to_string_pretty(&sheet.json)
        .map_err(|e| CliError::failed("export", format!("cannot describe the sheet: {e}")))?;
    let description = args.out.join(DESCRIPTION);
    write_atomically(&description, text.as_bytes()).map_err(|e| {
        CliError::failed(
            "export",
            format!("{}: cannot write: {e}", description.display()),
        )
    })?;
    Ok(sheet.colour.dimensions())
}

/// Writes `image` as an RGBA PNG, atomically.
fn write_png(image: &image::RgbaImage, path: &Path) -> CliResult {
    let mut bytes = Vec::new();
    image
        .write_to(
            &mut std::io::Cursor::new(&mut bytes),
            image::ImageFormat::Png,
        )
        .map_err(|e| {
            CliError::failed("export", format!("{}: cannot encode: {e}", path.display()))
        })?;
    write_atomically(path, &bytes)
        .map_err(|e| CliError::failed("export", format!("{}: cannot write: {e}", path.display())))
}
