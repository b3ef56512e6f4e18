//! Edits of the shapes themselves, as functions of the scene definition:
//! add one, set or read its drawing in a key view, delete, rename, move it
//! in file order, hide it in a view, add a shading constraint. Each returns
//! a message naming the culprit when it cannot be done;
//! [`crate::editor::document::Document::apply`] runs each as one undo step
//! and validates the result.

use crate::editor::edit_error::EditError;
use crate::editor::rules::commands::rename_in_rules;
use crate::editor::scene_lookup::{require_view, shape_mut, unique_name};
use crate::editor::shapes::order::{prune_order, put_on_top, rename_in_orders};
use crate::math::contour_path::ContourPath;
use crate::scene::SceneDef;
use crate::scene::format::{ConstraintDef, ConstraintKind, ShapeDef};
use crate::scene::ordered_map::OrderedMap;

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
