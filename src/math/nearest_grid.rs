//! Points in a uniform grid, for many nearest-point queries: a query reads
//! the cells in rings around its own until no unread cell can hold a
//! nearer point. The answer is the brute-force scan's exactly, ties going
//! to the first point in order; about √n cells on a side, so a query near
//! the points reads a few cells instead of every point.

use super::DVec2;

/// Points by grid cell.
#[derive(Clone, Debug)]
pub struct NearestGrid<'a> {
    /// The points, in order.
    points: &'a [DVec2],
    /// The grid's lower left corner (the points' least x and y).
    origin: DVec2,
    /// Width and height of a cell.
    cell: f64,
    /// Cells across.
    columns: i64,
    /// Cells up.
    rows: i64,
    /// Cell c's points are `entries[starts[c]..starts[c + 1]]`, c = row · columns + column.
    starts: Vec<usize>,
    /// Point indices, cell by cell, ascending within each.
    entries: Vec<usize>,
}

impl<'a> NearestGrid<'a> {
    /// The grid of `points`, or `None` when there are none or one is not
    /// finite (then ask [`nearest_brute_force`]).
    pub fn new(points: &'a [DVec2]) -> Option<Self> {
        if points.is_empty() || !points.iter().all(|p| p.is_finite()) {
            return None;
        }
        let (origin, corner) = super::polygon::bounding_box(points)?;
        let extent = (corner - origin).max_element();
        let cell = if extent > 0.0 {
            extent / (points.len() as f64).sqrt()
        } else {
            1.0
        };
        let span = |d: f64| (d / cell).floor() as i64 + 1;
        let mut grid = Self {
            points,
            origin,
            cell,
            columns: span(corner.x - origin.x),
            rows: span(corner.y - origin.y),
            starts: Vec::new(),
            entries: Vec::new(),
        };
        grid.fill();
        Some(grid)
    }

    /// Lists every point under its cell, in order.
    fn fill(&mut self) {
        let count = (self.columns * self.rows) as usize;
        let cells: Vec<usize> = self.points.iter().map(|&p| self.cell_index(p)).collect();
        self.starts = vec![0; count + 1];
        for &c in &cells {
            self.starts[c + 1] += 1;
        }
        for c in 0..count {
            self.starts[c + 1] += self.starts[c];
        }
        let mut next = self.starts.clone();
        self.entries = vec![0; self.points.len()];
        for (i, &c) in cells.iter().enumerate() {
            self.entries[next[c]] = i;
            next[c] += 1;
        }
    }

    /// The (column, row) of the cell holding `p`, unclamped.
    fn cell_of(&self, p: DVec2) -> (i64, i64) {
        let at = (p - self.origin) / self.cell;
        (at.x.floor() as i64, at.y.floor() as i64)
    }

    /// The index in `starts` of the grid cell holding point `p` of the set.
    fn cell_index(&self, p: DVec2) -> usize {
        let (x, y) = self.cell_of(p);
        let (x, y) = (x.clamp(0, self.columns - 1), y.clamp(0, self.rows - 1));
        (y * self.columns + x) as usize
    }

    /// The point nearest `a` and its distance, as [`nearest_brute_force`]
    /// (the first such point in order), for a finite `a`.
    pub fn nearest(&self, a: DVec2) -> (f64, DVec2) {
        let (cx, cy) = self.cell_of(a);
        // Rings nearer than the grid hold no cell.
        let first = [-cx, cx - (self.columns - 1), -cy, cy - (self.rows - 1), 0]
            .into_iter()
            .max()
            .unwrap_or(0);
        let last = first + self.columns + self.rows;
        let mut best: Option<(f64, usize)> = None;
        for r in first..=last {
            self.read_ring(a, (cx, cy), r, &mut best);
            // Unread points lie at least r cells away; one cell spare for rounding.
            if best.is_some_and(|(d, _)| d < (r - 1) as f64 * self.cell) {
                break;
            }
        }
        let (d, i) = best.expect("a grid holds a point");
        (d, self.points[i])
    }

    /// Reads the cells r rings from `(cx, cy)` into `best` (distance, index).
    fn read_ring(&self, a: DVec2, (cx, cy): (i64, i64), r: i64, best: &mut Option<(f64, usize)>) {
        for y in (cy - r).max(0)..=(cy + r).min(self.rows - 1) {
            let edge_row = y == cy - r || y == cy + r;
            let step = if edge_row || r == 0 { 1 } else { 2 * r };
            let mut x = cx - r;
            while x <= cx + r {
                if (0..self.columns).contains(&x) {
                    self.read_cell(a, (y * self.columns + x) as usize, best);
                }
                x += step;
            }
        }
    }

    /// Reads cell `c`'s points into `best` (distance, index).
    fn read_cell(&self, a: DVec2, c: usize, best: &mut Option<(f64, usize)>) {
        for &i in &self.entries[self.starts[c]..self.starts[c + 1]] {
            let d = a.distance(self.points[i]);
            if best.is_none_or(|(bd, bi)| d < bd || (d == bd && i < bi)) {
                *best = Some((d, i));
            }
        }
    }
}

/// The point of `points` nearest `a` and its distance, the first such in
/// order; `None` when there are none.
pub fn nearest_brute_force(points: &[DVec2], a: DVec2) -> Option<(f64, DVec2)> {
    points
        .iter()
        .map(|b| (a.distance(*b), *b))
        .min_by(|x, y| x.0.total_cmp(&y.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rng::Rng;

    #[test]
    fn the_grids_nearest_point_is_the_brute_force_scans() {
        let mut rng = Rng::new(5);
        for n in [1, 2, 9, 300] {
            // Coarse coordinates, so that ties happen.
            let mut coarse = || (8.0 * rng.unit()).round() / 8.0;
            let points: Vec<DVec2> = (0..n).map(|_| DVec2::new(coarse(), coarse())).collect();
            let grid = NearestGrid::new(&points).unwrap();
            for k in 0..400 {
                let a = DVec2::new(3.0 * rng.unit() - 1.0, 3.0 * rng.unit() - 1.0);
                let a = if k % 4 == 0 { a.round() / 2.0 } else { a };
                assert_eq!(
                    Some(grid.nearest(a)),
                    nearest_brute_force(&points, a),
                    "{a}"
                );
            }
        }
    }
}
