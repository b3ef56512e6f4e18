//! The Parameters section: a slider per expression parameter over its
//! range (the model follows; no undo: a view state, as the orientation),
//! buttons putting it on its rest or key values, and Key (a timeline key
//! at the playhead); under each, its name, range, rest and key values and
//! Delete; Add. Each edit of the scene is one undo step; a refusal is
//! shown in the section. At its top the variant target: what the tools
//! edit, chosen there or by putting parameters on key values (see
//! [`crate::editor::parameters::target_panel`]).

use crate::editor::parameters::commands::keys_text;
use crate::editor::state::EditorState;
use crate::scene::format::ParameterDef;
use bevy_egui::egui;
use egui::Color32;

/// A one-line field holding `current`: while focused it keeps what is
/// typed; the text when it loses focus changed, else `None`.
fn committed_field(ui: &mut egui::Ui, id: egui::Id, current: &str, width: f32) -> Option<String> {
    let mut text = ui
        .data_mut(|d| d.get_temp::<String>(id))
        .unwrap_or_else(|| current.to_string());
    let field = ui.add(egui::TextEdit::singleline(&mut text).desired_width(width));
    let committed = (field.lost_focus() && text != current).then(|| text.clone());
    if !field.has_focus() {
        // Show what the scene holds (the old value when refused).
        text = current.to_string();
    }
    ui.data_mut(|d| d.insert_temp(id, text));
    committed
}

/// A number typed in parameter `name`'s field `what`, or the refusal
/// shown by its row.
fn number(state: &mut EditorState, name: &str, what: &str, text: &str) -> Option<f64> {
    match text.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Some(x),
        _ => {
            let why = format!("{what}: {:?} is not a number", text.trim());
            state.refuse_parameter_edit(Some(name), &format!("{name} {what}"), why);
            None
        }
    }
}

/// The panel's last refusal, when it concerns `row` (a parameter's, or
/// `None`: the Add row).
fn refusal(ui: &mut egui::Ui, state: &EditorState, row: Option<&str>) {
    if let Some(error) = &state.parameter_error
        && state.parameter_error_row.as_deref() == row
    {
        ui.colored_label(Color32::from_rgb(230, 90, 70), error);
    }
}

/// The buttons putting parameter `p` on its rest and key values (named
/// keys show their names).
fn key_buttons(ui: &mut egui::Ui, state: &mut EditorState, p: &ParameterDef, value: f64) {
    ui.horizontal_wrapped(|ui| {
        let mut values: Vec<f64> = p.keys.iter().copied().chain([p.rest]).collect();
        values.sort_by(f64::total_cmp);
        for k in values {
            let named = p.names.iter().find(|(_, v)| (**v - k).abs() < 1e-9);
            let mut label = match named {
                Some((n, _)) => format!("{n} ({k})"),
                None => k.to_string(),
            };
            if k == p.rest {
                label = format!("rest {label}");
            }
            let on = (value - k).abs() < crate::editor::parameters::target::ON_KEY;
            let hint = if k == p.rest {
                "The rest value: every shape is its rest drawing"
            } else {
                "A key value: the tools edit the variants drawn here (with other \
                 parameters on keys too, their combination's)"
            };
            if ui.selectable_label(on, label).on_hover_text(hint).clicked() {
                state.set_parameter_value(&p.name, k);
            }
        }
    });
}

/// Name, range, rest and keys of parameter `p`, and Delete.
fn parameter_settings(ui: &mut egui::Ui, state: &mut EditorState, p: &ParameterDef) {
    let id = |what: &str| egui::Id::new(("parameter", what, p.name.clone()));
    ui.horizontal(|ui| {
        ui.label("Name");
        if let Some(new) = committed_field(ui, id("name"), &p.name, 120.0) {
            state.rename_parameter(&p.name, &new);
        }
    });
    ui.horizontal(|ui| {
        let mut range = (p.min, p.max, p.rest);
        let mut changed = false;
        for (label, slot) in [
            ("min", &mut range.0),
            ("max", &mut range.1),
            ("rest", &mut range.2),
        ] {
            ui.label(label);
            if let Some(text) = committed_field(ui, id(label), &slot.to_string(), 40.0)
                && let Some(x) = number(state, &p.name, label, &text)
            {
                *slot = x;
                changed = true;
            }
        }
        if changed {
            state.set_parameter_range(&p.name, range.0, range.1, range.2);
        }
    });
    ui.horizontal(|ui| {
        ui.label("Keys").on_hover_text(
            "The values at which variants are drawn besides the rest, e.g. \"-1, 1\"; \
             a key taken away takes its variant drawings",
        );
        if let Some(text) = committed_field(ui, id("keys"), &keys_text(&p.keys), 120.0) {
            state.set_parameter_keys(&p.name, &text);
        }
    });
    if ui
        .small_button("Delete parameter")
        .on_hover_text("Delete it with its variant drawings and its timeline keys")
        .clicked()
    {
        state.delete_parameter(&p.name);
    }
}

/// The Parameters section; `time` is the playhead's (for Key).
pub fn parameters_section(ui: &mut egui::Ui, state: &mut EditorState, time: f64) {
    ui.collapsing("Parameters", |ui| {
        let parameters = state.document.scene().parameters.clone();
        if parameters.is_empty() {
            ui.label("No expression parameters yet.");
        } else {
            crate::editor::parameters::target_panel::target_section(ui, state);
        }
        for (i, p) in parameters.iter().enumerate() {
            ui.separator();
            let mut value = state.parameter_value(&p.name);
            ui.horizontal(|ui| {
                ui.strong(&p.name);
                ui.spacing_mut().slider_width = 90.0;
                let slider = ui
                    .add(egui::Slider::new(&mut value, p.min..=p.max))
                    .on_hover_text("Where the model stands (double-click: the rest)");
                if slider.double_clicked() {
                    state.set_parameter_value(&p.name, p.rest);
                } else if slider.changed() {
                    state.set_parameter_value(&p.name, value);
                }
                if ui
                    .small_button("Key")
                    .on_hover_text("Key this value at the playhead")
                    .clicked()
                {
                    state.key_parameters(time, Some(&p.name));
                }
            });
            key_buttons(ui, state, p, state.parameter_value(&p.name));
            egui::CollapsingHeader::new("settings")
                .id_salt(("parameter settings", i))
                .show(ui, |ui| parameter_settings(ui, state, p));
            refusal(ui, state, Some(&p.name));
        }
        ui.separator();
        ui.horizontal(|ui| {
            let id = egui::Id::new("new parameter name");
            let mut name = ui
                .data_mut(|d| d.get_temp::<String>(id))
                .unwrap_or_default();
            ui.add(
                egui::TextEdit::singleline(&mut name)
                    .desired_width(110.0)
                    .hint_text("name"),
            );
            if ui
                .button("Add")
                .on_hover_text("A new parameter over [0, 1], resting at 0, with a key at 1")
                .clicked()
                && state.add_parameter(&name).is_some()
            {
                name.clear();
            }
            ui.data_mut(|d| d.insert_temp(id, name));
            if !parameters.is_empty()
                && ui
                    .button("Key all")
                    .on_hover_text("Key every parameter off rest at the playhead")
                    .clicked()
            {
                state.key_parameters(time, None);
            }
        });
        let known = |name: &String| parameters.iter().any(|p| p.name == *name);
        if !state.parameter_error_row.as_ref().is_some_and(known) {
            // The Add row's, or a row gone since (a parameter renamed by undo).
            let row = state.parameter_error_row.clone();
            refusal(ui, state, row.as_deref());
        }
    });
}
