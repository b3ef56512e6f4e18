//! Parts that turn on their own: a head that looks around while the body
//! stays.
//!
//! A turned part has an orientation offset (pitch, yaw, roll) relative to
//! its parent — the model, or the innermost turned part around it — and a
//! **pivot** q, a model-space point where it meets its parent. Its shapes
//! are posed from the model's orientation space at the part's own
//! orientation
//!
//! `o_p = (clamp(θ_F + Δθ), ψ_F + Δψ)`
//!
//! (the parent frame's pitch and yaw plus the offset's: the offsets of a
//! puppet's angle parameters, not a composition of rotations, so that a
//! head turned 30° looks 30° further round whatever the body does), and
//! then placed by the 2D map of its **frame**
//!
//! `M_p(x) = M_F(R(ρ)·(x − P(o_p)·q) + P(o_F)·q)`,
//!
//! which turns the part's picture by its roll ρ about the pivot's image and
//! puts the pivot's image at the orientation o_p where the parent's frame
//! puts the pivot's image at o_F: `M_p(P(o_p)·q) = M_F(P(o_F)·q)`, so the
//! pivot stays attached as the parent is posed. Frames compose: a turned
//! part inside a turned part (head → jaw) starts from its parent's frame.
//! The model itself is the identity frame at the model's orientation.

use super::orientation::{Orientation, rotation_matrix};
use super::paint_order::PaintOrder;
use super::{DMat2, DVec2, DVec3};

/// One part's turn relative to its parent.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PartTurn {
    /// Index of the part (in [`PaintOrder::part_parents`]).
    pub part: usize,
    /// Pitch offset, radians.
    pub pitch: f64,
    /// Yaw offset, radians.
    pub yaw: f64,
    /// Roll offset, radians, counter-clockwise on screen about the pivot.
    pub roll: f64,
    /// Where the part meets its parent, model space.
    pub pivot: DVec3,
}

/// Where a frame's shapes are posed and how their picture is placed:
/// `x ↦ linear·x + offset` after posing at `orientation`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TurnFrame {
    /// The orientation its shapes are posed at.
    pub orientation: Orientation,
    /// Rotation of the picture (the rolls so far).
    pub linear: DMat2,
    /// Translation of the picture.
    pub offset: DVec2,
}

impl TurnFrame {
    /// The model's own frame at `orientation`.
    pub fn root(orientation: Orientation) -> Self {
        Self {
            orientation,
            linear: DMat2::IDENTITY,
            offset: DVec2::ZERO,
        }
    }

    /// Places a point posed at this frame's orientation.
    pub fn place(&self, x: DVec2) -> DVec2 {
        self.linear * x + self.offset
    }

    /// The frame of `turn` inside this one (see the module docs); `clamp`
    /// moves the part's orientation into the model's range.
    pub fn turned(&self, turn: &PartTurn, clamp: &dyn Fn(Orientation) -> Orientation) -> Self {
        let o = Orientation {
            pitch: self.orientation.pitch + turn.pitch,
            yaw: self.orientation.yaw + turn.yaw,
        }
        .normalized();
        let orientation = clamp(o);
        let at_part = orientation.basis().project(turn.pivot);
        let at_parent = self.orientation.basis().project(turn.pivot);
        let roll = rotation_matrix(turn.roll);
        // M_p(x) = R_F·(R(ρ)·(x − a) + b) + t_F.
        Self {
            orientation,
            linear: self.linear * roll,
            offset: self.linear * (at_parent - roll * at_part) + self.offset,
        }
    }
}

/// Per part, the frame it is posed in: its own when it is turned, else the
/// innermost turned part's around it, else `None` (the model's frame).
/// `turns` may come in any order; a part turned twice takes the last.
pub fn part_frames(
    parts: &PaintOrder,
    orientation: Orientation,
    turns: &[PartTurn],
    clamp: &dyn Fn(Orientation) -> Orientation,
) -> Vec<Option<TurnFrame>> {
    let count = parts.part_parents.len();
    let mut frames: Vec<Option<TurnFrame>> = vec![None; count];
    let mut done = vec![false; count];
    let root = TurnFrame::root(orientation);
    // Parents first: a part's frame needs its parent's.
    fn resolve(
        p: usize,
        parts: &PaintOrder,
        turns: &[PartTurn],
        root: &TurnFrame,
        clamp: &dyn Fn(Orientation) -> Orientation,
        frames: &mut Vec<Option<TurnFrame>>,
        done: &mut Vec<bool>,
        depth: usize,
    ) {
        if done[p] || depth > parts.part_parents.len() {
            return;
        }
        let parent = parts.part_parents[p];
        if let Some(q) = parent {
            resolve(q, parts, turns, root, clamp, frames, done, depth + 1);
        }
        let outer = parent.and_then(|q| frames[q]);
        frames[p] = match turns.iter().rev().find(|t| t.part == p) {
            Some(turn) => Some(outer.unwrap_or(*root).turned(turn, clamp)),
            None => outer,
        };
        done[p] = true;
    }
    for p in 0..count {
        resolve(p, parts, turns, &root, clamp, &mut frames, &mut done, 0);
    }
    frames
}

/// A key view's drawings around one part, for its default pivot.
#[derive(Clone, Debug)]
pub struct PivotView<'a> {
    /// The view's orientation.
    pub orientation: Orientation,
    /// The part's drawings there.
    pub part: Vec<&'a [DVec2]>,
    /// The drawings of what it hangs from (its parent's other shapes),
    /// closed ones only count as regions.
    pub others: Vec<(&'a [DVec2], bool)>,
}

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
    let mut normal = super::DMat3::IDENTITY * 1e-6;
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
fn outer(a: DVec3, b: DVec3) -> super::DMat3 {
    super::DMat3::from_cols(a * b.x, a * b.y, a * b.z)
}

/// The centroid of where the part meets the others in one view and its
/// weight (see [`default_pivot`]), or `None` when either is not drawn there.
fn contact(view: &PivotView) -> Option<(DVec2, f64)> {
    use super::polygon::winding_number;
    let part: Vec<&[DVec2]> = view.part.iter().copied().filter(|d| d.len() >= 3).collect();
    if part.is_empty() || view.others.iter().all(|(d, _)| d.is_empty()) {
        return None;
    }
    let inside_others = |p: DVec2| {
        view.others
            .iter()
            .any(|(d, closed)| *closed && d.len() >= 3 && winding_number(d, p) != 0)
    };
    let inside_part = |p: DVec2| part.iter().any(|d| winding_number(d, p) != 0);
    let samples = part.iter().map(|d| d.len()).sum::<usize>() as f64;
    let part_inside: Vec<DVec2> = part
        .iter()
        .flat_map(|d| d.iter().copied())
        .filter(|p| inside_others(*p))
        .collect();
    let weight = (1.0 - part_inside.len() as f64 / samples).max(0.05);
    let boundary: Vec<DVec2> = view
        .others
        .iter()
        .flat_map(|(d, _)| d.iter().copied())
        .filter(|p| inside_part(*p))
        .chain(part_inside)
        .collect();
    let n = boundary.len() as f64;
    let sum: DVec2 = boundary.iter().sum();
    if n > 0.0 {
        return Some((sum / n, weight));
    }
    // Apart: each of the part's samples with its nearest other sample;
    // the midpoints of the pairs at most 1.25 times the closest apart.
    let pairs: Vec<(f64, DVec2)> = part
        .iter()
        .flat_map(|d| d.iter())
        .filter_map(|a| {
            view.others
                .iter()
                .flat_map(|(d, _)| d.iter())
                .map(|b| (a.distance(*b), (*a + *b) / 2.0))
                .min_by(|x, y| x.0.total_cmp(&y.0))
        })
        .collect();
    let closest = pairs.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
    let near: Vec<DVec2> = pairs
        .iter()
        .filter(|p| p.0 <= 1.25 * closest + 1e-12)
        .map(|p| p.1)
        .collect();
    (!near.is_empty()).then(|| (near.iter().sum::<DVec2>() / near.len() as f64, 1.0))
}

/// Which angle of a part's turn a parameter drives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TurnChannel {
    /// The pitch offset.
    Pitch,
    /// The yaw offset.
    Yaw,
    /// The roll.
    Roll,
}

/// A parameter driving one angle of a part's turn, as Live2D's angle
/// parameters drive its deformers: the angle gains `scale` × the value,
/// in degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TurnBinding {
    /// Index of the parameter.
    pub parameter: usize,
    /// Index of the part.
    pub part: usize,
    /// The angle driven.
    pub channel: TurnChannel,
    /// Degrees per unit of the parameter.
    pub scale: f64,
}

/// `turns` with every binding's angle added at parameter `values` (a
/// missing or non-finite value adds nothing), written into `out`. A bound
/// part must be among `turns` (a zero turn holds its pivot).
pub fn bound_turns(
    turns: &[PartTurn],
    bindings: &[TurnBinding],
    values: &[f64],
    out: &mut Vec<PartTurn>,
) {
    out.clear();
    out.extend_from_slice(turns);
    for binding in bindings {
        let Some(&value) = values.get(binding.parameter).filter(|v| v.is_finite()) else {
            continue;
        };
        let Some(turn) = out.iter_mut().find(|t| t.part == binding.part) else {
            continue;
        };
        let angle = (binding.scale * value).to_radians();
        match binding.channel {
            TurnChannel::Pitch => turn.pitch += angle,
            TurnChannel::Yaw => turn.yaw += angle,
            TurnChannel::Roll => turn.roll += angle,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rng::Rng;

    fn parts(parents: &[Option<usize>]) -> PaintOrder {
        PaintOrder {
            part_parents: parents.to_vec(),
            ..PaintOrder::default()
        }
    }

    fn same(o: Orientation) -> Orientation {
        o
    }

    #[test]
    fn a_head_turned_30_degrees_at_the_front_is_posed_at_yaw_30_with_its_pivot_in_place() {
        let q = DVec3::new(0.1, -0.5, 0.2);
        let turn = PartTurn {
            part: 0,
            pitch: 0.0,
            yaw: 30f64.to_radians(),
            roll: 0.0,
            pivot: q,
        };
        let frames = part_frames(&parts(&[None, None]), Orientation::FRONT, &[turn], &same);
        let head = frames[0].unwrap();
        assert!((head.orientation.yaw - 30f64.to_radians()).abs() < 1e-12);
        assert_eq!(head.linear, DMat2::IDENTITY);
        // At yaw ψ the image's x axis is (cos ψ, 0, −sin ψ): posed at yaw
        // 30 the pivot's image is (0.1 cos 30 − 0.2 sin 30, −0.5); at the
        // front (0.1, −0.5). The offset moves one onto the other.
        let c = 30f64.to_radians().cos();
        let s = 30f64.to_radians().sin();
        let expected = DVec2::new(0.1 - (0.1 * c - 0.2 * s), 0.0);
        assert!((head.offset - expected).length() < 1e-12, "{}", head.offset);
        assert!(frames[1].is_none(), "the body stays in the model's frame");
    }

    #[test]
    fn nested_turns_compose_and_every_pivot_stays_on_its_parent() {
        // Part 0: head (pivot at the neck); part 1: jaw inside it; part 2: an ear inside the jaw.
        let tree = parts(&[None, Some(0), Some(1)]);
        let mut rng = Rng::new(3);
        let mut r = |a: f64| a * (2.0 * rng.unit() - 1.0);
        for _ in 0..1000 {
            let model = Orientation {
                pitch: r(1.2),
                yaw: r(3.1),
            };
            let turns: Vec<PartTurn> = (0..3)
                .map(|part| PartTurn {
                    part,
                    pitch: r(0.5),
                    yaw: r(1.0),
                    roll: r(0.6),
                    pivot: DVec3::new(r(1.0), r(1.0), r(1.0)),
                })
                .collect();
            // The model's range keeps pitch within ±60°.
            let clamp = |o: Orientation| Orientation {
                pitch: o.pitch.clamp(-1.05, 1.05),
                yaw: o.yaw,
            };
            let frames = part_frames(&tree, model, &turns, &clamp);
            let root = TurnFrame::root(model);
            for (p, turn) in turns.iter().enumerate() {
                let frame = frames[p].unwrap();
                let parent = if p == 0 { root } else { frames[p - 1].unwrap() };
                let q = turn.pivot;
                let here = frame.place(frame.orientation.basis().project(q));
                let there = parent.place(parent.orientation.basis().project(q));
                assert!(
                    (here - there).length() < 1e-9,
                    "part {p}: {here} vs {there}"
                );
                let wanted = Orientation {
                    pitch: parent.orientation.pitch + turn.pitch,
                    yaw: parent.orientation.yaw + turn.yaw,
                }
                .normalized();
                assert_eq!(frame.orientation, clamp(wanted));
            }
            // The rolls add up.
            let total: f64 = turns.iter().map(|t| t.roll).sum();
            assert!(
                (frames[2].unwrap().linear - rotation_matrix(total))
                    .abs_diff_eq(DMat2::ZERO, 1e-12)
            );
        }
    }

    #[test]
    fn a_bound_parameter_adds_its_scaled_value_to_the_parts_angle() {
        let turn = PartTurn {
            part: 3,
            pitch: 0.1,
            yaw: 0.2,
            roll: 0.0,
            pivot: DVec3::ZERO,
        };
        let bindings = [
            TurnBinding {
                parameter: 1,
                part: 3,
                channel: TurnChannel::Yaw,
                scale: 30.0,
            },
            TurnBinding {
                parameter: 0,
                part: 3,
                channel: TurnChannel::Roll,
                scale: -10.0,
            },
        ];
        let mut out = Vec::new();
        bound_turns(&[turn], &bindings, &[0.5, -1.0], &mut out);
        assert!((out[0].yaw - (0.2 - 30f64.to_radians())).abs() < 1e-12);
        assert!((out[0].roll - (-5f64).to_radians()).abs() < 1e-12);
        assert_eq!(out[0].pitch, 0.1);
        bound_turns(&[turn], &bindings, &[f64::NAN], &mut out);
        assert_eq!(out[0], turn, "NaN and missing values add nothing");
    }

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
