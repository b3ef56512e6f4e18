//! A camera drawn over the window after the model's: it clears nothing and
//! alpha-blends what it draws over what is there (egui's panels, a status
//! line), so a transparent background stays transparent around it.

use bevy::camera::CameraOutputMode;
use bevy::prelude::*;

/// The overlay camera, drawn `order`-th (after the model's camera at 0).
pub fn overlay_camera(order: isize) -> Camera {
    Camera {
        order,
        output_mode: CameraOutputMode::Write {
            blend_state: Some(wgpu::BlendState::ALPHA_BLENDING),
            clear_color: ClearColorConfig::None,
        },
        clear_color: ClearColorConfig::Custom(Color::NONE),
        ..default()
    }
}
