//! Edits of the drawn order and of the groups: raise and lower a shape in a
//! key view's paint order, group and ungroup shapes, and keep the views'
//! orders and the scene's parts true when shapes are renamed, added or
//! deleted. Like every command, each is a function of the scene
//! definition, run as one undo step by the document.

use crate::editor::edit_error::EditError;
use crate::math::orientation::Orientation;
use crate::math::paint_order::{PaintOrder, Unit, drawings_overlap};
use crate::math::pose::ModelPose;
use crate::model::Model;
use crate::scene::SceneDef;
use crate::scene::parts::{group_path, group_paths};

/// Drops from the views' orders (their variant orders too; one left empty
/// goes) the shapes that no longer exist, from
/// the parts the groups no shape is in any more, and the rules and
/// expressions that name either
/// ([`crate::editor::rules::commands::prune_rules`]).
pub fn prune_order(scene: &mut SceneDef) {
    let shapes: Vec<String> = scene.shapes.iter().map(|s| s.name.clone()).collect();
    for view in &mut scene.views {
        view.order.retain(|n| shapes.contains(n));
        for entry in &mut view.variant_orders {
            entry.order.retain(|n| shapes.contains(n));
        }
        view.variant_orders.retain(|e| !e.order.is_empty());
    }
    let groups = group_paths(&scene.shapes);
    scene.parts.retain(|p| groups.contains(p));
    crate::editor::rules::commands::prune_rules(scene);
}

/// Renames shape `old` to `new` in every view's order and variant orders.
pub fn rename_in_orders(scene: &mut SceneDef, old: &str, new: &str) {
    let orders = scene.views.iter_mut().flat_map(|v| {
        std::iter::once(&mut v.order).chain(v.variant_orders.iter_mut().map(|e| &mut e.order))
    });
    for name in orders.flatten() {
        if name == old {
            *name = new.to_string();
        }
    }
}

/// Puts `shape`, newly drawn in `view`, on top of that view's order when
/// the view has one (a new drawing goes on top, as in any drawing program).
pub fn put_on_top(scene: &mut SceneDef, view: &str, shape: &str) {
    if let Some(v) = scene.views.iter_mut().find(|v| v.name == view)
        && !v.order.is_empty()
        && !v.order.iter().any(|n| n == shape)
    {
        v.order.push(shape.to_string());
    }
}

/// Raises (`step > 0`) or lowers (`step < 0`) `shape` in `view`'s paint
/// order, past the next shape or part of its own level (its part, or the
/// top level) that it overlaps in that view's drawing — as Inkscape's Raise
/// and Lower step over the next overlapping object, a whole group at once —
/// or to the top or bottom of its level when none does. A view without an
/// order gets the one the model paints there now. (At a variant target,
/// [`crate::editor::shapes::variant_order`] edits the view's order there.)
pub fn restack_in_view(
    scene: &mut SceneDef,
    view: &str,
    shape: &str,
    step: i32,
) -> Result<(), EditError> {
    let v = scene
        .views
        .iter()
        .position(|v| v.name == view)
        .ok_or_else(|| EditError::no_such("view", view))?;
    let loaded = crate::editor::document::checked(scene, "scene")?;
    let model = Model::build(&loaded).map_err(|e| EditError::Invalid(e.to_string()))?;
    let def = &scene.views[v];
    let pose = model.pose(Orientation::from_degrees(def.pitch, def.yaw));
    let order = order_in_view(scene, &def.order, &pose);
    let paint = &loaded.parsed.paint;
    scene.views[v].order = restacked(scene, paint, &pose, order, view, shape, step)?;
    Ok(())
}

/// `order` (shape names, back to front) with `shape` (added on top when
/// not in it) raised or lowered as [`restack_in_view`] says, the overlaps
/// taken from `pose` (the view's drawing), the levels from `paint`.
pub fn restacked(
    scene: &SceneDef,
    paint: &PaintOrder,
    pose: &ModelPose,
    mut order: Vec<String>,
    view: &str,
    shape: &str,
    step: i32,
) -> Result<Vec<String>, EditError> {
    let s = shape_drawn_in(scene, shape, view)?;
    let i = match order.iter().position(|n| n == shape) {
        Some(i) => i,
        None => {
            order.push(shape.to_string());
            order.len() - 1
        }
    };
    let moved = order.remove(i);
    // The shape moves among the units of its level (its part's shapes and
    // parts), stepping over a whole part at once: a part holds together.
    let units: Vec<Option<Unit>> = order
        .iter()
        .map(|n| unit_at_level(scene, paint, s, n))
        .collect();
    // The unit of order[j] when it is of this level and overlaps the shape.
    let overlapping = |j: usize| units[j].filter(|_| overlap_in_pose(scene, pose, s, &order[j]));
    let target = restack_target(&units, i, step, overlapping);
    order.insert(target, moved);
    Ok(order)
}

/// A view's paint order: its own, or when it has none the order the
/// model paints there now (`pose`).
pub fn order_in_view(scene: &SceneDef, own: &[String], pose: &ModelPose) -> Vec<String> {
    if own.is_empty() {
        pose.draw_order
            .iter()
            .map(|&s| scene.shapes[s].name.clone())
            .collect()
    } else {
        own.to_vec()
    }
}

/// The index of `shape`, refused unless it is drawn in `view`.
fn shape_drawn_in(scene: &SceneDef, shape: &str, view: &str) -> Result<usize, EditError> {
    let Some(s) = scene.shapes.iter().position(|s| s.name == shape) else {
        return Err(EditError::no_such("shape", shape));
    };
    if !scene.shapes[s]
        .contours
        .0
        .iter()
        .any(|(name, _)| name == view)
    {
        return Err(EditError::Refused(format!(
            "`{shape}` is not drawn in `{view}`"
        )));
    }
    Ok(s)
}

/// Whether shape `s` and shape `name` both show in `pose` and their
/// drawings there overlap.
fn overlap_in_pose(scene: &SceneDef, pose: &ModelPose, s: usize, name: &str) -> bool {
    scene
        .shapes
        .iter()
        .position(|x| x.name == name)
        .is_some_and(|o| {
            let (a, b) = (&pose.shapes[s], &pose.shapes[o]);
            a.visible()
                && b.visible()
                && drawings_overlap(
                    &a.points,
                    scene.shapes[s].closed,
                    &b.points,
                    scene.shapes[o].closed,
                )
        })
}

/// The unit of shape `s`'s level (its part) that shape `name` belongs to:
/// itself when it lies in that part, else its enclosing part that does; none
/// when it lies outside the level.
fn unit_at_level(scene: &SceneDef, paint: &PaintOrder, s: usize, name: &str) -> Option<Unit> {
    let level = paint.shape_parts[s];
    let t = scene.shapes.iter().position(|x| x.name == name)?;
    let mut part = paint.shape_parts[t];
    if part == level {
        return Some(Unit::Shape(t));
    }
    for _ in 0..paint.part_parents.len() {
        let p = part?;
        if paint.part_parents[p] == level {
            return Some(Unit::Part(p));
        }
        part = paint.part_parents[p];
    }
    None
}

/// Where the shape taken from place `i` goes among `units` (the others'
/// units at its level): raised (`step > 0`) past the whole of the next
/// unit that `overlapping` finds, else to the top of its level; lowered
/// likewise below the previous one, else to the bottom.
fn restack_target(
    units: &[Option<Unit>],
    i: usize,
    step: i32,
    overlapping: impl Fn(usize) -> Option<Unit>,
) -> usize {
    let past = |u: Unit| (0..units.len()).filter(move |&k| units[k] == Some(u));
    if step > 0 {
        match (i..units.len()).find_map(&overlapping) {
            Some(u) => past(u).max(),
            None => units.iter().rposition(Option::is_some),
        }
        .map_or(i, |k| k + 1)
    } else {
        match (0..i).rev().find_map(&overlapping) {
            Some(u) => past(u).min(),
            None => units.iter().position(Option::is_some),
        }
        .unwrap_or(i)
    }
}

/// `base`, or `base 2`, `base 3`, … — the first name no group of the scene
/// has at any level (a new group's name, unambiguous in any path).
pub fn free_group_name(scene: &SceneDef, base: &str) -> String {
    let taken: Vec<&str> = scene
        .shapes
        .iter()
        .flat_map(|s| s.groups.iter().map(String::as_str))
        .collect();
    crate::editor::scene_lookup::unique_name(base, taken.iter().copied())
}

/// Puts the shapes `names` into a new group `name`, inside the innermost
/// group they all share, and makes it a part (they then turn as one and
/// keep their order). Returns the new group's path.
pub fn group_shapes(
    scene: &mut SceneDef,
    names: &[String],
    name: &str,
) -> Result<String, EditError> {
    let name = name.trim();
    if name.is_empty() || name.contains('/') {
        return Err(EditError::Refused(
            "a group needs a name without `/`".into(),
        ));
    }
    if names.is_empty() {
        return Err(EditError::Refused("select the shapes to group".into()));
    }
    let chosen: Vec<usize> = names
        .iter()
        .map(|n| {
            scene
                .shapes
                .iter()
                .position(|s| s.name == *n)
                .ok_or_else(|| EditError::no_such("shape", n))
        })
        .collect::<Result<_, _>>()?;
    // The longest group path they all start with.
    let first = &scene.shapes[chosen[0]].groups;
    let shared = (0..=first.len())
        .rev()
        .find(|&d| {
            chosen
                .iter()
                .all(|&s| scene.shapes[s].groups.get(..d) == Some(&first[..d]))
        })
        .unwrap_or(0);
    let parent: Vec<String> = first[..shared].to_vec();
    let mut path_groups = parent.clone();
    path_groups.push(name.to_string());
    let path = group_path(&path_groups, path_groups.len());
    if group_paths(&scene.shapes).contains(&path) {
        return Err(EditError::taken("group", path));
    }
    // Parts inside the moved groups move with them.
    let moved_parts: Vec<String> = scene
        .parts
        .iter()
        .filter(|p| {
            chosen.iter().any(|&s| {
                let groups = &scene.shapes[s].groups;
                (shared + 1..=groups.len()).any(|d| group_path(groups, d) == **p)
            })
        })
        .cloned()
        .collect();
    for &s in &chosen {
        let groups = &mut scene.shapes[s].groups;
        groups.insert(shared, name.to_string());
    }
    let prefix = group_path(&parent, parent.len());
    for part in moved_parts {
        let rest = if prefix.is_empty() {
            part.as_str()
        } else {
            part.strip_prefix(&format!("{prefix}/")).unwrap_or(&part)
        };
        scene.parts.push(format!("{path}/{rest}"));
    }
    scene.parts.push(path.clone());
    prune_order(scene);
    Ok(path)
}

/// The innermost group all of `names` are in, if any.
pub fn shared_group(scene: &SceneDef, names: &[String]) -> Option<String> {
    let groups: Vec<&Vec<String>> = names
        .iter()
        .filter_map(|n| scene.shapes.iter().find(|s| s.name == *n))
        .map(|s| &s.groups)
        .collect();
    let first = groups.first()?;
    let depth = (1..=first.len())
        .rev()
        .find(|&d| groups.iter().all(|g| g.get(..d) == Some(&first[..d])))?;
    Some(group_path(first, depth))
}

/// Dissolves the group `path`: its shapes and groups move into its parent,
/// and it is no longer a part (the parts inside it stay parts).
pub fn ungroup(scene: &mut SceneDef, path: &str) -> Result<(), EditError> {
    let depth = path.split('/').count();
    let mut found = false;
    for shape in &mut scene.shapes {
        if shape.groups.len() >= depth && group_path(&shape.groups, depth) == path {
            shape.groups.remove(depth - 1);
            found = true;
        }
    }
    if !found {
        return Err(EditError::no_such("group", path));
    }
    let parent = path.rsplit_once('/').map(|(p, _)| p.to_string());
    let mut parts = Vec::new();
    for part in &scene.parts {
        let moved = if part == path {
            continue;
        } else if let Some(rest) = part.strip_prefix(&format!("{path}/")) {
            match &parent {
                Some(parent) => format!("{parent}/{rest}"),
                None => rest.to_string(),
            }
        } else {
            part.clone()
        };
        if !parts.contains(&moved) {
            parts.push(moved);
        }
    }
    scene.parts = parts;
    prune_order(scene);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::parse_scene;

    /// Three overlapping squares a, b, c and a far one d, drawn in one view in that order.
    fn scene() -> SceneDef {
        let text = r##"(version: 1,
            views: [(name: "front", pitch: 0, yaw: 0, order: ["a", "b", "c", "d"])],
            materials: [(name: "m", base_color: "#808080")],
            shapes: [
                (name: "a", material: "m", contours: {"front": "M 0 0 L 1 0 L 1 1 L 0 1 Z"}),
                (name: "b", material: "m", contours: {"front": "M 0.5 0 L 1.5 0 L 1.5 1 L 0.5 1 Z"}, groups: ["G"]),
                (name: "c", material: "m", contours: {"front": "M 0.2 0.2 L 1.2 0.2 L 1.2 1.2 L 0.2 1.2 Z"}, groups: ["G", "H"]),
                (name: "d", material: "m", contours: {"front": "M 5 5 L 6 5 L 6 6 L 5 6 Z"}),
            ],
            parts: ["G", "G/H"])"##;
        parse_scene(text, "test").unwrap().def
    }

    fn order(scene: &SceneDef) -> Vec<&str> {
        scene.views[0].order.iter().map(String::as_str).collect()
    }

    #[test]
    fn raising_and_lowering_step_past_the_next_overlapping_shape_or_part() {
        let mut s = scene();
        // a steps over the whole part G (b, and c in G/H), not into it.
        restack_in_view(&mut s, "front", "a", 1).unwrap();
        assert_eq!(order(&s), ["b", "c", "a", "d"]);
        restack_in_view(&mut s, "front", "a", -1).unwrap();
        assert_eq!(order(&s), ["a", "b", "c", "d"]);
        // d overlaps nothing: it goes to the bottom of its level.
        restack_in_view(&mut s, "front", "d", -1).unwrap();
        assert_eq!(order(&s), ["d", "a", "b", "c"]);
        // Inside G, b steps over the part G/H.
        restack_in_view(&mut s, "front", "b", 1).unwrap();
        assert_eq!(order(&s), ["d", "a", "c", "b"]);
        assert!(crate::editor::document::checked(&s, "t").is_ok());
        assert!(restack_in_view(&mut s, "side", "a", 1).is_err());
    }

    #[test]
    fn grouping_and_ungrouping_keep_parts_and_orders_true() {
        assert_eq!(free_group_name(&scene(), "G"), "G 2");
        assert_eq!(
            free_group_name(&scene(), "H"),
            "H 2",
            "a name taken at any level"
        );
        assert_eq!(free_group_name(&scene(), "Group"), "Group");
        let mut s = scene();
        // b and c share G: the new group goes inside it, and G/H moves along.
        let path = group_shapes(&mut s, &["b".into(), "c".into()], "Eye").unwrap();
        assert_eq!(path, "G/Eye");
        assert_eq!(s.shapes[2].groups, ["G", "Eye", "H"]);
        assert!(s.parts.contains(&"G/Eye/H".to_string()) && !s.parts.contains(&"G/H".to_string()));
        assert!(crate::editor::document::checked(&s, "t").is_ok());
        assert_eq!(
            shared_group(&s, &["b".into(), "c".into()]).as_deref(),
            Some("G/Eye")
        );
        ungroup(&mut s, "G/Eye").unwrap();
        assert_eq!(s.shapes[2].groups, ["G", "H"]);
        assert_eq!(s.parts, ["G", "G/H"]);
        // a and d share nothing: a top-level group.
        assert_eq!(
            group_shapes(&mut s, &["a".into(), "d".into()], "Pair").unwrap(),
            "Pair"
        );
        group_shapes(&mut s, &["b".into()], "Solo").unwrap();
        assert_eq!(s.shapes[1].groups, ["G", "Solo"]);
        // d's new group beside a's, under the same name, would be the same group.
        group_shapes(&mut s, &["a".into()], "Inner").unwrap();
        assert!(
            group_shapes(&mut s, &["d".into()], "Inner").is_err(),
            "Pair/Inner exists"
        );
        assert!(ungroup(&mut s, "Nothing").is_err());
        // Deleting shapes prunes the orders and the parts left empty.
        s.shapes.retain(|shape| shape.name != "c");
        prune_order(&mut s);
        assert_eq!(order(&s), ["a", "b", "d"]);
        assert!(!s.parts.contains(&"G/H".to_string()));
        assert!(crate::editor::document::checked(&s, "t").is_ok());
    }

    #[test]
    fn renaming_and_deleting_shapes_carry_the_variant_orders_along() {
        let mut s = scene();
        s.parameters = vec![crate::scene::format::ParameterDef {
            name: "p".into(),
            min: 0.0,
            max: 1.0,
            rest: 0.0,
            keys: vec![1.0],
            names: Default::default(),
        }];
        s.views[0].variant_orders = vec![crate::scene::format::VariantOrderDef {
            at: crate::scene::ordered_map::OrderedMap(vec![("p".into(), 1.0)]),
            order: vec!["d".into(), "a".into()],
        }];
        assert!(crate::editor::document::checked(&s, "t").is_ok());
        rename_in_orders(&mut s, "d", "far");
        s.shapes[3].name = "far".into();
        assert_eq!(s.views[0].variant_orders[0].order, ["far", "a"]);
        assert!(crate::editor::document::checked(&s, "t").is_ok());
        s.shapes.retain(|shape| shape.name != "a");
        prune_order(&mut s);
        assert_eq!(s.views[0].variant_orders[0].order, ["far"]);
        s.shapes.retain(|shape| shape.name != "far");
        prune_order(&mut s);
        assert!(s.views[0].variant_orders.is_empty(), "an empty one goes");
        assert!(crate::editor::document::checked(&s, "t").is_ok());
    }
}
