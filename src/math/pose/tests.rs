//! The pose's unit tests: hand-computed blends and contours along paths
//! between key views (the depths and orders: `tests_order.rs`), and the
//! helpers both files build their models with.

use super::*;
use crate::math::orientation_space::{KeyDrawing, NodeKind, ShapeViews};
use crate::math::paint_order::PaintOrder;
use crate::math::polygon::signed_area;
use std::f64::consts::TAU;

/// Error allowed in model units (the test models are about 2 units wide).
pub(super) const TOLERANCE: f64 = 1e-9;
const N: usize = 64;

pub(super) fn ellipse(a: f64, b: f64, center: DVec2) -> Vec<DVec2> {
    (0..N)
        .map(|i| {
            let t = TAU * i as f64 / N as f64;
            center + DVec2::new(a * t.cos(), b * t.sin())
        })
        .collect()
}

/// An asymmetric blob: an ellipse with a bump on its right side.
fn blob(center: DVec2) -> Vec<DVec2> {
    (0..N)
        .map(|i| {
            let t = TAU * i as f64 / N as f64;
            let r = 1.0 + 0.4 * (-(t * t) * 4.0).exp();
            center + DVec2::new(r * t.cos(), 0.6 * r * t.sin())
        })
        .collect()
}

pub(super) fn drawn(points: Vec<DVec2>) -> Option<KeyDrawing> {
    Some(KeyDrawing {
        points,
        hidden: false,
    })
}

pub(super) fn shape(drawings: Vec<Option<KeyDrawing>>) -> ShapeViews {
    ShapeViews {
        variants: Vec::new(),
        drawings,
        symmetric: false,
        anchored: true,
        closed: true,
        opaque: true,
    }
}

pub(super) fn max_distance(a: &[DVec2], b: &[DVec2]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| p.distance(*q))
        .fold(0.0, f64::max)
}

pub(super) fn three_views() -> Vec<Orientation> {
    vec![
        Orientation::from_degrees(0.0, 0.0),
        Orientation::from_degrees(0.0, 90.0),
        Orientation::from_degrees(90.0, 0.0),
    ]
}

#[test]
fn key_views_reproduce_their_drawings() {
    let views = three_views();
    let body = shape(vec![
        drawn(blob(DVec2::ZERO)),
        drawn(ellipse(1.5, 0.6, DVec2::new(0.2, 0.0))),
        drawn(ellipse(1.0, 1.5, DVec2::new(0.0, -0.2))),
    ]);
    let eye = shape(vec![
        drawn(ellipse(0.1, 0.1, DVec2::new(0.5, 0.2))),
        drawn(ellipse(0.05, 0.1, DVec2::new(-1.0, 0.25))),
        None,
    ]);
    let space = OrientationSpace::build(&views, &[body.clone(), eye.clone()]).unwrap();
    for (k, view) in views.iter().enumerate() {
        let pose = pose_model(&space, *view);
        for (s, input) in [&body, &eye].iter().enumerate() {
            if let Some(d) = &input.drawings[k] {
                assert!(
                    max_distance(&pose.shapes[s].points, &d.points) < TOLERANCE,
                    "shape {s} at view {k}"
                );
                assert!(pose.shapes[s].visible());
            }
        }
    }
    // The eye is absent from the top view, so hidden there, shown at front.
    assert!(!pose_model(&space, views[2]).shapes[1].visible());
    assert_eq!(pose_model(&space, views[0]).draw_order, vec![0, 1]);
}

#[test]
fn a_front_view_alone_turned_halfway_round_is_its_mirror() {
    let front = blob(DVec2::new(0.3, 0.1));
    let space =
        OrientationSpace::build(&[Orientation::FRONT], &[shape(vec![drawn(front.clone())])])
            .unwrap();
    let back = pose_model(&space, Orientation::from_degrees(0.0, 180.0));
    let mirrored: Vec<DVec2> = front.iter().map(|p| DVec2::new(-p.x, p.y)).collect();
    // Same point set (it is re-indexed to stay counter-clockwise).
    for p in &mirrored {
        let nearest = back.shapes[0]
            .points
            .iter()
            .map(|q| q.distance(*p))
            .fold(f64::INFINITY, f64::min);
        assert!(nearest < TOLERANCE, "{p} missing from the back view");
    }
    assert!(signed_area(&back.shapes[0].points) > 0.0);
    // −180° is the same orientation as +180°.
    let other = pose_model(&space, Orientation::from_degrees(0.0, -180.0));
    assert!(max_distance(&other.shapes[0].points, &back.shapes[0].points) < TOLERANCE);
}

#[test]
fn interpolation_is_continuous_across_the_yaw_seam() {
    let views = three_views();
    let s = shape(vec![
        drawn(blob(DVec2::ZERO)),
        drawn(ellipse(1.5, 0.6, DVec2::ZERO)),
        drawn(ellipse(1.0, 1.5, DVec2::ZERO)),
    ]);
    let space = OrientationSpace::build(&views, &[s]).unwrap();
    for pitch in [-60.0, 0.0, 30.0] {
        let a = pose_model(&space, Orientation::from_degrees(pitch, 179.999));
        let b = pose_model(&space, Orientation::from_degrees(pitch, -179.999));
        assert!(
            max_distance(&a.shapes[0].points, &b.shapes[0].points) < 1e-3,
            "seam at pitch {pitch}"
        );
    }
}

#[test]
fn derived_views_are_generated() {
    let space = OrientationSpace::build(
        &three_views(),
        &[shape(vec![drawn(blob(DVec2::ZERO)), None, None])],
    )
    .unwrap();
    let base: Vec<_> = space.nodes().iter().filter(|n| !n.seam_copy).collect();
    let count = |kind: NodeKind| base.iter().filter(|n| n.kind == kind).count();
    assert_eq!(count(NodeKind::Reverse), 3, "back, other side and bottom");
    assert_eq!(
        count(NodeKind::PoleRotation),
        70,
        "35 extra yaws at each pole"
    );
    assert_eq!(space.nodes().len(), 3 * base.len());
}

#[test]
fn a_circle_keeps_its_size_everywhere() {
    // A circle drawn in three views must stay that circle at any orientation:
    // any twist in the correspondence would shrink it.
    let views = three_views();
    let circle = || drawn(ellipse(1.0, 1.0, DVec2::ZERO));
    let space =
        OrientationSpace::build(&views, &[shape(vec![circle(), circle(), circle()])]).unwrap();
    let reference = signed_area(&ellipse(1.0, 1.0, DVec2::ZERO));
    for pitch in (-90..=90).step_by(15) {
        for yaw in (-180..180).step_by(20) {
            let pose = pose_model(&space, Orientation::from_degrees(pitch as f64, yaw as f64));
            let area = signed_area(&pose.shapes[0].points);
            assert!(area > 0.97 * reference, "area {area} at ({pitch}, {yaw})");
        }
    }
}

#[test]
fn a_side_view_is_reversed_rather_than_mirrored() {
    // At pitch 0 the reverse of yaw 90 is yaw −90, where the mirror would go:
    // the exact reverse wins, for symmetric and other shapes alike.
    let views = vec![Orientation::FRONT, Orientation::from_degrees(0.0, 90.0)];
    let s = ShapeViews {
        variants: Vec::new(),
        drawings: vec![
            drawn(ellipse(0.6, 0.6, DVec2::ZERO)),
            drawn(blob(DVec2::ZERO)),
        ],
        symmetric: true,
        anchored: true,
        closed: true,
        opaque: true,
    };
    let space = OrientationSpace::build(&views, &[s]).unwrap();
    assert!(!space.nodes().iter().any(|n| n.kind == NodeKind::Mirror));
}

#[test]
fn symmetric_shapes_gain_mirrored_views() {
    let views = vec![Orientation::FRONT, Orientation::from_degrees(0.0, 60.0)];
    let side = blob(DVec2::ZERO);
    let s = ShapeViews {
        variants: Vec::new(),
        drawings: vec![drawn(ellipse(0.6, 0.6, DVec2::ZERO)), drawn(side.clone())],
        symmetric: true,
        anchored: true,
        closed: true,
        opaque: true,
    };
    let space = OrientationSpace::build(&views, &[s]).unwrap();
    assert!(space.nodes().iter().any(|n| n.kind == NodeKind::Mirror));
    let pose = pose_model(&space, Orientation::from_degrees(0.0, -60.0));
    for p in side.iter().map(|p| DVec2::new(-p.x, p.y)) {
        let nearest = pose.shapes[0]
            .points
            .iter()
            .map(|q| q.distance(p))
            .fold(f64::INFINITY, f64::min);
        assert!(nearest < TOLERANCE);
    }
}

#[test]
fn hidden_shapes_switch_halfway_and_keep_their_own_geometry() {
    let views = vec![Orientation::FRONT, Orientation::from_degrees(0.0, 90.0)];
    let shown = shape(vec![
        drawn(ellipse(1.0, 1.0, DVec2::ZERO)),
        drawn(ellipse(1.0, 1.0, DVec2::ZERO)),
    ]);
    let partly = shape(vec![drawn(ellipse(0.2, 0.2, DVec2::new(0.5, 0.0))), None]);
    let space = OrientationSpace::build(&views, &[shown, partly]).unwrap();
    assert!(pose_model(&space, Orientation::from_degrees(0.0, 40.0)).shapes[1].visible());
    assert!(!pose_model(&space, Orientation::from_degrees(0.0, 50.0)).shapes[1].visible());
    // At the side view it is hidden, but its geometry is its own small disc.
    let side = pose_model(&space, Orientation::from_degrees(0.0, 90.0));
    let area = signed_area(&side.shapes[1].points);
    let own = signed_area(&ellipse(0.2, 0.2, DVec2::ZERO));
    assert!((area / own - 1.0).abs() < 0.05, "area {area} vs {own}");
}

#[test]
fn any_number_of_views_at_any_orientation_reproduce_their_drawings() {
    let views = vec![
        Orientation::from_degrees(-20.0, 10.0),
        Orientation::from_degrees(35.0, 120.0),
        Orientation::from_degrees(-70.0, -100.0),
        Orientation::from_degrees(10.0, 200.0), // wraps to −160°
    ];
    let drawings: Vec<_> = (0..views.len())
        .map(|k| {
            drawn(ellipse(
                1.0 + 0.2 * k as f64,
                0.7,
                DVec2::new(0.1 * k as f64, 0.0),
            ))
        })
        .collect();
    let space = OrientationSpace::build(&views, &[shape(drawings.clone())]).unwrap();
    for (view, drawing) in views.iter().zip(&drawings) {
        let pose = pose_model(&space, *view);
        let expected = &drawing.as_ref().unwrap().points;
        assert!(
            max_distance(&pose.shapes[0].points, expected) < TOLERANCE,
            "{view:?}"
        );
    }
}

#[test]
fn above_the_views_a_shape_keeps_its_drawing_and_its_place_goes_on_no_farther_than_the_reach() {
    // Views at pitch 0 and 30 only: pitch 50 lies 20° above the hull.
    let views = vec![Orientation::FRONT, Orientation::from_degrees(30.0, 90.0)];
    let front = ellipse(1.0, 0.5, DVec2::new(0.2, 0.0));
    let side = ellipse(0.5, 1.0, DVec2::new(0.0, 0.3));
    let space = OrientationSpace::build(
        &views,
        &[shape(vec![drawn(front.clone()), drawn(side.clone())])],
    )
    .unwrap();
    // The drawn views lie on one line of the (yaw, pitch) plane, front
    // (0, 0) and side (π/2, π/6): from 20° below the side view to the side
    // view the blend goes from (1 − t)·front + t·side, t = 14/15, to the
    // side; 20° above it the centre's residual goes on as far,
    // (2 − t)·side's − (1 − t)·front's, placed by the anchor there.
    let t = 14.0 / 15.0;
    let anchor = space.anchor(0).position;
    let residual = |o: Orientation, centre: DVec2| centre - o.basis().project(anchor);
    let (side_view, up) = (views[1], Orientation::from_degrees(50.0, 90.0));
    let expected_centre = up.basis().project(anchor)
        + residual(side_view, DVec2::new(0.0, 0.3)) * (2.0 - t)
        - residual(views[0], DVec2::new(0.2, 0.0)) * (1.0 - t);
    let above = pose_model(&space, up);
    let posed = &above.shapes[0];
    assert!(
        (posed.center - expected_centre).length() < 1e-9,
        "{:?}",
        posed.center
    );
    // The shape itself is the side view's drawing.
    let offsets: Vec<DVec2> = posed.points.iter().map(|p| *p - posed.center).collect();
    let drawn_offsets: Vec<DVec2> = side.iter().map(|p| *p - DVec2::new(0.0, 0.3)).collect();
    assert!(max_distance(&offsets, &drawn_offsets) < 1e-9);
    // Farther up, still finite.
    let high = pose_model(&space, Orientation::from_degrees(80.0, 90.0));
    assert!(high.shapes[0].points.iter().all(|p| p.is_finite()));
    let at_edge = pose_model(&space, side_view);
    assert!(max_distance(&at_edge.shapes[0].points, &side) < 1e-9);
}

#[test]
fn updating_one_shape_equals_building_everything_again() {
    let views = three_views();
    let a = shape(vec![
        drawn(blob(DVec2::ZERO)),
        drawn(ellipse(1.5, 0.6, DVec2::ZERO)),
        None,
    ]);
    let b = shape(vec![
        drawn(ellipse(0.3, 0.3, DVec2::new(0.5, 0.2))),
        None,
        drawn(ellipse(0.3, 0.2, DVec2::ZERO)),
    ]);
    let mut space = OrientationSpace::build(&views, &[a.clone(), b.clone()]).unwrap();
    let edited = shape(vec![
        drawn(ellipse(0.4, 0.2, DVec2::new(0.6, 0.1))),
        None,
        drawn(ellipse(0.3, 0.3, DVec2::ZERO)),
    ]);
    space
        .update(
            &views,
            &[a.clone(), edited.clone()],
            &PaintOrder::default(),
            &[1],
        )
        .unwrap();
    let fresh = OrientationSpace::build(&views, &[a.clone(), edited.clone()]).unwrap();
    assert_eq!(space.bounding_sphere(), fresh.bounding_sphere());
    for pitch in [-60.0, 0.0, 45.0] {
        for yaw in [-150.0, 10.0, 100.0] {
            let o = Orientation::from_degrees(pitch, yaw);
            assert_eq!(
                pose_model(&space, o),
                pose_model(&fresh, o),
                "({pitch}, {yaw})"
            );
        }
    }
    // A change of layout (a symmetric shape adds mirrored views) rebuilds it all.
    let symmetric = ShapeViews {
        variants: Vec::new(),
        symmetric: true,
        anchored: true,
        ..edited
    };
    space
        .update(
            &views,
            &[a.clone(), symmetric.clone()],
            &PaintOrder::default(),
            &[1],
        )
        .unwrap();
    let fresh = OrientationSpace::build(&views, &[a, symmetric]).unwrap();
    assert_eq!(space.nodes().len(), fresh.nodes().len());
    let o = Orientation::from_degrees(20.0, -45.0);
    assert_eq!(pose_model(&space, o), pose_model(&fresh, o));
}

#[test]
fn normals_are_central_differences_with_the_ends_wrapped_or_one_sided() {
    let reference = |points: &[DVec2], closed: bool, i: usize| {
        let n = points.len() as i64;
        let at = |k: i64| {
            let k = if closed {
                k.rem_euclid(n)
            } else {
                k.clamp(0, n - 1)
            };
            points[k as usize]
        };
        let d = at(i as i64 + 1) - at(i as i64 - 1);
        DVec2::new(d.y, -d.x).try_normalize().unwrap_or(DVec2::ZERO)
    };
    for n in 1..6 {
        let points: Vec<DVec2> = (0..n)
            .map(|k| DVec2::new((k * k) as f64 * 0.3, (k as f64 * 1.7).sin()))
            .collect();
        for closed in [true, false] {
            let normals = polyline_normals(&points, closed);
            assert_eq!(normals.len(), n);
            for (i, got) in normals.iter().enumerate() {
                assert_eq!(*got, reference(&points, closed, i), "n {n} {closed} at {i}");
            }
        }
    }
}

#[test]
fn normals_of_a_ccw_square_point_outward() {
    let square = [
        DVec2::new(0.0, 0.0),
        DVec2::new(1.0, 0.0),
        DVec2::new(1.0, 1.0),
        DVec2::new(0.0, 1.0),
    ];
    let normals = polyline_normals(&square, true);
    for (p, n) in square.iter().zip(&normals) {
        assert!(n.dot(*p - DVec2::splat(0.5)) > 0.0);
    }
}
