//! `relief view SCENE`: the interactive viewer (also `relief SCENE`, and
//! plain `relief` on the bundled turtle).

use super::window::display_problem;
use crate::model::Model;
use crate::render::adapter::probe_adapter;
use crate::scene::{LoadedScene, load_scene_file};
use crate::viewer::{ViewerOptions, run_viewer};
use bevy::math::UVec2;
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;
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
    #[arg(long, value_name = "grid|per-pixel", value_parser = super::render::parse_normal_field)]
    normal_field: Option<crate::scene::format::NormalFieldMode>,
}

pub fn run(args: &ViewArgs) -> ExitCode {
    let mut loaded = match load_scene_file(&args.scene) {
        Ok(loaded) => loaded,
        Err(errors) => return super::report_scene_errors(&errors),
    };
    if let Err(message) = super::apply_effect_preset(&mut loaded, args.effect.as_deref()) {
        eprintln!("relief view: --effect: {message}");
        return ExitCode::from(2);
    }
    if let Err(message) = super::apply_fur_preset(&mut loaded, args.fur.as_deref()) {
        eprintln!("relief view: --fur: {message}");
        return ExitCode::from(2);
    }
    if let Some(mode) = args.normal_field {
        loaded.def.shading.normal_field = mode;
    }
    let benchmark = match args.benchmark {
        None => None,
        Some(s) if s.is_finite() && s > 0.0 => Some(Duration::from_secs_f64(s)),
        Some(s) => {
            eprintln!("relief view: --benchmark {s} is not a positive number of seconds");
            return ExitCode::from(2);
        }
    };
    open(loaded, args.size, benchmark, args.msaa)
}

fn open(loaded: LoadedScene, size: UVec2, benchmark: Option<Duration>, msaa: u32) -> ExitCode {
    if let Err(errors) = Model::build(&loaded) {
        return super::report_scene_errors(&errors);
    }
    if let Some(message) = display_problem("view") {
        eprintln!("{message}");
        return ExitCode::FAILURE;
    }
    if let Err(message) = probe_adapter() {
        eprintln!("relief view: {message}");
        return ExitCode::FAILURE;
    }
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
    ExitCode::SUCCESS
}
