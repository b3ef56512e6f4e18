//! The environment map the spheres reflect, baked into a cube texture.

use crate::math::environment::{CUBE_FACE_SIZE, environment_cube};
use bevy::prelude::*;
use bevy::render::render_resource::{
    Extent3d, TextureDataOrder, TextureDescriptor, TextureDimension, TextureFormat, TextureUsages,
    TextureView, TextureViewDescriptor, TextureViewDimension,
};
use bevy::render::renderer::{RenderDevice, RenderQueue};

/// Bakes the procedural environment into a cube texture (sRGB texels).
pub fn environment_cube_view(device: &RenderDevice, queue: &RenderQueue) -> TextureView {
    let encode = crate::scene::color::linear_to_srgb;
    let bytes: Vec<u8> = environment_cube()
        .iter()
        .flat_map(|c| [encode(c.x), encode(c.y), encode(c.z), 255])
        .collect();
    let texture = device.create_texture_with_data(
        queue,
        &TextureDescriptor {
            label: Some("relief_environment_map"),
            size: Extent3d {
                width: CUBE_FACE_SIZE,
                height: CUBE_FACE_SIZE,
                depth_or_array_layers: 6,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: TextureDimension::D2,
            format: TextureFormat::Rgba8UnormSrgb,
            usage: TextureUsages::TEXTURE_BINDING | TextureUsages::COPY_DST,
            view_formats: &[],
        },
        TextureDataOrder::LayerMajor,
        &bytes,
    );
    texture.create_view(&TextureViewDescriptor {
        label: Some("relief_environment_map"),
        dimension: Some(TextureViewDimension::Cube),
        ..default()
    })
}
