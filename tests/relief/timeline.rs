//! The timeline driving a model, in an app and through `relief render --timeline`.

use super::cli::relief;
use super::{bundled_scene, crate_root};
use bevy::asset::AssetPlugin;
use bevy::prelude::*;
use bevy::time::{TimePlugin, TimeUpdateStrategy};
use relief::ReliefPlugin;
use relief::math::orientation::Orientation;
use relief::math::timeline::{DirectionKey, Interpolation};
use relief::model::{DrawOrder, ModelOrientation, ModelSpace, ReliefScene, SceneLight};
use relief::scene::{LoadedScene, SceneAsset, load_scene_file, parse_scene, scene_to_ron};
use relief::timeline::{Playback, TimelineChannels, sample_timeline};
use relief::view::SceneTime;
use std::time::Duration;

const FPS: f64 = 24.0;

/// The turtle, with a light track added to its turntable and nod.
fn animated_turtle() -> LoadedScene {
    let mut scene = load_scene_file(&bundled_scene("turtle")).unwrap();
    let key = |time, direction| DirectionKey {
        time,
        direction,
        interpolation: Interpolation::Linear,
    };
    scene.def.timeline.light = vec![key(0.0, (1.0, 0.0, 0.0)), key(4.0, (0.0, 0.0, 1.0))];
    let text = scene_to_ron(&scene.def).unwrap();
    parse_scene(&text, "turtle").unwrap()
}

/// An app whose clock moves 1/24 s per update, with the scene spawned and posed.
fn playing_app(scene: LoadedScene) -> (App, Entity) {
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
    .insert_resource(TimeUpdateStrategy::ManualDuration(Duration::from_secs_f64(
        1.0 / FPS,
    )));
    let handle = app
        .world_mut()
        .resource_mut::<Assets<SceneAsset>>()
        .add(SceneAsset { scene });
    let root = app.world_mut().spawn(ReliefScene(handle)).id();
    for _ in 0..200 {
        app.update();
        if app.world().get::<ModelSpace>(root).is_some()
            && app
                .world()
                .get::<DrawOrder>(root)
                .is_some_and(|d| !d.0.is_empty())
        {
            return (app, root);
        }
    }
    panic!("the scene never got posed");
}

/// The orientation and light the keys give at the app's scene time.
fn expected(app: &App, scene: &LoadedScene) -> (f64, Orientation, (f64, f64, f64)) {
    let t = app.world().resource::<SceneTime>().0;
    let sample = sample_timeline(&scene.def.timeline, t);
    let o = Orientation::from_degrees(sample.pitch.unwrap(), sample.yaw.unwrap());
    let l = sample.light.unwrap();
    (t, o, (l.x, l.y, l.z))
}

fn state(app: &App, root: Entity) -> (Orientation, (f64, f64, f64)) {
    let o = app.world().get::<ModelOrientation>(root).unwrap().0;
    let l = app.world().get::<SceneLight>(root).unwrap().0.direction;
    (o, l)
}

#[test]
fn playing_the_timeline_puts_the_model_where_the_keys_say() {
    let scene = animated_turtle();
    let (mut app, root) = playing_app(scene.clone());
    // Not playing: the keys at time 0 hold, and the user may turn the model.
    let (_, o, _) = expected(&app, &scene);
    assert_eq!(state(&app, root).0, o);
    let free = Orientation::from_degrees(10.0, 50.0);
    app.world_mut().get_mut::<ModelOrientation>(root).unwrap().0 = free;
    app.update();
    assert_eq!(
        state(&app, root).0,
        free,
        "a still timeline leaves the user's orientation"
    );

    app.world_mut().resource_mut::<Playback>().playing = true;
    let start = app.world().resource::<SceneTime>().0;
    let k = 30;
    for _ in 0..k {
        app.update();
    }
    let (t, o, light) = expected(&app, &scene);
    assert!(
        (t - start - k as f64 / FPS).abs() < 1e-6,
        "{k} frames at 1/24 s moved the time from {start} to {t}"
    );
    let (got, got_light) = state(&app, root);
    assert!((got.pitch - o.pitch).abs() < 1e-12 && (got.yaw - o.yaw).abs() < 1e-12);
    assert!(
        (got.pitch.to_degrees() - 12.0).abs() > 1.0,
        "the nod is under way"
    );
    let unit = |v: (f64, f64, f64)| Vec3::new(v.0 as f32, v.1 as f32, v.2 as f32).normalize();
    assert!((unit(got_light) - unit(light)).length() < 1e-6);

    // Scrubbing sets the time; the model follows while paused.
    app.world_mut().resource_mut::<Playback>().playing = false;
    app.world_mut().resource_mut::<SceneTime>().0 = 3.0;
    app.update();
    let (_, o, _) = expected(&app, &scene);
    assert_eq!(state(&app, root).0, o);
    assert!(
        (o.pitch.to_degrees() + 15.0).abs() < 1e-9,
        "pitch −15° at 3 s"
    );

    // Playing to the end loops back to the start.
    app.world_mut().resource_mut::<Playback>().playing = true;
    for _ in 0..30 {
        app.update();
    }
    let t = app.world().resource::<SceneTime>().0;
    assert!(t < 1.0, "looped to {t}");
}

#[test]
fn a_root_plays_only_the_channels_it_asks_for() {
    let scene = animated_turtle();
    let (mut app, root) = playing_app(scene.clone());
    // The app turns the model; the timeline keeps only the light.
    let turned = Orientation::from_degrees(5.0, -40.0);
    app.world_mut().entity_mut(root).insert(TimelineChannels {
        light: true,
        ..TimelineChannels::NONE
    });
    app.world_mut().get_mut::<ModelOrientation>(root).unwrap().0 = turned;
    app.world_mut().resource_mut::<SceneTime>().0 = 2.0;
    app.update();
    let (_, keyed, light) = expected(&app, &scene);
    let (got, got_light) = state(&app, root);
    assert_eq!(got, turned, "the app's orientation stays");
    assert_ne!(keyed, turned);
    assert_eq!(got_light, light, "the light plays its keys");
    // Every channel back: the keys pose it again at the next time.
    app.world_mut()
        .entity_mut(root)
        .insert(TimelineChannels::ALL);
    app.world_mut().resource_mut::<SceneTime>().0 = 2.5;
    app.update();
    let (_, keyed, _) = expected(&app, &scene);
    assert_eq!(state(&app, root).0, keyed);
}

fn frame(dir: &std::path::Path, n: u32) -> image::RgbImage {
    image::open(dir.join(format!("frame_{n:04}.png")))
        .unwrap()
        .to_rgb8()
}

#[test]
fn a_frame_rendered_alone_equals_the_same_frame_of_a_range() {
    require_gpu!();
    let dir = super::support::scratch("timeline");
    let (range, alone) = (dir.join("range"), dir.join("alone"));
    let turtle = bundled_scene("turtle");
    let turtle = turtle.to_str().unwrap();
    let run = |out: &std::path::Path, frames: &str| {
        let args = [
            "render",
            turtle,
            "--timeline",
            "--frames",
            frames,
            "--size",
            "96x72",
            "--out",
            out.to_str().unwrap(),
        ];
        let output = relief(&args);
        assert!(
            output.status.success(),
            "relief {args:?}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        String::from_utf8_lossy(&output.stderr).into_owned()
    };
    let progress = run(&range, "20..23");
    // Not a terminal: one plain progress line per frame.
    assert!(progress.contains("4/4 frames"), "{progress}");
    run(&alone, "22");
    assert!(frame(&range, 22) == frame(&alone, 22), "frame 22 differs");
    assert!(!alone.join("frame_0021.png").exists());
    assert!(frame(&range, 20) != frame(&range, 23), "the turtle moves");

    // A range past the end, and --frames without --timeline, are refused.
    let past = relief(&[
        "render",
        turtle,
        "--timeline",
        "--frames",
        "90..96",
        "--out",
        dir.join("past").to_str().unwrap(),
    ]);
    assert_eq!(past.status.code(), Some(2));
    let message = String::from_utf8_lossy(&past.stderr);
    assert!(
        message.contains("the timeline has frames 0..95"),
        "{message}"
    );
    let lone = relief(&["render", turtle, "--frames", "1..2", "--out", "x"]);
    assert_eq!(lone.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_animated_gif_and_apng_hold_the_timelines_frames_and_delays() {
    require_gpu!();
    use image::AnimationDecoder;
    let folder = super::support::scratch("animated");
    let scene = super::bundled_scene("turtle");
    for name in ["turntable.gif", "turntable.apng"] {
        let out = folder.join(name);
        super::render::render(
            &scene,
            &out,
            &["--timeline", "--frames", "0..9", "--size", "64x48"],
        );
        let bytes = std::fs::read(&out).unwrap();
        if name.ends_with(".gif") {
            let decoder =
                image::codecs::gif::GifDecoder::new(std::io::Cursor::new(&bytes)).unwrap();
            let frames = decoder.into_frames().collect_frames().unwrap();
            assert_eq!(frames.len(), 10);
            for f in &frames {
                // 1/24 s in GIF's centiseconds: 4.
                assert_eq!(f.delay().numer_denom_ms(), (40, 1));
                assert_eq!(f.buffer().dimensions(), (64, 48));
            }
        } else {
            let mut reader = png::Decoder::new(std::io::Cursor::new(&bytes))
                .read_info()
                .unwrap();
            let control = reader.info().animation_control.unwrap();
            assert_eq!((control.num_frames, control.num_plays), (10, 0), "looping");
            let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
            let mut count = 0;
            while reader.next_frame(&mut buffer).is_ok() {
                let fc = reader.info().frame_control.unwrap();
                assert_eq!((fc.delay_num, fc.delay_den), (1, 24));
                count += 1;
            }
            assert_eq!(count, 10);
        }
        // The frames' folder is gone.
        let left: Vec<_> = std::fs::read_dir(&folder)
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().ends_with(".frames"))
            .collect();
        assert!(left.is_empty(), "{left:?}");
    }
    // A video without ffmpeg is refused before rendering, saying what to do.
    if std::process::Command::new("ffmpeg")
        .arg("-version")
        .output()
        .is_err()
    {
        let out = folder.join("turntable.mp4");
        let result = super::cli::relief(&[
            "render",
            scene.to_str().unwrap(),
            "--timeline",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(result.status.code(), Some(1));
        let stderr = String::from_utf8_lossy(&result.stderr);
        assert!(
            stderr.contains("needs ffmpeg, which is not installed"),
            "{stderr}"
        );
        assert!(!out.exists());
    }
}

/// The character whose body steps from yaw 0 to 60 at 0.5 s and whose head
/// trails it by a lag of 0.2 s (its own keys gone).
pub(super) fn character_with_a_lagging_head() -> LoadedScene {
    use relief::math::timeline::Key;
    use relief::scene::format::TurnKeysDef;
    let mut scene = load_scene_file(&bundled_scene("character")).unwrap();
    let key = |time, value| Key::new(time, value, Interpolation::Step);
    let timeline = &mut scene.def.timeline;
    timeline.pitch.clear();
    timeline.yaw = vec![key(0.0, 0.0), key(0.5, 60.0)];
    timeline.turns.0 = vec![(
        "Head".into(),
        TurnKeysDef {
            lag: 0.2,
            ..Default::default()
        },
    )];
    let text = scene_to_ron(&scene.def).unwrap();
    parse_scene(&text, "character").unwrap()
}

#[test]
fn a_lagging_head_trails_the_bodys_turn_and_catches_up() {
    use relief::model::PartTurns;
    let (mut app, root) = playing_app(character_with_a_lagging_head());
    let head_yaw = |app: &mut App, t: f64| {
        app.world_mut().resource_mut::<SceneTime>().0 = t;
        app.update();
        let yaw = app.world().get::<ModelOrientation>(root).unwrap().0.yaw;
        let turns = app.world().get::<PartTurns>(root).unwrap();
        let head = turns.parts.iter().position(|p| p == "Head").unwrap();
        let turn = turns
            .turns
            .iter()
            .find(|t| t.part == head)
            .map_or(0.0, |t| t.yaw);
        (yaw.to_degrees(), turn.to_degrees())
    };
    app.world_mut().resource_mut::<Playback>().playing = false;
    let (body, head) = head_yaw(&mut app, 0.3);
    assert!(body.abs() < 1e-9 && head.abs() < 1e-9, "{body} {head}");
    // One lag after the body's jump the head has covered 1 − 2/e of it.
    let (body, head) = head_yaw(&mut app, 0.7);
    assert!((body - 60.0).abs() < 1e-9);
    assert!(
        (head + 60.0 * 2.0 / std::f64::consts::E).abs() < 1e-9,
        "{head}"
    );
    // Scrubbing back gives the same frame: a function of time only.
    head_yaw(&mut app, 2.0);
    let (_, again) = head_yaw(&mut app, 0.7);
    assert_eq!(again, head);
    let (_, settled) = head_yaw(&mut app, 2.9);
    assert!(settled.abs() < 0.01, "{settled}");

    // The scene's own turn (what an editor's edit in place changes) is the
    // lagged head's goal where its keys say nothing: 20° more there trails
    // the body as before, 20 − 60·2/e one lag after its jump.
    use relief::math::part_turn::SceneTurn;
    use relief::model::SceneTurns;
    let head = app
        .world()
        .get::<PartTurns>(root)
        .unwrap()
        .parts
        .iter()
        .position(|p| p == "Head");
    let turned = vec![SceneTurn::new(
        head.unwrap(),
        [0.0, 20f64.to_radians(), 0.0],
        None,
    )];
    app.world_mut().resource_mut::<SceneTime>().0 = 0.7;
    app.update();
    app.world_mut().get_mut::<SceneTurns>(root).unwrap().0 = turned.clone();
    app.update();
    let turn = app.world().get::<PartTurns>(root).unwrap().turns.clone();
    let yaw = turn
        .iter()
        .find(|t| Some(t.part) == head)
        .unwrap()
        .yaw
        .to_degrees();
    assert!(
        (yaw - (20.0 - 60.0 * 2.0 / std::f64::consts::E)).abs() < 1e-9,
        "{yaw}"
    );
    // The same turns written again (a respawn) leave the model alone: a
    // turn of the user's own stays.
    let mine = Orientation::from_degrees(5.0, 33.0);
    app.world_mut().get_mut::<ModelOrientation>(root).unwrap().0 = mine;
    app.world_mut().get_mut::<SceneTurns>(root).unwrap().0 = turned;
    app.update();
    assert_eq!(app.world().get::<ModelOrientation>(root).unwrap().0, mine);
}
