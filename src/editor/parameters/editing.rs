//! The expression parameters in the editor: the values the model stands
//! at (a view state, as the orientation is: kept in the editor's state by
//! name, so that they outlive a respawn, and written into the model's
//! [`ModelParameters`] by [`pose_parameters`]), what the tools edit there
//! ([`EditTarget`]), and the Parameters panel's edits, each one undo step,
//! their refusals kept for the panel to show.

use crate::editor::edit_error::EditError;
use crate::editor::parameters::commands::{
    add_parameter, delete_parameter, key_parameter, parameter, parse_keys, rename_parameter,
    set_parameter_keys, set_parameter_range,
};
use crate::editor::parameters::target::{EditTarget, at_text, edit_target};
use crate::editor::state::EditorState;
use crate::model::ModelParameters;
use crate::scene::SceneDef;
use crate::scene::ordered_map::OrderedMap;
use crate::timeline::sample_parameters;
use crate::view::SceneTime;
use bevy::prelude::*;

impl EditorState {
    /// The value parameter `name` stands at (its rest when not set).
    pub fn parameter_value(&self, name: &str) -> f64 {
        match (
            self.parameter_values.get(name),
            parameter(self.document.scene(), name),
        ) {
            (Some(&v), Some(p)) => v.clamp(p.min, p.max),
            (Some(&v), None) => v,
            (None, Some(p)) => p.rest,
            (None, None) => 0.0,
        }
    }

    /// Puts parameter `name` at `value` (the model follows; no undo step).
    pub fn set_parameter_value(&mut self, name: &str, value: f64) {
        if value.is_finite() {
            self.parameter_values.insert(name.to_string(), value);
        }
    }

    /// What the tools edit at the parameters' values.
    pub fn edit_target(&self) -> EditTarget {
        edit_target(self.document.scene(), |name| {
            self.parameter_values.get(name).copied()
        })
    }

    /// Puts the parameters at variant target `at` (those it names on their
    /// key values, the others at rest), or all at rest (`None`): the tools
    /// then edit there (no undo: a view state).
    pub fn set_edit_target(&mut self, at: Option<&OrderedMap<f64>>) {
        let values: Vec<(String, f64)> = self
            .document
            .scene()
            .parameters
            .iter()
            .map(|p| {
                let v = at.and_then(|at| at.get(&p.name)).copied();
                (p.name.clone(), v.unwrap_or(p.rest))
            })
            .collect();
        for (name, value) in values {
            self.set_parameter_value(&name, value);
        }
        self.message = match at {
            Some(at) => format!("editing the variants at {}", at_text(at)),
            None => "editing the rest drawings".into(),
        };
    }

    /// Applies a Parameters panel edit as one undo step: the status bar
    /// says what was done, a refusal is kept for the panel too, by the row
    /// of parameter `row` (`None`: the Add row).
    pub fn edit_parameters(
        &mut self,
        row: Option<&str>,
        what: &str,
        edit: impl FnOnce(&mut SceneDef) -> Result<(), EditError>,
    ) -> bool {
        match self.document.apply(edit) {
            Ok(()) => {
                self.message = what.to_string();
                self.parameter_error = None;
                self.parameter_error_row = None;
                true
            }
            Err(e) => {
                self.refuse_parameter_edit(row, what, e.to_string());
                false
            }
        }
    }

    /// Says in the status bar and the Parameters panel (by the row of
    /// parameter `row`, or the Add row) why `what` was not done.
    pub fn refuse_parameter_edit(&mut self, row: Option<&str>, what: &str, why: String) {
        self.message = format!("{what}: {why}");
        self.parameter_error = Some(why);
        self.parameter_error_row = row.map(str::to_string);
    }

    /// Adds a parameter called `name` (empty: a free `param` name), at rest.
    pub fn add_parameter(&mut self, name: &str) -> Option<String> {
        let mut added = String::new();
        let done = self.edit_parameters(None, "add parameter", |scene| {
            added = add_parameter(scene, name)?;
            Ok(())
        });
        done.then(|| {
            self.parameter_values.remove(&added);
            self.message = format!("parameter {added} added");
            added
        })
    }

    /// Renames a parameter (its variants and timeline track with it); its value goes along.
    pub fn rename_parameter(&mut self, old: &str, new: &str) -> bool {
        let new = new.trim().to_string();
        let done = self.edit_parameters(
            Some(old),
            &format!("rename parameter {old} to {new}"),
            |scene| rename_parameter(scene, old, &new),
        );
        if done && let Some(&v) = self.parameter_values.get(old) {
            // Kept under the old name too, for an undo.
            self.parameter_values.insert(new, v);
        }
        done
    }

    /// Sets a parameter's min, max and rest.
    pub fn set_parameter_range(&mut self, name: &str, min: f64, max: f64, rest: f64) -> bool {
        self.edit_parameters(
            Some(name),
            &format!("{name}'s range [{min}, {max}], rest {rest}"),
            |scene| set_parameter_range(scene, name, min, max, rest),
        )
    }

    /// Sets a parameter's key values from text (`1, -1`); the variants at
    /// a key dropped go with it.
    pub fn set_parameter_keys(&mut self, name: &str, text: &str) -> bool {
        let keys = match parse_keys(text) {
            Ok(keys) => keys,
            Err(e) => {
                self.refuse_parameter_edit(Some(name), &format!("{name}'s keys"), e.to_string());
                return false;
            }
        };
        let mut dropped = 0;
        let done = self.edit_parameters(Some(name), &format!("{name}'s keys"), |scene| {
            dropped = set_parameter_keys(scene, name, &keys)?;
            Ok(())
        });
        if done && dropped > 0 {
            self.message =
                format!("{name}'s keys: {dropped} variant drawings dropped with their key");
        }
        done
    }

    /// Deletes a parameter with its variants and timeline track.
    pub fn delete_parameter(&mut self, name: &str) -> bool {
        self.edit_parameters(Some(name), &format!("parameter {name} deleted"), |scene| {
            delete_parameter(scene, name)
        })
    }

    /// Keys at `time` the parameter `only`, or every parameter off rest
    /// (one undo step).
    pub fn key_parameters(&mut self, time: f64, only: Option<&str>) -> bool {
        let scene = self.document.scene();
        let keyed: Vec<(String, f64)> = scene
            .parameters
            .iter()
            .filter(|p| only.is_none_or(|n| n == p.name))
            .map(|p| (p.name.clone(), self.parameter_value(&p.name)))
            .filter(|(name, v)| {
                only.is_some() || parameter(scene, name).is_some_and(|p| *v != p.rest)
            })
            .collect();
        if keyed.is_empty() {
            let why = match only {
                Some(name) => format!("there is no parameter called `{name}`"),
                None => "every parameter is at rest: nothing to key".into(),
            };
            self.refuse_parameter_edit(only, "key", why);
            return false;
        }
        let names: Vec<&str> = keyed.iter().map(|(n, _)| n.as_str()).collect();
        let what = format!("keyed {} at {time:.2} s", names.join(", "));
        self.edit_parameters(only, &what, |scene| {
            for (name, value) in &keyed {
                key_parameter(scene, name, time, *value)?;
            }
            Ok(())
        })
    }
}

/// Keeps the model's [`ModelParameters`] at the editor's values; while the
/// scene time moves (playing, a scrub) the timeline's keyed values become
/// the editor's, and a parameter the editor has no value for takes the
/// model's.
pub fn pose_parameters(
    mut state: ResMut<EditorState>,
    time: Option<Res<SceneTime>>,
    mut models: Query<&mut ModelParameters>,
) {
    if let Some(time) = time.filter(|t| t.is_changed()) {
        let sampled: Vec<(String, f64)> =
            sample_parameters(&state.document.scene().timeline, time.0)
                .map(|(n, v)| (n.to_string(), v))
                .collect();
        for (name, value) in sampled {
            if state.parameter_values.get(&name) != Some(&value) {
                state.parameter_values.insert(name, value);
            }
        }
    }
    let Some(mut model) = state.shown.root.and_then(|r| models.get_mut(r).ok()) else {
        return;
    };
    for i in 0..model.names.len() {
        let Some(&v) = state.parameter_values.get(&model.names[i]) else {
            // One the editor has no value for yet (a new document, posed
            // by its timeline) stands where the model does.
            let name = model.names[i].clone();
            state.parameter_values.insert(name, model.values[i]);
            continue;
        };
        let (lo, hi) = model.ranges[i];
        let v = v.clamp(lo, hi);
        // Written only when it moves, so a still parameter re-poses nothing.
        if model.values[i] != v {
            model.values[i] = v;
        }
    }
}
