//! `--size WxH` (and `export --frame-size`): the one parser of an image
//! or window size, and the option group of the commands that take `--size`.

use bevy::math::UVec2;
use clap::Args;

/// Largest image side accepted, in pixels.
const MAX_SIDE: u32 = 8192;

/// `--size WxH`, shared by `render`, `view` and `bench`.
#[derive(Args, Debug, Clone, Copy)]
pub struct SizeArgs {
    /// Image (or window) size in pixels.
    #[arg(long, default_value = "800x600", value_name = "WxH", value_parser = parse_size)]
    pub size: UVec2,
}

/// `WxH` (or `W×H`), each side 1 to [`MAX_SIDE`] pixels.
pub fn parse_size(text: &str) -> Result<UVec2, String> {
    let (w, h) = text
        .split_once(['x', 'X', '×'])
        .ok_or_else(|| format!("`{text}` is not WIDTHxHEIGHT (e.g. 800x600)"))?;
    let side = |s: &str| -> Result<u32, String> {
        match s.trim().parse::<u32>() {
            Ok(v) if (1..=MAX_SIDE).contains(&v) => Ok(v),
            _ => Err(format!(
                "`{s}` in `{text}` is not a side of 1 to {MAX_SIDE} pixels"
            )),
        }
    };
    Ok(UVec2::new(side(w)?, side(h)?))
}
