//! The Shapes panel's edits at the edit target (see
//! [`crate::editor::parameters::target`]): shown or hidden, raised or
//! lowered in the paint order — at rest the rest drawings and the view's
//! `order`, at a variant target the variants and the view's variant order
//! there, between keys refused. Each is one undo step.

use crate::editor::parameters::combination::{hidden_at_rest, shown_at};
use crate::editor::parameters::target::{EditTarget, at_text};
use crate::editor::parameters::variants::set_target_hidden;
use crate::editor::shapes::order::restack_in_view;
use crate::editor::shapes::variant_order::restack_in_variant;
use crate::editor::state::EditorState;

impl EditorState {
    /// Whether `shape` is shown in `view` at the edit target (between
    /// keys: at rest).
    pub fn shown_at_target(&self, view: &str, shape: &str) -> bool {
        let Some(s) = self
            .document
            .scene()
            .shapes
            .iter()
            .find(|s| s.name == shape)
        else {
            return false;
        };
        match self.edit_target() {
            EditTarget::Variant(at) => shown_at(s, view, &at),
            _ => !hidden_at_rest(s, view),
        }
    }

    /// Hides (or shows) `shapes` in `view` at the edit target, as one step.
    pub fn hide_at_target(&mut self, view: &str, shapes: &[String], hidden: bool) -> bool {
        let target = self.edit_target();
        let verb = if hidden { "hidden" } else { "shown" };
        let (at, what) = match &target {
            EditTarget::Rest => (None, format!("{} {verb} in {view}", shapes.join(", "))),
            EditTarget::Variant(at) => (
                Some(at),
                format!("{} {verb} in {view} @ {}", shapes.join(", "), at_text(at)),
            ),
            EditTarget::Refused(why) => {
                self.message = why.clone();
                return false;
            }
        };
        self.edit(&what, |scene| {
            set_target_hidden(scene, shapes, view, at, hidden)
        })
    }

    /// Raises (`step > 0`) or lowers `shape` in `view`'s paint order at the
    /// edit target, as one step.
    pub fn restack_at_target(&mut self, view: &str, shape: &str, step: i32) -> bool {
        let verb = if step > 0 { "raised" } else { "lowered" };
        match self.edit_target() {
            EditTarget::Rest => self.edit(&format!("{verb} {shape} in {view}"), |scene| {
                restack_in_view(scene, view, shape, step)
            }),
            EditTarget::Variant(at) => {
                let what = format!("{verb} {shape} in {view} @ {}", at_text(&at));
                self.edit(&what, |scene| {
                    restack_in_variant(scene, view, &at, shape, step)
                })
            }
            EditTarget::Refused(why) => {
                self.message = why;
                false
            }
        }
    }
}
