//! The menu bar: File (new, open, recent, save, save as, quit) and Edit
//! (undo, redo, delete), each item an [`Action`] with its shortcut from the
//! shortcut table.

use crate::editor::actions::{Action, perform};
use crate::editor::state::{EditorState, Then};
use crate::editor::ui::shortcuts::shortcut;
use bevy_egui::egui;

/// One menu item running `action`, enabled or not, its shortcut on hover.
fn item(ui: &mut egui::Ui, state: &mut EditorState, label: &str, action: Action, enabled: bool) {
    let button = ui.add_enabled(enabled, egui::Button::new(label));
    if button.on_hover_text(shortcut(action)).clicked() {
        perform(state, action);
    }
}

/// The menu bar.
pub fn menu_bar(ui: &mut egui::Ui, state: &mut EditorState) {
    egui::MenuBar::new().ui(ui, |ui| {
        ui.menu_button("File", |ui| {
            item(ui, state, "New", Action::New, true);
            item(ui, state, "Open…", Action::Open, true);
            ui.menu_button("Open recent", |ui| {
                for path in state.recent.clone() {
                    if ui.button(path.display().to_string()).clicked() {
                        state.after_asking(Then::Open(path));
                    }
                }
            });
            item(ui, state, "Save", Action::Save, true);
            item(ui, state, "Save as…", Action::SaveAs, true);
            ui.separator();
            item(ui, state, "Quit", Action::Quit, true);
        });
        ui.menu_button("Edit", |ui| {
            let (undo, redo) = state.document.history_depth();
            item(ui, state, "Undo", Action::Undo, undo > 0);
            item(ui, state, "Redo", Action::Redo, redo > 0);
            item(ui, state, "Delete selected shapes", Action::Delete, true);
        });
    });
}
