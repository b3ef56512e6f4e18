//! The `relief` command line.
//!
//! Exit codes: 0 success, 2 bad input (the scene or an argument), 1 anything else.

/// `println!` that does not panic when standard output is closed early
/// (`relief pose … | head`): the rest is dropped, as other tools do.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

mod animation;
mod assemble;
mod assumptions;
mod bench;
mod beyond;
mod check;
mod edit;
mod error;
mod export;
mod farm;
mod folders;
mod frame_range;
mod image_size;
mod import_svg;
mod job_template;
mod lipsync;
mod live;
mod live_take;
mod live_window;
mod orientation_args;
mod params;
mod pose;
mod pose_request;
mod pose_settings;
mod progress;
mod render;
mod scene_options;
mod sprite_sheet;
mod turn_parts;
mod value_parsers;
mod view;
mod window;

pub use error::{install_panic_message, panic_message};

use clap::{CommandFactory, Parser, Subcommand};
use std::ffi::OsString;
use std::process::ExitCode;

/// Relief turns a few drawn key views into a 2.5D model that turns to any pitch and yaw.
#[derive(Parser, Debug)]
#[command(name = "relief", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Validate a scene and build its model; print a one-line summary.
    Check(check::CheckArgs),
    /// Print the interpolated model at one orientation, shapes back to front.
    Pose(pose::PoseArgs),
    /// Build a scene from key views drawn as SVG files (Inkscape, Illustrator, …).
    ImportSvg(import_svg::ImportSvgArgs),
    /// Render frames to PNG without a window: one orientation, or an orbit.
    Render(render::RenderArgs),
    /// Write a sprite sheet of orientations or timeline frames, with its normal map and a TexturePacker JSON.
    Export(export::ExportArgs),
    /// Open a window showing the scene: drag to turn, wheel to zoom, keys 1–6 for named views.
    View(view::ViewArgs),
    /// Open the editor: draw key views, turn the model, tweak materials, save.
    Edit(edit::EditArgs),
    /// Key a mouth parameter from a voice track's mouth cues (Rhubarb Lip Sync JSON).
    Lipsync(lipsync::LipsyncArgs),
    /// Time frames of the scene in every effect, with Phong on some shapes, grid vs per-pixel.
    Bench(bench::BenchArgs),
    /// Make one animated file (GIF, APNG, MP4, WebM) of a folder of rendered frames.
    Assemble(assemble::AssembleArgs),
    /// Write an Open Job Description template rendering the timeline on a farm, in chunks.
    Farm(farm::FarmArgs),
    /// Drive the scene by face tracking (VMC, OpenSeeFace); record the take as an animation.
    Live(live::LiveArgs),
}

/// Runs the command line with `args` (the first is the program name).
pub fn run(args: impl IntoIterator<Item = OsString>) -> ExitCode {
    let mut args: Vec<OsString> = args.into_iter().collect();
    if args.len() <= 1 {
        // Plain `relief` opens the editor on the bundled turtle.
        return error::exit(edit::run_bundled_turtle());
    }
    // `relief SCENE` is `relief view SCENE`.
    let first = args[1].to_string_lossy();
    let is_command = Cli::command()
        .get_subcommands()
        .any(|c| c.get_name() == first || c.get_all_aliases().any(|a| a == first));
    if !first.starts_with('-') && first != "help" && !is_command {
        args.insert(1, OsString::from("view"));
    }
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    error::exit(match cli.command {
        Command::Check(args) => check::run(&args),
        Command::Pose(args) => pose::run(&args),
        Command::ImportSvg(args) => import_svg::run(&args),
        Command::Render(args) => render::run(&args),
        Command::Export(args) => export::run(&args),
        Command::View(args) => view::run(&args),
        Command::Edit(args) => edit::run(&args),
        Command::Lipsync(args) => lipsync::run(&args),
        Command::Bench(args) => bench::run(&args),
        Command::Assemble(args) => assemble::run(&args),
        Command::Farm(args) => farm::run(&args),
        Command::Live(args) => live::run(&args),
    })
}

/// Gives every material of `loaded` the effect of preset `name`, if any.
fn apply_effect_preset(
    loaded: &mut crate::scene::LoadedScene,
    name: Option<&str>,
) -> Result<(), String> {
    let Some(name) = name else {
        return Ok(());
    };
    let effect = crate::scene::presets::preset_effect(name)?;
    for material in &mut loaded.def.materials {
        material.effect = effect.clone();
    }
    Ok(())
}

/// Gives every closed shape of `loaded` the fur of preset `name`, if any.
fn apply_fur_preset(
    loaded: &mut crate::scene::LoadedScene,
    name: Option<&str>,
) -> Result<(), String> {
    let Some(name) = name else {
        return Ok(());
    };
    let fur = crate::scene::presets::fur_preset(name)?;
    for shape in loaded.def.shapes.iter_mut().filter(|s| s.closed) {
        shape.fur = Some(fur.clone());
    }
    Ok(())
}
