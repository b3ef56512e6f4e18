//! `relief live --headless`: the frame loop without a window. Frames are
//! paced at `--fps` in real time (the packets are), each takes the newest
//! packets, steps the rig by 1/fps and keeps the pose; the take becomes
//! timeline keys reduced within a tolerance (`math::key_reduction`).

use crate::live::face::TrackedFace;
use crate::live::{LivePose, PacketCounts, TrackingReceiver, TrackingRig};
use crate::math::key_reduction::reduce_track;
use crate::math::timeline::{Interpolation, Key};
use crate::scene::format::{SceneDef, TimelineDef, TurnKeysDef};
use std::fmt::Write;
use std::time::{Duration, Instant};

/// One frame of a take.
#[derive(Clone, Debug)]
pub(super) struct TakeFrame {
    /// The rig's pose.
    pub pose: LivePose,
    /// Whether packets changed the face before this frame.
    pub news: bool,
    /// The raw head angles the face held (yaw, pitch, roll), if any.
    pub raw: Option<[f64; 3]>,
}

/// A run's frames and figures.
pub(super) struct Take {
    pub frames: Vec<TakeFrame>,
    pub counts: PacketCounts,
    /// Packet arrival → the end of the frame that posed it, per frame with news.
    pub latencies: Vec<Duration>,
    /// Frames that started later than one frame period after their time.
    pub late_frames: usize,
}

/// Runs `frames` frames at `fps`, reading `receivers`.
pub(super) fn run_take(
    receivers: Vec<TrackingReceiver>,
    rig: &mut TrackingRig,
    frames: u32,
    fps: f64,
) -> Take {
    let mut face = TrackedFace::default();
    let period = Duration::from_secs_f64(1.0 / fps);
    let start = Instant::now();
    let mut take = Take {
        frames: Vec::with_capacity(frames as usize),
        counts: PacketCounts::default(),
        latencies: Vec::new(),
        late_frames: 0,
    };
    for n in 0..frames {
        let due = start + period.mul_f64(n as f64);
        let now = Instant::now();
        if now < due {
            std::thread::sleep(due - now);
        } else if now - due > period {
            take.late_frames += 1;
        }
        let (mut news, mut newest) = (false, None);
        for r in &receivers {
            for arrival in r.drain() {
                news |= face.apply(&arrival.events);
                newest = Some(arrival.at);
            }
        }
        let pose = rig.step(&face, news, 1.0 / fps);
        if let Some(at) = newest {
            take.latencies.push(at.elapsed());
        }
        let raw = face.head.map(|h| [h.yaw, h.pitch, h.roll]);
        take.frames.push(TakeFrame { pose, news, raw });
    }
    for r in receivers {
        take.counts.add(&r.finish());
    }
    take
}

/// The CSV of a take: one line a frame.
pub(super) fn take_csv(take: &Take, fps: f64) -> String {
    let mut out = String::from(
        "frame,time,status,news,raw_yaw,raw_pitch,raw_roll,yaw,pitch,roll,body_yaw,body_pitch",
    );
    if let Some(first) = take.frames.first() {
        for (name, _) in &first.pose.parameters {
            out.push(',');
            out.push_str(name);
        }
    }
    out.push('\n');
    for (n, f) in take.frames.iter().enumerate() {
        let raw = f.raw.map_or(",,".to_string(), |r| {
            format!("{:.4},{:.4},{:.4}", r[0], r[1], r[2])
        });
        let [yaw, pitch, roll] = f.pose.head;
        let body = f
            .pose
            .body
            .map_or(",".to_string(), |b| format!("{:.4},{:.4}", b[0], b[1]));
        let _ = write!(
            out,
            "{n},{:.5},{},{},{raw},{yaw:.4},{pitch:.4},{roll:.4},{body}",
            n as f64 / fps,
            f.pose.status.name(),
            u8::from(f.news)
        );
        for (_, v) in &f.pose.parameters {
            let _ = write!(out, ",{v:.5}");
        }
        out.push('\n');
    }
    out
}

/// `samples` (one a frame) as keys reduced within `tolerance`.
fn reduced(samples: &[f64], fps: f64, tolerance: f64) -> Vec<Key> {
    let points: Vec<(f64, f64)> = samples
        .iter()
        .enumerate()
        .map(|(n, &v)| (n as f64 / fps, v))
        .collect();
    reduce_track(&points, tolerance)
        .into_iter()
        .map(|k| Key::new(points[k].0, points[k].1, Interpolation::Linear))
        .collect()
}

/// `scene` with its timeline replaced by the take's keys: the head's
/// angles within `angle_tolerance` degrees, parameters within
/// `parameter_tolerance`.
pub(super) fn take_scene(
    scene: &SceneDef,
    take: &Take,
    fps: f64,
    angle_tolerance: f64,
    parameter_tolerance: f64,
) -> SceneDef {
    let mut def = scene.clone();
    let n = take.frames.len();
    let mut timeline = TimelineDef {
        fps,
        // `render --timeline` renders duration × fps frames (0 to the
        // one before `duration`): all n of the take.
        duration: n.max(1) as f64 / fps,
        ..Default::default()
    };
    let track = |k: usize| -> Vec<f64> { take.frames.iter().map(|f| f.pose.head[k]).collect() };
    let [yaw, pitch, roll] = [0, 1, 2].map(|k| reduced(&track(k), fps, angle_tolerance));
    match take.frames.first().and_then(|f| f.pose.part.clone()) {
        Some(part) => {
            let keys = TurnKeysDef {
                pitch,
                yaw,
                roll,
                lag: 0.0,
            };
            timeline.turns.0.push((part, keys));
            // The body following the head (the look-at spring).
            let body = |k: usize| -> Vec<f64> {
                take.frames
                    .iter()
                    .map(|f| f.pose.body.map_or(0.0, |b| b[k]))
                    .collect()
            };
            timeline.yaw = reduced(&body(0), fps, angle_tolerance);
            timeline.pitch = reduced(&body(1), fps, angle_tolerance);
        }
        None => {
            timeline.yaw = yaw;
            timeline.pitch = pitch;
            timeline.roll = roll;
        }
    }
    if let Some(first) = take.frames.first() {
        for (k, (name, _)) in first.pose.parameters.iter().enumerate() {
            let values: Vec<f64> = take.frames.iter().map(|f| f.pose.parameters[k].1).collect();
            let keys = reduced(&values, fps, parameter_tolerance);
            timeline.parameters.0.push((name.clone(), keys));
        }
    }
    def.timeline = timeline;
    def
}

/// "mean 8.1 ms, 95th percentile 16.2 ms, max 17.0 ms over N frames".
pub(super) fn latency_summary(latencies: &[Duration]) -> String {
    if latencies.is_empty() {
        return "no packet posed".to_string();
    }
    let mut ms: Vec<f64> = latencies.iter().map(|d| d.as_secs_f64() * 1000.0).collect();
    ms.sort_by(f64::total_cmp);
    let mean = ms.iter().sum::<f64>() / ms.len() as f64;
    let p95 = ms[((ms.len() - 1) as f64 * 0.95) as usize];
    format!(
        "mean {mean:.2} ms, 95th percentile {p95:.2} ms, max {:.2} ms over {} frames",
        ms[ms.len() - 1],
        ms.len()
    )
}
