//! Which drawings of a key view are fully covered by the shapes painted
//! over them — the far eye under the face in a side view.
//!
//! Such a drawing is there to shape the interpolation: the artist painted
//! it where nothing of it shows. Its reverse view must not bring it to the
//! front (see [`crate::math::orientation_space`]).
//!
//! A drawing counts as covered when each of up to [`COVER_PROBES`] of its
//! samples, evenly spaced along it, lies inside some opaque drawing shown
//! over it (non-zero rule). A region whose whole outline lies in the union
//! of the covers is covered unless a cover has a hole inside it.

use super::{DepthOrder, ShownDrawing, SortScratch};
use crate::math::DVec2;

/// Samples of a drawing tested for cover, at most.
pub const COVER_PROBES: usize = 64;

/// Per shape: whether its drawing at base node `node` (a key view) is
/// fully covered there. `drawn[s]` is shape s's drawing in that view (shown
/// or not), `covers[s]` the same drawing when it is shown and opaque, as
/// a closed region. The paint order is the depth order's at the node.
pub fn covered_in_view(
    order: &DepthOrder,
    node: usize,
    drawn: &[Option<&[DVec2]>],
    covers: &[Option<ShownDrawing>],
) -> Vec<bool> {
    let mut depths = Vec::new();
    order.blended_depths_into(&[(node, 1.0)], &mut depths);
    let mut painted = Vec::new();
    order.draw_order_into(
        &depths,
        |s| drawn.get(s).is_some_and(Option::is_some),
        &[],
        &mut SortScratch::default(),
        &mut painted,
    );
    let mut covered = vec![false; drawn.len()];
    for (i, &s) in painted.iter().enumerate() {
        let Some(points) = drawn[s] else { continue };
        let over: Vec<&ShownDrawing> = painted[i + 1..]
            .iter()
            .filter_map(|&t| covers.get(t).and_then(Option::as_ref))
            .collect();
        if over.is_empty() || points.is_empty() {
            continue;
        }
        let stride = points.len().div_ceil(COVER_PROBES).max(1);
        covered[s] = points
            .iter()
            .step_by(stride)
            .all(|&p| over.iter().any(|cover| cover.contains(p)));
    }
    covered
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::orientation::Orientation;
    use crate::math::paint_order::{NodeDepths, PaintOrder};
    use crate::math::{DVec2, DVec3};

    fn circle(center: DVec2, r: f64) -> Vec<DVec2> {
        (0..100)
            .map(|i| {
                let t = i as f64 * std::f64::consts::TAU / 100.0;
                center + r * DVec2::new(t.cos(), t.sin())
            })
            .collect()
    }

    #[test]
    fn a_drawing_under_others_is_covered_and_one_over_them_or_peeking_out_is_not() {
        // Front view; depth from the anchors' z (nearer is larger).
        let face = circle(DVec2::ZERO, 1.0);
        let hair = circle(DVec2::new(0.0, 1.2), 0.8);
        let under = circle(DVec2::new(0.0, 0.8), 0.35); // inside face ∪ hair, not in one alone
        let peeking = circle(DVec2::new(0.9, 0.0), 0.3); // pokes out of the face
        let over = circle(DVec2::new(-0.3, -0.3), 0.2); // painted over the face
        let drawings = [&under, &peeking, &face, &hair, &over];
        let anchors = [
            DVec3::new(0.0, 0.0, -1.0),
            DVec3::new(0.0, 0.0, -1.0),
            DVec3::ZERO,
            DVec3::new(0.0, 0.0, 0.1),
            DVec3::new(0.0, 0.0, 1.0),
        ];
        let shown: Vec<Vec<Option<ShownDrawing>>> = drawings
            .iter()
            .map(|d| vec![ShownDrawing::new(d, true)])
            .collect();
        let keys = [Orientation::from_degrees(0.0, 0.0)];
        let order = DepthOrder::build(
            &PaintOrder::default(),
            &keys,
            &shown,
            &anchors,
            &[(keys[0], NodeDepths::Key(0))],
        );
        let drawn: Vec<Option<&[DVec2]>> = drawings.iter().map(|d| Some(d.as_slice())).collect();
        let covers: Vec<Option<ShownDrawing>> = drawings
            .iter()
            .map(|d| ShownDrawing::new(d, true))
            .collect();
        let covered = covered_in_view(&order, 0, &drawn, &covers);
        assert_eq!(covered, vec![true, false, false, false, false]);
        // Without the hair over it, the shape under the face peeks out at the top.
        let no_hair: Vec<Option<ShownDrawing>> = covers
            .iter()
            .enumerate()
            .map(|(s, c)| if s == 3 { None } else { c.clone() })
            .collect();
        assert_eq!(covered_in_view(&order, 0, &drawn, &no_hair)[0], false);
    }
}
