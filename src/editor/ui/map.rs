//! The pitch–yaw map panel: the key views and the orientation space's
//! nodes (its triangulation on demand) around the current orientation;
//! click to turn there, click a key to edit it, and add a key view
//! at the current orientation.

use super::widgets::{MapAction, MapContent, orientation_map};
use crate::editor::commands::add_key_view;
use crate::editor::state::EditorState;
use crate::math::orientation::Orientation;
use crate::model::{ModelOrientation, ModelSpace};
use bevy::prelude::*;
use bevy_egui::egui;

/// The map and its buttons.
pub fn map_panel(
    ui: &mut egui::Ui,
    state: &mut EditorState,
    space: Option<&ModelSpace>,
    current: Orientation,
    orientations: &mut Query<&mut ModelOrientation>,
) {
    let keys: Vec<(String, Orientation)> = state
        .document
        .scene()
        .views
        .iter()
        .map(|v| (v.name.clone(), Orientation::from_degrees(v.pitch, v.yaw)))
        .collect();
    ui.horizontal(|ui| {
        let content = MapContent {
            keys: &keys,
            nodes: space.map_or(&[], |s| s.space.nodes()),
            triangles: state
                .show_triangulation
                .then(|| space.map(|s| s.space.triangulation().triangles()))
                .flatten(),
            current,
            editing: state.editing_view.as_deref(),
        };
        match orientation_map(ui, 360.0, &content) {
            Some(MapAction::GoTo(o)) => state.look(o, orientations),
            Some(MapAction::EditKey(k)) => {
                let (name, o) = keys[k].clone();
                state.look(o, orientations);
                state.editing_view = Some(name);
            }
            None => {}
        }
        ui.vertical(|ui| {
            ui.checkbox(&mut state.show_triangulation, "Show the triangulation");
            if ui
                .button("Add key view here")
                .on_hover_text(
                    "A key view at the current orientation, pre-filled with the interpolated drawing",
                )
                .clicked()
            {
                let mut name = String::new();
                state.edit("key view added", |scene| {
                    name = add_key_view(scene, current)?;
                    Ok(())
                });
                if !name.is_empty() {
                    state.editing_view = Some(name);
                }
            }
        });
    });
}
