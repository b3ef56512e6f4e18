//! The cost of part turns, on the test character (tests/svg/character: 12
//! shapes in 5 parts, 2 key views, 500 samples per contour): a pose with
//! no part turned against one with three (the head and both arms); and one
//! frame of the bundled character's follow-through.
//!
//! `cargo bench --bench part_turns` (see BENCHMARKS.md for the figures).

use criterion::{Criterion, criterion_group, criterion_main};
use relief::math::orientation::Orientation;
use relief::model::Model;
use relief::scene::format::PartTurnDef;
use relief::scene::parse_scene;
use relief::scene::scene_to_ron;
use relief::scene::svg_import::{ImportOptions, SvgView, import_svg_views};
use std::hint::black_box;

fn character(turns: &[(&str, f64, f64)]) -> Model {
    let root = env!("CARGO_MANIFEST_DIR");
    let view = |name: &str, yaw: f64| SvgView {
        name: name.into(),
        pitch: 0.0,
        yaw,
        file: format!("{name}.svg"),
        text: std::fs::read_to_string(format!("{root}/tests/svg/character/{name}.svg")).unwrap(),
    };
    let mut def = import_svg_views(
        &[view("front", 0.0), view("side", 90.0)],
        &ImportOptions::default(),
    )
    .unwrap()
    .scene;
    def.turns = turns
        .iter()
        .map(|&(part, pitch, yaw)| PartTurnDef {
            part: part.into(),
            pitch,
            yaw,
            roll: 5.0,
            ..Default::default()
        })
        .collect();
    let loaded = parse_scene(&scene_to_ron(&def).unwrap(), "character.scene.ron").unwrap();
    Model::build(&loaded).unwrap()
}

fn part_turns(c: &mut Criterion) {
    let still = character(&[]);
    let turned = character(&[
        ("Head", 5.0, 30.0),
        ("ArmLeft", 10.0, -20.0),
        ("ArmRight", -10.0, 20.0),
    ]);
    let o = Orientation::from_degrees(10.0, 35.0);
    c.bench_function("pose: no part turned", |b| {
        b.iter(|| black_box(still.pose(black_box(o))))
    });
    c.bench_function("pose: three parts turned", |b| {
        b.iter(|| black_box(turned.pose(black_box(o))))
    });
    // The bundled character's timeline with its head's 0.15 s lag: one
    // frame's follow-through, late in the timeline (60 lags of steps).
    let root = env!("CARGO_MANIFEST_DIR");
    let scene = relief::scene::load_scene_file(std::path::Path::new(&format!(
        "{root}/assets/scenes/character.scene.ron"
    )))
    .unwrap();
    let declared: Vec<(usize, [f64; 3])> = Vec::new();
    let base = relief::timeline::follow_through::FollowBase {
        parts: &scene.def.parts,
        parents: &scene.parsed.paint.part_parents,
        model: [0.0; 3],
        declared: &declared,
    };
    c.bench_function("follow-through: one frame at 3.9 s", |b| {
        b.iter(|| {
            black_box(relief::timeline::follow_through::followed_turns(
                &scene.def.timeline,
                &base,
                black_box(3.9),
            ))
        })
    });
}

criterion_group!(benches, part_turns);
criterion_main!(benches);
