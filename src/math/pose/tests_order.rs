//! The pose's unit tests of depth and paint order: anchors, drawn orders
//! that disagree, parts, anchorless shapes and overlap rules, checked
//! along paths between key views.

use super::tests::{TOLERANCE, drawn, ellipse, max_distance, shape, three_views};
use super::*;
use crate::math::orientation_space::NodeKind;
use crate::math::paint_order::{ORDER_MARGIN, PaintOrder};

#[test]
fn depth_order_flips_between_front_and_back() {
    // Two discs; the side view puts disc 1 nearer the front (image x = −z).
    let views = vec![Orientation::FRONT, Orientation::from_degrees(0.0, 90.0)];
    let disc = |x: f64, side_x: f64| {
        shape(vec![
            drawn(ellipse(0.5, 0.5, DVec2::new(x, 0.0))),
            drawn(ellipse(0.5, 0.5, DVec2::new(side_x, 0.0))),
        ])
    };
    let space = OrientationSpace::build(&views, &[disc(0.0, 0.5), disc(0.3, -0.5)]).unwrap();
    assert_eq!(
        pose_model(&space, Orientation::FRONT).draw_order,
        vec![0, 1]
    );
    assert_eq!(
        pose_model(&space, Orientation::from_degrees(0.0, 180.0)).draw_order,
        vec![1, 0]
    );
    assert!((space.anchor(1).position.z - 0.5).abs() < TOLERANCE);
}

/// Two overlapping discs in a front and a side view, each view with the
/// drawn order given (indices back to front, empty: none).
fn disagreeing_discs(front: Vec<usize>, side: Vec<usize>) -> OrientationSpace {
    // Front: A at x = 0.1, B at x = −0.1. Side (image x = −z): A at 0.1,
    // B at −0.2. Anchors: A (0.1, 0, −0.1), B (−0.1, 0, 0.2).
    let views = vec![Orientation::FRONT, Orientation::from_degrees(0.0, 90.0)];
    let disc = |front_x: f64, side_x: f64| {
        shape(vec![
            drawn(ellipse(0.5, 0.5, DVec2::new(front_x, 0.0))),
            drawn(ellipse(0.5, 0.5, DVec2::new(side_x, 0.0))),
        ])
    };
    let paint = PaintOrder {
        views: vec![front, side],
        ..PaintOrder::default()
    };
    OrientationSpace::build_ordered(&views, &[disc(0.1, 0.1), disc(-0.1, -0.2)], &paint).unwrap()
}

#[test]
fn two_views_that_disagree_on_a_pair_swap_it_once_where_computed() {
    // Anchor depths (z at the front, x at the side): A −0.1 / 0.1, B 0.2 / −0.1.
    // Between the views (pitch 0) the blend is linear in yaw, w = yaw / 90°,
    // and D_B − D_A = (1 − w)·Δ₀ + w·Δ₁ with Δ at each view after the
    // corrections: a drawing that agrees with the anchors keeps them
    // (front "A, B": Δ₀ = 0.3; side "B, A": Δ₁ = −0.2); one that
    // disagrees is corrected to the margin ε (front "B, A": Δ₀ = −ε; side
    // "A, B": Δ₁ = +ε). The pair swaps at w* = Δ₀ / (Δ₀ − Δ₁), or never.
    let e = ORDER_MARGIN;
    let cases: [(Vec<usize>, Vec<usize>, f64, f64); 5] = [
        (vec![0, 1], vec![1, 0], 0.3, -0.2),
        (vec![], vec![], 0.3, -0.2),
        (vec![1, 0], vec![0, 1], -e, e),
        (vec![0, 1], vec![0, 1], 0.3, e),
        (vec![1, 0], vec![1, 0], -e, -0.2),
    ];
    for (front, side, d0, d1) in cases {
        let label = format!("front {front:?}, side {side:?}");
        let space = disagreeing_discs(front, side);
        let b_in_front = |yaw: f64| {
            pose_model(&space, Orientation::from_degrees(0.0, yaw)).draw_order == vec![0, 1]
        };
        assert_eq!(b_in_front(0.0), d0 > 0.0, "{label} at the front");
        assert_eq!(b_in_front(90.0), d1 > 0.0, "{label} at the side");
        let swaps = (0..900)
            .filter(|&i| b_in_front(i as f64 * 0.1) != b_in_front((i + 1) as f64 * 0.1))
            .map(|i| i as f64 * 0.1)
            .collect::<Vec<_>>();
        if d0.signum() == d1.signum() {
            assert!(swaps.is_empty(), "{label}: views agree, swaps at {swaps:?}");
        } else {
            let expected = 90.0 * d0 / (d0 - d1);
            assert_eq!(swaps.len(), 1, "{label}: swaps at {swaps:?}");
            assert!(
                (swaps[0] - expected).abs() <= 0.1,
                "{label}: {swaps:?} vs {expected}"
            );
        }
    }
}

#[test]
fn a_part_moves_on_one_anchor_and_keeps_its_order_at_every_orientation() {
    // An eye: white, iris, pupil (a part), on a face; drawn front and side,
    // with its parts at slightly different places in each view.
    let views = three_views();
    let face = shape(vec![
        drawn(ellipse(1.0, 1.2, DVec2::ZERO)),
        drawn(ellipse(0.9, 1.2, DVec2::ZERO)),
        drawn(ellipse(1.0, 0.9, DVec2::ZERO)),
    ]);
    let part = |r: f64, front: DVec2, side: DVec2| {
        shape(vec![
            drawn(ellipse(r, r, front)),
            drawn(ellipse(r * 0.5, r, side)),
            None,
        ])
    };
    let white = part(0.3, DVec2::new(0.4, 0.3), DVec2::new(-0.8, 0.3));
    let iris = part(0.2, DVec2::new(0.42, 0.3), DVec2::new(-0.85, 0.31));
    let pupil = part(0.1, DVec2::new(0.43, 0.29), DVec2::new(-0.86, 0.3));
    let paint = PaintOrder {
        least_overlap_swaps: false,
        mirror: None,
        part_parents: vec![None],
        shape_parts: vec![None, Some(0), Some(0), Some(0)],
        views: vec![vec![0, 1, 2, 3], vec![0, 1, 2, 3], vec![0]],
    };
    let shapes = [face, white.clone(), iris.clone(), pupil.clone()];
    let space = OrientationSpace::build_ordered(&views, &shapes, &paint).unwrap();
    let shared = space.anchor(1).position;
    assert_eq!(space.anchor(2).position, shared);
    assert_eq!(space.anchor(3).position, shared);
    // Key views reproduce the drawings exactly.
    for (k, view) in views.iter().enumerate() {
        let pose = pose_model(&space, *view);
        for (s, input) in shapes.iter().enumerate() {
            if let Some(d) = &input.drawings[k] {
                assert!(max_distance(&pose.shapes[s].points, &d.points) < TOLERANCE);
            }
        }
    }
    // The part's drawn order at every orientation (a reverse view
    // reverses the model, not the stacking inside a part), drawn together.
    assert_eq!(pose_model(&space, views[0]).draw_order, vec![0, 1, 2, 3]);
    assert_eq!(pose_model(&space, views[1]).draw_order, vec![0, 1, 2, 3]);
    for pitch in (-80..=80).step_by(10) {
        for yaw in (-180..180).step_by(5) {
            let pose = pose_model(&space, Orientation::from_degrees(pitch as f64, yaw as f64));
            let inner: Vec<usize> = pose.draw_order.iter().copied().filter(|&s| s > 0).collect();
            if inner.len() == 3 {
                assert_eq!(inner, [1, 2, 3], "({pitch}, {yaw})");
            }
            let at: Vec<usize> = inner
                .iter()
                .filter_map(|s| pose.draw_order.iter().position(|x| x == s))
                .collect();
            assert!(
                at.windows(2).all(|w| w[1] == w[0] + 1),
                "({pitch}, {yaw}): {:?}",
                pose.draw_order
            );
        }
    }
}

#[test]
fn an_anchorless_shape_moves_by_its_drawn_centres_alone() {
    // Drawn at x = 1 from the front and x = 0.5 from the side: an anchored
    // shape would solve a 3D point (x = 1, z = −0.5) and swing out between
    // the views; an anchorless one slides linearly from one centre to the other.
    let views = vec![
        Orientation::from_degrees(0.0, 0.0),
        Orientation::from_degrees(0.0, 90.0),
    ];
    let mut ear = shape(vec![
        drawn(ellipse(0.2, 0.4, DVec2::new(1.0, 1.0))),
        drawn(ellipse(0.2, 0.4, DVec2::new(0.5, 1.0))),
    ]);
    ear.anchored = false;
    let space = OrientationSpace::build(&views, &[ear]).unwrap();
    assert_eq!(space.anchor(0).position, crate::math::DVec3::ZERO);
    for (yaw, x) in [(0.0, 1.0), (90.0, 0.5)] {
        let pose = pose_model(&space, Orientation::from_degrees(0.0, yaw));
        assert!((pose.shapes[0].center - DVec2::new(x, 1.0)).length() < TOLERANCE);
        assert!(
            pose.shapes[0].depth.abs() < TOLERANCE,
            "depth 0 without an anchor"
        );
    }
    // Half-way, the centre is the weighted mean of the two drawn centres
    // (the blend there reads the two key nodes only).
    let at = Orientation::from_degrees(0.0, 45.0);
    let nodes = space.nodes();
    let mut expected = DVec2::ZERO;
    for (n, w) in space.blend_at(at).entries() {
        match nodes[n % nodes.len()].kind {
            NodeKind::Key(0) => expected += w * DVec2::new(1.0, 1.0),
            NodeKind::Key(1) => expected += w * DVec2::new(0.5, 1.0),
            kind => assert!(w < 1e-12, "weight {w} on a {kind:?} node"),
        }
    }
    let pose = pose_model(&space, at);
    assert!(
        (pose.shapes[0].center - expected).length() < 1e-9,
        "{:?} vs {expected:?}",
        pose.shapes[0].center
    );
    assert!(expected.x > 0.5 && expected.x < 1.0);
}

#[test]
fn an_overlap_rule_flips_the_order_only_inside_its_region() {
    use crate::math::orientation_region::OrientationRegion;
    use crate::math::view_rules::{OverlapRule, ViewRules};
    // Two overlapping discs; drawn 0.3 right of the first in both views, the
    // second's anchor lies at z = −0.3, behind the first from the front.
    let views = vec![
        Orientation::from_degrees(0.0, 0.0),
        Orientation::from_degrees(0.0, 90.0),
    ];
    let back = shape(vec![
        drawn(ellipse(0.5, 0.5, DVec2::ZERO)),
        drawn(ellipse(0.5, 0.5, DVec2::ZERO)),
    ]);
    let front = shape(vec![
        drawn(ellipse(0.5, 0.5, DVec2::new(0.3, 0.0))),
        drawn(ellipse(0.5, 0.5, DVec2::new(0.3, 0.0))),
    ]);
    let space = OrientationSpace::build(&views, &[back, front]).unwrap();
    let region = OrientationRegion::polygon(&[
        DVec2::new(-20.0, -30.0),
        DVec2::new(20.0, -30.0),
        DVec2::new(20.0, 30.0),
        DVec2::new(-20.0, 30.0),
    ]);
    let rules = ViewRules {
        overlaps: vec![OverlapRule {
            front: 1,
            behind: 0,
            region,
        }],
        ..ViewRules::default()
    };
    let order_at = |yaw: f64, rules: &ViewRules| {
        let mut pose = ModelPose::default();
        pose_model_with_rules_into(
            &space,
            rules,
            Orientation::from_degrees(0.0, yaw),
            &mut pose,
        );
        pose.draw_order
    };
    let plain = ViewRules::default();
    for yaw in [0.0, 10.0, 45.0, 80.0] {
        let unruled = order_at(yaw, &plain);
        let ruled = order_at(yaw, &rules);
        if yaw < 20.0 {
            assert_eq!(ruled, vec![0, 1], "inside the region at yaw {yaw}");
        } else {
            assert_eq!(ruled, unruled, "outside the region at yaw {yaw}");
        }
    }
    // Without the rule the anchors put shape 1 behind at yaw 0.
    assert_eq!(order_at(0.0, &plain), vec![1, 0]);
}
