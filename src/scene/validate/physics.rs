//! The scene's physics drivers checked (see [`crate::scene::physics`]):
//! each problem at its driver's field in the file.

use super::*;

/// Reports every problem of the scene's `physics` against its parts tree.
pub(super) fn validate_physics(scene: &SceneDef, paint: &PaintOrder, problems: &mut Problems) {
    if let Err(bad) = crate::scene::physics::resolve_physics(scene, paint) {
        for (i, field, message) in bad {
            let mut at = vec![Field("physics"), Index(i)];
            at.extend(field.map(Field));
            problems.report(at, message);
        }
    }
}
