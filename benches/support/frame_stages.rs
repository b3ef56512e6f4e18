//! The per-frame CPU stages as the ECS and the render world run them,
//! shared by the Criterion bench (`benches/cpu_stages.rs`) and the scale
//! benchmark (`examples/scale.rs`).

use relief::math::DVec2;
use relief::math::orientation::Orientation;
use relief::math::orientation_space::OrientationSpace;
use relief::math::polygon::bounding_box;
use relief::math::pose::{ModelPose, polyline_normals_into, pose_model_into};
use relief::math::stroke::{StrokeScratch, StrokeVertex, stroke_triangles_into};

/// What the per-frame stages keep between frames, as the ECS and the
/// render world do.
#[derive(Default)]
pub struct Kept {
    pub pose: ModelPose,
    normals: Vec<Vec<DVec2>>,
    stroke: Vec<StrokeVertex>,
    stroke_memory: StrokeScratch,
    vertices: Vec<[f32; 4]>,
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

/// The CPU half of a frame's upload preparation: the cover box and the
/// stroke of every shape into one vertex list (the render world writes each
/// shape's list into its buffer; the fill's fan is read by the shader from
/// the contour buffer). Returns the vertices built.
pub fn upload_preparation(shapes: &[Vec<DVec2>], kept: &mut Kept) -> usize {
    let mut total = 0;
    for points in shapes {
        kept.vertices.clear();
        if let Some((lo, hi)) = bounding_box(points) {
            let (a, b, c, d) = (lo, DVec2::new(hi.x, lo.y), hi, DVec2::new(lo.x, hi.y));
            let cover = [a, b, c, a, c, d].map(|p| [p.x as f32, p.y as f32, 0.0, 0.0]);
            kept.vertices.extend(cover);
        }
        kept.stroke.clear();
        stroke_triangles_into(
            points,
            true,
            0.75,
            &mut kept.stroke_memory,
            &mut kept.stroke,
        );
        kept.vertices.extend(kept.stroke.iter().map(|v| {
            [
                v.position.x as f32,
                v.position.y as f32,
                v.offset.x as f32,
                v.offset.y as f32,
            ]
        }));
        total += kept.vertices.len();
    }
    total
}
