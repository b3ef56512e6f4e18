//! Edits of the key views: add one at an orientation, pre-filled with the
//! interpolated drawings there, and delete one with everything drawn in it.

use crate::editor::edit_error::EditError;
use crate::editor::scene_lookup::{require_view, unique_name};
use crate::editor::shapes::order::prune_order;
use crate::editor::shapes::path_edit::smooth_contour_through;
use crate::math::orientation::Orientation;
use crate::model::Model;
use crate::scene::SceneDef;
use crate::scene::format::ViewDef;

/// Anchors of a drawing made from the interpolated model (see [`add_key_view`]).
pub const PREFILL_NODES: usize = 24;

/// Adds a key view at `orientation`, every shape that is visible there
/// pre-filled with its interpolated drawing ([`PREFILL_NODES`] smooth
/// anchors through the posed contour), so the artist reshapes rather than
/// redraws. Returns the view's name (`view`, `view 2`, …).
pub fn add_key_view(scene: &mut SceneDef, orientation: Orientation) -> Result<String, EditError> {
    let o = orientation.normalized();
    let (pitch, yaw) = (o.pitch.to_degrees(), o.yaw.to_degrees());
    let loaded = crate::editor::document::checked(scene, "scene")?;
    let model = Model::build(&loaded).map_err(|e| EditError::Invalid(e.to_string()))?;
    let pose = model.pose(o);
    let name = unique_name("view", scene.views.iter().map(|v| v.name.as_str()));
    // The new view paints in the order the interpolation drew there.
    let order = pose
        .draw_order
        .iter()
        .map(|&s| scene.shapes[s].name.clone())
        .collect();
    scene.views.push(ViewDef {
        name: name.clone(),
        pitch,
        yaw,
        order,
        variant_orders: Vec::new(),
    });
    for posed in &pose.shapes {
        let shape = &mut scene.shapes[posed.shape];
        if !shape.closed || !posed.visible() {
            continue;
        }
        if let Some(path) = smooth_contour_through(&posed.points, PREFILL_NODES) {
            shape.contours.0.push((name.clone(), path.to_svg()));
        }
    }
    Ok(name)
}

/// Deletes a key view and every drawing and constraint made in it.
pub fn delete_key_view(scene: &mut SceneDef, view: &str) -> Result<(), EditError> {
    require_view(scene, view)?;
    if scene.views.len() == 1 {
        return Err(EditError::Refused(format!(
            "`{view}` is the only view: a model needs one"
        )));
    }
    scene.views.retain(|v| v.name != view);
    for s in &mut scene.shapes {
        s.contours.0.retain(|(v, _)| v != view);
        s.hidden.retain(|v| v != view);
        s.styles.0.retain(|(v, _)| v != view);
        s.constraints.retain(|c| c.view != view);
    }
    // Shapes drawn only there go with it.
    scene.shapes.retain(|s| !s.contours.is_empty());
    prune_order(scene);
    Ok(())
}
