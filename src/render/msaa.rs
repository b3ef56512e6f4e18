//! The MSAA sample counts a model camera may draw with.

use bevy::prelude::*;

/// MSAA sample counts a camera may ask for: 1 (off) and 4, the two every
/// WebGPU adapter supports for the colour and stencil formats used.
pub const MSAA_SAMPLES: [u32; 2] = [1, 4];

/// The antialiasing component of a camera drawing shapes with `samples`
/// MSAA samples per pixel (one of [`MSAA_SAMPLES`]; anything else is 4).
pub fn antialiasing(samples: u32) -> impl Bundle {
    bevy::render::view::Msaa::from_samples(if MSAA_SAMPLES.contains(&samples) {
        samples
    } else {
        4
    })
}
