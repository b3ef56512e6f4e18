//! A shape's style in one key view (its `styles`): read with every field
//! filled in, written back keeping only what differs from the shape's own.

use crate::editor::edit_error::EditError;
use crate::editor::scene_lookup::{require_view, shape_mut};
use crate::model::view_styles::own_paint;
use crate::scene::SceneDef;
use crate::scene::color::Color;
use crate::scene::format::{ShapeDef, ViewStyleDef};

/// The shape's own style with every field given (see `docs/scene-format.md`,
/// "Style per key view").
fn own_style(scene: &SceneDef, shape: &ShapeDef) -> ViewStyleDef {
    let base = scene
        .materials
        .iter()
        .find(|m| m.name == shape.material)
        .map_or(Color::BLACK, |m| m.base_color);
    let (_, filled, stroke, width, stroked) = own_paint(shape, base);
    let on = |b: bool| if b { 1.0 } else { 0.0 };
    ViewStyleDef {
        fill: Some(base),
        fill_opacity: Some(on(filled)),
        stroke: Some(stroke),
        stroke_opacity: Some(on(stroked)),
        stroke_width: Some(width),
    }
}

/// Every field of `def`, the shape's own where it says nothing.
fn filled_in(def: &ViewStyleDef, own: &ViewStyleDef) -> ViewStyleDef {
    ViewStyleDef {
        fill: def.fill.or(own.fill),
        fill_opacity: def.fill_opacity.or(own.fill_opacity),
        stroke: def.stroke.or(own.stroke),
        stroke_opacity: def.stroke_opacity.or(own.stroke_opacity),
        stroke_width: def.stroke_width.or(own.stroke_width),
    }
}

/// How `view` paints `shape`, every field given; `None` if either is unknown.
pub fn view_style(scene: &SceneDef, shape: &str, view: &str) -> Option<ViewStyleDef> {
    let s = scene.shapes.iter().find(|s| s.name == shape)?;
    scene.views.iter().find(|v| v.name == view)?;
    let own = own_style(scene, s);
    let def = s.styles.get(view).cloned().unwrap_or_default();
    Some(filled_in(&def, &own))
}

/// The other views (drawing the shape or not) that paint `shape`
/// otherwise than `view`.
pub fn views_styled_otherwise(scene: &SceneDef, shape: &str, view: &str) -> Vec<String> {
    let Some(here) = view_style(scene, shape, view) else {
        return Vec::new();
    };
    scene
        .views
        .iter()
        .filter(|v| v.name != view)
        .filter(|v| view_style(scene, shape, &v.name).is_some_and(|s| s != here))
        .map(|v| v.name.clone())
        .collect()
}

/// Sets how `view` paints `shape`: the fields of `style` equal to the
/// shape's own are left out, and a view left with none loses its entry.
pub fn set_view_style(
    scene: &mut SceneDef,
    shape: &str,
    view: &str,
    style: &ViewStyleDef,
) -> Result<(), EditError> {
    require_view(scene, view)?;
    let own = {
        let s = shape_mut(scene, shape)?;
        s.clone()
    };
    let own = own_style(scene, &own);
    let keep = |given: Option<f64>, own: Option<f64>| given.filter(|g| Some(*g) != own);
    let keep_color = |given: Option<Color>, own: Option<Color>| given.filter(|g| Some(*g) != own);
    let def = ViewStyleDef {
        fill: keep_color(style.fill, own.fill),
        fill_opacity: keep(style.fill_opacity, own.fill_opacity),
        stroke: keep_color(style.stroke, own.stroke),
        stroke_opacity: keep(style.stroke_opacity, own.stroke_opacity),
        stroke_width: keep(style.stroke_width, own.stroke_width),
    };
    let s = shape_mut(scene, shape)?;
    match s.styles.0.iter_mut().find(|(v, _)| v == view) {
        Some(entry) if def != ViewStyleDef::default() => entry.1 = def,
        Some(_) => s.styles.0.retain(|(v, _)| v != view),
        None if def != ViewStyleDef::default() => s.styles.0.push((view.to_string(), def)),
        None => {}
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::format::{MaterialDef, OutlineDef, SCENE_FORMAT_VERSION, ViewDef};
    use crate::scene::ordered_map::OrderedMap;

    fn scene() -> SceneDef {
        let view = |name: &str, yaw: f64| ViewDef {
            name: name.into(),
            pitch: 0.0,
            yaw,
            order: Vec::new(),
            variant_orders: Vec::new(),
        };
        let mut nose = ShapeDef::new("nose", "brown");
        nose.filled = false;
        nose.outline = Some(OutlineDef {
            width: 1.5,
            color: Color::rgb(90, 58, 42),
            units: Default::default(),
        });
        nose.contours = OrderedMap(vec![
            ("front".into(), "M 0 0 L 1 0 L 0 1 Z".into()),
            ("side".into(), "M 0 0 L 1 0 L 0 1 Z".into()),
        ]);
        let text =
            format!("(version: {SCENE_FORMAT_VERSION}, views: [], materials: [], shapes: [])");
        let mut scene: SceneDef = ron::from_str(&text).unwrap();
        scene.views = vec![view("front", 0.0), view("side", 90.0)];
        scene.materials = vec![MaterialDef {
            name: "brown".into(),
            base_color: Color::rgb(90, 58, 42),
            effect: Default::default(),
        }];
        scene.shapes = vec![nose];
        scene
    }

    #[test]
    fn filling_a_shape_in_one_view_writes_only_what_differs_and_marks_the_others() {
        let mut scene = scene();
        let mut side = view_style(&scene, "nose", "side").unwrap();
        assert_eq!(side.fill_opacity, Some(0.0));
        assert!(views_styled_otherwise(&scene, "nose", "side").is_empty());
        side.fill = Some(Color::rgb(242, 168, 128));
        side.fill_opacity = Some(1.0);
        set_view_style(&mut scene, "nose", "side", &side).unwrap();
        assert_eq!(
            scene.shapes[0].styles.get("side"),
            Some(&ViewStyleDef {
                fill: Some(Color::rgb(242, 168, 128)),
                fill_opacity: Some(1.0),
                ..ViewStyleDef::default()
            })
        );
        assert_eq!(views_styled_otherwise(&scene, "nose", "front"), ["side"]);
        assert_eq!(views_styled_otherwise(&scene, "nose", "side"), ["front"]);
    }

    #[test]
    fn setting_a_views_style_back_to_the_shapes_own_removes_its_entry() {
        let mut scene = scene();
        let own = view_style(&scene, "nose", "side").unwrap();
        let wide = ViewStyleDef {
            stroke_width: Some(4.0),
            ..own.clone()
        };
        set_view_style(&mut scene, "nose", "side", &wide).unwrap();
        assert_eq!(scene.shapes[0].styles.len(), 1);
        set_view_style(&mut scene, "nose", "side", &own).unwrap();
        assert!(scene.shapes[0].styles.is_empty());
    }

    #[test]
    fn a_style_for_an_unknown_view_or_shape_is_refused() {
        let mut scene = scene();
        let style = ViewStyleDef::default();
        assert!(set_view_style(&mut scene, "nose", "back", &style).is_err());
        assert!(set_view_style(&mut scene, "ear", "side", &style).is_err());
    }
}
