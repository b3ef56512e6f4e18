//! The render stage in-process, on whatever adapter the machine has: what
//! goes to the GPU, and when.

use super::bundled_scene;
use bevy::app::PluginsState;
use bevy::camera::RenderTarget;
use bevy::log::LogPlugin;
use bevy::prelude::*;
use bevy::render::RenderApp;
use bevy::render::pipelined_rendering::PipelinedRenderingPlugin;
use bevy::render::render_resource::{TextureFormat, TextureUsages};
use relief::ReliefPlugin;
use relief::math::orientation::Orientation;
use relief::model::{ModelOrientation, Outline, ShadingMaterial, Shape};
use relief::render::ShapeRenderPlugin;
use relief::render::headless::windowless_plugins;
use relief::render::prepare::GpuShapes;
use relief::scene::{ReliefScene, SceneAsset, load_scene_file};
use relief::view::ModelCamera;

/// A windowless app drawing the turtle into a 64×48 image, the render world
/// updated in step with the main world.
fn turtle_app() -> (App, Entity) {
    let mut app = App::new();
    app.add_plugins(
        windowless_plugins()
            .disable::<LogPlugin>()
            .disable::<PipelinedRenderingPlugin>(),
    )
    .add_plugins((ReliefPlugin, ShapeRenderPlugin));
    while app.plugins_state() == PluginsState::Adding {
        bevy::tasks::tick_global_task_pools_on_main_thread();
    }
    app.finish();
    app.cleanup();
    let scene = load_scene_file(&bundled_scene("turtle")).unwrap();
    let world = app.world_mut();
    let handle = world
        .resource_mut::<Assets<SceneAsset>>()
        .add(SceneAsset { scene });
    let root = world.spawn(ReliefScene(handle)).id();
    let mut image = Image::new_target_texture(64, 48, TextureFormat::Rgba8UnormSrgb, None);
    image.texture_descriptor.usage |= TextureUsages::COPY_SRC;
    let target = world.resource_mut::<Assets<Image>>().add(image);
    world.spawn((ModelCamera::new(root), RenderTarget::Image(target.into())));
    (app, root)
}

fn uploads(app: &App) -> (usize, u64, u64) {
    let gpu = app.sub_app(RenderApp).world().resource::<GpuShapes>();
    (gpu.shapes.len(), gpu.geometry_uploads, gpu.style_uploads)
}

fn frames(app: &mut App, n: usize) {
    for _ in 0..n {
        app.update();
    }
}

#[test]
fn shapes_go_to_the_gpu_only_when_they_change() {
    let (mut app, root) = turtle_app();
    for _ in 0..500 {
        app.update();
        if uploads(&app).0 == 15 {
            break;
        }
    }
    let (shapes, geometry, styles) = uploads(&app);
    assert_eq!(shapes, 15);
    assert_eq!(geometry, 15, "each shape uploaded once");

    // Nothing changes: nothing is uploaded.
    frames(&mut app, 5);
    assert_eq!(uploads(&app), (15, 15, styles));

    // A new colour rewrites the style buffer, not the geometry.
    let mut materials = app.world_mut().query::<&mut ShadingMaterial>();
    let mut first = materials.iter_mut(app.world_mut()).next().unwrap();
    first.base_color.r = first.base_color.r.wrapping_add(40);
    frames(&mut app, 2);
    assert_eq!(uploads(&app), (15, 15, styles + 1));

    // A wider outline rebuilds that shape's stroke only.
    let mut outlines = app.world_mut().query::<&mut Outline>();
    outlines.iter_mut(app.world_mut()).next().unwrap().width += 2.0;
    frames(&mut app, 2);
    assert_eq!(uploads(&app).1, 16);

    // Turning the model moves every contour: each shape once more.
    app.world_mut().get_mut::<ModelOrientation>(root).unwrap().0 =
        Orientation::from_degrees(20.0, 30.0);
    frames(&mut app, 2);
    assert_eq!(uploads(&app).1, 16 + 15);

    // A despawned shape leaves the GPU.
    let mut shapes = app.world_mut().query_filtered::<Entity, With<Shape>>();
    let gone = shapes.iter(app.world()).next().unwrap();
    app.world_mut().entity_mut(gone).despawn();
    frames(&mut app, 2);
    assert_eq!(uploads(&app).0, 14);
}
