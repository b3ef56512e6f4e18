//! Reading a rendered image back to the main world (Bevy's screenshots of
//! an image target), for the headless renders.

use bevy::prelude::*;
use bevy::render::view::screenshot::{Screenshot, ScreenshotCaptured};

/// Asks for a copy of `target` as the render world finishes drawing it this
/// frame; `captured` gets the image (on the main world, a frame or two
/// later).
pub fn capture_image(
    commands: &mut Commands,
    target: Handle<Image>,
    captured: impl Fn(Image) + Send + Sync + 'static,
) {
    commands
        .spawn(Screenshot::image(target))
        .observe(move |shot: On<ScreenshotCaptured>| captured(shot.image.clone()));
}
