//! The pose's unit tests of a left/right symmetric model (one drawn side
//! view serving both) and of drawings covered in a key view, which their
//! reverse keeps hidden.

use super::tests::{TOLERANCE, drawn, ellipse, shape};
use super::*;
use crate::math::mirror_twins::MirrorTwins;
use crate::math::orientation_space::{NodeKind, ShapeViews};
use crate::math::paint_order::PaintOrder;

/// A face and two eyes in a front view and the left side view (yaw 90,
/// image x = −z). Front: the left eye at +x, the right at −x, both over the
/// face. Side: the left eye near (over the face), the right eye far, drawn
/// smaller and fully under the face.
fn face_and_eyes() -> (Vec<Orientation>, Vec<ShapeViews>) {
    let views = vec![Orientation::FRONT, Orientation::from_degrees(0.0, 90.0)];
    let face = shape(vec![
        drawn(ellipse(1.0, 1.2, DVec2::ZERO)),
        drawn(ellipse(0.9, 1.2, DVec2::ZERO)),
    ]);
    let left = shape(vec![
        drawn(ellipse(0.15, 0.2, DVec2::new(0.4, 0.2))),
        drawn(ellipse(0.08, 0.2, DVec2::new(-0.75, 0.2))),
    ]);
    let right = shape(vec![
        drawn(ellipse(0.15, 0.2, DVec2::new(-0.4, 0.2))),
        drawn(ellipse(0.05, 0.15, DVec2::new(-0.6, 0.2))),
    ]);
    (views, vec![face, left, right])
}

fn order(mirror: bool) -> PaintOrder {
    PaintOrder {
        // Front: face, left, right. Side: right (far), face, left (near).
        views: vec![vec![0, 1, 2], vec![2, 0, 1]],
        mirror: mirror.then(|| MirrorTwins {
            shapes: vec![0, 2, 1],
            parts: Vec::new(),
            lone: Vec::new(),
        }),
        ..PaintOrder::default()
    }
}

fn mirrored(points: &[DVec2]) -> Vec<DVec2> {
    points.iter().map(|p| DVec2::new(-p.x, p.y)).collect()
}

/// The largest distance from a point of `a` to the nearest point of `b`.
fn farthest_from(a: &[DVec2], b: &[DVec2]) -> f64 {
    a.iter()
        .map(|p| {
            b.iter()
                .map(|q| q.distance(*p))
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
}

#[test]
fn the_mirror_of_the_side_view_shows_each_eye_as_its_twins_drawing() {
    let (views, shapes) = face_and_eyes();
    let space = OrientationSpace::build_ordered(&views, &shapes, &order(true)).unwrap();
    let other_side = Orientation::from_degrees(0.0, -90.0);
    let node = space
        .nodes()
        .iter()
        .find(|n| !n.seam_copy && (n.orientation.yaw - other_side.yaw).abs() < 1e-9)
        .unwrap();
    assert_eq!(
        node.kind,
        NodeKind::Mirror,
        "the mirror wins over the reverse"
    );
    let pose = pose_model(&space, other_side);
    let side = |s: usize| shapes[s].drawings[1].as_ref().unwrap().points.clone();
    // Each eye is its twin's side drawing, mirrored: the right eye is now near.
    assert!(farthest_from(&pose.shapes[2].points, &mirrored(&side(1))) < TOLERANCE);
    assert!(farthest_from(&pose.shapes[1].points, &mirrored(&side(2))) < TOLERANCE);
    assert!(farthest_from(&pose.shapes[0].points, &mirrored(&side(0))) < TOLERANCE);
    assert_eq!(
        pose.draw_order,
        vec![1, 0, 2],
        "far left eye, face, near right eye"
    );
    // The drawn side is unchanged.
    let drawn_side = pose_model(&space, Orientation::from_degrees(0.0, 90.0));
    assert_eq!(drawn_side.draw_order, vec![2, 0, 1]);
    assert!(farthest_from(&drawn_side.shapes[1].points, &side(1)) < TOLERANCE);
}

#[test]
fn a_symmetric_model_at_minus_yaw_is_the_mirror_of_plus_yaw_with_twins_swapped() {
    let (views, shapes) = face_and_eyes();
    let space = OrientationSpace::build_ordered(&views, &shapes, &order(true)).unwrap();
    for yaw in [10.0, 30.0, 45.0, 60.0, 80.0] {
        let plus = pose_model(&space, Orientation::from_degrees(0.0, yaw));
        let minus = pose_model(&space, Orientation::from_degrees(0.0, -yaw));
        for (s, twin) in [(0, 0), (1, 2), (2, 1)] {
            let expected = mirrored(&plus.shapes[twin].points);
            let gap = farthest_from(&minus.shapes[s].points, &expected);
            assert!(gap < 1e-6, "yaw {yaw}, shape {s}: {gap}");
        }
        let swapped: Vec<usize> = plus.draw_order.iter().map(|&s| [0, 2, 1][s]).collect();
        assert_eq!(minus.draw_order, swapped, "yaw {yaw}");
    }
}

#[test]
fn a_drawing_covered_in_a_key_view_stays_hidden_in_its_reverse() {
    let (views, shapes) = face_and_eyes();
    let space = OrientationSpace::build_ordered(&views, &shapes, &order(false)).unwrap();
    let reverse = pose_model(&space, Orientation::from_degrees(0.0, -90.0));
    // The far (right) eye, under the face at the side, does not come to the front.
    assert!(!reverse.shapes[2].visible());
    assert!(!reverse.draw_order.contains(&2));
    // The near eye, shown at the side, is seen from behind: behind the face.
    assert_eq!(reverse.draw_order, vec![1, 0]);
    // Nothing changes at the key views.
    let side = pose_model(&space, Orientation::from_degrees(0.0, 90.0));
    assert_eq!(side.draw_order, vec![2, 0, 1]);
    let front = pose_model(&space, Orientation::FRONT);
    assert_eq!(front.draw_order[0], 0, "the eyes over the face");
    assert_eq!(front.draw_order.len(), 3);
}

#[test]
fn updating_the_cover_equals_building_everything_again() {
    let (views, mut shapes) = face_and_eyes();
    let paint = order(false);
    let mut space = OrientationSpace::build_ordered(&views, &shapes, &paint).unwrap();
    let reverse = Orientation::from_degrees(0.0, -90.0);
    assert!(!pose_model(&space, reverse).shapes[2].visible());
    // The face shrinks in the side view: the far eye now peeks out of it.
    shapes[0].drawings[1] = drawn(ellipse(0.5, 0.6, DVec2::new(0.2, 0.0)));
    space.update(&views, &shapes, &paint, &[0]).unwrap();
    let fresh = OrientationSpace::build_ordered(&views, &shapes, &paint).unwrap();
    for yaw in [-150.0, -120.0, -90.0, -60.0, 30.0, 90.0] {
        let o = Orientation::from_degrees(0.0, yaw);
        let (a, b) = (pose_model(&space, o), pose_model(&fresh, o));
        assert_eq!(a.draw_order, b.draw_order, "yaw {yaw}");
        for (x, y) in a.shapes.iter().zip(&b.shapes) {
            assert_eq!(x.visibility, y.visibility, "yaw {yaw}");
        }
    }
    assert!(
        pose_model(&space, reverse).shapes[2].visible(),
        "no longer covered"
    );
}

#[test]
fn a_shape_missing_from_a_view_fills_in_from_its_twins_mirrored_drawings_too() {
    // The right eye is left out of the front view: there it is filled in
    // from its nodes at yaw ±90, the one at −90 its twin's side drawing mirrored.
    let (views, mut shapes) = face_and_eyes();
    shapes[2].drawings[0] = None;
    let paint = PaintOrder {
        views: vec![vec![0, 1], vec![2, 0, 1]],
        ..order(true)
    };
    let space = OrientationSpace::build_ordered(&views, &shapes, &paint).unwrap();
    for yaw in [-150.0, -90.0, -45.0, 0.0, 45.0, 90.0, 180.0] {
        let pose = pose_model(&space, Orientation::from_degrees(10.0, yaw));
        assert!(
            pose.shapes
                .iter()
                .all(|s| s.points.iter().all(|p| p.is_finite()))
        );
    }
    assert!(!pose_model(&space, Orientation::FRONT).shapes[2].visible());
    let other_side = pose_model(&space, Orientation::from_degrees(0.0, -90.0));
    assert!(
        other_side.shapes[2].visible(),
        "the right eye is the left's mirror"
    );
}
