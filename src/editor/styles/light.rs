//! Edits of the scene's light: its direction picked on a disc (the light
//! seen from the front), in front of the model or behind it, and its
//! intensity.

use crate::editor::edit_error::EditError;
use crate::scene::SceneDef;

/// The smallest |z| of a light picked in front of the model: straight from
/// the side, z = 0, would leave the front-facing shapes unlit.
pub const FRONT_LIGHT_MIN_Z: f64 = 0.05;

/// The unit direction through the point (x, y) of the unit disc, clamped
/// to it: z = ±√(1 − x² − y²), negative when `behind`; in front, z is at
/// least [`FRONT_LIGHT_MIN_Z`].
pub fn light_from_disc(x: f64, y: f64, behind: bool) -> (f64, f64, f64) {
    let (x, y) = (x.clamp(-1.0, 1.0), y.clamp(-1.0, 1.0));
    let z = (1.0 - (x * x + y * y).min(1.0)).sqrt();
    if behind {
        (x, y, -z)
    } else {
        (x, y, z.max(FRONT_LIGHT_MIN_Z))
    }
}

/// Points the light through (x, y) of the disc (see [`light_from_disc`]).
pub fn set_light_from_disc(
    scene: &mut SceneDef,
    x: f64,
    y: f64,
    behind: bool,
) -> Result<(), EditError> {
    if !(x.is_finite() && y.is_finite()) {
        return Err(EditError::BadValue(format!(
            "the light cannot point through ({x}, {y})"
        )));
    }
    scene.light.direction = light_from_disc(x, y, behind);
    Ok(())
}

/// Moves the light to the other side of the model (z → −z).
pub fn flip_light(scene: &mut SceneDef) -> Result<(), EditError> {
    scene.light.direction.2 = -scene.light.direction.2;
    Ok(())
}

/// Sets the light's intensity (finite, ≥ 0).
pub fn set_light_intensity(scene: &mut SceneDef, intensity: f64) -> Result<(), EditError> {
    if !(intensity.is_finite() && intensity >= 0.0) {
        return Err(EditError::BadValue(format!(
            "a light intensity is a number ≥ 0, not {intensity}"
        )));
    }
    scene.light.intensity = intensity;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::editor::document::empty_scene;

    #[test]
    fn the_disc_gives_unit_directions_in_front_or_behind() {
        let (x, y, z) = light_from_disc(0.6, 0.0, false);
        assert!((x - 0.6).abs() < 1e-12 && y == 0.0 && (z - 0.8).abs() < 1e-12);
        assert_eq!(light_from_disc(0.0, 0.0, true), (0.0, 0.0, -1.0));
        // On the rim, in front: z is held off zero; behind it may be zero.
        assert_eq!(
            light_from_disc(1.0, 0.0, false),
            (1.0, 0.0, FRONT_LIGHT_MIN_Z)
        );
        assert_eq!(light_from_disc(2.0, 0.0, true), (1.0, 0.0, -0.0));
    }

    #[test]
    fn light_edits_refuse_what_a_scene_cannot_hold() {
        let mut s = empty_scene();
        set_light_from_disc(&mut s, 0.0, 0.6, false).unwrap();
        assert!((s.light.direction.2 - 0.8).abs() < 1e-12);
        flip_light(&mut s).unwrap();
        assert!((s.light.direction.2 + 0.8).abs() < 1e-12);
        set_light_intensity(&mut s, 2.5).unwrap();
        assert_eq!(s.light.intensity, 2.5);
        assert!(set_light_intensity(&mut s, -1.0).is_err());
        assert!(set_light_intensity(&mut s, f64::NAN).is_err());
        assert!(set_light_from_disc(&mut s, f64::NAN, 0.0, false).is_err());
        assert_eq!(s.light.intensity, 2.5);
        assert!(crate::editor::document::checked(&s, "t").is_ok());
    }
}
