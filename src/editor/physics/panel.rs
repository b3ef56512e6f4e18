//! The Physics section: the scene's drivers, each with its kind, its
//! numbers as drag values (a drag or a typed value one undo step), its map
//! and limits, and Remove; "Add pendulum" hangs one from the selected
//! part's pivot, swinging its roll. Playing the timeline previews them.

use super::commands::{
    DriverNumber, add_pendulum, remove_driver, set_kind, set_limits, set_map, set_number,
};
use crate::editor::state::EditorState;
use crate::scene::format::{PhysicsDef, PhysicsKind, PhysicsMap};
use bevy_egui::egui;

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

/// How fast a number moves per pixel dragged.
fn speed(number: DriverNumber) -> f64 {
    match number {
        DriverNumber::Length => 0.005,
        DriverNumber::Gravity => 0.1,
        DriverNumber::RestAngle => 1.0,
        _ => 0.01,
    }
}

/// One driver's controls.
fn driver(ui: &mut egui::Ui, state: &mut EditorState, def: &PhysicsDef) {
    let name = def.name.clone();
    ui.horizontal(|ui| {
        for (kind, label) in [
            (PhysicsKind::Pendulum, "pendulum"),
            (PhysicsKind::SpringPendulum, "spring"),
        ] {
            if ui.selectable_label(def.kind == kind, label).clicked() && def.kind != kind {
                state.edit("physics kind", |s| set_kind(s, &name, kind));
            }
        }
    });
    for number in DriverNumber::ALL {
        let spring_only = matches!(
            number,
            DriverNumber::Frequency | DriverNumber::LengthDamping
        );
        if spring_only && def.kind != PhysicsKind::SpringPendulum {
            continue;
        }
        let mut value = number.get(def);
        ui.horizontal(|ui| {
            ui.label(number.label());
            let response = ui.add(egui::DragValue::new(&mut value).speed(speed(number)));
            gesture(state, &response, |state| {
                state.edit("tune physics", |s| set_number(s, &name, number, value));
            });
        });
    }
    ui.horizontal(|ui| {
        ui.label("read by");
        for (map, label) in [
            (PhysicsMap::Angle, "angle"),
            (PhysicsMap::X, "x"),
            (PhysicsMap::Y, "y"),
        ] {
            if ui.selectable_label(def.map == map, label).clicked() && def.map != map {
                state.edit("physics map", |s| set_map(s, &name, map));
            }
        }
    });
    limits(ui, state, def);
    if ui
        .button("Remove")
        .on_hover_text("Take the driver out of the scene")
        .clicked()
    {
        state.edit("remove physics driver", |s| remove_driver(s, &name));
    }
}

/// The driver's angle limits: a check box, then least and most.
fn limits(ui: &mut egui::Ui, state: &mut EditorState, def: &PhysicsDef) {
    let name = def.name.clone();
    ui.horizontal(|ui| {
        let mut limited = def.limits.is_some();
        if ui
            .checkbox(&mut limited, "limits °")
            .on_hover_text("Stop the swing this far from the rest angle")
            .changed()
        {
            let limits = limited.then_some((-60.0, 60.0));
            state.edit("physics limits", |s| set_limits(s, &name, limits));
        }
        if let Some((mut lo, mut hi)) = def.limits {
            let low = ui.add(egui::DragValue::new(&mut lo).speed(1.0).range(-180.0..=0.0));
            let high = ui.add(egui::DragValue::new(&mut hi).speed(1.0).range(0.0..=180.0));
            for response in [low, high] {
                gesture(state, &response, |state| {
                    state.edit("physics limits", |s| set_limits(s, &name, Some((lo, hi))));
                });
            }
        }
    });
}

/// The Physics section of the side panel.
pub fn physics_section(ui: &mut egui::Ui, state: &mut EditorState) {
    ui.collapsing("Physics", |ui| {
        let drivers = state.document.scene().physics.clone();
        if drivers.is_empty() {
            ui.weak("No drivers: select a part and add a pendulum to swing it.");
        }
        for def in &drivers {
            egui::CollapsingHeader::new(&def.name)
                .id_salt(("physics driver", &def.name))
                .show(ui, |ui| driver(ui, state, def));
        }
        ui.separator();
        match state.parts.selected.clone() {
            Some(part) => {
                if ui
                    .button(format!("Add pendulum to {part}"))
                    .on_hover_text(
                        "Hang a pendulum from the part's pivot; it swings the part's roll",
                    )
                    .clicked()
                {
                    let mut added = None;
                    state.edit("add physics driver", |s| {
                        added = Some(add_pendulum(s, &part)?);
                        Ok(())
                    });
                    if let Some(name) = added {
                        state.message = format!("added {name}: play the timeline to see it swing");
                    }
                }
            }
            None => {
                ui.weak("Select a part (Parts) to add a pendulum to it.");
            }
        }
    });
}
