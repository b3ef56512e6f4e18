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
use crate::math::polygon::bounding_box;

/// Evenly spaced samples of a drawing tested for cover (a power of two).
pub const COVER_PROBES: usize = 64;

/// One key view's covers as found, kept to find them again after an edit.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ViewCover {
    /// The shapes drawn there, back to front.
    painted: Vec<usize>,
    /// Per shape: its drawing there is fully covered.
    pub covered: Vec<bool>,
    /// Per shape: its drawing's box, and whether it covers others.
    boxes: Vec<Option<(DVec2, DVec2, bool)>>,
}

/// Whether two boxes meet.
fn meet((a_lo, a_hi): (DVec2, DVec2), (b_lo, b_hi): (DVec2, DVec2)) -> bool {
    a_hi.cmpge(b_lo).all() && b_hi.cmpge(a_lo).all()
}

/// Per shape: whether its drawing at base node `node` (a key view) is
/// fully covered there. `drawn[s]` is shape s's drawing in that view (shown
/// or not), `covers[s]` the same drawing when it is shown and opaque, as
/// a closed region. The paint order is the depth order's at the node.
///
/// With `previous`, this view's covers before the drawings of `changed`
/// changed: when the paint order is the same, only the shapes whose box
/// meets an old or new box of a changed drawing (or of one whose box or
/// cover moved) are tested again — no other cover can have changed.
pub fn covered_in_view(
    order: &DepthOrder,
    node: usize,
    drawn: &[Option<&[DVec2]>],
    covers: &[Option<ShownDrawing>],
    previous: Option<&ViewCover>,
    changed: &[usize],
) -> ViewCover {
    let bounds: Vec<Option<(DVec2, DVec2)>> =
        drawn.iter().map(|d| d.and_then(bounding_box)).collect();
    covered_in_view_bounded(order, node, (drawn, &bounds), covers, previous, changed)
}

/// [`covered_in_view`] with each drawing's bounding box known: `drawn`
/// holds the drawings and their boxes (`bounding_box` of each).
pub fn covered_in_view_bounded(
    order: &DepthOrder,
    node: usize,
    (drawn, bounds): (&[Option<&[DVec2]>], &[Option<(DVec2, DVec2)>]),
    covers: &[Option<ShownDrawing>],
    previous: Option<&ViewCover>,
    changed: &[usize],
) -> ViewCover {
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
    let boxes: Vec<Option<(DVec2, DVec2, bool)>> = bounds
        .iter()
        .zip(covers)
        .map(|(b, c)| b.map(|(lo, hi)| (lo, hi, c.is_some())))
        .collect();
    let reuse = previous.filter(|p| p.painted == painted && p.boxes.len() == boxes.len());
    let mut stale = vec![reuse.is_none(); drawn.len()];
    if let Some(previous) = reuse {
        let moved: Vec<usize> = (0..boxes.len())
            .filter(|&s| changed.contains(&s) || previous.boxes[s] != boxes[s])
            .collect();
        let dirty: Vec<(DVec2, DVec2)> = moved
            .iter()
            .flat_map(|&s| [previous.boxes[s], boxes[s]])
            .flatten()
            .map(|(lo, hi, _)| (lo, hi))
            .collect();
        for (s, b) in boxes.iter().enumerate() {
            stale[s] = moved.contains(&s)
                || b.is_some_and(|(lo, hi, _)| dirty.iter().any(|&d| meet((lo, hi), d)));
        }
    }
    let mut covered = reuse.map_or_else(|| vec![false; drawn.len()], |p| p.covered.clone());
    let mut over: Vec<&ShownDrawing> = Vec::new();
    for (i, &s) in painted.iter().enumerate() {
        let (Some(points), Some((lo, hi, _))) = (drawn[s], boxes[s]) else {
            continue;
        };
        if !stale[s] {
            continue;
        }
        // Only drawings over it whose boxes meet its box can cover it.
        over.clear();
        over.extend(
            painted[i + 1..]
                .iter()
                .filter_map(|&t| covers.get(t).and_then(Option::as_ref))
                .filter(|c| meet(c.bounds, (lo, hi))),
        );
        if over.is_empty() {
            covered[s] = false;
            continue;
        }
        // The cover that held the last probe is asked first.
        let mut last = 0;
        covered[s] = probes(points).all(|p| {
            if over[last].contains(p) {
                return true;
            }
            match over.iter().position(|cover| cover.contains(p)) {
                Some(i) => {
                    last = i;
                    true
                }
                None => false,
            }
        });
    }
    ViewCover {
        painted,
        covered,
        boxes,
    }
}

/// The samples a cover test looks at: [`COVER_PROBES`] evenly spaced ones
/// in bit-reversed order (the first, the middle, the quarters, …), so that
/// a drawing that sticks out is usually told by its first probes.
fn probes(points: &[DVec2]) -> impl Iterator<Item = DVec2> + '_ {
    let n = points.len();
    let bits = COVER_PROBES.trailing_zeros();
    (0..COVER_PROBES).map(move |j| {
        let reversed = j.reverse_bits() >> (usize::BITS - bits);
        points[reversed * n / COVER_PROBES]
    })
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
        let found = covered_in_view(&order, 0, &drawn, &covers, None, &[]);
        assert_eq!(found.covered, vec![true, false, false, false, false]);
        // Without the hair over it, the shape under the face peeks out at the top.
        let no_hair: Vec<Option<ShownDrawing>> = covers
            .iter()
            .enumerate()
            .map(|(s, c)| if s == 3 { None } else { c.clone() })
            .collect();
        let without = covered_in_view(&order, 0, &drawn, &no_hair, None, &[]);
        assert!(!without.covered[0]);
        // Found again after "the hair" (shape 3) changed: the same as anew.
        let again = covered_in_view(&order, 0, &drawn, &no_hair, Some(&found), &[3]);
        assert_eq!(again, without);
        let unchanged = covered_in_view(&order, 0, &drawn, &covers, Some(&found), &[]);
        assert_eq!(unchanged, found);
    }
}
