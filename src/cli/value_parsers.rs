//! The option values several commands parse alike: `--msaa`, `--zoom`
//! and `--normal-y up|down`.

use crate::render::MSAA_SAMPLES;

/// Which way a normal map's green channel grows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NormalY {
    /// Up the image (OpenGL style: Godot 4, Unity, Blender).
    Up,
    /// Down the image (DirectX style: Unreal).
    Down,
}

impl NormalY {
    /// The option's own word for it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Up => "up",
            Self::Down => "down",
        }
    }
}

/// `up` or `down`.
pub fn parse_normal_y(text: &str) -> Result<NormalY, String> {
    match text {
        "up" => Ok(NormalY::Up),
        "down" => Ok(NormalY::Down),
        _ => Err(format!("`{text}` is not up or down")),
    }
}

/// A positive magnification.
pub fn parse_zoom(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(z) if z.is_finite() && z > 0.0 => Ok(z),
        _ => Err(format!("`{text}` is not a positive magnification (e.g. 2)")),
    }
}

/// One of [`MSAA_SAMPLES`].
pub fn parse_msaa(text: &str) -> Result<u32, String> {
    match text.parse::<u32>() {
        Ok(n) if MSAA_SAMPLES.contains(&n) => Ok(n),
        _ => Err(format!(
            "`{text}` is not a sample count Relief offers (1 or 4)"
        )),
    }
}
