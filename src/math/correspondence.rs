//! Correspondence between the contours of one shape in different views.
//!
//! All contours of a shape have the same number of samples N and run
//! counter-clockwise (closed) — [`super::contour_sampling`] guarantees both.
//! What remains is where each contour starts: a drawing's first node is
//! arbitrary, so each contour is re-indexed by the map m (a cyclic shift, or a
//! reversal for open contours) that best matches the shape's reference
//! contour (its first view):
//!
//! ```text
//! m* = argmin_m Σᵢ | L·ĉ_{m(i)} − r̂ᵢ |²
//! ```
//!
//! where ĉ and r̂ are the contours centred on their sample mean and scaled to
//! unit RMS radius, so that the match depends on shape, not on position or
//! size, and L is a linear map applied to the candidate (identity, or the
//! mirror of a derived view). Minimising the distance is maximising the
//! correlation Σ (L ĉ_{m(i)}) · r̂ᵢ, evaluated for all N shifts in O(N²).

use super::index_map::IndexMap;
use super::polygon::rms_radius;
use super::{DMat2, DVec2};

/// Points centred on their mean and scaled to unit RMS radius.
pub fn normalized(points: &[DVec2]) -> Vec<DVec2> {
    if points.is_empty() {
        return Vec::new();
    }
    let mean = points.iter().copied().sum::<DVec2>() / points.len() as f64;
    let radius = rms_radius(points, mean);
    let scale = if radius > 0.0 { 1.0 / radius } else { 1.0 };
    points.iter().map(|p| (*p - mean) * scale).collect()
}

/// The best index map for reading `candidate` (transformed by `linear`) so that
/// it matches `reference`. Closed contours search every cyclic shift, read
/// forwards, or backwards when `reversed` (needed after a mirror); open
/// contours only choose between forwards and backwards.
pub fn best_index_map(
    candidate: &[DVec2],
    linear: DMat2,
    reversed: bool,
    reference: &[DVec2],
    closed: bool,
) -> IndexMap {
    let n = candidate.len();
    debug_assert_eq!(n, reference.len());
    let c: Vec<DVec2> = normalized(candidate)
        .into_iter()
        .map(|p| linear * p)
        .collect();
    let r = normalized(reference);
    let correlation = |map: IndexMap| -> f64 { (0..n).map(|i| c[map.map(i)].dot(r[i])).sum() };
    let candidates: Vec<IndexMap> = if closed {
        (0..n as i64)
            .map(|s| {
                if reversed {
                    IndexMap::reversed(s, n)
                } else {
                    IndexMap::shifted(s, n)
                }
            })
            .collect()
    } else {
        vec![IndexMap::identity(n), IndexMap::reversed(n as i64 - 1, n)]
    };
    let mut best = candidates[0];
    let mut best_score = f64::NEG_INFINITY;
    for map in candidates {
        let score = correlation(map);
        // Strictly greater: ties keep the smallest shift, so results are deterministic.
        if score > best_score {
            best_score = score;
            best = map;
        }
    }
    best
}

/// Reads `points` through `map` and `linear`: output i is `linear · points[map(i)]`.
pub fn remap(points: &[DVec2], linear: DMat2, map: IndexMap) -> Vec<DVec2> {
    (0..points.len())
        .map(|i| linear * points[map.map(i)])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::orientation::MIRROR_X;
    use std::f64::consts::TAU;

    fn ellipse(n: usize, a: f64, b: f64, start: f64, center: DVec2) -> Vec<DVec2> {
        (0..n)
            .map(|i| {
                let t = start + TAU * i as f64 / n as f64;
                center + DVec2::new(a * t.cos(), b * t.sin())
            })
            .collect()
    }

    #[test]
    fn a_shifted_start_point_is_found_again() {
        let n = 60;
        let reference = ellipse(n, 2.0, 1.0, 0.0, DVec2::ZERO);
        // Same shape, started 17 samples later, moved and scaled.
        let candidate = ellipse(n, 6.0, 3.0, TAU * 17.0 / n as f64, DVec2::new(5.0, -3.0));
        let map = best_index_map(&candidate, DMat2::IDENTITY, false, &reference, true);
        assert_eq!(map, IndexMap::shifted(n as i64 - 17, n));
        let aligned = remap(&normalized(&candidate), DMat2::IDENTITY, map);
        for (a, b) in aligned.iter().zip(normalized(&reference)) {
            assert!((*a - b).length() < 1e-9);
        }
    }

    #[test]
    fn a_mirrored_contour_is_read_backwards_to_match() {
        let n = 40;
        // An egg: wider on the right; its mirror is wider on the left.
        let egg: Vec<DVec2> = ellipse(n, 1.0, 1.0, 0.3, DVec2::ZERO)
            .into_iter()
            .map(|p| DVec2::new(p.x, p.y * (1.0 + 0.3 * p.x)))
            .collect();
        let map = best_index_map(&egg, MIRROR_X, true, &egg, true);
        // Mirroring twice must give back the egg read from the same start.
        let mirrored = remap(&egg, MIRROR_X, map);
        let back = best_index_map(&mirrored, MIRROR_X, true, &egg, true);
        let twice = remap(&mirrored, MIRROR_X, back);
        for (a, b) in twice.iter().zip(&egg) {
            assert!((*a - *b).length() < 1e-9);
        }
    }

    #[test]
    fn an_open_stroke_drawn_backwards_is_reversed() {
        let forward: Vec<DVec2> = (0..10)
            .map(|i| DVec2::new(i as f64, (i as f64 * 0.3).sin()))
            .collect();
        let mut backward = forward.clone();
        backward.reverse();
        assert_eq!(
            best_index_map(&forward, DMat2::IDENTITY, false, &forward, false),
            IndexMap::identity(10)
        );
        assert_eq!(
            best_index_map(&backward, DMat2::IDENTITY, false, &forward, false),
            IndexMap::reversed(9, 10)
        );
    }
}
