//! What a shape shows at a channel before it has a variant of its own
//! there: at one parameter's key its rest drawing; at a combination the
//! sum of its parameters' own variants, as the model poses it.
//!
//! A combination's variant corrects the sum of its sub-channels (see
//! [`crate::scene::format::VariantDef::at`]): each sub-channel `s` drawn
//! in the view adds `Δs = v(s) − rest − Σ Δt` (`t` the channels inside
//! `s`, fewest parameters first), so before the combination `c` has its
//! own variant it shows `rest + Σ_{s ⊊ c} Δs`. That holds of the contour
//! (its control points, when every drawing has as many segments as the
//! rest one; one that has not adds nothing) and of the visibility (shown
//! 1, hidden 0; at least ½ is shown). A combination's drawing starts from
//! there, so that editing it does not snap the shape back to its rest
//! drawing. Sub-channels drawn only in another key view (which the model
//! carries over) add nothing here.

use crate::editor::parameters::target::same_at;
use crate::math::contour_path::ContourPath;
use crate::scene::format::{ShapeDef, VariantDef};
use crate::scene::ordered_map::OrderedMap;
use kurbo::{CubicBez, Point};

/// The non-empty channels inside `at` (its proper subsets), fewest parameters first.
pub fn sub_channels(at: &OrderedMap<f64>) -> Vec<OrderedMap<f64>> {
    let n = at.len();
    let mut subs: Vec<OrderedMap<f64>> = (1u64..(1u64 << n.min(16)) - 1)
        .map(|mask| {
            OrderedMap(
                at.0.iter()
                    .enumerate()
                    .filter(|(i, _)| mask & (1 << i) != 0)
                    .map(|(_, e)| e.clone())
                    .collect(),
            )
        })
        .collect();
    subs.sort_by_key(OrderedMap::len);
    subs
}

/// Whether channel `inner` lies inside `outer` and is not it.
fn inside(inner: &OrderedMap<f64>, outer: &OrderedMap<f64>) -> bool {
    inner.len() < outer.len() && inner.iter().all(|(n, _)| outer.get(n).is_some())
}

/// `shape`'s variant in `view` at `at`, if it has one.
pub fn variant_of<'a>(
    shape: &'a ShapeDef,
    view: &str,
    at: &OrderedMap<f64>,
) -> Option<&'a VariantDef> {
    shape
        .variants
        .iter()
        .find(|v| v.view == view && same_at(&v.at, at))
}

/// `rest + Σ_{s ⊊ at} Δs` of the values `of` gives each sub-channel's
/// variant (`None`: none there, or one that does not match the rest's length).
fn summed(
    rest: &[f64],
    at: &OrderedMap<f64>,
    of: impl Fn(&OrderedMap<f64>) -> Option<Vec<f64>>,
) -> Vec<f64> {
    let mut deltas: Vec<(OrderedMap<f64>, Vec<f64>)> = Vec::new();
    for sub in sub_channels(at) {
        let Some(drawn) = of(&sub).filter(|d| d.len() == rest.len()) else {
            continue;
        };
        let mut delta: Vec<f64> = drawn.iter().zip(rest).map(|(d, r)| d - r).collect();
        for (_, inner) in deltas.iter().filter(|(t, _)| inside(t, &sub)) {
            for (a, b) in delta.iter_mut().zip(inner) {
                *a -= b;
            }
        }
        deltas.push((sub, delta));
    }
    let mut sum = rest.to_vec();
    for (_, delta) in &deltas {
        for (a, b) in sum.iter_mut().zip(delta) {
            *a += b;
        }
    }
    sum
}

fn control_points(path: &ContourPath) -> Vec<f64> {
    path.segments
        .iter()
        .flat_map(|s| [s.p0, s.p1, s.p2, s.p3])
        .flat_map(|p| [p.x, p.y])
        .collect()
}

fn from_control_points(points: &[f64], closed: bool) -> ContourPath {
    let point = |k: usize| Point::new(points[2 * k], points[2 * k + 1]);
    ContourPath {
        segments: (0..points.len() / 8)
            .map(|i| {
                CubicBez::new(
                    point(4 * i),
                    point(4 * i + 1),
                    point(4 * i + 2),
                    point(4 * i + 3),
                )
            })
            .collect(),
        closed,
    }
}

/// The drawing `shape` shows in `view` at `at` without a variant of its
/// own there: the rest drawing plus its sub-channels' differences (see the
/// module docs); `None` where it is not drawn in `view`.
pub fn implied_contour(shape: &ShapeDef, view: &str, at: &OrderedMap<f64>) -> Option<ContourPath> {
    let rest = ContourPath::parse_svg(shape.contours.get(view)?, shape.closed).ok()?;
    if at.len() < 2 {
        return Some(rest);
    }
    let points = summed(&control_points(&rest), at, |sub| {
        let v = variant_of(shape, view, sub)?;
        ContourPath::parse_svg(&v.contour, shape.closed)
            .ok()
            .map(|p| control_points(&p))
    });
    Some(from_control_points(&points, shape.closed))
}

/// [`implied_contour`] as path data: the text of the rest drawing or of a
/// sub-channel's variant where it is that drawing, else written anew.
pub fn implied_text(shape: &ShapeDef, view: &str, at: &OrderedMap<f64>) -> Option<String> {
    let path = implied_contour(shape, view, at)?;
    let same = |data: &str| ContourPath::parse_svg(data, shape.closed).ok().as_ref() == Some(&path);
    let rest = shape.contours.get(view)?;
    let subs = sub_channels(at);
    let drawn = subs
        .iter()
        .filter_map(|sub| variant_of(shape, view, sub))
        .map(|v| &v.contour);
    Some(
        std::iter::once(rest)
            .chain(drawn)
            .find(|data| same(data))
            .cloned()
            .unwrap_or_else(|| path.to_svg()),
    )
}

/// Whether `shape` is hidden at rest in `view`.
pub fn hidden_at_rest(shape: &ShapeDef, view: &str) -> bool {
    shape.hidden.iter().any(|v| v == view)
}

/// Whether `shape` is shown in `view` at `at` without a variant of its own
/// there (the module docs' sum, shown from ½).
pub fn implied_shown(shape: &ShapeDef, view: &str, at: &OrderedMap<f64>) -> bool {
    let rest_hidden = hidden_at_rest(shape, view);
    let shown = |hidden: bool| if hidden { 0.0 } else { 1.0 };
    let sum = summed(&[shown(rest_hidden)], at, |sub| {
        variant_of(shape, view, sub).map(|v| vec![shown(v.hidden.unwrap_or(rest_hidden))])
    });
    sum[0] >= 0.5
}

/// Whether `shape` is shown in `view` at `at`: as its variant there says,
/// else as its sub-channels make it ([`implied_shown`]).
pub fn shown_at(shape: &ShapeDef, view: &str, at: &OrderedMap<f64>) -> bool {
    match variant_of(shape, view, at) {
        Some(v) => !v.hidden.unwrap_or_else(|| hidden_at_rest(shape, view)),
        None => implied_shown(shape, view, at),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(pairs: &[(&str, f64)]) -> OrderedMap<f64> {
        OrderedMap(pairs.iter().map(|&(n, v)| (n.to_string(), v)).collect())
    }

    fn variant(at: OrderedMap<f64>, contour: &str, hidden: Option<bool>) -> VariantDef {
        VariantDef {
            view: "front".into(),
            at,
            contour: contour.into(),
            hidden,
        }
    }

    #[test]
    fn a_combination_shows_the_sum_of_its_parameters_variants() {
        let mut mouth = ShapeDef::new("mouth", "m");
        mouth
            .contours
            .0
            .push(("front".into(), "M 0 0 L 2 0 L 2 1 Z".into()));
        // mouth_open lowers the last corner by 1, smile moves the second right by 1.
        mouth.variants.push(variant(
            at(&[("mouth_open", 1.0)]),
            "M 0 0 L 2 0 L 2 2 Z",
            None,
        ));
        mouth
            .variants
            .push(variant(at(&[("smile", 1.0)]), "M 0 0 L 3 0 L 2 1 Z", None));
        let both = at(&[("mouth_open", 1.0), ("smile", 1.0)]);
        let expected = ContourPath::parse_svg("M 0 0 L 3 0 L 2 2 Z", true).unwrap();
        assert_eq!(implied_contour(&mouth, "front", &both), Some(expected));
        // One parameter alone starts from the rest drawing.
        let rest = ContourPath::parse_svg("M 0 0 L 2 0 L 2 1 Z", true).unwrap();
        assert_eq!(
            implied_contour(&mouth, "front", &at(&[("blink", 1.0)])),
            Some(rest)
        );
        assert_eq!(implied_contour(&mouth, "side", &both), None);
        // A drawing of another length adds nothing.
        mouth.variants[1].contour = "M 0 0 L 3 0 L 3 1 L 2 1 Z".into();
        let opened = ContourPath::parse_svg("M 0 0 L 2 0 L 2 2 Z", true).unwrap();
        assert_eq!(implied_contour(&mouth, "front", &both), Some(opened));
    }

    #[test]
    fn a_shape_revealed_by_one_parameter_shows_in_its_combinations_until_hidden_there() {
        let mut teeth = ShapeDef::new("teeth", "m");
        teeth
            .contours
            .0
            .push(("front".into(), "M 0 0 L 1 0 L 1 1 Z".into()));
        teeth.hidden.push("front".into());
        let open = at(&[("mouth_open", 1.0)]);
        let both = at(&[("mouth_open", 1.0), ("smile", 1.0)]);
        assert!(!shown_at(&teeth, "front", &open) && !shown_at(&teeth, "front", &both));
        teeth
            .variants
            .push(variant(open.clone(), "M 0 0 L 1 0 L 1 1 Z", Some(false)));
        assert!(shown_at(&teeth, "front", &open));
        assert!(shown_at(&teeth, "front", &both), "the sum: revealed");
        assert!(!shown_at(&teeth, "front", &at(&[("smile", 1.0)])));
        // The combination's own variant without an override stands as the rest: hidden.
        teeth
            .variants
            .push(variant(both.clone(), "M 0 0 L 1 0 L 1 1 Z", None));
        assert!(!shown_at(&teeth, "front", &both));
        assert_eq!(sub_channels(&both).len(), 2);
        assert_eq!(sub_channels(&open).len(), 0);
    }
}
