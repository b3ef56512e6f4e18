//! `relief live SCENE`: the model driven by face tracking (VMC, OpenSeeFace),
//! in the viewer's window or headless (`--headless --frames N`), the take
//! written as an animation (`--record`). See docs/live.md.

use super::error::{CliError, CliResult};
use super::image_size::SizeArgs;
use super::live_take::{Take, latency_summary, run_take, take_csv, take_scene};
use crate::headless::{FrameJob, FrameSpec, render_frames};
use crate::live::openseeface::OPENSEEFACE_PORT;
use crate::live::vmc::VMC_PORT;
use crate::live::{Protocol, TrackingReceiver, TrackingRig};
use crate::math::orientation::Orientation;
use crate::model::Model;
use crate::scene::color::Color;
use crate::scene::{LoadedScene, load_scene_file, parse_scene, save_scene_file, scene_to_ron};
use crate::view::ViewOutput;
use clap::Args;
use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct LiveArgs {
    /// The scene file (*.scene.ron); its `tracking` section binds the tracker.
    scene: PathBuf,
    /// Listen for the VMC protocol (OSC over UDP) on [ADDR:]PORT (default 127.0.0.1:39539).
    #[arg(long, value_name = "[ADDR:]PORT", num_args = 0..=1, default_missing_value = "39539")]
    vmc: Option<String>,
    /// Listen for OpenSeeFace's packets on [ADDR:]PORT (default 127.0.0.1:11573).
    #[arg(long, value_name = "[ADDR:]PORT", num_args = 0..=1, default_missing_value = "11573")]
    openseeface: Option<String>,
    /// No window: run --frames (or --duration) frames at --fps, then stop.
    #[arg(long)]
    headless: bool,
    /// Frames to run headless.
    #[arg(long, value_name = "N")]
    frames: Option<u32>,
    /// Seconds to run headless (instead of --frames).
    #[arg(long, value_name = "SECONDS")]
    duration: Option<f64>,
    /// Frames per second of the headless loop and of the recorded take.
    #[arg(long, default_value_t = 60.0)]
    fps: f64,
    /// Headless: render every frame of the take as PNG into DIR.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Write the take as a scene whose timeline holds its keys.
    #[arg(long, value_name = "OUT.scene.ron")]
    record: Option<PathBuf>,
    /// The recorded angles stay within this many degrees of the take.
    #[arg(long, default_value_t = 0.1, value_name = "DEGREES")]
    tolerance: f64,
    /// The recorded parameters stay within this much of the take.
    #[arg(long, default_value_t = 0.005, value_name = "VALUE")]
    parameter_tolerance: f64,
    /// Headless: write one CSV line per frame (raw input, pose, status).
    #[arg(long, value_name = "FILE.csv")]
    log: Option<PathBuf>,
    /// Background: transparent, or a colour #RRGGBB (#00ff00 for a chroma key).
    #[arg(long, default_value = "#FFFFFF", value_name = "transparent|#RRGGBB", value_parser = parse_background)]
    background: Color,
    #[command(flatten)]
    window: SizeArgs,
}

fn parse_background(text: &str) -> Result<Color, String> {
    if text.eq_ignore_ascii_case("transparent") {
        return Ok(Color {
            r: 0,
            g: 0,
            b: 0,
            a: 0,
        });
    }
    text.parse()
}

/// `[ADDR:]PORT` as a socket address (localhost unless an address is given).
fn parse_address(text: &str, flag: &str) -> Result<SocketAddr, CliError> {
    let bad = || {
        CliError::usage(
            "live",
            format!("--{flag} {text:?}: expected PORT or ADDR:PORT (e.g. 39539, 0.0.0.0:39539)"),
        )
    };
    if let Ok(port) = text.parse::<u16>() {
        return Ok(SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), port));
    }
    text.parse::<SocketAddr>().map_err(|_| bad())
}

/// The sockets asked for (both defaults when neither is).
fn sources(args: &LiveArgs) -> Result<Vec<(SocketAddr, Protocol)>, CliError> {
    let mut out = Vec::new();
    if let Some(v) = &args.vmc {
        out.push((parse_address(v, "vmc")?, Protocol::Vmc));
    }
    if let Some(o) = &args.openseeface {
        out.push((parse_address(o, "openseeface")?, Protocol::OpenSeeFace));
    }
    if out.is_empty() {
        let local = IpAddr::V4(Ipv4Addr::LOCALHOST);
        out.push((SocketAddr::new(local, VMC_PORT), Protocol::Vmc));
        out.push((
            SocketAddr::new(local, OPENSEEFACE_PORT),
            Protocol::OpenSeeFace,
        ));
    }
    Ok(out)
}

pub fn run(args: &LiveArgs) -> CliResult {
    let loaded = load_scene_file(&args.scene)?;
    Model::build(&loaded)?;
    if !(args.fps.is_finite() && args.fps > 0.0 && args.fps <= 1000.0) {
        return Err(CliError::usage(
            "live",
            format!("--fps {} is not in (0, 1000]", args.fps),
        ));
    }
    for (flag, v) in [
        ("tolerance", args.tolerance),
        ("parameter-tolerance", args.parameter_tolerance),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(CliError::usage(
                "live",
                format!("--{flag} {v} is not a number ≥ 0"),
            ));
        }
    }
    let sources = sources(args)?;
    if !args.headless {
        return super::live_window::open(loaded, &sources, args.window.size, args.background);
    }
    let frames = headless_frames(args)?;
    let receivers = sources
        .iter()
        .map(|&(address, protocol)| {
            TrackingReceiver::bind(address, protocol).map_err(|e| {
                CliError::failed(
                    "live",
                    format!("cannot listen for {} on {address}: {e}", protocol.name()),
                )
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    for r in &receivers {
        say!("live: listening for {} on {}", r.protocol.name(), r.address);
    }
    let mut rig = TrackingRig::new(&loaded.def);
    let take = run_take(receivers, &mut rig, frames, args.fps);
    say!(
        "live: {} frames at {} fps ({} late); {}",
        take.frames.len(),
        args.fps,
        take.late_frames,
        take.counts.summary()
    );
    say!(
        "live: latency, packet arrival → its pose: {}",
        latency_summary(&take.latencies)
    );
    if let Some(log) = &args.log {
        crate::scene::file::write_atomically(log, take_csv(&take, args.fps).as_bytes())
            .map_err(|e| CliError::failed("live", format!("{}: {e}", log.display())))?;
    }
    finish_take(args, &loaded, &take)
}

fn headless_frames(args: &LiveArgs) -> Result<u32, CliError> {
    match (args.frames, args.duration) {
        (Some(n), None) if n > 0 => Ok(n),
        (None, Some(s)) if s.is_finite() && s > 0.0 && s * args.fps < u32::MAX as f64 => {
            Ok((s * args.fps).round().max(1.0) as u32)
        }
        (Some(_), Some(_)) => Err(CliError::usage(
            "live",
            "give --frames or --duration, not both",
        )),
        _ => Err(CliError::usage(
            "live",
            "--headless needs --frames N (N > 0) or --duration SECONDS (> 0)",
        )),
    }
}

/// Writes the take's scene (`--record`) and renders its frames (`--out`).
fn finish_take(args: &LiveArgs, loaded: &LoadedScene, take: &Take) -> CliResult {
    let def = take_scene(
        &loaded.def,
        take,
        args.fps,
        args.tolerance,
        args.parameter_tolerance,
    );
    let keys = def.timeline.yaw.len() + def.timeline.pitch.len() + def.timeline.roll.len();
    if let Some(path) = &args.record {
        save_scene_file(path, &def)
            .map_err(|e| CliError::failed("live", format!("{}: {e}", path.display())))?;
        say!(
            "live: recorded {} frames as {keys} orientation keys (within {}°) and {} parameter keys (within {}) in {}",
            take.frames.len(),
            args.tolerance,
            def.timeline
                .parameters
                .iter()
                .map(|(_, k)| k.len())
                .sum::<usize>(),
            args.parameter_tolerance,
            path.display()
        );
    }
    if let Some(dir) = &args.out {
        render_take(dir, &def, take, args)?;
    }
    Ok(())
}

/// Renders the take's frames from its recorded timeline into `dir`.
fn render_take(
    dir: &Path,
    def: &crate::scene::format::SceneDef,
    take: &Take,
    args: &LiveArgs,
) -> CliResult {
    crate::render::adapter::probe_adapter().map_err(|m| CliError::failed("live", m))?;
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError::failed("live", format!("{}: {e}", dir.display())))?;
    let text = scene_to_ron(def).map_err(|e| CliError::failed("live", e))?;
    let loaded = parse_scene(&text, &args.scene.display().to_string())?;
    let frames = (0..take.frames.len())
        .map(|n| FrameSpec {
            orientation: Orientation::FRONT,
            roll: 0.0,
            time: n as f64 / args.fps,
            parameters: Vec::new(),
            path: dir.join(format!("frame_{n:04}.png")),
        })
        .collect();
    let job = FrameJob {
        size: args.window.size,
        background: args.background,
        frames,
        msaa: 4,
        zoom: 1.0,
        pan: Default::default(),
        timeline: true,
        output: ViewOutput::Color,
    };
    let report = render_frames(loaded, job, |_, _| {});
    if let Some(e) = report.error {
        return Err(CliError::failed("live", e));
    }
    say!("live: wrote {} frames in {}", report.written, dir.display());
    Ok(())
}
