//! The drawn order's unit tests, against hand-computed orders and depths.

use super::drawing_overlap::segments_touch;
use super::*;
use crate::math::DVec2;
use crate::math::polygon::winding_number;

const TOLERANCE: f64 = 1e-12;

fn close(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < TOLERANCE)
}

#[test]
fn pool_adjacent_violators_pools_decreasing_runs_into_their_means() {
    let cases: &[(&[f64], &[f64])] = &[
        (&[], &[]),
        (&[1.0, 2.0, 3.0], &[1.0, 2.0, 3.0]),
        (&[1.0, 3.0, 2.0], &[1.0, 2.5, 2.5]),
        (&[3.0, 2.0, 1.0], &[2.0, 2.0, 2.0]),
        // 4 3 pool to 3.5, then 3.5 3.5 0 pool to 7/3.
        (
            &[4.0, 3.0, 0.0, 5.0],
            &[7.0 / 3.0, 7.0 / 3.0, 7.0 / 3.0, 5.0],
        ),
        (
            &[0.0, 5.0, 1.0, 2.0, 6.0],
            &[0.0, 8.0 / 3.0, 8.0 / 3.0, 8.0 / 3.0, 6.0],
        ),
    ];
    for (input, expected) in cases {
        let got = isotonic_non_decreasing(input);
        assert!(
            close(&got, expected),
            "{input:?} → {got:?}, expected {expected:?}"
        );
    }
}

#[test]
fn corrections_are_zero_when_the_order_already_holds_and_minimal_otherwise() {
    let margin = 0.1;
    // Already increasing by more than the margin: nothing changes.
    assert!(close(
        &order_corrections(&[0.0, 1.0, 5.0], margin),
        &[0.0, 0.0, 0.0]
    ));
    // Two in the wrong order meet in the middle, a margin apart.
    assert!(close(
        &order_corrections(&[1.0, 0.0], margin),
        &[-0.55, 0.55]
    ));
    // Equal depths are spread by the margin about their mean.
    assert!(close(
        &order_corrections(&[2.0, 2.0, 2.0], margin),
        &[-0.1, 0.0, 0.1]
    ));
    // Every corrected sequence increases by at least the margin.
    let depths = [3.0, -1.0, 0.5, 0.5, 7.0, 2.0];
    let corrected: Vec<f64> = depths
        .iter()
        .zip(order_corrections(&depths, margin))
        .map(|(d, c)| d + c)
        .collect();
    assert!(
        corrected
            .windows(2)
            .all(|w| w[1] - w[0] >= margin - TOLERANCE),
        "{corrected:?}"
    );
}

#[test]
fn a_linear_extension_keeps_every_pair_and_otherwise_follows_the_keys() {
    // 3 must precede 0; the rest by key.
    let order = linear_extension(&[0.0, 1.0, 2.0, 3.0], &[(3, 0)]);
    assert_eq!(order, vec![1, 2, 3, 0]);
    // A chain against the keys.
    assert_eq!(
        linear_extension(&[0.0, 1.0, 2.0], &[(2, 1), (1, 0)]),
        vec![2, 1, 0]
    );
    // A cycle is broken at the smallest key; every item appears once.
    let order = linear_extension(&[5.0, 1.0, 3.0], &[(0, 1), (1, 2), (2, 0)]);
    assert_eq!(order, vec![1, 2, 0]);
}

fn square(x: f64, y: f64, side: f64) -> Vec<DVec2> {
    let n = 40;
    (0..n)
        .map(|i| {
            let t = i as f64 / n as f64 * 4.0;
            let (edge, f) = (t.floor(), t.fract());
            let p = match edge as i32 {
                0 => DVec2::new(f, 0.0),
                1 => DVec2::new(1.0, f),
                2 => DVec2::new(1.0 - f, 1.0),
                _ => DVec2::new(0.0, 1.0 - f),
            };
            DVec2::new(x, y) + p * side
        })
        .collect()
}

/// Closed drawings, each shown in the one key view.
fn shown_in_one_view(drawings: &[Vec<DVec2>]) -> Vec<Vec<Option<ShownDrawing<'_>>>> {
    drawings
        .iter()
        .map(|d| vec![ShownDrawing::new(d, true)])
        .collect()
}

#[test]
fn overlap_is_shared_area_or_a_crossing() {
    let a = square(0.0, 0.0, 1.0);
    assert!(drawings_overlap(&a, true, &square(0.5, 0.5, 1.0), true));
    assert!(
        drawings_overlap(&a, true, &square(0.2, 0.2, 0.3), true),
        "inside"
    );
    assert!(
        !drawings_overlap(&a, true, &square(1.5, 0.0, 1.0), true),
        "apart"
    );
    assert!(
        !drawings_overlap(&a, true, &square(1.05, 1.05, 1.0), true),
        "corners near"
    );
    // A thin bar across the square's middle, its samples all outside it.
    let bar = [DVec2::new(-0.5, 0.5), DVec2::new(1.5, 0.5)];
    assert!(drawings_overlap(&a, true, &bar, false), "a stroke across");
    let beside = [DVec2::new(1.5, 0.0), DVec2::new(1.5, 1.0)];
    assert!(!drawings_overlap(&a, true, &beside, false));
}

/// The segments of a polyline (closed: the last point joins the first).
fn segments(p: &[DVec2], closed: bool) -> impl Iterator<Item = (DVec2, DVec2)> + '_ {
    let n = p.len();
    let count = if closed { n } else { n.saturating_sub(1) };
    (0..count).map(move |i| (p[i], p[(i + 1) % n]))
}

/// The overlap test as it was, every sample and every segment pair: the
/// reference the grid and one-sample version must agree with.
fn overlap_by_brute_force(a: &[DVec2], a_closed: bool, b: &[DVec2], b_closed: bool) -> bool {
    let inside = |points: &[DVec2], polygon: &[DVec2]| {
        points.iter().any(|p| winding_number(polygon, *p) != 0)
    };
    let crossing = segments(a, a_closed)
        .any(|(p, q)| segments(b, b_closed).any(|(r, s)| segments_touch(p, q, r, s)));
    (b_closed && inside(a, b)) || (a_closed && inside(b, a)) || crossing
}

#[test]
fn the_fast_overlap_test_agrees_with_brute_force() {
    // Wobbly closed blobs and open strokes of 3–300 samples, at random
    // places and sizes: apart, crossing, nested, touching boxes.
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut random = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let blob = |random: &mut dyn FnMut() -> f64| {
        let n = 3 + (random() * 300.0) as usize;
        let centre = DVec2::new(random() * 4.0, random() * 4.0);
        let radius = 0.1 + random() * 2.0;
        let (k, wobble, phase) = ((random() * 6.0).floor(), random() * 0.6, random() * 6.3);
        let points: Vec<DVec2> = (0..n)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                let r = radius * (1.0 + wobble * (k * t + phase).sin());
                centre + r * DVec2::new(t.cos(), t.sin())
            })
            .collect();
        (points, random() < 0.8)
    };
    let (mut overlapping, mut apart) = (0, 0);
    for _ in 0..3000 {
        let (a, a_closed) = blob(&mut random);
        let (b, b_closed) = blob(&mut random);
        let expected = overlap_by_brute_force(&a, a_closed, &b, b_closed);
        assert_eq!(
            drawings_overlap(&a, a_closed, &b, b_closed),
            expected,
            "{a:?} {b:?}"
        );
        if expected {
            overlapping += 1;
        } else {
            apart += 1;
        }
    }
    assert!(
        overlapping > 300 && apart > 300,
        "{overlapping} overlapping, {apart} apart"
    );
}

#[test]
fn parts_sort_as_units_and_keep_their_members_together() {
    // Shapes 0, 1 in part 0; shape 2 on its own; one node, no corrections.
    let order = PaintOrder {
        least_overlap_swaps: false,
        mirror: None,
        part_parents: vec![None],
        shape_parts: vec![Some(0), Some(0), None],
        views: vec![],
    };
    let anchors = [
        DVec3::new(0.0, 0.0, 0.5),
        DVec3::new(0.0, 0.0, 0.5),
        DVec3::new(0.0, 0.0, 0.2),
        DVec3::new(0.0, 0.0, 0.5), // the part
    ];
    let shown = vec![vec![None]; 3];
    let nodes = [(Orientation::FRONT, NodeDepths::Key(0))];
    let depth_order = DepthOrder::build(&order, &[Orientation::FRONT], &shown, &anchors, &nodes);
    let mut depths = Vec::new();
    depth_order.blended_depths_into(&[(0, 1.0)], &mut depths);
    let mut scratch = SortScratch::default();
    let mut out = Vec::new();
    // Shape 2 (depth 0.2) is behind the part (0.5); the part's members keep file order.
    depth_order.draw_order_into(&depths, |_| true, &[], &mut scratch, &mut out);
    assert_eq!(out, vec![2, 0, 1]);
    depth_order.draw_order_into(&depths, |s| s != 0, &[], &mut scratch, &mut out);
    assert_eq!(out, vec![2, 1]);
}

#[test]
fn near_equal_depths_keep_file_order() {
    let order = PaintOrder::default();
    let shown = vec![vec![None]; 4];
    let anchors = [
        DVec3::new(0.0, 0.0, 1e-17),
        DVec3::ZERO,
        DVec3::new(0.0, 0.0, -0.5),
        DVec3::new(0.0, 0.0, -1.0),
    ];
    let nodes = [(Orientation::FRONT, NodeDepths::Key(0))];
    let depth_order = DepthOrder::build(&order, &[Orientation::FRONT], &shown, &anchors, &nodes);
    let mut depths = Vec::new();
    depth_order.blended_depths_into(&[(0, 1.0)], &mut depths);
    let mut out = Vec::new();
    // Shape 3 is hidden; 0 and 1 tie despite the noise, so file order holds.
    depth_order.draw_order_into(
        &depths,
        |s| s != 3,
        &[],
        &mut SortScratch::default(),
        &mut out,
    );
    assert_eq!(out, vec![2, 0, 1]);
}

#[test]
fn a_key_view_paints_overlapping_shapes_in_its_drawn_order_and_leaves_the_rest() {
    // Three unit squares: 0 and 1 overlap, 2 lies apart. The anchors put 0
    // in front of 1; the drawing paints 0 first (behind) and 2 before both.
    let drawings = [
        square(0.0, 0.0, 1.0),
        square(0.5, 0.0, 1.0),
        square(5.0, 0.0, 1.0),
    ];
    let shown = shown_in_one_view(&drawings);
    let anchors = [
        DVec3::new(0.0, 0.0, 0.3),
        DVec3::new(0.0, 0.0, 0.1),
        DVec3::new(0.0, 0.0, 0.7),
    ];
    let order = PaintOrder {
        views: vec![vec![2, 0, 1]],
        ..PaintOrder::default()
    };
    let back = Orientation::from_degrees(0.0, 180.0);
    let nodes = [
        (Orientation::FRONT, NodeDepths::Key(0)),
        (back, NodeDepths::Negated(0)),
    ];
    let depth_order = DepthOrder::build(&order, &[Orientation::FRONT], &shown, &anchors, &nodes);
    let mut depths = Vec::new();
    depth_order.blended_depths_into(&[(0, 1.0)], &mut depths);
    // 0 and 1 meet at their mean 0.2, a margin apart; 2 keeps its anchor depth.
    let m = ORDER_MARGIN;
    assert!(
        close(&depths, &[0.2 - m / 2.0, 0.2 + m / 2.0, 0.7]),
        "{depths:?}"
    );
    let mut out = Vec::new();
    let mut scratch = SortScratch::default();
    depth_order.draw_order_into(&depths, |_| true, &[], &mut scratch, &mut out);
    assert_eq!(out, vec![0, 1, 2]);
    // The reverse view (a seam copy's index too) paints in the reverse order.
    depth_order.blended_depths_into(&[(1 + 2, 1.0)], &mut depths);
    depth_order.draw_order_into(&depths, |_| true, &[], &mut scratch, &mut out);
    assert_eq!(out, vec![2, 1, 0]);
}

#[test]
fn a_reverse_view_reverses_the_model_but_keeps_the_stacking_inside_a_part() {
    // 0 and 1 (a part, anchored at 0.5) overlap; 2 (at 0.2) overlaps 0 and is drawn first.
    let drawings = [
        square(0.0, 0.0, 1.0),
        square(0.5, 0.0, 1.0),
        square(-0.5, 0.0, 1.0),
    ];
    let shown = shown_in_one_view(&drawings);
    let z = |z: f64| DVec3::new(0.0, 0.0, z);
    let anchors = [z(0.5), z(0.5), z(0.2), z(0.5)];
    let order = PaintOrder {
        least_overlap_swaps: false,
        mirror: None,
        part_parents: vec![None],
        shape_parts: vec![Some(0), Some(0), None],
        views: vec![vec![2, 0, 1]],
    };
    let nodes = [
        (Orientation::FRONT, NodeDepths::Key(0)),
        (
            Orientation::from_degrees(0.0, 180.0),
            NodeDepths::Negated(0),
        ),
    ];
    let depth_order = DepthOrder::build(&order, &[Orientation::FRONT], &shown, &anchors, &nodes);
    let (mut depths, mut out, mut scratch) = (Vec::new(), Vec::new(), SortScratch::default());
    depth_order.blended_depths_into(&[(0, 1.0)], &mut depths);
    depth_order.draw_order_into(&depths, |_| true, &[], &mut scratch, &mut out);
    assert_eq!(out, vec![2, 0, 1]);
    depth_order.blended_depths_into(&[(1, 1.0)], &mut depths);
    depth_order.draw_order_into(&depths, |_| true, &[], &mut scratch, &mut out);
    assert_eq!(out, vec![0, 1, 2], "the part behind, its stacking kept");
}

#[test]
fn the_overlap_memo_computes_each_pair_once_and_forgets_only_an_edited_shapes() {
    let mut memo = OverlapMemo::new(4, 2);
    let computed = std::cell::Cell::new(0);
    let ask = |memo: &mut OverlapMemo, view, a, b, answer| {
        memo.get(view, a, b, || {
            computed.set(computed.get() + 1);
            answer
        })
    };
    assert!(ask(&mut memo, 0, 1, 3, true));
    assert!(
        ask(&mut memo, 0, 3, 1, false),
        "{{1, 3}} is one pair, known"
    );
    assert!(!ask(&mut memo, 1, 1, 3, false), "views are apart");
    assert!(!ask(&mut memo, 0, 0, 2, false));
    memo.forget(3);
    assert!(!ask(&mut memo, 0, 1, 3, false), "3's pairs are asked again");
    assert!(!ask(&mut memo, 0, 0, 2, true), "0 and 2 are kept");
    assert_eq!(computed.get(), 4);
    assert!(memo.fits(4, 2) && !memo.fits(5, 2) && !memo.fits(4, 3));
}

/// The scene the remembered-build test edits: `count` squares drawn in
/// `views` key views, two nested parts, random anchors.
struct EditedScene {
    count: usize,
    views: usize,
    drawings: Vec<Vec<Vec<DVec2>>>,
    hidden: Vec<Vec<bool>>,
    keys: [Orientation; 3],
    nodes: Vec<(Orientation, NodeDepths)>,
    anchors: Vec<DVec3>,
    order: PaintOrder,
}

/// The remembered-build test's scene before any edit: 14 squares in 3
/// views, drawings then anchors drawn from `rng`.
fn edited_scene(rng: &mut crate::math::rng::Rng) -> EditedScene {
    let (count, views) = (14, 3);
    let drawings: Vec<Vec<Vec<DVec2>>> = (0..count)
        .map(|_| {
            (0..views)
                .map(|_| square(rng.unit() * 3.0, rng.unit() * 3.0, 0.5 + rng.unit()))
                .collect()
        })
        .collect();
    let hidden = vec![vec![false; views]; count];
    let keys = [
        Orientation::FRONT,
        Orientation::from_degrees(0.0, 90.0),
        Orientation::from_degrees(60.0, 0.0),
    ];
    let nodes: Vec<(Orientation, NodeDepths)> =
        (0..views).map(|k| (keys[k], NodeDepths::Key(k))).collect();
    let anchors: Vec<DVec3> = (0..count + 2)
        .map(|_| DVec3::new(rng.unit(), rng.unit(), rng.unit()))
        .collect();
    let order = PaintOrder {
        least_overlap_swaps: false,
        mirror: None,
        part_parents: vec![None, Some(0)],
        shape_parts: (0..count)
            .map(|s| [None, Some(0), Some(1)][s % 3])
            .collect(),
        views: (0..views)
            .map(|k| (0..count).map(|s| (s * (k + 3)) % count).collect())
            .collect(),
    };
    EditedScene {
        count,
        views,
        drawings,
        hidden,
        keys,
        nodes,
        anchors,
        order,
    }
}

/// Edits `scene` for `round` (by `round % 4`: moves a drawing, toggles a
/// drawing hidden, swaps two shapes in a drawn order, or moves a shape to
/// another part); returns the moved shape, whose pairs are to be forgotten.
fn edit_scene(
    scene: &mut EditedScene,
    rng: &mut crate::math::rng::Rng,
    round: usize,
) -> Option<usize> {
    let (count, views) = (scene.count, scene.views);
    match round % 4 {
        0 => {
            let s = rng.below(count);
            let k = rng.below(views);
            scene.drawings[s][k] = square(rng.unit() * 3.0, rng.unit() * 3.0, 1.0);
            Some(s)
        }
        1 => {
            let (s, k) = (rng.below(count), rng.below(views));
            scene.hidden[s][k] = !scene.hidden[s][k];
            None
        }
        2 => {
            let k = rng.below(views);
            scene.order.views[k].swap(rng.below(count), rng.below(count));
            None
        }
        _ => {
            let s = rng.below(count);
            scene.order.shape_parts[s] = [None, Some(0), Some(1)][rng.below(3)];
            None
        }
    }
}

/// Every drawing of `scene` as shown (`None` where hidden or degenerate).
fn shown_scene(scene: &EditedScene) -> Vec<Vec<Option<ShownDrawing<'_>>>> {
    (0..scene.count)
        .map(|s| {
            (0..scene.views)
                .map(|k| {
                    (!scene.hidden[s][k])
                        .then(|| ShownDrawing::new(&scene.drawings[s][k], true))
                        .flatten()
                })
                .collect()
        })
        .collect()
}

#[test]
fn a_depth_order_remembered_across_edits_equals_one_built_afresh() {
    // 14 squares in 3 views, in two nested parts, edited one at a time:
    // moved (its pairs forgotten), hidden in a view, the views' drawn
    // orders and the parts changed. The remembered build must equal a
    // fresh one every time.
    use crate::math::rng::Rng;
    let mut rng = Rng::new(7);
    let mut scene = edited_scene(&mut rng);
    let mut memo = OverlapMemo::default();
    for round in 0..12 {
        let forgotten = edit_scene(&mut scene, &mut rng, round);
        if let Some(s) = forgotten {
            memo.forget(s);
        }
        let shown = shown_scene(&scene);
        let EditedScene {
            keys,
            nodes,
            anchors,
            order,
            ..
        } = &scene;
        let remembered =
            DepthOrder::build_remembering(order, keys, &shown, anchors, nodes, &[], &[], &mut memo);
        let fresh = DepthOrder::build(order, keys, &shown, anchors, nodes);
        assert_eq!(remembered, fresh, "round {round}");
    }
}

/// The linear extension as first written (O(n²)), to check the heap's
/// against: the smallest free key each step, the smallest left in a cycle.
fn linear_extension_by_scanning(keys: &[f64], before: &[(usize, usize)]) -> Vec<usize> {
    let n = keys.len();
    let mut pending = vec![0usize; n];
    for &(_, b) in before {
        pending[b] += 1;
    }
    let mut done = vec![false; n];
    let mut order = Vec::new();
    let smallest = |candidates: &mut dyn Iterator<Item = usize>| {
        candidates.min_by(|&a, &b| keys[a].total_cmp(&keys[b]).then(a.cmp(&b)))
    };
    while order.len() < n {
        let next = smallest(&mut (0..n).filter(|&i| !done[i] && pending[i] == 0))
            .or_else(|| smallest(&mut (0..n).filter(|&i| !done[i])));
        let Some(next) = next else { break };
        done[next] = true;
        order.push(next);
        for &(a, b) in before {
            if a == next && !done[b] {
                pending[b] = pending[b].saturating_sub(1);
            }
        }
    }
    order
}

#[test]
fn the_heaps_linear_extension_equals_the_scanning_one_cycles_and_ties_included() {
    use crate::math::rng::Rng;
    let mut rng = Rng::new(3);
    for round in 0..300 {
        let n = 1 + rng.below(30);
        // Few distinct keys, so that ties are common.
        let keys: Vec<f64> = (0..n).map(|_| rng.below(6) as f64 * 0.5).collect();
        let edges = rng.below(3 * n);
        let before: Vec<(usize, usize)> = (0..edges)
            .map(|_| (rng.below(n), rng.below(n)))
            .filter(|(a, b)| a != b || round % 2 == 0)
            .collect();
        assert_eq!(
            linear_extension(&keys, &before),
            linear_extension_by_scanning(&keys, &before),
            "round {round}: {keys:?} {before:?}"
        );
    }
}
