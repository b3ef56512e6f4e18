//! The `relief` command line.
//!
//! Exit codes: 0 success, 2 bad input (the scene or an argument), 1 anything else.

mod check;
mod import_svg;
mod pose;
mod render;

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
}

/// Runs the command line with `args` (the first is the program name).
pub fn run(args: impl IntoIterator<Item = OsString>) -> ExitCode {
    let args: Vec<OsString> = args.into_iter().collect();
    if args.len() <= 1 {
        // Until the editor lands, plain `relief` explains itself.
        let _ = Cli::command().print_help();
        println!();
        return ExitCode::SUCCESS;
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
    match cli.command {
        Command::Check(args) => check::run(&args),
        Command::Pose(args) => pose::run(&args),
        Command::ImportSvg(args) => import_svg::run(&args),
        Command::Render(args) => render::run(&args),
    }
}

/// Prints a scene's errors and returns exit code 2.
fn report_scene_errors(errors: &crate::scene::SceneErrors) -> ExitCode {
    eprintln!("{errors}");
    ExitCode::from(2)
}
