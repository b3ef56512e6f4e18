//! The default pivot of a part: the model point whose images are nearest
//! where the part's drawings meet its parent's in the key views.

pub use super::contact::PivotView;
use super::contact::contact;
use crate::math::{DMat3, DVec3};

/// Each part's default pivot: where it meets what it hangs from.
///
/// In each key view the **contact** is the part's samples inside the
/// others' closed drawings and the others' samples inside the part's — the
/// boundary of their overlap — or, where they do not overlap, the mean
/// midpoint of the part's samples and their nearest others that are at most
/// 1.25 times the closest distance apart (a head's chin over the collar). The pivot q is the model point whose
/// images P_v·q are nearest the contacts' centroids c_v,
///
/// `q = argmin Σ_v |P_v·q − c_v|² + ε·|q − a|²`, with ε = 10⁻⁶,
///
/// weighted by w_v = max(1 − f_v, 0.05), f_v the share of the part's
/// samples inside the others: an arm lying wholly over the body at the side
/// says little about where it joins it, the front's shoulder much. A
/// direction no view sees (z with a front view only) stays at the anchor
/// a's. A head's pivot is its neck, an arm's its shoulder, eyes'
/// their middle. Without any contact (nothing else drawn), the lowest point
/// of the part's drawings in the level views under the anchor: the bottom.
pub fn default_pivot(anchor: DVec3, views: &[PivotView]) -> DVec3 {
    let mut normal = DMat3::IDENTITY * 1e-6;
    let mut right = anchor * 1e-6;
    let mut seen = false;
    for view in views {
        let Some((c, w)) = contact(view) else {
            continue;
        };
        let b = view.orientation.basis();
        // Σ w·Pᵀ·P and Σ w·Pᵀ·c over the image's two rows.
        for (row, value) in [(b.right, c.x), (b.up, c.y)] {
            normal += outer(row, row) * w;
            right += row * (value * w);
        }
        seen = true;
    }
    if seen && normal.determinant().abs() > 1e-18 {
        return normal.inverse() * right;
    }
    let lowest = views
        .iter()
        .filter(|v| v.orientation.pitch.abs() < 1e-9)
        .flat_map(|v| v.part.iter().flat_map(|d| d.iter().map(|p| p.y)))
        .fold(f64::INFINITY, f64::min);
    DVec3::new(
        anchor.x,
        if lowest.is_finite() { lowest } else { anchor.y },
        anchor.z,
    )
}

/// `a·bᵀ`.
fn outer(a: DVec3, b: DVec3) -> DMat3 {
    DMat3::from_cols(a * b.x, a * b.y, a * b.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::DVec2;
    use crate::math::orientation::Orientation;

    /// The rectangle [x0, x1] × [y0, y1], counter-clockwise, a sample
    /// every 0.01 along each side.
    fn square(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<DVec2> {
        let corners = [
            DVec2::new(x0, y0),
            DVec2::new(x1, y0),
            DVec2::new(x1, y1),
            DVec2::new(x0, y1),
        ];
        (0..4)
            .flat_map(|side| {
                let (a, b) = (corners[side], corners[(side + 1) % 4]);
                let n = (a.distance(b) / 0.01).round() as usize;
                (0..n).map(move |k| a.lerp(b, k as f64 / n as f64))
            })
            .collect()
    }

    #[test]
    fn an_arms_default_pivot_is_where_it_overlaps_the_body_in_each_view() {
        // At the front an arm [1, 1.6] × [0, 1] hangs over a body
        // [−1, 1.2] × [−2, 0.8]: the boundary of their overlap
        // [1, 1.2] × [0, 0.8], evenly sampled, centres on (1.1, 0.4).
        let arm = square(1.0, 0.0, 1.6, 1.0);
        let body = square(-1.0, -2.0, 1.2, 0.8);
        let front = PivotView {
            orientation: Orientation::FRONT,
            part: vec![&arm],
            others: vec![(&body, true)],
        };
        let anchor = DVec3::new(1.3, 0.5, 0.25);
        let q = default_pivot(anchor, std::slice::from_ref(&front));
        assert!((q.x - 1.1).abs() < 0.02 && (q.y - 0.4).abs() < 0.02, "{q}");
        assert!((q.z - 0.25).abs() < 1e-5, "z, unseen, is the anchor's: {q}");
        // At the side (yaw 90, image x = −z) the overlap is
        // [0.3, 0.5] × [0, 0.8]: the pivot's z is −0.4.
        let side = Orientation::from_degrees(0.0, 90.0);
        assert!((side.basis().project(DVec3::Z).x + 1.0).abs() < 1e-12);
        let arm_side = square(0.3, 0.0, 0.5, 1.0);
        let body_side = square(0.1, -2.0, 0.7, 0.8);
        let views = [
            front,
            PivotView {
                orientation: side,
                part: vec![&arm_side],
                others: vec![(&body_side, true)],
            },
        ];
        let q = default_pivot(anchor, &views);
        assert!((q - DVec3::new(1.1, 0.4, -0.4)).length() < 0.03, "{q}");
        // An open stroke is no region to overlap.
        let open = [PivotView {
            orientation: Orientation::FRONT,
            part: vec![&arm],
            others: vec![(&body, false)],
        }];
        assert!((default_pivot(anchor, &open) - q).length() > 0.1);
    }

    #[test]
    fn apart_the_pivot_is_between_the_closest_samples_and_alone_the_bottom() {
        // A head [−0.5, 0.5] × [1, 2] above a body whose top is at 0.8.
        let head = square(-0.5, 1.0, 0.5, 2.0);
        let body = square(-1.0, -1.0, 1.0, 0.8);
        let views = [PivotView {
            orientation: Orientation::FRONT,
            part: vec![&head],
            others: vec![(&body, true)],
        }];
        let q = default_pivot(DVec3::new(0.0, 1.5, 0.1), &views);
        // The head's bottom side is 0.2 above the body's top all along, its
        // sides' lowest samples up to 0.25: the midpoints centre on x = 0
        // (by symmetry) just above y = 0.9.
        assert!(q.x.abs() < 1e-5 && (q.z - 0.1).abs() < 1e-5, "{q}");
        assert!(q.y > 0.9 - 1e-5 && q.y < 0.91, "{q}");
        let alone = [PivotView {
            orientation: Orientation::FRONT,
            part: vec![&head],
            others: vec![],
        }];
        assert_eq!(
            default_pivot(DVec3::new(0.1, 1.5, 0.3), &alone),
            DVec3::new(0.1, 1.0, 0.3)
        );
    }
}
