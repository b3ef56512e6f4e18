//! A closed polyline's edges bucketed by height, for many winding-number
//! queries: an edge a→b adds to the winding number about p only when p.y
//! lies in [min(a.y, b.y), max(a.y, b.y)) (see [`winding_step`]), so a
//! query reads only the edges of its horizontal slab. The answer is
//! [`winding_number`]'s exactly; with as many slabs as edges, a query of a
//! drawing sampled evenly reads a few edges instead of all of them.

use super::DVec2;
#[cfg(doc)]
use super::polygon::winding_number;
use super::polygon::winding_step;

/// The edges of one closed polyline by horizontal slab.
#[derive(Clone, Debug)]
pub struct WindingIndex<'a> {
    /// The polyline's points (edge i runs from point i to point i + 1).
    points: &'a [DVec2],
    /// The lowest point's y.
    bottom: f64,
    /// The highest point's y.
    top: f64,
    /// Height of a slab.
    slab_height: f64,
    /// Slab s's edges are `edges[starts[s]..starts[s + 1]]`.
    starts: Vec<usize>,
    /// Edge indices, slab by slab.
    edges: Vec<usize>,
}

impl<'a> WindingIndex<'a> {
    /// The index of `points`, or `None` when one is not finite (there the
    /// slabs are not defined: ask [`winding_number`]).
    pub fn new(points: &'a [DVec2]) -> Option<Self> {
        if points.is_empty() || !points.iter().all(|p| p.is_finite()) {
            return None;
        }
        let n = points.len();
        let bottom = points.iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
        let top = points.iter().map(|p| p.y).fold(f64::NEG_INFINITY, f64::max);
        let slabs = if top > bottom { n } else { 1 };
        let mut index = Self {
            points,
            bottom,
            top,
            slab_height: (top - bottom) / slabs as f64,
            starts: vec![0; slabs + 1],
            edges: Vec::new(),
        };
        index.fill(slabs);
        Some(index)
    }

    /// Lists every edge under each slab its height range meets.
    fn fill(&mut self, slabs: usize) {
        let spans: Vec<(usize, usize)> = (0..self.points.len()).map(|i| self.span(i)).collect();
        for &(lo, hi) in &spans {
            for s in lo..=hi {
                self.starts[s + 1] += 1;
            }
        }
        for s in 0..slabs {
            self.starts[s + 1] += self.starts[s];
        }
        let mut next = self.starts.clone();
        self.edges = vec![0; self.starts[slabs]];
        for (edge, &(lo, hi)) in spans.iter().enumerate() {
            for slot in &mut next[lo..=hi] {
                self.edges[*slot] = edge;
                *slot += 1;
            }
        }
    }

    /// The first and last slab edge `i`'s height range meets.
    fn span(&self, i: usize) -> (usize, usize) {
        let (a, b) = (self.points[i], self.points[(i + 1) % self.points.len()]);
        (self.slab(a.y.min(b.y)), self.slab(a.y.max(b.y)))
    }

    /// The slab of height `y` (monotone in `y`, clamped to the slabs).
    fn slab(&self, y: f64) -> usize {
        let last = self.starts.len() - 2;
        if self.slab_height > 0.0 {
            (((y - self.bottom) / self.slab_height).floor().max(0.0) as usize).min(last)
        } else {
            0
        }
    }

    /// The polyline's winding number about `p`, as [`winding_number`].
    pub fn winding_number(&self, p: DVec2) -> i32 {
        if !(p.y >= self.bottom && p.y <= self.top) {
            return 0;
        }
        let s = self.slab(p.y);
        let n = self.points.len();
        self.edges[self.starts[s]..self.starts[s + 1]]
            .iter()
            .map(|&i| winding_step(self.points[i], self.points[(i + 1) % n], p))
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::polygon::winding_number;
    use crate::math::rng::Rng;

    #[test]
    fn the_slabbed_winding_number_is_the_polylines_everywhere() {
        let mut rng = Rng::new(11);
        for n in [1, 2, 3, 7, 40] {
            // A random, self-crossing polyline, and points on its vertices too.
            let points: Vec<DVec2> = (0..n)
                .map(|_| DVec2::new(rng.unit(), (4.0 * rng.unit()).round() / 4.0))
                .collect();
            let index = WindingIndex::new(&points).unwrap();
            let queries = (0..500)
                .map(|_| DVec2::new(1.2 * rng.unit() - 0.1, 1.2 * rng.unit() - 0.1))
                .chain(points.iter().copied());
            for p in queries {
                assert_eq!(index.winding_number(p), winding_number(&points, p), "{p}");
            }
        }
    }
}
