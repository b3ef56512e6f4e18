//! Delaunay triangulation of the orientation plane and barycentric blending.
//!
//! Nodes are points (yaw, pitch) in radians. A query inside a triangle gets
//! its barycentric weights (λ₁, λ₂, λ₃), λᵢ ≥ 0, Σλᵢ = 1, which reproduce the
//! query point: Σ λᵢ pᵢ = q. A query outside the convex hull is projected onto
//! the nearest hull edge and blends that edge's two ends linearly. When all
//! nodes lie on one line (e.g. only views at pitch 0) there are no triangles,
//! and the line's consecutive segments play the role of the hull.

use super::DVec2;
use spade::{DelaunayTriangulation, HasPosition, Point2, Triangulation};

/// Up to three (node index, weight) pairs; unused entries have weight 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Blend(pub [(usize, f64); 3]);

impl Blend {
    /// All weight on one node.
    pub fn single(node: usize) -> Self {
        Self([(node, 1.0), (node, 0.0), (node, 0.0)])
    }

    /// The entries with non-zero weight.
    pub fn entries(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.0.iter().copied().filter(|(_, w)| *w != 0.0)
    }
}

/// A triangulated set of orientation nodes.
#[derive(Clone, Debug)]
pub struct OrientationTriangulation {
    positions: Vec<DVec2>,
    triangles: Vec<[usize; 3]>,
    /// Boundary edges: the convex hull, or the segments of a collinear set.
    boundary: Vec<[usize; 2]>,
}

struct Vertex {
    position: Point2<f64>,
    index: usize,
}

impl HasPosition for Vertex {
    type Scalar = f64;
    fn position(&self) -> Point2<f64> {
        self.position
    }
}

impl OrientationTriangulation {
    /// Triangulates distinct `positions` (duplicates must be removed first).
    pub fn new(positions: Vec<DVec2>) -> Self {
        let mut delaunay: DelaunayTriangulation<Vertex> = DelaunayTriangulation::new();
        for (index, p) in positions.iter().enumerate() {
            // Positions are finite and distinct, so insertion cannot fail.
            let _ = delaunay.insert(Vertex {
                position: Point2::new(p.x, p.y),
                index,
            });
        }
        let triangles: Vec<[usize; 3]> = delaunay
            .inner_faces()
            .map(|f| f.vertices().map(|v| v.data().index))
            .collect();
        let boundary = if triangles.is_empty() {
            collinear_segments(&positions)
        } else {
            delaunay
                .convex_hull()
                .map(|e| [e.from().data().index, e.to().data().index])
                .collect()
        };
        Self {
            positions,
            triangles,
            boundary,
        }
    }

    /// The node positions, in insertion order.
    pub fn positions(&self) -> &[DVec2] {
        &self.positions
    }

    /// The triangles, as node indices.
    pub fn triangles(&self) -> &[[usize; 3]] {
        &self.triangles
    }

    /// Every edge once, (smaller index, larger): the triangles' and, for a
    /// collinear set, the segments between consecutive nodes.
    pub fn edges(&self) -> Vec<[usize; 2]> {
        let mut edges: Vec<[usize; 2]> = self
            .triangles
            .iter()
            .flat_map(|&[a, b, c]| [[a, b], [b, c], [c, a]])
            .chain(self.boundary.iter().copied())
            .map(|[a, b]| [a.min(b), a.max(b)])
            .collect();
        edges.sort_unstable();
        edges.dedup();
        edges
    }

    /// The weights that blend the nodes at `query` (see the module docs).
    pub fn blend(&self, query: DVec2) -> Blend {
        match self.positions.len() {
            0 => return Blend::single(0),
            1 => return Blend::single(0),
            _ => {}
        }
        for &[a, b, c] in &self.triangles {
            if let Some(weights) = barycentric(
                query,
                self.positions[a],
                self.positions[b],
                self.positions[c],
            ) {
                return Blend([(a, weights[0]), (b, weights[1]), (c, weights[2])]);
            }
        }
        self.nearest_boundary_blend(query)
    }

    /// The weights of the triangle nearest `query`, extended linearly past
    /// the hull: inside, [`Self::blend`]; outside, the barycentric
    /// coordinates of `query` in the triangle of the hull edge nearest it,
    /// some negative (Σλᵢ = 1 and Σλᵢpᵢ = q still hold), so what the nodes
    /// hold goes on along that triangle's gradient. Without triangles
    /// (collinear nodes), the nearest segment's two ends, extended along it.
    pub fn extrapolated_blend(&self, query: DVec2) -> Blend {
        let Some([a, b]) = self.nearest_boundary_edge(query) else {
            return self.blend(query);
        };
        if self.triangles.is_empty() {
            let (pa, pb) = (self.positions[a], self.positions[b]);
            let edge = pb - pa;
            if edge.length_squared() == 0.0 {
                return self.blend(query);
            }
            let t = (query - pa).dot(edge) / edge.length_squared();
            return Blend([(a, 1.0 - t), (b, t), (a, 0.0)]);
        }
        let inside = self.triangles.iter().any(|&[x, y, z]| {
            barycentric(
                query,
                self.positions[x],
                self.positions[y],
                self.positions[z],
            )
            .is_some()
        });
        let Some(&[x, y, z]) = self
            .triangles
            .iter()
            .find(|t| t.contains(&a) && t.contains(&b))
            .filter(|_| !inside)
        else {
            return self.blend(query);
        };
        let (px, py, pz) = (self.positions[x], self.positions[y], self.positions[z]);
        let area = (py - px).perp_dot(pz - px);
        if area == 0.0 {
            return self.blend(query);
        }
        let wx = (py - query).perp_dot(pz - query) / area;
        let wy = (pz - query).perp_dot(px - query) / area;
        Blend([(x, wx), (y, wy), (z, 1.0 - wx - wy)])
    }

    /// The boundary edge nearest `query` and where along it (0 at its
    /// first end, 1 at its second) its nearest point lies.
    fn nearest_boundary_point(&self, query: DVec2) -> Option<([usize; 2], f64)> {
        self.boundary
            .iter()
            .map(|&[a, b]| {
                let (pa, pb) = (self.positions[a], self.positions[b]);
                let edge = pb - pa;
                let t = if edge.length_squared() > 0.0 {
                    ((query - pa).dot(edge) / edge.length_squared()).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (query.distance_squared(pa + edge * t), [a, b], t)
            })
            .min_by(|x, y| x.0.total_cmp(&y.0))
            .map(|(_, e, t)| (e, t))
    }

    fn nearest_boundary_edge(&self, query: DVec2) -> Option<[usize; 2]> {
        self.nearest_boundary_point(query).map(|(e, _)| e)
    }

    fn nearest_boundary_blend(&self, query: DVec2) -> Blend {
        match self.nearest_boundary_point(query) {
            Some(([a, b], t)) => Blend([(a, 1.0 - t), (b, t), (a, 0.0)]),
            None => Blend::single(0),
        }
    }
}

/// Barycentric weights of q in triangle (a, b, c), or `None` when q is outside.
pub fn barycentric(q: DVec2, a: DVec2, b: DVec2, c: DVec2) -> Option<[f64; 3]> {
    const INSIDE_TOLERANCE: f64 = 1e-12;
    let area = (b - a).perp_dot(c - a);
    if area == 0.0 {
        return None;
    }
    let wa = (b - q).perp_dot(c - q) / area;
    let wb = (c - q).perp_dot(a - q) / area;
    let wc = 1.0 - wa - wb;
    if wa < -INSIDE_TOLERANCE || wb < -INSIDE_TOLERANCE || wc < -INSIDE_TOLERANCE {
        return None;
    }
    let clamp = |w: f64| w.max(0.0);
    let (wa, wb, wc) = (clamp(wa), clamp(wb), clamp(wc));
    let sum = wa + wb + wc;
    Some([wa / sum, wb / sum, wc / sum])
}

/// Consecutive segments of points that lie on one line, sorted along it.
fn collinear_segments(positions: &[DVec2]) -> Vec<[usize; 2]> {
    let Some(&origin) = positions.first() else {
        return Vec::new();
    };
    let direction = positions
        .iter()
        .map(|p| *p - origin)
        .max_by(|a, b| a.length_squared().total_cmp(&b.length_squared()))
        .unwrap_or(DVec2::X);
    let mut order: Vec<usize> = (0..positions.len()).collect();
    order.sort_by(|&i, &j| {
        (positions[i] - origin)
            .dot(direction)
            .total_cmp(&(positions[j] - origin).dot(direction))
    });
    order.windows(2).map(|w| [w[0], w[1]]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const TOLERANCE: f64 = 1e-12;

    fn reproduce(tri: &OrientationTriangulation, blend: &Blend) -> DVec2 {
        blend.entries().map(|(i, w)| tri.positions()[i] * w).sum()
    }

    #[test]
    fn past_the_hull_the_nearest_edges_triangle_extrapolates_and_still_reproduces_the_query() {
        // Front (0, 0), a side (1, 0), a top (0, 1): below the equator the
        // triangle's own gradient goes on, the top weighing negatively.
        let tri = OrientationTriangulation::new(vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(0.0, 1.0),
        ]);
        let below = DVec2::new(0.25, -0.5);
        let blend = tri.extrapolated_blend(below);
        let weight = |n: usize| -> f64 {
            blend
                .0
                .iter()
                .filter(|(i, _)| *i == n)
                .map(|(_, w)| w)
                .sum()
        };
        assert!((weight(2) + 0.5).abs() < TOLERANCE);
        assert!((weight(1) - 0.25).abs() < TOLERANCE);
        assert!((weight(0) - 1.25).abs() < TOLERANCE);
        assert!((reproduce(&tri, &blend) - below).length() < TOLERANCE);
        // Inside, the ordinary blend.
        let inside = DVec2::new(0.2, 0.3);
        assert_eq!(tri.extrapolated_blend(inside), tri.blend(inside));
        // Collinear nodes: along the line past its end, across it held.
        let line = OrientationTriangulation::new(vec![DVec2::new(0.0, 0.0), DVec2::new(1.0, 0.0)]);
        let past = line.extrapolated_blend(DVec2::new(-0.5, 0.3));
        assert!((past.0[0].1 - 1.5).abs() < TOLERANCE && (past.0[1].1 + 0.5).abs() < TOLERANCE);
    }

    #[test]
    fn weights_inside_sum_to_one_and_reproduce_the_query() {
        let tri = OrientationTriangulation::new(vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(0.0, 2.0),
            DVec2::new(2.0, 2.0),
            DVec2::new(1.0, 3.0),
        ]);
        assert!(!tri.triangles().is_empty());
        for q in [
            DVec2::new(0.5, 0.5),
            DVec2::new(1.9, 1.0),
            DVec2::new(1.0, 2.5),
            DVec2::new(1.0, 1.0),
        ] {
            let blend = tri.blend(q);
            let sum: f64 = blend.entries().map(|(_, w)| w).sum();
            assert!((sum - 1.0).abs() < TOLERANCE);
            assert!(blend.entries().all(|(_, w)| w >= 0.0));
            assert!((reproduce(&tri, &blend) - q).length() < TOLERANCE, "{q}");
        }
    }

    #[test]
    fn a_node_gets_all_the_weight_at_its_own_position() {
        let points = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(0.0, 1.0),
        ];
        let tri = OrientationTriangulation::new(points.clone());
        for (i, p) in points.iter().enumerate() {
            let weight: f64 = tri
                .blend(*p)
                .entries()
                .filter(|(n, _)| *n == i)
                .map(|(_, w)| w)
                .sum();
            assert!((weight - 1.0).abs() < TOLERANCE);
        }
    }

    #[test]
    fn outside_the_hull_blends_the_nearest_edge() {
        let tri = OrientationTriangulation::new(vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(2.0, 0.0),
            DVec2::new(0.0, 2.0),
        ]);
        // Below the edge (0,0)–(2,0), at a quarter of its length.
        let blend = tri.blend(DVec2::new(0.5, -1.0));
        let mut entries: Vec<_> = blend.entries().collect();
        entries.sort_by_key(|e| e.0);
        assert_eq!(entries.len(), 2);
        assert_eq!(entries[0].0, 0);
        assert!((entries[0].1 - 0.75).abs() < TOLERANCE && (entries[1].1 - 0.25).abs() < TOLERANCE);
    }

    #[test]
    fn collinear_nodes_interpolate_along_their_line() {
        let tri = OrientationTriangulation::new(vec![
            DVec2::new(3.0, 0.0),
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
        ]);
        assert!(tri.triangles().is_empty());
        let blend = tri.blend(DVec2::new(2.0, 0.5));
        assert!((reproduce(&tri, &blend) - DVec2::new(2.0, 0.0)).length() < TOLERANCE);
        let beyond = tri.blend(DVec2::new(-5.0, 0.0));
        assert!((reproduce(&tri, &beyond) - DVec2::new(0.0, 0.0)).length() < TOLERANCE);
    }
}
