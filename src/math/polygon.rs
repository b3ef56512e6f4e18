//! Measures of closed polylines: signed area, bounding box, centre.

use super::DVec2;

/// Signed area by the shoelace formula, A = ½ Σ (xᵢ yᵢ₊₁ − xᵢ₊₁ yᵢ);
/// positive for counter-clockwise polygons (y up).
pub fn signed_area(points: &[DVec2]) -> f64 {
    let n = points.len();
    if n < 3 {
        return 0.0;
    }
    let mut twice = 0.0;
    for i in 0..n {
        let a = points[i];
        let b = points[(i + 1) % n];
        twice += a.perp_dot(b);
    }
    0.5 * twice
}

/// Axis-aligned bounding box of a point set, as (min, max); `None` when empty.
pub fn bounding_box(points: &[DVec2]) -> Option<(DVec2, DVec2)> {
    let first = *points.first()?;
    Some(
        points
            .iter()
            .fold((first, first), |(lo, hi), &p| (lo.min(p), hi.max(p))),
    )
}

/// Centre of the bounding box (the paper's reference position of a shape);
/// the origin for an empty set.
pub fn bounding_box_center(points: &[DVec2]) -> DVec2 {
    bounding_box(points).map_or(DVec2::ZERO, |(lo, hi)| 0.5 * (lo + hi))
}

/// Root-mean-square distance of the points from `center`.
pub fn rms_radius(points: &[DVec2], center: DVec2) -> f64 {
    if points.is_empty() {
        return 0.0;
    }
    let sum: f64 = points.iter().map(|p| p.distance_squared(center)).sum();
    (sum / points.len() as f64).sqrt()
}

/// Total length of the polyline through `points`, including the closing
/// segment when `closed`.
pub fn polyline_length(points: &[DVec2], closed: bool) -> f64 {
    let open: f64 = points.windows(2).map(|w| w[0].distance(w[1])).sum();
    match (closed, points.first(), points.last()) {
        (true, Some(first), Some(last)) => open + first.distance(*last),
        _ => open,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_square_has_area_one_and_sign_follows_winding() {
        let ccw = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
        ];
        assert_eq!(signed_area(&ccw), 1.0);
        let mut cw = ccw;
        cw.reverse();
        assert_eq!(signed_area(&cw), -1.0);
    }

    #[test]
    fn bounding_box_center_of_an_offset_triangle() {
        let tri = [
            DVec2::new(1.0, 2.0),
            DVec2::new(5.0, 2.0),
            DVec2::new(2.0, 8.0),
        ];
        assert_eq!(bounding_box_center(&tri), DVec2::new(3.0, 5.0));
        assert_eq!(
            bounding_box(&tri),
            Some((DVec2::new(1.0, 2.0), DVec2::new(5.0, 8.0)))
        );
    }

    #[test]
    fn rms_radius_of_square_corners_is_half_diagonal() {
        let square = [
            DVec2::new(-1.0, -1.0),
            DVec2::new(1.0, -1.0),
            DVec2::new(1.0, 1.0),
            DVec2::new(-1.0, 1.0),
        ];
        assert!((rms_radius(&square, DVec2::ZERO) - 2f64.sqrt()).abs() < 1e-15);
        assert_eq!(polyline_length(&square, true), 8.0);
        assert_eq!(polyline_length(&square, false), 6.0);
    }
}
