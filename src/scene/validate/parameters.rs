//! The expression parameters' checks: each parameter's range, keys and key
//! names; each shape's variants (a known view where the shape is drawn,
//! known parameters at declared key values, a contour that parses); the
//! timeline's parameter keys. The channels the variants use are gathered
//! into the model's [`Expressions`].

use super::*;
use crate::math::expression::{Expressions, Parameter, Term};
use crate::scene::format::VariantDef;
use crate::scene::mirror_pairs::mirrored_name;
use crate::scene::ordered_map::OrderedMap;
use crate::scene::unknown_name::unknown_name;

/// One variant drawing, its names resolved.
#[derive(Clone, Debug, PartialEq)]
pub struct ParsedVariant {
    /// Index of the key view it varies.
    pub view: usize,
    /// Its channel in the scene's [`Expressions`].
    pub channel: usize,
    /// The contour.
    pub path: ContourPath,
    /// Not shown at its values.
    pub hidden: bool,
}

/// The parameters as the model reads them (no channels yet).
pub(super) fn validate_parameters(scene: &SceneDef, problems: &mut Problems) -> Expressions {
    let first = first_indices(scene.parameters.iter().map(|p| p.name.as_str()));
    let mut parameters = Vec::with_capacity(scene.parameters.len());
    for (i, def) in scene.parameters.iter().enumerate() {
        let at = |field: &'static str| vec![Field("parameters"), Index(i), Field(field)];
        let label = format!("parameter {:?}", def.name);
        if let Some(problem) = name_problem("parameter", i, &def.name, &first) {
            problems.report(at("name"), problem);
        } else if def.name.contains(['=', ',', ':', '@']) || def.name.trim() != def.name {
            problems.report(
                at("name"),
                format!("{label}: a name may not hold '=', ',', ':', '@' or surrounding spaces"),
            );
        }
        let numbers = [("min", def.min), ("max", def.max), ("rest", def.rest)];
        if let Some((field, problem)) = numbers
            .iter()
            .find_map(|&(f, v)| not_finite(v).map(|p| (f, p)))
        {
            problems.report(at(field), format!("{label}: {field} is {problem}"));
        } else if def.min >= def.max {
            problems.report(
                at("max"),
                format!("{label}: max {} must be above min {}", def.max, def.min),
            );
        } else if !(def.min..=def.max).contains(&def.rest) {
            problems.report(
                at("rest"),
                format!(
                    "{label}: rest {} lies outside [{}, {}]",
                    def.rest, def.min, def.max
                ),
            );
        }
        for (k, &key) in def.keys.iter().enumerate() {
            let here = vec![Field("parameters"), Index(i), Field("keys"), Index(k)];
            if let Some(problem) = not_finite(key) {
                problems.report(here, format!("{label}: key {k} is {problem}"));
            } else if !(def.min..=def.max).contains(&key) {
                problems.report(
                    here,
                    format!("{label}: key {key} lies outside [{}, {}]", def.min, def.max),
                );
            }
        }
        let parameter = Parameter::new(def.min, def.rest, def.max, &def.keys);
        for (name, &value) in def.names.iter() {
            if parameter.key_index(value).is_none() {
                problems.report(
                    vec![Field("parameters"), Index(i), Field("names"), Key(name.into())],
                    format!(
                        "{label}: name {name:?} stands for {value}, which is neither a key ({}) nor the rest",
                        list(&def.keys)
                    ),
                );
            }
        }
        parameters.push(parameter);
    }
    Expressions {
        parameters,
        ..Expressions::default()
    }
}

fn list(values: &[f64]) -> String {
    if values.is_empty() {
        return "none".into();
    }
    values
        .iter()
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Shape `cx`'s variants, each given its channel in `expressions` (added
/// when new); `contours` are the shape's parsed rest contours.
pub(super) fn parse_shape_variants(
    cx: &ShapeCheck,
    contours: &[Option<ViewContour>],
    expressions: &mut Expressions,
    problems: &mut Problems,
) -> Vec<ParsedVariant> {
    let ShapeCheck { shape, label, .. } = cx;
    let mut variants: Vec<ParsedVariant> = Vec::with_capacity(shape.variants.len());
    for (i, variant) in shape.variants.iter().enumerate() {
        let at = |rest: &[PathKey]| {
            let mut path = vec![Field("variants"), Index(i)];
            path.extend_from_slice(rest);
            cx.at(&path)
        };
        let Some(view) = cx.view_index(&variant.view) else {
            problems.report(
                at(&[Field("view")]),
                format!("{label}, variant {i}: {}", cx.unknown_view(&variant.view)),
            );
            continue;
        };
        let Some(rest) = contours.get(view).and_then(Option::as_ref) else {
            problems.report(
                at(&[Field("view")]),
                format!(
                    "{label}, variant {i}: the shape has no contour in view {:?} to vary",
                    variant.view
                ),
            );
            continue;
        };
        if variant.at.is_empty() {
            problems.report(
                at(&[Field("at")]),
                format!("{label}, variant {i}: `at` names no parameter"),
            );
            continue;
        }
        let (terms, bad) = variant_terms(cx, (i, variant), &at, expressions, problems);
        let path = match ContourPath::parse_svg(&variant.contour, shape.closed) {
            Ok(path) => path,
            Err(e) => {
                problems.report(
                    at(&[Field("contour")]),
                    format!("{label}, variant {i} (view {:?}): {e}", variant.view),
                );
                continue;
            }
        };
        if bad {
            continue;
        }
        let channel = expressions.add_channel(&terms);
        if variants
            .iter()
            .any(|v| v.view == view && v.channel == channel)
        {
            problems.report(
                at(&[Field("at")]),
                format!(
                    "{label}, variant {i}: a second variant in view {:?} at the same values",
                    variant.view
                ),
            );
            continue;
        }
        variants.push(ParsedVariant {
            view,
            channel,
            path,
            hidden: variant.hidden.unwrap_or(rest.hidden),
        });
    }
    variants
}

/// The terms of variant i's `at` (parameter, key index), and whether one
/// is bad (reported, with `at` giving a path under the variant).
fn variant_terms(
    cx: &ShapeCheck,
    (i, variant): (usize, &VariantDef),
    at: &dyn Fn(&[PathKey]) -> Vec<PathKey>,
    expressions: &Expressions,
    problems: &mut Problems,
) -> (Vec<Term>, bool) {
    let label = format!("{}, variant {i}", cx.label);
    let here = |name: &str| at(&[Field("at"), Key(name.into())]);
    terms_at(cx.scene, &label, &variant.at, &here, expressions, problems)
}

/// The terms of `values` (parameter name → key value) as (parameter, key
/// index), and whether one is bad (reported as `label`'s, at `here(name)`).
pub(super) fn terms_at(
    scene: &SceneDef,
    label: &str,
    values: &OrderedMap<f64>,
    here: &dyn Fn(&str) -> Vec<PathKey>,
    expressions: &Expressions,
    problems: &mut Problems,
) -> (Vec<Term>, bool) {
    let mut terms: Vec<Term> = Vec::with_capacity(values.len());
    let mut bad = false;
    for (name, &value) in values.iter() {
        let here = here(name);
        let Some(p) = scene.parameters.iter().position(|p| p.name == name) else {
            problems.report(
                here,
                format!(
                    "{label}: unknown parameter {name:?} ({})",
                    parameter_names(scene)
                ),
            );
            bad = true;
            continue;
        };
        let parameter = &expressions.parameters[p];
        match parameter.key_index(value) {
            Some(j) if j != parameter.rest_index() => {
                if terms.iter().any(|&(q, _)| q == p) {
                    bad = true;
                }
                terms.push((p, j));
            }
            Some(_) => {
                problems.report(
                    here,
                    format!(
                        "{label}: {name} = {value} is the rest value, which the contour itself draws"
                    ),
                );
                bad = true;
            }
            None => {
                problems.report(
                    here,
                    format!(
                        "{label}: {name} = {value} is not one of its keys ({}); add it to the parameter's `keys`",
                        list(&scene.parameters[p].keys)
                    ),
                );
                bad = true;
            }
        }
    }
    (terms, bad)
}

/// The scene's parameters, named for a message.
fn parameter_names(scene: &SceneDef) -> String {
    let names: Vec<&str> = scene.parameters.iter().map(|p| p.name.as_str()).collect();
    if names.is_empty() {
        "the scene declares none".to_string()
    } else {
        format!("the scene's: {}", names.join(", "))
    }
}

/// Each channel's mirror: the channel whose terms name the mirrored
/// parameters (`blink_L` ↔ `blink_R`) at the same key values, where the
/// scene has such a channel; else itself.
pub(super) fn mirror_channels(scene: &SceneDef, expressions: &mut Expressions) {
    let twin_of = |p: usize| {
        let name = &scene.parameters[p].name;
        mirrored_name(name)
            .and_then(|m| scene.parameters.iter().position(|q| q.name == m))
            .filter(|&q| expressions.parameters[q].keys == expressions.parameters[p].keys)
            .unwrap_or(p)
    };
    let mirror = (0..expressions.channels.len())
        .map(|c| {
            let terms: Vec<Term> = expressions.channels[c]
                .iter()
                .map(|&(p, j)| (twin_of(p), j))
                .collect();
            expressions.channel_of(&terms).unwrap_or(c)
        })
        .collect();
    expressions.mirror = mirror;
}

/// The timeline's parameter tracks: known parameters, keys in time order,
/// values finite and within the parameter's range.
pub(super) fn validate_parameter_keys(scene: &SceneDef, problems: &mut Problems) {
    for (name, keys) in scene.timeline.parameters.iter() {
        let track = |rest: &[PathKey]| {
            let mut path = vec![Field("timeline"), Field("parameters"), Key(name.into())];
            path.extend_from_slice(rest);
            path
        };
        let Some(def) = scene.parameters.iter().find(|p| p.name == name) else {
            let known = scene.parameters.iter().map(|p| p.name.as_str());
            problems.report(
                track(&[]),
                format!(
                    "timeline: keys of {}",
                    unknown_name("parameter", "parameters", name, known)
                ),
            );
            continue;
        };
        for (k, key) in keys.iter().enumerate() {
            if let Some(problem) = not_finite(key.time) {
                problems.report(
                    track(&[Index(k), Field("time")]),
                    format!("{name} key {k}: time is {problem}"),
                );
            } else if k > 0 && key.time <= keys[k - 1].time {
                problems.report(
                    track(&[Index(k), Field("time")]),
                    format!(
                        "{name} key {k}: time {} is not after the previous key's {}",
                        key.time,
                        keys[k - 1].time
                    ),
                );
            }
            if !key.path.is_shortest() {
                problems.report(
                    track(&[Index(k), Field("path")]),
                    format!("{name} key {k}: `path` is for yaw keys only"),
                );
            }
            if let Some(problem) = not_finite(key.value) {
                problems.report(
                    track(&[Index(k), Field("value")]),
                    format!("{name} key {k}: value is {problem}"),
                );
            } else if !(def.min..=def.max).contains(&key.value) {
                problems.report(
                    track(&[Index(k), Field("value")]),
                    format!(
                        "{name} key {k}: value {} lies outside the parameter's [{}, {}]",
                        key.value, def.min, def.max
                    ),
                );
            }
        }
    }
}
