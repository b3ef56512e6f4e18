//! The Rules section: the Overlap and Visibility tools of Rivers et al.
//! §4.2–4.3. With shapes selected, add "A over B", "shown here" or "hidden
//! here" in a square region around the current orientation, or a
//! complementary set; the list selects a rule, whose region the pitch–yaw
//! map then shows and edits ([`crate::editor::key_views::map_panel`]);
//! each rule can hold everywhere or be deleted. Every change is one undo step.

use crate::editor::rules::commands::{
    RuleRef, add_complementary, add_overlap, add_visibility, delete_complementary, delete_rule,
    set_region_everywhere,
};
use crate::editor::state::EditorState;
use crate::math::orientation::Orientation;
use crate::scene::SceneDef;
use crate::scene::format::{RegionDef, VisibilityDef};
use bevy_egui::egui;

/// A rule's region as its row says it.
fn region_label(region: &RegionDef) -> String {
    match region {
        RegionDef::Everywhere => "everywhere".into(),
        RegionDef::Polygon(v) => format!("{} vertices", v.len()),
    }
}

/// One overlap or visibility rule as the list shows it.
struct RuleRow {
    rule: RuleRef,
    label: String,
    everywhere: bool,
}

/// The section: the buttons adding rules for the selected shapes, the
/// rules (select one to edit its region on the map), the complementary sets.
pub fn rules_section(ui: &mut egui::Ui, state: &mut EditorState, current: Orientation) {
    ui.collapsing("Rules", |ui| {
        let selected: Vec<String> = state.selection.iter().cloned().collect();
        ui.horizontal_wrapped(|ui| {
            if let [a, b] = selected.as_slice() {
                overlap_buttons(ui, state, [a, b], current);
            }
            if !selected.is_empty() {
                visibility_buttons(ui, state, &selected, current);
            }
            if selected.len() >= 2
                && ui
                    .button("Complementary")
                    .on_hover_text("Exactly one of the selected shapes shows at every orientation (give each a Shown region)")
                    .clicked()
            {
                state.edit("complementary set added", |scene| {
                    add_complementary(scene, &selected)
                });
            }
        });
        if selected.is_empty() {
            ui.label("Select shapes to add rules.");
        }
        let sets: Vec<String> = state
            .document
            .scene()
            .complementary
            .iter()
            .map(|s| s.join(" | "))
            .collect();
        for row in rule_rows(state.document.scene()) {
            rule_row(ui, state, row, current);
        }
        for (i, label) in sets.into_iter().enumerate() {
            ui.horizontal(|ui| {
                ui.label(format!("one of {label}"));
                if ui.small_button("×").on_hover_text("Delete the set").clicked() {
                    state.edit("complementary set deleted", |scene| {
                        delete_complementary(scene, i)
                    });
                }
            });
        }
    });
}

/// "A over B" and "B over A" for the two selected shapes; the rule made
/// is selected.
fn overlap_buttons(
    ui: &mut egui::Ui,
    state: &mut EditorState,
    [a, b]: [&String; 2],
    current: Orientation,
) {
    for (above, below) in [(a, b), (b, a)] {
        if ui
            .button(format!("{above} over {below}"))
            .on_hover_text("Overlap tool: this one drawn over that one around the current orientation (edit the region on the map)")
            .clicked()
        {
            let mut made = None;
            state.edit("overlap rule added", |scene| {
                made = Some(add_overlap(scene, above, below, current)?);
                Ok(())
            });
            if made.is_some() {
                state.rule = made;
            }
        }
    }
}

/// Show here and Hide here for each selected shape, in one undo step; the
/// last rule made is selected.
fn visibility_buttons(
    ui: &mut egui::Ui,
    state: &mut EditorState,
    selected: &[String],
    current: Orientation,
) {
    for (label, shown, hint) in [
        (
            "Show here",
            true,
            "Visibility tool: shown exactly in a region around the current orientation",
        ),
        (
            "Hide here",
            false,
            "Visibility tool: hidden in a region around the current orientation",
        ),
    ] {
        if ui.button(label).on_hover_text(hint).clicked() {
            let mut made = None;
            state.edit("visibility rule added", |scene| {
                for name in selected {
                    made = Some(add_visibility(scene, name, shown, current)?);
                }
                Ok(())
            });
            if made.is_some() {
                state.rule = made;
            }
        }
    }
}

/// The scene's overlap rules, then its visibility rules, as rows.
fn rule_rows(scene: &SceneDef) -> Vec<RuleRow> {
    let mut rows = Vec::new();
    for (i, o) in scene.overlaps.iter().enumerate() {
        rows.push(RuleRow {
            rule: RuleRef::Overlap(i),
            label: format!("{} over {} — {}", o.above, o.below, region_label(&o.region)),
            everywhere: o.region == RegionDef::Everywhere,
        });
    }
    for (i, v) in scene.visibility.iter().enumerate() {
        let (what, target, region) = match v {
            VisibilityDef::Shown { target, region } => ("shown", target, region),
            VisibilityDef::Hidden { target, region } => ("hidden", target, region),
        };
        rows.push(RuleRow {
            rule: RuleRef::Visibility(i),
            label: format!("{target} {what} — {}", region_label(region)),
            everywhere: *region == RegionDef::Everywhere,
        });
    }
    rows
}

/// One rule's row: select it (again: none), everywhere or a region, delete.
fn rule_row(ui: &mut egui::Ui, state: &mut EditorState, row: RuleRow, current: Orientation) {
    let rule = row.rule;
    ui.horizontal(|ui| {
        let selected = state.rule == Some(rule);
        if ui
            .selectable_label(selected, row.label)
            .on_hover_text("Show and edit its region on the map")
            .clicked()
        {
            state.rule = if selected { None } else { Some(rule) };
        }
        let mut all = row.everywhere;
        if ui
            .checkbox(&mut all, "everywhere")
            .on_hover_text(
                "Hold at every orientation (off: a region around the current orientation)",
            )
            .changed()
        {
            state.edit("rule region", |scene| {
                set_region_everywhere(scene, rule, all, current)
            });
        }
        if ui
            .small_button("×")
            .on_hover_text("Delete the rule")
            .clicked()
        {
            state.edit("rule deleted", |scene| delete_rule(scene, rule));
            state.rule = None;
        }
    });
}
