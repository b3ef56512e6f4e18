//! The editor's egui interface, drawn every frame: the menu bar, the tool
//! bar, the side panel (view cube, key views, shapes, material, light), the
//! pitch–yaw map and status bar, the viewport (turning, zooming, and the
//! tools while a key view is being edited) and its overlays, and dialogs.

use super::commands::{
    add_constraint, add_key_view, add_shape, assign_material, contour, delete_key_view,
    delete_shapes, rename_shape, reorder_shape, set_hidden, unique_name,
};
use super::files::remove_autosave;
use super::order_commands::{group_shapes, restack_in_view, shared_group, ungroup};
use super::path_edit::grips;
use super::pen::PenOutcome;
use super::select::pick_shapes;
use super::state::{Dialog, EditorState, Then, Tool, camera_framing};
use super::timeline_panel::{timeline_keys, timeline_panel};
use super::tool_input::{PointerEvent, ToolKey};
use super::widgets::{MapAction, MapContent, orientation_map, view_cube};
use crate::math::DVec2;
use crate::math::DVec3;
use crate::math::contour_sampling::sample_contour;
use crate::math::framing::Framing;
use crate::math::orientation::Orientation;
use crate::math::orientation_space::BoundingSphere;
use crate::model::{ModelBounds, ModelOrientation, ModelSpace};
use crate::scene::format::{ConstraintKind, Effect, MaterialDef};
use crate::scene::parts::group_path;
use crate::scene::presets::library;
use crate::timeline::Playback;
use crate::view::{ModelCamera, ModelFraming, SceneTime};
use bevy::prelude::*;
use bevy::window::PrimaryWindow;
use bevy_egui::{EguiContexts, egui};
use egui::{Color32, Key, Pos2, Rect, Sense, Stroke, Vec2};

/// Where saved presets go and the library reads them from (besides the
/// built-in ones), relative to the working folder.
pub const LIBRARY_FOLDER: &str = "assets/materials";

/// Pixels within which the pointer grabs a point or closes a contour.
const GRAB_PIXELS: f64 = 7.0;

/// Degrees turned per point dragged in the viewport.
const DEGREES_PER_POINT: f64 = 0.4;

/// The whole interface, once per frame.
pub fn editor_ui(
    mut contexts: EguiContexts,
    mut state: ResMut<EditorState>,
    mut orientations: Query<&mut ModelOrientation>,
    framings: Query<&ModelFraming>,
    spaces: Query<&ModelSpace>,
    mut cameras: Query<&mut ModelCamera>,
    windows: Query<&Window, With<PrimaryWindow>>,
    mut playback_resource: ResMut<Playback>,
    mut time_resource: ResMut<SceneTime>,
    bounds: Query<&ModelBounds>,
) -> Result {
    let ctx = contexts.ctx_mut()?.clone();
    let state = &mut *state;
    let ppp = f64::from(windows.single().map_or(1.0, |w| w.scale_factor()));
    let current = state
        .root
        .and_then(|r| orientations.get(r).ok())
        .map_or(Orientation::FRONT, |o| o.0);

    shortcuts(&ctx, state);
    hold_the_view(&ctx, state, &bounds, &mut cameras);
    // Copies, written back only when they change (a write marks them changed).
    let mut playback = *playback_resource;
    let mut time = *time_resource;
    timeline_keys(&ctx, state, &mut playback, &mut time, current);

    let mut root = egui::Ui::new(
        ctx.clone(),
        "editor".into(),
        egui::UiBuilder::new()
            .layer_id(egui::LayerId::background())
            .max_rect(ctx.viewport_rect()),
    );
    egui::Panel::top("menu").show(&mut root, |ui| menu_bar(ui, state));
    egui::Panel::bottom("status").show(&mut root, |ui| status_bar(ui, state, current));
    egui::Panel::bottom("timeline").show(&mut root, |ui| {
        timeline_panel(ui, state, &mut playback, &mut time, current);
    });
    egui::Panel::bottom("map").resizable(false).show(&mut root, |ui| {
        let space = state.root.and_then(|r| spaces.get(r).ok());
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
                Some(MapAction::GoTo(o)) => state.look(o, &mut orientations),
                Some(MapAction::EditKey(k)) => {
                    let (name, o) = keys[k].clone();
                    state.look(o, &mut orientations);
                    state.editing_view = Some(name);
                }
                None => {}
            }
            ui.vertical(|ui| {
                ui.checkbox(&mut state.show_triangulation, "Show the triangulation");
                if ui
                    .button("Add key view here")
                    .on_hover_text("A key view at the current orientation, pre-filled with the interpolated drawing")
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
    });
    egui::Panel::left("tools")
        .resizable(false)
        .show(&mut root, |ui| tool_bar(ui, state));
    egui::Panel::right("side")
        .default_size(280.0)
        .show(&mut root, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                if let Some(o) = view_cube(ui, 110.0, current) {
                    state.look(o, &mut orientations);
                }
                key_views_section(ui, state, &mut orientations);
                shapes_section(ui, state);
                material_section(ui, state);
                light_section(ui, state);
            });
        });

    // The viewport: what the panels leave.
    let rect = root.available_rect_before_wrap();
    let response = root.allocate_rect(rect, Sense::click_and_drag());
    state.viewport = Some((
        DVec2::new(f64::from(rect.min.x), f64::from(rect.min.y)) * ppp,
        DVec2::new(f64::from(rect.width()), f64::from(rect.height())) * ppp,
    ));
    let framing = camera_framing(state, &framings);
    viewport_input(
        &ctx,
        &response,
        rect,
        ppp,
        framing,
        state,
        &mut orientations,
        &mut cameras,
    );
    if let Some(framing) = framing {
        overlays(&ctx, rect, ppp, &framing, state);
    }
    dialogs(&ctx, state);
    // A clicked button keeps egui's focus, and a focused button is pressed
    // again by Space or Enter — the timeline's and the pen's keys. Only text
    // fields keep the keyboard.
    if !ctx.text_edit_focused()
        && let Some(id) = ctx.memory(|m| m.focused())
    {
        ctx.memory_mut(|m| m.surrender_focus(id));
    }
    if time != *time_resource {
        // The timeline poses the model: the key view is left.
        state.editing_view = None;
        *time_resource = time;
    }
    if playback != *playback_resource {
        *playback_resource = playback;
    }
    Ok(())
}

/// Keeps the camera's fit still while the model is edited: the model's
/// bounds when first known (or a sphere about the origin for an empty
/// scene); F fits the model again.
fn hold_the_view(
    ctx: &egui::Context,
    state: &mut EditorState,
    bounds: &Query<&ModelBounds>,
    cameras: &mut Query<&mut ModelCamera>,
) {
    let Some(mut camera) = state.camera.and_then(|c| cameras.get_mut(c).ok()) else {
        return;
    };
    let model = state.root.and_then(|r| bounds.get(r).ok()).map(|b| b.0);
    let refit = std::mem::take(&mut state.refit)
        || (!ctx.text_edit_focused() && ctx.input(|i| i.key_pressed(Key::F)));
    if refit {
        camera.zoom = 1.0;
        camera.pan = DVec2::ZERO;
    }
    if camera.fit.is_none() || refit {
        let empty = state.document.scene().shapes.is_empty();
        let fit = match (model, empty) {
            (_, true) => Some(BoundingSphere {
                center: DVec3::ZERO,
                radius: 0.5 * super::state::EMPTY_SCENE_EXTENT,
            }),
            (Some(sphere), false) => Some(sphere),
            (None, false) => None,
        };
        if fit.is_some() && camera.fit != fit {
            camera.fit = fit;
        }
    }
}

fn shortcuts(ctx: &egui::Context, state: &mut EditorState) {
    if ctx.text_edit_focused() {
        return;
    }
    let key = |k| ctx.input(|i| i.key_pressed(k));
    for (k, tool) in [
        (Key::V, Tool::Select),
        (Key::M, Tool::Move),
        (Key::P, Tool::Pen),
    ] {
        if key(k) {
            state.tool = tool;
        }
    }
    if key(Key::C) {
        state.tool = Tool::Constraint(ConstraintKind::Ridge);
    }
    let tool_key = if key(Key::Enter) {
        Some(ToolKey::Confirm)
    } else if key(Key::Escape) {
        Some(ToolKey::Cancel)
    } else if key(Key::Delete) || key(Key::Backspace) {
        Some(ToolKey::Delete)
    } else {
        None
    };
    match tool_key {
        Some(ToolKey::Delete) => delete_selection(state),
        Some(k) => pen_outcome(state, k),
        None => {}
    }
}

fn pen_outcome(state: &mut EditorState, key: ToolKey) {
    let outcome = state.pen.key(key);
    finish_pen(state, outcome);
}

fn delete_selection(state: &mut EditorState) {
    let names: Vec<String> = state.select.selection.iter().cloned().collect();
    if names.is_empty() {
        return;
    }
    state.edit(&format!("deleted {}", names.join(", ")), |scene| {
        delete_shapes(scene, &names)
    });
    state.select.selection.clear();
}

/// Ctrl (Cmd) shortcuts, from Bevy's key state: bevy_egui gives a key the
/// modifiers held at the end of its frame, so a quick Ctrl+S within one slow
/// frame would lose its Ctrl. Ctrl counts when it was down at any time in
/// the frame. Not while a text field has the keyboard (egui undoes text).
pub fn command_shortcuts(keys: Res<ButtonInput<KeyCode>>, mut state: ResMut<EditorState>) {
    let held = |pair: [KeyCode; 2]| {
        pair.iter()
            .any(|&k| keys.pressed(k) || keys.just_pressed(k) || keys.just_released(k))
    };
    let command = held([KeyCode::ControlLeft, KeyCode::ControlRight])
        || held([KeyCode::SuperLeft, KeyCode::SuperRight]);
    if !command {
        return;
    }
    let shift = held([KeyCode::ShiftLeft, KeyCode::ShiftRight]);
    let state = &mut *state;
    if keys.just_pressed(KeyCode::KeyZ) {
        let done = if shift {
            state.document.redo()
        } else {
            state.document.undo()
        };
        if done {
            state.message = if shift { "redo" } else { "undo" }.into();
        }
    }
    if keys.just_pressed(KeyCode::KeyS) {
        if shift {
            state.dialog = Some(Dialog::SaveAs(default_save_path(state)));
        } else {
            state.save();
        }
    }
    if keys.just_pressed(KeyCode::KeyO) {
        state.dialog = Some(Dialog::Open(String::new()));
    }
    if keys.just_pressed(KeyCode::KeyN) {
        state.after_asking(Then::New);
    }
}

fn default_save_path(state: &EditorState) -> String {
    state
        .document
        .path()
        .map_or("untitled.scene.ron".into(), |p| p.display().to_string())
}

fn menu_bar(ui: &mut egui::Ui, state: &mut EditorState) {
    egui::MenuBar::new().ui(ui, |ui| {
        ui.menu_button("File", |ui| {
            if ui.button("New").on_hover_text("Ctrl+N").clicked() {
                state.after_asking(Then::New);
            }
            if ui.button("Open…").on_hover_text("Ctrl+O").clicked() {
                state.dialog = Some(Dialog::Open(String::new()));
            }
            ui.menu_button("Open recent", |ui| {
                for path in state.recent.clone() {
                    if ui.button(path.display().to_string()).clicked() {
                        state.after_asking(Then::Open(path));
                    }
                }
            });
            if ui.button("Save").on_hover_text("Ctrl+S").clicked() {
                state.save();
            }
            if ui
                .button("Save as…")
                .on_hover_text("Ctrl+Shift+S")
                .clicked()
            {
                state.dialog = Some(Dialog::SaveAs(default_save_path(state)));
            }
            ui.separator();
            if ui.button("Quit").clicked() {
                state.after_asking(Then::Quit);
            }
        });
        ui.menu_button("Edit", |ui| {
            let (undo, redo) = state.document.history_depth();
            if ui
                .add_enabled(undo > 0, egui::Button::new("Undo"))
                .on_hover_text("Ctrl+Z")
                .clicked()
            {
                state.document.undo();
            }
            if ui
                .add_enabled(redo > 0, egui::Button::new("Redo"))
                .on_hover_text("Ctrl+Shift+Z")
                .clicked()
            {
                state.document.redo();
            }
            if ui
                .button("Delete selected shapes")
                .on_hover_text("Delete")
                .clicked()
            {
                delete_selection(state);
            }
        });
    });
}

fn tool_bar(ui: &mut egui::Ui, state: &mut EditorState) {
    ui.vertical(|ui| {
        let tools = [
            (Tool::Select, "Select", "V: click, Shift-click, drag a box"),
            (Tool::Move, "Move", "M: drag shapes, anchors and handles"),
            (Tool::Pen, "Pen", "P: click for corners, drag for smooth nodes; click the first node to close, Enter to finish an open curve, Escape to drop"),
        ];
        for (tool, name, tip) in tools {
            if ui.selectable_label(state.tool == tool, name).on_hover_text(tip).clicked() {
                state.tool = tool;
            }
        }
        let is_constraint = matches!(state.tool, Tool::Constraint(_));
        if ui
            .selectable_label(is_constraint, "Constraint")
            .on_hover_text("C: draw a ridge or valley (open) or a bump or dent (closed) inside the selected shape")
            .clicked()
        {
            state.tool = Tool::Constraint(ConstraintKind::Ridge);
        }
        if let Tool::Constraint(kind) = &mut state.tool {
            for k in [ConstraintKind::Ridge, ConstraintKind::Valley, ConstraintKind::Bump, ConstraintKind::Dent] {
                ui.radio_value(kind, k, format!("{k:?}"));
            }
        }
        ui.separator();
        match &state.editing_view {
            Some(v) => {
                ui.label(format!("Drawing in\n“{v}”"));
            }
            None => {
                ui.label("Turning\n(edit a key view\nto draw)");
            }
        }
    });
}

fn status_bar(ui: &mut egui::Ui, state: &EditorState, current: Orientation) {
    ui.horizontal(|ui| {
        ui.label(format!("{:.0} fps", state.fps));
        ui.separator();
        let o = current.normalized();
        ui.label(format!(
            "pitch {:.1}°, yaw {:.1}°",
            o.pitch.to_degrees(),
            o.yaw.to_degrees()
        ));
        ui.separator();
        let selection: Vec<&str> = state.select.selection.iter().map(String::as_str).collect();
        ui.label(if selection.is_empty() {
            "nothing selected".to_string()
        } else {
            format!("selected: {}", selection.join(", "))
        });
        ui.separator();
        if state.document.is_modified() {
            ui.colored_label(Color32::from_rgb(230, 160, 60), "unsaved *");
        } else {
            ui.label("saved");
        }
        ui.separator();
        ui.label(&state.message);
    });
}

fn key_views_section(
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
        let selected = state.select.selection.contains(name);
        // Inside its groups' headers a shape shows the rest of its name.
        let prefix = format!("{}/", row.groups.join("/"));
        let label = name.strip_prefix(&prefix).unwrap_or(name);
        let response = ui.selectable_label(selected, label).on_hover_text(name);
        if response.clicked() {
            let shift = ui.input(|i| i.modifiers.shift);
            if !shift {
                state.select.selection.clear();
            }
            if !state.select.selection.remove(name) || !shift {
                state.select.selection.insert(name.clone());
            }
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
        if ui
            .checkbox(&mut shown, "")
            .on_hover_text("Shown in this view")
            .changed()
        {
            let (name, view) = (name.clone(), view.clone());
            state.edit("visibility", |scene| {
                set_hidden(scene, &name, &view, !shown)
            });
        }
        for (label, step, hint) in [
            (
                "raise",
                1,
                "Raise in this view's paint order, past the next shape it overlaps",
            ),
            (
                "lower",
                -1,
                "Lower in this view's paint order, past the next shape it overlaps",
            ),
        ] {
            if ui.small_button(label).on_hover_text(hint).clicked() {
                let (name, view) = (name.clone(), view.clone());
                state.edit(&format!("{label}d {name} in {view}"), |scene| {
                    restack_in_view(scene, &view, &name, step)
                });
            }
        }
    });
}

/// One shape as the Shapes panel lists it.
struct ShapeRow {
    name: String,
    hidden: bool,
    groups: Vec<String>,
}

fn shapes_section(ui: &mut egui::Ui, state: &mut EditorState) {
    ui.collapsing("Shapes", |ui| {
        let view = state.editing_view.clone();
        // Names, groups and visibility only: the drawings stay where they are.
        let rows: Vec<ShapeRow> = state
            .document
            .scene()
            .shapes
            .iter()
            .map(|s| ShapeRow {
                name: s.name.clone(),
                hidden: view.as_ref().is_some_and(|v| s.hidden.contains(v)),
                groups: s.groups.clone(),
            })
            .collect();
        shape_tree(ui, state, &rows, &view, 0);
        ui.horizontal(|ui| {
            if ui
                .button("Group")
                .on_hover_text("Put the selected shapes into a new part: they turn as one and keep their order")
                .clicked()
            {
                let names: Vec<String> = state.select.selection.iter().cloned().collect();
                let scene = state.document.scene();
                let taken: Vec<&str> = scene
                    .shapes
                    .iter()
                    .flat_map(|s| s.groups.iter().map(String::as_str))
                    .collect();
                let name = unique_name("Group", taken.iter().copied());
                state.edit("grouped", |scene| group_shapes(scene, &names, &name).map(|_| ()));
            }
            if ui
                .button("Ungroup")
                .on_hover_text("Dissolve the innermost group of the selection into its parent")
                .clicked()
            {
                let names: Vec<String> = state.select.selection.iter().cloned().collect();
                match shared_group(state.document.scene(), &names) {
                    Some(path) => state.edit("ungrouped", |scene| ungroup(scene, &path)),
                    None => state.message = "ungroup: the selection is in no group".into(),
                }
            }
        });
        if state.select.selection.len() == 1 {
            let old = state
                .select
                .selection
                .iter()
                .next()
                .cloned()
                .unwrap_or_default();
            let id = ui.id().with("rename");
            let mut name = ui
                .data_mut(|d| d.get_temp::<String>(id))
                .unwrap_or_else(|| old.clone());
            ui.horizontal(|ui| {
                ui.label("Name");
                let edit = ui.text_edit_singleline(&mut name);
                if edit.lost_focus() && name != old {
                    let new = name.clone();
                    state.edit("renamed", |scene| rename_shape(scene, &old, &new));
                    if state
                        .document
                        .scene()
                        .shapes
                        .iter()
                        .any(|s| s.name == new.trim())
                    {
                        state.select.selection = [new.trim().to_string()].into();
                    }
                    name = new.trim().to_string();
                }
            });
            ui.data_mut(|d| d.insert_temp(id, name));
        }
        if ui
            .button("Delete selected")
            .on_hover_text("Delete")
            .clicked()
        {
            delete_selection(state);
        }
    });
}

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

fn material_section(ui: &mut egui::Ui, state: &mut EditorState) {
    ui.collapsing("Material", |ui| {
        let materials = state.document.scene().materials.clone();
        let library = state
            .library
            .get_or_insert_with(|| library(std::path::Path::new(LIBRARY_FOLDER)).0)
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
        let selection: Vec<String> = state.select.selection.iter().cloned().collect();
        if let Some(name) = state.material.clone()
            && let Some(m) = materials.iter().find(|m| m.name == name)
        {
            if ui
                .add_enabled(
                    !selection.is_empty(),
                    egui::Button::new("Assign to the selected shapes"),
                )
                .clicked()
            {
                state.edit("material assigned", |scene| {
                    assign_material(scene, &selection, &name)
                });
            }
            let mut rgb = [m.base_color.r, m.base_color.g, m.base_color.b];
            ui.horizontal(|ui| {
                ui.label("Base colour");
                if ui.color_edit_button_srgb(&mut rgb).changed() {
                    let n = name.clone();
                    state.edit("colour", |scene| {
                        if let Some(m) = scene.materials.iter_mut().find(|m| m.name == n) {
                            (m.base_color.r, m.base_color.g, m.base_color.b) =
                                (rgb[0], rgb[1], rgb[2]);
                        }
                        Ok(())
                    });
                }
            });
            let effect_name = effect_label(&m.effect);
            egui::ComboBox::from_label("Effect")
                .selected_text(&effect_name)
                .show_ui(ui, |ui| {
                    for preset in &library {
                        if ui
                            .selectable_label(
                                effect_label(&preset.effect) == effect_name,
                                &preset.name,
                            )
                            .clicked()
                        {
                            let (n, e) = (name.clone(), preset.effect.clone());
                            state.edit("effect", |scene| super::commands::set_effect(scene, &n, e));
                        }
                    }
                });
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
                            let n = name.clone();
                            state.edit("effect parameter", |scene| {
                                super::commands::set_effect(scene, &n, effect)
                            });
                        }
                    }
                }
            }
            if ui.button("Save as new preset…").clicked() {
                state.dialog = Some(Dialog::SavePreset(format!(
                    "assets/materials/{name}.material.ron"
                )));
            }
        }
        ui.separator();
        ui.label("Library (click to add to the scene):");
        ui.horizontal_wrapped(|ui| {
            for preset in &library {
                if ui
                    .button(&preset.name)
                    .on_hover_text("Adds this material to the scene")
                    .clicked()
                {
                    let p = preset.clone();
                    let mut added = String::new();
                    state.edit("material added", |scene| {
                        let name = super::commands::unique_name(
                            &p.name,
                            scene.materials.iter().map(|m| m.name.as_str()),
                        );
                        scene.materials.push(MaterialDef {
                            name: name.clone(),
                            ..p
                        });
                        added = name;
                        Ok(())
                    });
                    if !added.is_empty() {
                        state.material = Some(added);
                    }
                }
            }
        });
    });
}

fn effect_label(effect: &Effect) -> String {
    match serde_json::to_value(effect) {
        Ok(serde_json::Value::String(s)) => s,
        Ok(serde_json::Value::Object(m)) => m.keys().next().cloned().unwrap_or_default(),
        _ => String::new(),
    }
}

fn light_section(ui: &mut egui::Ui, state: &mut EditorState) {
    ui.collapsing("Light", |ui| {
        let light = state.document.scene().light.clone();
        let (x, y, z) = light.direction;
        let length = (x * x + y * y + z * z).sqrt().max(1e-9);
        let (x, y, z) = (x / length, y / length, z / length);
        let size = 90.0;
        let (response, painter) = ui.allocate_painter(Vec2::splat(size), Sense::click_and_drag());
        let c = response.rect.center();
        let r = size * 0.45;
        painter.circle_filled(c, r, Color32::from_gray(70));
        let dot = c + Vec2::new(x as f32, -y as f32) * r;
        painter.circle_filled(
            dot,
            5.0,
            if z >= 0.0 {
                Color32::YELLOW
            } else {
                Color32::from_rgb(120, 100, 0)
            },
        );
        let response = response
            .on_hover_text("Drag: the light's direction (seen from the front; dim dot: behind)");
        if response.drag_started() {
            state.document.begin_gesture();
        }
        if (response.dragged() || response.clicked())
            && let Some(p) = response.interact_pointer_pos()
        {
            let d = (p - c) / r;
            let (dx, dy) = (
                f64::from(d.x).clamp(-1.0, 1.0),
                f64::from(-d.y).clamp(-1.0, 1.0),
            );
            let planar = (dx * dx + dy * dy).min(1.0);
            let dz = (1.0 - planar).sqrt() * if z >= 0.0 { 1.0 } else { -1.0 };
            state.edit("light", |scene| {
                scene.light.direction = (dx, dy, dz.max(if z >= 0.0 { 0.05 } else { -1.0 }));
                Ok(())
            });
        }
        if response.drag_stopped() {
            state.document.end_gesture();
        }
        let mut behind = z < 0.0;
        if ui.checkbox(&mut behind, "Behind the model").changed() {
            state.edit("light", |scene| {
                scene.light.direction.2 = -scene.light.direction.2;
                Ok(())
            });
        }
        let mut intensity = light.intensity;
        let slider = ui.add(egui::Slider::new(&mut intensity, 0.0..=3.0).text("intensity"));
        if slider.drag_started() {
            state.document.begin_gesture();
        }
        if slider.changed() {
            state.edit("light", |scene| {
                scene.light.intensity = intensity;
                Ok(())
            });
        }
        if slider.drag_stopped() {
            state.document.end_gesture();
        }
    });
}

fn to_model(framing: &Framing, rect: Rect, ppp: f64, p: Pos2) -> DVec2 {
    let q = DVec2::new(f64::from(p.x - rect.min.x), f64::from(p.y - rect.min.y)) * ppp;
    framing.to_model(q)
}

fn to_screen(framing: &Framing, rect: Rect, ppp: f64, p: DVec2) -> Pos2 {
    let q = framing.to_pixel(p) / ppp;
    Pos2::new(rect.min.x + q.x as f32, rect.min.y + q.y as f32)
}

fn viewport_input(
    ctx: &egui::Context,
    response: &egui::Response,
    rect: Rect,
    ppp: f64,
    framing: Option<Framing>,
    state: &mut EditorState,
    orientations: &mut Query<&mut ModelOrientation>,
    cameras: &mut Query<&mut ModelCamera>,
) {
    let camera = state.camera.and_then(|c| cameras.get_mut(c).ok());
    if let Some(mut camera) = camera {
        if response.hovered() {
            let scroll = ctx.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                let zoom = (camera.zoom * 1.1f64.powf(f64::from(scroll) / 40.0)).clamp(0.1, 50.0);
                let pan = camera.pan * (zoom / camera.zoom);
                camera.zoom = zoom;
                camera.pan = pan;
            }
        }
        if response.dragged_by(egui::PointerButton::Secondary)
            || response.dragged_by(egui::PointerButton::Middle)
        {
            let d = response.drag_delta();
            camera.pan += DVec2::new(f64::from(d.x), -f64::from(d.y)) * ppp;
        }
    }
    let (Some(view), Some(framing)) = (state.editing_view.clone(), framing) else {
        // Not drawing: a left drag turns the model.
        if response.dragged_by(egui::PointerButton::Primary)
            && let Some(mut o) = state.root.and_then(|r| orientations.get_mut(r).ok())
        {
            let d = response.drag_delta();
            let pitch = (o.0.pitch + (f64::from(d.y) * DEGREES_PER_POINT).to_radians())
                .clamp(-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2);
            let yaw = o.0.yaw - (f64::from(d.x) * DEGREES_PER_POINT).to_radians();
            o.0 = Orientation { pitch, yaw }.normalized();
        }
        return;
    };
    let reach = GRAB_PIXELS * ppp / framing.pixels_per_unit;
    let pointer = ctx.input(|i| i.pointer.latest_pos());
    let Some(at) = pointer.map(|p| to_model(&framing, rect, ppp, p)) else {
        return;
    };
    let (pressed, released, shift) = ctx.input(|i| {
        (
            i.pointer.primary_pressed(),
            i.pointer.primary_released(),
            i.modifiers.shift,
        )
    });
    // A quick click can press and release within one frame: both count.
    let mut events = Vec::new();
    if pressed && response.hovered() {
        events.push(PointerEvent::Down { at, shift });
    } else if ctx.input(|i| i.pointer.is_moving()) {
        events.push(PointerEvent::Move { at });
    }
    if released {
        events.push(PointerEvent::Up { at });
    }
    if events.is_empty() {
        return;
    }
    let revision = state.document.revision();
    let picks = match state.picks.take() {
        Some(p) if p.0 == revision && p.1 == view => p,
        _ => (
            revision,
            view.clone(),
            pick_shapes(state.document.scene(), &view),
        ),
    };
    let shapes = &picks.2;
    for event in events {
        match state.tool {
            Tool::Select => state.select.pointer(event, shapes, reach),
            Tool::Move => {
                let EditorState {
                    mover,
                    document,
                    select,
                    ..
                } = state;
                mover.pointer(event, document, &view, &mut select.selection, shapes, reach);
            }
            Tool::Pen | Tool::Constraint(_) => {
                let outcome = state.pen.pointer(event, reach);
                finish_pen(state, outcome);
            }
        }
    }
    // Kept for the next event; stale once an edit raises the revision.
    state.picks = Some(picks);
}

/// Turns a finished pen drawing into a shape or a constraint.
fn finish_pen(state: &mut EditorState, outcome: PenOutcome) {
    let (PenOutcome::Finished(path), Some(view)) = (outcome, state.editing_view.clone()) else {
        return;
    };
    match state.tool {
        Tool::Constraint(kind) => {
            let Some(shape) = state.select.selection.iter().next().cloned() else {
                state.message = "select the shape the constraint goes in first".into();
                return;
            };
            // Closed curves bump or dent, open ones ridge or valley.
            let kind = match (kind, path.closed) {
                (ConstraintKind::Ridge | ConstraintKind::Valley, true) => ConstraintKind::Bump,
                (ConstraintKind::Bump | ConstraintKind::Dent, false) => ConstraintKind::Ridge,
                (k, _) => k,
            };
            state.edit(&format!("{kind:?} added to {shape}"), |scene| {
                add_constraint(scene, &shape, &view, kind, &path)
            });
        }
        _ => {
            let material = state.material.clone();
            let mut name = String::new();
            state.edit("shape drawn", |scene| {
                name = add_shape(scene, &view, &path, material.as_deref())?;
                Ok(())
            });
            if !name.is_empty() {
                state.select.selection = [name].into();
            }
        }
    }
}

fn overlays(ctx: &egui::Context, rect: Rect, ppp: f64, framing: &Framing, state: &EditorState) {
    let painter = ctx
        .layer_painter(egui::LayerId::new(
            egui::Order::Foreground,
            egui::Id::new("overlay"),
        ))
        .with_clip_rect(rect);
    let screen = |p: DVec2| to_screen(framing, rect, ppp, p);
    let Some(view) = &state.editing_view else {
        return;
    };
    let blue = Color32::from_rgb(40, 120, 255);
    for name in &state.select.selection {
        let Some(path) = contour(state.document.scene(), name, view) else {
            continue;
        };
        if let Ok(sampled) = sample_contour(&path, 200) {
            let mut points: Vec<Pos2> = sampled.points.iter().map(|&p| screen(p)).collect();
            if path.closed
                && let Some(&first) = points.first()
            {
                points.push(first);
            }
            painter.add(egui::Shape::line(points, Stroke::new(1.5, blue)));
        }
        if matches!(state.tool, Tool::Move) {
            let all = grips(&path);
            for (grip, at) in &all {
                let p = screen(*at);
                match grip {
                    super::path_edit::Grip::Anchor(_) => {
                        painter.rect_filled(
                            Rect::from_center_size(p, Vec2::splat(6.0)),
                            0.0,
                            Color32::WHITE,
                        );
                        painter.rect_stroke(
                            Rect::from_center_size(p, Vec2::splat(6.0)),
                            0.0,
                            Stroke::new(1.0, blue),
                            egui::StrokeKind::Middle,
                        );
                    }
                    super::path_edit::Grip::In(i) | super::path_edit::Grip::Out(i) => {
                        if let Some(a) = super::path_edit::grip_position(
                            &path,
                            super::path_edit::Grip::Anchor(*i),
                        ) {
                            painter.line_segment([screen(a), p], Stroke::new(1.0, blue));
                        }
                        painter.circle_filled(p, 3.0, blue);
                    }
                }
            }
        }
    }
    if let Some(preview) = state.pen.preview(false)
        && let Ok(sampled) = sample_contour(&preview, 200)
    {
        let points: Vec<Pos2> = sampled.points.iter().map(|&p| screen(p)).collect();
        painter.add(egui::Shape::line(
            points,
            Stroke::new(1.5, Color32::from_rgb(255, 120, 0)),
        ));
    }
    for node in state.pen.nodes() {
        painter.circle_filled(screen(node.anchor), 3.5, Color32::from_rgb(255, 120, 0));
    }
    if let Some((a, b)) = state.select.rubber_band {
        let r = Rect::from_two_pos(screen(a), screen(b));
        painter.rect_stroke(r, 0.0, Stroke::new(1.0, blue), egui::StrokeKind::Middle);
    }
}

/// Which text dialog is open.
#[derive(Clone, Copy, PartialEq)]
enum PathDialog {
    Open,
    SaveAs,
    SavePreset,
}

fn dialogs(ctx: &egui::Context, state: &mut EditorState) {
    let Some(dialog) = state.dialog.clone() else {
        return;
    };
    egui::Modal::new(egui::Id::new("dialog")).show(ctx, |ui| {
        let (kind, mut path) = match dialog {
            Dialog::Open(p) => (PathDialog::Open, p),
            Dialog::SaveAs(p) => (PathDialog::SaveAs, p),
            Dialog::SavePreset(p) => (PathDialog::SavePreset, p),
            Dialog::Discard(then) => {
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
                return;
            }
            Dialog::Recover(copy) => {
                ui.heading("Recover unsaved work?");
                ui.label("An autosaved copy of this scene is newer than the file (Relief was not closed normally).");
                ui.horizontal(|ui| {
                    if ui.button("Recover").clicked() {
                        state.dialog = None;
                        let scene = (*copy).clone();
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
                return;
            }
        };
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
            .horizontal(|ui| (ui.button("OK").clicked() || enter, ui.button("Cancel").clicked() || escape))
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
    });
}

fn save_preset(state: &mut EditorState, path: &std::path::Path) {
    let Some(name) = state.material.clone() else {
        return;
    };
    let Some(m) = state
        .document
        .scene()
        .materials
        .iter()
        .find(|m| m.name == name)
    else {
        return;
    };
    if let Some(folder) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
        let _ = std::fs::create_dir_all(folder);
    }
    let text = ron::ser::to_string_pretty(m, ron::ser::PrettyConfig::new().struct_names(false));
    let result = text.map_err(|e| e.to_string()).and_then(|t| {
        crate::scene::file::write_atomically(path, format!("{t}\n").as_bytes())
            .map_err(|e| e.to_string())
    });
    state.library = None;
    state.message = match result {
        Ok(()) => format!("preset written to {}", path.display()),
        Err(e) => format!("{}: {e}", path.display()),
    };
}
