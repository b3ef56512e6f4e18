//! The top of the Parameters section: what the tools edit — the rest, or
//! a variant target, one parameter's key value or a combination of
//! several parameters' key values — chosen from a list (choosing puts the
//! parameters there: those it names on their keys, the others at rest),
//! and what the target holds in each key view: the shapes it draws,
//! reveals and hides, and the view's own paint order there.

use crate::editor::parameters::summary::target_summary;
use crate::editor::parameters::target::{EditTarget, at_text, same_at, target_choices};
use crate::editor::state::EditorState;
use bevy_egui::egui;
use egui::Color32;

/// The chooser: `rest`, then every target of [`target_choices`].
fn target_chooser(ui: &mut egui::Ui, state: &mut EditorState, target: &EditTarget) {
    let choices = target_choices(state.document.scene());
    let shown = match target {
        EditTarget::Rest => "rest".to_string(),
        EditTarget::Variant(at) => at_text(at),
        EditTarget::Refused(_) => "between keys".to_string(),
    };
    ui.horizontal(|ui| {
        ui.label("Edit").on_hover_text(
            "What the move tool, the pen, Shown and raise/lower edit: the rest drawings, \
             or the variants at a key value or a combination of key values",
        );
        egui::ComboBox::from_id_salt("edit target")
            .selected_text(shown)
            .show_ui(ui, |ui| {
                if ui
                    .selectable_label(*target == EditTarget::Rest, "rest")
                    .clicked()
                {
                    state.set_edit_target(None);
                }
                for at in &choices {
                    let on = target.at().is_some_and(|t| same_at(t, at));
                    if ui.selectable_label(on, at_text(at)).clicked() {
                        state.set_edit_target(Some(at));
                    }
                }
            });
    });
}

/// The chooser, and under it what a variant target holds in each key view
/// (the edited one first) or why the parameters' values are no target.
pub fn target_section(ui: &mut egui::Ui, state: &mut EditorState) {
    let target = state.edit_target();
    target_chooser(ui, state, &target);
    match &target {
        EditTarget::Rest => {}
        EditTarget::Refused(why) => {
            ui.colored_label(Color32::from_rgb(230, 160, 60), why);
        }
        EditTarget::Variant(at) => {
            let mut views = target_summary(state.document.scene(), at);
            let edited = state.editing_view.clone();
            views.sort_by_key(|v| Some(&v.view) != edited.as_ref());
            for view in views {
                let line = format!("{}: {}", view.view, view.text());
                if Some(&view.view) == edited.as_ref() {
                    ui.colored_label(Color32::from_rgb(120, 170, 255), line);
                } else {
                    ui.label(line);
                }
            }
        }
    }
}
