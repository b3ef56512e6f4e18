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
//!
//! This file holds the turn itself ([`PartTurn`], one type from the scene
//! to the pose) and replacing one in a list; [`frame`] the frames,
//! [`pivot`] the default pivot, [`binding`] the parameters that drive the
//! angles.

use super::DVec3;

pub mod binding;
pub mod contact;
pub mod frame;
pub mod pivot;

pub use binding::{TurnBinding, TurnChannel, bound_turns};
pub use frame::{TurnFrame, part_frames};
pub use pivot::{PivotView, default_pivot};

/// One part's turn relative to its parent, angles in radians. `Pivot` is
/// where the part meets its parent, model space: a [`DVec3`] once known,
/// an `Option` as the scene gives it ([`SceneTurn`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PartTurn<Pivot = DVec3> {
    /// Index of the part (in [`super::paint_order::PaintOrder::part_parents`]).
    pub part: usize,
    /// Pitch offset, radians.
    pub pitch: f64,
    /// Yaw offset, radians.
    pub yaw: f64,
    /// Roll offset, radians, counter-clockwise on screen about the pivot.
    pub roll: f64,
    /// Where the part meets its parent, model space.
    pub pivot: Pivot,
}

/// A turn as the scene gives it: its pivot, if given (`None`: the part's
/// default, [`default_pivot`], found when the model is built).
pub type SceneTurn = PartTurn<Option<DVec3>>;

impl<Pivot> PartTurn<Pivot> {
    /// `part` turned by (pitch, yaw, roll) `angles`, radians, about `pivot`.
    pub fn new(part: usize, angles: [f64; 3], pivot: Pivot) -> Self {
        let [pitch, yaw, roll] = angles;
        Self {
            part,
            pitch,
            yaw,
            roll,
            pivot,
        }
    }

    /// Its (pitch, yaw, roll), radians.
    pub fn angles(&self) -> [f64; 3] {
        [self.pitch, self.yaw, self.roll]
    }

    /// Sets its (pitch, yaw, roll), radians.
    pub fn set_angles(&mut self, [pitch, yaw, roll]: [f64; 3]) {
        (self.pitch, self.yaw, self.roll) = (pitch, yaw, roll);
    }

    /// The same turn about `pivot`.
    pub fn with_pivot<Other>(self, pivot: Other) -> PartTurn<Other> {
        PartTurn {
            part: self.part,
            pitch: self.pitch,
            yaw: self.yaw,
            roll: self.roll,
            pivot,
        }
    }
}

impl SceneTurn {
    /// `part` turned by nothing about its default pivot.
    pub fn unturned(part: usize) -> Self {
        Self::new(part, [0.0; 3], None)
    }
}

/// An entry of a list of turns, one per part (the model's [`SceneTurn`]s,
/// the scene file's turns): what [`turn_keeping_pivot`] reads and writes.
pub trait TurnEntry {
    /// How the entry names its part: an index, a group path.
    type Part: PartialEq + ?Sized;
    /// The part it turns.
    fn part(&self) -> &Self::Part;
    /// `part` turned by nothing about its default pivot.
    fn unturned(part: &Self::Part) -> Self;
    /// Sets its (pitch, yaw, roll), in the entry's own unit.
    fn set_angles(&mut self, angles: [f64; 3]);
}

impl TurnEntry for SceneTurn {
    type Part = usize;

    fn part(&self) -> &usize {
        &self.part
    }

    fn unturned(part: &usize) -> Self {
        SceneTurn::unturned(*part)
    }

    fn set_angles(&mut self, angles: [f64; 3]) {
        PartTurn::set_angles(self, angles);
    }
}

/// Turns `part` by (pitch, yaw, roll) `angles` in `turns`, keeping the rest
/// of its first entry (its pivot) or, without one, from an unturned entry:
/// every entry of `part` is taken out and the new one goes last.
pub fn turn_keeping_pivot<T: TurnEntry>(turns: &mut Vec<T>, part: &T::Part, angles: [f64; 3]) {
    let first = turns.iter().position(|t| t.part() == part);
    let mut turn = first.map_or_else(|| T::unturned(part), |i| turns.remove(i));
    turns.retain(|t| t.part() != part);
    turn.set_angles(angles);
    turns.push(turn);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn turning_a_part_keeps_its_pivot_and_moves_it_last() {
        let pivot = Some(DVec3::new(1.0, 2.0, 3.0));
        let mut turns = vec![
            SceneTurn::new(2, [0.1, 0.2, 0.3], pivot),
            SceneTurn::unturned(5),
            SceneTurn::new(2, [0.4, 0.5, 0.6], None),
        ];
        turn_keeping_pivot(&mut turns, &2, [1.0, 2.0, 3.0]);
        assert_eq!(
            turns,
            vec![
                SceneTurn::unturned(5),
                SceneTurn::new(2, [1.0, 2.0, 3.0], pivot)
            ]
        );
        turn_keeping_pivot(&mut turns, &7, [0.0, 1.0, 0.0]);
        assert_eq!(turns[2], SceneTurn::new(7, [0.0, 1.0, 0.0], None));
    }
}
