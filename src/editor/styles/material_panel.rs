//! The Material section: the scene's materials (click to edit), assign to
//! the selection, base colour, effect (from the library) and its numbers,
//! save as a preset in the user's preset folder; the library (built-in and
//! saved presets) to add from.

use crate::editor::files::{preset_folder, preset_path};
use crate::editor::state::{Dialog, EditorState};
use crate::editor::styles::materials::{add_material, assign_material, set_base_color, set_effect};
use crate::scene::format::{Effect, MaterialDef};
use crate::scene::presets::library;
use bevy_egui::egui;

/// Every number of `value` (a JSON form of an effect) as a drag field.
fn edit_numbers(ui: &mut egui::Ui, value: &mut serde_json::Value) -> bool {
    let mut changed = false;
    if let serde_json::Value::Object(map) = value {
        for (key, v) in map.iter_mut() {
            match v {
                serde_json::Value::Number(n) => {
                    let mut x = n.as_f64().unwrap_or(0.0);
                    let integer = n.is_u64() || n.is_i64();
                    let speed = if integer {
                        1.0
                    } else {
                        0.01 * x.abs().max(0.1)
                    };
                    let moved = ui
                        .horizontal(|ui| {
                            ui.label(key);
                            ui.add(egui::DragValue::new(&mut x).speed(speed)).changed()
                        })
                        .inner;
                    if moved {
                        changed = true;
                        *v = if integer {
                            serde_json::json!(x.round().max(0.0) as u64)
                        } else {
                            serde_json::json!(x)
                        };
                    }
                }
                serde_json::Value::String(s) => {
                    ui.horizontal(|ui| {
                        ui.label(key);
                        if ui.text_edit_singleline(s).lost_focus() {
                            changed = true;
                        }
                    });
                }
                other => changed |= edit_numbers(ui, other),
            }
        }
    }
    changed
}

/// The Material section: the scene's materials, the one being edited, the
/// library to add from.
pub fn material_section(ui: &mut egui::Ui, state: &mut EditorState) {
    ui.collapsing("Material", |ui| {
        let materials = state.document.scene().materials.clone();
        let library = state
            .library
            .get_or_insert_with(|| library(&preset_folder()).0)
            .clone();
        ui.label("Scene materials (click to edit):");
        ui.horizontal_wrapped(|ui| {
            for m in &materials {
                if ui
                    .selectable_label(state.material.as_deref() == Some(&m.name), &m.name)
                    .clicked()
                {
                    state.material = Some(m.name.clone());
                }
            }
        });
        if let Some(name) = state.material.clone()
            && let Some(m) = materials.iter().find(|m| m.name == name)
        {
            edited_material(ui, state, m, &library);
        }
        ui.separator();
        ui.label("Library (click to add to the scene):");
        ui.horizontal_wrapped(|ui| library_buttons(ui, state, &library));
    });
}

/// The material being edited: assign it to the selection, its base colour,
/// its effect and the effect's numbers, save it as a preset.
fn edited_material(
    ui: &mut egui::Ui,
    state: &mut EditorState,
    m: &MaterialDef,
    library: &[MaterialDef],
) {
    let name = &m.name;
    let selection: Vec<String> = state.selection.iter().cloned().collect();
    if ui
        .add_enabled(
            !selection.is_empty(),
            egui::Button::new("Assign to the selected shapes"),
        )
        .clicked()
    {
        state.edit("material assigned", |scene| {
            assign_material(scene, &selection, name)
        });
    }
    let mut rgb = [m.base_color.r, m.base_color.g, m.base_color.b];
    ui.horizontal(|ui| {
        ui.label("Base colour");
        if ui.color_edit_button_srgb(&mut rgb).changed() {
            state.edit("colour", |scene| set_base_color(scene, name, rgb));
        }
    });
    effect_choice(ui, state, m, library);
    effect_numbers(ui, state, m);
    if ui.button("Save as new preset…").clicked() {
        let path = preset_path(name).display().to_string();
        state.dialog = Some(Dialog::SavePreset(path));
    }
}

/// The material's effect, chosen from the library's effects.
fn effect_choice(
    ui: &mut egui::Ui,
    state: &mut EditorState,
    m: &MaterialDef,
    library: &[MaterialDef],
) {
    let effect_name = effect_label(&m.effect);
    egui::ComboBox::from_label("Effect")
        .selected_text(&effect_name)
        .show_ui(ui, |ui| {
            for preset in library {
                if ui
                    .selectable_label(effect_label(&preset.effect) == effect_name, &preset.name)
                    .clicked()
                {
                    let (n, e) = (m.name.clone(), preset.effect.clone());
                    state.edit("effect", |scene| set_effect(scene, &n, e));
                }
            }
        });
}

/// The effect's numbers as drag fields; a changed effect is checked
/// first, its problem shown instead of applied.
fn effect_numbers(ui: &mut egui::Ui, state: &mut EditorState, m: &MaterialDef) {
    let mut value = serde_json::to_value(&m.effect).unwrap_or_default();
    if let serde_json::Value::Object(map) = &mut value {
        let mut changed = false;
        for v in map.values_mut() {
            changed |= edit_numbers(ui, v);
        }
        if changed && let Ok(effect) = serde_json::from_value::<Effect>(value.clone()) {
            match effect.problems().first() {
                Some((field, problem)) => state.message = format!("{field}: {problem}"),
                None => {
                    let n = m.name.clone();
                    state.edit("effect parameter", |scene| set_effect(scene, &n, effect));
                }
            }
        }
    }
}

/// A button per library preset, adding it to the scene (and editing it).
fn library_buttons(ui: &mut egui::Ui, state: &mut EditorState, library: &[MaterialDef]) {
    for preset in library {
        if ui
            .button(&preset.name)
            .on_hover_text("Adds this material to the scene")
            .clicked()
        {
            let mut added = String::new();
            state.edit("material added", |scene| {
                added = add_material(scene, preset)?;
                Ok(())
            });
            if !added.is_empty() {
                state.material = Some(added);
            }
        }
    }
}

/// An effect's name: its variant's.
fn effect_label(effect: &Effect) -> String {
    match serde_json::to_value(effect) {
        Ok(serde_json::Value::String(s)) => s,
        Ok(serde_json::Value::Object(m)) => m.keys().next().cloned().unwrap_or_default(),
        _ => String::new(),
    }
}
