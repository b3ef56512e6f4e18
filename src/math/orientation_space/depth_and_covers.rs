//! The space's depth order and covers, from its drawings: the drawn
//! orders at the key views, each derived node's depths read from its
//! provenance, and which key drawings are fully covered (hidden at the
//! reverse view).

use super::*;
use crate::math::paint_order::{DrawingBoxes, covered_in_view_bounded};
use crate::math::polygon::bounding_box;

/// The depth order and which drawings the key views cover: first the order
/// as the drawings give it, then — when a reversed key view covers some
/// top-level unit entirely — its derived nodes again with those units
/// behind everything at the reverse ([`DepthOrder::put_behind_at_reverses`];
/// the key views' depths, and so the covers, stay).
#[allow(clippy::too_many_arguments)]
pub(super) fn ordered_and_covered(
    layout: &NodeLayout,
    shapes: &[ShapeViews],
    paint: &PaintOrder,
    anchors: &[Anchor],
    overlaps: &mut OverlapMemo,
    previous: &[ViewCover],
    changed: &[usize],
    carried: &[Option<LoneCarry>],
) -> (DepthOrder, Vec<Vec<bool>>, Vec<ViewCover>) {
    // Every shown drawing's boxes, found again only for the shapes the
    // edit changed, for the order and the covers.
    let boxes = overlaps.take_boxes(shapes.len(), |s| {
        let shape = &shapes[s];
        (0..shape.drawings.len())
            .map(|k| {
                let points = shape.ordering_drawing(k)?;
                DrawingBoxes::of(points, shape.closed)
            })
            .collect()
    });
    let shown: Vec<Vec<Option<ShownDrawing>>> = shapes
        .iter()
        .zip(&boxes)
        .map(|(shape, boxes)| {
            (0..shape.drawings.len())
                .zip(boxes.iter().chain(std::iter::repeat(&None)))
                .map(|(k, b)| {
                    let points = shape.ordering_drawing(k)?;
                    Some(ShownDrawing::with_boxes(points, shape.closed, b.as_ref()?))
                })
                .collect()
        })
        .collect();
    let (nodes, unit_anchors) = depth_inputs(layout, shapes, paint, anchors);
    let mut order = DepthOrder::build_remembering(
        paint,
        &layout.keys,
        &shown,
        &unit_anchors,
        &nodes,
        &[],
        &carried_depths(shapes, paint, carried, &shown),
        overlaps,
    );
    let covers = covered_at_keys(layout, shapes, &shown, &order, previous, changed);
    let covered: Vec<Vec<bool>> = (0..shapes.len())
        .map(|s| {
            covers
                .iter()
                .map(|view| view.covered.get(s).copied().unwrap_or(false))
                .collect()
        })
        .collect();
    let twin = |s: usize| paint.mirror.as_ref().map_or(s, |m| m.shape(s));
    // Per base node: at a reverse, the top-level units whose every drawing
    // in the source is covered.
    let mut any = false;
    let behind: Vec<Vec<bool>> = layout
        .base
        .iter()
        .map(|(_, provenance)| {
            let Provenance::Reverse(source) = *provenance else {
                return Vec::new();
            };
            let (k, mirrored) = match layout.base[source].1 {
                Provenance::Key(k) => (k, false),
                Provenance::Mirror(k) => (k, true),
                _ => return Vec::new(),
            };
            let units: Vec<bool> = (0..order.unit_count())
                .map(|u| {
                    let drawn: Vec<usize> = order
                        .members(order.unit_at(u))
                        .iter()
                        .map(|&s| if mirrored { twin(s) } else { s })
                        .filter(|&s| shapes[s].drawings[k].is_some())
                        .collect();
                    !drawn.is_empty() && drawn.iter().all(|&s| covered[s][k])
                })
                .collect();
            any |= units.iter().any(|&b| b);
            units
        })
        .collect();
    if !any {
        overlaps.keep_boxes(boxes);
        return (order, covered, covers);
    }
    order.put_behind_at_reverses(&nodes, &unit_anchors, &behind);
    overlaps.keep_boxes(boxes);
    (order, covered, covers)
}

/// How each base node gets its depths, and every unit's anchor (shapes,
/// then parts: a part sorts at its outermost part's anchor, which its
/// shapes move on).
pub(super) fn depth_inputs(
    layout: &NodeLayout,
    shapes: &[ShapeViews],
    paint: &PaintOrder,
    anchors: &[Anchor],
) -> (Vec<(Orientation, NodeDepths)>, Vec<DVec3>) {
    let nodes = layout
        .base
        .iter()
        .map(|(node, provenance)| {
            let how = match *provenance {
                Provenance::Key(k) => NodeDepths::Key(k),
                Provenance::Mirror(k) if layout.mirrors == Mirrors::Model => NodeDepths::Twin(k),
                Provenance::Mirror(source) | Provenance::Pole { source, .. } => {
                    NodeDepths::Corrected(source)
                }
                Provenance::Reverse(source) => NodeDepths::Negated(source),
            };
            (node.orientation, how)
        })
        .collect();
    let mut unit_anchors: Vec<DVec3> = anchors.iter().map(|a| a.position).collect();
    for p in 0..paint.part_parents.len() {
        let outer = paint.outermost_of_part(p);
        let anchor = (0..shapes.len())
            .find(|&s| paint.outermost_part(s) == Some(outer))
            .map_or(DVec3::ZERO, |s| anchors[s].position);
        unit_anchors.push(anchor);
    }
    (nodes, unit_anchors)
}

/// Per shape, per key view: whether its drawing there is fully covered by
/// opaque shapes painted over it ([`covered_in_view`]); only for the key
/// views whose reverse (or whose mirror's reverse) is a node.
pub(super) fn covered_at_keys(
    layout: &NodeLayout,
    shapes: &[ShapeViews],
    shown: &[Vec<Option<ShownDrawing>>],
    order: &DepthOrder,
    previous: &[ViewCover],
    changed: &[usize],
) -> Vec<ViewCover> {
    let keys = layout.keys.len();
    let reversed: Vec<bool> = (0..keys)
        .map(|k| {
            layout.base.iter().any(|(_, p)| match *p {
                Provenance::Reverse(n) => match layout.base[n].1 {
                    Provenance::Key(j) | Provenance::Mirror(j) => j == k,
                    _ => false,
                },
                _ => false,
            })
        })
        .collect();
    parallel_map((0..keys).collect(), |k| {
        if !reversed[k] {
            return ViewCover::default();
        }
        let drawn: Vec<Option<&[DVec2]>> = shapes
            .iter()
            .map(|s| s.drawings[k].as_ref().map(|d| d.points.as_slice()))
            .collect();
        // Opaque shown drawings, as closed regions (an open fill closes).
        let covers: Vec<Option<ShownDrawing>> = shapes
            .iter()
            .zip(shown)
            .map(|(s, shown)| match (&s.drawings[k], &shown[k]) {
                (_, Some(d)) if s.opaque && s.closed => Some(d.clone()),
                (Some(d), Some(_)) if s.opaque => ShownDrawing::new(&d.points, true),
                _ => None,
            })
            .collect();
        // The boxes of the shown drawings are known; a hidden one's is found.
        let bounds: Vec<Option<(DVec2, DVec2)>> = drawn
            .iter()
            .zip(shown)
            .map(|(d, shown)| match &shown[k] {
                Some(s) => Some(s.bounds),
                None => d.and_then(bounding_box),
            })
            .collect();
        // Key view k is base node k.
        covered_in_view_bounded(
            order,
            k,
            (&drawn, &bounds),
            &covers,
            previous.get(k),
            changed,
        )
    })
}
