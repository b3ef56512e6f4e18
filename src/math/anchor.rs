//! The 3D anchor of a shape: the least-squares meeting point of its view lines.
//!
//! A key view k with camera frame (rₖ, uₖ, bₖ) that shows the shape with its
//! 2D centre cₖ says the anchor lies on the line
//! Lₖ = { aₖ + t bₖ }, aₖ = cₖₓ rₖ + cₖᵧ uₖ. The squared distance of X to Lₖ is
//! |Pₖ (X − aₖ)|² with the projector Pₖ = I − bₖ bₖᵀ, so the least-squares
//! anchor solves the 3×3 normal equations
//!
//! ```text
//! (Σₖ Pₖ) X = Σₖ Pₖ aₖ = Σₖ aₖ          (aₖ ⊥ bₖ, so Pₖ aₖ = aₖ)
//! ```
//!
//! With a front and a side view this reproduces the paper's rule (x, y from
//! the front, z from the others); with many views it averages them in the
//! least-squares sense, and where the lines meet in one point that point is
//! the exact answer.
//!
//! **Fallback.** When every view looks along the same axis (a front view only,
//! or front and back), Σ Pₖ is singular: the depth along that axis is unseen.
//! The system is then solved with a Tikhonov term ε·I (ε = [`REGULARISATION`]
//! × the number of views), which leaves the seen coordinates unchanged to
//! within ε and puts the unseen one on the model's mid-plane through the
//! origin (depth 0). Shapes at equal depth are drawn in file order.

use super::orientation::ViewBasis;
use super::{DMat3, DVec2, DVec3};

/// Relative weight of the regularising term that fixes unseen coordinates at 0.
pub const REGULARISATION: f64 = 1e-9;

/// Views closer than this (|bᵢ × bⱼ|) count as looking along the same axis.
pub const PARALLEL_TOLERANCE: f64 = 1e-6;

/// The solved anchor of one shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Anchor {
    /// The least-squares point, in model units.
    pub position: DVec3,
    /// False when all views look along one axis and the depth along it was
    /// set by the fallback (see the module docs).
    pub depth_seen: bool,
}

/// Solves the anchor from the (camera frame, 2D centre) of every view showing the shape.
pub fn solve_anchor(observations: &[(ViewBasis, DVec2)]) -> Anchor {
    let mut normal = DMat3::ZERO;
    let mut rhs = DVec3::ZERO;
    for (basis, center) in observations {
        let b = basis.back;
        let projector = DMat3::IDENTITY - DMat3::from_cols(b * b.x, b * b.y, b * b.z);
        normal += projector;
        rhs += basis.right * center.x + basis.up * center.y;
    }
    let depth_seen = observations.iter().any(|(a, _)| {
        observations
            .iter()
            .any(|(b, _)| a.back.cross(b.back).length() > PARALLEL_TOLERANCE)
    });
    let epsilon = REGULARISATION * observations.len().max(1) as f64;
    let regularised = normal + DMat3::IDENTITY * epsilon;
    let position = if regularised.determinant().abs() > 0.0 {
        regularised.inverse() * rhs
    } else {
        DVec3::ZERO
    };
    Anchor {
        position,
        depth_seen,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::orientation::Orientation;

    const TOLERANCE: f64 = 1e-6;

    fn observe(point: DVec3, pitch: f64, yaw: f64) -> (ViewBasis, DVec2) {
        let basis = Orientation::from_degrees(pitch, yaw).basis();
        (basis, basis.project(point))
    }

    #[test]
    fn lines_through_one_point_meet_at_that_point() {
        let point = DVec3::new(0.4, -1.2, 2.5);
        let cases: [&[(f64, f64)]; 4] = [
            &[(0.0, 0.0), (0.0, 90.0)],
            &[(0.0, 0.0), (0.0, 90.0), (90.0, 0.0)],
            &[(30.0, 20.0), (-10.0, 140.0)],
            &[(0.0, 0.0), (45.0, -60.0), (90.0, 10.0), (-30.0, 170.0)],
        ];
        for views in cases {
            let obs: Vec<_> = views.iter().map(|&(p, y)| observe(point, p, y)).collect();
            let anchor = solve_anchor(&obs);
            assert!(
                (anchor.position - point).length() < TOLERANCE,
                "{views:?}: {:?}",
                anchor.position
            );
            assert!(anchor.depth_seen);
        }
    }

    #[test]
    fn inconsistent_heights_are_averaged() {
        // Front says y = 1, side says y = 3 (and z = 2): least squares gives y = 2.
        let front = (Orientation::FRONT.basis(), DVec2::new(0.5, 1.0));
        let side_basis = Orientation::from_degrees(0.0, 90.0).basis();
        // Side view: screen right is −z, so image x = −z.
        let side = (side_basis, DVec2::new(-2.0, 3.0));
        let anchor = solve_anchor(&[front, side]);
        assert!(
            (anchor.position - DVec3::new(0.5, 2.0, 2.0)).length() < TOLERANCE,
            "{:?}",
            anchor.position
        );
    }

    #[test]
    fn a_front_view_alone_puts_the_anchor_on_the_mid_plane() {
        let front = (Orientation::FRONT.basis(), DVec2::new(0.7, -0.2));
        let back = (
            Orientation::from_degrees(0.0, 180.0).basis(),
            DVec2::new(-0.7, -0.2),
        );
        for obs in [vec![front], vec![front, back]] {
            let anchor = solve_anchor(&obs);
            assert!((anchor.position - DVec3::new(0.7, -0.2, 0.0)).length() < TOLERANCE);
            assert!(!anchor.depth_seen);
        }
    }
}
