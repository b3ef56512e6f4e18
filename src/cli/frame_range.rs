//! `--frames A..B` (or `--frames N`) of `render --timeline` and `export
//! --timeline`: which of the timeline's frames to write.

use super::error::CliError;
use crate::scene::format::TimelineDef;
use crate::timeline::timeline_frames;

/// `A..B` (both included) or `N`.
pub fn parse_frames(text: &str) -> Result<(u32, u32), String> {
    let number = |s: &str| {
        s.trim()
            .parse::<u32>()
            .map_err(|_| format!("`{s}` in `{text}` is not a frame number (0, 1, 2, …)"))
    };
    let (a, b) = match text.split_once("..") {
        Some((a, b)) => (number(a)?, number(b.trim_start_matches('='))?),
        None => {
            let n = number(text)?;
            (n, n)
        }
    };
    if a > b {
        return Err(format!("`{text}`: the first frame comes after the last"));
    }
    Ok((a, b))
}

/// The first and last frame of `timeline` that `frames` asks for (all by
/// default), or a usage error of `command` naming the timeline's frames.
pub fn timeline_range(
    command: &str,
    frames: Option<(u32, u32)>,
    timeline: &TimelineDef,
) -> Result<(u32, u32), CliError> {
    let count = timeline_frames(timeline);
    let (first, last) = frames.unwrap_or((0, count - 1));
    if last >= count {
        return Err(CliError::usage(
            command,
            format!(
                "--frames {first}..{last}: the timeline has frames 0..{} ({} s at {} fps)",
                count - 1,
                timeline.duration,
                timeline.fps
            ),
        ));
    }
    Ok((first, last))
}
