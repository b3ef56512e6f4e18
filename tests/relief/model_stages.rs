//! The CPU stages on the bundled scenes, end to end without the ECS.

use super::{BUNDLED_SCENES, bundled_scene};
use relief::math::DMat2;
use relief::math::contour_sampling::sample_contour;
use relief::math::correspondence::{best_index_map, direct_search, normalized};
use relief::math::orientation::MIRROR_X;
use relief::math::orientation::Orientation;
use relief::math::paint_order::drawings_overlap;
use relief::model::Model;
use relief::scene::generated::generated_character;
use relief::scene::{LoadedScene, load_scene_file, parse_scene};

/// Allowed error at a key view, as a fraction of the model size.
const KEY_VIEW_TOLERANCE: f64 = 1e-4;

#[test]
fn key_views_reproduce_the_sampled_drawings() {
    for stem in BUNDLED_SCENES {
        let scene = load_scene_file(&bundled_scene(stem)).unwrap();
        let model = Model::build(&scene).unwrap();
        assert_reproduces_key_views(stem, &scene, &model);
    }
}

/// At every key view each drawn shape's pose is its sampled drawing and it
/// shows exactly where it is not hidden.
fn assert_reproduces_key_views(label: &str, scene: &LoadedScene, model: &Model) {
    for (v, view) in scene.def.views.iter().enumerate() {
        let pose = model.pose(Orientation::from_degrees(view.pitch, view.yaw));
        for (s, shape) in scene.parsed.shapes.iter().enumerate() {
            let Some(contour) = &shape.contours[v] else {
                continue;
            };
            let sampled = sample_contour(&contour.path, shape.samples).unwrap();
            let posed = &pose.shapes[s].points;
            // The pose may start elsewhere on the loop: compare from the best offset.
            let map = best_index_map(
                posed,
                DMat2::IDENTITY,
                false,
                &sampled.points,
                contour.path.closed,
            );
            let error = (0..posed.len())
                .map(|i| posed[map.map(i)].distance(sampled.points[i]))
                .fold(0.0, f64::max);
            assert!(
                error <= KEY_VIEW_TOLERANCE * model.size,
                "{label}: shape {} in view {}: error {error}",
                model.names[s],
                view.name
            );
            assert_eq!(
                pose.shapes[s].visible(),
                !contour.hidden,
                "{label}: {} in {}",
                model.names[s],
                view.name
            );
        }
    }
}

#[test]
fn a_generated_character_reproduces_its_views_and_paints_in_their_order() {
    // The scale benchmark's scenes (examples/scale.rs): ellipsoids whose
    // drawings are their exact outlines in each view, ordered by depth.
    let text = generated_character(40, 9, 200, 7);
    let scene = parse_scene(&text, "generated").unwrap();
    let model = Model::build(&scene).unwrap();
    assert_reproduces_key_views("generated", &scene, &model);
    let def = &scene.def;
    let mut checked = 0;
    for view in &def.views {
        let pose = model.pose(Orientation::from_degrees(view.pitch, view.yaw));
        let mut at = vec![usize::MAX; def.shapes.len()];
        for (i, &s) in pose.draw_order.iter().enumerate() {
            at[s] = i;
        }
        let rank: Vec<usize> = def
            .shapes
            .iter()
            .map(|s| view.order.iter().position(|n| *n == s.name).unwrap())
            .collect();
        for a in 0..def.shapes.len() {
            for b in 0..def.shapes.len() {
                let (pa, pb) = (&pose.shapes[a].points, &pose.shapes[b].points);
                if rank[a] < rank[b] && drawings_overlap(pa, true, pb, true) {
                    checked += 1;
                    assert!(at[a] < at[b], "{}: {a} must be behind {b}", view.name);
                }
            }
        }
    }
    assert!(checked > 200, "{checked} overlapping pairs");
}

#[test]
fn the_fft_correspondence_matches_the_direct_search_on_every_bundled_scene() {
    let mut compared = 0;
    for stem in BUNDLED_SCENES {
        let scene = load_scene_file(&bundled_scene(stem)).unwrap();
        for shape in &scene.parsed.shapes {
            let sampled: Vec<_> = shape
                .contours
                .iter()
                .flatten()
                .map(|c| sample_contour(&c.path, shape.samples).unwrap())
                .collect();
            let Some(reference) = sampled.first() else {
                continue;
            };
            for contour in &sampled {
                // As the sampler calls it, and as a mirrored derived view does.
                for (linear, reversed) in [(DMat2::IDENTITY, false), (MIRROR_X, contour.closed)] {
                    let fast = best_index_map(
                        &contour.points,
                        linear,
                        reversed,
                        &reference.points,
                        contour.closed,
                    );
                    let c: Vec<_> = normalized(&contour.points)
                        .into_iter()
                        .map(|p| linear * p)
                        .collect();
                    let direct =
                        direct_search(&c, &normalized(&reference.points), reversed, contour.closed);
                    assert_eq!(fast, direct, "{stem}");
                    compared += 1;
                }
            }
        }
    }
    assert!(compared > 100, "{compared} contours compared");
}

#[test]
fn every_orientation_poses_finite_contours() {
    for stem in BUNDLED_SCENES {
        let scene = load_scene_file(&bundled_scene(stem)).unwrap();
        let model = Model::build(&scene).unwrap();
        for pitch in (-90..=90).step_by(15) {
            for yaw in (-180..=180).step_by(15) {
                let pose = model.pose(Orientation::from_degrees(pitch as f64, yaw as f64));
                assert!(
                    !pose.draw_order.is_empty(),
                    "{stem} at ({pitch}, {yaw}) shows nothing"
                );
                for shape in &pose.shapes {
                    assert!(
                        shape.points.iter().all(|p| p.is_finite()),
                        "{stem} at ({pitch}, {yaw})"
                    );
                    assert!(shape.depth.is_finite());
                }
            }
        }
    }
}

/// A small deterministic generator (64-bit LCG) for random scenes.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[((self.next() * items.len() as f64) as usize).min(items.len() - 1)]
    }
}

/// A random scene: 1–5 views anywhere (poles and seams favoured), 1–6 shapes
/// drawn as random star polygons in random directions, missing from some
/// views, hidden in others, some symmetric; half the scenes mirrored.
fn random_scene(rng: &mut Lcg) -> String {
    let mut views = Vec::new();
    let count = 1 + (rng.next() * 5.0) as usize;
    while views.len() < count {
        let any_pitch = rng.range(-90.0, 90.0);
        let pitch = rng.pick(&[0.0, 0.0, 90.0, -90.0, any_pitch]);
        let any_yaw = rng.range(-360.0, 360.0);
        let yaw = rng.pick(&[0.0, 90.0, 180.0, -90.0, any_yaw]);
        let wrapped = |y: f64| (y + 180.0).rem_euclid(360.0) - 180.0;
        if !views
            .iter()
            .any(|&(p, y): &(f64, f64)| p == pitch && (wrapped(y) - wrapped(yaw)).abs() < 1e-6)
        {
            views.push((pitch, yaw));
        }
    }
    let mut shapes = Vec::new();
    for s in 0..1 + (rng.next() * 6.0) as usize {
        let mut contours = Vec::new();
        let mut hidden = Vec::new();
        for v in 0..views.len() {
            if v > 0 && rng.next() < 0.25 {
                continue;
            }
            let nodes = 3 + (rng.next() * 7.0) as usize;
            let (cx, cy) = (rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let start = rng.range(0.0, std::f64::consts::TAU);
            let direction = if rng.next() < 0.5 { 1.0 } else { -1.0 };
            let points: Vec<String> = (0..nodes)
                .map(|i| {
                    let t = start + direction * std::f64::consts::TAU * i as f64 / nodes as f64;
                    let r = rng.range(0.3, 1.0);
                    format!("{:.3} {:.3}", cx + r * t.cos(), cy + r * t.sin())
                })
                .collect();
            contours.push(format!("\"v{v}\": \"M {} Z\"", points.join(" L ")));
            if rng.next() < 0.2 {
                hidden.push(format!("\"v{v}\""));
            }
        }
        shapes.push(format!(
            "(name: \"s{s}\", material: \"m\", symmetric: {}, samples: {}, contours: {{{}}}, hidden: [{}])",
            rng.next() < 0.3,
            rng.pick(&[3, 17, 64]),
            contours.join(", "),
            hidden.join(", ")
        ));
    }
    let views: Vec<String> = views
        .iter()
        .enumerate()
        .map(|(i, (p, y))| format!("(name: \"v{i}\", pitch: {p}, yaw: {y})"))
        .collect();
    // Half the scenes are left/right symmetric: their unnamed shapes are
    // paired by geometry or left alone, and carried to the mirrored views.
    format!(
        "(version: 1, views: [{}], mirror: {}, materials: [(name: \"m\", base_color: \"#ffffff\")], shapes: [{}])",
        views.join(", "),
        rng.next() < 0.5,
        shapes.join(", ")
    )
}

#[test]
fn random_scenes_build_and_pose_finite_contours_everywhere() {
    let mut rng = Lcg(0x5eed);
    let (mut built, mut alone, mut paired) = (0, 0, 0);
    for case in 0..60 {
        let text = random_scene(&mut rng);
        // Random drawings may be degenerate; those must be clean errors.
        let Ok(loaded) = relief::scene::parse_scene(&text, "random") else {
            continue;
        };
        let model = match Model::build(&loaded) {
            Ok(model) => model,
            Err(e) => panic!("case {case}: a valid scene failed to build: {e}\n{text}"),
        };
        built += 1;
        if let Some(pairing) = &loaded.parsed.pairing {
            alone += pairing.alone.len();
            paired += pairing.by_geometry.len();
        }
        for _ in 0..6 {
            let o = Orientation::from_degrees(rng.range(-90.0, 90.0), rng.range(-400.0, 400.0));
            let pose = model.pose(o);
            for shape in &pose.shapes {
                assert!(
                    shape.points.iter().all(|p| p.is_finite()),
                    "case {case} at {o:?}\n{text}"
                );
                assert!(shape.depth.is_finite() && shape.visibility.is_finite());
            }
        }
    }
    assert!(built > 40, "only {built} of 60 random scenes were valid");
    println!("{built} random scenes: {alone} shapes alone, {paired} pairs by geometry");
    assert!(
        alone > 10,
        "the mirrored scenes had only {alone} shapes alone"
    );
}

/// Every shape's views as the model builds them from `scene`.
fn shape_inputs(scene: &LoadedScene) -> Vec<relief::math::orientation_space::ShapeViews> {
    use relief::model::build::{sample_shape, shape_views};
    scene
        .parsed
        .shapes
        .iter()
        .zip(&scene.def.shapes)
        .map(|(parsed, def)| {
            let paths: Vec<_> = parsed
                .contours
                .iter()
                .map(|c| c.as_ref().map(|c| &c.path))
                .collect();
            let hidden: Vec<bool> = parsed
                .contours
                .iter()
                .map(|c| c.as_ref().is_some_and(|c| c.hidden))
                .collect();
            let sampled = sample_shape(&paths, parsed.samples).unwrap();
            shape_views(
                &sampled,
                &hidden,
                def.symmetric,
                def.closed,
                def.anchored,
                def.paints_fill(),
            )
        })
        .collect()
}

#[test]
fn an_update_after_editing_shapes_equals_a_build_from_scratch() {
    // The ECS rebuilds a model after an edit with `OrientationSpace::update`,
    // which keeps the overlaps of the shapes that did not change.
    use relief::math::orientation_space::OrientationSpace;
    use relief::math::pose::pose_model;
    let scene = parse_scene(&generated_character(30, 9, 120, 11), "generated").unwrap();
    let views: Vec<Orientation> = scene
        .def
        .views
        .iter()
        .map(|v| Orientation::from_degrees(v.pitch, v.yaw))
        .collect();
    let paint = &scene.parsed.paint;
    let mut space = OrientationSpace::build_ordered(&views, &shape_inputs(&scene), paint).unwrap();
    let mut edited = scene.clone();
    let mut changed = Vec::new();
    for (round, (shape, dx)) in [(5, 0.35), (17, -0.5), (5, -0.2)].into_iter().enumerate() {
        // Moved across its neighbours in the first two views: overlaps change.
        for view in 0..2 {
            let contour = edited.parsed.shapes[shape].contours[view].as_mut().unwrap();
            for segment in &mut contour.path.segments {
                *segment = kurbo::Affine::translate((dx, 0.0)) * *segment;
            }
        }
        changed.clear();
        changed.push(shape);
        space
            .update(&views, &shape_inputs(&edited), paint, &changed)
            .unwrap();
        let rebuilt = Model::build(&edited).unwrap();
        for (pitch, yaw) in [
            (0.0, 0.0),
            (0.0, 45.0),
            (20.0, 70.0),
            (45.0, 180.0),
            (-25.0, -100.0),
        ] {
            let o = Orientation::from_degrees(pitch, yaw);
            let (a, b) = (pose_model(&space, o), pose_model(&rebuilt.space, o));
            assert_eq!(
                a.draw_order, b.draw_order,
                "round {round} at ({pitch}, {yaw})"
            );
            for (x, y) in a.shapes.iter().zip(&b.shapes) {
                assert_eq!(x.points, y.points, "round {round} at ({pitch}, {yaw})");
            }
        }
    }
}
