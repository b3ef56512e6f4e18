//! `relief view SCENE`: the interactive viewer (also `relief SCENE`, and
//! plain `relief` on the bundled turtle).

use super::error::{CliError, CliResult};
use super::image_size::SizeArgs;
use super::orientation_args::Angles;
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
    #[command(flatten)]
    window: SizeArgs,
    /// Spin the model for SECONDS without vsync, print the frame rate, quit.
    #[arg(long, value_name = "SECONDS")]
    benchmark: Option<f64>,
    /// Antialiasing: MSAA samples per pixel, 4 or 1 (off).
    #[arg(long, default_value_t = 4, value_parser = super::value_parsers::parse_msaa)]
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
    // The viewer holds the parameters set; it has no options of orientation.
    let request = args.pose.request("view", Angles::default(), &mut loaded)?;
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
    open(
        loaded,
        ViewerSetup {
            size: args.window.size,
            benchmark,
            msaa: args.msaa,
            parameters: request.held,
        },
    )
}

/// How the viewer is to run, but for its title (the scene's name).
struct ViewerSetup {
    size: UVec2,
    benchmark: Option<Duration>,
    msaa: u32,
    parameters: Vec<(String, f64)>,
}

/// Checks that `loaded` builds and a window can open, then runs the viewer
/// (printing the frame rate of a benchmark).
fn open(loaded: LoadedScene, setup: ViewerSetup) -> CliResult {
    let ViewerSetup {
        size,
        benchmark,
        msaa,
        parameters,
    } = setup;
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
            parameters,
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
