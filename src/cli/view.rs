//! `relief view SCENE`: the interactive viewer (also `relief SCENE`, and
//! plain `relief` on the bundled turtle).

use super::error::{CliError, CliResult};
use super::window::display_problem;
use crate::model::Model;
use crate::render::adapter::probe_adapter;
use crate::scene::{LoadedScene, load_scene_file};
use crate::viewer::{ViewerOptions, run_viewer};
use bevy::math::UVec2;
use clap::Args;
use std::path::PathBuf;
use std::time::Duration;

#[derive(Args, Debug)]
pub struct ViewArgs {
    /// The scene file (*.scene.ron).
    scene: PathBuf,
    /// Window size in pixels.
    #[arg(long, default_value = "800x600", value_name = "WxH", value_parser = super::render::parse_size)]
    size: UVec2,
    /// Spin the model for SECONDS without vsync, print the frame rate, quit.
    #[arg(long, value_name = "SECONDS")]
    benchmark: Option<f64>,
    /// Antialiasing: MSAA samples per pixel, 4 or 1 (off).
    #[arg(long, default_value_t = 4, value_parser = super::render::parse_msaa)]
    msaa: u32,
    /// Give every closed shape the fur of this preset (assets/fur/NAME.fur.ron): soft, shaggy.
    #[arg(long, value_name = "NAME")]
    fur: Option<String>,
    /// Shade every material with this preset's effect (see `relief render --help`).
    #[arg(long, value_name = "NAME")]
    effect: Option<String>,
    /// Where the normal field is evaluated (default: the scene's, normally grid).
    #[arg(long, value_name = "grid|per-pixel", value_parser = super::scene_options::parse_normal_field)]
    normal_field: Option<crate::scene::format::NormalFieldMode>,
    /// The expression parameters and part turns.
    #[command(flatten)]
    pose: super::pose_settings::PoseSettings,
}

pub fn run(args: &ViewArgs) -> CliResult {
    let mut loaded = load_scene_file(&args.scene)?;
    super::apply_effect_preset(&mut loaded, args.effect.as_deref())
        .map_err(|message| CliError::usage("view", format!("--effect: {message}")))?;
    super::apply_fur_preset(&mut loaded, args.fur.as_deref())
        .map_err(|message| CliError::usage("view", format!("--fur: {message}")))?;
    if let Some(mode) = args.normal_field {
        loaded.def.shading.normal_field = mode;
    }
    // Each value held by a key of its own, which the timeline applies.
    let values = args.pose.apply("view", &mut loaded)?;
    for text in &args.pose.params {
        if let Ok((name, _)) = super::params::split_assignment(text)
            && let Some(i) = loaded.def.parameters.iter().position(|p| p.name == name)
        {
            let key = crate::math::timeline::Key::new(0.0, values[i], Default::default());
            loaded.def.timeline.parameters.0.push((name, vec![key]));
        }
    }
    let benchmark = match args.benchmark {
        None => None,
        Some(s) if s.is_finite() && s > 0.0 => Some(Duration::from_secs_f64(s)),
        Some(s) => {
            return Err(CliError::usage(
                "view",
                format!("--benchmark {s} is not a positive number of seconds"),
            ));
        }
    };
    open(loaded, args.size, benchmark, args.msaa)
}

fn open(loaded: LoadedScene, size: UVec2, benchmark: Option<Duration>, msaa: u32) -> CliResult {
    Model::build(&loaded)?;
    if let Some(message) = display_problem("view") {
        return Err(CliError::Failed(message));
    }
    probe_adapter().map_err(|message| CliError::failed("view", message))?;
    let name = if loaded.def.name.is_empty() {
        loaded.file.clone()
    } else {
        loaded.def.name.clone()
    };
    let result = run_viewer(
        loaded,
        ViewerOptions {
            name,
            size,
            benchmark,
            msaa,
        },
    );
    if let Some(b) = result {
        say!(
            "viewer: {} frames in {:.2} s: {:.1} frames/s at {}x{}, MSAA {msaa}",
            b.frames,
            b.seconds,
            b.frames as f64 / b.seconds.max(1e-9),
            size.x,
            size.y
        );
    }
    Ok(())
}
