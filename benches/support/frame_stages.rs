//! The per-frame CPU stages as the ECS and the render world run them,
//! shared by the Criterion bench (`benches/cpu_stages.rs`) and the scale
//! benchmark (`examples/scale.rs`).

use bevy::math::Vec4;
use relief::math::DVec2;
use relief::math::orientation::Orientation;
use relief::math::orientation_space::OrientationSpace;
use relief::math::pose::{ModelPose, polyline_normals_into, pose_model_into};
use relief::render::shading::records::contour_samples_into;

/// What the per-frame stages keep between frames, as the ECS and the
/// render world do.
#[derive(Default)]
pub struct Kept {
    pub pose: ModelPose,
    normals: Vec<Vec<DVec2>>,
    samples: Vec<Vec4>,
}

/// One frame of the pose stage as the ECS runs it: blend, place, sort, normals.
pub fn pose_frame(space: &OrientationSpace, orientation: Orientation, kept: &mut Kept) -> usize {
    pose_model_into(space, orientation, &mut kept.pose);
    kept.normals.resize_with(kept.pose.shapes.len(), Vec::new);
    let mut n = 0;
    for (shape, normals) in kept.pose.shapes.iter().zip(&mut kept.normals) {
        polyline_normals_into(&shape.points, true, normals);
        n += normals.len();
    }
    n + kept.pose.draw_order.len()
}

/// The CPU half of a frame's upload preparation, as the render world
/// runs it: every shape's samples and normals (as [`pose_frame`] left them
/// in `kept`) packed into the contour buffer's data; the shaders read the
/// fans, strokes and boxes from it and the records. Returns the samples
/// packed.
pub fn upload_preparation(kept: &mut Kept) -> usize {
    let contours = kept
        .pose
        .shapes
        .iter()
        .zip(&kept.normals)
        .map(|(shape, normals)| (shape.points.as_slice(), normals.as_slice()));
    contour_samples_into(contours, &mut kept.samples);
    kept.samples.len()
}
