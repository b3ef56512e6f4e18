//! The edits the editor makes to a scene, as functions of the scene
//! definition: each returns a message naming the culprit when it cannot
//! be done. One file per kind of edit: shapes and views here, [`order`]
//! (paint order and groups), [`materials`], [`styles`] (a shape's style
//! per key view), [`light`], [`timeline_keys`], [`parameters`] (expression
//! parameters and the variant drawings), [`part_turns`] (a part's turn,
//! pivot and turn keys).
//! [`crate::editor::document::Document::apply`] runs each as one undo step
//! and validates the result.

use crate::editor::edit_error::EditError;
use crate::math::contour_path::ContourPath;
use crate::math::orientation::Orientation;
use crate::model::Model;
use crate::scene::SceneDef;
use crate::scene::format::{ConstraintDef, ConstraintKind, ShapeDef, ViewDef};
use crate::scene::ordered_map::OrderedMap;

pub mod light;
pub mod materials;
pub mod mirror;
pub mod order;
pub mod parameters;
pub mod part_turns;
pub mod rules;
pub mod styles;
pub mod timeline_keys;
pub mod track_keys;

pub use light::*;
pub use materials::*;
pub use mirror::*;
pub use order::*;
pub use parameters::*;
pub use part_turns::*;
pub use rules::*;
pub use timeline_keys::*;
pub use track_keys::*;

use crate::editor::path_edit::smooth_contour_through;

/// Anchors of a drawing made from the interpolated model (see [`add_key_view`]).
pub const PREFILL_NODES: usize = 24;

fn shape_mut<'a>(scene: &'a mut SceneDef, name: &str) -> Result<&'a mut ShapeDef, EditError> {
    scene
        .shapes
        .iter_mut()
        .find(|s| s.name == name)
        .ok_or_else(|| EditError::no_such("shape", name))
}

fn require_view(scene: &SceneDef, view: &str) -> Result<(), EditError> {
    if scene.views.iter().any(|v| v.name == view) {
        Ok(())
    } else {
        Err(EditError::no_such("view", view))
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
) -> Result<String, EditError> {
    require_view(scene, view)?;
    let material = match material {
        Some(m) => m.to_string(),
        None => scene
            .materials
            .first()
            .map(|m| m.name.clone())
            .ok_or_else(|| {
                EditError::Refused("the scene has no material to give the shape".into())
            })?,
    };
    let name = unique_name("shape", scene.shapes.iter().map(|s| s.name.as_str()));
    scene.shapes.push(ShapeDef {
        closed: path.closed,
        contours: OrderedMap(vec![(view.to_string(), path.to_svg())]),
        ..ShapeDef::new(name.clone(), material)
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
) -> Result<(), EditError> {
    require_view(scene, view)?;
    let s = shape_mut(scene, shape)?;
    if s.closed != path.closed {
        return Err(EditError::Refused(format!(
            "shape `{shape}` is {}: its drawing in `{view}` must be too",
            if s.closed { "closed" } else { "open" }
        )));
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
pub fn delete_shapes(scene: &mut SceneDef, names: &[String]) -> Result<(), EditError> {
    for n in names {
        shape_mut(scene, n)?;
    }
    scene.shapes.retain(|s| !names.contains(&s.name));
    prune_order(scene);
    Ok(())
}

/// Renames a shape; the new name must be free and not empty.
pub fn rename_shape(scene: &mut SceneDef, old: &str, new: &str) -> Result<(), EditError> {
    let new = new.trim();
    if new.is_empty() {
        return Err(EditError::Refused("a shape needs a name".into()));
    }
    if new != old && scene.shapes.iter().any(|s| s.name == new) {
        return Err(EditError::taken("shape", new));
    }
    shape_mut(scene, old)?.name = new.to_string();
    rename_in_orders(scene, old, new);
    rename_in_rules(scene, old, new);
    Ok(())
}

/// Moves `shape` one place nearer the front (`+1`) or the back (`-1`) in
/// file order — the order that breaks depth ties (later is in front).
pub fn reorder_shape(scene: &mut SceneDef, shape: &str, step: i32) -> Result<(), EditError> {
    let i = scene
        .shapes
        .iter()
        .position(|s| s.name == shape)
        .ok_or_else(|| EditError::no_such("shape", shape))?;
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
) -> Result<(), EditError> {
    require_view(scene, view)?;
    let s = shape_mut(scene, shape)?;
    s.hidden.retain(|v| v != view);
    if hidden {
        s.hidden.push(view.to_string());
    }
    Ok(())
}

/// Adds a shading-constraint curve to `shape` in `view`.
pub fn add_constraint(
    scene: &mut SceneDef,
    shape: &str,
    view: &str,
    kind: ConstraintKind,
    path: &ContourPath,
) -> Result<(), EditError> {
    require_view(scene, view)?;
    let closed_kind = matches!(kind, ConstraintKind::Bump | ConstraintKind::Dent);
    if closed_kind != path.closed {
        return Err(EditError::Refused(format!(
            "a {kind:?} constraint is drawn as {} curve",
            if closed_kind { "a closed" } else { "an open" }
        )));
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
pub fn add_key_view(scene: &mut SceneDef, orientation: Orientation) -> Result<String, EditError> {
    let o = orientation.normalized();
    let (pitch, yaw) = (o.pitch.to_degrees(), o.yaw.to_degrees());
    let loaded = crate::editor::document::checked(scene, "scene")?;
    let model = Model::build(&loaded).map_err(|e| EditError::Invalid(e.to_string()))?;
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
pub fn delete_key_view(scene: &mut SceneDef, view: &str) -> Result<(), EditError> {
    require_view(scene, view)?;
    if scene.views.len() == 1 {
        return Err(EditError::Refused(format!(
            "`{view}` is the only view: a model needs one"
        )));
    }
    scene.views.retain(|v| v.name != view);
    for s in &mut scene.shapes {
        s.contours.0.retain(|(v, _)| v != view);
        s.hidden.retain(|v| v != view);
        s.styles.0.retain(|(v, _)| v != view);
        s.constraints.retain(|c| c.view != view);
    }
    // Shapes drawn only there go with it.
    scene.shapes.retain(|s| !s.contours.is_empty());
    prune_order(scene);
    Ok(())
}
