//! The editor's plugins in a windowless app, egui included: a few frames
//! must run without a panic, and an edit must reach the model.

use super::bundled_scene;
use bevy::app::PluginsState;
use bevy::camera::RenderTarget;
use bevy::log::LogPlugin;
use bevy::prelude::*;
use bevy::render::pipelined_rendering::PipelinedRenderingPlugin;
use bevy::render::render_resource::{TextureFormat, TextureUsages};
use relief::ReliefPlugin;
use relief::editor::app::{EditorPlugin, EditorState};
use relief::editor::document::Document;
use relief::editor::shapes::commands::{add_shape, set_contour};
use relief::headless::windowless_plugins;
use relief::math::contour_path::ContourPath;
use relief::model::{ModelParameters, Shape, ShapePose};
use relief::render::ShapeRenderPlugin;

/// The editor's app, windowless, drawing into an image, on `state`.
fn editor_app(mut state: EditorState) -> App {
    let mut app = App::new();
    app.add_plugins(
        windowless_plugins()
            .disable::<LogPlugin>()
            .disable::<PipelinedRenderingPlugin>(),
    )
    .add_plugins((ReliefPlugin, ShapeRenderPlugin, EditorPlugin));
    let mut image = Image::new_target_texture(160, 120, TextureFormat::Rgba8UnormSrgb, None);
    image.texture_descriptor.usage |= TextureUsages::COPY_SRC;
    let target = app.world_mut().resource_mut::<Assets<Image>>().add(image);
    state.shown.target = Some(RenderTarget::Image(target.into()));
    app.insert_resource(state);
    while app.plugins_state() == PluginsState::Adding {
        bevy::tasks::tick_global_task_pools_on_main_thread();
    }
    app.finish();
    app.cleanup();
    app
}

#[test]
fn the_parameter_values_pose_the_model_and_outlive_a_respawn() {
    require_gpu!();
    let scene = relief::scene::parse_scene(
        r##"(
    version: 1,
    views: [(name: "front", pitch: 0.0, yaw: 0.0)],
    materials: [(name: "clay", base_color: "#cc8855")],
    shapes: [(
        name: "mouth",
        material: "clay",
        contours: {"front": "M -0.2 -0.2 L 0.2 -0.2 L 0.2 0.2 L -0.2 0.2 Z"},
        variants: [(
            view: "front",
            at: {"mouth_open": 1.0},
            contour: "M -0.2 -0.2 L 0.6 -0.2 L 0.2 0.2 L -0.2 0.2 Z",
        )],
    )],
    parameters: [(name: "mouth_open", min: 0.0, max: 1.0, keys: [1.0])],
)"##,
        "face",
    )
    .unwrap()
    .def;
    let mut app = editor_app(EditorState::new(Document::new(scene, None)));
    let value = |app: &mut App, name: &str| {
        let mut q = app.world_mut().query::<&ModelParameters>();
        q.iter(app.world()).next().and_then(|p| p.get(name))
    };
    let reach = |app: &mut App| {
        let mut q = app.world_mut().query::<(&Name, &ShapePose)>();
        q.iter(app.world())
            .find(|(n, _)| n.as_str() == "mouth")
            .map(|(_, p)| p.points.iter().map(|p| p.x).fold(f64::MIN, f64::max))
    };
    for _ in 0..200 {
        app.update();
        if reach(&mut app).is_some() {
            break;
        }
    }
    assert_eq!(value(&mut app, "mouth_open"), Some(0.0));
    assert!(reach(&mut app).unwrap() < 0.25);
    let mut state = app.world_mut().resource_mut::<EditorState>();
    state.set_parameter_value("mouth_open", 1.0);
    for _ in 0..5 {
        app.update();
    }
    assert_eq!(value(&mut app, "mouth_open"), Some(1.0));
    let open = reach(&mut app).unwrap();
    assert!(open > 0.5, "the variant is posed: {open}");
    // A new parameter respawns the model; the slider's value stays.
    let mut state = app.world_mut().resource_mut::<EditorState>();
    assert_eq!(state.add_parameter("smile").as_deref(), Some("smile"));
    for _ in 0..10 {
        app.update();
    }
    assert_eq!(value(&mut app, "smile"), Some(0.0));
    assert_eq!(value(&mut app, "mouth_open"), Some(1.0));
    // A renamed parameter keeps its value.
    let mut state = app.world_mut().resource_mut::<EditorState>();
    assert!(state.rename_parameter("mouth_open", "jaw"));
    for _ in 0..10 {
        app.update();
    }
    assert_eq!(value(&mut app, "jaw"), Some(1.0));
    assert!(reach(&mut app).unwrap() > 0.5);
}

#[test]
fn the_editor_runs_headless_and_an_edit_reaches_the_model() {
    require_gpu!();
    let mut app = editor_app(EditorState::new(
        Document::open(&bundled_scene("turtle")).unwrap(),
    ));
    let shapes = |app: &mut App| app.world_mut().query::<&Shape>().iter(app.world()).count();
    for _ in 0..200 {
        app.update();
        if shapes(&mut app) == 15 {
            break;
        }
    }
    assert_eq!(shapes(&mut app), 15);
    for _ in 0..5 {
        app.update();
    }
    assert!(
        app.world()
            .resource::<EditorState>()
            .shown
            .viewport
            .is_some(),
        "the interface was drawn"
    );
    let square =
        ContourPath::parse_svg("M -0.2 -0.2 L 0.2 -0.2 L 0.2 0.2 L -0.2 0.2 Z", true).unwrap();
    app.world_mut()
        .resource_mut::<EditorState>()
        .edit("test", |scene| {
            add_shape(scene, "front", &square, None).map(|_| ())
        });
    for _ in 0..20 {
        app.update();
        if shapes(&mut app) == 16 {
            break;
        }
    }
    assert_eq!(shapes(&mut app), 16, "the new shape is in the model");

    // Moving a drawing updates the model in place: the same entities, the
    // shape's pose moved.
    let entities = |app: &mut App| {
        let mut q = app.world_mut().query_filtered::<Entity, With<Shape>>();
        let mut all: Vec<Entity> = q.iter(app.world()).collect();
        all.sort();
        all
    };
    let centre = |app: &mut App| {
        let mut q = app.world_mut().query::<(&Name, &ShapePose)>();
        q.iter(app.world())
            .find(|(n, _)| n.as_str() == "shape")
            .map(|(_, p)| p.center)
    };
    for _ in 0..5 {
        app.update();
    }
    let before = (
        entities(&mut app),
        centre(&mut app).expect("the new shape is posed"),
    );
    let moved =
        ContourPath::parse_svg("M 0.3 -0.2 L 0.7 -0.2 L 0.7 0.2 L 0.3 0.2 Z", true).unwrap();
    app.world_mut()
        .resource_mut::<EditorState>()
        .edit("test", |scene| set_contour(scene, "shape", "front", &moved));
    for _ in 0..5 {
        app.update();
    }
    assert_eq!(entities(&mut app), before.0, "no respawn");
    let after = centre(&mut app).unwrap();
    assert!(
        (after.x - before.1.x - 0.5).abs() < 1e-6,
        "{:?} → {after:?}",
        before.1
    );
}

/// Every shape's pose (points) by name.
fn poses(app: &mut App) -> std::collections::BTreeMap<String, Vec<relief::math::DVec2>> {
    let mut q = app.world_mut().query::<(&Name, &ShapePose)>();
    q.iter(app.world())
        .map(|(n, p)| (n.to_string(), p.points.clone()))
        .collect()
}

/// The largest distance a point of shape `name` moved from `before` to `after`.
fn moved(
    before: &std::collections::BTreeMap<String, Vec<relief::math::DVec2>>,
    after: &std::collections::BTreeMap<String, Vec<relief::math::DVec2>>,
    name: &str,
) -> f64 {
    before[name]
        .iter()
        .zip(&after[name])
        .map(|(a, b)| (*a - *b).length())
        .fold(0.0, f64::max)
}

#[test]
fn a_turned_head_moves_its_shapes_and_leaves_the_bodys_keyed_or_not() {
    require_gpu!();
    use relief::editor::part_turns::commands::TurnAngles;
    let turn = TurnAngles {
        pitch: 0.0,
        yaw: 40.0,
        roll: 0.0,
    };
    // With the bundled keys the Head is posed at the playhead; without
    // them it is turned in the scene, written into the model in place.
    for keyed in [true, false] {
        let mut scene = relief::scene::load_scene_file(&bundled_scene("character"))
            .unwrap()
            .def;
        if !keyed {
            scene.timeline.turns = Default::default();
        }
        let mut app = editor_app(EditorState::new(Document::new(scene, None)));
        for _ in 0..200 {
            app.update();
            if poses(&mut app).len() == 12 {
                break;
            }
        }
        for _ in 0..5 {
            app.update();
        }
        let before = poses(&mut app);
        assert!(before.contains_key("Head/head"), "{:?}", before.keys());
        let entities = |app: &mut App| {
            let mut q = app.world_mut().query_filtered::<Entity, With<Shape>>();
            let mut all: Vec<Entity> = q.iter(app.world()).collect();
            all.sort();
            all
        };
        let shapes = entities(&mut app);
        let mut state = app.world_mut().resource_mut::<EditorState>();
        state.select_part(Some("Head"));
        assert!(state.turn_part("Head", turn), "{}", state.message);
        let steps = if keyed { 0 } else { 1 };
        assert_eq!(
            state.document.history_depth(),
            (steps, 0),
            "{}",
            state.message
        );
        for _ in 0..5 {
            app.update();
        }
        let after = poses(&mut app);
        for head in ["Head/head", "Head/hair", "Head/nose", "Head/Eyes/eye_L"] {
            assert!(
                moved(&before, &after, head) > 0.02,
                "keyed {keyed}: {head} moved {}",
                moved(&before, &after, head)
            );
        }
        for body in ["Body/torso", "Body/leg_L", "ArmLeft/arm"] {
            assert_eq!(moved(&before, &after, body), 0.0, "keyed {keyed}: {body}");
        }
        assert_eq!(entities(&mut app), shapes, "keyed {keyed}: no respawn");
        // A pivot given moves the turned head; back to the default, it is back.
        let mut state = app.world_mut().resource_mut::<EditorState>();
        let (default, _) = state.part_pivot("Head").unwrap();
        let given = default + relief::math::DVec3::new(0.0, 0.0, 0.3);
        assert!(state.set_pivot("Head", Some(given)), "{}", state.message);
        for _ in 0..5 {
            app.update();
        }
        let pivoted = poses(&mut app);
        assert!(moved(&after, &pivoted, "Head/head") > 0.02, "keyed {keyed}");
        assert_eq!(moved(&after, &pivoted, "Body/torso"), 0.0);
        let mut state = app.world_mut().resource_mut::<EditorState>();
        assert!(state.set_pivot("Head", None));
        for _ in 0..5 {
            app.update();
        }
        let back = poses(&mut app);
        assert!(
            moved(&after, &back, "Head/head") < 1e-9,
            "keyed {keyed}: the default pivot again ({})",
            moved(&after, &back, "Head/head")
        );
        // Reset puts the head back where it was.
        let mut state = app.world_mut().resource_mut::<EditorState>();
        assert!(state.reset_turn("Head"));
        for _ in 0..5 {
            app.update();
        }
        let reset = poses(&mut app);
        assert!(
            moved(&before, &reset, "Head/head") < 1e-9,
            "keyed {keyed}: {}",
            moved(&before, &reset, "Head/head")
        );
    }
}

#[test]
fn a_shape_the_pen_draws_at_a_variant_shows_in_the_model_there_only() {
    require_gpu!();
    use relief::editor::state::Tool;
    use relief::editor::tool_input::PointerEvent;
    use relief::editor::tools::ToolInput;
    let scene = relief::scene::parse_scene(
        r##"(
    version: 1,
    views: [(name: "front", pitch: 0.0, yaw: 0.0)],
    materials: [(name: "clay", base_color: "#cc8855")],
    shapes: [(
        name: "mouth",
        material: "clay",
        contours: {"front": "M -0.4 -0.05 L 0.4 -0.05 L 0.4 0.05 L -0.4 0.05 Z"},
        variants: [(view: "front", at: {"mouth_open": 1.0},
            contour: "M -0.4 -0.4 L 0.4 -0.4 L 0.4 0.05 L -0.4 0.05 Z")],
    )],
    parameters: [(name: "mouth_open", min: 0.0, max: 1.0, keys: [1.0])],
)"##,
        "face",
    )
    .unwrap()
    .def;
    let mut state = EditorState::new(Document::new(scene, None));
    state.editing_view = Some("front".into());
    let mut app = editor_app(state);
    let teeth = |app: &mut App| {
        let mut q = app.world_mut().query::<(&Name, &ShapePose)>();
        q.iter(app.world())
            .find(|(n, _)| n.as_str() == "shape")
            .map(|(_, p)| p.opacity)
    };
    let mouth_posed = |app: &mut App| {
        let mut q = app.world_mut().query::<(&Name, &ShapePose)>();
        q.iter(app.world()).any(|(n, _)| n.as_str() == "mouth")
    };
    for _ in 0..200 {
        app.update();
        if mouth_posed(&mut app) {
            break;
        }
    }
    let mut state = app.world_mut().resource_mut::<EditorState>();
    let open = relief::scene::ordered_map::OrderedMap(vec![("mouth_open".to_string(), 1.0)]);
    state.set_edit_target(Some(&open));
    state.tool = Tool::Pen;
    for (x, y) in [(-0.3, -0.3), (0.3, -0.3), (0.3, -0.2), (-0.3, -0.3)] {
        let at = relief::math::DVec2::new(x, y);
        state.feed(
            ToolInput::Pointer(PointerEvent::Down { at, shift: false }),
            &[],
            0.02,
        );
        state.feed(ToolInput::Pointer(PointerEvent::Up { at }), &[], 0.02);
    }
    assert_eq!(state.document.scene().shapes.len(), 2, "{}", state.message);
    for _ in 0..20 {
        app.update();
        if teeth(&mut app).is_some_and(|o| o > 0.99) {
            break;
        }
    }
    assert!(
        teeth(&mut app).is_some_and(|o| o > 0.99),
        "{:?}",
        teeth(&mut app)
    );
    // At rest the model hides it; undo takes it away.
    app.world_mut()
        .resource_mut::<EditorState>()
        .set_edit_target(None);
    for _ in 0..5 {
        app.update();
    }
    assert_eq!(teeth(&mut app), Some(0.0));
    assert!(
        app.world_mut()
            .resource_mut::<EditorState>()
            .document
            .undo()
    );
    for _ in 0..10 {
        app.update();
    }
    assert_eq!(teeth(&mut app), None, "undone");
}
