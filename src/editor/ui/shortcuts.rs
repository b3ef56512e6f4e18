//! The shortcut table: every keyboard shortcut of the editor in one list, bound
//! to an [`Action`]. The menus and tooltips take their labels from it
//! ([`shortcut`]); the plain keys are read from egui ([`pressed_actions`]), the
//! Ctrl (Cmd) ones from Bevy's key state ([`command_shortcuts`]).

use crate::editor::actions::{Action, perform};
use crate::editor::state::{EditorState, Tool};
use bevy::prelude::*;
use bevy_egui::egui;
use egui::Key;

/// How a binding is pressed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Chord {
    /// A key alone, read from egui (so a text field keeps its letters).
    Plain(Key),
    /// Ctrl (or Cmd) with a key, and Shift when `shift`; read from Bevy.
    Command {
        /// The key.
        key: KeyCode,
        /// Shift held too.
        shift: bool,
        /// The key's name in labels.
        name: &'static str,
    },
}

impl Chord {
    /// The chord as menus show it: `V`, `Ctrl+Shift+S`.
    pub fn label(self) -> String {
        match self {
            Chord::Plain(key) => key.symbol_or_name().to_string(),
            Chord::Command { shift, name, .. } => {
                format!("Ctrl+{}{name}", if shift { "Shift+" } else { "" })
            }
        }
    }
}

const fn command(key: KeyCode, name: &'static str, shift: bool) -> Chord {
    Chord::Command { key, shift, name }
}

/// Every binding, the first of an action's being the one its label shows.
pub const BINDINGS: [(Chord, Action); 20] = [
    (command(KeyCode::KeyN, "N", false), Action::New),
    (command(KeyCode::KeyO, "O", false), Action::Open),
    (command(KeyCode::KeyS, "S", false), Action::Save),
    (command(KeyCode::KeyS, "S", true), Action::SaveAs),
    (command(KeyCode::KeyZ, "Z", false), Action::Undo),
    (command(KeyCode::KeyZ, "Z", true), Action::Redo),
    (Chord::Plain(Key::Delete), Action::Delete),
    (Chord::Plain(Key::Backspace), Action::Delete),
    (Chord::Plain(Key::V), Action::UseTool(Tool::Select)),
    (Chord::Plain(Key::M), Action::UseTool(Tool::Move)),
    (Chord::Plain(Key::P), Action::UseTool(Tool::Pen)),
    (Chord::Plain(Key::C), Action::CONSTRAINT_TOOL),
    (Chord::Plain(Key::T), Action::UseTool(Tool::TurnPart)),
    (Chord::Plain(Key::Enter), Action::Confirm),
    (Chord::Plain(Key::Escape), Action::Cancel),
    (Chord::Plain(Key::F), Action::Fit),
    (Chord::Plain(Key::Space), Action::PlayPause),
    (Chord::Plain(Key::ArrowRight), Action::NextFrame),
    (Chord::Plain(Key::ArrowLeft), Action::PreviousFrame),
    (Chord::Plain(Key::K), Action::AddKeyframe),
];

/// The label of `action`'s shortcut (empty when it has none).
pub fn shortcut(action: Action) -> String {
    BINDINGS
        .iter()
        .find(|(_, a)| *a == action)
        .map_or_else(String::new, |(chord, _)| chord.label())
}

/// The actions whose plain keys were pressed this frame, in table order;
/// none while a text field has the keyboard.
pub fn pressed_actions(ctx: &egui::Context) -> Vec<Action> {
    if ctx.text_edit_focused() {
        return Vec::new();
    }
    let mut actions = Vec::new();
    for (chord, action) in BINDINGS {
        if let Chord::Plain(key) = chord
            && ctx.input(|i| i.key_pressed(key) && !i.modifiers.command)
            && !actions.contains(&action)
        {
            actions.push(action);
        }
    }
    actions
}

/// Runs the Ctrl (Cmd) shortcuts, from Bevy's key state: bevy_egui gives a
/// key the modifiers held at the end of its frame, so a quick Ctrl+S within
/// one slow frame would lose its Ctrl. Ctrl counts when it was down at any
/// time in the frame. Not while a text field has the keyboard (egui undoes
/// text): the app runs this only then.
pub fn command_shortcuts(keys: Res<ButtonInput<KeyCode>>, mut state: ResMut<EditorState>) {
    let held = |pair: [KeyCode; 2]| {
        pair.iter()
            .any(|&k| keys.pressed(k) || keys.just_pressed(k) || keys.just_released(k))
    };
    let command = held([KeyCode::ControlLeft, KeyCode::ControlRight])
        || held([KeyCode::SuperLeft, KeyCode::SuperRight]);
    if !command {
        return;
    }
    let shift_held = held([KeyCode::ShiftLeft, KeyCode::ShiftRight]);
    for (chord, action) in BINDINGS {
        if let Chord::Command { key, shift, .. } = chord
            && shift == shift_held
            && keys.just_pressed(key)
        {
            perform(&mut state, action);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_chord_is_bound_once_and_labels_come_from_the_table() {
        for (i, (chord, _)) in BINDINGS.iter().enumerate() {
            assert!(
                !BINDINGS[..i].iter().any(|(c, _)| c == chord),
                "{} is bound twice",
                chord.label()
            );
        }
        assert_eq!(shortcut(Action::SaveAs), "Ctrl+Shift+S");
        assert_eq!(shortcut(Action::Redo), "Ctrl+Shift+Z");
        assert_eq!(shortcut(Action::UseTool(Tool::Pen)), "P");
        assert_eq!(
            shortcut(Action::Delete),
            "Delete",
            "the first binding names it"
        );
        assert_eq!(shortcut(Action::Quit), "", "Quit has no shortcut");
    }
}
