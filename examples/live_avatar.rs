//! A streaming overlay wearing a Relief avatar: the expressions face,
//! drawn into an image and shown as a sprite, driven by a face tracker
//! through [`TrackingSource`] and [`LivePlugin`] — VMC on 127.0.0.1:39539
//! and OpenSeeFace on 127.0.0.1:11573 (start VSeeFace, VTube Studio's VMC
//! output or OpenSeeFace's `facetracker.py`). The window's title shows the
//! tracking's state and the packet counters.
//!
//! `cargo run --example live_avatar`

use bevy::prelude::*;
use relief::live::{LivePlugin, Protocol, TrackingSource};
use relief::render::model_image::spawn_model_image;
use std::net::SocketAddr;

fn main() {
    App::new()
        .add_plugins((
            DefaultPlugins.set(WindowPlugin {
                primary_window: Some(Window {
                    title: "Relief live avatar".into(),
                    resolution: (600, 600).into(),
                    ..default()
                }),
                ..default()
            }),
            relief::ReliefPlugins,
            LivePlugin,
        ))
        .insert_resource(ClearColor(Color::srgb(0.0, 1.0, 0.0)))
        .add_systems(Startup, setup)
        .add_systems(Update, show_status)
        .run();
}

fn setup(mut commands: Commands, assets: Res<AssetServer>, mut images: ResMut<Assets<Image>>) {
    commands.spawn(Camera2d);
    let face = assets.load("scenes/expressions.scene.ron");
    let model = spawn_model_image(&mut commands, &mut images, face, UVec2::splat(512));
    let sources: [(SocketAddr, Protocol); 2] = [
        (([127, 0, 0, 1], 39539).into(), Protocol::Vmc),
        (([127, 0, 0, 1], 11573).into(), Protocol::OpenSeeFace),
    ];
    match TrackingSource::listen(&sources) {
        // The source and `TimelineChannels::NONE`: the tracker alone poses it.
        Ok(bundle) => {
            commands.entity(model.root).insert(bundle);
        }
        Err(e) => error!("cannot listen for the tracker: {e}"),
    }
    commands.spawn(Sprite::from_image(model.image));
}

fn show_status(sources: Query<&TrackingSource>, mut windows: Query<&mut Window>) {
    let (Ok(source), Ok(mut window)) = (sources.single(), windows.single_mut()) else {
        return;
    };
    let status = source.pose.as_ref().map_or("waiting", |p| p.status.name());
    let title = format!(
        "Relief live avatar — {status} — {}",
        source.counts().summary()
    );
    if window.title != title {
        window.title = title;
    }
}
