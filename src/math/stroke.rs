//! Stroke geometry: the triangles that draw a polyline `w` pixels wide at any zoom.
//!
//! Every vertex is a contour point plus an offset in pixels (x right, y up),
//! so the renderer places it at `image(position) + offset` and the width
//! stays `w` on screen whatever the model's scale. Each segment becomes a
//! quad whose ends are offset along the miter direction `m̂ · h / (m̂·n)`
//! (`h = w/2`, `n` a segment normal, `m̂` the unit bisector of the two
//! normals at the vertex), so consecutive quads meet without a gap. Where
//! the miter would reach beyond [`MITER_LIMIT`]·h (a sharp corner), the quads
//! end square and a round join of radius `h` fills the corner; open ends get
//! round caps. Overlaps are expected: the renderer draws each sample once
//! (stencil), so translucent strokes do not darken where triangles overlap.

use super::DVec2;

/// Longest miter, in half-widths, before a corner is rounded instead.
pub const MITER_LIMIT: f64 = 2.0;

/// Triangles in a round join or cap.
pub const ROUND_SEGMENTS: usize = 16;

/// Points closer than this (model units) are merged before stroking.
const SAME_POINT: f64 = 1e-12;

/// A stroke vertex: `position` in model units, `offset` in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StrokeVertex {
    /// A point of the polyline.
    pub position: DVec2,
    /// Pixels to move away from it (x right, y up).
    pub offset: DVec2,
}

/// Working memory of [`stroke_triangles_into`], kept between calls so that
/// stroking allocates nothing once it has seen the largest polyline.
#[derive(Clone, Debug, Default)]
pub struct StrokeScratch {
    points: Vec<DVec2>,
    normals: Vec<DVec2>,
    miters: Vec<Option<DVec2>>,
}

/// The triangle list of a stroke `2·half_width` pixels wide along `points`
/// (closed: including the segment from the last point back to the first).
pub fn stroke_triangles(points: &[DVec2], closed: bool, half_width: f64) -> Vec<StrokeVertex> {
    let mut out = Vec::new();
    stroke_triangles_into(
        points,
        closed,
        half_width,
        &mut StrokeScratch::default(),
        &mut out,
    );
    out
}

/// [`stroke_triangles`] appended to `out`, with `scratch` as working memory.
pub fn stroke_triangles_into(
    points: &[DVec2],
    closed: bool,
    half_width: f64,
    scratch: &mut StrokeScratch,
    out: &mut Vec<StrokeVertex>,
) {
    if !(half_width > 0.0 && half_width.is_finite()) {
        return;
    }
    let StrokeScratch {
        points: pts,
        normals,
        miters,
    } = scratch;
    pts.clear();
    for &p in points {
        if pts
            .last()
            .is_none_or(|q: &DVec2| q.distance(p) > SAME_POINT)
        {
            pts.push(p);
        }
    }
    if closed && pts.len() > 1 && pts[0].distance(pts[pts.len() - 1]) <= SAME_POINT {
        pts.pop();
    }
    match pts.len() {
        0 => return,
        1 => {
            round(out, pts[0], half_width);
            return;
        }
        _ => {}
    }
    let n = pts.len();
    let segments = if closed { n } else { n - 1 };
    normals.clear();
    normals.extend((0..segments).map(|i| {
        let d = (pts[(i + 1) % n] - pts[i]).normalize();
        DVec2::new(-d.y, d.x)
    }));
    // The offset at each vertex where it meets its neighbours with a miter;
    // None where it needs a round join (or is an open end).
    let miter = |v: usize| -> Option<DVec2> {
        let (before, after) = if closed {
            (
                normals[(v + segments - 1) % segments],
                normals[v % segments],
            )
        } else if v == 0 || v == n - 1 {
            return None;
        } else {
            (normals[v - 1], normals[v])
        };
        let sum = before + after;
        let length = sum.length();
        if length < 1e-9 {
            return None;
        }
        let bisector = sum / length;
        let cos = bisector.dot(after);
        (cos * MITER_LIMIT >= 1.0).then(|| bisector * (half_width / cos))
    };
    miters.clear();
    miters.extend((0..n).map(miter));
    for (s, &nrm) in normals.iter().enumerate() {
        let (a, b) = (s, (s + 1) % n);
        let oa = miters[a].unwrap_or(nrm * half_width);
        let ob = miters[b].unwrap_or(nrm * half_width);
        let (pa, pb) = (pts[a], pts[b]);
        let v = |position, offset| StrokeVertex { position, offset };
        out.extend([v(pa, oa), v(pa, -oa), v(pb, ob)]);
        out.extend([v(pa, -oa), v(pb, -ob), v(pb, ob)]);
    }
    for (v, m) in miters.iter().enumerate() {
        if m.is_none() {
            round(out, pts[v], half_width);
        }
    }
}

/// A disc of radius `half_width` pixels around `center`, as a fan.
fn round(out: &mut Vec<StrokeVertex>, center: DVec2, half_width: f64) {
    let corner = |k: usize| {
        let a = std::f64::consts::TAU * k as f64 / ROUND_SEGMENTS as f64;
        StrokeVertex {
            position: center,
            offset: DVec2::new(a.cos(), a.sin()) * half_width,
        }
    };
    let middle = StrokeVertex {
        position: center,
        offset: DVec2::ZERO,
    };
    for k in 0..ROUND_SEGMENTS {
        out.extend([middle, corner(k), corner(k + 1)]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Where the stroke lands at 1 pixel per unit.
    fn triangles(stroke: &[StrokeVertex]) -> Vec<[DVec2; 3]> {
        stroke
            .chunks(3)
            .map(|t| [0, 1, 2].map(|i| t[i].position + t[i].offset))
            .collect()
    }

    fn covered(tris: &[[DVec2; 3]], p: DVec2) -> bool {
        tris.iter().any(|t| {
            let area = (t[1] - t[0]).perp_dot(t[2] - t[0]);
            area.abs() > 1e-12
                && (0..3).all(|i| (t[(i + 1) % 3] - t[i]).perp_dot(p - t[i]) * area.signum() >= 0.0)
        })
    }

    fn distance_to_polyline(points: &[DVec2], closed: bool, p: DVec2) -> f64 {
        let n = points.len();
        let segments = if closed { n } else { n - 1 };
        (0..segments)
            .map(|i| {
                let (a, b) = (points[i], points[(i + 1) % n]);
                let t = ((p - a).dot(b - a) / (b - a).length_squared()).clamp(0.0, 1.0);
                p.distance(a + (b - a) * t)
            })
            .fold(f64::INFINITY, f64::min)
    }

    fn check(points: &[DVec2], closed: bool, h: f64, outer: f64) {
        let tris = triangles(&stroke_triangles(points, closed, h));
        let (lo, hi) = points.iter().fold((points[0], points[0]), |(lo, hi), &p| {
            (lo.min(p), hi.max(p))
        });
        let (lo, hi) = (lo - DVec2::splat(3.0 * h), hi + DVec2::splat(3.0 * h));
        let steps = 120;
        for i in 0..=steps {
            for j in 0..=steps {
                let t = DVec2::new(i as f64, j as f64) / steps as f64;
                let p = lo + (hi - lo) * t;
                let d = distance_to_polyline(points, closed, p);
                if d < 0.98 * h {
                    assert!(covered(&tris, p), "{p} at distance {d} is not covered");
                }
                if d > outer * h * 1.01 {
                    assert!(!covered(&tris, p), "{p} at distance {d} is covered");
                }
            }
        }
    }

    #[test]
    fn a_smooth_closed_curve_is_covered_exactly_to_its_half_width() {
        let circle: Vec<DVec2> = (0..200)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 200.0;
                DVec2::new(a.cos(), a.sin()) * 40.0
            })
            .collect();
        // Miters of 1.8° turns reach 1/cos(0.9°) ≈ 1.0001 half-widths.
        check(&circle, true, 3.0, 1.001);
    }

    #[test]
    fn sharp_corners_are_rounded_and_open_ends_capped() {
        let zigzag = [
            DVec2::new(0.0, 0.0),
            DVec2::new(30.0, 4.0),
            DVec2::new(0.0, 8.0),
            DVec2::new(30.0, 30.0),
            DVec2::new(30.0, 30.0),
        ];
        check(&zigzag, false, 2.5, MITER_LIMIT);
        let square = [
            DVec2::new(0.0, 0.0),
            DVec2::new(20.0, 0.0),
            DVec2::new(20.0, 20.0),
            DVec2::new(0.0, 20.0),
        ];
        // Right angles meet with miters of √2 half-widths.
        check(&square, true, 4.0, std::f64::consts::SQRT_2);
    }

    #[test]
    fn degenerate_input_draws_a_dot_or_nothing() {
        assert!(stroke_triangles(&[], true, 2.0).is_empty());
        assert!(stroke_triangles(&[DVec2::ONE, DVec2::ONE], false, 0.0).is_empty());
        let dot = stroke_triangles(&[DVec2::ONE, DVec2::ONE], false, 2.0);
        assert_eq!(dot.len(), 3 * ROUND_SEGMENTS);
        assert!(dot.iter().all(|v| v.position == DVec2::ONE));
    }
}
