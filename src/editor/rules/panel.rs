//! The Rules section: the Overlap and Visibility tools of Rivers et al.
//! §4.2–4.3. With shapes selected, add "A over B", "shown here" or "hidden
//! here" in a square region around the current orientation, or a
//! complementary set; the list selects a rule, whose region the pitch–yaw
//! map then shows and edits ([`crate::editor::key_views::map_panel`]); each rule can hold
//! everywhere or be deleted. Every change is one undo step.

use crate::editor::rules::commands::{
    RuleRef, add_complementary, add_overlap, add_visibility, delete_complementary, delete_rule,
    set_region_everywhere,
};
use crate::editor::state::EditorState;
use crate::math::orientation::Orientation;
use crate::scene::format::{RegionDef, VisibilityDef};
use bevy_egui::egui;

fn region_label(region: &RegionDef) -> String {
    match region {
        RegionDef::Everywhere => "everywhere".into(),
        RegionDef::Polygon(v) => format!("{} vertices", v.len()),
    }
}

/// The section.
pub fn rules_section(ui: &mut egui::Ui, state: &mut EditorState, current: Orientation) {
    ui.collapsing("Rules", |ui| {
        let selected: Vec<String> = state.selection.iter().cloned().collect();
        ui.horizontal_wrapped(|ui| {
            if let [a, b] = selected.as_slice() {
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
            if !selected.is_empty() {
                for (label, shown, hint) in [
                    ("Show here", true, "Visibility tool: shown exactly in a region around the current orientation"),
                    ("Hide here", false, "Visibility tool: hidden in a region around the current orientation"),
                ] {
                    if ui.button(label).on_hover_text(hint).clicked() {
                        let mut made = None;
                        state.edit("visibility rule added", |scene| {
                            for name in &selected {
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
        let scene = state.document.scene();
        let mut rows: Vec<(RuleRef, String, bool)> = Vec::new();
        for (i, o) in scene.overlaps.iter().enumerate() {
            rows.push((
                RuleRef::Overlap(i),
                format!("{} over {} — {}", o.above, o.below, region_label(&o.region)),
                o.region == RegionDef::Everywhere,
            ));
        }
        for (i, v) in scene.visibility.iter().enumerate() {
            let (what, target, region) = match v {
                VisibilityDef::Shown { target, region } => ("shown", target, region),
                VisibilityDef::Hidden { target, region } => ("hidden", target, region),
            };
            rows.push((
                RuleRef::Visibility(i),
                format!("{target} {what} — {}", region_label(region)),
                *region == RegionDef::Everywhere,
            ));
        }
        let sets: Vec<String> = scene.complementary.iter().map(|s| s.join(" | ")).collect();
        for (rule, label, everywhere) in rows {
            ui.horizontal(|ui| {
                let selected = state.rule == Some(rule);
                if ui
                    .selectable_label(selected, label)
                    .on_hover_text("Show and edit its region on the map")
                    .clicked()
                {
                    state.rule = if selected { None } else { Some(rule) };
                }
                let mut all = everywhere;
                if ui
                    .checkbox(&mut all, "everywhere")
                    .on_hover_text("Hold at every orientation (off: a region around the current orientation)")
                    .changed()
                {
                    state.edit("rule region", |scene| {
                        set_region_everywhere(scene, rule, all, current)
                    });
                }
                if ui.small_button("×").on_hover_text("Delete the rule").clicked() {
                    state.edit("rule deleted", |scene| delete_rule(scene, rule));
                    state.rule = None;
                }
            });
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
