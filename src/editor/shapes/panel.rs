//! The Shapes section, as Inkscape's Layers and Objects panel: the shapes
//! as a tree of their groups (a part marked), each row selecting (Shift
//! adds), showing or hiding in the edited view, raising and lowering in its
//! paint order (or, with no view edited, in file order) — at a variant
//! target in the variant and the view's order there
//! ([`crate::editor::shapes::at_target`]); Hide and Show for the
//! selection; Group, Ungroup, rename, the boolean expression, the 3D anchor
//! on or off, delete.

use crate::editor::actions::{Action, perform};
use crate::editor::parameters::target::{EditTarget, at_text};
use crate::editor::rules::commands::{boolean_text, set_anchored, set_boolean};
use crate::editor::shapes::commands::{rename_shape, reorder_shape};
use crate::editor::shapes::mirror_panel::mirror_rows;
use crate::editor::shapes::order::{free_group_name, group_shapes, shared_group, ungroup};
use crate::editor::shapes::select::click_select;
use crate::editor::state::EditorState;
use crate::editor::ui::shortcuts::shortcut;
use crate::scene::parts::group_path;
use bevy_egui::egui;

/// The shapes at `depth` of their group paths: a row per shape, a
/// collapsible header per group (consecutive shapes of one group), as
/// Inkscape's Layers and Objects panel shows them.
fn shape_tree(
    ui: &mut egui::Ui,
    state: &mut EditorState,
    rows: &[ShapeRow],
    view: &Option<String>,
    depth: usize,
) {
    let mut i = 0;
    while i < rows.len() {
        let Some(group) = rows[i].groups.get(depth) else {
            shape_row(ui, state, &rows[i], view);
            i += 1;
            continue;
        };
        let end = i + rows[i..]
            .iter()
            .take_while(|r| r.groups.get(depth) == Some(group))
            .count();
        let path = group_path(&rows[i].groups, depth + 1);
        let part = state.document.scene().parts.contains(&path);
        let title = if part {
            format!("{group} (part)")
        } else {
            group.clone()
        };
        egui::CollapsingHeader::new(title)
            .id_salt(("group", &path))
            .default_open(true)
            .show(ui, |ui| {
                shape_tree(ui, state, &rows[i..end], view, depth + 1)
            });
        i = end;
    }
}

/// One shape's row: select (Shift adds), shown in the edited view, raise and lower.
fn shape_row(ui: &mut egui::Ui, state: &mut EditorState, row: &ShapeRow, view: &Option<String>) {
    let name = &row.name;
    ui.horizontal(|ui| {
        let selected = state.selection.contains(name);
        // Inside its groups' headers a shape shows the rest of its name.
        let prefix = format!("{}/", row.groups.join("/"));
        let label = name.strip_prefix(&prefix).unwrap_or(name);
        let response = ui.selectable_label(selected, label).on_hover_text(name);
        if response.clicked() {
            let shift = ui.input(|i| i.modifiers.shift);
            click_select(&mut state.selection, name, shift);
        }
        let Some(view) = view else {
            // No key view edited: the buttons move the shape in file order,
            // which breaks depth ties.
            if ui
                .small_button("front")
                .on_hover_text("In front of the next shape when depths tie")
                .clicked()
            {
                let name = name.clone();
                state.edit("reordered", |scene| reorder_shape(scene, &name, 1));
            }
            if ui
                .small_button("back")
                .on_hover_text("Behind the previous shape when depths tie")
                .clicked()
            {
                let name = name.clone();
                state.edit("reordered", |scene| reorder_shape(scene, &name, -1));
            }
            return;
        };
        let mut shown = !row.hidden;
        let here = match state.edit_target() {
            EditTarget::Variant(at) => format!("this view at {}", at_text(&at)),
            _ => "this view".into(),
        };
        if ui
            .checkbox(&mut shown, "")
            .on_hover_text(format!("Shown in {here}"))
            .changed()
        {
            state.hide_at_target(view, std::slice::from_ref(name), !shown);
        }
        for (label, step, hint) in [
            ("raise", 1, "Raise in the paint order of"),
            ("lower", -1, "Lower in the paint order of"),
        ] {
            let hint = format!("{hint} {here}, past the next shape it overlaps");
            if ui.small_button(label).on_hover_text(hint).clicked() {
                state.restack_at_target(view, name, step);
            }
        }
    });
}

/// The selected shape's boolean expression as one line of RON, applied
/// when the field loses focus (empty: none); a bad one is refused with the
/// checks' message in the status bar.
fn boolean_field(ui: &mut egui::Ui, state: &mut EditorState, shape: &str) {
    let held = |state: &EditorState| {
        state
            .document
            .scene()
            .shapes
            .iter()
            .find(|s| s.name == shape)
            .map(|s| boolean_text(&s.boolean))
            .unwrap_or_default()
    };
    let current = held(state);
    let id = ui.id().with(("boolean", shape));
    let mut text = ui
        .data_mut(|d| d.get_temp::<String>(id))
        .unwrap_or_else(|| current.clone());
    ui.horizontal(|ui| {
        ui.label("Boolean");
        let field = ui.text_edit_singleline(&mut text).on_hover_text(
            "The region shown, e.g. Intersection([Shape(\"tongue\"), Shape(\"mouth\")]); \
             Union shades as one region, Intersection and Difference mask; empty: the shape itself",
        );
        if field.lost_focus() && text != current {
            let (name, value) = (shape.to_string(), text.clone());
            state.edit("boolean", |scene| set_boolean(scene, &name, &value));
            // Show what the scene holds (the old expression when refused).
            text = held(state);
        } else if !field.has_focus() {
            text = current.clone();
        }
    });
    ui.data_mut(|d| d.insert_temp(id, text));
}

/// One shape as the Shapes panel lists it.
struct ShapeRow {
    name: String,
    hidden: bool,
    groups: Vec<String>,
}

/// The shapes as the panel lists them: names, groups and whether each is
/// hidden in `view` at the edit target (the drawings stay where they are).
fn shape_rows(state: &EditorState, view: &Option<String>) -> Vec<ShapeRow> {
    state
        .document
        .scene()
        .shapes
        .iter()
        .map(|s| ShapeRow {
            name: s.name.clone(),
            hidden: view
                .as_ref()
                .is_some_and(|v| !state.shown_at_target(v, &s.name)),
            groups: s.groups.clone(),
        })
        .collect()
}

/// Hide and Show: the selected shapes in the edited view, at the edit target.
fn visibility_buttons(ui: &mut egui::Ui, state: &mut EditorState, view: &str) {
    let here = match state.edit_target() {
        EditTarget::Variant(at) => format!("in {view} at {}", at_text(&at)),
        _ => format!("in {view}"),
    };
    ui.horizontal(|ui| {
        for (label, hidden) in [("Hide", true), ("Show", false)] {
            if ui
                .button(label)
                .on_hover_text(format!("{label} the selected shapes {here}"))
                .clicked()
            {
                let names: Vec<String> = state.selection.iter().cloned().collect();
                state.hide_at_target(view, &names, hidden);
            }
        }
    });
}

/// Group (the selection into a new part) and Ungroup (its innermost group).
fn group_buttons(ui: &mut egui::Ui, state: &mut EditorState) {
    ui.horizontal(|ui| {
        if ui
            .button("Group")
            .on_hover_text(
                "Put the selected shapes into a new part: they turn as one and keep their order",
            )
            .clicked()
        {
            let names: Vec<String> = state.selection.iter().cloned().collect();
            let name = free_group_name(state.document.scene(), "Group");
            state.edit("grouped", |scene| {
                group_shapes(scene, &names, &name).map(|_| ())
            });
        }
        if ui
            .button("Ungroup")
            .on_hover_text("Dissolve the innermost group of the selection into its parent")
            .clicked()
        {
            let names: Vec<String> = state.selection.iter().cloned().collect();
            match shared_group(state.document.scene(), &names) {
                Some(path) => {
                    state.edit("ungrouped", |scene| ungroup(scene, &path));
                }
                None => state.message = "ungroup: the selection is in no group".into(),
            }
        }
    });
}

/// The single selected shape `old`'s name, renamed when the field loses
/// focus; the selection follows the new name.
fn rename_field(ui: &mut egui::Ui, state: &mut EditorState, old: &str) {
    let id = ui.id().with("rename");
    let mut name = ui
        .data_mut(|d| d.get_temp::<String>(id))
        .unwrap_or_else(|| old.to_string());
    ui.horizontal(|ui| {
        ui.label("Name");
        let edit = ui.text_edit_singleline(&mut name);
        if edit.lost_focus() && name != old {
            let new = name.clone();
            state.edit("renamed", |scene| rename_shape(scene, old, &new));
            if state
                .document
                .scene()
                .shapes
                .iter()
                .any(|s| s.name == new.trim())
            {
                state.selection = [new.trim().to_string()].into();
            }
            name = new.trim().to_string();
        }
    });
    ui.data_mut(|d| d.insert_temp(id, name));
}

/// The selected shapes' 3D anchor, on or off for them all.
fn anchor_checkbox(ui: &mut egui::Ui, state: &mut EditorState) {
    let names: Vec<String> = state.selection.iter().cloned().collect();
    let scene = state.document.scene();
    let anchored = scene
        .shapes
        .iter()
        .filter(|s| names.contains(&s.name))
        .all(|s| s.anchored);
    let mut on = anchored;
    if ui
        .checkbox(&mut on, "3D anchor")
        .on_hover_text(
            "Off: the selected shapes move by 2D interpolation of their drawn places only \
             (ears that always face the viewer); select a group's shapes for the group",
        )
        .changed()
    {
        state.edit(if on { "anchored" } else { "anchorless" }, |scene| {
            set_anchored(scene, &names, on)
        });
    }
}

/// The Shapes section: the tree, Group and Ungroup, the name and boolean
/// of a single selected shape, the mirror, the 3D anchor, Delete.
pub fn shapes_section(ui: &mut egui::Ui, state: &mut EditorState) {
    ui.collapsing("Shapes", |ui| {
        let view = state.editing_view.clone();
        let rows = shape_rows(state, &view);
        shape_tree(ui, state, &rows, &view, 0);
        if let Some(view) = &view
            && !state.selection.is_empty()
        {
            visibility_buttons(ui, state, view);
        }
        group_buttons(ui, state);
        if state.selection.len() == 1 {
            let old = state.selection.iter().next().cloned().unwrap_or_default();
            rename_field(ui, state, &old);
            boolean_field(ui, state, &old);
        }
        mirror_rows(ui, state);
        if !state.selection.is_empty() {
            anchor_checkbox(ui, state);
        }
        if ui
            .button("Delete selected")
            .on_hover_text(shortcut(Action::Delete))
            .clicked()
        {
            perform(state, Action::Delete);
        }
    });
}
