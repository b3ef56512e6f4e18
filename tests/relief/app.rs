//! The model systems in a headless Bevy app, loading through the AssetServer.

use bevy::asset::AssetPlugin;
use bevy::prelude::*;
use relief::ReliefPlugin;
use relief::math::orientation::Orientation;
use relief::model::ReliefScene;
use relief::model::{
    DrawOrder, KeyView, ModelOrientation, ModelSpace, SampledContours, ShadingMaterial, Shape,
    ShapeContour, ShapePose,
};
use relief::scene::SceneAsset;

/// Frames to wait for a load before giving up.
const MAX_FRAMES: usize = 2000;

fn headless_app() -> App {
    let mut app = App::new();
    app.add_plugins((
        TaskPoolPlugin::default(),
        AssetPlugin {
            file_path: concat!(env!("CARGO_MANIFEST_DIR"), "/assets").to_string(),
            watch_for_changes_override: Some(false),
            ..Default::default()
        },
        ReliefPlugin,
    ));
    app
}

fn spawn_scene(app: &mut App, path: &str) -> Entity {
    let handle = app
        .world()
        .resource::<AssetServer>()
        .load::<SceneAsset>(path.to_string());
    app.world_mut().spawn(ReliefScene(handle)).id()
}

/// Updates until the root has a posed model.
fn run_until_posed(app: &mut App, root: Entity) {
    for _ in 0..MAX_FRAMES {
        app.update();
        let world = app.world();
        if world.get::<ModelSpace>(root).is_some()
            && !world.get::<DrawOrder>(root).unwrap().0.is_empty()
        {
            return;
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    panic!("the scene never got posed");
}

fn count<C: Component>(app: &mut App) -> usize {
    app.world_mut().query::<&C>().iter(app.world()).count()
}

/// The shape entity called `name`.
fn shape_named(app: &mut App, name: &str) -> Entity {
    let mut query = app.world_mut().query::<(Entity, &Name, &Shape)>();
    query
        .iter(app.world())
        .find(|(_, n, _)| n.as_str() == name)
        .map(|(e, _, _)| e)
        .unwrap()
}

fn names_in_draw_order(app: &App, root: Entity) -> Vec<String> {
    let order = &app.world().get::<DrawOrder>(root).unwrap().0;
    order
        .iter()
        .map(|e| app.world().get::<Name>(*e).unwrap().as_str().to_string())
        .collect()
}

#[test]
fn the_turtle_loads_spawns_and_poses() {
    let mut app = headless_app();
    let root = spawn_scene(&mut app, "scenes/turtle.scene.ron");
    run_until_posed(&mut app, root);
    assert_eq!(count::<KeyView>(&mut app), 3);
    assert_eq!(count::<ShadingMaterial>(&mut app), 5);
    assert_eq!(count::<Shape>(&mut app), 15);
    assert_eq!(count::<ShapeContour>(&mut app), 38);
    assert_eq!(count::<ShapePose>(&mut app), 15);

    let front = names_in_draw_order(&app, root);
    let rank = |list: &[String], name: &str| {
        list.iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("{name}: {list:?}"))
    };
    assert!(rank(&front, "shell") < rank(&front, "head"));
    assert!(rank(&front, "head") < rank(&front, "eye_left"));
    assert!(!front.contains(&"tail".to_string()));

    // Turning the model re-poses it: from behind, the head is under the shell.
    app.world_mut().get_mut::<ModelOrientation>(root).unwrap().0 =
        Orientation::from_degrees(0.0, 180.0);
    app.update();
    let back = names_in_draw_order(&app, root);
    assert!(rank(&back, "head") < rank(&back, "shell"), "{back:?}");
    assert!(back.contains(&"tail".to_string()));
}

#[test]
fn a_modified_scene_respawns_without_leaking_entities() {
    let mut app = headless_app();
    let root = spawn_scene(&mut app, "scenes/chair.scene.ron");
    run_until_posed(&mut app, root);
    let entities_before = app.world().entities().count_spawned();
    let handle = app.world().get::<ReliefScene>(root).unwrap().0.clone();

    // Edit the asset in place (as a hot reload would): drop one shape.
    {
        let mut assets = app.world_mut().resource_mut::<Assets<SceneAsset>>();
        let mut asset = assets.get_mut(&handle).unwrap();
        asset.scene.def.shapes.pop();
        asset.scene.parsed.shapes.pop();
    }
    for _ in 0..3 {
        app.update();
    }
    assert_eq!(count::<Shape>(&mut app), 7);
    let removed = 1 + 3; // the armrest and its three contours
    assert_eq!(
        app.world().entities().count_spawned(),
        entities_before - removed
    );
    assert_eq!(app.world().get::<ModelSpace>(root).unwrap().shapes.len(), 7);
}

#[test]
fn editing_a_contour_resamples_and_reposes_only_that_shape() {
    use relief::math::contour_path::ContourPath;
    let mut app = headless_app();
    let root = spawn_scene(&mut app, "scenes/chair.scene.ron");
    run_until_posed(&mut app, root);
    let seat = shape_named(&mut app, "seat");
    let backrest = shape_named(&mut app, "backrest");
    let before = app.world().get::<ShapePose>(seat).unwrap().clone();
    let backrest_before = app.world().get::<ShapePose>(backrest).unwrap().clone();
    let sampled_at = |app: &App, e: Entity| {
        app.world()
            .entity(e)
            .get_ref::<SampledContours>()
            .unwrap()
            .last_changed()
    };
    let (seat_sampled, backrest_sampled) = (sampled_at(&app, seat), sampled_at(&app, backrest));

    // Move the seat's front-view contour up by 0.2, as an editor would.
    let contour = {
        let mut query = app.world_mut().query::<(Entity, &ShapeContour, &ChildOf)>();
        query
            .iter(app.world())
            .find(|(_, c, parent)| parent.parent() == seat && c.view == 0)
            .map(|(e, _, _)| e)
            .unwrap()
    };
    let moved =
        ContourPath::parse_svg("M -0.52 0.2 L 0.52 0.2 L 0.52 0.3 L -0.52 0.3 Z", true).unwrap();
    app.world_mut()
        .get_mut::<ShapeContour>(contour)
        .unwrap()
        .path = moved;
    app.update();

    let after = app.world().get::<ShapePose>(seat).unwrap();
    assert!(
        (after.center.y - before.center.y - 0.2).abs() < 1e-9,
        "{} → {}",
        before.center.y,
        after.center.y
    );
    // Only the seat was sampled again; the other shapes pose exactly as before.
    assert_ne!(sampled_at(&app, seat), seat_sampled);
    assert_eq!(sampled_at(&app, backrest), backrest_sampled);
    assert_eq!(
        app.world().get::<ShapePose>(backrest).unwrap(),
        &backrest_before
    );
}

#[test]
fn changing_a_shapes_sample_count_resamples_it() {
    let mut app = headless_app();
    let root = spawn_scene(&mut app, "scenes/chair.scene.ron");
    run_until_posed(&mut app, root);
    let seat = {
        let mut query = app.world_mut().query::<(Entity, &Name, &Shape)>();
        query
            .iter(app.world())
            .find(|(_, n, _)| n.as_str() == "seat")
            .map(|(e, _, _)| e)
            .unwrap()
    };
    assert_eq!(
        app.world().get::<ShapePose>(seat).unwrap().points.len(),
        400
    );
    app.world_mut().get_mut::<Shape>(seat).unwrap().samples = 64;
    app.update();
    assert_eq!(app.world().get::<ShapePose>(seat).unwrap().points.len(), 64);
}

#[test]
fn a_parameter_poses_again_only_the_shapes_it_moves_and_the_timeline_keys_it() {
    use relief::model::{ModelParameters, SceneTimeline};
    let mut app = headless_app();
    let root = spawn_scene(&mut app, "scenes/expressions.scene.ron");
    run_until_posed(&mut app, root);
    // The scene's own keys would drive the parameters; start from none.
    app.world_mut()
        .get_mut::<SceneTimeline>(root)
        .unwrap()
        .0
        .parameters
        .0
        .clear();
    app.update();
    let mouth = shape_named(&mut app, "Mouth/mouth");
    let lid = shape_named(&mut app, "Eyes/Left/lid");
    let posed_at = |app: &App, e: Entity| {
        app.world()
            .entity(e)
            .get_ref::<ShapePose>()
            .unwrap()
            .last_changed()
    };
    let (mouth_before, lid_before) = (posed_at(&app, mouth), posed_at(&app, lid));
    let mouth_points = app.world().get::<ShapePose>(mouth).unwrap().points.clone();
    let parameters = app.world().get::<ModelParameters>(root).unwrap().clone();
    assert_eq!(parameters.names, ["mouth_open", "blink", "smile", "mouth"]);
    app.world_mut()
        .get_mut::<ModelParameters>(root)
        .unwrap()
        .set("mouth_open", 1.0)
        .unwrap();
    app.update();
    // The mouth moved and was written again; the lid, which mouth_open
    // does not move, was not touched.
    assert_ne!(posed_at(&app, mouth), mouth_before);
    assert_eq!(posed_at(&app, lid), lid_before);
    assert_ne!(
        app.world().get::<ShapePose>(mouth).unwrap().points,
        mouth_points
    );
    // A blink key on the timeline drives it.
    let key = relief::math::timeline::Key::new(0.0, 1.0, Default::default());
    app.world_mut()
        .get_mut::<SceneTimeline>(root)
        .unwrap()
        .0
        .parameters
        .0
        .push(("blink".into(), vec![key]));
    app.update();
    assert_eq!(
        app.world()
            .get::<ModelParameters>(root)
            .unwrap()
            .get("blink"),
        Some(1.0)
    );
    app.update();
    assert_ne!(posed_at(&app, lid), lid_before);
}

#[test]
fn turning_a_part_from_the_app_moves_its_shapes_only() {
    use relief::model::PartTurns;
    let mut app = headless_app();
    let root = spawn_scene(&mut app, "scenes/character.scene.ron");
    run_until_posed(&mut app, root);
    let (head, torso) = (
        shape_named(&mut app, "Head/head"),
        shape_named(&mut app, "Body/torso"),
    );
    let before = |app: &App, e: Entity| app.world().get::<ShapePose>(e).unwrap().points.clone();
    let (head_before, torso_before) = (before(&app, head), before(&app, torso));
    let mut turns = app.world_mut().get_mut::<PartTurns>(root).unwrap();
    assert!(
        turns
            .set("Tail", 0.0, 30.0, 0.0)
            .unwrap_err()
            .contains("unknown part \"Tail\"")
    );
    turns.set("Head", 0.0, 40.0, 0.0).unwrap();
    app.update();
    assert_ne!(before(&app, head), head_before, "the head turned");
    assert_eq!(before(&app, torso), torso_before, "the body stayed");
}
