//! The Key views section: the scene's views, to edit or delete.

use crate::editor::key_views::commands::delete_key_view;
use crate::editor::state::EditorState;
use crate::math::orientation::Orientation;
use crate::model::ModelOrientation;
use bevy::prelude::*;
use bevy_egui::egui;

/// The key views: click one to edit it, ✖ to delete it.
pub fn key_views_section(
    ui: &mut egui::Ui,
    state: &mut EditorState,
    orientations: &mut Query<&mut ModelOrientation>,
) {
    ui.collapsing("Key views", |ui| {
        let views = state.document.scene().views.clone();
        let mut delete = None;
        for v in &views {
            ui.horizontal(|ui| {
                let editing = state.editing_view.as_deref() == Some(v.name.as_str());
                if ui
                    .selectable_label(
                        editing,
                        format!("{} ({:.0}°, {:.0}°)", v.name, v.pitch, v.yaw),
                    )
                    .on_hover_text("Edit this view: the model turns to it and the tools draw in it")
                    .clicked()
                {
                    state.look(Orientation::from_degrees(v.pitch, v.yaw), orientations);
                    state.editing_view = Some(v.name.clone());
                }
                if ui
                    .small_button("✖")
                    .on_hover_text("Delete this key view and its drawings")
                    .clicked()
                {
                    delete = Some(v.name.clone());
                }
            });
        }
        if let Some(name) = delete {
            state.edit(&format!("deleted the view {name}"), |scene| {
                delete_key_view(scene, &name)
            });
            if state.editing_view.as_ref() == Some(&name) {
                state.editing_view = None;
            }
        }
    });
}
