//! The pitch–yaw map panel: the key views and the orientation space's
//! nodes (its triangulation on demand) around the current orientation;
//! click to turn there, click a key to edit it, and add a key view
//! at the current orientation; the region of the rule selected in the
//! Rules section, its vertices dragged, added and deleted there.

use crate::editor::key_views::commands::add_key_view;
use crate::editor::rules::commands::{
    delete_region_vertex, insert_region_vertex, move_region_vertex, region_of,
};
use crate::editor::state::EditorState;
use crate::editor::ui::orientation_map::{MapAction, MapContent, orientation_map};
use crate::math::orientation::Orientation;
use crate::model::{ModelOrientation, ModelSpace};
use crate::scene::format::RegionDef;
use crate::scene::range::orientation_range;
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
    let region: Option<Vec<(f64, f64)>> = state
        .rule
        .and_then(|r| region_of(state.document.scene(), r))
        .and_then(|r| match r {
            RegionDef::Polygon(v) => Some(v.clone()),
            RegionDef::Everywhere => None,
        });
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
            region: region.as_deref(),
            range: orientation_range(state.document.scene()),
        };
        if let Some(action) = orientation_map(ui, 360.0, &content) {
            map_action(state, action, &keys, orientations);
        }
        ui.vertical(|ui| {
            ui.checkbox(&mut state.show_triangulation, "Show the triangulation");
            add_key_view_button(ui, state, current);
        });
    });
}

/// Runs what was done on the map: go to an orientation, edit a key view
/// (of `keys`), or edit the selected rule's region (a vertex drag is one
/// undo step).
fn map_action(
    state: &mut EditorState,
    action: MapAction,
    keys: &[(String, Orientation)],
    orientations: &mut Query<&mut ModelOrientation>,
) {
    match (action, state.rule) {
        (MapAction::GoTo(o), _) => state.look(o, orientations),
        (MapAction::EditKey(k), _) => {
            let (name, o) = keys[k].clone();
            state.look(o, orientations);
            state.editing_view = Some(name);
        }
        (MapAction::GrabVertex(_), Some(_)) => state.document.begin_gesture(),
        (MapAction::MoveVertex(k, to), Some(rule)) => {
            state.edit("region vertex moved", |scene| {
                move_region_vertex(scene, rule, k, to)
            });
        }
        (MapAction::ReleaseVertex, Some(_)) => state.document.end_gesture(),
        (MapAction::InsertVertex(k, at), Some(rule)) => {
            state.edit("region vertex added", |scene| {
                insert_region_vertex(scene, rule, k, at)
            });
        }
        (MapAction::DeleteVertex(k), Some(rule)) => {
            state.edit("region vertex deleted", |scene| {
                delete_region_vertex(scene, rule, k)
            });
        }
        _ => {}
    }
}

/// Add key view here: a key view at `current`, pre-filled with the
/// interpolated drawing, then edited.
fn add_key_view_button(ui: &mut egui::Ui, state: &mut EditorState, current: Orientation) {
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
}
