//! Closed polylines: signed area, bounding box, centre, winding number, and
//! the triangles that fill them through a stencil.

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

/// Winding number of the closed polygon `points` about `p`: the signed
/// number of times the boundary turns around `p` (counter-clockwise
/// positive, y up), counted by signed upward/downward crossings of the ray
/// from `p` towards +x. Non-zero rule: inside when ≠ 0; even-odd: when odd.
pub fn winding_number(points: &[DVec2], p: DVec2) -> i32 {
    let n = points.len();
    (0..n)
        .map(|i| winding_step(points[i], points[(i + 1) % n], p))
        .sum()
}

/// The edge a→b's share of the winding number about `p`: +1 when it
/// crosses the ray from `p` towards +x upwards with `p` on its left, −1
/// downwards with `p` on its right, else 0.
pub fn winding_step(a: DVec2, b: DVec2, p: DVec2) -> i32 {
    let side = (b - a).perp_dot(p - a);
    if a.y <= p.y {
        i32::from(b.y > p.y && side > 0.0)
    } else {
        -i32::from(b.y <= p.y && side < 0.0)
    }
}

/// Corner indices of triangle `t` (0 ≤ t < n − 2) of the halving
/// decomposition of an n-gon. Level L keeps every 2^L-th point,
/// Q = (p₀, p_s, p_2s, …), s = 2^L, m = ⌈n / s⌉ of them, and cuts off every
/// odd one with the triangle (Q[j−1], Q[j], Q[(j+1) mod m]), j = 1, 3, …
/// (⌊m/2⌋ triangles), leaving the ⌈m/2⌉ points of level L + 1, until two
/// remain: n − 2 triangles in all. Each triangle's edge Q[j+1] → Q[j−1]
/// cancels the next level's edge Q[j−1] → Q[j+1], so the triangles'
/// signed counts (+1 counter-clockwise, −1 clockwise) sum to the polygon's
/// winding number at any point off their edges — what a stencil buffer
/// accumulates with increment on front faces and decrement on back faces.
/// Unlike the fan from p₀, whose n − 2 slivers all cross the shape, most
/// of these triangles are small and lie along the outline, which is what
/// rasterisers bin and cover fastest. Mirrored by `halving_triangle` in
/// `shape_pass/shape.wgsl`.
pub fn halving_triangle(t: usize, n: usize) -> [usize; 3] {
    let (mut t, mut m, mut s) = (t, n, 1);
    while m >= 3 && t >= m / 2 {
        t -= m / 2;
        m -= m / 2;
        s *= 2;
    }
    let j = 2 * t + 1;
    [(j - 1) * s, j * s, (j + 1) % m * s]
}

/// The halving decomposition of `points` ([`halving_triangle`]) as a
/// triangle list.
pub fn halving_triangles(points: &[DVec2]) -> Vec<DVec2> {
    let mut out = Vec::new();
    halving_triangles_into(points, &mut out);
    out
}

/// [`halving_triangles`] appended to `out` (no allocation once `out` is
/// large enough).
pub fn halving_triangles_into(points: &[DVec2], out: &mut Vec<DVec2>) {
    let n = points.len();
    out.extend(
        (0..n.saturating_sub(2))
            .flat_map(|t| halving_triangle(t, n))
            .map(|k| points[k]),
    );
}

/// Distance from `p` to the polyline through `points` (closed: with the
/// segment back to the first point): min over segments ab of |a + t(b − a) − p|,
/// t = clamp((p − a)·(b − a)/|b − a|², 0, 1).
pub fn distance_to_polyline(points: &[DVec2], closed: bool, p: DVec2) -> f64 {
    let n = points.len();
    if n == 1 {
        return points[0].distance(p);
    }
    let segments = if closed { n } else { n.saturating_sub(1) };
    (0..segments)
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            let ab = b - a;
            let t = if ab.length_squared() > 0.0 {
                ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (a + t * ab).distance(p)
        })
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_to_a_polyline_is_to_its_nearest_segment() {
        let l = [
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(2.0, 2.0),
        ];
        assert_eq!(distance_to_polyline(&l, false, DVec2::new(1.0, 0.5)), 0.5);
        assert_eq!(distance_to_polyline(&l, false, DVec2::new(-3.0, 4.0)), 5.0);
        // Closed, the segment back from (2, 2) to (0, 0) is nearest to (0, 1).
        let d = distance_to_polyline(&l, true, DVec2::new(0.0, 1.0));
        assert!((d - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12);
        assert_eq!(
            distance_to_polyline(&l[..1], false, DVec2::new(3.0, 4.0)),
            5.0
        );
    }

    fn star() -> Vec<DVec2> {
        // A pentagram: the centre is wound twice, the points once.
        (0..5)
            .map(|k| {
                let a = std::f64::consts::FRAC_PI_2 + k as f64 * 4.0 * std::f64::consts::PI / 5.0;
                DVec2::new(a.cos(), a.sin())
            })
            .collect()
    }

    #[test]
    fn winding_numbers_of_a_pentagram() {
        let s = star();
        assert_eq!(winding_number(&s, DVec2::ZERO), 1 + 1);
        assert_eq!(winding_number(&s, DVec2::new(0.0, 0.8)), 1);
        assert_eq!(winding_number(&s, DVec2::new(2.0, 0.0)), 0);
        let reversed: Vec<DVec2> = s.iter().rev().copied().collect();
        assert_eq!(winding_number(&reversed, DVec2::ZERO), -2);
    }

    fn triangle_winding(t: &[DVec2], p: DVec2) -> i32 {
        let area = (t[1] - t[0]).perp_dot(t[2] - t[0]);
        let inside = (0..3).all(|i| {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            (b - a).perp_dot(p - a) * area.signum() > 0.0
        });
        match (inside, area > 0.0) {
            (false, _) => 0,
            (true, true) => 1,
            (true, false) => -1,
        }
    }

    #[test]
    fn the_signed_halving_triangles_count_the_winding_number() {
        let polygons = [
            star(),
            vec![
                DVec2::new(0.0, 0.0),
                DVec2::new(4.0, 0.0),
                DVec2::new(4.0, 3.0),
                DVec2::new(2.0, 1.0),
                DVec2::new(0.0, 3.0),
            ],
        ];
        for polygon in &polygons {
            let triangles = halving_triangles(polygon);
            assert_eq!(triangles.len(), 3 * (polygon.len() - 2));
            for i in 0..40 {
                for j in 0..40 {
                    let p = DVec2::new(-1.13 + i as f64 * 0.131, -1.07 + j as f64 * 0.117);
                    let sum: i32 = triangles.chunks(3).map(|t| triangle_winding(t, p)).sum();
                    assert_eq!(sum, winding_number(polygon, p), "at {p}");
                }
            }
        }
    }

    #[test]
    fn halving_triangles_use_every_point_once_as_the_cut_corner_and_count_any_polygon() {
        let mut rng = crate::math::rng::Rng::new(7);
        for n in (3..70).chain([255, 256, 257, 500]) {
            // Each point but p₀ and the last level's second is cut off once.
            let mut cut = vec![0; n];
            for t in 0..n - 2 {
                let [a, b, c] = halving_triangle(t, n);
                assert!(
                    a < n && b < n && c < n && a != b && b != c && a != c,
                    "{n}: {t}"
                );
                cut[b] += 1;
            }
            assert!(cut.iter().all(|&c| c <= 1), "n = {n}: a point cut twice");
            assert_eq!(cut.iter().sum::<usize>(), n - 2, "n = {n}");
            // A random, self-intersecting polygon: the same winding numbers.
            let polygon: Vec<DVec2> = (0..n)
                .map(|_| DVec2::new(rng.unit() * 2.0 - 1.0, rng.unit() * 2.0 - 1.0))
                .collect();
            let triangles = halving_triangles(&polygon);
            for _ in 0..60 {
                let p = DVec2::new(rng.unit() * 2.2 - 1.1, rng.unit() * 2.2 - 1.1);
                let sum: i32 = triangles.chunks(3).map(|t| triangle_winding(t, p)).sum();
                assert_eq!(sum, winding_number(&polygon, p), "n = {n}, at {p}");
            }
        }
        // A convex polygon is covered once: the triangles' areas add up to its own.
        let circle: Vec<DVec2> = (0..500)
            .map(|k| DVec2::from_angle(std::f64::consts::TAU * k as f64 / 500.0))
            .collect();
        let area: f64 = halving_triangles(&circle)
            .chunks(3)
            .map(|t| 0.5 * (t[1] - t[0]).perp_dot(t[2] - t[0]))
            .sum();
        let polygon_area = 0.5 * 500.0 * (std::f64::consts::TAU / 500.0).sin();
        assert!(
            (area - polygon_area).abs() < 1e-9,
            "{area} vs {polygon_area}"
        );
        assert!(
            halving_triangles(&circle)
                .chunks(3)
                .all(|t| 0.5 * (t[1] - t[0]).perp_dot(t[2] - t[0]) > 0.0),
            "a convex polygon's triangles all wind one way"
        );
    }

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
