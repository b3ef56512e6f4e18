//! Editing a drawn contour as a vector editor does: anchors (segment ends)
//! with an in and an out handle each (the inner control points of the
//! cubics either side).
//!
//! Node i of a contour of segments s₀ … sₙ₋₁ is the anchor sᵢ.p0 (for an
//! open contour, node n is the last end sₙ₋₁.p3); its out handle is sᵢ.p1,
//! its in handle sᵢ₋₁.p2 (wrapping round on a closed contour). Moving an
//! anchor carries its handles along; moving a handle of a smooth node (its
//! handles collinear through the anchor) turns the other one to stay
//! collinear, keeping its length.

use crate::math::DVec2;
use crate::math::contour_path::ContourPath;
use kurbo::{CubicBez, Point};

/// A point of a contour the user can grab.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Grip {
    /// Node i's anchor.
    Anchor(usize),
    /// Node i's in handle (towards the previous node).
    In(usize),
    /// Node i's out handle (towards the next node).
    Out(usize),
}

fn v(p: Point) -> DVec2 {
    DVec2::new(p.x, p.y)
}

fn p(v: DVec2) -> Point {
    Point::new(v.x, v.y)
}

/// Nodes of `path`.
pub fn node_count(path: &ContourPath) -> usize {
    let n = path.segments.len();
    if path.closed || n == 0 { n } else { n + 1 }
}

/// The segment starting at node i and the one ending there, if any.
fn around(path: &ContourPath, i: usize) -> (Option<usize>, Option<usize>) {
    let n = path.segments.len();
    let out = (i < n).then_some(i);
    let into = if i > 0 {
        Some(i - 1)
    } else if path.closed && n > 0 {
        Some(n - 1)
    } else {
        None
    };
    (out, into)
}

/// Where `grip` is, or `None` if the contour has no such point.
pub fn grip_position(path: &ContourPath, grip: Grip) -> Option<DVec2> {
    let s = &path.segments;
    match grip {
        Grip::Anchor(i) => {
            let (out, into) = around(path, i);
            out.map(|k| v(s[k].p0)).or(into.map(|k| v(s[k].p3)))
        }
        Grip::Out(i) => around(path, i).0.map(|k| v(s[k].p1)),
        Grip::In(i) => around(path, i).1.map(|k| v(s[k].p2)),
    }
}

/// Every grip of `path`: handles (those away from their anchor) then anchors.
pub fn grips(path: &ContourPath) -> Vec<(Grip, DVec2)> {
    let nodes = node_count(path);
    let mut all = Vec::new();
    for i in 0..nodes {
        let anchor = grip_position(path, Grip::Anchor(i));
        for grip in [Grip::In(i), Grip::Out(i)] {
            if let (Some(h), Some(a)) = (grip_position(path, grip), anchor)
                && h.distance(a) > 0.0
            {
                all.push((grip, h));
            }
        }
    }
    for i in 0..nodes {
        if let Some(a) = grip_position(path, Grip::Anchor(i)) {
            all.push((Grip::Anchor(i), a));
        }
    }
    all
}

/// The grip nearest `at` within `tolerance`; handles win over anchors at
/// equal distance (they lie on top of anchors only when they are unused).
pub fn pick_grip(path: &ContourPath, at: DVec2, tolerance: f64) -> Option<Grip> {
    grips(path)
        .into_iter()
        .map(|(g, q)| (g, q.distance(at)))
        .filter(|&(_, d)| d <= tolerance)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(g, _)| g)
}

/// Moves node i's anchor to `to`, its handles by the same amount.
pub fn move_anchor(path: &mut ContourPath, i: usize, to: DVec2) {
    let Some(from) = grip_position(path, Grip::Anchor(i)) else {
        return;
    };
    let d = kurbo::Vec2::new(to.x - from.x, to.y - from.y);
    let (out, into) = around(path, i);
    if let Some(k) = out {
        let c = &mut path.segments[k];
        c.p0 += d;
        c.p1 += d;
    }
    if let Some(k) = into {
        let c = &mut path.segments[k];
        c.p3 += d;
        c.p2 += d;
    }
}

/// Whether node i is smooth: both handles away from the anchor, opposite directions.
pub fn is_smooth(path: &ContourPath, i: usize) -> bool {
    let (Some(a), Some(h_in), Some(h_out)) = (
        grip_position(path, Grip::Anchor(i)),
        grip_position(path, Grip::In(i)),
        grip_position(path, Grip::Out(i)),
    ) else {
        return false;
    };
    let (u, w) = (h_in - a, h_out - a);
    let (lu, lw) = (u.length(), w.length());
    lu > 0.0 && lw > 0.0 && (u.dot(w) / (lu * lw) + 1.0).abs() < 1e-6
}

/// Moves a handle to `to`; on a smooth node the other handle turns to stay
/// opposite, keeping its length. Moving an anchor is [`move_anchor`].
pub fn move_handle(path: &mut ContourPath, grip: Grip, to: DVec2) {
    let (i, this_out) = match grip {
        Grip::Anchor(i) => return move_anchor(path, i, to),
        Grip::In(i) => (i, false),
        Grip::Out(i) => (i, true),
    };
    let smooth = is_smooth(path, i);
    let anchor = grip_position(path, Grip::Anchor(i));
    let (out, into) = around(path, i);
    let set = |path: &mut ContourPath, out_side: bool, at: DVec2| match (out_side, out, into) {
        (true, Some(k), _) => path.segments[k].p1 = p(at),
        (false, _, Some(k)) => path.segments[k].p2 = p(at),
        _ => {}
    };
    set(path, this_out, to);
    if let (true, Some(a)) = (smooth, anchor) {
        let other = if this_out { Grip::In(i) } else { Grip::Out(i) };
        if let (Some(o), Some(dir)) = (grip_position(path, other), (a - to).try_normalize()) {
            set(path, !this_out, a + dir * o.distance(a));
        }
    }
}

/// Every point of the contour moved by `d`.
pub fn translate(path: &mut ContourPath, d: DVec2) {
    let d = kurbo::Vec2::new(d.x, d.y);
    for c in &mut path.segments {
        *c = CubicBez::new(c.p0 + d, c.p1 + d, c.p2 + d, c.p3 + d);
    }
}

/// A closed contour through `points` (a polyline, e.g. an interpolated
/// pose) with `nodes` anchors at every k-th point and Catmull-Rom handles:
/// node j's handles lie along (Pⱼ₊₁ − Pⱼ₋₁)/6 either side, so the curve is
/// smooth and passes through every anchor.
pub fn smooth_contour_through(points: &[DVec2], nodes: usize) -> Option<ContourPath> {
    let n = points.len();
    let nodes = nodes.min(n);
    if nodes < 3 {
        return None;
    }
    let anchors: Vec<DVec2> = (0..nodes).map(|j| points[j * n / nodes]).collect();
    let at = |j: usize| anchors[j % nodes];
    let tangent = |j: usize| (at(j + 1) - at(j + nodes - 1)) / 6.0;
    let segments = (0..nodes)
        .map(|j| {
            let (a, b) = (at(j), at(j + 1));
            CubicBez::new(p(a), p(a + tangent(j)), p(b - tangent(j + 1)), p(b))
        })
        .collect();
    let path = ContourPath {
        segments,
        closed: true,
    };
    path.check_degenerate().ok()?;
    Some(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> ContourPath {
        ContourPath::parse_svg("M 0 0 L 2 0 L 2 2 L 0 2 Z", true).unwrap()
    }

    #[test]
    fn nodes_and_grips_of_a_closed_and_an_open_path() {
        let s = square();
        assert_eq!(node_count(&s), 4);
        assert_eq!(
            grip_position(&s, Grip::Anchor(2)),
            Some(DVec2::new(2.0, 2.0))
        );
        // Node 0's in handle belongs to the closing segment.
        let closing_p2 = v(s.segments[3].p2);
        assert_eq!(grip_position(&s, Grip::In(0)), Some(closing_p2));
        let open = ContourPath::parse_svg("M 0 0 C 1 1 2 1 3 0", false).unwrap();
        assert_eq!(node_count(&open), 2);
        assert_eq!(
            grip_position(&open, Grip::Anchor(1)),
            Some(DVec2::new(3.0, 0.0))
        );
        assert_eq!(grip_position(&open, Grip::In(0)), None);
        assert_eq!(grip_position(&open, Grip::Out(1)), None);
        assert_eq!(
            pick_grip(&open, DVec2::new(1.1, 0.9), 0.2),
            Some(Grip::Out(0))
        );
        assert_eq!(
            pick_grip(&open, DVec2::new(2.9, 0.1), 0.2),
            Some(Grip::Anchor(1))
        );
        assert_eq!(pick_grip(&open, DVec2::new(5.0, 5.0), 0.2), None);
    }

    #[test]
    fn moving_an_anchor_carries_its_handles() {
        let mut s = square();
        let before_out = grip_position(&s, Grip::Out(0)).unwrap();
        let before_in = grip_position(&s, Grip::In(0)).unwrap();
        move_anchor(&mut s, 0, DVec2::new(-1.0, -1.0));
        assert_eq!(
            grip_position(&s, Grip::Anchor(0)),
            Some(DVec2::new(-1.0, -1.0))
        );
        assert_eq!(
            grip_position(&s, Grip::Out(0)),
            Some(before_out - DVec2::ONE)
        );
        assert_eq!(grip_position(&s, Grip::In(0)), Some(before_in - DVec2::ONE));
        // The closing segment ends at the moved anchor: the contour stays closed.
        assert_eq!(v(s.segments[3].p3), DVec2::new(-1.0, -1.0));
    }

    #[test]
    fn a_smooth_node_keeps_its_handles_opposite() {
        // Node 1 at (2, 0): in handle (1, 0), out handle (3, 0) — smooth.
        let mut path = ContourPath::parse_svg("M 0 0 C 0 1 1 0 2 0 C 3 0 4 1 4 0", false).unwrap();
        assert!(is_smooth(&path, 1));
        move_handle(&mut path, Grip::Out(1), DVec2::new(2.0, 2.0));
        assert_eq!(
            grip_position(&path, Grip::Out(1)),
            Some(DVec2::new(2.0, 2.0))
        );
        let h_in = grip_position(&path, Grip::In(1)).unwrap();
        assert!((h_in - DVec2::new(2.0, -1.0)).length() < 1e-12, "{h_in}");
        // A corner's other handle stays where it is.
        let mut corner =
            ContourPath::parse_svg("M 0 0 C 0 1 1 1 2 0 C 3 1 4 1 4 0", false).unwrap();
        assert!(!is_smooth(&corner, 1));
        move_handle(&mut corner, Grip::Out(1), DVec2::new(2.0, 3.0));
        assert_eq!(
            grip_position(&corner, Grip::In(1)),
            Some(DVec2::new(1.0, 1.0))
        );
    }

    #[test]
    fn a_smooth_contour_passes_through_its_anchors() {
        let circle: Vec<DVec2> = (0..100)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / 100.0;
                DVec2::new(a.cos(), a.sin())
            })
            .collect();
        let path = smooth_contour_through(&circle, 20).unwrap();
        assert_eq!(node_count(&path), 20);
        for j in 0..20 {
            assert_eq!(grip_position(&path, Grip::Anchor(j)), Some(circle[j * 5]));
            assert!(is_smooth(&path, j));
        }
        // Between anchors the curve stays near the circle (Catmull-Rom on 20 points).
        use kurbo::ParamCurve;
        let mid = v(path.segments[3].eval(0.5));
        assert!((mid.length() - 1.0).abs() < 2e-3, "{}", mid.length());
        assert!(smooth_contour_through(&circle[..2], 20).is_none());
    }
}
