//! The scene's parts and drawn orders, checked and resolved to indices: the
//! model's [`PaintOrder`].
//!
//! A shape's `groups` is a path from the outermost group in; a group is
//! named by its path joined with `/` (`"Head/RightEye"`). The groups listed
//! in the scene's `parts` are parts; a shape lies in the innermost part on
//! its path, and a part in the innermost part on its own path's prefixes.

use super::diagnostic::Diagnostic;
use super::format::{SceneDef, SwapPlacement};
use super::mirror_pairs::{Pairing, find_pairs};
use super::source_map::PathKey::{self, Field, Index};
use crate::math::paint_order::PaintOrder;

pub use super::group_paths::{group_path, group_paths};

/// The resolved parts and orders of `scene` and, for a symmetric scene,
/// its mirror twins, with a problem for each unknown or repeated name.
pub fn resolve_paint_order(scene: &SceneDef) -> (PaintOrder, Option<Pairing>, Vec<Diagnostic>) {
    let mut problems = Vec::new();
    let mut report =
        |path: Vec<PathKey>, message: String| problems.push(Diagnostic::new(path, message));
    // Parts: known group paths, each once.
    let mut parts: Vec<&str> = Vec::new();
    let groups = group_paths(&scene.shapes);
    for (i, part) in scene.parts.iter().enumerate() {
        if !groups.contains(part) {
            let known = if groups.is_empty() {
                "no shape has groups".to_string()
            } else {
                format!("the shapes' groups: {}", groups.join(", "))
            };
            report(
                vec![Field("parts"), Index(i)],
                format!("part {part:?} is not a group of any shape ({known})"),
            );
        } else if parts.contains(&part.as_str()) {
            report(
                vec![Field("parts"), Index(i)],
                format!("part {part:?} is listed twice"),
            );
        } else {
            parts.push(part);
        }
    }
    let innermost = |groups: &[String], below: usize| {
        (1..=below.min(groups.len()))
            .rev()
            .find_map(|depth| parts.iter().position(|p| *p == group_path(groups, depth)))
    };
    let shape_parts: Vec<Option<usize>> = scene
        .shapes
        .iter()
        .map(|shape| innermost(&shape.groups, shape.groups.len()))
        .collect();
    let part_parents: Vec<Option<usize>> = parts
        .iter()
        .map(|p| {
            let groups: Vec<String> = p.split('/').map(str::to_string).collect();
            innermost(&groups, groups.len() - 1)
        })
        .collect();
    // Orders: known shapes, each once per view (looked up by name, so a
    // view of 10⁵ shapes is not 10¹⁰ comparisons).
    let mut index_of: std::collections::HashMap<&str, usize> = Default::default();
    for (s, shape) in scene.shapes.iter().enumerate() {
        index_of.entry(shape.name.as_str()).or_insert(s);
    }
    let mut views = Vec::with_capacity(scene.views.len());
    for (v, view) in scene.views.iter().enumerate() {
        let mut order = Vec::with_capacity(view.order.len());
        let mut listed = vec![false; scene.shapes.len()];
        for (i, name) in view.order.iter().enumerate() {
            let at = vec![Field("views"), Index(v), Field("order"), Index(i)];
            match index_of.get(name.as_str()).copied() {
                None => report(
                    at,
                    format!(
                        "view {:?}: order lists {name:?}, which is not a shape",
                        view.name
                    ),
                ),
                Some(s) if listed[s] => report(
                    at,
                    format!("view {:?}: order lists {name:?} twice", view.name),
                ),
                Some(s) => {
                    listed[s] = true;
                    order.push(s);
                }
            }
        }
        views.push(order);
    }
    let pairing = scene.mirror.then(|| {
        let (pairing, pair_problems) = find_pairs(scene, &parts);
        problems.extend(pair_problems);
        pairing
    });
    (
        PaintOrder {
            least_overlap_swaps: scene.swap_placement == SwapPlacement::LeastOverlap,
            mirror: pairing.as_ref().map(|p| p.twins.clone()),
            part_parents,
            shape_parts,
            views,
        },
        pairing,
        problems,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::file::parse_scene;

    #[test]
    fn parts_nest_by_their_paths_and_orders_resolve_to_indices() {
        let text = r##"(version: 1,
            views: [(name: "front", pitch: 0, yaw: 0, order: ["b", "a", "c"])],
            materials: [(name: "m", base_color: "#ffffff")],
            parts: ["Head", "Head/Eye"],
            shapes: [
                (name: "a", material: "m", contours: {"front": "M0 0 L1 0 L0 1 Z"}, groups: ["Head"]),
                (name: "b", material: "m", contours: {"front": "M0 0 L1 0 L0 1 Z"}, groups: ["Head", "Eye", "Loose"]),
                (name: "c", material: "m", contours: {"front": "M0 0 L1 0 L0 1 Z"}, groups: ["Other"]),
            ])"##;
        let scene = parse_scene(text, "test.scene.ron").unwrap().def;
        let (order, _, problems) = resolve_paint_order(&scene);
        assert!(problems.is_empty());
        assert_eq!(order.part_parents, vec![None, Some(0)]);
        assert_eq!(order.shape_parts, vec![Some(0), Some(1), None]);
        assert_eq!(order.views, vec![vec![1, 0, 2]]);
    }
}
