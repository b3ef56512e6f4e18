//! Each key view's `variant_orders`: known parameters at their key values
//! (a channel of the model's expressions, added when new), known shapes,
//! each listed once; resolved to the rules of
//! [`crate::math::variant_order`]: every pair of shapes listed the other
//! way round from the view's `order` (a pair the view's order does not
//! rank is left to the depth order).

use super::*;
use crate::math::expression::Expressions;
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
