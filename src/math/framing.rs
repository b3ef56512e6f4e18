//! Placing the posed model in an image of `width × height` pixels.
//!
//! The scale is fixed for a model (not per frame): its bounding sphere of
//! radius `R` (see [`OrientationSpace::bounding_sphere`]) fills the shorter
//! side less a margin, `s = (1 − m)·min(w, h) / 2R` pixels per unit, so a
//! turning model never jitters in size and never leaves the image. The view
//! centre follows the sphere centre's image `P(o)·c`. A model point `p`
//! (y up) lands at pixel `(w/2 + s(qₓ − cₓ), h/2 − s(q_y − c_y))` (y down,
//! pixel centres at half-integers), where `q = R(ρ)·p` is the image point
//! turned by the camera's roll ρ (counter-clockwise on screen, about the
//! view axis through the model origin) and `c = R(ρ)·P(o)·c_sphere`: a
//! rolled frame is the unrolled frame turned by ρ about the image centre.
//!
//! [`OrientationSpace::bounding_sphere`]: super::orientation_space::OrientationSpace::bounding_sphere

use super::orientation::Orientation;
use super::orientation_space::BoundingSphere;
use super::{DMat2, DVec2};

/// Fraction of the image's half-size left free around the bounding sphere.
pub const FRAME_MARGIN: f64 = 0.04;

/// How model units map to an image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Framing {
    /// The model point at the image centre (model units, y up).
    pub center: DVec2,
    /// Pixels per model unit.
    pub pixels_per_unit: f64,
    /// Image size in pixels.
    pub size: DVec2,
    /// The camera's roll ρ, radians: the image turns counter-clockwise by ρ.
    pub roll: f64,
}

impl Framing {
    /// The framing that fits `sphere` into the image at every orientation,
    /// centred on its image at `orientation`.
    pub fn fit(sphere: BoundingSphere, orientation: Orientation, size: DVec2) -> Self {
        let half = 0.5 * size.x.min(size.y) * (1.0 - FRAME_MARGIN);
        let radius = if sphere.radius.is_finite() && sphere.radius > 0.0 {
            sphere.radius
        } else {
            1.0
        };
        Self {
            center: orientation.normalized().basis().project(sphere.center),
            pixels_per_unit: half / radius,
            size,
            roll: 0.0,
        }
    }

    /// The same framing with the camera rolled by `roll` radians (the
    /// image turned counter-clockwise about its centre).
    pub fn rolled(self, roll: f64) -> Self {
        let turn = DMat2::from_angle(roll - self.roll);
        Self {
            center: turn * self.center,
            roll,
            ..self
        }
    }

    /// The image-plane rotation R(ρ) of the roll.
    pub fn roll_matrix(&self) -> DMat2 {
        DMat2::from_angle(self.roll)
    }

    /// Magnified by `zoom` about the image centre, then moved by `pan`
    /// pixels (x right, y up).
    pub fn zoomed_and_panned(self, zoom: f64, pan: DVec2) -> Self {
        let pixels_per_unit = self.pixels_per_unit * zoom;
        Self {
            center: self.center - pan / pixels_per_unit,
            pixels_per_unit,
            ..self
        }
    }

    /// Pixel position of model point `p` (x right, y down, from the top-left corner).
    pub fn to_pixel(&self, p: DVec2) -> DVec2 {
        let d = (self.roll_matrix() * p - self.center) * self.pixels_per_unit;
        DVec2::new(0.5 * self.size.x + d.x, 0.5 * self.size.y - d.y)
    }

    /// Model point at pixel position `q` (the inverse of [`Self::to_pixel`]).
    pub fn to_model(&self, q: DVec2) -> DVec2 {
        let d = DVec2::new(q.x - 0.5 * self.size.x, 0.5 * self.size.y - q.y);
        self.roll_matrix().transpose() * (self.center + d / self.pixels_per_unit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::DVec3;

    fn sphere(center: DVec3, radius: f64) -> BoundingSphere {
        BoundingSphere { center, radius }
    }

    #[test]
    fn the_sphere_fills_the_shorter_side_less_the_margin() {
        let f = Framing::fit(
            sphere(DVec3::ZERO, 10.0),
            Orientation::FRONT,
            DVec2::new(800.0, 600.0),
        );
        assert!((f.pixels_per_unit - 300.0 * (1.0 - FRAME_MARGIN) / 10.0).abs() < 1e-12);
        assert_eq!(f.to_pixel(DVec2::ZERO), DVec2::new(400.0, 300.0));
        // y up in the model, down in the image.
        let top = f.to_pixel(DVec2::new(0.0, 10.0));
        assert!((top.y - 300.0 * FRAME_MARGIN).abs() < 1e-9);
    }

    #[test]
    fn the_centre_follows_the_sphere_centre_as_the_model_turns() {
        let s = sphere(DVec3::new(2.0, 0.0, 0.0), 5.0);
        let size = DVec2::new(100.0, 100.0);
        let front = Framing::fit(s, Orientation::FRONT, size);
        assert!((front.center - DVec2::new(2.0, 0.0)).length() < 1e-12);
        // From +x (yaw 90°) the point (2, 0, 0) is straight ahead: image centre 0.
        let side = Framing::fit(s, Orientation::from_degrees(0.0, 90.0), size);
        assert!(side.center.length() < 1e-12);
        assert_eq!(front.pixels_per_unit, side.pixels_per_unit);
    }

    #[test]
    fn pixel_and_model_positions_are_inverse() {
        let f = Framing::fit(
            sphere(DVec3::new(1.0, -2.0, 3.0), 7.0),
            Orientation::from_degrees(20.0, 30.0),
            DVec2::new(64.0, 48.0),
        )
        .zoomed_and_panned(1.7, DVec2::new(5.0, -3.0));
        let p = DVec2::new(0.3, 4.0);
        assert!((f.to_model(f.to_pixel(p)) - p).length() < 1e-12);
    }

    #[test]
    fn pan_moves_the_image_by_that_many_pixels() {
        let f = Framing::fit(
            sphere(DVec3::ZERO, 1.0),
            Orientation::FRONT,
            DVec2::splat(100.0),
        );
        let moved = f.zoomed_and_panned(2.0, DVec2::new(10.0, 4.0));
        let before = f
            .zoomed_and_panned(2.0, DVec2::ZERO)
            .to_pixel(DVec2::new(0.2, 0.1));
        let after = moved.to_pixel(DVec2::new(0.2, 0.1));
        assert!((after - before - DVec2::new(10.0, -4.0)).length() < 1e-9);
    }

    #[test]
    fn a_rolled_frame_is_the_unrolled_frame_turned_about_the_image_centre() {
        let size = DVec2::new(80.0, 60.0);
        let f = Framing::fit(
            sphere(DVec3::new(1.0, 0.5, 0.0), 3.0),
            Orientation::from_degrees(10.0, 40.0),
            size,
        );
        let rolled = f.rolled(std::f64::consts::FRAC_PI_2);
        let middle = 0.5 * size;
        for p in [DVec2::new(0.3, -1.0), DVec2::new(2.0, 1.5)] {
            // Pixels are y down: a counter-clockwise quarter turn maps the
            // offset (dx, dy) from the centre to (dy, −dx).
            let d = f.to_pixel(p) - middle;
            let expected = middle + DVec2::new(d.y, -d.x);
            assert!((rolled.to_pixel(p) - expected).length() < 1e-9);
            assert!((rolled.to_model(rolled.to_pixel(p)) - p).length() < 1e-12);
        }
        // Panning a rolled frame still moves it by screen pixels.
        let panned = rolled.zoomed_and_panned(1.0, DVec2::new(5.0, 0.0));
        let p = DVec2::new(0.3, -1.0);
        assert!((panned.to_pixel(p) - rolled.to_pixel(p) - DVec2::new(5.0, 0.0)).length() < 1e-9);
    }

    #[test]
    fn a_degenerate_sphere_still_gives_a_finite_scale() {
        let f = Framing::fit(
            sphere(DVec3::ZERO, 0.0),
            Orientation::FRONT,
            DVec2::splat(10.0),
        );
        assert!(f.pixels_per_unit.is_finite() && f.pixels_per_unit > 0.0);
    }
}
