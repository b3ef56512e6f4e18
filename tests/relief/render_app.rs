//! The render stage in-process, on whatever adapter the machine has: what
//! goes to the GPU, and when.

use super::bundled_scene;
use bevy::app::PluginsState;
use bevy::camera::RenderTarget;
use bevy::log::LogPlugin;
use bevy::prelude::*;
use bevy::render::RenderApp;
use bevy::render::camera::ExtractedCamera;
use bevy::render::pipelined_rendering::PipelinedRenderingPlugin;
use bevy::render::render_resource::{TextureFormat, TextureUsages};
use relief::ReliefPlugin;
use relief::headless::windowless_plugins;
use relief::math::orientation::Orientation;
use relief::model::ReliefScene;
use relief::model::SceneLight;
use relief::model::{ModelOrientation, Outline, ShadingMaterial, Shape, ShapePose};
use relief::render::ShapeRenderPlugin;
use relief::render::extract::{ExtractedModelView, ExtractedShapes};
use relief::render::prepare::GpuShapes;
use relief::render::reference_sphere::ReferenceSpheres;
use relief::render::shading::ShadingBuffers;
use relief::render::shape_pass::views::ShapeViewResources;
use relief::scene::format::{ConstraintDef, ConstraintKind, Effect};
use relief::scene::{SceneAsset, load_scene_file};
use relief::view::ModelCamera;

/// A windowless app drawing `scene` into a `width`×`height` image, the
/// render world updated in step with the main world.
fn app_with(scene: relief::scene::LoadedScene, width: u32, height: u32) -> (App, Entity) {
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
    let world = app.world_mut();
    let handle = world
        .resource_mut::<Assets<SceneAsset>>()
        .add(SceneAsset { scene });
    let root = world.spawn(ReliefScene(handle)).id();
    let mut image = Image::new_target_texture(width, height, TextureFormat::Rgba8UnormSrgb, None);
    image.texture_descriptor.usage |= TextureUsages::COPY_SRC;
    let target = world.resource_mut::<Assets<Image>>().add(image);
    world.spawn((ModelCamera::new(root), RenderTarget::Image(target.into())));
    (app, root)
}

/// `def` validated again (edits after parsing must reach the parsed paths).
fn reparsed(def: &relief::scene::SceneDef) -> relief::scene::LoadedScene {
    let text = relief::scene::scene_to_ron(def).unwrap();
    relief::scene::parse_scene(&text, "test scene").unwrap()
}

/// The turtle, every material Phong, a ridge and a bump on the shell (so
/// that constraints are on the GPU too), into a 64×48 image.
fn turtle_app() -> (App, Entity) {
    let mut scene = load_scene_file(&bundled_scene("turtle")).unwrap();
    let shell = scene
        .def
        .shapes
        .iter_mut()
        .find(|s| s.name == "shell")
        .unwrap();
    shell.constraints.push(ConstraintDef {
        view: "front".into(),
        kind: ConstraintKind::Ridge,
        path: "M -0.5 0.3 C -0.2 0.45 0.2 0.45 0.5 0.3".into(),
        strength: 1.0,
    });
    shell.constraints.push(ConstraintDef {
        view: "front".into(),
        kind: ConstraintKind::Bump,
        path: "M 0.3 0.6 L 0.5 0.6 L 0.5 0.8 L 0.3 0.8 Z".into(),
        strength: 0.5,
    });
    for material in &mut scene.def.materials {
        material.effect = Effect::Phong {
            ambient: 0.15,
            diffuse: 0.85,
            specular: 0.5,
            shininess: 32.0,
        };
    }
    app_with(reparsed(&scene.def), 64, 48)
}

/// (shapes on the GPU, contour buffer writes, grids evaluated, spheres drawn).
fn uploads(app: &App) -> (usize, u64, u64, u64) {
    let world = app.sub_app(RenderApp).world();
    let gpu = world.resource::<GpuShapes>();
    let shading = world.resource::<ShadingBuffers>();
    let spheres = world.resource::<ReferenceSpheres>().renders;
    (
        gpu.shapes.len(),
        shading.contour_uploads,
        shading.field_evaluations,
        spheres,
    )
}

/// (record writes, vertex buffers written, vertex buffers created).
fn buffer_writes(app: &App) -> (u64, u64, u64) {
    let world = app.sub_app(RenderApp).world();
    let gpu = world.resource::<GpuShapes>();
    let records = world.resource::<ShadingBuffers>().record_uploads;
    (records, gpu.geometry_uploads, gpu.buffers_created)
}

fn frames(app: &mut App, n: usize) {
    for _ in 0..n {
        app.update();
    }
}

/// Updates `app` until its `shapes` shapes are on the GPU and its
/// `spheres` spheres drawn, then three frames more.
fn settle(app: &mut App, shapes: usize, spheres: u64) {
    for _ in 0..500 {
        app.update();
        if uploads(app).0 == shapes && uploads(app).3 == spheres {
            break;
        }
    }
    frames(app, 3);
}

#[test]
fn shapes_go_to_the_gpu_only_when_they_change() {
    require_gpu!();
    let (mut app, root) = turtle_app();
    settle(&mut app, 15, 5);
    let (shapes, contours, fields, spheres) = uploads(&app);
    assert_eq!(shapes, 15);
    assert_eq!(contours, 1, "every shape's samples in one upload");
    assert_eq!(fields, 15, "each shape's grid evaluated once");
    assert_eq!(spheres, 5, "one sphere per material");
    // Fans, strokes and boxes are read from the contour buffer and the
    // records: the turtle has no boolean shape, so no vertex buffer.
    let (records, geometry, created) = buffer_writes(&app);
    assert_eq!((geometry, created), (0, 0));

    // Nothing changes: nothing is uploaded, evaluated or drawn again.
    frames(&mut app, 5);
    assert_eq!(uploads(&app), (15, 1, 15, 5));
    assert_eq!(buffer_writes(&app).0, records);

    // A new colour redraws that material's sphere only.
    let mut materials = app.world_mut().query::<&mut ShadingMaterial>();
    let mut first = materials.iter_mut(app.world_mut()).next().unwrap();
    first.base_color.r = first.base_color.r.wrapping_add(40);
    frames(&mut app, 2);
    assert_eq!(uploads(&app), (15, 1, 15, 6));

    // A new light redraws every sphere but evaluates no grid.
    app.world_mut()
        .get_mut::<SceneLight>(root)
        .unwrap()
        .0
        .direction = (1.0, 0.2, 0.5);
    frames(&mut app, 2);
    assert_eq!(uploads(&app), (15, 1, 15, 11));

    // A wider outline is its record's half-width: no contour, field or
    // vertex buffer is written.
    let records = buffer_writes(&app).0;
    let mut outlines = app.world_mut().query::<&mut Outline>();
    outlines.iter_mut(app.world_mut()).next().unwrap().width += 2.0;
    frames(&mut app, 2);
    assert_eq!(uploads(&app), (15, 1, 15, 11));
    assert_eq!(buffer_writes(&app), (records + 1, 0, 0));

    // Turning the model moves every contour (one upload) and turns every
    // sphere.
    app.world_mut().get_mut::<ModelOrientation>(root).unwrap().0 =
        Orientation::from_degrees(20.0, 30.0);
    frames(&mut app, 2);
    let (_, contours, fields, spheres) = uploads(&app);
    assert_eq!(contours, 2);
    assert!(fields >= 15 + 15, "{fields} grid evaluations");
    assert_eq!(spheres, 11 + 5);
    assert_eq!(buffer_writes(&app).1, 0);

    // A despawned shape leaves the GPU.
    let mut shapes = app.world_mut().query_filtered::<Entity, With<Shape>>();
    let gone = shapes.iter(app.world()).next().unwrap();
    app.world_mut().entity_mut(gone).despawn();
    frames(&mut app, 2);
    assert_eq!(uploads(&app).0, 14);
}

#[test]
fn a_boolean_region_has_a_vertex_buffer_rewritten_as_it_turns() {
    require_gpu!();
    let path = super::crate_root().join("tests/render_scenes/union.scene.ron");
    let (mut app, root) = app_with(load_scene_file(&path).unwrap(), 64, 48);
    settle(&mut app, 2, 0);
    // The union's region is fanned and stroked on the CPU; the hidden
    // shape it absorbs draws nothing of its own.
    let (_, geometry, created) = buffer_writes(&app);
    assert_eq!((geometry, created), (1, 1));
    frames(&mut app, 3);
    assert_eq!(buffer_writes(&app).1, 1, "nothing moved, nothing written");
    app.world_mut().get_mut::<ModelOrientation>(root).unwrap().0 =
        Orientation::from_degrees(10.0, 20.0);
    frames(&mut app, 2);
    let (_, geometry, created) = buffer_writes(&app);
    assert_eq!(geometry, 2, "the region's new vertices written");
    assert_eq!(created, 1, "into the buffer it had");
}

#[test]
fn a_moved_shape_writes_only_its_own_samples_into_the_contour_buffer() {
    require_gpu!();
    let (mut app, root) = turtle_app();
    settle(&mut app, 15, 5);
    let written = |app: &App| {
        let world = app.sub_app(RenderApp).world();
        world.resource::<ShadingBuffers>().contour_samples_written
    };
    let samples: u64 = {
        let world = app.sub_app(RenderApp).world();
        let shapes = world.resource::<ExtractedShapes>();
        shapes.shapes.values().map(|s| s.points.len() as u64).sum()
    };
    // Turning moves every contour: every sample is written.
    let before = written(&app);
    app.world_mut().get_mut::<ModelOrientation>(root).unwrap().0 =
        Orientation::from_degrees(15.0, 25.0);
    frames(&mut app, 2);
    assert_eq!(written(&app) - before, samples);

    // One shape's pose moves (as after an edit of its drawing): only its
    // samples are written, in place.
    let before = written(&app);
    let mut poses = app.world_mut().query::<&mut ShapePose>();
    let mut pose = poses.iter_mut(app.world_mut()).nth(3).unwrap();
    let moved = pose.points.len() as u64;
    for p in &mut pose.points {
        p.x += 0.05;
    }
    frames(&mut app, 2);
    assert_eq!(written(&app) - before, moved);

    // The buffer holds every shape's samples where its record says.
    let world = app.sub_app(RenderApp).world();
    let shading = world.resource::<ShadingBuffers>();
    let gpu = world.resource::<GpuShapes>();
    let shapes = world.resource::<ExtractedShapes>();
    let data = read_back(&app, shading.contour_buffer().unwrap());
    for (slot, entity) in gpu.slots.iter().enumerate() {
        let record = &shading.drawn_records[slot];
        let shape = &shapes.shapes[entity];
        assert_eq!(record.contour_count as usize, shape.points.len());
        for (k, (p, n)) in shape.points.iter().zip(&shape.normals).enumerate() {
            let at = 4 * (record.contour_offset as usize + k);
            let expected = [p.x as f32, p.y as f32, n.x as f32, n.y as f32];
            assert_eq!(data[at..at + 4], expected, "slot {slot}, sample {k}");
        }
    }
}

/// Copies `buffer` (COPY_SRC) back from the GPU as f32s.
fn read_back(app: &App, buffer: &bevy::render::render_resource::Buffer) -> Vec<f32> {
    use bevy::render::render_resource::{
        BufferDescriptor, BufferUsages, CommandEncoderDescriptor, MapMode, PollType,
    };
    use bevy::render::renderer::{RenderDevice, RenderQueue};
    let world = app.sub_app(RenderApp).world();
    let device = world.resource::<RenderDevice>();
    let queue = world.resource::<RenderQueue>();
    let staging = device.create_buffer(&BufferDescriptor {
        label: Some("test_read_back"),
        size: buffer.size(),
        usage: BufferUsages::MAP_READ | BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&CommandEncoderDescriptor::default());
    encoder.copy_buffer_to_buffer(buffer, 0, &staging, 0, buffer.size());
    queue.submit([encoder.finish()]);
    let slice = staging.slice(..);
    slice.map_async(MapMode::Read, |result| result.unwrap());
    device.poll(PollType::wait_indefinitely()).unwrap();
    let bytes = slice.get_mapped_range();
    bytemuck::cast_slice(&bytes).to_vec()
}

#[test]
fn the_gpu_normal_field_matches_the_cpu_reference() {
    require_gpu!();
    use relief::math::DVec2;
    use relief::math::normal_field::NormalGrid;
    use relief::render::extract::ExtractedShapes;
    let (mut app, _) = turtle_app();
    for _ in 0..500 {
        app.update();
        if uploads(&app).2 >= 15 {
            break;
        }
    }
    frames(&mut app, 2);
    let world = app.sub_app(RenderApp).world();
    let buffers = world.resource::<ShadingBuffers>();
    let slots = world.resource::<GpuShapes>().slots.clone();
    let shapes = world.resource::<ExtractedShapes>();
    let fields = read_back(&app, buffers.fields.as_ref().unwrap());
    let mut compared = 0;
    for (slot, entity) in slots.iter().enumerate() {
        let record = buffers.drawn_records[slot];
        let shape = &shapes.shapes[entity];
        let (min, max) = (
            DVec2::new(f64::from(record.bounds.x), f64::from(record.bounds.y)),
            DVec2::new(f64::from(record.bounds.z), f64::from(record.bounds.w)),
        );
        let cpu = NormalGrid::evaluate(
            &shape.points,
            &shape.normals,
            &shape.constraints,
            min,
            max,
            record.field_cells,
        );
        for (k, expected) in cpu.normals.iter().enumerate() {
            let at = (record.field_offset as usize + k) * 4;
            let gpu = [fields[at], fields[at + 1], fields[at + 2]];
            let error = (0..3)
                .map(|i| (f64::from(gpu[i]) - expected[i]).abs())
                .fold(0.0, f64::max);
            assert!(
                error < 1e-3,
                "shape {slot}, vertex {k}: GPU {gpu:?}, CPU {expected}"
            );
            compared += 1;
        }
    }
    // At 64×48 every grid has the minimum 4 × 4 cells: 25 vertices.
    assert!(compared >= 15 * 25, "{compared} vertices compared");
    let constrained = buffers
        .drawn_records
        .iter()
        .filter(|r| r.constraint_count > 0)
        .count();
    assert_eq!(
        constrained, 1,
        "the shell carries its constraints to the GPU"
    );
}

#[test]
fn fur_roots_lie_inside_the_shape_at_the_asked_density() {
    require_gpu!();
    use relief::math::polygon::{signed_area, winding_number};
    use relief::render::extract::ExtractedShapes;
    use relief::render::fur::{FurBuffers, fur_layout};
    use relief::scene::format::FurDef;
    let mut scene =
        load_scene_file(&super::crate_root().join("tests/render_scenes/circle.scene.ron")).unwrap();
    let fur = FurDef::default();
    scene.def.shapes[0].fur = Some(fur.clone());
    let (mut app, _) = app_with(reparsed(&scene.def), 64, 64);
    for _ in 0..500 {
        app.update();
        if app
            .sub_app(RenderApp)
            .world()
            .resource::<FurBuffers>()
            .growths
            > 0
        {
            break;
        }
    }
    frames(&mut app, 2);
    let world = app.sub_app(RenderApp).world();
    let buffers = world.resource::<FurBuffers>();
    let layout = fur_layout(buffers);
    assert_eq!(layout.len(), 1);
    let (entity, record) = layout[0];
    let contour = &world.resource::<ExtractedShapes>().shapes[&entity].points;
    let roots = read_back(&app, buffers.roots.as_ref().unwrap());
    let first = record.strand_offset as usize;
    let mut grown = 0;
    for k in first..first + record.strand_capacity as usize {
        let (root, grows) = (
            relief::math::DVec2::new(f64::from(roots[4 * k]), f64::from(roots[4 * k + 1])),
            roots[4 * k + 2],
        );
        if grows == 1.0 {
            grown += 1;
            assert_ne!(
                winding_number(contour, root),
                0,
                "strand {k} grows outside, at {root}"
            );
        }
    }
    // density strands per cell², over the shape's area.
    let expected = fur.density * signed_area(contour).abs() / (fur.cell * fur.cell);
    let error = (f64::from(grown) - expected).abs() / expected;
    assert!(error < 0.1, "{grown} strands for {expected:.0} expected");
}

#[test]
fn fur_grows_again_when_the_shape_changes_not_when_the_view_zooms() {
    require_gpu!();
    use relief::render::fur::FurBuffers;
    use relief::scene::format::FurDef;
    let mut scene =
        load_scene_file(&super::crate_root().join("tests/render_scenes/circle.scene.ron")).unwrap();
    scene.def.shapes[0].fur = Some(FurDef::default());
    let (mut app, root) = app_with(reparsed(&scene.def), 64, 64);
    let growths = |app: &App| {
        app.sub_app(RenderApp)
            .world()
            .resource::<FurBuffers>()
            .growths
    };
    for _ in 0..500 {
        app.update();
        if growths(&app) > 0 {
            break;
        }
    }
    frames(&mut app, 3);
    assert_eq!(growths(&app), 1);
    // Zooming changes the strands' size on screen, not the strands.
    let mut cameras = app.world_mut().query::<&mut ModelCamera>();
    cameras.single_mut(app.world_mut()).unwrap().zoom = 2.5;
    frames(&mut app, 3);
    assert_eq!(growths(&app), 1);
    // Turning the model moves the contour: new strands.
    app.world_mut().get_mut::<ModelOrientation>(root).unwrap().0 =
        Orientation::from_degrees(30.0, 40.0);
    frames(&mut app, 3);
    assert_eq!(growths(&app), 2);
}

/// Each material's sphere side as the rule gives it for the shapes now on
/// screen (the longest side of each filled shape's box at the camera's zoom).
fn wanted_sphere_sides(app: &mut App) -> Vec<(Entity, u32)> {
    use relief::model::{ShapeMaterial, ShapePose};
    use relief::render::reference_sphere::sphere_side;
    use relief::view::ModelFraming;
    let world = app.world_mut();
    let ppu = world
        .query::<&ModelFraming>()
        .single(world)
        .unwrap()
        .0
        .pixels_per_unit;
    let mut need: std::collections::HashMap<Entity, f64> = Default::default();
    for (shape, pose, material) in world
        .query::<(&Shape, &ShapePose, &ShapeMaterial)>()
        .iter(world)
    {
        if !(shape.closed && shape.filled) {
            continue;
        }
        let (lo, hi) = relief::math::polygon::bounding_box(&pose.points).unwrap();
        let entry = need.entry(material.0).or_default();
        *entry = entry.max((hi - lo).max_element() * ppu);
    }
    let mut sides: Vec<(Entity, u32)> = need
        .into_iter()
        .map(|(m, n)| (m, sphere_side(n, 0, 256)))
        .collect();
    sides.sort();
    sides
}

/// Each material's sphere side as the render world drew it.
fn drawn_sphere_sides(app: &App) -> Vec<(Entity, u32)> {
    let spheres = app
        .sub_app(RenderApp)
        .world()
        .resource::<ReferenceSpheres>();
    let mut sides: Vec<(Entity, u32)> = spheres
        .layer_of
        .iter()
        .map(|(m, layer)| (*m, spheres.layer_side(*layer)))
        .collect();
    sides.sort();
    sides
}

#[test]
fn each_sphere_is_drawn_as_large_as_the_largest_shape_that_reads_it() {
    require_gpu!();
    let (mut app, _) = turtle_app();
    for _ in 0..500 {
        app.update();
        if uploads(&app).3 >= 5 {
            break;
        }
    }
    frames(&mut app, 3);
    // 64×48 pixels: every shape is small, every sphere the smallest.
    let drawn = drawn_sphere_sides(&app);
    assert_eq!(drawn, wanted_sphere_sides(&mut app));
    assert!(drawn.iter().all(|(_, s)| *s == 32), "{drawn:?}");
    let before = uploads(&app).3;

    // Zoomed in 12×, the shell's sphere is the largest allowed and the
    // eyes' stays small; every grown sphere is drawn again, once.
    let mut cameras = app.world_mut().query::<&mut ModelCamera>();
    cameras.single_mut(app.world_mut()).unwrap().zoom = 12.0;
    frames(&mut app, 3);
    let drawn = drawn_sphere_sides(&app);
    assert_eq!(drawn, wanted_sphere_sides(&mut app));
    let sides: Vec<u32> = drawn.iter().map(|(_, s)| *s).collect();
    assert_eq!(sides.iter().max(), Some(&256), "{sides:?}");
    assert_eq!(sides.iter().min(), Some(&32), "{sides:?}");
    let grown = sides.iter().filter(|s| **s > 32).count() as u64;
    assert_eq!(uploads(&app).3, before + grown);

    // Nothing changes: nothing is drawn again.
    frames(&mut app, 3);
    assert_eq!(uploads(&app).3, before + grown);
}

#[test]
fn a_model_camera_draws_straight_into_its_image_unless_a_pass_or_a_camera_view_comes_between() {
    require_gpu!();
    let (mut app, root) = turtle_app();
    let world = app.world_mut();
    // Beside the plain camera: one on a transparent background (the
    // straight-alpha pass comes after the shape pass) and one drawing on
    // part of its image only (a viewport, as the editor's).
    let image_target = |world: &mut World| {
        let mut image = Image::new_target_texture(64, 48, TextureFormat::Rgba8UnormSrgb, None);
        image.texture_descriptor.usage |= TextureUsages::COPY_SRC;
        RenderTarget::Image(world.resource_mut::<Assets<Image>>().add(image).into())
    };
    let target = image_target(world);
    world.spawn((
        ModelCamera {
            straight_alpha: true,
            ..ModelCamera::new(root)
        },
        target,
    ));
    let target = image_target(world);
    world.spawn((
        ModelCamera::new(root),
        Camera {
            viewport: Some(bevy::camera::Viewport {
                physical_position: UVec2::new(16, 0),
                physical_size: UVec2::new(48, 48),
                ..default()
            }),
            clear_color: ClearColorConfig::Custom(Color::srgb(0.2, 0.4, 0.6)),
            ..default()
        },
        target,
    ));
    settle(&mut app, 15, 5);
    let global_clear = app.world().resource::<ClearColor>().0;
    let world = app.sub_app_mut(RenderApp).world_mut();
    let mut views = world.query::<(&ExtractedModelView, &ExtractedCamera, &ShapeViewResources)>();
    let mut seen: Vec<(bool, bool, Option<Color>)> = views
        .iter(world)
        .map(|(view, camera, resources)| {
            (
                view.straight_alpha,
                camera.viewport.is_some(),
                resources.direct,
            )
        })
        .collect();
    seen.sort_by_key(|(straight, viewport, _)| (*straight, *viewport));
    assert_eq!(
        seen,
        vec![
            (false, false, Some(global_clear)),
            (false, true, None),
            (true, false, None),
        ]
    );
}
