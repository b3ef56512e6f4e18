//! The tool in use, fed through the editor's state: the input goes to the tool
//! chosen by [`Tool`] with one [`ToolContext`] (the edited view, the selection,
//! the document); a finished pen drawing becomes a shape, or a shading
//! constraint inside the selected shape. With the parameters at a variant
//! target (a key value, or a combination of key values: see
//! [`crate::editor::parameters::target`]) the move tool edits the variant
//! drawings there and the pen draws a shape revealed there (hidden at
//! rest, see [`crate::scene::reveal`]); between keys both refuse. The turn tool takes its pointer
//! events through [`EditorState::feed_turn`] instead (in any view); a shape
//! selected here selects its part too ([`EditorState::follow_selection`]).

use crate::editor::parameters::target::{EditTarget, at_text};
use crate::editor::parameters::variants::add_revealed_shape;
use crate::editor::shapes::commands::{add_constraint, add_shape};
use crate::editor::shapes::select::PickShape;
use crate::editor::state::{EditorState, Tool};
use crate::editor::tool_input::{EditingTool, PointerEvent, ToolContext, ToolKey, ToolOutcome};
use crate::scene::format::ConstraintKind;

/// One input for the tool in use.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ToolInput {
    /// A pointer event in the edited view's model units.
    Pointer(PointerEvent),
    /// A key.
    Key(ToolKey),
}

impl EditorState {
    /// Feeds the tool in use one input in the edited key view (nothing
    /// happens when no view is edited); `shapes` are the view's drawings
    /// for picking, `reach` the grab distance in model units.
    pub fn feed(&mut self, input: ToolInput, shapes: &[PickShape], reach: f64) {
        if self.tool == Tool::TurnPart {
            // Fed by `feed_turn`, in any view; Escape comes here.
            if input == ToolInput::Key(ToolKey::Cancel) {
                self.cancel_turn();
            }
            return;
        }
        let Some(view) = self.editing_view.clone() else {
            return;
        };
        // The move tool and the pen edit the drawings at the parameters'
        // values: the rest ones, or the variants at a key value or a
        // combination of key values.
        let target = self.edit_target();
        let starting = match self.tool {
            Tool::Move => !self.mover.busy(),
            Tool::Pen => !self.pen.busy(),
            _ => false,
        };
        if let (EditTarget::Refused(why), ToolInput::Pointer(PointerEvent::Down { .. })) =
            (&target, input)
            && starting
        {
            self.message = why.clone();
            return;
        }
        self.mover.variant = target.at().cloned();
        let EditorState {
            document,
            selection,
            select,
            mover,
            pen,
            tool,
            ..
        } = self;
        let active: &mut dyn EditingTool = match tool {
            Tool::Select => select,
            Tool::Move => mover,
            Tool::Pen | Tool::Constraint(_) => pen,
            Tool::TurnPart => return,
        };
        let mut cx = ToolContext {
            document,
            view: &view,
            selection,
            shapes,
            reach,
        };
        let outcome = match input {
            ToolInput::Pointer(event) => active.pointer(event, &mut cx),
            ToolInput::Key(key) => active.key(key, &mut cx),
        };
        match outcome {
            ToolOutcome::Finished(path) => self.place_drawing(&view, &path, &target),
            ToolOutcome::Cancelled if input == ToolInput::Key(ToolKey::Cancel) => {
                self.message = "cancelled".into();
            }
            _ => {}
        }
        self.follow_selection();
    }

    /// Turns a finished pen drawing in `view` into a shape (selected) —
    /// at a variant target one revealed there, none between keys — or,
    /// with the constraint tool, into a constraint of the selected shape.
    fn place_drawing(
        &mut self,
        view: &str,
        path: &crate::math::contour_path::ContourPath,
        target: &EditTarget,
    ) {
        match self.tool {
            Tool::Constraint(kind) => {
                let Some(shape) = self.selection.iter().next().cloned() else {
                    self.message = "select the shape the constraint goes in first".into();
                    return;
                };
                // Closed curves bump or dent, open ones ridge or valley.
                let kind = match (kind, path.closed) {
                    (ConstraintKind::Ridge | ConstraintKind::Valley, true) => ConstraintKind::Bump,
                    (ConstraintKind::Bump | ConstraintKind::Dent, false) => ConstraintKind::Ridge,
                    (k, _) => k,
                };
                self.edit(&format!("{kind:?} added to {shape}"), |scene| {
                    add_constraint(scene, &shape, view, kind, path)
                });
            }
            _ => {
                if let EditTarget::Refused(why) = target {
                    self.message = why.clone();
                    return;
                }
                let at = target.at();
                let material = self.material.clone();
                let mut name = String::new();
                let what = match at {
                    Some(at) => format!("shape drawn, revealed at {}", at_text(at)),
                    None => "shape drawn".into(),
                };
                self.edit(&what, |scene| {
                    name = match at {
                        Some(at) => add_revealed_shape(scene, view, at, path, material.as_deref())?,
                        None => add_shape(scene, view, path, material.as_deref())?,
                    };
                    Ok(())
                });
                if !name.is_empty() {
                    self.selection = [name].into();
                }
            }
        }
    }
}
