//! Relief inside a Bevy app, as `examples/game.rs` uses it: Bevy's default
//! plugins (sprites included) and [`relief::ReliefPlugins`], two
//! instances of one scene loaded through the AssetServer, each drawn into
//! its own image and shown as a sprite in the app's 2D camera.

use super::bundled_scene;
use super::render::{render, scratch};
use bevy::app::PluginsState;
use bevy::camera::RenderTarget;
use bevy::log::LogPlugin;
use bevy::prelude::*;
use bevy::render::pipelined_rendering::PipelinedRenderingPlugin;
use bevy::render::render_resource::{TextureFormat, TextureUsages};
use bevy::render::view::screenshot::{Screenshot, ScreenshotCaptured};
use relief::headless::windowless_plugins;
use relief::math::orientation::Orientation;
use relief::model::{DrawOrder, ModelOrientation, ModelRoot};
use relief::render::ShapePassProgress;
use relief::render::model_image::spawn_model_image;
use relief::view::FrameTag;
use std::sync::{Arc, Mutex};

/// Each instance's image side, pixels; the app's image is two of them wide.
const SIDE: u32 = 96;
/// The app camera's clear colour.
const GREY: [u8; 3] = [128, 128, 128];

/// The yaw of each instance, left then right.
const YAWS: [f64; 2] = [0.0, 90.0];

/// Mean absolute difference of two RGB images' channels, over `width`
/// columns from `x0` in `a` and all of `b`.
fn mean_difference(a: &image::RgbImage, x0: u32, b: &image::RgbImage) -> f64 {
    let mut sum = 0.0;
    for (x, y, q) in b.enumerate_pixels() {
        let p = a.get_pixel(x0 + x, y);
        for (s, t) in p.0.iter().zip(q.0) {
            sum += (f64::from(*s) - f64::from(t)).abs();
        }
    }
    sum / f64::from(3 * b.width() * b.height())
}

/// A windowless app with Bevy's default plugins and Relief's, built and
/// ready for its first update.
pub(super) fn windowless_app() -> App {
    let mut app = App::new();
    app.add_plugins((
        windowless_plugins()
            .disable::<LogPlugin>()
            .disable::<PipelinedRenderingPlugin>(),
        relief::ReliefPlugins,
    ));
    while app.plugins_state() == PluginsState::Adding {
        bevy::tasks::tick_global_task_pools_on_main_thread();
    }
    app.finish();
    app.cleanup();
    app
}

/// Updates `app` until the cameras tagged `tags` have drawn their models
/// completely (scene loaded, pipelines ready); returns the updates it took.
/// A camera may report its tag drawn before its scene has loaded (nothing
/// to draw yet), so the models are first waited for, posed, and the
/// cameras tagged anew: the frame waited for shows them.
pub(super) fn update_until_drawn(app: &mut App, tags: &[u64]) -> u32 {
    let mut updates = 0;
    let posed = |app: &mut App| {
        let world = app.world_mut();
        let mut roots = world.query_filtered::<&DrawOrder, With<ModelRoot>>();
        let orders: Vec<usize> = roots.iter(world).map(|d| d.0.len()).collect();
        !orders.is_empty() && orders.iter().all(|&n| n > 0)
    };
    while !posed(app) {
        app.update();
        updates += 1;
        assert!(updates < 2000, "the instances' scenes were never posed");
    }
    const AGAIN: u64 = 1000;
    let world = app.world_mut();
    let mut cameras = world.query::<&mut FrameTag>();
    for mut tag in cameras.iter_mut(world) {
        if tags.contains(&tag.0) {
            tag.0 += AGAIN;
        }
    }
    let progress = app.world().resource::<ShapePassProgress>().clone();
    while !tags.iter().all(|&tag| progress.is_complete(tag + AGAIN)) {
        app.update();
        updates += 1;
        assert!(updates < 2000, "the instances were never drawn completely");
    }
    updates
}

/// The next frame of the image `target`, as Bevy captures it.
pub(super) fn capture(app: &mut App, target: &Handle<Image>) -> Image {
    // Bevy captures an image target through a texture the cameras write
    // that frame; a capture of a frame they skipped is all zeros: take another.
    let mut updates = 0;
    loop {
        let captured: Arc<Mutex<Option<Image>>> = Arc::default();
        let slot = captured.clone();
        app.world_mut()
            .spawn(Screenshot::image(target.clone()))
            .observe(move |shot: On<ScreenshotCaptured>| {
                *slot.lock().unwrap() = Some(shot.image.clone());
            });
        while captured.lock().unwrap().is_none() {
            app.update();
            updates += 1;
            assert!(updates < 100, "the screenshot never came back");
        }
        let shot = captured.lock().unwrap().take().unwrap();
        if shot
            .data
            .as_ref()
            .is_some_and(|d| d.iter().any(|&b| b != 0))
        {
            return shot;
        }
    }
}

#[test]
fn two_instances_of_one_scene_are_sprites_each_at_its_own_orientation() {
    require_gpu!();
    let mut app = windowless_app();
    // The app's own camera, drawing into an image two instances wide.
    let world = app.world_mut();
    let mut frame = Image::new_target_texture(2 * SIDE, SIDE, TextureFormat::Rgba8UnormSrgb, None);
    frame.texture_descriptor.usage |= TextureUsages::COPY_SRC;
    let frame = world.resource_mut::<Assets<Image>>().add(frame);
    let [r, g, b] = GREY;
    world.spawn((
        Camera2d,
        Camera {
            clear_color: ClearColorConfig::Custom(Color::srgb_u8(r, g, b)),
            ..default()
        },
        RenderTarget::Image(frame.clone().into()),
        bevy::render::view::Msaa::Off,
    ));
    let turtle = world
        .resource::<AssetServer>()
        .load::<relief::scene::SceneAsset>("scenes/turtle.scene.ron");
    world.resource_scope(|world, mut images: Mut<Assets<Image>>| {
        let mut commands = world.commands();
        for (k, yaw) in YAWS.into_iter().enumerate() {
            let model = spawn_model_image(
                &mut commands,
                &mut images,
                turtle.clone(),
                UVec2::splat(SIDE),
            );
            commands
                .entity(model.root)
                .insert(ModelOrientation(Orientation::from_degrees(0.0, yaw)));
            commands.entity(model.camera).insert(FrameTag(k as u64 + 1));
            // Pixel-aligned: the sprite's centre on a pixel corner, drawn 1:1.
            let x = (k as f32 - 0.5) * SIDE as f32;
            commands.spawn((
                Sprite::from_image(model.image),
                Transform::from_xyz(x, 0.0, 1.0),
            ));
        }
        world.flush();
    });
    update_until_drawn(&mut app, &[1, 2]);
    let shot = capture(&mut app, &frame);
    let shot = shot.try_into_dynamic().unwrap().to_rgb8();
    // Each half is what `relief render` draws at that yaw on the grey.
    let dir = scratch("game");
    let scene = bundled_scene("turtle");
    let references: Vec<image::RgbImage> = YAWS
        .iter()
        .map(|yaw| {
            let out = dir.join(format!("yaw{yaw}.png"));
            let size = format!("{SIDE}x{SIDE}");
            let yaw = yaw.to_string();
            render(
                &scene,
                &out,
                &["--size", &size, "--yaw", &yaw, "--background", "#808080"],
            );
            image::open(&out).unwrap().to_rgb8()
        })
        .collect();
    shot.save(dir.join("app.png")).unwrap();
    for (k, reference) in references.iter().enumerate() {
        let own = mean_difference(&shot, k as u32 * SIDE, reference);
        let other = mean_difference(&shot, k as u32 * SIDE, &references[1 - k]);
        eprintln!("instance {k}: {own:.2}/255 from its own render, {other:.2} from the other's");
        assert!(
            own < 1.5,
            "instance {k} differs from its render by {own:.2}/255 on average"
        );
        assert!(
            other > 10.0 * own.max(0.5),
            "instance {k}: {own:.2} against the other yaw's {other:.2}"
        );
    }
}
