//! The README's "Use Relief in a Bevy app": two instances of the turtle,
//! at yaw 30 and -30, the second in cel, as sprites in the app's 2D camera.
//! `cargo run --example bevy_app`; tests/relief/bevy_app.rs runs its `setup`
//! headless and checks both instances' pictures.

use bevy::prelude::*;
use relief::math::orientation::Orientation;
use relief::model::{EffectOverride, ModelOrientation};
use relief::render::model_image::spawn_model_image;

fn main() {
    App::new()
        .add_plugins((DefaultPlugins, relief::ReliefPlugins))
        .add_systems(Startup, setup)
        .run();
}

pub fn setup(mut commands: Commands, assets: Res<AssetServer>, mut images: ResMut<Assets<Image>>) {
    commands.spawn(Camera2d);
    let turtle = assets.load("scenes/turtle.scene.ron");
    for (x, yaw) in [(-200.0, 30.0), (200.0, -30.0)] {
        let model = spawn_model_image(
            &mut commands,
            &mut images,
            turtle.clone(),
            UVec2::splat(256),
        );
        commands
            .entity(model.root)
            .insert(ModelOrientation(Orientation::from_degrees(0.0, yaw)));
        if x > 0.0 {
            let cel = relief::scene::presets::preset_effect("cel").unwrap();
            commands.entity(model.root).insert(EffectOverride(cel));
        }
        commands.spawn((
            Sprite::from_image(model.image),
            Transform::from_xyz(x, 0.0, 1.0),
        ));
    }
}
