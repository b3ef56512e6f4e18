//! Finding what an edit names in a scene definition: a shape by name, a
//! key view by name, and a free name for something new. The commands of
//! every feature refuse an unknown name through these, with the same words.

use crate::editor::edit_error::EditError;
use crate::scene::SceneDef;
use crate::scene::format::ShapeDef;

/// Shape `name`, to edit; refused when the scene has none of that name.
pub fn shape_mut<'a>(scene: &'a mut SceneDef, name: &str) -> Result<&'a mut ShapeDef, EditError> {
    scene
        .shapes
        .iter_mut()
        .find(|s| s.name == name)
        .ok_or_else(|| EditError::no_such("shape", name))
}

/// Refuses `view` when the scene has no key view of that name.
pub fn require_view(scene: &SceneDef, view: &str) -> Result<(), EditError> {
    if scene.views.iter().any(|v| v.name == view) {
        Ok(())
    } else {
        Err(EditError::no_such("view", view))
    }
}

/// `base` or `base 2`, `base 3`, … — the first not in `taken`.
pub fn unique_name<'a>(base: &str, taken: impl Iterator<Item = &'a str> + Clone) -> String {
    let free = |n: &str| !taken.clone().any(|t| t == n);
    if free(base) {
        return base.to_string();
    }
    (2..)
        .map(|k| format!("{base} {k}"))
        .find(|n| free(n))
        .unwrap_or_default()
}
