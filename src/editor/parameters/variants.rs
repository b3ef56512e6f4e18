//! A shape's variants as the tools edit them at a variant target (one
//! parameter's key value or a combination, see
//! [`crate::editor::parameters::target`]): its drawing there, whether it
//! is shown there, and a shape the pen draws there, revealed by it. A
//! variant is made where the shape has none, from what the shape shows
//! there ([`crate::editor::parameters::combination`]); one that comes to
//! show just that again goes.

use crate::editor::edit_error::EditError;
use crate::editor::parameters::combination::{
    hidden_at_rest, implied_contour, implied_shown, implied_text, shown_at, variant_of,
};
use crate::editor::parameters::target::{canonical_at, require_channel, same_at};
use crate::editor::scene_lookup::{require_view, shape_mut};
use crate::editor::shapes::commands::add_shape;
use crate::math::contour_path::ContourPath;
use crate::scene::SceneDef;
use crate::scene::format::{ShapeDef, VariantDef};
use crate::scene::ordered_map::OrderedMap;

/// `shape`'s variant in `view` at `at`, if it has one.
pub fn variant<'a>(
    scene: &'a SceneDef,
    shape: &str,
    view: &str,
    at: &OrderedMap<f64>,
) -> Option<&'a VariantDef> {
    let s = scene.shapes.iter().find(|s| s.name == shape)?;
    variant_of(s, view, at)
}

/// The drawing the tools edit of `shape` in `view`: at `at` its variant
/// there (while it has none, what it shows there: its rest drawing, or at
/// a combination its parameters' variants summed), else the rest drawing.
pub fn target_contour(
    scene: &SceneDef,
    shape: &str,
    view: &str,
    at: Option<&OrderedMap<f64>>,
) -> Option<ContourPath> {
    let s = scene.shapes.iter().find(|s| s.name == shape)?;
    match at {
        Some(at) => match variant_of(s, view, at) {
            Some(v) => ContourPath::parse_svg(&v.contour, s.closed).ok(),
            None => implied_contour(s, view, at),
        },
        None => ContourPath::parse_svg(s.contours.get(view)?, s.closed).ok(),
    }
}

/// Refuses an empty `at`, an unknown view or shape, and a shape not drawn
/// at rest in `view`; the shape to edit.
fn variant_shape<'a>(
    scene: &'a mut SceneDef,
    shape: &str,
    view: &str,
    at: &OrderedMap<f64>,
) -> Result<&'a mut ShapeDef, EditError> {
    require_view(scene, view)?;
    require_channel(scene, at)?;
    let s = shape_mut(scene, shape)?;
    if s.contours.get(view).is_none() {
        return Err(EditError::Refused(format!(
            "shape `{shape}` is not drawn in `{view}`: draw it at rest first"
        )));
    }
    Ok(s)
}

/// The `hidden` a new variant of `shape` at `at` in `view` takes so as to
/// keep what the shape shows there: `None` where that is the rest's.
fn kept_hidden(shape: &ShapeDef, view: &str, at: &OrderedMap<f64>) -> Option<bool> {
    let shown = implied_shown(shape, view, at);
    (shown == hidden_at_rest(shape, view)).then_some(!shown)
}

/// Sets `shape`'s variant drawing in `view` at `at` (made when it has
/// none, showing the shape as it shows there now: a drawing still the one
/// it shows makes none).
pub fn set_variant_contour(
    scene: &mut SceneDef,
    shape: &str,
    view: &str,
    at: &OrderedMap<f64>,
    path: &ContourPath,
) -> Result<(), EditError> {
    let at = canonical_at(scene, at);
    let s = variant_shape(scene, shape, view, &at)?;
    if s.closed != path.closed {
        return Err(EditError::Refused(format!(
            "shape `{shape}` is {}: its variant must be too",
            if s.closed { "closed" } else { "open" }
        )));
    }
    let data = path.to_svg();
    let hidden = kept_hidden(s, view, &at);
    let implied = implied_contour(s, view, &at);
    match s
        .variants
        .iter_mut()
        .find(|v| v.view == view && same_at(&v.at, &at))
    {
        Some(v) => {
            // A drawing unchanged keeps its text (a click moves nothing).
            if ContourPath::parse_svg(&v.contour, path.closed)
                .ok()
                .as_ref()
                != Some(path)
            {
                v.contour = data;
            }
        }
        None => {
            if implied.as_ref() == Some(path) {
                return Ok(());
            }
            s.variants.push(VariantDef {
                view: view.to_string(),
                at,
                contour: data,
                hidden,
            });
        }
    }
    Ok(())
}

/// Sets `shape`'s drawing in `view`: its variant at `at`, or its rest
/// drawing when `at` is `None`.
pub fn set_target_contour(
    scene: &mut SceneDef,
    shape: &str,
    view: &str,
    at: Option<&OrderedMap<f64>>,
    path: &ContourPath,
) -> Result<(), EditError> {
    match at {
        Some(at) => set_variant_contour(scene, shape, view, at, path),
        None => crate::editor::shapes::commands::set_contour(scene, shape, view, path),
    }
}

/// Hides (or shows) `shape` in `view` at `at`: its variant there says so
/// (made from what the shape shows there when it has none); a variant
/// left showing just what the shape would show without it goes.
pub fn set_variant_hidden(
    scene: &mut SceneDef,
    shape: &str,
    view: &str,
    at: &OrderedMap<f64>,
    hidden: bool,
) -> Result<(), EditError> {
    let at = canonical_at(scene, at);
    let s = variant_shape(scene, shape, view, &at)?;
    if shown_at(s, view, &at) != hidden {
        return Ok(());
    }
    let rest_hidden = hidden_at_rest(s, view);
    let value = (hidden != rest_hidden).then_some(hidden);
    let implied = implied_contour(s, view, &at);
    let implied_hidden = !implied_shown(s, view, &at);
    let closed = s.closed;
    let contour = implied_text(s, view, &at)
        .or_else(|| s.contours.get(view).cloned())
        .unwrap_or_default();
    match s
        .variants
        .iter()
        .position(|v| v.view == view && same_at(&v.at, &at))
    {
        Some(i) => {
            s.variants[i].hidden = value;
            let drawn = ContourPath::parse_svg(&s.variants[i].contour, closed).ok();
            if hidden == implied_hidden && drawn.is_some() && drawn == implied {
                s.variants.remove(i);
            }
        }
        None => {
            s.variants.push(VariantDef {
                view: view.to_string(),
                at,
                contour,
                hidden: value,
            });
        }
    }
    Ok(())
}

/// Hides (or shows) `shapes` in `view`: at `at`, in their variants there;
/// at rest (`None`), their rest drawings.
pub fn set_target_hidden(
    scene: &mut SceneDef,
    shapes: &[String],
    view: &str,
    at: Option<&OrderedMap<f64>>,
    hidden: bool,
) -> Result<(), EditError> {
    if shapes.is_empty() {
        return Err(EditError::Refused("select the shapes first".into()));
    }
    for shape in shapes {
        match at {
            Some(at) => set_variant_hidden(scene, shape, view, at, hidden)?,
            None => crate::editor::shapes::commands::set_hidden(scene, shape, view, hidden)?,
        }
    }
    Ok(())
}

/// Adds a shape drawn as `path` in `view` at `at` only: revealed there
/// (hidden at rest, its rest drawing grown from the closed shape holding
/// it, see [`crate::scene::reveal`]), with `material` (the first when
/// `None`), on top of the view's order; returns its name.
pub fn add_revealed_shape(
    scene: &mut SceneDef,
    view: &str,
    at: &OrderedMap<f64>,
    path: &ContourPath,
    material: Option<&str>,
) -> Result<String, EditError> {
    require_view(scene, view)?;
    require_channel(scene, at)?;
    let at = canonical_at(scene, at);
    let name = add_shape(scene, view, path, material)?;
    let index = scene.shapes.len() - 1;
    crate::scene::reveal::reveal_in_variant(scene, index, view, &at, path.to_svg())
        .map_err(EditError::BadValue)?;
    Ok(name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::editor::document::Document;
    use crate::scene::parse_scene;

    /// A mouth, teeth shown by mouth_open only, two parameters.
    fn scene() -> SceneDef {
        let text = r##"(version: 1,
            views: [(name: "front", pitch: 0, yaw: 0), (name: "side", pitch: 0, yaw: 90)],
            materials: [(name: "m", base_color: "#808080")],
            shapes: [
                (name: "mouth", material: "m", contours: {"front": "M 0 0 L 4 0 L 4 1 L 0 1 Z"},
                    variants: [(view: "front", at: {"mouth_open": 1.0},
                        contour: "M 0 0 L 4 0 L 4 3 L 0 3 Z")]),
                (name: "teeth", material: "m", contours: {"front": "M 1 0 L 3 0 L 3 0.2 L 1 0.2 Z"},
                    hidden: ["front"],
                    variants: [(view: "front", at: {"mouth_open": 1.0},
                        contour: "M 1 0 L 3 0 L 3 1 L 1 1 Z", hidden: false)]),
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

    /// Applies `edit` as the editor does: the scene after it, and undo and
    /// redo giving back the scenes before and after exactly.
    fn applied(
        before: &SceneDef,
        edit: impl FnOnce(&mut SceneDef) -> Result<(), EditError>,
    ) -> SceneDef {
        let mut doc = Document::new(before.clone(), None);
        if let Err(e) = doc.apply(edit) {
            panic!("{e}");
        }
        let after = doc.scene().clone();
        assert!(doc.undo());
        assert_eq!(doc.scene(), before, "undo");
        assert!(doc.redo());
        assert_eq!(*doc.scene(), after, "redo");
        after
    }

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn hiding_in_a_variant_makes_one_from_the_rest_and_showing_again_takes_it_away() {
        let original = scene();
        let smile = at(&[("smile", 1.0)]);
        let hidden = applied(&original, |s| {
            set_target_hidden(s, &names(&["mouth"]), "front", Some(&smile), true)
        });
        let v = variant(&hidden, "mouth", "front", &smile).unwrap();
        assert_eq!(v.hidden, Some(true));
        assert_eq!(
            v.contour,
            original.shapes[0].contours.get("front").unwrap().clone()
        );
        assert!(hidden.shapes[0].hidden.is_empty(), "the rest is left");
        let shown = applied(&hidden, |s| {
            set_target_hidden(s, &names(&["mouth"]), "front", Some(&smile), false)
        });
        assert_eq!(shown, original, "a variant like the rest goes");
        // A variant with its own drawing keeps it: only the override goes.
        let open = at(&[("mouth_open", 1.0)]);
        let mut s = original.clone();
        set_variant_hidden(&mut s, "mouth", "front", &open, true).unwrap();
        assert_eq!(
            variant(&s, "mouth", "front", &open).unwrap().hidden,
            Some(true)
        );
        set_variant_hidden(&mut s, "mouth", "front", &open, false).unwrap();
        assert_eq!(s, original);
        // Showing what is shown changes nothing.
        set_variant_hidden(&mut s, "teeth", "front", &open, false).unwrap();
        assert_eq!(s, original);
        // At rest the rest drawing is hidden, as the Shapes panel always did.
        let rest = applied(&original, |s| {
            set_target_hidden(s, &names(&["mouth"]), "front", None, true)
        });
        assert_eq!(rest.shapes[0].hidden, names(&["front"]));
    }

    #[test]
    fn a_combination_is_hidden_and_drawn_from_what_its_parameters_show() {
        let original = scene();
        let both = at(&[("mouth_open", 1.0), ("smile", 1.0)]);
        // mouth_open shows the teeth: at the combination they show until hidden there.
        let hidden = applied(&original, |s| {
            set_variant_hidden(s, "teeth", "front", &both, true)
        });
        let v = variant(&hidden, "teeth", "front", &both).unwrap();
        assert_eq!(v.hidden, None, "hidden, as at rest");
        assert_eq!(
            v.contour, "M 1 0 L 3 0 L 3 1 L 1 1 Z",
            "mouth_open's drawing"
        );
        assert!(!shown_at(&hidden.shapes[1], "front", &both));
        assert!(crate::editor::document::checked(&hidden, "t").is_ok());
        let shown = applied(&hidden, |s| {
            set_variant_hidden(s, "teeth", "front", &both, false)
        });
        assert_eq!(shown, original);
        // A drawing at the combination keeps the teeth shown.
        let teeth = target_contour(&original, "teeth", "front", Some(&both)).unwrap();
        let moved = ContourPath::parse_svg("M 1 0 L 3 0 L 3 2 L 1 2 Z", true).unwrap();
        assert_ne!(teeth, moved);
        let drawn = applied(&original, |s| {
            set_variant_contour(s, "teeth", "front", &both, &moved)
        });
        let v = variant(&drawn, "teeth", "front", &both).unwrap();
        assert_eq!(v.hidden, Some(false));
        assert!(shown_at(&drawn.shapes[1], "front", &both));
        // The drawing it shows there already makes no variant.
        let mut same = original.clone();
        set_variant_contour(&mut same, "teeth", "front", &both, &teeth).unwrap();
        assert_eq!(same, original);
    }

    #[test]
    fn the_pen_at_a_variant_adds_a_shape_revealed_there_only() {
        let original = scene();
        let open = at(&[("mouth_open", 1.0)]);
        let tongue = ContourPath::parse_svg("M 1 1.5 L 3 1.5 L 3 2.5 L 1 2.5 Z", true).unwrap();
        let mut name = String::new();
        let after = applied(&original, |s| {
            name = add_revealed_shape(s, "front", &open, &tongue, None)?;
            Ok(())
        });
        assert_eq!(name, "shape");
        let shape = after.shapes.iter().find(|s| s.name == name).unwrap();
        assert_eq!(shape.hidden, names(&["front"]));
        let v = variant_of(shape, "front", &open).unwrap();
        assert_eq!(
            (v.hidden, v.contour.as_str()),
            (Some(false), tongue.to_svg().as_str())
        );
        // Its rest drawing lies inside the closed mouth's rest drawing.
        let rest = ContourPath::parse_svg(shape.contours.get("front").unwrap(), true).unwrap();
        assert!(
            rest.segments.iter().all(|c| (0.0..=1.0).contains(&c.p0.y)),
            "{rest:?}"
        );
        // Refusals, each a message.
        let mut s = original.clone();
        assert!(add_revealed_shape(&mut s, "front", &at(&[]), &tongue, None).is_err());
        let err = add_revealed_shape(&mut s, "top", &open, &tongue, None).unwrap_err();
        assert_eq!(err, EditError::no_such("view", "top"));
        let err = set_variant_hidden(&mut s, "nose", "front", &open, true).unwrap_err();
        assert_eq!(err, EditError::no_such("shape", "nose"));
        let err = set_variant_hidden(&mut s, "mouth", "side", &open, true).unwrap_err();
        assert!(err.to_string().contains("not drawn in `side`"), "{err}");
        assert!(set_target_hidden(&mut s, &[], "front", Some(&open), true).is_err());
        assert_eq!(s, original);
    }
}
