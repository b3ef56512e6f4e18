//! The cost of secondary motion: 50 physics drivers (half pendulums, half
//! spring pendulums) stepped for one frame at 60 Hz — the math alone
//! (live stepping from the frame time), and one timeline frame of the
//! ponytail character with 50 drivers hung from its parts' pivots (each
//! substep places every point through the part frames, then steps).
//!
//! `cargo bench --bench physics` (see BENCHMARKS.md for the figures).

use criterion::{Criterion, criterion_group, criterion_main};
use relief::math::DVec2;
use relief::math::DVec3;
use relief::math::part_turn::TurnChannel;
use relief::math::physics::{DriverKind, DriverParams, LiveDriver};
use relief::model::physics::{PhysicsRig, RigPoint};
use relief::scene::load_scene_file;
use relief::scene::physics::{DriverInput, DriverOutput, SceneDriver};
use relief::timeline::physics::{PhysicsRun, RunInputs};
use std::hint::black_box;

const DRIVERS: usize = 50;

fn params(i: usize) -> DriverParams {
    DriverParams {
        kind: if i.is_multiple_of(2) {
            DriverKind::Pendulum
        } else {
            DriverKind::SpringPendulum
        },
        length: 0.2 + 0.01 * i as f64,
        gravity: 9.81,
        frequency: 2.0 + 0.05 * i as f64,
        angle_damping: 0.2,
        length_damping: 0.5,
        rest_angle: 0.0,
        limits: i.is_multiple_of(3).then_some((-1.0, 1.0)),
    }
}

fn live_frame(c: &mut Criterion) {
    let mut drivers: Vec<LiveDriver> = (0..DRIVERS).map(|i| LiveDriver::new(params(i))).collect();
    for d in &mut drivers {
        d.advance(DVec2::ZERO, DVec2::ZERO, 0.0);
    }
    let mut t = 0.0f64;
    c.bench_function("physics: 50 drivers, one 60 Hz frame (live)", |b| {
        b.iter(|| {
            t += 1.0 / 60.0;
            let at = DVec2::new(0.2 * (3.0 * t).sin(), 0.05 * (5.0 * t).cos());
            for d in &mut drivers {
                black_box(d.advance(black_box(at), DVec2::ZERO, 1.0 / 60.0));
            }
        })
    });
}

fn timeline_frame(c: &mut Criterion) {
    let root = env!("CARGO_MANIFEST_DIR");
    let loaded = load_scene_file(std::path::Path::new(&format!(
        "{root}/assets/scenes/ponytail.scene.ron"
    )))
    .unwrap();
    let paint = loaded.parsed.paint.clone();
    let parts = paint.part_parents.len();
    let drivers: Vec<SceneDriver> = (0..DRIVERS)
        .map(|i| SceneDriver {
            name: format!("d{i}"),
            params: params(i),
            input: DriverInput::Pivot(i % parts),
            output: DriverOutput::Turn(i % parts, TurnChannel::Roll),
            map: Default::default(),
            scale: 1.0,
            wind: DVec2::ZERO,
            wind_keys: [Vec::new(), Vec::new()],
        })
        .collect();
    let rig = PhysicsRig {
        pivots: (0..parts)
            .map(|p| DVec3::new(0.1 * p as f64, 0.5, -0.2))
            .collect(),
        points: (0..DRIVERS)
            .map(|i| RigPoint {
                position: DVec3::new(0.1 * (i % parts) as f64, 0.5, -0.2),
                frame_part: paint.part_parents[i % parts],
            })
            .collect(),
        parts: paint.clone(),
    };
    let inputs = RunInputs {
        timeline: loaded.def.timeline.clone(),
        drivers,
        rig,
        model: [0.0; 3],
        declared: Vec::new(),
        parents: paint.part_parents.clone(),
        parts: loaded.def.parts.clone(),
        parameters: Vec::new(),
        bindings: Vec::new(),
        range: None,
    };
    let mut run = PhysicsRun::new(inputs);
    let mut frame = 0u64;
    c.bench_function(
        "physics: 50 drivers, one 60 Hz timeline frame (ponytail character)",
        |b| {
            b.iter(|| {
                frame += 1;
                black_box(run.outputs_at(black_box(frame as f64 / 60.0)))
            })
        },
    );
}

criterion_group!(benches, live_frame, timeline_frame);
criterion_main!(benches);
