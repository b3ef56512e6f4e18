//! `relief live --headless` fed generated packet streams over UDP on
//! localhost: a head turn 0 → 70° with blinks and talking, then tracking
//! lost (VMC); a nod with blinks (OpenSeeFace); a flood of good and bad
//! packets. Checks count frames, never milliseconds.

use crate::support::{bundled_scene, scratch};
use bevy::math::{EulerRot, Quat};
use relief::live::openseeface::FaceRecord;
use relief::live::vmc::{encode_blends, encode_head};
use relief::math::orientation::Orientation;
use relief::math::timeline::{sample_track, sample_yaw};
use relief::model::Model;
use relief::scene::load_scene_file;
use std::io::{BufRead, BufReader};
use std::net::UdpSocket;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::Duration;

/// Degrees the posed yaw may differ from a held input, once settled.
const SETTLED_DEGREES: f64 = 0.5;
/// Degrees it may trail a 70°/s turn (the filter's lag, about 2°).
const RAMP_DEGREES: f64 = 5.0;

/// Starts `relief live` on `args`; returns it and the address it listens on.
pub(crate) fn start(args: &[&str]) -> (Child, std::net::SocketAddr) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_relief"))
        .arg("live")
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let stdout = child.stdout.take().unwrap();
    let mut lines = BufReader::new(stdout).lines();
    let line = lines.next().unwrap().unwrap();
    let address = line
        .rsplit(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap_or_else(|_| panic!("{line}"));
    // Keep reading the rest so the child never blocks on a full pipe.
    std::thread::spawn(move || lines.for_each(|l| println!("{}", l.unwrap_or_default())));
    (child, address)
}

pub(crate) fn wait(child: Child) {
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The log's rows as (column name → value) lookups.
pub(crate) struct Log {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Log {
    pub(crate) fn read(path: &Path) -> Self {
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines = text.lines();
        let header = lines.next().unwrap().split(',').map(String::from).collect();
        let rows = lines
            .map(|l| l.split(',').map(String::from).collect())
            .collect();
        Self { header, rows }
    }
    fn col(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("{name}"))
    }
    pub(crate) fn num(&self, row: usize, name: &str) -> f64 {
        self.rows[row][self.col(name)].parse().unwrap_or(f64::NAN)
    }
    pub(crate) fn text(&self, row: usize, name: &str) -> &str {
        &self.rows[row][self.col(name)]
    }
}

pub(crate) fn head(yaw: f32, pitch: f32) -> Vec<u8> {
    let q = Quat::from_euler(EulerRot::YXZ, yaw.to_radians(), pitch.to_radians(), 0.0);
    encode_head([q.x, q.y, q.z, q.w])
}

/// The VMC stream, 60 packets/s: 0.5 s at 0°, a turn to 70° over 1 s, 1 s
/// held there, a blink at 1.2 s, talking ("A") from 0.5 s on; then silence.
fn send_turn(socket: &UdpSocket, to: std::net::SocketAddr) {
    for n in 0..150 {
        let t = n as f32 / 60.0;
        let yaw = (((t - 0.5) / 1.0).clamp(0.0, 1.0)) * 70.0;
        let blink = if (1.2..1.45).contains(&t) { 1.0 } else { 0.0 };
        let talk = if t > 0.5 {
            0.5 - 0.5 * (t * 6.0 * std::f32::consts::PI).cos()
        } else {
            0.0
        };
        let _ = socket.send_to(&head(yaw, 0.0), to);
        let _ = socket.send_to(&encode_blends(&[("Blink", blink), ("A", talk)]), to);
        std::thread::sleep(Duration::from_secs_f64(1.0 / 60.0));
    }
}

#[test]
fn live_vmc_turn_to_seventy_degrees_blinks_talks_then_holds_and_eases_and_the_take_records() {
    let dir = scratch("live_vmc");
    let scene = bundled_scene("expressions");
    let (log, take) = (dir.join("take.csv"), dir.join("take.scene.ron"));
    let args = [
        scene.to_str().unwrap(),
        "--headless",
        "--vmc",
        "127.0.0.1:0",
        "--frames",
        "330",
        "--log",
        log.to_str().unwrap(),
        "--record",
        take.to_str().unwrap(),
    ];
    let (child, address) = start(&args);
    let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
    send_turn(&socket, address);
    wait(child);
    let log = Log::read(&log);
    assert_eq!(log.rows.len(), 330);
    let last_news = (0..330)
        .rev()
        .find(|&r| log.text(r, "news") == "1")
        .unwrap();
    let mut settled = 0;
    for r in 1..=last_news {
        let (raw, yaw) = (log.num(r, "raw_yaw"), log.num(r, "yaw"));
        if !raw.is_finite() {
            continue;
        }
        // Held 70° for at least 30 frames: reached.
        let held = (r.saturating_sub(30)..=r).all(|k| (log.num(k, "raw_yaw") - raw).abs() < 1e-3);
        if held && raw > 69.0 {
            settled += 1;
            assert!(
                (yaw - raw).abs() < SETTLED_DEGREES,
                "frame {r}: {yaw} vs {raw}"
            );
        }
        assert!(
            (yaw - raw).abs() < RAMP_DEGREES,
            "frame {r}: {yaw} vs {raw}"
        );
    }
    assert!(settled > 5, "{settled} settled frames");
    // 70° shows the drawn side: the far ear hidden, the turn not clamped at 30°.
    let loaded = load_scene_file(&scene).unwrap();
    let model = Model::build(&loaded).unwrap();
    let pose = model.pose(Orientation::from_degrees(0.0, log.num(last_news, "yaw")));
    assert!(pose.orientation.yaw.to_degrees() > 65.0);
    let right_ear = model
        .names
        .iter()
        .position(|n| n == "Ears/Right/ear")
        .unwrap();
    assert!(!pose.draw_order.contains(&right_ear));
    // Blinks and talking follow.
    let column_max = |name: &str| {
        (0..=last_news)
            .map(|r| log.num(r, name))
            .fold(f64::MIN, f64::max)
    };
    assert!(column_max("blink") > 0.8, "blink {}", column_max("blink"));
    assert!(column_max("mouth_open") > 0.8);
    // Loss: held for the first 0.4 s, then eased, then at rest.
    for r in last_news + 1..last_news + 24 {
        assert!(
            (log.num(r, "yaw") - log.num(last_news, "yaw")).abs() < SETTLED_DEGREES,
            "frame {r}"
        );
    }
    assert!(
        log.text(last_news + 20, "status")
            .starts_with("lost: holding")
    );
    assert!((last_news..330).any(|r| log.text(r, "status") == "lost: easing to rest"));
    assert_eq!(log.text(329, "status"), "lost: at rest");
    assert_eq!(log.num(329, "yaw"), 0.0);
    // The take re-poses the same frames within its tolerances.
    let recorded = load_scene_file(&take).unwrap().def;
    let tl = &recorded.timeline;
    assert!(tl.yaw.len() < 100, "{} yaw keys", tl.yaw.len());
    for r in 0..330 {
        let t = r as f64 / 60.0;
        let yaw = sample_yaw(&tl.yaw, t).unwrap();
        assert!((yaw - log.num(r, "yaw")).abs() <= 0.1 + 1e-3, "frame {r}");
        let blink = sample_track(tl.parameters.get("blink").unwrap(), t).unwrap();
        assert!(
            (blink - log.num(r, "blink")).abs() <= 0.005 + 1e-4,
            "frame {r}"
        );
    }
}

#[test]
fn live_openseeface_nod_and_blink_follow() {
    let dir = scratch("live_osf");
    let log = dir.join("take.csv");
    let scene = bundled_scene("expressions");
    let args = [
        scene.to_str().unwrap(),
        "--headless",
        "--openseeface",
        "127.0.0.1:0",
        "--frames",
        "150",
        "--log",
        log.to_str().unwrap(),
    ];
    let (child, address) = start(&args);
    let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
    for n in 0..150 {
        let t = n as f32 / 60.0;
        let pitch = if t < 1.0 {
            20.0 * (t * std::f32::consts::PI).sin()
        } else {
            0.0
        };
        let open = if (1.5..1.75).contains(&t) { 0.0 } else { 1.0 };
        let record = FaceRecord {
            time: t as f64,
            eyes: [open, open],
            euler: FaceRecord::euler_for(0.0, pitch, 0.0),
            ..Default::default()
        };
        let _ = socket.send_to(&record.encode(), address);
        std::thread::sleep(Duration::from_secs_f64(1.0 / 60.0));
    }
    wait(child);
    let log = Log::read(&log);
    let max = |name: &str| (0..150).map(|r| log.num(r, name)).fold(f64::MIN, f64::max);
    assert!(
        max("raw_pitch") > 19.0 && max("pitch") > 17.0,
        "{}",
        max("pitch")
    );
    for r in 0..150 {
        let (raw, pitch) = (log.num(r, "raw_pitch"), log.num(r, "pitch"));
        if raw.is_finite() && log.text(r, "status") == "tracking" {
            assert!(
                (pitch - raw).abs() < RAMP_DEGREES,
                "frame {r}: {pitch} vs {raw}"
            );
        }
    }
    assert!(max("blink") > 0.8);
}

/// Packets a second the flood aims at, and its seconds.
const FLOOD_RATE: u64 = 100_000;
const FLOOD_SECONDS: u64 = 5;

/// Sends `packets` round-robin to `to` from two threads, each paced to
/// half of [`FLOOD_RATE`] for [`FLOOD_SECONDS`]; the packets sent.
fn flood(to: std::net::SocketAddr, packets: Vec<Vec<u8>>) -> u64 {
    let packets = std::sync::Arc::new(packets);
    let threads: Vec<_> = (0..2)
        .map(|_| {
            let packets = packets.clone();
            std::thread::spawn(move || {
                let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
                let start = std::time::Instant::now();
                let per_thread = FLOOD_RATE / 2;
                let mut sent = 0u64;
                while sent < per_thread * FLOOD_SECONDS {
                    // Batches of 500, then wait for the schedule if ahead.
                    for _ in 0..500 {
                        let p = &packets[(sent % packets.len() as u64) as usize];
                        if socket.send_to(p, to).is_ok() {
                            sent += 1;
                        }
                    }
                    let due = Duration::from_secs_f64(sent as f64 / per_thread as f64);
                    if let Some(wait) = due.checked_sub(start.elapsed()) {
                        std::thread::sleep(wait);
                    }
                    if start.elapsed() > Duration::from_secs(FLOOD_SECONDS * 3) {
                        break;
                    }
                }
                (sent, start.elapsed())
            })
        })
        .collect();
    let mut total = 0;
    for t in threads {
        let (sent, took) = t.join().unwrap();
        println!(
            "flood: a thread sent {sent} packets in {:.2} s",
            took.as_secs_f64()
        );
        total += sent;
    }
    total
}

#[test]
fn live_a_flood_of_good_and_hostile_packets_is_counted_and_the_frames_keep_coming() {
    let dir = scratch("live_flood");
    let log = dir.join("take.csv");
    let scene = bundled_scene("expressions");
    // 5.5 s of frames: the flood, and half a second after it.
    let args = [
        scene.to_str().unwrap(),
        "--headless",
        "--vmc",
        "127.0.0.1:0",
        "--frames",
        "330",
        "--log",
        log.to_str().unwrap(),
    ];
    let (child, address) = start(&args);
    let good = head(40.0, 0.0);
    // Half good, half hostile: garbage, truncated, NaN, and (1 in 1000)
    // a 60 KB datagram.
    let mut packets = Vec::new();
    for n in 0..1000 {
        packets.push(good.clone());
        packets.push(match n % 3 {
            _ if n == 999 => vec![0u8; 60_000],
            0 => b"garbage".to_vec(),
            1 => good[..good.len() - 3].to_vec(),
            _ => encode_blends(&[("A", f32::NAN)]),
        });
    }
    let sent = flood(address, packets);
    wait(child);
    println!("flood: sent {sent} packets (aimed at {FLOOD_RATE}/s for {FLOOD_SECONDS} s)");
    let log = Log::read(&log);
    assert_eq!(log.rows.len(), 330);
    // The frame loop kept posing: the newest head (40°) reached during the flood.
    let tracked = (0..300)
        .filter(|&r| (log.num(r, "yaw") - 40.0).abs() < 1.0)
        .count();
    assert!(tracked > 200, "{tracked} frames at 40°");
}

#[test]
fn live_out_frames_equal_the_recorded_take_rendered_by_relief_render() {
    require_gpu!();
    let dir = scratch("live_out");
    let scene = bundled_scene("expressions");
    let (take, live_frames, render_frames) = (
        dir.join("take.scene.ron"),
        dir.join("live"),
        dir.join("render"),
    );
    let args = [
        scene.to_str().unwrap(),
        "--headless",
        "--vmc",
        "127.0.0.1:0",
        "--frames",
        "40",
        "--size",
        "96x96",
        "--record",
        take.to_str().unwrap(),
        "--out",
        live_frames.to_str().unwrap(),
    ];
    let (child, address) = start(&args);
    let socket = UdpSocket::bind("127.0.0.1:0").unwrap();
    for n in 0..40 {
        let yaw = n as f32 * 2.0;
        let _ = socket.send_to(&head(yaw, 0.0), address);
        let _ = socket.send_to(&encode_blends(&[("A", n as f32 / 40.0)]), address);
        std::thread::sleep(Duration::from_secs_f64(1.0 / 60.0));
    }
    wait(child);
    let out = Command::new(env!("CARGO_BIN_EXE_relief"))
        .args([
            "render",
            take.to_str().unwrap(),
            "--timeline",
            "--size",
            "96x96",
            "--out",
        ])
        .arg(&render_frames)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for n in 0..40 {
        let name = format!("frame_{n:04}.png");
        let a = image::open(live_frames.join(&name)).unwrap().to_rgba8();
        let b = image::open(render_frames.join(&name))
            .unwrap_or_else(|e| panic!("{name}: {e}"))
            .to_rgba8();
        assert_eq!(a.dimensions(), b.dimensions());
        assert!(a == b, "{name} differs");
    }
}
