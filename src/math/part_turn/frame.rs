//! Turn frames: where a turned part's shapes are posed and how their
//! picture is placed so that its pivot stays on its parent (the formula is
//! in [`super`]'s docs).

use super::PartTurn;
use crate::math::orientation::{Orientation, rotation_matrix};
use crate::math::paint_order::PaintOrder;
use crate::math::{DMat2, DVec2};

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
    let mut solver = FrameSolver {
        parts,
        turns,
        root: TurnFrame::root(orientation),
        clamp,
        frames: vec![None; count],
        done: vec![false; count],
    };
    for p in 0..count {
        solver.resolve(p, 0);
    }
    solver.frames
}

/// The part frames found so far, and what finds the others.
struct FrameSolver<'a> {
    /// The parts' tree.
    parts: &'a PaintOrder,
    /// The turns, in any order.
    turns: &'a [PartTurn],
    /// The model's frame.
    root: TurnFrame,
    /// Moves an orientation into the model's range.
    clamp: &'a dyn Fn(Orientation) -> Orientation,
    /// Per part, its frame once found.
    frames: Vec<Option<TurnFrame>>,
    /// Per part, whether its frame is found.
    done: Vec<bool>,
}

impl FrameSolver<'_> {
    /// Finds part `p`'s frame, its parents' first (a part's frame needs
    /// its parent's); `depth` stops a cycle in the tree.
    fn resolve(&mut self, p: usize, depth: usize) {
        if self.done[p] || depth > self.parts.part_parents.len() {
            return;
        }
        let parent = self.parts.part_parents[p];
        if let Some(q) = parent {
            self.resolve(q, depth + 1);
        }
        let outer = parent.and_then(|q| self.frames[q]);
        self.frames[p] = match self.turns.iter().rev().find(|t| t.part == p) {
            Some(turn) => Some(outer.unwrap_or(self.root).turned(turn, self.clamp)),
            None => outer,
        };
        self.done[p] = true;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::DVec3;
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
        let turn = PartTurn::new(0, [0.0, 30f64.to_radians(), 0.0], q);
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
                .map(|part| {
                    let angles = [r(0.5), r(1.0), r(0.6)];
                    PartTurn::new(part, angles, DVec3::new(r(1.0), r(1.0), r(1.0)))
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
}
