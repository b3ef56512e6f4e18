//! Expression parameters in the ECS: the values a model is posed at
//! ([`ModelParameters`], on the root, set by the timeline, a game or the
//! editor), the scene's declaration of them ([`SceneExpressions`]), and the
//! variant drawings ([`ShapeVariant`], children of a shape).

use crate::math::contour_path::ContourPath;
use crate::math::expression::Expressions;
use crate::math::orientation_space::VariantDrawing;
use crate::scene::format::ParameterDef;
use crate::scene::unknown_name::unknown_name;
use bevy::prelude::*;
use std::fmt;

/// A shape's drawing in one key view at one channel of the scene's
/// expressions (a child of the shape, beside its [`super::ShapeContour`]s).
#[derive(Component, Clone, Debug, PartialEq)]
pub struct ShapeVariant {
    /// Index of the key view it varies.
    pub view: usize,
    /// Its channel in the scene's [`Expressions`].
    pub channel: usize,
    /// The drawn path.
    pub path: ContourPath,
    /// Not shown at its values.
    pub hidden: bool,
}

/// The scene's parameters and the channels its variants use (on the root).
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct SceneExpressions {
    /// The parameters as declared (names, ranges, keys, key names).
    pub parameters: Vec<ParameterDef>,
    /// The same, as the pose reads them, with the channels.
    pub expressions: Expressions,
}

/// The value of every parameter of a model (on the root), in the scene's
/// order; set them by name with [`Self::set`]. A change re-poses only the
/// shapes the changed parameters move.
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct ModelParameters {
    /// Parameter names, in the scene's order.
    pub names: Vec<String>,
    /// Their values.
    pub values: Vec<f64>,
    /// Their ranges, (min, max).
    pub ranges: Vec<(f64, f64)>,
}

/// Why a parameter value was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum ParameterError {
    /// No parameter of that name.
    Unknown {
        /// The name asked for.
        name: String,
        /// The model's parameters.
        known: Vec<String>,
    },
    /// The value lies outside the parameter's range (or is not a number).
    OutOfRange {
        /// The parameter.
        name: String,
        /// The value asked for.
        value: f64,
        /// Its range.
        range: (f64, f64),
    },
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Unknown { name, known } => f.write_str(&unknown_name(
                "parameter",
                "parameters",
                name,
                known.iter().map(String::as_str),
            )),
            Self::OutOfRange { name, value, range } => write!(
                f,
                "parameter {name:?}: {value} lies outside its range [{}, {}]",
                range.0, range.1
            ),
        }
    }
}

impl std::error::Error for ParameterError {}

impl ModelParameters {
    /// Every parameter of `defs` at its rest value.
    pub fn at_rest(defs: &[ParameterDef]) -> Self {
        Self {
            names: defs.iter().map(|p| p.name.clone()).collect(),
            values: defs.iter().map(|p| p.rest).collect(),
            ranges: defs.iter().map(|p| (p.min, p.max)).collect(),
        }
    }

    /// The index of parameter `name`.
    pub fn index(&self, name: &str) -> Result<usize, ParameterError> {
        self.names
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| ParameterError::Unknown {
                name: name.to_string(),
                known: self.names.clone(),
            })
    }

    /// The value of parameter `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.index(name).ok().map(|i| self.values[i])
    }

    /// Sets parameter `name` to `value`, which must lie in its range.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ParameterError> {
        let i = self.index(name)?;
        let range = self.ranges[i];
        if !(range.0..=range.1).contains(&value) {
            return Err(ParameterError::OutOfRange {
                name: name.to_string(),
                value,
                range,
            });
        }
        self.values[i] = value;
        Ok(())
    }

    /// These values carried over to `defs`: a parameter of the same name
    /// keeps its value (clamped to its range), a new one starts at rest.
    pub fn carried_to(&self, defs: &[ParameterDef]) -> Self {
        let mut next = Self::at_rest(defs);
        for (i, def) in defs.iter().enumerate() {
            if let Some(v) = self.get(&def.name) {
                next.values[i] = v.clamp(def.min, def.max);
            }
        }
        next
    }
}

/// A shape's variant drawings, sampled and in correspondence with their
/// views' rest drawings (computed, beside [`super::SampledContours`]).
#[derive(Component, Clone, Debug, Default, PartialEq)]
pub struct SampledVariants(pub Vec<VariantDrawing>);

/// Gives every root with [`SceneExpressions`] the [`ModelParameters`] they
/// declare: added at rest, or carried over (same names keep their values)
/// when the declaration changed, as when an edit respawns the scene.
pub fn keep_parameters_declared(
    mut commands: Commands,
    roots: Query<(Entity, Ref<SceneExpressions>, Option<&ModelParameters>)>,
) {
    for (root, declared, current) in &roots {
        let names_match = current.is_some_and(|c| {
            c.names.len() == declared.parameters.len()
                && c.names
                    .iter()
                    .zip(&declared.parameters)
                    .all(|(n, p)| *n == p.name)
                && c.ranges
                    .iter()
                    .zip(&declared.parameters)
                    .all(|(r, p)| *r == (p.min, p.max))
        });
        if names_match {
            continue;
        }
        let next = match current {
            Some(current) => current.carried_to(&declared.parameters),
            None => ModelParameters::at_rest(&declared.parameters),
        };
        commands.entity(root).insert(next);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::ordered_map::OrderedMap;

    fn def(name: &str, min: f64, max: f64) -> ParameterDef {
        ParameterDef {
            name: name.into(),
            min,
            max,
            rest: 0.0,
            keys: vec![max],
            names: OrderedMap::default(),
        }
    }

    #[test]
    fn values_are_set_by_name_within_their_range_and_carried_over_by_name() {
        let mut p = ModelParameters::at_rest(&[def("blink", 0.0, 1.0), def("smile", -1.0, 1.0)]);
        assert_eq!(p.values, vec![0.0, 0.0]);
        p.set("smile", -0.5).unwrap();
        assert_eq!(p.get("smile"), Some(-0.5));
        let unknown = p.set("wink", 1.0).unwrap_err().to_string();
        assert_eq!(
            unknown,
            "unknown parameter \"wink\" (the scene's parameters: blink, smile)"
        );
        let out = p.set("blink", 2.0).unwrap_err().to_string();
        assert_eq!(out, "parameter \"blink\": 2 lies outside its range [0, 1]");
        assert!(p.set("blink", f64::NAN).is_err());
        let next = p.carried_to(&[def("smile", 0.0, 1.0), def("mouth", 0.0, 6.0)]);
        assert_eq!(next.names, vec!["smile", "mouth"]);
        assert_eq!(next.values, vec![0.0, 0.0], "−0.5 clamped into [0, 1]");
    }
}
