//! The CPU stages on the bundled scenes, end to end without the ECS.

use super::{BUNDLED_SCENES, bundled_scene};
use relief::math::DMat2;
use relief::math::contour_sampling::sample_contour;
use relief::math::correspondence::best_index_map;
use relief::math::orientation::Orientation;
use relief::model::Model;
use relief::scene::load_scene_file;

/// Allowed error at a key view, as a fraction of the model size.
const KEY_VIEW_TOLERANCE: f64 = 1e-4;

#[test]
fn key_views_reproduce_the_sampled_drawings() {
    for stem in BUNDLED_SCENES {
        let scene = load_scene_file(&bundled_scene(stem)).unwrap();
        let model = Model::build(&scene).unwrap();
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
                    "{stem}: shape {} in view {}: error {error}",
                    model.names[s],
                    view.name
                );
                assert_eq!(
                    pose.shapes[s].visible(),
                    !contour.hidden,
                    "{stem}: {} in {}",
                    model.names[s],
                    view.name
                );
            }
        }
    }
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
