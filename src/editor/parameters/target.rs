//! What the tools edit: the rest drawings, or the variants at one channel
//! — one parameter's key value, or a combination of several parameters'
//! key values (`mouth_open=1, smile=1`, a corrective drawing). The target
//! follows the parameters' values: every parameter at rest is the rest;
//! those off rest, each on one of its key values, are the channel; a
//! parameter between keys is refused. The Parameters panel chooses a
//! target among [`target_choices`] by putting the parameters there.

use crate::editor::edit_error::EditError;
use crate::math::expression::KEY_TOLERANCE;
use crate::scene::SceneDef;
use crate::scene::format::ParameterDef;
use crate::scene::ordered_map::OrderedMap;

/// A value closer than this to a key value stands at that key (a slider's value).
pub const ON_KEY: f64 = 1e-6;

/// The most parameters a combination offered by [`target_choices`] holds
/// (one drawn in the scene with more is offered too).
pub const MAX_CHOICE_TERMS: usize = 3;

/// The most targets [`target_choices`] offers besides those drawn.
pub const MAX_CHOICES: usize = 256;

/// What the tools edit at the parameters' current values.
#[derive(Clone, Debug, PartialEq)]
pub enum EditTarget {
    /// Every parameter at rest: the rest drawings.
    Rest,
    /// The parameters off rest, each on a key value: the variants there
    /// (one parameter, or a combination of several).
    Variant(OrderedMap<f64>),
    /// Not editable as the parameters stand: why.
    Refused(String),
}

impl EditTarget {
    /// The variant edited, if any.
    pub fn at(&self) -> Option<&OrderedMap<f64>> {
        match self {
            Self::Variant(at) => Some(at),
            _ => None,
        }
    }

    /// What the status bar says about it while `view` is edited (nothing at rest).
    pub fn describe(&self, view: &str) -> Option<String> {
        match self {
            Self::Rest => None,
            Self::Variant(at) => Some(format!("editing variant {view} @ {}", at_text(at))),
            Self::Refused(why) => Some(why.clone()),
        }
    }
}

/// `mouth_open=1, blink=0.5`.
pub fn at_text(at: &OrderedMap<f64>) -> String {
    at.iter()
        .map(|(n, v)| format!("{n}={v}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Whether two `at`s name the same parameters at the same values (in any order).
pub fn same_at(a: &OrderedMap<f64>, b: &OrderedMap<f64>) -> bool {
    a.len() == b.len()
        && a.iter()
            .all(|(name, &v)| b.get(name).is_some_and(|&w| (v - w).abs() <= KEY_TOLERANCE))
}

/// `at` as the scene already writes it (the same values in the order of
/// a variant or variant order there), else as given: an edit at `at`
/// finds and makes the scene's own entries, never a second one in
/// another order.
pub fn canonical_at(scene: &SceneDef, at: &OrderedMap<f64>) -> OrderedMap<f64> {
    let variants = scene
        .shapes
        .iter()
        .flat_map(|s| s.variants.iter().map(|v| &v.at));
    let orders = scene
        .views
        .iter()
        .flat_map(|v| v.variant_orders.iter().map(|o| &o.at));
    variants
        .chain(orders)
        .find(|a| same_at(a, at))
        .unwrap_or(at)
        .clone()
}

/// The parameters' values at `at`, one per parameter in the scene's order
/// (those `at` does not name at rest), as [`crate::model::Model::pose_with`] takes them.
pub fn target_values(scene: &SceneDef, at: &OrderedMap<f64>) -> Vec<f64> {
    scene
        .parameters
        .iter()
        .map(|p| at.get(&p.name).copied().unwrap_or(p.rest))
        .collect()
}

/// What the tools edit when the parameters stand at `value_of` (a
/// parameter not given stands at rest): the rest drawings when all rest;
/// the channel of those off rest when each is on one of its key values
/// (in the scene's order of parameters, or the scene's own order of that
/// channel); else a refusal saying what to do.
pub fn edit_target(scene: &SceneDef, value_of: impl Fn(&str) -> Option<f64>) -> EditTarget {
    let off: Vec<(&ParameterDef, f64)> = scene
        .parameters
        .iter()
        .filter_map(|p| {
            let v = value_of(&p.name).unwrap_or(p.rest);
            ((v - p.rest).abs() > ON_KEY).then_some((p, v))
        })
        .collect();
    if off.is_empty() {
        return EditTarget::Rest;
    }
    let mut at = OrderedMap::default();
    for (p, v) in off {
        match p.keys.iter().find(|k| (*k - v).abs() <= ON_KEY) {
            Some(&k) => at.0.push((p.name.clone(), k)),
            None => {
                return EditTarget::Refused(format!(
                    "put {} on a key value to edit its variant",
                    p.name
                ));
            }
        }
    }
    EditTarget::Variant(canonical_at(scene, &at))
}

/// Whether `at` is a channel of `scene`: declared parameters, each once,
/// each at one of its key values.
pub fn is_channel(scene: &SceneDef, at: &OrderedMap<f64>) -> bool {
    !at.is_empty()
        && at.iter().enumerate().all(|(i, (name, &v))| {
            at.0[..i].iter().all(|(n, _)| n != name)
                && scene.parameters.iter().any(|p| {
                    p.name == name && p.keys.iter().any(|k| (k - v).abs() <= KEY_TOLERANCE)
                })
        })
}

/// Refuses `at` unless it is a channel of `scene` ([`is_channel`]).
pub fn require_channel(scene: &SceneDef, at: &OrderedMap<f64>) -> Result<(), EditError> {
    if at.is_empty() {
        return Err(EditError::Refused(
            "a variant is at some parameter's key value".into(),
        ));
    }
    for (name, v) in at.iter() {
        let Some(p) = scene.parameters.iter().find(|p| p.name == name) else {
            return Err(EditError::no_such("parameter", name));
        };
        if !p.keys.iter().any(|k| (k - v).abs() <= KEY_TOLERANCE) {
            return Err(EditError::Refused(format!(
                "{v} is not a key value of {name} (keys: {:?})",
                p.keys
            )));
        }
    }
    if !is_channel(scene, at) {
        return Err(EditError::BadValue(format!(
            "{} names a parameter twice",
            at_text(at)
        )));
    }
    Ok(())
}

/// The variant targets the Parameters panel offers: every parameter's key
/// values, then their combinations of up to [`MAX_CHOICE_TERMS`]
/// parameters (at most [`MAX_CHOICES`] in all), then any other channel
/// the scene draws or orders; fewest parameters first.
pub fn target_choices(scene: &SceneDef) -> Vec<OrderedMap<f64>> {
    // Every combination, built parameter by parameter in the scene's order.
    let mut choices: Vec<OrderedMap<f64>> = vec![OrderedMap::default()];
    for p in &scene.parameters {
        let mut more = Vec::new();
        for c in &choices {
            if c.len() >= MAX_CHOICE_TERMS {
                continue;
            }
            for &k in &p.keys {
                let mut next = c.clone();
                next.0.push((p.name.clone(), k));
                more.push(next);
            }
        }
        choices.extend(more);
        if choices.len() > 4 * MAX_CHOICES {
            break;
        }
    }
    choices.retain(|c| !c.is_empty());
    choices.sort_by_key(OrderedMap::len);
    choices.truncate(MAX_CHOICES);
    let drawn = scene
        .shapes
        .iter()
        .flat_map(|s| s.variants.iter().map(|v| &v.at))
        .chain(
            scene
                .views
                .iter()
                .flat_map(|v| v.variant_orders.iter().map(|o| &o.at)),
        );
    for at in drawn {
        if is_channel(scene, at) && !choices.iter().any(|c| same_at(c, at)) {
            choices.push(at.clone());
        }
    }
    choices.sort_by_key(OrderedMap::len);
    choices
        .into_iter()
        .map(|c| canonical_at(scene, &c))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::parse_scene;

    fn scene() -> SceneDef {
        let text = r##"(version: 1,
            views: [(name: "front", pitch: 0, yaw: 0)],
            materials: [(name: "m", base_color: "#808080")],
            shapes: [(name: "mouth", material: "m",
                contours: {"front": "M 0 0 L 1 0 L 0 1 Z"},
                variants: [(view: "front", at: {"smile": 1.0, "mouth_open": 1.0},
                    contour: "M 0 0 L 2 0 L 0 1 Z")])],
            parameters: [
                (name: "mouth_open", min: 0, max: 1, keys: [1.0]),
                (name: "smile", min: -1, max: 1, keys: [-1.0, 1.0]),
                (name: "blink", min: 0, max: 1, keys: [1.0]),
            ])"##;
        parse_scene(text, "test").unwrap().def
    }

    fn values(pairs: &'static [(&'static str, f64)]) -> impl Fn(&str) -> Option<f64> {
        move |name: &str| pairs.iter().find(|(n, _)| *n == name).map(|(_, v)| *v)
    }

    #[test]
    fn the_target_is_the_channel_of_the_parameters_on_keys_or_a_refusal() {
        let def = scene();
        assert_eq!(edit_target(&def, values(&[])), EditTarget::Rest);
        let target = edit_target(&def, values(&[("mouth_open", 1.0)]));
        assert_eq!(
            target.describe("front").unwrap(),
            "editing variant front @ mouth_open=1"
        );
        let target = edit_target(&def, values(&[("mouth_open", 0.5)]));
        assert_eq!(
            target.describe("front").unwrap(),
            "put mouth_open on a key value to edit its variant"
        );
        // Two on keys: the combination, written as the scene writes it.
        let target = edit_target(&def, values(&[("mouth_open", 1.0), ("smile", 1.0)]));
        assert_eq!(
            target.at().unwrap().0,
            vec![("smile".to_string(), 1.0), ("mouth_open".to_string(), 1.0)]
        );
        let target = edit_target(&def, values(&[("blink", 1.0), ("smile", -1.0)]));
        assert_eq!(
            target.describe("front").unwrap(),
            "editing variant front @ smile=-1, blink=1"
        );
        let target = edit_target(&def, values(&[("blink", 1.0), ("smile", 0.3)]));
        assert!(matches!(target, EditTarget::Refused(m) if m.contains("smile")));
    }

    #[test]
    fn the_choices_are_every_combination_of_declared_keys_fewest_first() {
        let def = scene();
        let choices: Vec<String> = target_choices(&def).iter().map(at_text).collect();
        // 1 + 2 + 1 single keys, 2 + 1 + 2 pairs, 2 triples.
        assert_eq!(choices.len(), 4 + 5 + 2, "{choices:?}");
        assert_eq!(
            &choices[..4],
            ["mouth_open=1", "smile=-1", "smile=1", "blink=1"]
        );
        assert!(
            choices.contains(&"smile=1, mouth_open=1".to_string()),
            "the scene's order"
        );
        assert!(choices.contains(&"mouth_open=1, smile=-1, blink=1".to_string()));
        assert!(choices.iter().all(|c| !c.is_empty()), "no rest");
        assert!(is_channel(&def, &OrderedMap(vec![("smile".into(), -1.0)])));
        assert!(!is_channel(&def, &OrderedMap(vec![("smile".into(), 0.5)])));
        assert!(!is_channel(&def, &OrderedMap(vec![("jaw".into(), 1.0)])));
        assert_eq!(
            target_values(&def, &OrderedMap(vec![("smile".into(), -1.0)])),
            vec![0.0, -1.0, 0.0]
        );
    }
}
