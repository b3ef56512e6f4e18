//! The edits the editor makes to a scene, as functions of the scene
//! definition: each returns a message naming the culprit when it cannot
//! be done. [`super::document::Document::apply`] runs them as undo steps
//! and validates the result.

use crate::math::contour_path::ContourPath;
use crate::math::orientation::Orientation;
use crate::model::Model;
use crate::scene::SceneDef;
use crate::scene::format::{ConstraintDef, ConstraintKind, Effect, ShapeDef, ViewDef};
use crate::scene::ordered_map::OrderedMap;

use super::order_commands::{prune_order, put_on_top, rename_in_orders};
use super::path_edit::smooth_contour_through;

/// Anchors of a drawing made from the interpolated model (see [`add_key_view`]).
pub const PREFILL_NODES: usize = 24;

fn shape_mut<'a>(scene: &'a mut SceneDef, name: &str) -> Result<&'a mut ShapeDef, String> {
    scene
        .shapes
        .iter_mut()
        .find(|s| s.name == name)
        .ok_or_else(|| format!("there is no shape called `{name}`"))
}

fn require_view(scene: &SceneDef, view: &str) -> Result<(), String> {
    if scene.views.iter().any(|v| v.name == view) {
        Ok(())
    } else {
        Err(format!("there is no view called `{view}`"))
    }
}

/// `base` or `base 2`, `base 3`, … — the first not in `taken`.
pub fn unique_name<'a>(base: &str, taken: impl Iterator<Item = &'a str> + Clone) -> String {
    let free = |n: &str| !taken.clone().any(|t| t == n);
    if free(base) {
        return base.to_string();
    }
    (2..)
        .map(|k| format!("{base} {k}"))
        .find(|n| free(n))
        .unwrap_or_default()
}

/// Adds a shape drawn in `view` with `material` (the first material when
/// `None`); returns its name (`shape`, `shape 2`, …).
pub fn add_shape(
    scene: &mut SceneDef,
    view: &str,
    path: &ContourPath,
    material: Option<&str>,
) -> Result<String, String> {
    require_view(scene, view)?;
    let material = match material {
        Some(m) => m.to_string(),
        None => scene
            .materials
            .first()
            .map(|m| m.name.clone())
            .ok_or("the scene has no material to give the shape")?,
    };
    let name = unique_name("shape", scene.shapes.iter().map(|s| s.name.as_str()));
    scene.shapes.push(ShapeDef {
        name: name.clone(),
        material,
        closed: path.closed,
        filled: true,
        open_fill: false,
        fill_rule: Default::default(),
        symmetric: false,
        samples: None,
        outline: None,
        contours: OrderedMap(vec![(view.to_string(), path.to_svg())]),
        hidden: Vec::new(),
        constraints: Vec::new(),
        fur: None,
        groups: Vec::new(),
    });
    put_on_top(scene, view, &name);
    Ok(name)
}

/// Sets (or adds) `shape`'s drawing in `view`.
pub fn set_contour(
    scene: &mut SceneDef,
    shape: &str,
    view: &str,
    path: &ContourPath,
) -> Result<(), String> {
    require_view(scene, view)?;
    let s = shape_mut(scene, shape)?;
    if s.closed != path.closed {
        return Err(format!(
            "shape `{shape}` is {}: its drawing in `{view}` must be too",
            if s.closed { "closed" } else { "open" }
        ));
    }
    let data = path.to_svg();
    match s.contours.0.iter_mut().find(|(v, _)| v == view) {
        Some((_, d)) => *d = data,
        None => {
            s.contours.0.push((view.to_string(), data));
            put_on_top(scene, view, shape);
        }
    }
    Ok(())
}

/// `shape`'s drawing in `view`, parsed.
pub fn contour(scene: &SceneDef, shape: &str, view: &str) -> Option<ContourPath> {
    let s = scene.shapes.iter().find(|s| s.name == shape)?;
    ContourPath::parse_svg(s.contours.get(view)?, s.closed).ok()
}

/// Deletes the shapes named in `names`.
pub fn delete_shapes(scene: &mut SceneDef, names: &[String]) -> Result<(), String> {
    for n in names {
        shape_mut(scene, n)?;
    }
    scene.shapes.retain(|s| !names.contains(&s.name));
    prune_order(scene);
    Ok(())
}

/// Renames a shape; the new name must be free and not empty.
pub fn rename_shape(scene: &mut SceneDef, old: &str, new: &str) -> Result<(), String> {
    let new = new.trim();
    if new.is_empty() {
        return Err("a shape needs a name".into());
    }
    if new != old && scene.shapes.iter().any(|s| s.name == new) {
        return Err(format!("there is already a shape called `{new}`"));
    }
    shape_mut(scene, old)?.name = new.to_string();
    rename_in_orders(scene, old, new);
    Ok(())
}

/// Moves `shape` one place nearer the front (`+1`) or the back (`-1`) in
/// file order — the order that breaks depth ties (later is in front).
pub fn reorder_shape(scene: &mut SceneDef, shape: &str, step: i32) -> Result<(), String> {
    let i = scene
        .shapes
        .iter()
        .position(|s| s.name == shape)
        .ok_or_else(|| format!("there is no shape called `{shape}`"))?;
    let j = (i as i64 + i64::from(step)).clamp(0, scene.shapes.len() as i64 - 1) as usize;
    let s = scene.shapes.remove(i);
    scene.shapes.insert(j, s);
    Ok(())
}

/// Shows or hides `shape` in `view` (a hidden drawing still shapes the
/// interpolation but is not drawn near that view).
pub fn set_hidden(
    scene: &mut SceneDef,
    shape: &str,
    view: &str,
    hidden: bool,
) -> Result<(), String> {
    require_view(scene, view)?;
    let s = shape_mut(scene, shape)?;
    s.hidden.retain(|v| v != view);
    if hidden {
        s.hidden.push(view.to_string());
    }
    Ok(())
}

/// Gives the shapes in `names` the material `material`.
pub fn assign_material(
    scene: &mut SceneDef,
    names: &[String],
    material: &str,
) -> Result<(), String> {
    if !scene.materials.iter().any(|m| m.name == material) {
        return Err(format!("there is no material called `{material}`"));
    }
    for n in names {
        shape_mut(scene, n)?.material = material.to_string();
    }
    Ok(())
}

/// Sets `material`'s effect.
pub fn set_effect(scene: &mut SceneDef, material: &str, effect: Effect) -> Result<(), String> {
    let m = scene
        .materials
        .iter_mut()
        .find(|m| m.name == material)
        .ok_or_else(|| format!("there is no material called `{material}`"))?;
    m.effect = effect;
    Ok(())
}

/// Adds a shading-constraint curve to `shape` in `view`.
pub fn add_constraint(
    scene: &mut SceneDef,
    shape: &str,
    view: &str,
    kind: ConstraintKind,
    path: &ContourPath,
) -> Result<(), String> {
    require_view(scene, view)?;
    let closed_kind = matches!(kind, ConstraintKind::Bump | ConstraintKind::Dent);
    if closed_kind != path.closed {
        return Err(format!(
            "a {kind:?} constraint is drawn as {} curve",
            if closed_kind { "a closed" } else { "an open" }
        ));
    }
    shape_mut(scene, shape)?.constraints.push(ConstraintDef {
        view: view.to_string(),
        kind,
        path: path.to_svg(),
        strength: 1.0,
    });
    Ok(())
}

/// Adds a key view at `orientation`, every shape that is visible there
/// pre-filled with its interpolated drawing ([`PREFILL_NODES`] smooth
/// anchors through the posed contour), so the artist reshapes rather than
/// redraws. Returns the view's name (`view`, `view 2`, …).
pub fn add_key_view(scene: &mut SceneDef, orientation: Orientation) -> Result<String, String> {
    let o = orientation.normalized();
    let (pitch, yaw) = (o.pitch.to_degrees(), o.yaw.to_degrees());
    let loaded = super::document::checked(scene, "scene")?;
    let model = Model::build(&loaded).map_err(|e| e.to_string())?;
    let pose = model.pose(o);
    let name = unique_name("view", scene.views.iter().map(|v| v.name.as_str()));
    // The new view paints in the order the interpolation drew there.
    let order = pose
        .draw_order
        .iter()
        .map(|&s| scene.shapes[s].name.clone())
        .collect();
    scene.views.push(ViewDef {
        name: name.clone(),
        pitch,
        yaw,
        order,
    });
    for posed in &pose.shapes {
        let shape = &mut scene.shapes[posed.shape];
        if !shape.closed || !posed.visible() {
            continue;
        }
        if let Some(path) = smooth_contour_through(&posed.points, PREFILL_NODES) {
            shape.contours.0.push((name.clone(), path.to_svg()));
        }
    }
    Ok(name)
}

/// Deletes a key view and every drawing and constraint made in it.
pub fn delete_key_view(scene: &mut SceneDef, view: &str) -> Result<(), String> {
    require_view(scene, view)?;
    if scene.views.len() == 1 {
        return Err(format!("`{view}` is the only view: a model needs one"));
    }
    scene.views.retain(|v| v.name != view);
    for s in &mut scene.shapes {
        s.contours.0.retain(|(v, _)| v != view);
        s.hidden.retain(|v| v != view);
        s.constraints.retain(|c| c.view != view);
    }
    // Shapes drawn only there go with it.
    scene.shapes.retain(|s| !s.contours.is_empty());
    prune_order(scene);
    Ok(())
}

/// A keyed channel of the timeline.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Track {
    /// Pitch keys.
    Pitch,
    /// Yaw keys.
    Yaw,
    /// Light-direction keys.
    Light,
}

impl Track {
    /// All tracks, top to bottom in the panel.
    pub const ALL: [Track; 3] = [Track::Pitch, Track::Yaw, Track::Light];

    /// The times of the track's keys.
    pub fn times(self, scene: &SceneDef) -> Vec<f64> {
        let t = &scene.timeline;
        match self {
            Track::Pitch => t.pitch.iter().map(|k| k.time).collect(),
            Track::Yaw => t.yaw.iter().map(|k| k.time).collect(),
            Track::Light => t.light.iter().map(|k| k.time).collect(),
        }
    }

    /// How key `index` moves on to the next, if the track has that key.
    pub fn interpolation(
        self,
        scene: &SceneDef,
        index: usize,
    ) -> Option<crate::scene::format::Interpolation> {
        let t = &scene.timeline;
        match self {
            Track::Pitch => t.pitch.get(index).map(|k| k.interpolation),
            Track::Yaw => t.yaw.get(index).map(|k| k.interpolation),
            Track::Light => t.light.get(index).map(|k| k.interpolation),
        }
    }
}

/// Keys closer in time than this are the same key.
pub const SAME_KEY_TIME: f64 = 1e-6;

/// Sets the keys at `time` from the current orientation (degrees) and light:
/// pitch and yaw always, the light when `light` is set; a key already at
/// that time takes the new value, else one is inserted in time order.
pub fn key_at(
    scene: &mut SceneDef,
    time: f64,
    orientation: Orientation,
    light: Option<(f64, f64, f64)>,
) -> Result<(), String> {
    use crate::scene::format::{KeyDef, LightKeyDef};
    if !time.is_finite() || time < 0.0 {
        return Err(format!("cannot key at time {time}"));
    }
    let o = orientation.normalized();
    let key = |value| KeyDef {
        time,
        value,
        interpolation: Default::default(),
        path: Default::default(),
    };
    fn put<K>(
        keys: &mut Vec<K>,
        time_of: impl Fn(&K) -> f64,
        key: K,
        keep: impl FnOnce(&K, &mut K),
    ) {
        match keys
            .iter()
            .position(|k| (time_of(k) - time_of(&key)).abs() < SAME_KEY_TIME)
        {
            Some(i) => {
                let mut key = key;
                keep(&keys[i], &mut key);
                keys[i] = key;
            }
            None => {
                let i = keys.partition_point(|k| time_of(k) < time_of(&key));
                keys.insert(i, key);
            }
        }
    }
    let keep = |old: &KeyDef, new: &mut KeyDef| {
        new.interpolation = old.interpolation;
        new.path = old.path;
    };
    let t = &mut scene.timeline;
    put(&mut t.pitch, |k| k.time, key(o.pitch.to_degrees()), keep);
    put(&mut t.yaw, |k| k.time, key(o.yaw.to_degrees()), keep);
    if let Some(direction) = light {
        let light_key = LightKeyDef {
            time,
            direction,
            interpolation: Default::default(),
        };
        put(
            &mut t.light,
            |k| k.time,
            light_key,
            |old, new| {
                new.interpolation = old.interpolation;
            },
        );
    }
    if t.duration < time {
        t.duration = time;
    }
    Ok(())
}

/// Moves key `index` of `track` to `time`, kept strictly between its neighbours.
pub fn move_key(scene: &mut SceneDef, track: Track, index: usize, time: f64) -> Result<(), String> {
    let times = track.times(scene);
    if index >= times.len() {
        return Err(format!("{track:?} has no key {index}"));
    }
    let gap = 1e-3;
    let lo = if index > 0 {
        times[index - 1] + gap
    } else {
        0.0
    };
    let hi = times.get(index + 1).map_or(f64::INFINITY, |t| t - gap);
    let time = time.clamp(lo, hi.max(lo));
    let t = &mut scene.timeline;
    match track {
        Track::Pitch => t.pitch[index].time = time,
        Track::Yaw => t.yaw[index].time = time,
        Track::Light => t.light[index].time = time,
    }
    Ok(())
}

/// Deletes key `index` of `track`.
pub fn delete_key(scene: &mut SceneDef, track: Track, index: usize) -> Result<(), String> {
    if index >= track.times(scene).len() {
        return Err(format!("{track:?} has no key {index}"));
    }
    let t = &mut scene.timeline;
    match track {
        Track::Pitch => drop(t.pitch.remove(index)),
        Track::Yaw => drop(t.yaw.remove(index)),
        Track::Light => drop(t.light.remove(index)),
    }
    Ok(())
}

/// Sets how key `index` of `track` moves on to the next key.
pub fn set_key_interpolation(
    scene: &mut SceneDef,
    track: Track,
    index: usize,
    interpolation: crate::scene::format::Interpolation,
) -> Result<(), String> {
    let t = &mut scene.timeline;
    let slot = match track {
        Track::Pitch => t.pitch.get_mut(index).map(|k| &mut k.interpolation),
        Track::Yaw => t.yaw.get_mut(index).map(|k| &mut k.interpolation),
        Track::Light => t.light.get_mut(index).map(|k| &mut k.interpolation),
    };
    *slot.ok_or_else(|| format!("{track:?} has no key {index}"))? = interpolation;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scene() -> SceneDef {
        super::super::app::empty_scene()
    }

    #[test]
    fn keys_go_in_time_order_and_a_key_at_the_same_time_is_replaced() {
        let mut s = scene();
        key_at(&mut s, 2.0, Orientation::from_degrees(10.0, 30.0), None).unwrap();
        key_at(
            &mut s,
            1.0,
            Orientation::from_degrees(0.0, -20.0),
            Some((0.0, 1.0, 0.0)),
        )
        .unwrap();
        key_at(&mut s, 2.0, Orientation::from_degrees(15.0, 40.0), None).unwrap();
        assert_eq!(Track::Pitch.times(&s), vec![1.0, 2.0]);
        assert!((s.timeline.pitch[1].value - 15.0).abs() < 1e-9);
        assert!((s.timeline.yaw[0].value + 20.0).abs() < 1e-9);
        assert_eq!(Track::Light.times(&s), vec![1.0]);
        assert_eq!(
            s.timeline.duration, 2.0,
            "the timeline grows to the last key"
        );
        // Moving a key keeps it between its neighbours; the scene stays valid.
        move_key(&mut s, Track::Pitch, 0, 5.0).unwrap();
        assert!(s.timeline.pitch[0].time < s.timeline.pitch[1].time);
        assert!(super::super::document::checked(&s, "t").is_ok());
        delete_key(&mut s, Track::Yaw, 0).unwrap();
        assert_eq!(Track::Yaw.times(&s), vec![2.0]);
        assert!(delete_key(&mut s, Track::Yaw, 3).is_err());
    }
}
