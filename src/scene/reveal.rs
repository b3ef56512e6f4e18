//! Shapes an expression reveals: teeth and a tongue drawn only in the open
//! mouth.
//!
//! A revealed shape is hidden at rest in a key view and shown by a variant
//! there. Its rest drawing, which nothing shows, is what it blends from:
//! the variant's drawing pulled into its **container** as the container
//! closes — the smallest closed shape that holds the revealed shape's
//! centre in the variant's drawing (the mouth) — by the map that takes the
//! container's box at the variant to its box at rest (per axis
//! `x ↦ r₀ + (x − v₀)·s`, `s` = rest width over variant width, kept in
//! [[`LEAST_GROWTH`], 1] about the shape's centre, which goes to the same
//! place in the box). Between the keys the shape grows out of its
//! container with it (an affine change of the container keeps what it
//! holds inside it) and fades in: a shape that only an expression shows is
//! painted with its blended visibility as its opacity (see
//! [`crate::math::pose::PosedShape::opacity`]), so halfway is half grown
//! and half opaque, never popped. Without a container the rest drawing is
//! the variant's own (the shape only fades).

use super::format::{SceneDef, VariantDef};
use super::ordered_map::OrderedMap;
use kurbo::{Affine, BezPath, Point, Rect, Shape};

/// The smallest fraction of its drawn size, per axis, a revealed shape's
/// rest drawing keeps (a container closed to a line would give a contour
/// of no area, which cannot be sampled).
pub const LEAST_GROWTH: f64 = 0.1;

/// The rest drawing (SVG path data) of a shape revealed as `drawn`, among
/// the closed shapes `containers` given as (drawing at the variant,
/// drawing at rest); `None` if `drawn` does not parse.
pub fn grown_rest_drawing<'a>(
    drawn: &str,
    containers: impl IntoIterator<Item = (&'a str, &'a str)>,
) -> Option<String> {
    let mut path = BezPath::from_svg(drawn).ok()?;
    let centre = path.bounding_box().center();
    let mut best: Option<(f64, Rect, Rect)> = None;
    for (there, rest) in containers {
        let (Ok(there), Ok(rest)) = (BezPath::from_svg(there), BezPath::from_svg(rest)) else {
            continue;
        };
        let area = there.area().abs();
        if there.winding(centre) == 0 || best.is_some_and(|(a, _, _)| a <= area) {
            continue;
        }
        best = Some((area, there.bounding_box(), rest.bounding_box()));
    }
    if let Some((_, there, rest)) = best {
        path.apply_affine(box_map(there, rest, path.bounding_box()));
    }
    Some(path.to_svg())
}

/// The container's map from its box `there` to its box `rest` for a shape
/// whose box is `shape` (see the module docs).
fn box_map(there: Rect, rest: Rect, shape: Rect) -> Affine {
    let scale = |rest: f64, there: f64| {
        if there > 1e-9 {
            (rest / there).clamp(LEAST_GROWTH, 1.0)
        } else {
            1.0
        }
    };
    let fraction = |at: f64, from: f64, extent: f64| {
        if extent > 1e-9 {
            (at - from) / extent
        } else {
            0.5
        }
    };
    let c = shape.center();
    let to = Point::new(
        rest.x0 + fraction(c.x, there.x0, there.width()) * rest.width(),
        rest.y0 + fraction(c.y, there.y0, there.height()) * rest.height(),
    );
    let (sx, sy) = (
        scale(rest.width(), there.width()),
        scale(rest.height(), there.height()),
    );
    Affine::translate(to.to_vec2())
        * Affine::scale_non_uniform(sx, sy)
        * Affine::translate(-c.to_vec2())
}

/// Makes shape `shape` of `scene` revealed in key view `view` at the
/// values `at`, drawn there as `drawn`: hidden at rest in `view` with the
/// rest drawing grown from its container (the other closed shapes drawn
/// in `view`, each at its variant at `at` if it has one), shown by a
/// variant at `at`. A variant it had there at `at` is replaced. `Err` if
/// `drawn` does not parse.
pub fn reveal_in_variant(
    scene: &mut SceneDef,
    shape: usize,
    view: &str,
    at: &OrderedMap<f64>,
    drawn: String,
) -> Result<(), String> {
    let containers: Vec<(String, String)> = scene
        .shapes
        .iter()
        .enumerate()
        .filter(|&(t, s)| t != shape && s.closed)
        .filter_map(|(_, s)| {
            let rest = s.contours.get(view)?;
            let there = s
                .variants
                .iter()
                .find(|v| v.view == view && v.at == *at)
                .map_or(rest, |v| &v.contour);
            Some((there.clone(), rest.clone()))
        })
        .collect();
    let pairs = containers.iter().map(|(a, b)| (a.as_str(), b.as_str()));
    let rest = grown_rest_drawing(&drawn, pairs).ok_or_else(|| {
        format!(
            "the drawing of {:?} is not SVG path data",
            scene.shapes[shape].name
        )
    })?;
    let def = &mut scene.shapes[shape];
    match def.contours.0.iter_mut().find(|(v, _)| v == view) {
        Some((_, data)) => *data = rest,
        None => def.contours.0.push((view.to_string(), rest)),
    }
    if !def.hidden.iter().any(|v| v == view) {
        def.hidden.push(view.to_string());
    }
    def.variants.retain(|v| !(v.view == view && v.at == *at));
    def.variants.push(VariantDef {
        view: view.to_string(),
        at: at.clone(),
        contour: drawn,
        hidden: Some(false),
    });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::format::ShapeDef;

    #[test]
    fn a_shape_grows_from_its_containers_box_at_rest() {
        // An open mouth 20 × 16 closes to a 20 × 2 sliver 4 lower.
        let there = Rect::new(90.0, 130.0, 110.0, 146.0);
        let rest = Rect::new(90.0, 141.0, 110.0, 143.0);
        // Upper teeth: a band 16 × 4 at the top of the open mouth.
        let teeth = Rect::new(92.0, 130.0, 108.0, 134.0);
        let moved = box_map(there, rest, teeth).transform_rect_bbox(teeth);
        // Same width (the mouth keeps its width), height 4 · 2/16 = 0.5,
        // its centre as far down the sliver as it was down the mouth.
        assert!((moved.width() - 16.0).abs() < 1e-9, "{moved:?}");
        assert!((moved.height() - 0.5).abs() < 1e-9, "{moved:?}");
        let fy = (132.0 - 130.0) / 16.0;
        assert!((moved.center().y - (141.0 + fy * 2.0)).abs() < 1e-9);
        assert!((moved.center().x - 100.0).abs() < 1e-9);
        // A container closed to a line: a tenth of the drawn height.
        let line = Rect::new(90.0, 142.0, 110.0, 142.0);
        let flat = box_map(there, line, teeth).transform_rect_bbox(teeth);
        assert!((flat.height() - 0.4).abs() < 1e-9, "{flat:?}");
    }

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> String {
        format!("M{x0},{y0} L{x1},{y0} L{x1},{y1} L{x0},{y1} Z")
    }

    #[test]
    fn revealing_in_a_variant_hides_the_rest_drawing_inside_the_smallest_container() {
        let mut scene: SceneDef =
            ron::from_str("(version: 1, views: [], materials: [], shapes: [])").unwrap();
        let mut head = ShapeDef::new("head", "skin");
        head.contours
            .0
            .push(("front".into(), rect(0.0, 0.0, 200.0, 200.0)));
        let mut mouth = ShapeDef::new("mouth", "dark");
        mouth
            .contours
            .0
            .push(("front".into(), rect(90.0, 141.0, 110.0, 143.0)));
        let at = OrderedMap(vec![("mouth_open".to_string(), 1.0)]);
        mouth.variants.push(VariantDef {
            view: "front".into(),
            at: at.clone(),
            contour: rect(90.0, 130.0, 110.0, 146.0),
            hidden: None,
        });
        scene.shapes = vec![head, mouth, ShapeDef::new("teeth", "white")];
        reveal_in_variant(&mut scene, 2, "front", &at, rect(92.0, 130.0, 108.0, 134.0)).unwrap();
        let teeth = &scene.shapes[2];
        assert_eq!(teeth.hidden, vec!["front".to_string()]);
        assert_eq!(teeth.variants.len(), 1);
        assert_eq!(teeth.variants[0].hidden, Some(false));
        let rest = BezPath::from_svg(teeth.contours.get("front").unwrap()).unwrap();
        let b = rest.bounding_box();
        // In the mouth's sliver, not the head's box (which would keep it).
        assert!(
            (b.height() - 0.5).abs() < 1e-9 && b.y0 >= 141.0 && b.y1 <= 143.0,
            "{b:?}"
        );
        assert!(reveal_in_variant(&mut scene, 2, "front", &at, "not a path".into()).is_err());
    }
}
