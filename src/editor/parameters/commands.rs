//! Edits of the expression parameters: add, rename, range and rest, key
//! values, delete; timeline keys of a parameter. (The variants drawn at
//! their key values are edited in [`crate::editor::parameters::variants`].)
//!
//! A parameter's name is also written in every variant's and variant
//! order's `at` and as the name of its timeline track: a rename carries
//! them along, a delete takes them away, a key dropped takes those at it.

use crate::editor::edit_error::EditError;
use crate::editor::scene_lookup::unique_name;
use crate::math::expression::KEY_TOLERANCE;
use crate::scene::SceneDef;
use crate::scene::format::ParameterDef;
use crate::scene::ordered_map::OrderedMap;

/// Every `at` of the scene: its variants' and its views' variant orders'.
fn ats_mut(scene: &mut SceneDef) -> impl Iterator<Item = &mut OrderedMap<f64>> {
    let variants = scene
        .shapes
        .iter_mut()
        .flat_map(|s| s.variants.iter_mut().map(|v| &mut v.at));
    let orders = scene
        .views
        .iter_mut()
        .flat_map(|v| v.variant_orders.iter_mut().map(|o| &mut o.at));
    variants.chain(orders)
}

/// Drops the variants and variant orders whose `at` fails `keep`; how many
/// variants went.
fn retain_ats(scene: &mut SceneDef, keep: impl Fn(&OrderedMap<f64>) -> bool) -> usize {
    let mut dropped = 0;
    for shape in &mut scene.shapes {
        let before = shape.variants.len();
        shape.variants.retain(|v| keep(&v.at));
        dropped += before - shape.variants.len();
    }
    for view in &mut scene.views {
        view.variant_orders.retain(|o| keep(&o.at));
    }
    dropped
}

fn parameter_mut<'a>(
    scene: &'a mut SceneDef,
    name: &str,
) -> Result<&'a mut ParameterDef, EditError> {
    scene
        .parameters
        .iter_mut()
        .find(|p| p.name == name)
        .ok_or_else(|| EditError::no_such("parameter", name))
}

/// Parameter `name`'s declaration.
pub fn parameter<'a>(scene: &'a SceneDef, name: &str) -> Option<&'a ParameterDef> {
    scene.parameters.iter().find(|p| p.name == name)
}

/// Why `name` cannot name a parameter of `scene` (besides `old`, the one renamed).
fn check_parameter_name(scene: &SceneDef, name: &str, old: Option<&str>) -> Result<(), EditError> {
    if name.is_empty() {
        return Err(EditError::Refused("a parameter needs a name".into()));
    }
    if name.contains(['=', ',', ':', '@']) || name.trim() != name {
        return Err(EditError::BadValue(format!(
            "{name:?}: a parameter's name may not hold '=', ',', ':', '@' or surrounding spaces"
        )));
    }
    if Some(name) != old && scene.parameters.iter().any(|p| p.name == name) {
        return Err(EditError::taken("parameter", name));
    }
    Ok(())
}

/// Adds parameter `name` (trimmed; empty: `param`, `param 2`, …) over
/// [0, 1], resting at 0, with a key at 1; returns its name.
pub fn add_parameter(scene: &mut SceneDef, name: &str) -> Result<String, EditError> {
    let name = match name.trim() {
        "" => unique_name("param", scene.parameters.iter().map(|p| p.name.as_str())),
        n => n.to_string(),
    };
    check_parameter_name(scene, &name, None)?;
    scene.parameters.push(ParameterDef {
        name: name.clone(),
        min: 0.0,
        max: 1.0,
        rest: 0.0,
        keys: vec![1.0],
        names: OrderedMap::default(),
    });
    Ok(name)
}

/// Renames a parameter, in every variant's and variant order's `at` and
/// its timeline track too.
pub fn rename_parameter(scene: &mut SceneDef, old: &str, new: &str) -> Result<(), EditError> {
    let new = new.trim();
    parameter_mut(scene, old)?;
    check_parameter_name(scene, new, Some(old))?;
    if new == old {
        return Ok(());
    }
    parameter_mut(scene, old)?.name = new.to_string();
    for at in ats_mut(scene) {
        for (name, _) in &mut at.0 {
            if name == old {
                *name = new.to_string();
            }
        }
    }
    for (name, _) in &mut scene.timeline.parameters.0 {
        if name == old {
            *name = new.to_string();
        }
    }
    Ok(())
}

fn finite(what: &str, x: f64) -> Result<(), EditError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(EditError::BadValue(format!(
            "{what} must be a number, not {x}"
        )))
    }
}

/// Sets a parameter's range and rest value: min < max, the rest, the key
/// values and the timeline's values of it all within [min, max].
pub fn set_parameter_range(
    scene: &mut SceneDef,
    name: &str,
    min: f64,
    max: f64,
    rest: f64,
) -> Result<(), EditError> {
    finite("min", min)?;
    finite("max", max)?;
    finite("rest", rest)?;
    if min >= max {
        return Err(EditError::BadValue(format!(
            "min {min} must be below max {max}"
        )));
    }
    if !(min..=max).contains(&rest) {
        return Err(EditError::BadValue(format!(
            "rest {rest} lies outside [{min}, {max}]"
        )));
    }
    let keyed = keyed_values(scene, name);
    let p = parameter_mut(scene, name)?;
    if let Some(k) = p.keys.iter().find(|k| !(min..=max).contains(*k)) {
        return Err(EditError::Refused(format!(
            "key {k} would lie outside [{min}, {max}]; change the keys first"
        )));
    }
    if p.keys.iter().any(|k| (k - rest).abs() <= KEY_TOLERANCE) && rest != p.rest {
        return Err(EditError::Refused(format!(
            "{rest} is a key value; the rest cannot be one"
        )));
    }
    if let Some(v) = keyed.iter().find(|v| !(min..=max).contains(*v)) {
        return Err(EditError::Refused(format!(
            "the timeline keys it to {v}, outside [{min}, {max}]"
        )));
    }
    let old_rest = p.rest;
    p.min = min;
    p.max = max;
    p.rest = rest;
    // A name that stood for the old rest follows it.
    for (_, v) in &mut p.names.0 {
        if (*v - old_rest).abs() <= KEY_TOLERANCE {
            *v = rest;
        }
    }
    Ok(())
}

fn keyed_values(scene: &SceneDef, name: &str) -> Vec<f64> {
    scene
        .timeline
        .parameters
        .get(name)
        .map(|keys| keys.iter().map(|k| k.value).collect())
        .unwrap_or_default()
}

/// The key values written as text: `1, -1, 0.5`.
pub fn keys_text(keys: &[f64]) -> String {
    keys.iter()
        .map(|k| k.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Key values read from text (numbers separated by commas or spaces).
pub fn parse_keys(text: &str) -> Result<Vec<f64>, EditError> {
    text.split([',', ' ', ';'])
        .filter(|t| !t.trim().is_empty())
        .map(|t| {
            t.trim()
                .parse::<f64>()
                .map_err(|_| EditError::BadValue(format!("{:?} is not a number", t.trim())))
        })
        .collect()
}

/// Sets a parameter's key values (besides the rest): each finite, within
/// [min, max], not the rest, none twice; kept in increasing order. The
/// variant drawings and orders at a key dropped go with it (and a key name
/// standing for it); returns how many variant drawings went.
pub fn set_parameter_keys(
    scene: &mut SceneDef,
    name: &str,
    keys: &[f64],
) -> Result<usize, EditError> {
    let p = parameter_mut(scene, name)?;
    let mut sorted = keys.to_vec();
    for &k in &sorted {
        finite("a key", k)?;
        if !(p.min..=p.max).contains(&k) {
            return Err(EditError::BadValue(format!(
                "key {k} lies outside [{}, {}]",
                p.min, p.max
            )));
        }
        if (k - p.rest).abs() <= KEY_TOLERANCE {
            return Err(EditError::BadValue(format!(
                "{k} is the rest value, which the rest drawings draw"
            )));
        }
    }
    sorted.sort_by(f64::total_cmp);
    if let Some(w) = sorted.windows(2).find(|w| w[1] - w[0] <= KEY_TOLERANCE) {
        return Err(EditError::BadValue(format!("key {} is given twice", w[0])));
    }
    let rest = p.rest;
    p.keys = sorted.clone();
    let kept = |v: f64| {
        (v - rest).abs() <= KEY_TOLERANCE || sorted.iter().any(|k| (k - v).abs() <= KEY_TOLERANCE)
    };
    p.names.0.retain(|(_, v)| kept(*v));
    Ok(retain_ats(scene, |at| {
        at.get(name).is_none_or(|&v| kept(v))
    }))
}

/// Deletes a parameter, its variant drawings and orders (combinations with
/// it too) and its timeline track.
pub fn delete_parameter(scene: &mut SceneDef, name: &str) -> Result<(), EditError> {
    parameter_mut(scene, name)?;
    scene.parameters.retain(|p| p.name != name);
    retain_ats(scene, |at| at.get(name).is_none());
    scene.timeline.parameters.0.retain(|(n, _)| n != name);
    Ok(())
}

/// Keys parameter `name` to `value` at `time`: a key already at that time
/// takes the value (keeping how it moves on), else one is inserted in time
/// order; the timeline grows to the key.
pub fn key_parameter(
    scene: &mut SceneDef,
    name: &str,
    time: f64,
    value: f64,
) -> Result<(), EditError> {
    if !time.is_finite() || time < 0.0 {
        return Err(EditError::BadValue(format!("cannot key at time {time}")));
    }
    let p = parameter_mut(scene, name)?;
    if !(p.min..=p.max).contains(&value) {
        return Err(EditError::BadValue(format!(
            "{value} lies outside [{}, {}]",
            p.min, p.max
        )));
    }
    let tracks = &mut scene.timeline.parameters;
    if tracks.get(name).is_none() {
        tracks.0.push((name.to_string(), Vec::new()));
    }
    let Some((_, keys)) = tracks.0.iter_mut().find(|(n, _)| n == name) else {
        return Err(EditError::no_such("parameter track", name));
    };
    crate::editor::timeline::put_keyframe::put_value_keyframe(keys, time, value);
    if scene.timeline.duration < time {
        scene.timeline.duration = time;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::editor::parameters::variants::{set_variant_contour, target_contour};
    use crate::math::contour_path::ContourPath;
    use crate::scene::format::{ShapeDef, VariantOrderDef};

    fn scene() -> SceneDef {
        let mut def = crate::editor::document::empty_scene();
        def.shapes.push(ShapeDef {
            contours: OrderedMap(vec![("front".into(), "M 0 0 L 1 0 L 0 1 Z".into())]),
            ..ShapeDef::new("mouth", def.materials[0].name.clone())
        });
        def
    }

    fn valid(def: &SceneDef) {
        if let Err(e) = crate::editor::document::checked(def, "test") {
            panic!("{e}");
        }
    }

    #[test]
    fn a_parameter_is_added_renamed_with_its_variants_and_track_and_deleted() {
        let mut def = scene();
        assert_eq!(add_parameter(&mut def, "").unwrap(), "param");
        assert_eq!(add_parameter(&mut def, " jaw ").unwrap(), "jaw");
        assert_eq!(
            add_parameter(&mut def, "jaw").unwrap_err(),
            EditError::taken("parameter", "jaw")
        );
        assert!(add_parameter(&mut def, "a=b").is_err());
        let at = OrderedMap(vec![("jaw".to_string(), 1.0)]);
        let moved = ContourPath::parse_svg("M 0 0 L 1 0 L 0 2 Z", true).unwrap();
        set_variant_contour(&mut def, "mouth", "front", &at, &moved).unwrap();
        key_parameter(&mut def, "jaw", 1.5, 1.0).unwrap();
        key_parameter(&mut def, "jaw", 0.5, 0.0).unwrap();
        key_parameter(&mut def, "jaw", 1.5, 0.5).unwrap();
        let track: Vec<(f64, f64)> = def
            .timeline
            .parameters
            .get("jaw")
            .unwrap()
            .iter()
            .map(|k| (k.time, k.value))
            .collect();
        assert_eq!(track, vec![(0.5, 0.0), (1.5, 0.5)]);
        valid(&def);
        rename_parameter(&mut def, "jaw", "mouth_open").unwrap();
        assert!(def.timeline.parameters.get("mouth_open").is_some());
        assert_eq!(def.shapes[0].variants[0].at.get("mouth_open"), Some(&1.0));
        assert_eq!(
            rename_parameter(&mut def, "mouth_open", "param").unwrap_err(),
            EditError::taken("parameter", "param")
        );
        valid(&def);
        assert_eq!(
            target_contour(
                &def,
                "mouth",
                "front",
                Some(&OrderedMap(vec![("mouth_open".into(), 1.0)]))
            ),
            Some(moved)
        );
        delete_parameter(&mut def, "mouth_open").unwrap();
        assert!(def.shapes[0].variants.is_empty() && def.timeline.parameters.is_empty());
        valid(&def);
    }

    #[test]
    fn ranges_and_keys_are_checked_and_a_dropped_key_takes_its_variants() {
        let mut def = scene();
        add_parameter(&mut def, "smile").unwrap();
        assert!(set_parameter_range(&mut def, "smile", 1.0, 1.0, 1.0).is_err());
        assert!(set_parameter_range(&mut def, "smile", 0.0, 1.0, 2.0).is_err());
        assert!(
            set_parameter_range(&mut def, "smile", 0.0, 0.5, 0.0).is_err(),
            "key 1 outside"
        );
        set_parameter_range(&mut def, "smile", -1.0, 1.0, 0.0).unwrap();
        assert_eq!(parse_keys("1, -1").unwrap(), vec![1.0, -1.0]);
        assert!(parse_keys("1, x").is_err());
        assert_eq!(
            set_parameter_keys(&mut def, "smile", &[1.0, -1.0]).unwrap(),
            0
        );
        assert_eq!(def.parameters[0].keys, vec![-1.0, 1.0]);
        assert!(
            set_parameter_keys(&mut def, "smile", &[0.0]).is_err(),
            "the rest"
        );
        assert!(
            set_parameter_keys(&mut def, "smile", &[2.0]).is_err(),
            "outside"
        );
        assert!(
            set_parameter_keys(&mut def, "smile", &[1.0, 1.0]).is_err(),
            "twice"
        );
        let at = OrderedMap(vec![("smile".to_string(), -1.0)]);
        let moved = ContourPath::parse_svg("M 0 0 L 1 0 L 0 2 Z", true).unwrap();
        set_variant_contour(&mut def, "mouth", "front", &at, &moved).unwrap();
        valid(&def);
        assert_eq!(set_parameter_keys(&mut def, "smile", &[1.0]).unwrap(), 1);
        assert!(def.shapes[0].variants.is_empty());
        valid(&def);
    }

    #[test]
    fn variant_orders_follow_a_rename_and_go_with_their_key_or_parameter() {
        let mut def = scene();
        def.shapes.push(ShapeDef {
            contours: OrderedMap(vec![("front".into(), "M 0 0 L 2 0 L 0 2 Z".into())]),
            ..ShapeDef::new("tongue", def.materials[0].name.clone())
        });
        def.views[0].order = vec!["tongue".into(), "mouth".into()];
        add_parameter(&mut def, "smile").unwrap();
        set_parameter_range(&mut def, "smile", -1.0, 1.0, 0.0).unwrap();
        set_parameter_keys(&mut def, "smile", &[-1.0, 1.0]).unwrap();
        let order = |at: &[(&str, f64)]| VariantOrderDef {
            at: OrderedMap(at.iter().map(|&(n, v)| (n.to_string(), v)).collect()),
            order: vec!["mouth".into(), "tongue".into()],
        };
        def.views[0].variant_orders = vec![order(&[("smile", 1.0)]), order(&[("smile", -1.0)])];
        valid(&def);
        rename_parameter(&mut def, "smile", "grin").unwrap();
        assert_eq!(def.views[0].variant_orders[1].at.get("grin"), Some(&-1.0));
        valid(&def);
        set_parameter_keys(&mut def, "grin", &[1.0]).unwrap();
        assert_eq!(def.views[0].variant_orders, vec![order(&[("grin", 1.0)])]);
        valid(&def);
        delete_parameter(&mut def, "grin").unwrap();
        assert!(def.views[0].variant_orders.is_empty());
        valid(&def);
    }
}
