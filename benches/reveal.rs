//! The cost of variants that reveal and reorder, on the talker
//! (tests/svg/talker: 26 shapes, front and three-quarter, teeth and a
//! tongue drawn only in `mouth_open` and `tongue_out`, the tongue over the
//! lip in `tongue_out`): a pose at `mouth_open = 0.5, tongue_out = 0.6`
//! (every revealed shape fading, the variant order holding) against the
//! same pose of the talker without its revealed shapes and variant orders.
//!
//! `cargo bench --bench reveal` (see BENCHMARKS.md for the figures).

use criterion::{Criterion, criterion_group, criterion_main};
use relief::math::orientation::Orientation;
use relief::math::pose::{ModelPose, pose_model_expressed_into};
use relief::model::Model;
use relief::scene::svg_import::{ImportOptions, SvgVariant, SvgView, import_svg_with_variants};
use relief::scene::{LoadedScene, parse_scene, scene_to_ron};
use std::hint::black_box;

fn read(file: &str) -> String {
    let path = format!("{}/tests/svg/talker/{file}.svg", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(path).unwrap()
}

/// The talker, imported as `relief import-svg` does with its README's command.
fn talker() -> LoadedScene {
    let view = |name: &str, yaw: f64| SvgView {
        name: name.into(),
        pitch: 0.0,
        yaw,
        file: format!("{name}.svg"),
        text: read(name),
    };
    let variant = |name: &str, parameter: &str| SvgVariant {
        view: name.into(),
        at: vec![(parameter.into(), "1".into())],
        file: format!("{name}_{parameter}.svg"),
        text: read(&format!("{name}_{parameter}")),
    };
    let views = [view("front", 0.0), view("threequarter", 50.0)];
    let variants = [
        variant("front", "mouth_open"),
        variant("threequarter", "mouth_open"),
        variant("front", "tongue_out"),
        variant("threequarter", "tongue_out"),
        variant("front", "blink"),
    ];
    let imported = import_svg_with_variants(&views, &variants, &ImportOptions::default()).unwrap();
    parse_scene(&scene_to_ron(&imported.scene).unwrap(), "talker.scene.ron").unwrap()
}

/// The talker without the shapes its variants reveal and its variant orders.
fn without_reveals(loaded: &LoadedScene) -> LoadedScene {
    let mut def = loaded.def.clone();
    let revealed: Vec<String> = def
        .shapes
        .iter()
        .filter(|s| s.contours.len() == s.hidden.len())
        .map(|s| s.name.clone())
        .collect();
    def.shapes.retain(|s| !revealed.contains(&s.name));
    for view in &mut def.views {
        view.order.retain(|n| !revealed.contains(n));
        view.variant_orders.clear();
    }
    parse_scene(&scene_to_ron(&def).unwrap(), "plain.scene.ron").unwrap()
}

fn reveal(c: &mut Criterion) {
    let with = talker();
    let plain = without_reveals(&with);
    let orientation = Orientation::from_degrees(5.0, 25.0);
    for (name, loaded) in [
        ("pose: with revealing variants", &with),
        ("pose: without them", &plain),
    ] {
        let model = Model::build(loaded).unwrap();
        let mut values = model.space.expressions().rest_values();
        for (parameter, value) in [("mouth_open", 0.5), ("tongue_out", 0.6)] {
            let p = model
                .parameters
                .iter()
                .position(|n| n == parameter)
                .unwrap();
            values[p] = value;
        }
        let mut weights = Vec::new();
        let mut pose = ModelPose::default();
        c.bench_function(name, |b| {
            b.iter(|| {
                model
                    .space
                    .expressions()
                    .weights_into(black_box(&values), &mut weights);
                pose_model_expressed_into(
                    &model.space,
                    &model.rules,
                    orientation,
                    &weights,
                    &mut pose,
                );
                black_box(&pose);
            })
        });
    }
}

criterion_group!(benches, reveal);
criterion_main!(benches);
