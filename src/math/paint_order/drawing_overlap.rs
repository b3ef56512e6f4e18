//! Whether two key drawings overlap: the question the depth order asks of
//! every pair of shapes at every key view.
//!
//! A closed drawing is a polygon (non-zero rule), an open one a polyline.
//! They overlap when their segments cross or touch; when they do not, each
//! lies wholly in one region of the other's complement (a polyline that
//! meets no segment of a boundary keeps its winding number about it), so
//! one sample of each tells whether it lies inside the other.
//!
//! Each drawing keeps the bounding boxes of runs of [`CHUNK`] segments, so
//! both questions look only at the runs that can matter: the crossing test
//! at the runs that meet the two drawings' common box (then at segment
//! pairs sharing a cell of a √M × √M grid over it), the winding number at
//! the runs that reach the ray from the sample. A pair whose boxes are apart
//! costs O(1), one that overlaps a little O(M/CHUNK + the segments there).

use crate::math::DVec2;
use crate::math::polygon::{bounding_box, winding_step};
use std::borrow::Cow;

/// Segments per run whose box a drawing keeps.
pub const CHUNK: usize = 32;

/// A box: min, max.
type Aabb = (DVec2, DVec2);

/// A drawing's boxes, as [`ShownDrawing`] reads them: its samples' bounding
/// box and those of its runs of [`CHUNK`] segments, kept apart from the
/// samples so that a build can keep them for the drawings an edit did not
/// change.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawingBoxes {
    /// The samples' bounding box.
    pub bounds: Aabb,
    /// Run r's box covers segments r·CHUNK … (r+1)·CHUNK − 1 (both ends).
    runs: Vec<Aabb>,
}

impl DrawingBoxes {
    /// The boxes of the drawing of `points`; `None` when empty.
    pub fn of(points: &[DVec2], closed: bool) -> Option<Self> {
        let bounds = bounding_box(points)?;
        let n = points.len();
        let count = segment_count(n, closed);
        let runs = (0..count.div_ceil(CHUNK))
            .map(|r| {
                let (first, last) = (r * CHUNK, ((r + 1) * CHUNK).min(count));
                (first..=last).map(|i| points[i % n]).fold(
                    (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
                    |(lo, hi), p| (lo.min(p), hi.max(p)),
                )
            })
            .collect();
        Some(Self { bounds, runs })
    }
}

/// One key drawing as the order sees it: its samples, whether it is closed,
/// its bounding box and those of its runs of [`CHUNK`] segments.
#[derive(Clone, Debug)]
pub struct ShownDrawing<'a> {
    /// Samples in the view.
    pub points: &'a [DVec2],
    /// Closed region or open stroke.
    pub closed: bool,
    /// The samples' bounding box.
    pub bounds: Aabb,
    /// Run r's box covers segments r·CHUNK … (r+1)·CHUNK − 1 (both ends).
    runs: Cow<'a, [Aabb]>,
}

impl<'a> ShownDrawing<'a> {
    /// The drawing of `points`, its boxes computed; `None` when empty.
    pub fn new(points: &'a [DVec2], closed: bool) -> Option<Self> {
        DrawingBoxes::of(points, closed).map(|boxes| Self {
            points,
            closed,
            bounds: boxes.bounds,
            runs: Cow::Owned(boxes.runs),
        })
    }

    /// The drawing of `points` with its `boxes` computed before (by
    /// [`DrawingBoxes::of`] of the same samples).
    pub fn with_boxes(points: &'a [DVec2], closed: bool, boxes: &'a DrawingBoxes) -> Self {
        Self {
            points,
            closed,
            bounds: boxes.bounds,
            runs: Cow::Borrowed(&boxes.runs),
        }
    }

    /// Its segments that meet the box `lo`–`hi`, from the runs that do.
    fn segments_meeting(&self, lo: DVec2, hi: DVec2) -> impl Iterator<Item = (DVec2, DVec2)> + '_ {
        let n = self.points.len();
        let count = segment_count(n, self.closed);
        self.runs
            .iter()
            .enumerate()
            .filter(move |(_, run)| boxes_meet(**run, (lo, hi)))
            .flat_map(move |(r, _)| r * CHUNK..((r + 1) * CHUNK).min(count))
            .map(move |i| (self.points[i], self.points[(i + 1) % n]))
            .filter(move |(p, q)| boxes_meet((p.min(*q), p.max(*q)), (lo, hi)))
    }

    /// Whether `p` lies inside the closed drawing (non-zero rule).
    pub fn contains(&self, p: DVec2) -> bool {
        p.cmpge(self.bounds.0).all() && p.cmple(self.bounds.1).all() && self.winding(p) != 0
    }

    /// Winding number of the closed drawing about `p`, as
    /// [`crate::math::polygon::winding_number`] counts it (crossings of
    /// the ray towards +x), from the runs that reach the ray: a run wholly
    /// above it, below or at its height, or left of `p` crosses it nowhere.
    fn winding(&self, p: DVec2) -> i32 {
        let n = self.points.len();
        let count = segment_count(n, true);
        let mut winding = 0;
        for (r, (lo, hi)) in self.runs.iter().enumerate() {
            if p.y < lo.y || p.y >= hi.y || hi.x < p.x {
                continue;
            }
            for i in r * CHUNK..((r + 1) * CHUNK).min(count) {
                winding += winding_step(self.points[i], self.points[(i + 1) % n], p);
            }
        }
        winding
    }
}

/// Segments of a polyline of `n` points (closed: the last joins the first).
fn segment_count(n: usize, closed: bool) -> usize {
    if closed { n } else { n.saturating_sub(1) }
}

fn boxes_meet((a_lo, a_hi): Aabb, (b_lo, b_hi): Aabb) -> bool {
    a_hi.x >= b_lo.x && b_hi.x >= a_lo.x && a_hi.y >= b_lo.y && b_hi.y >= a_lo.y
}

/// Whether two drawings share any area or cross (see the module docs).
pub fn drawings_overlap(a: &[DVec2], a_closed: bool, b: &[DVec2], b_closed: bool) -> bool {
    match (
        ShownDrawing::new(a, a_closed),
        ShownDrawing::new(b, b_closed),
    ) {
        (Some(a), Some(b)) => shown_drawings_overlap(&a, &b),
        _ => false,
    }
}

/// [`drawings_overlap`] of drawings whose boxes are known.
pub fn shown_drawings_overlap(a: &ShownDrawing, b: &ShownDrawing) -> bool {
    if !boxes_meet(a.bounds, b.bounds) {
        return false;
    }
    let (lo, hi) = (a.bounds.0.max(b.bounds.0), a.bounds.1.min(b.bounds.1));
    polylines_cross(a, b, lo, hi)
        || (b.closed && b.winding(a.points[0]) != 0)
        || (a.closed && a.winding(b.points[0]) != 0)
}

/// Whether two segments cross or touch (not both on one line).
pub(super) fn segments_touch(p: DVec2, q: DVec2, r: DVec2, s: DVec2) -> bool {
    if p.x.max(q.x) < r.x.min(s.x)
        || r.x.max(s.x) < p.x.min(q.x)
        || p.y.max(q.y) < r.y.min(s.y)
        || r.y.max(s.y) < p.y.min(q.y)
    {
        return false;
    }
    let d1 = (q - p).perp_dot(r - p);
    let d2 = (q - p).perp_dot(s - p);
    let d3 = (s - r).perp_dot(p - r);
    let d4 = (s - r).perp_dot(q - r);
    d1 * d2 <= 0.0 && d3 * d4 <= 0.0 && !(d1 == 0.0 && d2 == 0.0)
}

/// Whether any segment of one drawing crosses or touches a segment of the
/// other, both met only inside the box `lo`–`hi`: b's segments there are
/// binned into a grid of about √M × √M cells, and each of a's segments
/// there is tested against those in the cells its box covers.
fn polylines_cross(a: &ShownDrawing, b: &ShownDrawing, lo: DVec2, hi: DVec2) -> bool {
    let b_segments: Vec<(DVec2, DVec2)> = b.segments_meeting(lo, hi).collect();
    if b_segments.is_empty() {
        return false;
    }
    let side = ((b_segments.len() as f64).sqrt().ceil() as usize).clamp(1, 256);
    let extent = (hi - lo).max(DVec2::splat(f64::MIN_POSITIVE));
    let cell = |v: f64, lo: f64, extent: f64| {
        (((v - lo) / extent * side as f64).floor().max(0.0) as usize).min(side - 1)
    };
    let cells = |(p, q): &(DVec2, DVec2)| {
        let (x0, x1) = (
            cell(p.x.min(q.x), lo.x, extent.x),
            cell(p.x.max(q.x), lo.x, extent.x),
        );
        let (y0, y1) = (
            cell(p.y.min(q.y), lo.y, extent.y),
            cell(p.y.max(q.y), lo.y, extent.y),
        );
        (x0..=x1).flat_map(move |x| (y0..=y1).map(move |y| y * side + x))
    };
    let mut grid: Vec<Vec<u32>> = vec![Vec::new(); side * side];
    for (k, segment) in b_segments.iter().enumerate() {
        for c in cells(segment) {
            grid[c].push(k as u32);
        }
    }
    a.segments_meeting(lo, hi).any(|(p, q)| {
        cells(&(p, q)).any(|c| {
            grid[c].iter().any(|&k| {
                let (r, s) = b_segments[k as usize];
                segments_touch(p, q, r, s)
            })
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::polygon::winding_number;

    #[test]
    fn the_runs_winding_number_is_the_polygons_everywhere() {
        // A wobbly star of 500 samples (many runs), probed on a grid that
        // passes through sample heights exactly.
        let star: Vec<DVec2> = (0..500)
            .map(|i| {
                let t = i as f64 * std::f64::consts::TAU / 500.0;
                let r = 1.0 + 0.4 * (7.0 * t).sin();
                DVec2::new(r * t.cos(), r * t.sin())
            })
            .collect();
        let shown = ShownDrawing::new(&star, true).unwrap();
        let mut probes: Vec<DVec2> = star.iter().step_by(7).copied().collect();
        for i in -30..=30 {
            for j in -30..=30 {
                probes.push(DVec2::new(i as f64 * 0.05, j as f64 * 0.05));
            }
        }
        for p in probes {
            assert_eq!(shown.winding(p), winding_number(&star, p), "{p}");
        }
    }
}
