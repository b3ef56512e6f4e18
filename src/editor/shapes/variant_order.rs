//! A key view's paint order at a variant target (a key value or a
//! combination, see [`crate::editor::parameters::target`]): raise and
//! lower a shape there, as at rest ([`crate::editor::shapes::order`]) but
//! over the drawing the model shows at the target, writing the view's
//! `variant_orders` entry at those values.
//!
//! An entry swaps every pair it lists the other way round from the view's
//! `order` (see [`crate::scene::format::VariantOrderDef`]), so the shapes
//! it moves must be in `order`: a view without one gets the order the
//! model paints there at rest, and a shape missing from it joins it where
//! the model paints it at rest. A new entry starts from the view's `order`
//! (at a combination, from the entry of the largest channel inside it
//! that has one: what the model paints there); an entry that comes to
//! swap nothing goes.

use crate::editor::edit_error::EditError;
use crate::editor::parameters::combination::sub_channels;
use crate::editor::parameters::target::{canonical_at, require_channel, same_at, target_values};
use crate::editor::shapes::order::{order_in_view, restacked};
use crate::math::orientation::Orientation;
use crate::model::Model;
use crate::scene::SceneDef;
use crate::scene::format::{VariantOrderDef, ViewDef};
use crate::scene::ordered_map::OrderedMap;

/// `view`'s paint order entry at `at`, if it has one.
pub fn variant_order<'a>(view: &'a ViewDef, at: &OrderedMap<f64>) -> Option<&'a VariantOrderDef> {
    view.variant_orders.iter().find(|o| same_at(&o.at, at))
}

/// The pairs `entry` lists the other way round from `order`, as (in front,
/// behind): the swaps it makes.
pub fn swapped_pairs(entry: &[String], order: &[String]) -> Vec<(String, String)> {
    let rank = |n: &String| order.iter().position(|o| o == n);
    let mut pairs = Vec::new();
    for (k, behind) in entry.iter().enumerate() {
        for front in &entry[k + 1..] {
            if let (Some(rb), Some(rf)) = (rank(behind), rank(front))
                && rb > rf
            {
                pairs.push((front.clone(), behind.clone()));
            }
        }
    }
    pairs
}

/// `order` with `name` put in after the last of its names that comes
/// before `name` in `reference` (first when none does; last when
/// `reference` does not hold `name`); unchanged when it holds `name`.
fn joined(mut order: Vec<String>, name: &str, reference: &[String]) -> Vec<String> {
    if order.iter().any(|n| n == name) {
        return order;
    }
    let Some(r) = reference.iter().position(|n| n == name) else {
        order.push(name.to_string());
        return order;
    };
    let before = &reference[..r];
    let at = order
        .iter()
        .rposition(|n| before.contains(n))
        .map_or(0, |k| k + 1);
    order.insert(at, name.to_string());
    order
}

/// Raises (`step > 0`) or lowers (`step < 0`) `shape` in `view`'s paint
/// order at `at` (see the module docs), past the next shape or part it
/// overlaps in the drawing the model shows there, as
/// [`crate::editor::shapes::order::restack_in_view`] does at rest.
pub fn restack_in_variant(
    scene: &mut SceneDef,
    view: &str,
    at: &OrderedMap<f64>,
    shape: &str,
    step: i32,
) -> Result<(), EditError> {
    require_channel(scene, at)?;
    let v = scene
        .views
        .iter()
        .position(|v| v.name == view)
        .ok_or_else(|| EditError::no_such("view", view))?;
    let at = canonical_at(scene, at);
    let loaded = crate::editor::document::checked(scene, "scene")?;
    let model = Model::build(&loaded).map_err(|e| EditError::Invalid(e.to_string()))?;
    let orientation = Orientation::from_degrees(scene.views[v].pitch, scene.views[v].yaw);
    // The view's order, holding the shape (as the model paints at rest).
    let rest_pose = model.pose(orientation);
    let painted: Vec<String> = rest_pose
        .draw_order
        .iter()
        .map(|&s| scene.shapes[s].name.clone())
        .collect();
    let order = order_in_view(scene, &scene.views[v].order, &rest_pose);
    let order = joined(order, shape, &painted);
    // The entry at `at`, or where it starts from, holding the shape.
    let def = &scene.views[v];
    let start = variant_order(def, &at)
        .or_else(|| {
            sub_channels(&at)
                .iter()
                .rev()
                .find_map(|sub| variant_order(def, sub))
        })
        .map_or_else(|| order.clone(), |e| e.order.clone());
    let start = joined(start, shape, &order);
    let pose = model.pose_with(orientation, &target_values(scene, &at));
    let paint = &loaded.parsed.paint;
    let entry = restacked(scene, paint, &pose, start, view, shape, step)?;
    let def = &mut scene.views[v];
    def.order = order;
    let swaps = !swapped_pairs(&entry, &def.order).is_empty();
    match def.variant_orders.iter().position(|o| same_at(&o.at, &at)) {
        Some(i) if swaps => def.variant_orders[i].order = entry,
        Some(i) => {
            def.variant_orders.remove(i);
        }
        None if swaps => def
            .variant_orders
            .push(VariantOrderDef { at, order: entry }),
        None => {}
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::parse_scene;

    /// Overlapping squares back to front a, b, c and a far one d; teeth
    /// over a at mouth_open = 1 only; two parameters.
    fn scene() -> SceneDef {
        let text = r##"(version: 1,
            views: [(name: "front", pitch: 0, yaw: 0, order: ["a", "b", "c", "d"])],
            materials: [(name: "m", base_color: "#808080")],
            shapes: [
                (name: "a", material: "m", contours: {"front": "M 0 0 L 1 0 L 1 1 L 0 1 Z"}),
                (name: "b", material: "m", contours: {"front": "M 0.5 0 L 1.5 0 L 1.5 1 L 0.5 1 Z"}),
                (name: "c", material: "m", contours: {"front": "M 0.2 0.2 L 1.2 0.2 L 1.2 1.2 L 0.2 1.2 Z"}),
                (name: "d", material: "m", contours: {"front": "M 5 5 L 6 5 L 6 6 L 5 6 Z"}),
            ],
            parameters: [
                (name: "mouth_open", min: 0, max: 1, keys: [1.0]),
                (name: "smile", min: 0, max: 1, keys: [1.0]),
            ])"##;
        parse_scene(text, "test").unwrap().def
    }

    fn at(pairs: &[(&str, f64)]) -> OrderedMap<f64> {
        OrderedMap(pairs.iter().map(|&(n, v)| (n.to_string(), v)).collect())
    }

    fn entry(scene: &SceneDef, at: &OrderedMap<f64>) -> Option<Vec<String>> {
        variant_order(&scene.views[0], at).map(|e| e.order.clone())
    }

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn raising_at_a_variant_writes_its_order_and_lowering_back_takes_it_away() {
        let original = scene();
        let mut s = original.clone();
        let open = at(&[("mouth_open", 1.0)]);
        restack_in_variant(&mut s, "front", &open, "a", 1).unwrap();
        assert_eq!(entry(&s, &open), Some(names(&["b", "a", "c", "d"])));
        assert_eq!(
            s.views[0].order, original.views[0].order,
            "the rest's order is left"
        );
        assert_eq!(
            swapped_pairs(&s.views[0].variant_orders[0].order, &s.views[0].order),
            vec![("a".to_string(), "b".to_string())]
        );
        assert!(crate::editor::document::checked(&s, "t").is_ok());
        restack_in_variant(&mut s, "front", &open, "a", -1).unwrap();
        assert_eq!(s, original, "an order that swaps nothing goes");
        // Lowering the bottom shape changes nothing and writes nothing.
        restack_in_variant(&mut s, "front", &open, "a", -1).unwrap();
        assert_eq!(s, original);
        let err = restack_in_variant(&mut s, "side", &open, "a", 1).unwrap_err();
        assert_eq!(err, EditError::no_such("view", "side"));
        assert!(restack_in_variant(&mut s, "front", &open, "nose", 1).is_err());
        assert!(restack_in_variant(&mut s, "front", &at(&[]), "a", 1).is_err());
        assert!(restack_in_variant(&mut s, "front", &at(&[("jaw", 1.0)]), "a", 1).is_err());
        assert_eq!(s, original, "refusals change nothing");
    }

    #[test]
    fn a_combination_starts_from_its_parameters_order() {
        let mut s = scene();
        let open = at(&[("mouth_open", 1.0)]);
        restack_in_variant(&mut s, "front", &open, "a", 1).unwrap();
        let both = at(&[("smile", 1.0), ("mouth_open", 1.0)]);
        // At the combination a is already over b: raising steps it over c.
        restack_in_variant(&mut s, "front", &both, "a", 1).unwrap();
        assert_eq!(entry(&s, &both), Some(names(&["b", "c", "a", "d"])));
        assert_eq!(entry(&s, &open), Some(names(&["b", "a", "c", "d"])));
        assert!(crate::editor::document::checked(&s, "t").is_ok());
    }

    #[test]
    fn a_shape_missing_from_the_views_order_joins_it_where_the_rest_paints_it() {
        for rest in [names(&["a", "c"]), Vec::new()] {
            let mut s = scene();
            s.views[0].order = rest.clone();
            let open = at(&[("mouth_open", 1.0)]);
            restack_in_variant(&mut s, "front", &open, "b", -1).unwrap();
            let order = s.views[0].order.clone();
            assert!(order.contains(&"b".to_string()), "{order:?}");
            assert_eq!(
                order.len(),
                if rest.is_empty() { 4 } else { 3 },
                "{order:?}"
            );
            assert!(crate::editor::document::checked(&s, "t").is_ok());
            match order.iter().position(|n| n == "b") {
                Some(0) => assert_eq!(entry(&s, &open), None, "at the bottom already"),
                Some(k) => {
                    let listed = entry(&s, &open).unwrap();
                    let pos = |n: &str| listed.iter().position(|x| x == n).unwrap();
                    assert!(pos("b") < pos(&order[k - 1]), "{listed:?} from {order:?}");
                }
                None => unreachable!(),
            }
        }
        assert_eq!(
            joined(names(&["a", "c"]), "b", &names(&["a", "b", "c"])),
            names(&["a", "b", "c"])
        );
        assert_eq!(
            joined(names(&["a", "c"]), "x", &names(&["a", "c"])),
            names(&["a", "c", "x"])
        );
    }
}
