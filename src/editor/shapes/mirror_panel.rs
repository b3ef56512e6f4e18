//! The Shapes panel's mirror rows: the model's left/right symmetry, and
//! the selected shape's twin — its name, Unpair, and Pair with another
//! shape (each one undo step).

use crate::editor::shapes::mirror::{
    MirrorRole, mirror_role, pair_shapes, set_mirror, twin_of, unpair_shape,
};
use crate::editor::state::EditorState;
use bevy_egui::egui;

/// The model's left/right symmetry, and the selected shape's twin: its
/// name, Unpair, and Pair with another shape (each one undo step).
pub fn mirror_rows(ui: &mut egui::Ui, state: &mut EditorState) {
    let on = symmetry_checkbox(ui, state);
    if !on || state.selection.len() != 1 {
        return;
    }
    let Some(name) = state.selection.iter().next().cloned() else {
        return;
    };
    let Some(role) = selected_role(state, &name) else {
        return;
    };
    let twin = match &role {
        MirrorRole::Twin { twin, .. } => twin.clone(),
        _ => name.clone(),
    };
    ui.horizontal(|ui| {
        twin_label(ui, state, &role, &name, &twin);
        pair_with_menu(ui, state, &name, &twin);
    });
}

/// The model's `mirror` switch; returns whether it is on.
fn symmetry_checkbox(ui: &mut egui::Ui, state: &mut EditorState) -> bool {
    let mut on = state.document.scene().mirror;
    if ui
        .checkbox(&mut on, "Left/right symmetric")
        .on_hover_text(
            "Mirror: each key view gains its mirror (pitch, -yaw) where none is drawn, every \
             shape shown there as its twin's mirrored drawing, so one drawn side serves both",
        )
        .changed()
    {
        state.edit(if on { "symmetric" } else { "not symmetric" }, |scene| {
            set_mirror(scene, on)
        });
    }
    on
}

/// Shape `name`'s part in the symmetry: from the document's last check,
/// which knows the twins found by geometry too, else from the scene's pairs.
fn selected_role(state: &EditorState, name: &str) -> Option<MirrorRole> {
    match state.document.pairing() {
        Some(pairing) => mirror_role(state.document.scene(), pairing, name),
        None => twin_of(state.document.scene(), name).map(|twin| {
            if twin == name {
                MirrorRole::Own
            } else {
                MirrorRole::Twin {
                    twin,
                    by_geometry: false,
                }
            }
        }),
    }
}

/// Shape `name`'s twin as a label (none, itself, or `twin`, and whether
/// geometry found it), with Unpair for a twin.
fn twin_label(
    ui: &mut egui::Ui,
    state: &mut EditorState,
    role: &MirrorRole,
    name: &str,
    twin: &str,
) {
    if let MirrorRole::Alone = role {
        ui.label("Twin: none (alone)").on_hover_text(
            "No mirror image: its own, mirrored, would lie elsewhere, so at the \
             mirrored views it keeps its side, turned as its own drawings say",
        );
    } else if twin == name {
        ui.label("Twin: itself")
            .on_hover_text("Unpaired: it is its own mirror");
    } else {
        let found = matches!(
            role,
            MirrorRole::Twin {
                by_geometry: true,
                ..
            }
        );
        ui.label(format!(
            "Twin: {twin}{}",
            if found { " (by geometry)" } else { "" }
        ));
        if ui
            .small_button("Unpair")
            .on_hover_text("Make both shapes their own mirrors")
            .clicked()
        {
            state.edit("unpaired", |scene| unpair_shape(scene, name));
        }
    }
}

/// Pair with…: a menu of the other shapes (neither `name` nor its `twin`)
/// to make `name`'s twin.
fn pair_with_menu(ui: &mut egui::Ui, state: &mut EditorState, name: &str, twin: &str) {
    let others: Vec<String> = state
        .document
        .scene()
        .shapes
        .iter()
        .map(|s| s.name.clone())
        .filter(|n| n != name && n != twin)
        .collect();
    egui::ComboBox::from_id_salt(("pair with", name))
        .selected_text("Pair with…")
        .show_ui(ui, |ui| {
            for other in others {
                if ui.selectable_label(false, &other).clicked() {
                    state.edit("paired", |scene| pair_shapes(scene, name, &other));
                }
            }
        });
}
