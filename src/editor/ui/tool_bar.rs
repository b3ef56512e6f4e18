//! The tool bar: select, move, pen, constraint (with its kind) and turn
//! part, and whether a key view is being drawn in or the model turned.

use crate::editor::actions::Action;
use crate::editor::state::{EditorState, Tool};
use crate::editor::ui::shortcuts::shortcut;
use crate::scene::format::ConstraintKind;
use bevy_egui::egui;

/// The tool bar: the tools, the constraint kinds, and what is edited.
pub fn tool_bar(ui: &mut egui::Ui, state: &mut EditorState) {
    ui.vertical(|ui| {
        let tools = [
            (Tool::Select, "Select", "click, Shift-click, drag a box"),
            (Tool::Move, "Move", "drag shapes, anchors and handles; Escape puts a drag back"),
            (Tool::Pen, "Pen", "click for corners, drag for smooth nodes; click the first node to close, Enter to finish an open curve, Escape to drop"),
        ];
        for (tool, name, tip) in tools {
            let tip = format!("{}: {tip}", shortcut(Action::UseTool(tool)));
            if ui.selectable_label(state.tool == tool, name).on_hover_text(tip).clicked() {
                state.tool = tool;
            }
        }
        let is_constraint = matches!(state.tool, Tool::Constraint(_));
        if ui
            .selectable_label(is_constraint, "Constraint")
            .on_hover_text(format!(
                "{}: draw a ridge or valley (open) or a bump or dent (closed) inside the selected shape",
                shortcut(Action::CONSTRAINT_TOOL)
            ))
            .clicked()
        {
            state.tool = Tool::Constraint(ConstraintKind::Ridge);
        }
        if let Tool::Constraint(kind) = &mut state.tool {
            for k in [ConstraintKind::Ridge, ConstraintKind::Valley, ConstraintKind::Bump, ConstraintKind::Dent] {
                ui.radio_value(kind, k, format!("{k:?}"));
            }
        }
        let tip = format!(
            "{}: drag to turn the selected part (across: yaw, up and down: pitch; Shift: roll about its pivot); drag the ring to move its pivot; click a shape of another part to turn that; Escape puts a drag back",
            shortcut(Action::UseTool(Tool::TurnPart))
        );
        if ui.selectable_label(state.tool == Tool::TurnPart, "Turn part").on_hover_text(tip).clicked() {
            state.tool = Tool::TurnPart;
        }
        ui.separator();
        match &state.editing_view {
            _ if state.tool == Tool::TurnPart => {
                let part = state.parts.selected.as_deref().unwrap_or("no part");
                ui.label(format!("Turning\n{part}"));
            }
            Some(v) => {
                ui.label(format!("Drawing in\n“{v}”"));
            }
            None => {
                ui.label("Turning\n(edit a key view\nto draw)");
            }
        }
    });
}
