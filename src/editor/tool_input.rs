//! What the editing tools are fed and the shape they share: pointer events
//! in the edited view's model coordinates (y up) and a few keys — from the
//! viewport, or from a test, so the tools run without a window — and the
//! [`EditingTool`] trait with its [`ToolContext`].

use crate::editor::document::Document;
use crate::math::DVec2;
use crate::math::contour_path::ContourPath;
use std::collections::BTreeSet;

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

/// A shape as the selection sees it: its name and its drawing as a polyline.
#[derive(Clone, Debug)]
pub struct PickShape {
    /// The shape's name.
    pub name: String,
    /// Its drawing in the edited view, sampled.
    pub points: Vec<DVec2>,
    /// Closed (pickable inside) or an open curve.
    pub closed: bool,
}

/// What a tool works on while it is fed: the document, the edited view,
/// the selection, the view's drawings for picking and the grab distance.
pub struct ToolContext<'a> {
    /// The open document (edits go through it, a drag as one gesture).
    pub document: &'a mut Document,
    /// The edited key view.
    pub view: &'a str,
    /// The selected shapes, by name.
    pub selection: &'a mut BTreeSet<String>,
    /// The view's drawings, back to front (see
    /// [`crate::editor::shapes::select::pick_shapes`]).
    pub shapes: &'a [PickShape],
    /// How near the pointer must be to grab a point, in model units.
    pub reach: f64,
}

/// What a tool made of an input.
#[derive(Clone, Debug, PartialEq)]
pub enum ToolOutcome {
    /// Still working (or nothing to do).
    Working,
    /// A drawing was finished, closed or open (the pen's contour).
    Finished(ContourPath),
    /// What was under way was dropped.
    Cancelled,
}

/// An editing tool: a state machine fed pointer events and keys. Escape
/// ([`ToolKey::Cancel`]) aborts the gesture under way and leaves the
/// document as it was before it.
pub trait EditingTool {
    /// Feeds one pointer event.
    fn pointer(&mut self, event: PointerEvent, cx: &mut ToolContext) -> ToolOutcome;

    /// Drops the gesture under way, restoring the document.
    fn abort(&mut self, cx: &mut ToolContext);

    /// Whether a gesture is under way.
    fn busy(&self) -> bool;

    /// Feeds a key: Escape aborts; the other keys mean nothing unless the
    /// tool says otherwise.
    fn key(&mut self, key: ToolKey, cx: &mut ToolContext) -> ToolOutcome {
        if key == ToolKey::Cancel && self.busy() {
            self.abort(cx);
            ToolOutcome::Cancelled
        } else {
            ToolOutcome::Working
        }
    }
}

/// Runs `f` with a context on an empty scene's front view (for tools that
/// do not edit the document, in tests).
#[cfg(test)]
pub(crate) fn with_empty_context<R>(reach: f64, f: impl FnOnce(&mut ToolContext) -> R) -> R {
    let mut document = Document::new(crate::editor::document::empty_scene(), None);
    let mut selection = BTreeSet::new();
    f(&mut ToolContext {
        document: &mut document,
        view: "front",
        selection: &mut selection,
        shapes: &[],
        reach,
    })
}
