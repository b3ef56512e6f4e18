//! Each key view's `variant_orders`: known parameters at their key values
//! (a channel of the model's expressions, added when new), known shapes,
//! each listed once; resolved to the rules of
//! [`crate::math::variant_order`]: every pair of shapes listed the other
//! way round from the view's `order` (a pair the view's order does not
//! rank is left to the depth order). In a `mirror` scene each rule also
//! holds, for the twins, from its view's mirror (where no view is drawn),
//! on the mirrored channel.

use super::*;
use crate::math::expression::Expressions;
use crate::math::mirror_twins::MirrorTwins;
use crate::math::variant_order::VariantOrderRule;

/// The rules of every view's `variant_orders`, a problem for each bad one.
pub(super) fn resolve_variant_orders(
    scene: &SceneDef,
    expressions: &mut Expressions,
    problems: &mut Problems,
) -> Vec<VariantOrderRule> {
    let mut rules = Vec::new();
    for (v, view) in scene.views.iter().enumerate() {
        let rank: HashMap<&str, usize> = view
            .order
            .iter()
            .enumerate()
            .map(|(k, name)| (name.as_str(), k))
            .collect();
        let orientation = Orientation::from_degrees(view.pitch, view.yaw);
        for (i, def) in view.variant_orders.iter().enumerate() {
            let path = |rest: &[PathKey]| {
                let mut p = vec![Field("views"), Index(v), Field("variant_orders"), Index(i)];
                p.extend_from_slice(rest);
                p
            };
            let label = format!("view {:?}, variant order {i}", view.name);
            if def.at.is_empty() {
                problems.report(
                    path(&[Field("at")]),
                    format!("{label}: `at` names no parameter"),
                );
                continue;
            }
            let here = |name: &str| path(&[Field("at"), Key(name.into())]);
            let (terms, bad) = terms_at(scene, &label, &def.at, &here, expressions, problems);
            let shapes = order_shapes(scene, &label, &def.order, &path, problems);
            let Some(shapes) = shapes.filter(|_| !bad) else {
                continue;
            };
            let channel = expressions.add_channel(&terms);
            for (k, &(a, name_a)) in shapes.iter().enumerate() {
                for &(b, name_b) in &shapes[k + 1..] {
                    // Listed a then b (b in front); the view ranks b first.
                    if let (Some(ra), Some(rb)) = (rank.get(name_a), rank.get(name_b))
                        && ra > rb
                    {
                        rules.push(VariantOrderRule {
                            channel,
                            view: orientation,
                            front: b,
                            behind: a,
                        });
                    }
                }
            }
        }
    }
    rules
}

/// `rules` and, in a mirror scene (`twins` given), each one's mirror: the
/// twins' pair from the mirrored view (pitch, −yaw), where no key view is
/// drawn, on the mirrored channel; a mirror equal to its rule is dropped.
pub(super) fn with_mirrors(
    rules: Vec<VariantOrderRule>,
    scene: &SceneDef,
    twins: Option<&MirrorTwins>,
    expressions: &Expressions,
) -> Vec<VariantOrderRule> {
    let Some(twins) = twins else {
        return rules;
    };
    let drawn = |o: Orientation| {
        scene.views.iter().any(|v| {
            let w = Orientation::from_degrees(v.pitch, v.yaw);
            w.basis().back.dot(o.basis().back) > 1.0 - 1e-9
        })
    };
    let mirrors: Vec<VariantOrderRule> = rules
        .iter()
        .map(|r| VariantOrderRule {
            channel: expressions.mirrored(r.channel),
            view: Orientation {
                pitch: r.view.pitch,
                yaw: -r.view.yaw,
            }
            .normalized(),
            front: twins.shape(r.front),
            behind: twins.shape(r.behind),
        })
        .filter(|m| !drawn(m.view) && !rules.contains(m))
        .collect();
    rules.into_iter().chain(mirrors).collect()
}

/// The shapes `order` names, by index with their names; `None` (reported)
/// when one is unknown or listed twice.
fn order_shapes<'a>(
    scene: &SceneDef,
    label: &str,
    order: &'a [String],
    path: &dyn Fn(&[PathKey]) -> Vec<PathKey>,
    problems: &mut Problems,
) -> Option<Vec<(usize, &'a str)>> {
    let mut shapes = Vec::with_capacity(order.len());
    let mut bad = false;
    for (k, name) in order.iter().enumerate() {
        let at = path(&[Field("order"), Index(k)]);
        match scene.shapes.iter().position(|s| s.name == *name) {
            _ if order[..k].contains(name) => {
                problems.report(at, format!("{label}: {name:?} is listed twice"));
                bad = true;
            }
            Some(s) => shapes.push((s, name.as_str())),
            None => {
                let names = scene.shapes.iter().map(|s| s.name.as_str());
                let message =
                    crate::scene::unknown_name::unknown_name("shape", "shapes", name, names);
                problems.report(at, format!("{label}: {message}"));
                bad = true;
            }
        }
    }
    (!bad).then_some(shapes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn in_a_mirror_scene_a_variant_order_also_holds_for_the_twins_from_the_mirrored_view() {
        let scene: SceneDef = ron::from_str(
            "(version: 1, views: [(name: \"front\", pitch: 0.0, yaw: 0.0), \
             (name: \"side\", pitch: 0.0, yaw: 50.0)], materials: [], shapes: [])",
        )
        .unwrap();
        // Shapes: 0 face, 1 hand_L, 2 hand_R (twins), 3 tongue (lone).
        let twins = MirrorTwins {
            shapes: vec![0, 2, 1, 3],
            parts: Vec::new(),
            lone: vec![false; 4],
        };
        let rule = |view: f64, front: usize, behind: usize| VariantOrderRule {
            channel: 0,
            view: Orientation::from_degrees(0.0, view),
            front,
            behind,
        };
        let expressions = Expressions::default();
        let rules = vec![rule(50.0, 1, 0), rule(0.0, 3, 0)];
        let all = with_mirrors(rules.clone(), &scene, Some(&twins), &expressions);
        // The side's rule mirrored to yaw −50 for hand_R; the front is its
        // own mirror, drawn, so its rule stays alone.
        assert_eq!(all.len(), 3, "{all:?}");
        assert_eq!(all[2].front, 2);
        assert_eq!(all[2].behind, 0);
        assert!((all[2].view.yaw + 50f64.to_radians()).abs() < 1e-12);
        assert_eq!(
            with_mirrors(rules.clone(), &scene, None, &expressions),
            rules
        );
    }
}
