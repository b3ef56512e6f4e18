//! A part's pivot on screen: where it shows, and the screen plane mapped
//! back into model space, for dragging it.

use crate::math::part_turn::TurnFrame;
use crate::math::{DVec2, DVec3};

/// Where a part's pivot shows and how the image plane maps back into
/// model space there: a move `d` of the pivot's image (model units, y up)
/// is the model-space move `right·d.x + up·d.y`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PivotPlane {
    /// The pivot, model space.
    pub pivot: DVec3,
    /// Its image at the current orientation and turns (model units, y up).
    pub image: DVec2,
    /// The model-space move of a unit move right on screen.
    pub right: DVec3,
    /// The model-space move of a unit move up on screen.
    pub up: DVec3,
}

impl PivotPlane {
    /// The pivot `pivot` seen in `frame` (its parent's): the image, and
    /// the screen plane of the frame's orientation turned back by its
    /// rolls, so that the image follows the pointer exactly.
    pub fn in_frame(pivot: DVec3, frame: &TurnFrame) -> Self {
        let basis = frame.orientation.basis();
        // The image moves by linear·P·Δq; with P's rows orthonormal and
        // `linear` a rotation, Δq = Pᵀ·linearᵀ·d.
        let back = frame.linear.transpose();
        let (x, y) = (back.col(0), back.col(1));
        Self {
            pivot,
            image: frame.place(basis.project(pivot)),
            right: basis.right * x.x + basis.up * x.y,
            up: basis.right * y.x + basis.up * y.y,
        }
    }

    /// The model-space move of an image move `d`.
    pub fn unproject(&self, d: DVec2) -> DVec3 {
        self.right * d.x + self.up * d.y
    }
}
