//! Checking an edit of a scene that passed: only the drawings whose path
//! data changed are parsed again when nothing else changed, else the whole
//! of [`super::validate`].

use super::{ParsedScene, validate};
use crate::math::contour_path::ContourPath;
use crate::scene::diagnostic::Diagnostic;
use crate::scene::format::SceneDef;

/// Checks `scene`, an edit of `before`, which passed as `parsed`; on
/// success `parsed` becomes `scene`'s, on failure it is left as it was.
/// When the two differ only in drawings' path data (same shapes, drawn in
/// the same views, everything else equal), only the changed drawings are
/// parsed again, so moving a point of one shape does not cost the whole
/// scene; otherwise, or when a changed drawing does not parse, the whole of
/// [`validate`], so the problems reported are always exactly its.
pub fn revalidate(
    before: &SceneDef,
    parsed: &mut ParsedScene,
    scene: &SceneDef,
) -> Result<(), Vec<Diagnostic>> {
    let redrawn = changed_drawings(before, scene).and_then(|changed| {
        changed
            .into_iter()
            .map(|(s, k)| {
                let shape = &scene.shapes[s];
                let (view_name, data) = &shape.contours.0[k];
                let view = scene.views.iter().position(|v| v.name == *view_name)?;
                parsed.shapes.get(s)?.contours.get(view)?.as_ref()?;
                let path = ContourPath::parse_svg(data, shape.closed).ok()?;
                Some((s, view, path))
            })
            .collect::<Option<Vec<_>>>()
    });
    match redrawn {
        Some(redrawn) => {
            // Twins found by geometry follow the drawings they are judged
            // by: an undecided shape's, in a view that is its own mirror.
            let judged = parsed.pairing.as_ref().is_some_and(|pairing| {
                redrawn.iter().any(|&(s, view, _)| {
                    pairing.undecided.get(s).copied().unwrap_or(false)
                        && crate::scene::mirror_geometry::is_self_mirror(scene.views[view].yaw)
                })
            });
            for (s, view, path) in redrawn {
                if let Some(contour) = parsed.shapes[s].contours[view].as_mut() {
                    contour.path = path;
                }
            }
            if judged && let Some(pairing) = parsed.pairing.as_mut() {
                crate::scene::mirror_geometry::pair_by_geometry(
                    scene,
                    parsed.shapes.as_slice(),
                    &parsed.paint,
                    pairing,
                );
                parsed.paint.mirror = Some(pairing.twins.clone());
            }
        }
        None => *parsed = validate(scene)?,
    }
    Ok(())
}

/// The drawings of `after` whose path data differ from `before`'s, as
/// (shape, entry of its `contours`), if nothing else differs.
fn changed_drawings(before: &SceneDef, after: &SceneDef) -> Option<Vec<(usize, usize)>> {
    // Every field named, so that a new one cannot be forgotten here.
    let SceneDef {
        version,
        name,
        samples,
        views,
        materials,
        shapes,
        parts,
        mirror,
        pairs,
        range,
        parameters,
        turns,
        bindings,
        physics,
        overlaps,
        visibility,
        complementary,
        swap_placement,
        light,
        timeline,
        shading,
        tracking,
    } = after;
    let same = *version == before.version
        && *name == before.name
        && *samples == before.samples
        && *views == before.views
        && *materials == before.materials
        && shapes.len() == before.shapes.len()
        && *parts == before.parts
        && *mirror == before.mirror
        && *pairs == before.pairs
        && *range == before.range
        && *parameters == before.parameters
        && *turns == before.turns
        && *bindings == before.bindings
        && *physics == before.physics
        && *overlaps == before.overlaps
        && *visibility == before.visibility
        && *complementary == before.complementary
        && *swap_placement == before.swap_placement
        && *light == before.light
        && *timeline == before.timeline
        && *shading == before.shading
        && *tracking == before.tracking;
    if !same {
        return None;
    }
    let mut changed = Vec::new();
    for (s, (old, new)) in before.shapes.iter().zip(shapes).enumerate() {
        if !(new.same_but_path_data_and_groups(old) && new.groups == old.groups) {
            return None;
        }
        for (k, ((_, old_data), (_, data))) in
            old.contours.0.iter().zip(&new.contours.0).enumerate()
        {
            if old_data != data {
                changed.push((s, k));
            }
        }
    }
    Some(changed)
}
