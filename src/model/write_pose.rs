//! Writing a posed shape into its entity's [`ShapePose`].

use super::components::{Shape, ShapePose};
use crate::math::pose::{PosedShape, polyline_normals, polyline_normals_into};
use bevy::prelude::*;

/// The shapes' poses, as [`write_pose`] writes them.
pub(super) type Posable<'w, 's> = Query<'w, 's, (&'static Shape, Option<&'static mut ShapePose>)>;

/// Writes one posed shape into its entity's [`ShapePose`], or gives it one.
pub(super) fn write_pose(
    commands: &mut Commands,
    shapes: &mut Posable,
    entity: Entity,
    posed: &PosedShape,
) {
    let Ok((shape, current)) = shapes.get_mut(entity) else {
        return;
    };
    match current {
        Some(mut current) => {
            let current = &mut *current;
            current.points.clone_from(&posed.points);
            polyline_normals_into(&posed.points, shape.closed, &mut current.normals);
            current.center = posed.center;
            current.depth = posed.depth;
            (current.visible, current.opacity) = (posed.visible(), posed.opacity);
        }
        None => {
            commands.entity(entity).insert(ShapePose {
                normals: polyline_normals(&posed.points, shape.closed),
                points: posed.points.clone(),
                center: posed.center,
                depth: posed.depth,
                visible: posed.visible(),
                opacity: posed.opacity,
            });
        }
    }
}
