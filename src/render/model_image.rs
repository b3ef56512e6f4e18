//! A model drawn into an image of its own, for any Bevy app to show among
//! its own things: as a `Sprite` in its 2D camera (layered by `z` with the
//! other sprites and text), a UI image, a texture on a mesh.
//!
//! ```no_run
//! use bevy::prelude::*;
//! use relief::math::orientation::Orientation;
//! use relief::model::ModelOrientation;
//! use relief::render::model_image::spawn_model_image;
//!
//! fn setup(
//!     mut commands: Commands,
//!     assets: Res<AssetServer>,
//!     mut images: ResMut<Assets<Image>>,
//! ) {
//!     commands.spawn(Camera2d);
//!     let turtle = assets.load("scenes/turtle.scene.ron");
//!     // Two instances of one scene, each at its own orientation.
//!     for (x, yaw) in [(-200.0, 30.0), (200.0, -30.0)] {
//!         let model = spawn_model_image(&mut commands, &mut images, turtle.clone(), UVec2::splat(256));
//!         commands
//!             .entity(model.root)
//!             .insert(ModelOrientation(Orientation::from_degrees(0.0, yaw)));
//!         commands.spawn((Sprite::from_image(model.image), Transform::from_xyz(x, 0.0, 1.0)));
//!     }
//! }
//! ```
//!
//! Each instance is a scene root ([`ReliefScene`]) and a [`ModelCamera`]
//! drawing it into a new image on a transparent background, with straight
//! alpha (what sprite blending expects), before the app's own cameras and
//! on a render layer of its own ([`MODEL_IMAGE_LAYER`]).
//! Turn it with [`ModelOrientation`](crate::model::ModelOrientation) and
//! [`ModelRoll`](crate::model::ModelRoll) on the root, light and shade it
//! with [`LightOverride`](crate::model::LightOverride) and
//! [`EffectOverride`](crate::model::EffectOverride). The instance is the
//! app's: its scene's timeline does not pose it ([`TimelineChannels::NONE`]
//! on the root) unless the app inserts the channels it wants played, e.g.
//! [`TimelineChannels::ALL`]. Needs [`ReliefPlugin`](crate::ReliefPlugin)
//! and [`ShapeRenderPlugin`](super::ShapeRenderPlugin).

use crate::model::ReliefScene;
use crate::scene::SceneAsset;
use crate::timeline::TimelineChannels;
use crate::view::ModelCamera;
use bevy::camera::RenderTarget;
use bevy::camera::visibility::RenderLayers;
use bevy::core_pipeline::tonemapping::DebandDither;
use bevy::prelude::*;
use bevy::render::render_resource::{TextureFormat, TextureUsages};

/// The entities and image of one model drawn into an image.
#[derive(Clone, Debug)]
pub struct ModelImage {
    /// The scene root: orientation, roll, overrides go here.
    pub root: Entity,
    /// The camera drawing it (its [`ModelCamera`] holds zoom and pan).
    pub camera: Entity,
    /// The image it is drawn into, `size` pixels, straight alpha.
    pub image: Handle<Image>,
}

/// Cameras drawing models into images go before the app's (order 0).
pub const MODEL_IMAGE_ORDER: isize = -1;

/// The render layer of those cameras: one no app entity is on, so they
/// draw their model only — not the app's sprites (the model's own among
/// them, which would feed back into its image).
pub const MODEL_IMAGE_LAYER: usize = 31;

/// A new `size` sRGB image a camera can draw into and a screenshot can read.
pub fn new_target_image(images: &mut Assets<Image>, size: UVec2) -> Handle<Image> {
    let mut target = Image::new_target_texture(
        size.x.max(1),
        size.y.max(1),
        TextureFormat::Rgba8UnormSrgb,
        None,
    );
    target.texture_descriptor.usage |= TextureUsages::COPY_SRC;
    images.add(target)
}

/// Spawns a model of `scene` and a camera drawing it, fitted, into a new
/// `size` image (4× MSAA; the image is also readable back, e.g. for a
/// screenshot). The scene's timeline poses none of it (see the module).
pub fn spawn_model_image(
    commands: &mut Commands,
    images: &mut Assets<Image>,
    scene: Handle<SceneAsset>,
    size: UVec2,
) -> ModelImage {
    let root = commands
        .spawn((ReliefScene(scene), TimelineChannels::NONE))
        .id();
    let image = new_target_image(images, size);
    let camera = commands
        .spawn((
            ModelCamera {
                straight_alpha: true,
                ..ModelCamera::new(root)
            },
            Camera {
                order: MODEL_IMAGE_ORDER,
                clear_color: ClearColorConfig::Custom(Color::NONE),
                ..default()
            },
            RenderTarget::Image(image.clone().into()),
            DebandDither::Disabled,
            RenderLayers::layer(MODEL_IMAGE_LAYER),
            super::antialiasing(4),
        ))
        .id();
    ModelImage {
        root,
        camera,
        image,
    }
}
