//! What the menus and the keyboard can ask of the editor, as one list: the
//! shortcut table ([`crate::editor::ui::shortcuts`]) binds keys to these
//! actions and gives the menus their shortcut labels, and [`perform`] runs
//! them, so a menu item and its shortcut cannot drift apart.

use crate::editor::shapes::commands::delete_shapes;
use crate::editor::state::{Dialog, EditorState, Then, Tool};
use crate::editor::tool_input::ToolKey;
use crate::editor::tools::ToolInput;
use crate::scene::format::ConstraintKind;

/// An action of the menus or the keyboard.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Start an empty scene (asking first when changes would be lost).
    New,
    /// Ask for a scene to open.
    Open,
    /// Save (asking for a file when there is none).
    Save,
    /// Ask where to save.
    SaveAs,
    /// Close the editor (asking first when changes would be lost).
    Quit,
    /// Undo the last step.
    Undo,
    /// Redo the last undone step.
    Redo,
    /// Delete the selected shapes.
    Delete,
    /// Use a tool.
    UseTool(Tool),
    /// Finish what the tool is doing (the pen's open curve).
    Confirm,
    /// Abort the tool's gesture (a drag goes back, the pen drops its curve).
    Cancel,
    /// Fit the camera to the model again.
    Fit,
    /// Play or pause the timeline.
    PlayPause,
    /// Step the timeline one frame forward.
    NextFrame,
    /// Step the timeline one frame back.
    PreviousFrame,
    /// Key the orientation (and the light, when chosen) at the current time.
    AddKeyframe,
}

impl Action {
    /// The tool the C key picks: a constraint, ridge first.
    pub const CONSTRAINT_TOOL: Action = Action::UseTool(Tool::Constraint(ConstraintKind::Ridge));

    /// Whether the timeline panel runs it (it needs the playback and the time).
    pub fn is_timeline(self) -> bool {
        matches!(
            self,
            Action::PlayPause | Action::NextFrame | Action::PreviousFrame | Action::AddKeyframe
        )
    }
}

/// The path a Save as dialog starts from: the document's, or an untitled one.
pub fn default_save_path(state: &EditorState) -> String {
    state
        .document
        .path()
        .map_or("untitled.scene.ron".into(), |p| p.display().to_string())
}

/// Runs `action` on the editor (the timeline's actions are the timeline
/// panel's: here they do nothing).
pub fn perform(state: &mut EditorState, action: Action) {
    match action {
        Action::New => state.after_asking(Then::New),
        Action::Open => state.dialog = Some(Dialog::Open(String::new())),
        Action::Save => state.save(),
        Action::SaveAs => state.dialog = Some(Dialog::SaveAs(default_save_path(state))),
        Action::Quit => state.after_asking(Then::Quit),
        Action::Undo => {
            if state.document.undo() {
                state.message = "undo".into();
            }
        }
        Action::Redo => {
            if state.document.redo() {
                state.message = "redo".into();
            }
        }
        Action::Delete => delete_selection(state),
        Action::UseTool(tool) => state.tool = tool,
        Action::Confirm => state.feed(ToolInput::Key(ToolKey::Confirm), &[], 0.0),
        Action::Cancel => state.feed(ToolInput::Key(ToolKey::Cancel), &[], 0.0),
        Action::Fit => state.refit = true,
        Action::PlayPause | Action::NextFrame | Action::PreviousFrame | Action::AddKeyframe => {}
    }
}

/// Deletes the selected shapes as one step.
fn delete_selection(state: &mut EditorState) {
    let names: Vec<String> = state.selection.iter().cloned().collect();
    if names.is_empty() {
        return;
    }
    state.edit(&format!("deleted {}", names.join(", ")), |scene| {
        delete_shapes(scene, &names)
    });
    state.selection.clear();
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::editor::document::Document;
    use crate::editor::document::empty_scene;
    use crate::editor::tool_input::PointerEvent;
    use crate::editor::tools::ToolInput;
    use crate::math::DVec2;

    fn editor() -> EditorState {
        let mut state = EditorState::new(Document::new(empty_scene(), None));
        state.editing_view = Some("front".into());
        state
    }

    fn click(state: &mut EditorState, x: f64, y: f64) {
        let at = DVec2::new(x, y);
        state.feed(
            ToolInput::Pointer(PointerEvent::Down { at, shift: false }),
            &[],
            0.1,
        );
        state.feed(ToolInput::Pointer(PointerEvent::Up { at }), &[], 0.1);
    }

    #[test]
    fn the_pen_draws_a_shape_that_delete_and_undo_take_away_and_bring_back() {
        let mut state = editor();
        perform(&mut state, Action::UseTool(Tool::Pen));
        for (x, y) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 0.0)] {
            click(&mut state, x, y);
        }
        assert_eq!(state.document.scene().shapes.len(), 1, "{}", state.message);
        assert_eq!(state.selection.len(), 1, "the new shape is selected");
        perform(&mut state, Action::Delete);
        assert!(state.document.scene().shapes.is_empty() && state.selection.is_empty());
        perform(&mut state, Action::Undo);
        assert_eq!(state.document.scene().shapes.len(), 1);
        assert_eq!(state.message, "undo");
        perform(&mut state, Action::Redo);
        assert!(state.document.scene().shapes.is_empty());
    }

    #[test]
    fn escape_drops_the_pens_curve_and_enter_finishes_an_open_one() {
        let mut state = editor();
        perform(&mut state, Action::UseTool(Tool::Pen));
        click(&mut state, 0.0, 0.0);
        click(&mut state, 1.0, 0.0);
        perform(&mut state, Action::Cancel);
        assert!(state.pen.nodes().is_empty());
        assert!(state.document.scene().shapes.is_empty());
        assert_eq!(state.message, "cancelled");
        click(&mut state, 0.0, 0.0);
        click(&mut state, 1.0, 0.5);
        click(&mut state, 2.0, 0.0);
        perform(&mut state, Action::Confirm);
        let shapes = &state.document.scene().shapes;
        assert_eq!(shapes.len(), 1, "{}", state.message);
        let drawing = shapes[0].contours.get("front").unwrap();
        assert!(!drawing.trim_end().ends_with(['Z', 'z']), "open: {drawing}");
    }

    #[test]
    fn save_as_and_new_ask_first() {
        let mut state = editor();
        perform(&mut state, Action::SaveAs);
        assert_eq!(
            state.dialog,
            Some(Dialog::SaveAs("untitled.scene.ron".into()))
        );
        perform(&mut state, Action::UseTool(Tool::Pen));
        for (x, y) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 0.0)] {
            click(&mut state, x, y);
        }
        perform(&mut state, Action::New);
        assert_eq!(
            state.dialog,
            Some(Dialog::Discard(Then::New)),
            "unsaved changes"
        );
        perform(&mut state, Action::CONSTRAINT_TOOL);
        assert!(matches!(state.tool, Tool::Constraint(_)));
        assert!(Action::AddKeyframe.is_timeline() && !Action::Undo.is_timeline());
    }
}
