//! What the editing tools are fed: pointer events in the edited view's
//! model coordinates (y up) and a few keys — from the viewport, or from a
//! test, so the tools run without a window.

use crate::math::DVec2;

/// A pointer event, in model units of the edited key view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PointerEvent {
    /// The primary button went down; `shift` adds to a selection.
    Down {
        /// Where.
        at: DVec2,
        /// Shift held.
        shift: bool,
    },
    /// The pointer moved (button down or not).
    Move {
        /// Where.
        at: DVec2,
    },
    /// The primary button went up.
    Up {
        /// Where.
        at: DVec2,
    },
}

/// Keys the tools understand.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ToolKey {
    /// Enter: finish.
    Confirm,
    /// Escape: drop what is under way.
    Cancel,
    /// Delete / Backspace: delete the selection.
    Delete,
}
