//! Secondary motion through the whole app: the ponytail character
//! (`assets/scenes/ponytail.scene.ron`: body, arms, a head with eyes and a
//! ponytail drawn as their own nested parts) rolls its head and turns in
//! its first second, then stops; a pendulum hung from the ponytail's pivot
//! turns it. The swing goes on and decays, is the same at 24, 30 and 60
//! frames a second, does not depend on which frames were asked before,
//! and a render of frames A..B equals those frames of the whole render.

use super::cli::relief_ok;
use super::{bundled_scene, crate_root};
use bevy::asset::AssetPlugin;
use bevy::prelude::*;
use relief::ReliefPlugin;
use relief::math::rng::Rng;
use relief::model::{DrawOrder, ModelSpace, PartTurns, PhysicsRig, ReliefScene};
use relief::scene::format::{PhysicsKind, PhysicsMap};
use relief::scene::{LoadedScene, SceneAsset, load_scene_file, parse_scene, scene_to_ron};
use relief::timeline::physics::{PhysicsRun, RunInputs};
use relief::view::SceneTime;

/// The ponytail's turns at equal times must agree this closely (degrees):
/// a frame's output is a function of its time alone, so only the rounding
/// of the times n / fps may differ.
const FPS_TOLERANCE: f64 = 1e-9;

fn ponytail() -> LoadedScene {
    load_scene_file(&bundled_scene("ponytail")).unwrap()
}

/// An app with `scene` spawned and posed, its clock left to the test.
fn app_with(scene: LoadedScene) -> (App, Entity) {
    let mut app = App::new();
    app.add_plugins((
        TaskPoolPlugin::default(),
        AssetPlugin {
            file_path: crate_root().join("assets").to_string_lossy().into_owned(),
            watch_for_changes_override: Some(false),
            ..Default::default()
        },
        ReliefPlugin,
    ));
    let handle = app
        .world_mut()
        .resource_mut::<Assets<SceneAsset>>()
        .add(SceneAsset { scene });
    let root = app.world_mut().spawn(ReliefScene(handle)).id();
    for _ in 0..200 {
        app.update();
        let posed = app
            .world()
            .get::<DrawOrder>(root)
            .is_some_and(|d| !d.0.is_empty());
        if app.world().get::<ModelSpace>(root).is_some()
            && app.world().get::<PhysicsRig>(root).is_some()
            && posed
        {
            return (app, root);
        }
    }
    panic!("the scene never got posed");
}

/// The ponytail's roll, degrees, at scene time `t`.
fn roll_at(app: &mut App, root: Entity, t: f64) -> f64 {
    app.world_mut().resource_mut::<SceneTime>().0 = t;
    app.update();
    let turns = app.world().get::<PartTurns>(root).unwrap();
    let part = turns
        .parts
        .iter()
        .position(|p| p == "Head/Ponytail")
        .unwrap();
    turns
        .turns
        .iter()
        .rev()
        .find(|t| t.part == part)
        .map_or(0.0, |t| t.roll.to_degrees())
}

/// The ponytail's roll at every frame of 4 s at `fps`.
fn rolls(fps: u32) -> Vec<f64> {
    let (mut app, root) = app_with(ponytail());
    (0..4 * fps)
        .map(|n| roll_at(&mut app, root, f64::from(n) / f64::from(fps)))
        .collect()
}

/// The largest |value| over the frames at times in [from, to).
fn amplitude(values: &[f64], fps: u32, (from, to): (f64, f64)) -> f64 {
    values
        .iter()
        .enumerate()
        .filter(|(n, _)| (from..to).contains(&(*n as f64 / f64::from(fps))))
        .fold(0.0f64, |m, (_, v)| m.max(v.abs()))
}

#[test]
fn the_ponytail_swings_on_after_the_head_stops_and_decays_the_same_at_24_30_and_60_fps() {
    let at = [(24, rolls(24)), (30, rolls(30)), (60, rolls(60))];
    let (fps, sixty) = (60, &at[2].1);
    // The head rolls and the body turns in the first second only.
    let early = amplitude(sixty, fps, (1.0, 2.0));
    let late = amplitude(sixty, fps, (3.0, 4.0));
    eprintln!("ponytail roll: largest in 1–2 s {early:.2}°, in 3–4 s {late:.2}°");
    assert!(early > 3.0, "it swings after the head stopped: {early}°");
    assert!(
        late < 0.8 * early,
        "and the swing decays: {late}° after {early}°"
    );
    // Two seconds on, the swing has the closed form's share left,
    // e^(−2ζω) with ω = √(g/L), within 10 %.
    let omega = (9.81f64 / 0.45).sqrt();
    let share = (-2.0 * 0.12 * omega).exp();
    eprintln!("decay over 2 s: {:.3}, e^(−2ζω) = {share:.3}", late / early);
    assert!(
        (late / early - share).abs() < 0.1 * share,
        "{} vs {share}",
        late / early
    );
    // Every sixth of a second is a frame of all three rates.
    let mut worst: f64 = 0.0;
    for k in 0..24 {
        let value = |(fps, values): &(u32, Vec<f64>)| values[(k * fps / 6) as usize];
        let reference = value(&at[2]);
        for run in &at[..2] {
            worst = worst.max((value(run) - reference).abs());
        }
    }
    eprintln!("24/30 vs 60 fps at the shared times: worst {worst:.2e}°");
    assert!(worst <= FPS_TOLERANCE, "{worst}°");
}

#[test]
fn a_frame_asked_alone_or_after_later_ones_equals_the_frame_of_a_run_in_order() {
    let in_order = rolls(24);
    let (mut app, root) = app_with(ponytail());
    // Straight to frame 70, then back to 30 (a checkpoint), then 71.
    for n in [70usize, 30, 71, 5, 95] {
        let alone = roll_at(&mut app, root, n as f64 / 24.0);
        assert_eq!(alone, in_order[n], "frame {n}");
    }
}

#[test]
fn a_render_of_frames_a_to_b_equals_those_frames_of_the_whole_render() {
    require_gpu!();
    let dir = super::support::temp_folder("physics_split");
    let (whole, split) = (dir.join("whole"), dir.join("split"));
    let scene = "assets/scenes/ponytail.scene.ron";
    let size = ["--size", "64x64"];
    let whole_out = whole.to_str().unwrap();
    relief_ok(
        &[
            &["render", scene, "--timeline", "--frames", "0..47"][..],
            &size,
            &["--out", whole_out],
        ]
        .concat(),
    );
    let split_out = split.to_str().unwrap();
    relief_ok(
        &[
            &["render", scene, "--timeline", "--frames", "30..41"][..],
            &size,
            &["--out", split_out],
        ]
        .concat(),
    );
    let frame = |dir: &std::path::Path, n: u32| dir.join(format!("frame_{n:04}.png"));
    let mut moved = false;
    for n in 30..=41 {
        let (a, b) = (
            std::fs::read(frame(&whole, n)).unwrap(),
            std::fs::read(frame(&split, n)).unwrap(),
        );
        assert!(
            a == b,
            "frame {n} of the split render differs from the whole render's"
        );
        moved |= std::fs::read(frame(&whole, n - 1)).unwrap() != a;
    }
    assert!(moved, "the frames compared show motion");
}

#[test]
fn random_drivers_and_inputs_never_give_a_non_finite_turn() {
    let (app, root) = app_with(ponytail());
    let rig = app.world().get::<PhysicsRig>(root).unwrap().clone();
    let turns = app.world().get::<PartTurns>(root).unwrap();
    let loaded = ponytail();
    let drivers =
        relief::scene::physics::resolve_physics(&loaded.def, &loaded.parsed.paint).unwrap();
    let base = RunInputs {
        timeline: loaded.def.timeline.clone(),
        drivers,
        rig,
        model: [0.0; 3],
        declared: Vec::new(),
        parents: loaded.parsed.paint.part_parents.clone(),
        parts: turns.parts.clone(),
        parameters: Vec::new(),
        bindings: Vec::new(),
        range: None,
    };
    let mut rng = Rng::new(4040);
    for case in 0..60 {
        let mut inputs = base.clone();
        let mut r = |scale: f64| scale * (2.0 * rng.unit() - 1.0);
        let huge = [1.0, 1e3, 1e9, 1e200][case % 4];
        for key in inputs.timeline.yaw.iter_mut() {
            key.value = r(huge);
        }
        let driver = &mut inputs.drivers[0];
        driver.params.length = 1e-6 + r(3.0).abs();
        driver.params.gravity = r(100.0).abs();
        driver.params.angle_damping = r(2.0).abs();
        driver.params.frequency = 0.1 + r(10.0).abs();
        driver.params.kind = if case.is_multiple_of(2) {
            relief::math::physics::DriverKind::Pendulum
        } else {
            relief::math::physics::DriverKind::SpringPendulum
        };
        driver.params.rest_angle = r(4.0);
        driver.wind = relief::math::DVec2::new(r(huge), r(huge));
        let mut run = PhysicsRun::new(inputs);
        for n in 0..40 {
            let (outputs, _) = run.outputs_at(n as f64 * 0.05 + r(0.01).abs());
            assert!(
                outputs.iter().all(|o| o.is_finite()),
                "case {case}: {outputs:?}"
            );
        }
    }
}

#[test]
fn the_ponytail_scene_round_trips_through_its_file_form() {
    let loaded = ponytail();
    let text = scene_to_ron(&loaded.def).unwrap();
    let again = parse_scene(&text, "ponytail").unwrap();
    assert_eq!(again.def.physics, loaded.def.physics);
    assert_eq!(loaded.def.physics.len(), 1);
}

/// An app whose clock moves 1/`fps` s per update, with the ponytail
/// character spawned as a game's instance: the timeline plays none of its
/// channels, a [`LookAt`] turns it.
fn game_instance(fps: f64) -> (App, Entity) {
    use bevy::time::{TimePlugin, TimeUpdateStrategy};
    use relief::model::LookAt;
    use relief::timeline::TimelineChannels;
    let mut app = App::new();
    app.add_plugins((
        TaskPoolPlugin::default(),
        TimePlugin,
        AssetPlugin {
            file_path: crate_root().join("assets").to_string_lossy().into_owned(),
            watch_for_changes_override: Some(false),
            ..Default::default()
        },
        ReliefPlugin,
    ))
    .insert_resource(TimeUpdateStrategy::ManualDuration(
        std::time::Duration::from_secs_f64(1.0 / fps),
    ));
    let handle = app
        .world_mut()
        .resource_mut::<Assets<SceneAsset>>()
        .add(SceneAsset { scene: ponytail() });
    let root = app
        .world_mut()
        .spawn((
            ReliefScene(handle),
            TimelineChannels::NONE,
            LookAt::new("Head"),
        ))
        .id();
    for _ in 0..200 {
        app.update();
        if app
            .world()
            .get::<relief::model::LivePhysics>(root)
            .is_some()
            && app.world().get::<PhysicsRig>(root).is_some()
        {
            return (app, root);
        }
    }
    panic!("the instance never got its live physics");
}

/// The ponytail's roll after one more update.
fn live_roll(app: &mut App, root: Entity) -> f64 {
    app.update();
    let turns = app.world().get::<PartTurns>(root).unwrap();
    let part = turns
        .parts
        .iter()
        .position(|p| p == "Head/Ponytail")
        .unwrap();
    turns
        .turns
        .iter()
        .rev()
        .find(|t| t.part == part)
        .map_or(0.0, |t| t.roll.to_degrees())
}

#[test]
fn a_game_instances_ponytail_swings_live_as_it_turns_to_look_and_as_it_moves() {
    use relief::math::DVec2;
    use relief::model::{InstanceTranslation, LookAt};
    let (mut app, root) = game_instance(60.0);
    let still: Vec<f64> = (0..60).map(|_| live_roll(&mut app, root)).collect();
    assert!(
        still.iter().all(|r| r.abs() < 1e-6),
        "at rest while nothing moves"
    );
    // It turns to look at something on its right: the ponytail swings.
    app.world_mut().get_mut::<LookAt>(root).unwrap().goal = (0.0, -60.0);
    let turning: Vec<f64> = (0..120).map(|_| live_roll(&mut app, root)).collect();
    let swing = turning.iter().fold(0.0f64, |m, r| m.max(r.abs()));
    eprintln!("live: the ponytail swings {swing:.2}° as the character turns");
    assert!(swing > 2.0, "{swing}");
    // Held there, it settles (ζ = 0.12: e^(−ζω·10 s) ≈ 4·10⁻³ of the swing).
    let settled = (0..600).map(|_| live_roll(&mut app, root)).last().unwrap();
    assert!(settled.abs() < 0.05 * swing, "{settled}° after {swing}°");
    // Walking: the instance slides right 0.5 units in a quarter second and stops.
    let mut moved = Vec::new();
    for n in 1..=120 {
        let x = 0.5 * (f64::from(n) / 15.0).min(1.0);
        app.world_mut()
            .entity_mut(root)
            .insert(InstanceTranslation(DVec2::new(x, 0.0)));
        moved.push(live_roll(&mut app, root));
    }
    let walk = moved.iter().fold(0.0f64, |m, r| m.max((r - settled).abs()));
    eprintln!("live: the ponytail swings {walk:.2}° as the instance walks and stops");
    assert!(walk > 2.0, "{walk}");
}

/// The ponytail scene with a second driver: a spring pendulum hung from
/// the hair's anchor, pushed by a gust keyed at 2–3 s, writing the
/// parameter `hair_sway` (−1 to 1) by the bob's x, 4 per model unit.
fn with_swaying_hair() -> LoadedScene {
    use relief::math::timeline::{Interpolation, Key};
    use relief::scene::format::{ParameterDef, PhysicsDef, PhysicsInputDef, PhysicsOutputDef};
    use relief::scene::ordered_map::OrderedMap;
    let mut loaded = ponytail();
    loaded.def.parameters.push(ParameterDef {
        name: "hair_sway".into(),
        min: -1.0,
        max: 1.0,
        rest: 0.0,
        keys: Vec::new(),
        names: OrderedMap::default(),
    });
    let mut hair = PhysicsDef::new(
        "hair",
        PhysicsInputDef::Anchor("Head/hair".into()),
        PhysicsOutputDef::Parameter("hair_sway".into()),
        0.3,
    );
    hair.kind = PhysicsKind::SpringPendulum;
    hair.map = PhysicsMap::X;
    hair.scale = 4.0;
    let key = |time, value| Key::new(time, value, Interpolation::Smooth);
    hair.wind_x = vec![key(2.0, 0.0), key(2.5, 30.0), key(3.0, 0.0)];
    loaded.def.physics.push(hair);
    parse_scene(&scene_to_ron(&loaded.def).unwrap(), "ponytail").unwrap()
}

#[test]
fn a_driver_writes_its_parameter_within_its_range_and_a_keyed_gust_pushes_it() {
    let sway = |fps: u32| -> Vec<f64> {
        let (mut app, root) = app_with(with_swaying_hair());
        (0..4 * fps)
            .map(|n| {
                app.world_mut().resource_mut::<SceneTime>().0 = f64::from(n) / f64::from(fps);
                app.update();
                let parameters = app
                    .world()
                    .get::<relief::model::ModelParameters>(root)
                    .unwrap();
                parameters.get("hair_sway").unwrap()
            })
            .collect()
    };
    let (slow, fast) = (sway(24), sway(60));
    assert!(
        fast.iter().all(|v| (-1.0..=1.0).contains(v)),
        "clamped to its range"
    );
    // Still before the head moves, swaying with the head's roll, settling
    // by 2 s, pushed right by the gust.
    assert_eq!(fast[0], 0.0);
    let before_gust = fast[100..120].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let in_gust = fast[140..180].iter().fold(f64::MIN, |m, v| m.max(*v));
    eprintln!("hair_sway: largest 1.67–2 s {before_gust:.3}, in the gust {in_gust:.3}");
    assert!(in_gust > before_gust + 0.1, "{in_gust} after {before_gust}");
    for k in 0..24usize {
        assert!(
            (slow[k * 4] - fast[k * 10]).abs() <= FPS_TOLERANCE,
            "at {k}/6 s"
        );
    }
}
