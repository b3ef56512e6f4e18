//! Where a part meets what it hangs from in one key view (see
//! [`super::default_pivot`]): the boundary of their overlap, or where they
//! are apart the midpoints of the part's samples with their nearest others.
//! The winding numbers read each drawing's edges by slab
//! ([`WindingIndex`]) and the nearest samples a grid ([`NearestGrid`]), so
//! the cost is near-linear in the samples; the answer is the brute-force
//! scan's exactly ([`contact_brute_force`], used where a sample is not
//! finite).

use crate::math::DVec2;
use crate::math::nearest_grid::{NearestGrid, nearest_brute_force};
use crate::math::orientation::Orientation;
use crate::math::polygon::winding_number;
use crate::math::winding_index::WindingIndex;

/// A key view's drawings around one part, for its default pivot.
#[derive(Clone, Debug)]
pub struct PivotView<'a> {
    /// The view's orientation.
    pub orientation: Orientation,
    /// The part's drawings there.
    pub part: Vec<&'a [DVec2]>,
    /// The drawings of what it hangs from (its parent's other shapes),
    /// closed ones only count as regions.
    pub others: Vec<(&'a [DVec2], bool)>,
}

/// The centroid of where the part meets the others in one view and its
/// weight (see [`super::default_pivot`]), or `None` when either is not
/// drawn there.
pub(super) fn contact(view: &PivotView) -> Option<(DVec2, f64)> {
    let part = closed_drawings(view);
    if part.is_empty() || view.others.iter().all(|(d, _)| d.is_empty()) {
        return None;
    }
    let others: Option<Vec<WindingIndex>> = view
        .others
        .iter()
        .filter(|(d, closed)| *closed && d.len() >= 3)
        .map(|(d, _)| WindingIndex::new(d))
        .collect();
    let regions: Option<Vec<WindingIndex>> = part.iter().map(|d| WindingIndex::new(d)).collect();
    let other_samples: Vec<DVec2> = view
        .others
        .iter()
        .flat_map(|(d, _)| d.iter().copied())
        .collect();
    let (Some(others), Some(regions), Some(grid)) =
        (others, regions, NearestGrid::new(&other_samples))
    else {
        return contact_brute_force(view);
    };
    let inside =
        |regions: &[WindingIndex], p: DVec2| regions.iter().any(|r| r.winding_number(p) != 0);
    overlap_or_apart(
        view,
        &part,
        |p| inside(&others, p),
        |p| inside(&regions, p),
        |a| grid.nearest(a),
    )
}

/// The part's drawings that can hold a region (three samples or more).
fn closed_drawings<'a>(view: &PivotView<'a>) -> Vec<&'a [DVec2]> {
    view.part.iter().copied().filter(|d| d.len() >= 3).collect()
}

/// The contact of `part` (the view's part drawings with three samples or
/// more) and the view's others, given whether a point is inside the
/// others' closed drawings, inside the part's, and each point's nearest
/// other sample with its distance.
fn overlap_or_apart(
    view: &PivotView,
    part: &[&[DVec2]],
    inside_others: impl Fn(DVec2) -> bool,
    inside_part: impl Fn(DVec2) -> bool,
    nearest_other: impl Fn(DVec2) -> (f64, DVec2),
) -> Option<(DVec2, f64)> {
    let samples = part.iter().map(|d| d.len()).sum::<usize>() as f64;
    let part_inside: Vec<DVec2> = part
        .iter()
        .flat_map(|d| d.iter().copied())
        .filter(|p| inside_others(*p))
        .collect();
    let weight = (1.0 - part_inside.len() as f64 / samples).max(0.05);
    let boundary: Vec<DVec2> = view
        .others
        .iter()
        .flat_map(|(d, _)| d.iter().copied())
        .filter(|p| inside_part(*p))
        .chain(part_inside)
        .collect();
    let n = boundary.len() as f64;
    let sum: DVec2 = boundary.iter().sum();
    if n > 0.0 {
        return Some((sum / n, weight));
    }
    apart_midpoint(part, nearest_other)
}

/// Apart: each of the part's samples with its nearest other sample; the
/// mean midpoint of the pairs at most 1.25 times the closest apart.
fn apart_midpoint(
    part: &[&[DVec2]],
    nearest_other: impl Fn(DVec2) -> (f64, DVec2),
) -> Option<(DVec2, f64)> {
    let pairs: Vec<(f64, DVec2)> = part
        .iter()
        .flat_map(|d| d.iter())
        .map(|a| {
            let (d, b) = nearest_other(*a);
            (d, (*a + b) / 2.0)
        })
        .collect();
    let closest = pairs.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
    let near: Vec<DVec2> = pairs
        .iter()
        .filter(|p| p.0 <= 1.25 * closest + 1e-12)
        .map(|p| p.1)
        .collect();
    (!near.is_empty()).then(|| (near.iter().sum::<DVec2>() / near.len() as f64, 1.0))
}

/// [`contact`] by testing every sample against every drawing.
pub(super) fn contact_brute_force(view: &PivotView) -> Option<(DVec2, f64)> {
    let part = closed_drawings(view);
    if part.is_empty() || view.others.iter().all(|(d, _)| d.is_empty()) {
        return None;
    }
    let inside_others = |p: DVec2| {
        view.others
            .iter()
            .any(|(d, closed)| *closed && d.len() >= 3 && winding_number(d, p) != 0)
    };
    let inside_part = |p: DVec2| part.iter().any(|d| winding_number(d, p) != 0);
    let other_samples: Vec<DVec2> = view
        .others
        .iter()
        .flat_map(|(d, _)| d.iter().copied())
        .collect();
    let nearest = |a: DVec2| nearest_brute_force(&other_samples, a).expect("an other is drawn");
    overlap_or_apart(view, &part, inside_others, inside_part, nearest)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An ellipse about `c` with radii `r`, `n` samples, counter-clockwise.
    fn ellipse(c: DVec2, r: DVec2, n: usize) -> Vec<DVec2> {
        (0..n)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / n as f64;
                c + r * DVec2::new(t.cos(), t.sin())
            })
            .collect()
    }

    /// A star that crosses itself, `n` points.
    fn star(c: DVec2, r: f64, n: usize) -> Vec<DVec2> {
        (0..n)
            .map(|k| {
                let t = std::f64::consts::TAU * (3 * k) as f64 / n as f64;
                c + r * DVec2::new(t.cos(), t.sin())
            })
            .collect()
    }

    #[test]
    fn the_pruned_contact_is_the_brute_force_one() {
        let body = ellipse(DVec2::new(0.0, -1.0), DVec2::new(1.0, 1.5), 500);
        let collar = ellipse(DVec2::new(0.0, 0.4), DVec2::new(0.6, 0.1), 120);
        let cases: Vec<(Vec<Vec<DVec2>>, Vec<(Vec<DVec2>, bool)>)> = vec![
            // A head overlapping the body.
            (
                vec![ellipse(DVec2::new(0.2, 0.8), DVec2::new(0.5, 0.6), 400)],
                vec![(body.clone(), true)],
            ),
            // A head above the body, apart, and an open collar.
            (
                vec![ellipse(DVec2::new(0.0, 1.4), DVec2::new(0.5, 0.6), 333)],
                vec![(body.clone(), true), (collar.clone(), false)],
            ),
            // Two drawings in the part, one inside the body, and a star.
            (
                vec![
                    ellipse(DVec2::new(0.0, -1.0), DVec2::new(0.2, 0.2), 50),
                    star(DVec2::new(1.0, 0.0), 0.5, 101),
                    vec![DVec2::ZERO, DVec2::X],
                ],
                vec![(body.clone(), true), (collar, true)],
            ),
            // Far apart, the part's samples on a grid's ties.
            (
                vec![star(DVec2::new(9.0, 9.0), 1.0, 30)],
                vec![(body, true)],
            ),
        ];
        for (k, (part, others)) in cases.iter().enumerate() {
            let view = PivotView {
                orientation: Orientation::FRONT,
                part: part.iter().map(Vec::as_slice).collect(),
                others: others.iter().map(|(d, c)| (d.as_slice(), *c)).collect(),
            };
            let pruned = contact(&view);
            assert!(pruned.is_some(), "case {k}");
            assert_eq!(pruned, contact_brute_force(&view), "case {k}");
        }
    }
}
