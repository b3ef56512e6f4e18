//! The dialogs: open, save as and save a preset (a path to type; Enter is
//! OK, Escape cancels), unsaved changes (save, discard, cancel), and the
//! recovery of an autosaved copy.

use crate::editor::files::{remove_autosave, write_preset};
use crate::editor::state::{Dialog, EditorState, Then};
use crate::scene::SceneDef;
use bevy_egui::egui;
use egui::Key;

/// Which text dialog is open.
#[derive(Clone, Copy, PartialEq)]
enum PathDialog {
    Open,
    SaveAs,
    SavePreset,
}

/// The open dialog, if any: a path to type (open, save as, save a
/// preset), unsaved changes, or an autosaved copy to recover.
pub fn dialogs(ctx: &egui::Context, state: &mut EditorState) {
    let Some(dialog) = state.dialog.clone() else {
        return;
    };
    egui::Modal::new(egui::Id::new("dialog")).show(ctx, |ui| match dialog {
        Dialog::Open(p) => path_dialog(ui, state, PathDialog::Open, p),
        Dialog::SaveAs(p) => path_dialog(ui, state, PathDialog::SaveAs, p),
        Dialog::SavePreset(p) => path_dialog(ui, state, PathDialog::SavePreset, p),
        Dialog::Discard(then) => discard_dialog(ui, state, &then),
        Dialog::Recover(copy) => recover_dialog(ui, state, &copy),
    });
}

/// Unsaved changes would be lost by `then`: save first, discard them, or
/// cancel.
fn discard_dialog(ui: &mut egui::Ui, state: &mut EditorState, then: &Then) {
    ui.heading("Unsaved changes");
    ui.label("The scene has changes that are not saved.");
    ui.horizontal(|ui| {
        if ui.button("Save").clicked() {
            state.dialog = None;
            state.save();
            if !state.document.is_modified() {
                state.run(then.clone());
            }
        }
        if ui.button("Discard").clicked() {
            state.dialog = None;
            state.run(then.clone());
        }
        if ui.button("Cancel").clicked() {
            state.dialog = None;
        }
    });
}

/// An autosaved copy newer than the file: recover it (one undo step) or
/// discard it.
fn recover_dialog(ui: &mut egui::Ui, state: &mut EditorState, copy: &SceneDef) {
    ui.heading("Recover unsaved work?");
    ui.label(
        "An autosaved copy of this scene is newer than the file (Relief was not closed normally).",
    );
    ui.horizontal(|ui| {
        if ui.button("Recover").clicked() {
            state.dialog = None;
            let scene = copy.clone();
            state.edit("recovered the autosaved copy", |s| {
                *s = scene;
                Ok(())
            });
        }
        if ui.button("Discard the copy").clicked() {
            state.dialog = None;
            remove_autosave(state.document.path());
        }
    });
}

/// A path to type, `path` so far: Enter or OK opens, saves or writes the
/// preset there; Escape or Cancel closes the dialog.
fn path_dialog(ui: &mut egui::Ui, state: &mut EditorState, kind: PathDialog, mut path: String) {
    ui.heading(match kind {
        PathDialog::Open => "Open a scene",
        PathDialog::SaveAs => "Save the scene as",
        PathDialog::SavePreset => "Save the material as a preset",
    });
    let field = ui.add(egui::TextEdit::singleline(&mut path).desired_width(420.0));
    // The field keeps the keyboard while the dialog is open.
    if !field.has_focus() && !field.lost_focus() {
        field.request_focus();
    }
    // Enter in the field ends its editing: that is the OK.
    let enter = field.lost_focus() && ui.input(|i| i.key_pressed(Key::Enter));
    let escape = ui.input(|i| i.key_pressed(Key::Escape));
    let (ok, cancel) = ui
        .horizontal(|ui| {
            (
                ui.button("OK").clicked() || enter,
                ui.button("Cancel").clicked() || escape,
            )
        })
        .inner;
    state.dialog = Some(match kind {
        PathDialog::Open => Dialog::Open(path.clone()),
        PathDialog::SaveAs => Dialog::SaveAs(path.clone()),
        PathDialog::SavePreset => Dialog::SavePreset(path.clone()),
    });
    if cancel {
        state.dialog = None;
    } else if ok && !path.trim().is_empty() {
        state.dialog = None;
        let target = std::path::PathBuf::from(path.trim());
        match kind {
            PathDialog::Open => state.after_asking(Then::Open(target)),
            PathDialog::SaveAs => state.save_to(target),
            PathDialog::SavePreset => save_preset(state, &target),
        }
    }
}

/// Saves the selected material as a preset at `path`; the library is read
/// again to show it.
fn save_preset(state: &mut EditorState, path: &std::path::Path) {
    let Some(name) = state.material.clone() else {
        return;
    };
    let scene = state.document.scene();
    let Some(material) = scene.materials.iter().find(|m| m.name == name) else {
        return;
    };
    let result = write_preset(material, path);
    state.library = None;
    state.message = match result {
        Ok(()) => format!("preset written to {}", path.display()),
        Err(e) => e,
    };
}
