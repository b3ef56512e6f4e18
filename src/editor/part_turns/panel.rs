//! The Parts section: the scene's parts as a tree (click one to select it;
//! a shape selected elsewhere selects its innermost part), and the
//! selected part's turn — pitch, yaw and roll as drag values, each drag or
//! typed value one undo step (a keyed part's: its pose at the playhead,
//! see [`crate::editor::part_turns::editing`]) —, its pivot (given, or the model's
//! default, shown; dragging a coordinate gives it), Reset turn, Reset
//! pivot and Key turn.

use crate::editor::actions::Action;
use crate::editor::part_turns::commands::{
    TurnAngles, angle_name, is_turn_keyed, parent_part, part_lag, part_pivot,
};
use crate::editor::state::{EditorState, Tool};
use crate::editor::ui::shortcuts::shortcut;
use crate::math::DVec3;
use crate::scene::format::MAX_TURN_LAG;
use bevy_egui::egui;
use egui::Color32;

/// Runs a drag value's gesture: its drag is one undo step, a typed value one edit.
fn gesture(
    state: &mut EditorState,
    response: &egui::Response,
    edit: impl FnOnce(&mut EditorState),
) {
    if response.drag_started() {
        state.document.begin_gesture();
    }
    if response.changed() {
        edit(state);
    }
    if response.drag_stopped() {
        state.document.end_gesture();
    }
}

/// How deep `part` sits among the parts (0: at the model's top level).
fn depth(state: &EditorState, part: &str) -> usize {
    let scene = state.document.scene();
    let mut at = parent_part(scene, part);
    let mut depth = 0;
    while let Some(p) = at
        && depth <= scene.parts.len()
    {
        depth += 1;
        at = parent_part(scene, p);
    }
    depth
}

/// The parts, indented by their nesting; a click selects.
fn part_tree(ui: &mut egui::Ui, state: &mut EditorState) {
    let parts = state.document.scene().parts.clone();
    for part in &parts {
        let indent = depth(state, part);
        ui.horizontal(|ui| {
            ui.add_space(14.0 * indent as f32);
            let name = part.rsplit('/').next().unwrap_or(part);
            let selected = state.parts.selected.as_deref() == Some(part.as_str());
            let scene = state.document.scene();
            let mark = if is_turn_keyed(scene, part) {
                "keyed"
            } else if scene.turns.iter().any(|t| t.part == *part) {
                "turned"
            } else {
                ""
            };
            let hint =
                format!("{part} (keyed: the timeline keys its turn; turned: turned in the scene)");
            if ui
                .selectable_label(selected, name)
                .on_hover_text(hint)
                .clicked()
            {
                state.select_part(Some(part));
            }
            ui.weak(mark);
        });
    }
}

/// The selected part's pitch, yaw and roll.
fn angles(ui: &mut egui::Ui, state: &mut EditorState, part: &str, time: f64) {
    let shown = state.shown_turn(part, time);
    ui.horizontal(|ui| {
        for angle in TurnAngles::ANGLES {
            let mut value = shown.get(angle);
            ui.label(angle_name(angle));
            let response = ui.add(
                egui::DragValue::new(&mut value)
                    .speed(0.5)
                    .suffix("°")
                    .fixed_decimals(1),
            );
            gesture(state, &response, |state| {
                let now = state.shown_turn(part, time);
                state.turn_part(part, now.with(angle, value));
            });
        }
    });
    if is_turn_keyed(state.document.scene(), part) {
        let posed = state.parts.poses.contains_key(part);
        let text = if posed {
            format!(
                "posed at {time:.2} s, not keyed yet: Key turn keys it, moving the playhead drops it"
            )
        } else {
            format!("keyed: the turn at {time:.2} s")
        };
        let colour = if posed {
            Color32::from_rgb(240, 160, 40)
        } else {
            Color32::from_gray(160)
        };
        ui.colored_label(colour, text);
    }
}

/// The selected part's pivot: three coordinates (the default's, shown, until one is set).
fn pivot(ui: &mut egui::Ui, state: &mut EditorState, part: &str) {
    let given = part_pivot(state.document.scene(), part).is_some();
    let found = state.part_pivot(part);
    ui.horizontal(|ui| {
        ui.label("pivot").on_hover_text(
            "Where the part meets its parent, model space; by default where its drawings \
             meet its parent's other shapes in the key views (a head's neck, an arm's shoulder)",
        );
        match found {
            Ok((p, _)) => {
                let mut xyz = [p.x, p.y, p.z];
                for i in 0..3 {
                    let response = ui.add(
                        egui::DragValue::new(&mut xyz[i])
                            .speed(0.005)
                            .fixed_decimals(3),
                    );
                    gesture(state, &response, |state| {
                        state.set_pivot(part, Some(DVec3::from_array(xyz)));
                    });
                }
                if !given {
                    ui.weak("(default)");
                }
            }
            Err(why) => {
                ui.colored_label(Color32::from_rgb(230, 90, 70), why);
            }
        }
    });
}

/// The selected part's follow-through on the timeline: the seconds it
/// trails its parent's turn by (one undo step a drag).
fn lag(ui: &mut egui::Ui, state: &mut EditorState, part: &str) {
    let mut seconds = part_lag(state.document.scene(), part);
    ui.horizontal(|ui| {
        ui.label("lag").on_hover_text(
            "Follow-through: on the timeline the part trails its parent's turn (and its \
             own keys) by this many seconds, as a critically damped spring; 0: none",
        );
        let response = ui.add(
            egui::DragValue::new(&mut seconds)
                .range(0.0..=MAX_TURN_LAG)
                .speed(0.01)
                .suffix(" s")
                .fixed_decimals(2),
        );
        gesture(state, &response, |state| {
            state.set_lag(part, seconds);
        });
    });
}

/// The Parts section; `time` is the playhead's (for keyed parts and Key turn).
pub fn parts_section(ui: &mut egui::Ui, state: &mut EditorState, time: f64) {
    state.follow_selection();
    ui.collapsing("Parts", |ui| {
        if state.document.scene().parts.is_empty() {
            ui.label("No parts: group shapes into one (Shapes, Group) to turn it.");
            return;
        }
        part_tree(ui, state);
        ui.separator();
        match state.part_to_turn() {
            Ok(part) => {
                ui.strong(&part);
                angles(ui, state, &part, time);
                pivot(ui, state, &part);
                lag(ui, state, &part);
                ui.horizontal_wrapped(|ui| {
                    if ui
                        .button("Reset turn")
                        .on_hover_text("No turn relative to its parent")
                        .clicked()
                    {
                        state.reset_turn(&part);
                    }
                    let given = part_pivot(state.document.scene(), &part).is_some();
                    if ui
                        .add_enabled(given, egui::Button::new("Reset pivot (default)"))
                        .on_hover_text("Back to the model's default pivot")
                        .clicked()
                    {
                        state.set_pivot(&part, None);
                    }
                    if ui
                        .button("Key turn")
                        .on_hover_text(format!(
                            "Key its pitch, yaw and roll at the playhead ({time:.2} s)"
                        ))
                        .clicked()
                    {
                        state.key_turn(time);
                    }
                });
                if state.tool != Tool::TurnPart {
                    ui.weak(format!(
                        "Turn part ({}) turns it in the viewport",
                        shortcut(Action::UseTool(Tool::TurnPart))
                    ));
                }
            }
            Err(why) => {
                ui.label(why);
            }
        }
        if let Some(error) = &state.parts.error {
            ui.colored_label(Color32::from_rgb(230, 90, 70), error);
        }
    });
}
