//! The other side and below (issue #38) on the test portrait
//! (`tests/svg/portrait/`: 30 shapes, 17 parts, 3 key views, 500 samples):
//! what the symmetric model's pairing by geometry and its lone shapes cost
//! to build, and what a pose past the drawn views' hull (order held,
//! drawings carried on) costs against one inside it.
//!
//! `cargo bench --bench mirror_beyond` (see BENCHMARKS.md for the figures).

use criterion::{Criterion, criterion_group, criterion_main};
use relief::math::orientation::Orientation;
use relief::model::Model;
use relief::scene::svg_import::{ImportOptions, SvgView, import_svg_views};
use relief::scene::{LoadedScene, parse_scene, scene_to_ron};
use std::hint::black_box;

/// The portrait imported as `relief import-svg` does, mirrored or not.
fn portrait(mirror: bool) -> LoadedScene {
    let view = |name: &str, pitch: f64, yaw: f64, file: &str| SvgView {
        name: name.into(),
        pitch,
        yaw,
        file: file.into(),
        text: std::fs::read_to_string(format!(
            "{}/tests/svg/portrait/{file}",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap(),
    };
    let views = [
        view("front", 0.0, 0.0, "front.svg"),
        view("three_quarter", 0.0, -42.0, "three_quarter.svg"),
        view("top", 35.0, 0.0, "top.svg"),
    ];
    let options = ImportOptions {
        mirror,
        ..ImportOptions::default()
    };
    let imported = import_svg_views(&views, &options).unwrap();
    parse_scene(
        &scene_to_ron(&imported.scene).unwrap(),
        "portrait.scene.ron",
    )
    .unwrap()
}

fn stages(c: &mut Criterion) {
    let plain = portrait(false);
    let mirrored = portrait(true);
    let text = scene_to_ron(&mirrored.def).unwrap();
    c.bench_function("portrait: check, mirrored (pairing by geometry)", |b| {
        b.iter(|| black_box(parse_scene(black_box(&text), "portrait.scene.ron").unwrap()))
    });
    let plain_text = scene_to_ron(&plain.def).unwrap();
    c.bench_function("portrait: check, not mirrored", |b| {
        b.iter(|| black_box(parse_scene(black_box(&plain_text), "portrait.scene.ron").unwrap()))
    });
    c.bench_function("portrait: model build, mirrored (5 shapes alone)", |b| {
        b.iter(|| black_box(Model::build(black_box(&mirrored)).unwrap()))
    });
    c.bench_function("portrait: model build, not mirrored", |b| {
        b.iter(|| black_box(Model::build(black_box(&plain)).unwrap()))
    });
    let model = Model::build(&mirrored).unwrap();
    for (label, pitch, yaw) in [
        ("inside the hull (10°, 20°)", 10.0, 20.0),
        ("at the mirrored key view (0°, 42°)", 0.0, 42.0),
        ("past the last side (10°, 55°): order held", 10.0, 55.0),
        (
            "below the drawings (-15°, 20°): order held, drawings carried",
            -15.0,
            20.0,
        ),
    ] {
        let o = Orientation::from_degrees(pitch, yaw);
        c.bench_function(&format!("portrait: pose {label}"), |b| {
            b.iter(|| black_box(model.pose(black_box(o))))
        });
    }
}

criterion_group!(benches, stages);
criterion_main!(benches);
