//! [`LivePlugin`] in a bare Bevy app: a [`TrackingSource`] on an instance
//! of the character (whose scene binds the head to its `Head` part), fed
//! by VMC packets over a localhost socket, one packet a frame. The head
//! turns on the body first and the body follows (the look-at spring);
//! bad and oversized packets are counted. Checks count frames.

use crate::support::{bundled_scene, crate_root};
use bevy::asset::AssetPlugin;
use bevy::math::{EulerRot, Quat};
use bevy::prelude::*;
use bevy::time::{TimePlugin, TimeUpdateStrategy};
use relief::ReliefPlugin;
use relief::live::vmc::encode_head;
use relief::live::{LivePlugin, PacketCounts, Protocol, TrackingSource, TrackingStatus};
use relief::model::{ModelOrientation, PartTurns, ReliefScene};
use relief::scene::SceneAsset;
use relief::scene::format::{HeadBindingDef, TrackingDef};
use std::net::UdpSocket;
use std::time::Duration;

fn app_with_tracked_character() -> (App, Entity) {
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
        LivePlugin,
    ))
    .insert_resource(TimeUpdateStrategy::ManualDuration(Duration::from_secs_f64(
        1.0 / 60.0,
    )));
    let mut scene = relief::scene::load_scene_file(&bundled_scene("character")).unwrap();
    scene.def.tracking = Some(TrackingDef {
        head: HeadBindingDef {
            part: Some("Head".into()),
            ..Default::default()
        },
        ..Default::default()
    });
    let handle = app
        .world_mut()
        .resource_mut::<Assets<SceneAsset>>()
        .add(SceneAsset { scene });
    let source = TrackingSource::listen(&[(([127, 0, 0, 1], 0).into(), Protocol::Vmc)]).unwrap();
    let root = app.world_mut().spawn((ReliefScene(handle), source)).id();
    for _ in 0..200 {
        app.update();
        if app.world().get::<PartTurns>(root).is_some() {
            return (app, root);
        }
    }
    panic!("the character never got its part turns");
}

fn counts(app: &App, root: Entity) -> PacketCounts {
    app.world().get::<TrackingSource>(root).unwrap().counts()
}

/// Sends `packet` and waits (at most 2 s) until the receiver has counted it.
fn deliver(app: &App, root: Entity, socket: &UdpSocket, packet: &[u8]) -> PacketCounts {
    let before = counts(app, root).packets;
    let to = app.world().get::<TrackingSource>(root).unwrap().addresses()[0];
    socket.send_to(packet, to).unwrap();
    for _ in 0..2000 {
        let now = counts(app, root);
        if now.packets > before {
            return now;
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    panic!("the packet never arrived");
}

/// The body's yaw and the `Head` part's yaw on it, degrees.
fn yaws(app: &App, root: Entity) -> (f64, f64) {
    let body = app.world().get::<ModelOrientation>(root).unwrap().0.yaw;
    let turns = app.world().get::<PartTurns>(root).unwrap();
    let head = turns.parts.iter().position(|p| p == "Head").unwrap();
    let part = turns
        .turns
        .iter()
        .find(|t| t.part == head)
        .map_or(0.0, |t| t.yaw);
    (body.to_degrees(), part.to_degrees())
}

#[test]
fn a_tracked_instance_turns_its_head_first_and_its_body_follows_and_bad_packets_are_counted() {
    let (mut app, root) = app_with_tracked_character();
    let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
    let q = Quat::from_euler(EulerRot::YXZ, 60f32.to_radians(), 0.0, 0.0);
    let packet = encode_head([q.x, q.y, q.z, q.w]);
    let mut trace = Vec::new();
    for _ in 0..240 {
        deliver(&app, root, &socket, &packet);
        app.update();
        trace.push(yaws(&app, root));
    }
    let source = app.world().get::<TrackingSource>(root).unwrap();
    assert_eq!(
        source.pose.as_ref().map(|p| p.status),
        Some(TrackingStatus::Tracking)
    );
    // A fifth of a second in: the head has turned on the body further than
    // the body has turned.
    let (body, part) = trace[12];
    eprintln!(
        "live app: frame 12 body {body:.1}°, head on it {part:.1}°; frame 239 {:?}",
        trace[239]
    );
    assert!(part > 10.0 && part > body, "frame 12: {body}, {part}");
    // Then the body catches up: it faces the tracked 60°, the head straight on it.
    let (body, part) = trace[239];
    assert!((body - 60.0).abs() < 1.0, "body {body}");
    assert!(part.abs() < 1.0, "head {part}");
    // The head's world yaw never overshoots much past the goal.
    assert!(trace.iter().all(|(b, p)| b + p < 63.0), "{trace:?}");
    // Hostile packets, each on a quiet socket: counted, nothing moves.
    let c = deliver(&app, root, &socket, b"garbage");
    assert_eq!(c.malformed, 1, "{c:?}");
    let c = deliver(&app, root, &socket, &vec![0u8; 60_000]);
    assert_eq!(c.oversized, 1, "a 60 KB datagram: {c:?}");
    app.update();
    let (body, _) = yaws(&app, root);
    assert!((body - 60.0).abs() < 1.0);
}

#[test]
fn live_headless_on_a_part_records_the_head_turn_and_the_body_following() {
    use crate::live::{Log, head, start, wait};
    use relief::math::timeline::{sample_track, sample_yaw};
    let dir = crate::support::scratch("live_part");
    let text = std::fs::read_to_string(bundled_scene("character")).unwrap();
    let scene = dir.join("tracked.scene.ron");
    // The character with its head bound to the `Head` part.
    let text = text.replacen(
        "    parts: [",
        "    tracking: (head: (part: \"Head\")),\n    parts: [",
        1,
    );
    std::fs::write(&scene, text).unwrap();
    let (log, take) = (dir.join("take.csv"), dir.join("take.scene.ron"));
    let args = [
        scene.to_str().unwrap(),
        "--headless",
        "--vmc",
        "127.0.0.1:0",
        "--frames",
        "240",
        "--log",
        log.to_str().unwrap(),
        "--record",
        take.to_str().unwrap(),
    ];
    let (child, address) = start(&args);
    let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
    // 0.25 s facing front, then the head at 60° (a step) for the rest.
    for n in 0..240 {
        let yaw = if n < 15 { 0.0 } else { 60.0 };
        let _ = socket.send_to(&head(yaw, 0.0), address);
        std::thread::sleep(Duration::from_secs_f64(1.0 / 60.0));
    }
    wait(child);
    let log = Log::read(&log);
    let first = (0..240).find(|&r| log.num(r, "raw_yaw") > 59.0).unwrap();
    // A fifth of a second after the step the head has turned on the body
    // further than the body has; then the body catches up.
    let r = first + 12;
    let (part, body) = (log.num(r, "yaw"), log.num(r, "body_yaw"));
    assert!(
        part > 10.0 && part > body,
        "frame {r}: head {part}, body {body}"
    );
    let last = (0..240)
        .rev()
        .find(|&r| log.text(r, "status") == "tracking")
        .unwrap();
    assert!(last > first + 150, "tracked until frame {last}");
    let (part, body) = (log.num(last, "yaw"), log.num(last, "body_yaw"));
    assert!(
        (body - 60.0).abs() < 1.0 && part.abs() < 1.0,
        "frame {last}: head {part}, body {body}"
    );
    // The take keys both: the part's turn and the body's yaw.
    let recorded = relief::scene::load_scene_file(&take).unwrap().def;
    let tl = &recorded.timeline;
    let turn = tl.turns.get("Head").expect("the Head part's keys");
    for r in 0..240 {
        let t = r as f64 / 60.0;
        let body = sample_yaw(&tl.yaw, t).unwrap();
        assert!(
            (body - log.num(r, "body_yaw")).abs() <= 0.1 + 1e-3,
            "frame {r}"
        );
        let part = sample_track(&turn.yaw, t).unwrap();
        assert!((part - log.num(r, "yaw")).abs() <= 0.1 + 1e-3, "frame {r}");
    }
}
