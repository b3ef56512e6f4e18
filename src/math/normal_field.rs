//! The normal field inside a shape (paper §4.2–4.3): the CPU reference of
//! what the GPU computes.
//!
//! For a point p and contour samples pᵢ with unit outward normals μᵢ (eq. 1–3):
//!
//! ```text
//! n_xy(p) = Σ wᵢ μᵢ / Σ wᵢ,   wᵢ = 1 / |p − pᵢ|²,   n_z = √(1 − |n_xy|²)
//! ```
//!
//! a convex combination of unit vectors, so |n_xy| ≤ 1. For a circle of
//! radius R it is exactly the hemisphere: at distance a from the centre,
//! n_xy = a/R along the radius (the continuous sums are Poisson-kernel
//! integrals, ∫dθ/(A − B cos θ) = 2π/√(A² − B²)).
//!
//! Shading constraints (paper Fig. 9) add samples qⱼ of a curve drawn inside
//! the shape, with unit normals νⱼ and weights
//! `strength · ρ² / (d² (d² + ρ²))`, d = |p − qⱼ|: like the contour's 1/d²
//! within the curve's reach ρ, falling as ρ²/d⁴ beyond it, so that a curve
//! shapes its neighbourhood and not the whole shape. Their normal depends on
//! the side of the curve p is on (s = sign ν·(p − q) at the curve's sample
//! q nearest to p): a ridge pushes the field away from the curve (s νⱼ), a
//! valley towards it (−s νⱼ); a bump (closed curve, νⱼ outward) tilts the field inside it
//! outwards like a small dome (νⱼ, only for p inside the curve), a dent
//! inwards (−νⱼ); outside a closed curve the field is the contour's alone.
//! Near the curve these samples dominate; far away their 1/d² weight is small
//! against the contour's.
//!
//! The GPU evaluates the field at the vertices of a regular grid over the
//! shape's bounding box and interpolates it bilinearly ([`NormalGrid`]); the
//! grid has [`grid_cells`] cells per side, from its size on screen.

use super::polygon::winding_number;
use super::{DVec2, DVec3};

/// What a shading-constraint curve does to the field.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConstraintEffect {
    /// Normals turn away from the curve on both sides (a crest).
    Ridge,
    /// Normals turn towards the curve (a crease).
    Valley,
    /// Inside the closed curve normals turn outwards (a raised dome).
    Bump,
    /// Inside the closed curve normals turn inwards (a hollow).
    Dent,
}

/// A shading-constraint curve, sampled, in the same space as the contour.
#[derive(Clone, Debug, PartialEq)]
pub struct FieldConstraint {
    /// What it does.
    pub effect: ConstraintEffect,
    /// Weight of its samples relative to the contour's (1: the same).
    pub strength: f64,
    /// Distance (model units) within which it weighs like the contour.
    pub reach: f64,
    /// Samples along the curve.
    pub points: Vec<DVec2>,
    /// Unit normals at the samples (outward for closed curves).
    pub normals: Vec<DVec2>,
}

/// Places a constraint drawn in a key view onto the shape as posed now.
///
/// The curve is drawn against the shape's drawing in that view, whose
/// bounding box is `drawn`; it keeps its place relative to the box, mapped
/// onto the posed contour's box `posed` (`x' = lo' + (x − lo)·s`, `s` the
/// ratio of the box sizes), mirrored left–right when the model is seen from
/// behind that view (`mirror`). Normals map with the inverse transpose,
/// `ν' ∝ ν / s`.
pub fn place_constraint(
    points: &[DVec2],
    normals: &[DVec2],
    drawn: (DVec2, DVec2),
    posed: (DVec2, DVec2),
    mirror: bool,
) -> (Vec<DVec2>, Vec<DVec2>) {
    let size = (drawn.1 - drawn.0).max(DVec2::splat(1e-12));
    let scale = (posed.1 - posed.0) / size;
    let flip = if mirror { -1.0 } else { 1.0 };
    let placed = points
        .iter()
        .map(|p| {
            let mut t = (*p - drawn.0) / size;
            if mirror {
                t.x = 1.0 - t.x;
            }
            posed.0 + t * (posed.1 - posed.0)
        })
        .collect();
    let turned = normals
        .iter()
        .map(|n| {
            let m = DVec2::new(flip * n.x / scale.x.max(1e-12), n.y / scale.y.max(1e-12));
            m.normalize_or(*n)
        })
        .collect();
    (placed, turned)
}

/// Below this squared distance a point is on a sample: the sample's normal.
const ON_SAMPLE: f64 = 1e-24;

/// The field at `p`: eq. 1–3 over the contour plus the constraints.
pub fn normal_at(
    points: &[DVec2],
    normals: &[DVec2],
    constraints: &[FieldConstraint],
    p: DVec2,
) -> DVec3 {
    let mut sum = DVec2::ZERO;
    let mut weight = 0.0;
    for (&q, &mu) in points.iter().zip(normals) {
        let d2 = p.distance_squared(q);
        if d2 < ON_SAMPLE {
            return DVec3::new(mu.x, mu.y, 0.0);
        }
        sum += mu / d2;
        weight += 1.0 / d2;
    }
    for c in constraints {
        let sign = match c.effect {
            ConstraintEffect::Ridge => curve_side(c, p),
            ConstraintEffect::Valley => -curve_side(c, p),
            _ if winding_number(&c.points, p) == 0 => continue,
            ConstraintEffect::Bump => 1.0,
            ConstraintEffect::Dent => -1.0,
        };
        for (&q, &nu) in c.points.iter().zip(&c.normals) {
            let d2 = p.distance_squared(q).max(ON_SAMPLE);
            let r2 = c.reach * c.reach;
            let w = c.strength * r2 / (d2 * (d2 + r2));
            let mu = nu * sign;
            sum += mu * w;
            weight += w;
        }
    }
    if weight <= 0.0 {
        return DVec3::Z;
    }
    lift(sum / weight)
}

/// Which side of an open constraint curve `p` is on: the sign of
/// ν·(p − q) at the curve's sample q nearest to p (+1 on the side its
/// normals point to).
fn curve_side(c: &FieldConstraint, p: DVec2) -> f64 {
    let nearest = c.points.iter().zip(&c.normals).min_by(|a, b| {
        p.distance_squared(*a.0)
            .total_cmp(&p.distance_squared(*b.0))
    });
    match nearest {
        Some((q, nu)) if nu.dot(p - *q) < 0.0 => -1.0,
        _ => 1.0,
    }
}

/// (x, y, √(1 − x² − y²)), the xy clamped to the unit disc.
pub fn lift(xy: DVec2) -> DVec3 {
    let xy = if xy.length_squared() > 1.0 {
        xy.normalize()
    } else {
        xy
    };
    DVec3::new(xy.x, xy.y, (1.0 - xy.length_squared()).max(0.0).sqrt())
}

/// Grid cells per side: one per `cell_pixels` of the box's longest side on
/// screen, clamped to [`MIN_GRID_CELLS`, `MAX_GRID_CELLS`] (the paper: 4 to
/// 64 for 512 px, i.e. 8 px per cell).
pub fn grid_cells(longest_side_pixels: f64, cell_pixels: f64) -> u32 {
    let cells = (longest_side_pixels / cell_pixels.max(1e-6)).ceil();
    if cells.is_nan() {
        MIN_GRID_CELLS
    } else {
        // `as` saturates: +∞ becomes u32::MAX, then the clamp.
        (cells as u32).clamp(MIN_GRID_CELLS, MAX_GRID_CELLS)
    }
}

/// Grid cells per side for a shape with shading constraints: eight times
/// finer (about a pixel per cell by default), up to
/// [`MAX_CONSTRAINED_GRID_CELLS`], since ridges and the rims of bumps are
/// creases that a coarse bilinear grid turns into steps.
pub fn constrained_grid_cells(longest_side_pixels: f64, cell_pixels: f64) -> u32 {
    let cells = (longest_side_pixels / (0.125 * cell_pixels).max(1e-6)).ceil();
    if cells.is_nan() {
        MIN_GRID_CELLS
    } else {
        (cells as u32).clamp(MIN_GRID_CELLS, MAX_CONSTRAINED_GRID_CELLS)
    }
}

/// Most grid cells per side of a shape with constraints.
pub const MAX_CONSTRAINED_GRID_CELLS: u32 = 256;

/// Fewest grid cells per side.
pub const MIN_GRID_CELLS: u32 = 4;
/// Most grid cells per side.
pub const MAX_GRID_CELLS: u32 = 64;
/// Screen pixels per grid cell by default (64 cells for 512 px).
pub const DEFAULT_CELL_PIXELS: f64 = 8.0;

/// The field at the (cells + 1)² vertices of a regular grid over a box.
#[derive(Clone, Debug, PartialEq)]
pub struct NormalGrid {
    /// Lower-left corner of the box.
    pub min: DVec2,
    /// Upper-right corner.
    pub max: DVec2,
    /// Cells per side.
    pub cells: u32,
    /// Row by row from `min` (x fastest), (cells + 1)² values.
    pub normals: Vec<DVec3>,
}

impl NormalGrid {
    /// Evaluates [`normal_at`] at every vertex of the grid.
    pub fn evaluate(
        points: &[DVec2],
        normals: &[DVec2],
        constraints: &[FieldConstraint],
        min: DVec2,
        max: DVec2,
        cells: u32,
    ) -> Self {
        let n = cells.max(1);
        let mut values = Vec::with_capacity(((n + 1) * (n + 1)) as usize);
        for j in 0..=n {
            for i in 0..=n {
                let p = Self::vertex_at(min, max, n, i, j);
                values.push(normal_at(points, normals, constraints, p));
            }
        }
        Self {
            min,
            max,
            cells: n,
            normals: values,
        }
    }

    /// Position of vertex (i, j).
    pub fn vertex_at(min: DVec2, max: DVec2, cells: u32, i: u32, j: u32) -> DVec2 {
        min + (max - min) * DVec2::new(f64::from(i), f64::from(j)) / f64::from(cells)
    }

    /// The field at `p`: n_xy bilinear between the four vertices around it
    /// (clamped to the box), lifted to the hemisphere.
    pub fn sample(&self, p: DVec2) -> DVec3 {
        let n = self.cells;
        let extent = (self.max - self.min).max(DVec2::splat(1e-300));
        let t =
            ((p - self.min) / extent * f64::from(n)).clamp(DVec2::ZERO, DVec2::splat(f64::from(n)));
        let i = (t.x.floor() as u32).min(n - 1);
        let j = (t.y.floor() as u32).min(n - 1);
        let (fx, fy) = (t.x - f64::from(i), t.y - f64::from(j));
        let at = |i: u32, j: u32| self.normals[(j * (n + 1) + i) as usize].truncate();
        let bottom = at(i, j).lerp(at(i + 1, j), fx);
        let top = at(i, j + 1).lerp(at(i + 1, j + 1), fx);
        lift(bottom.lerp(top, fy))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    fn circle(n: usize, r: f64) -> (Vec<DVec2>, Vec<DVec2>) {
        (0..n)
            .map(|k| {
                let a = TAU * (k as f64 + 0.5) / n as f64;
                let u = DVec2::new(a.cos(), a.sin());
                (u * r, u)
            })
            .unzip()
    }

    #[test]
    fn inside_a_circle_the_field_is_the_hemisphere() {
        let (p, n) = circle(4000, 2.0);
        for &(x, y) in &[(0.0, 0.0), (0.5, 0.0), (0.0, -1.0), (1.2, 0.9), (-1.5, 0.3)] {
            let q = DVec2::new(x, y);
            let expected = lift(q / 2.0);
            let got = normal_at(&p, &n, &[], q);
            assert!(
                (got - expected).length() < 1e-6,
                "at {q}: {got} vs {expected}"
            );
        }
    }

    #[test]
    fn on_a_sample_the_field_is_its_normal() {
        let (p, n) = circle(64, 1.0);
        assert_eq!(
            normal_at(&p, &n, &[], p[3]),
            DVec3::new(n[3].x, n[3].y, 0.0)
        );
    }

    #[test]
    fn grid_sizes_follow_the_paper() {
        assert_eq!(grid_cells(512.0, DEFAULT_CELL_PIXELS), 64);
        assert_eq!(grid_cells(4096.0, DEFAULT_CELL_PIXELS), 64);
        assert_eq!(grid_cells(10.0, DEFAULT_CELL_PIXELS), 4);
        assert_eq!(grid_cells(200.0, DEFAULT_CELL_PIXELS), 25);
        assert_eq!(grid_cells(f64::NAN, DEFAULT_CELL_PIXELS), 4);
        assert_eq!(constrained_grid_cells(200.0, DEFAULT_CELL_PIXELS), 200);
        assert_eq!(constrained_grid_cells(4096.0, DEFAULT_CELL_PIXELS), 256);
    }

    #[test]
    fn the_grid_reproduces_the_field_at_vertices_and_approximates_it_between() {
        let (p, n) = circle(1000, 1.0);
        let (min, max) = (DVec2::splat(-1.0), DVec2::splat(1.0));
        let grid = NormalGrid::evaluate(&p, &n, &[], min, max, 32);
        let v = NormalGrid::vertex_at(min, max, 32, 10, 20);
        assert!((grid.sample(v) - normal_at(&p, &n, &[], v)).length() < 1e-12);
        for &(x, y) in &[(0.1, 0.2), (-0.43, 0.31), (0.6, -0.5)] {
            let q = DVec2::new(x, y);
            let err = (grid.sample(q) - normal_at(&p, &n, &[], q)).length();
            assert!(err < 2e-3, "at {q}: {err}");
        }
    }

    fn line_constraint(effect: ConstraintEffect) -> FieldConstraint {
        // A horizontal curve y = 0 from x = −0.5 to 0.5, normals up.
        let points: Vec<DVec2> = (0..=50)
            .map(|k| DVec2::new(-0.5 + k as f64 / 50.0, 0.0))
            .collect();
        FieldConstraint {
            effect,
            strength: 1.0,
            reach: 0.3,
            normals: vec![DVec2::Y; points.len()],
            points,
        }
    }

    #[test]
    fn a_ridge_turns_normals_away_near_it_and_barely_changes_the_far_side() {
        let (p, n) = circle(500, 2.0);
        let ridge = [line_constraint(ConstraintEffect::Ridge)];
        let above = DVec2::new(0.0, 0.1);
        let below = DVec2::new(0.0, -0.1);
        let plain_above = normal_at(&p, &n, &[], above);
        assert!(normal_at(&p, &n, &ridge, above).y > plain_above.y + 0.5);
        assert!(normal_at(&p, &n, &ridge, below).y < normal_at(&p, &n, &[], below).y - 0.5);
        let valley = [line_constraint(ConstraintEffect::Valley)];
        assert!(normal_at(&p, &n, &valley, above).y < plain_above.y - 0.5);
        // Far from the curve the field hardly moves.
        let far = DVec2::new(0.0, -1.5);
        let change = (normal_at(&p, &n, &ridge, far) - normal_at(&p, &n, &[], far)).length();
        assert!(change < 0.01, "far change {change}");
    }

    #[test]
    fn constraints_follow_the_box_of_the_shape() {
        let drawn = (DVec2::new(0.0, 0.0), DVec2::new(2.0, 1.0));
        let posed = (DVec2::new(10.0, 10.0), DVec2::new(11.0, 12.0));
        let points = [DVec2::new(0.5, 0.5), DVec2::new(2.0, 0.0)];
        let normals = [DVec2::X, DVec2::new(1.0, 1.0).normalize()];
        let (p, n) = place_constraint(&points, &normals, drawn, posed, false);
        assert_eq!(p, [DVec2::new(10.25, 11.0), DVec2::new(11.0, 10.0)]);
        assert_eq!(n[0], DVec2::X);
        // Scaled by (0.5, 2): the normal of the line x + y = c becomes that of 2x + y/2 = c.
        assert!((n[1] - DVec2::new(4.0, 1.0).normalize()).length() < 1e-12);
        let (p, n) = place_constraint(&points, &normals, drawn, posed, true);
        assert_eq!(p[0], DVec2::new(10.75, 11.0));
        assert_eq!(n[0], -DVec2::X);
    }

    #[test]
    fn a_bump_tilts_its_inside_outwards_and_leaves_the_outside_alone() {
        let (p, n) = circle(500, 2.0);
        let (bp, bn) = circle(100, 0.3);
        let bump = |effect| FieldConstraint {
            effect,
            strength: 1.0,
            reach: 0.3,
            points: bp.iter().map(|q| *q + DVec2::new(0.5, 0.0)).collect(),
            normals: bn.clone(),
        };
        let inside = DVec2::new(0.7, 0.0); // right of the bump's centre
        let plain = normal_at(&p, &n, &[], inside);
        assert!(normal_at(&p, &n, &[bump(ConstraintEffect::Bump)], inside).x > plain.x + 0.2);
        assert!(normal_at(&p, &n, &[bump(ConstraintEffect::Dent)], inside).x < plain.x - 0.2);
        let outside = DVec2::new(-1.0, 0.5);
        let change = (normal_at(&p, &n, &[bump(ConstraintEffect::Bump)], outside)
            - normal_at(&p, &n, &[], outside))
        .length();
        assert_eq!(change, 0.0);
    }
}
