//! `relief assemble DIR --fps F --out FILE [--frames SET]`: the frames a
//! farm rendered into a folder (`frame_NNNN.png`, as `render --timeline`
//! writes them) become one animated file — GIF, APNG, or MP4/WebM through
//! ffmpeg — as `render --timeline --out FILE` would have made it.

use super::animation::{self, AnimatedFormat};
use super::error::{CliError, CliResult};
use super::frame_range::{FrameSet, parse_frames};
use crate::scene::file::write_atomically;
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Args, Debug)]
pub struct AssembleArgs {
    /// The folder of frames (`frame_0000.png`, `frame_0001.png`, …).
    frames_dir: PathBuf,
    /// Frames per second (the scene's timeline's `fps`).
    #[arg(long, value_name = "F")]
    fps: f64,
    /// The animated file: .gif, .apng, .mp4 or .webm (the last two need ffmpeg).
    #[arg(long, value_name = "FILE")]
    out: PathBuf,
    /// Only these frames (N, A..B, A-B, comma lists); by default every
    /// `frame_NNNN.png` of the folder.
    #[arg(long, value_name = "A..B", value_parser = parse_frames)]
    frames: Option<FrameSet>,
}

pub fn run(args: &AssembleArgs) -> CliResult {
    let usage = |m: String| CliError::usage("assemble", m);
    if !(args.fps.is_finite() && args.fps > 0.0) {
        return Err(usage(format!(
            "--fps {} is not a positive number",
            args.fps
        )));
    }
    let format = AnimatedFormat::of(&args.out).ok_or_else(|| {
        usage(format!(
            "--out {}: the animated file ends in .gif, .apng, .mp4 or .webm",
            args.out.display()
        ))
    })?;
    let frames = match &args.frames {
        Some(set) => set.clone(),
        None => frames_in(&args.frames_dir)?,
    };
    let paths: Vec<PathBuf> = frames
        .frames()
        .map(|n| frame_path(&args.frames_dir, n))
        .collect();
    if let Some(missing) = paths.iter().find(|p| !p.is_file()) {
        return Err(CliError::Input(format!(
            "{}: frame {} is missing (frames {frames} were asked for)",
            args.frames_dir.display(),
            missing.display()
        )));
    }
    let failed = |m: String| CliError::failed("assemble", m);
    match format {
        AnimatedFormat::Video => {
            if !frames.is_contiguous() {
                return Err(usage(format!(
                    "--frames {frames}: a video's frames are one range (A..B)"
                )));
            }
            animation::video(&args.frames_dir, frames.first(), args.fps, &args.out)
                .map_err(failed)?;
        }
        _ => {
            let bytes = animation::encode(format, &paths, args.fps).map_err(failed)?;
            write_atomically(&args.out, &bytes)
                .map_err(|e| failed(format!("{}: cannot write it: {e}", args.out.display())))?;
        }
    }
    say!(
        "{}: {} frames ({frames}) of {} at {} fps",
        args.out.display(),
        paths.len(),
        args.frames_dir.display(),
        args.fps
    );
    Ok(())
}

/// `DIR/frame_NNNN.png`, as `render --timeline` names frame n.
pub fn frame_path(dir: &Path, n: u32) -> PathBuf {
    dir.join(format!("frame_{n:04}.png"))
}

/// The frames `frame_NNNN.png` found in `dir`.
fn frames_in(dir: &Path) -> Result<FrameSet, CliError> {
    let entries = std::fs::read_dir(dir)
        .map_err(|e| CliError::Input(format!("{}: cannot read the folder: {e}", dir.display())))?;
    let numbers: Vec<String> = entries
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().to_string();
            let n = name
                .strip_prefix("frame_")?
                .strip_suffix(".png")?
                .parse::<u32>()
                .ok()?;
            Some(n.to_string())
        })
        .collect();
    if numbers.is_empty() {
        return Err(CliError::Input(format!(
            "{}: no frame_NNNN.png in the folder",
            dir.display()
        )));
    }
    parse_frames(&numbers.join(",")).map_err(CliError::Input)
}
