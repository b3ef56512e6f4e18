//! Orientations on the pitch/yaw sphere and the orthographic camera basis they define.
//!
//! Convention (right-handed, y up, the front view looks down −z): the camera for
//! pitch θ and yaw ψ sits in direction
//!
//! ```text
//! b(θ, ψ) = (sin ψ cos θ,  sin θ,  cos ψ cos θ)        (towards the camera)
//! r(θ, ψ) = (cos ψ,        0,      −sin ψ)             (screen right)
//! u(θ, ψ) = b × r = (−sin θ sin ψ,  cos θ,  −sin θ cos ψ)   (screen up)
//! ```
//!
//! so a model-space point X appears at (r·X, u·X) with depth b·X (larger is
//! nearer the viewer). Pitch +90° looks from above; yaw +90° looks from +x.

use super::{DMat2, DVec2, DVec3};
use std::f64::consts::PI;

/// A viewing direction on the orientation sphere, in radians (default: the front view).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Orientation {
    /// Elevation of the camera, in [−π/2, π/2]; positive looks from above.
    pub pitch: f64,
    /// Azimuth of the camera; 0 is the front view, +π/2 looks from +x.
    pub yaw: f64,
}

impl Orientation {
    /// The front view, (0, 0).
    pub const FRONT: Self = Self {
        pitch: 0.0,
        yaw: 0.0,
    };

    /// An orientation from angles in degrees (the unit of files and the UI).
    pub fn from_degrees(pitch: f64, yaw: f64) -> Self {
        Self {
            pitch: pitch.to_radians(),
            yaw: yaw.to_radians(),
        }
    }

    /// Pitch clamped to [−π/2, π/2] and yaw wrapped into [−π, π).
    pub fn normalized(self) -> Self {
        Self {
            pitch: self.pitch.clamp(-PI / 2.0, PI / 2.0),
            yaw: wrap_angle(self.yaw),
        }
    }

    /// The reverse view (−θ, ψ + π): it sees the model from the opposite side,
    /// and its image is the horizontal mirror of this one (see [`ViewBasis`]).
    pub fn reversed(self) -> Self {
        Self {
            pitch: -self.pitch,
            yaw: wrap_angle(self.yaw + PI),
        }
    }

    /// The camera basis of this orientation.
    pub fn basis(self) -> ViewBasis {
        ViewBasis::new(self)
    }
}

/// Wraps an angle in radians into [−π, π).
pub fn wrap_angle(angle: f64) -> f64 {
    let wrapped = (angle + PI).rem_euclid(2.0 * PI) - PI;
    // rem_euclid can round up to exactly 2π for tiny negative inputs.
    if wrapped >= PI {
        wrapped - 2.0 * PI
    } else {
        wrapped
    }
}

/// The orthonormal camera frame (right, up, back) of an [`Orientation`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewBasis {
    /// Screen right in model space.
    pub right: DVec3,
    /// Screen up in model space.
    pub up: DVec3,
    /// Towards the viewer in model space; depth is `back · X`.
    pub back: DVec3,
}

impl ViewBasis {
    /// The frame of `orientation` (formulas in the module docs).
    pub fn new(orientation: Orientation) -> Self {
        let (sp, cp) = orientation.pitch.sin_cos();
        let (sy, cy) = orientation.yaw.sin_cos();
        Self {
            right: DVec3::new(cy, 0.0, -sy),
            up: DVec3::new(-sp * sy, cp, -sp * cy),
            back: DVec3::new(sy * cp, sp, cy * cp),
        }
    }

    /// Orthographic image of a model-space point: (r·X, u·X).
    pub fn project(&self, point: DVec3) -> DVec2 {
        DVec2::new(self.right.dot(point), self.up.dot(point))
    }

    /// Depth of a model-space point: b·X, larger is nearer the viewer.
    pub fn depth(&self, point: DVec3) -> f64 {
        self.back.dot(point)
    }

    /// The model-space point seen at image position `image` with depth `depth`.
    pub fn unproject(&self, image: DVec2, depth: f64) -> DVec3 {
        self.right * image.x + self.up * image.y + self.back * depth
    }
}

/// The image-plane rotation that maps a pole view at yaw ψ₀ to the same pole
/// seen at yaw ψ₁: at pitch +π/2 the image turns by −(ψ₁ − ψ₀), at pitch
/// −π/2 by +(ψ₁ − ψ₀) (from the formulas of r and u at θ = ±π/2).
pub fn pole_image_rotation(pitch: f64, from_yaw: f64, to_yaw: f64) -> f64 {
    let turn = to_yaw - from_yaw;
    if pitch > 0.0 { -turn } else { turn }
}

/// The 2×2 rotation matrix by `angle` radians (counter-clockwise).
pub fn rotation_matrix(angle: f64) -> DMat2 {
    DMat2::from_angle(angle)
}

/// The horizontal mirror x → −x.
pub const MIRROR_X: DMat2 = DMat2::from_cols(DVec2::new(-1.0, 0.0), DVec2::new(0.0, 1.0));

#[cfg(test)]
mod tests {
    use super::*;

    const TOLERANCE: f64 = 1e-12;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < TOLERANCE
    }

    #[test]
    fn named_views_have_the_documented_frames() {
        // (pitch°, yaw°, right, up, back)
        let cases = [
            (0.0, 0.0, DVec3::X, DVec3::Y, DVec3::Z),
            (0.0, 90.0, -DVec3::Z, DVec3::Y, DVec3::X),
            (0.0, 180.0, -DVec3::X, DVec3::Y, -DVec3::Z),
            (90.0, 0.0, DVec3::X, -DVec3::Z, DVec3::Y),
            (-90.0, 0.0, DVec3::X, DVec3::Z, -DVec3::Y),
        ];
        for (pitch, yaw, right, up, back) in cases {
            let basis = Orientation::from_degrees(pitch, yaw).basis();
            assert!(
                close(basis.right, right),
                "right at ({pitch}, {yaw}): {:?}",
                basis.right
            );
            assert!(
                close(basis.up, up),
                "up at ({pitch}, {yaw}): {:?}",
                basis.up
            );
            assert!(
                close(basis.back, back),
                "back at ({pitch}, {yaw}): {:?}",
                basis.back
            );
        }
    }

    #[test]
    fn every_basis_is_orthonormal_and_right_handed() {
        for pitch in [-90.0, -45.0, 0.0, 30.0, 90.0] {
            for yaw in [-180.0, -100.0, 0.0, 45.0, 135.0] {
                let b = Orientation::from_degrees(pitch, yaw).basis();
                assert!((b.right.length() - 1.0).abs() < TOLERANCE);
                assert!((b.up.length() - 1.0).abs() < TOLERANCE);
                assert!(b.right.dot(b.up).abs() < TOLERANCE);
                assert!(close(b.right.cross(b.up), b.back));
            }
        }
    }

    #[test]
    fn reverse_view_is_the_horizontal_mirror() {
        let point = DVec3::new(0.3, -0.7, 1.9);
        for (pitch, yaw) in [(0.0, 0.0), (20.0, 70.0), (-60.0, -150.0)] {
            let o = Orientation::from_degrees(pitch, yaw);
            let a = o.basis().project(point);
            let b = o.reversed().basis().project(point);
            assert!((b - DVec2::new(-a.x, a.y)).length() < TOLERANCE);
            assert!((o.basis().depth(point) + o.reversed().basis().depth(point)).abs() < TOLERANCE);
        }
    }

    #[test]
    fn pole_views_at_other_yaws_are_rotations_of_the_image() {
        let point = DVec3::new(0.3, -0.7, 1.9);
        for pitch in [90.0_f64, -90.0] {
            let from = Orientation::from_degrees(pitch, 20.0);
            let to = Orientation::from_degrees(pitch, 110.0);
            let angle = pole_image_rotation(from.pitch, from.yaw, to.yaw);
            let rotated = rotation_matrix(angle) * from.basis().project(point);
            assert!((rotated - to.basis().project(point)).length() < TOLERANCE);
        }
    }

    #[test]
    fn wrap_angle_maps_into_half_open_range() {
        let cases = [
            (PI, -PI),
            (-PI, -PI),
            (3.0 * PI, -PI),
            (0.5, 0.5),
            (-7.0 * PI / 2.0, PI / 2.0),
        ];
        for (input, expected) in cases {
            assert!(
                (wrap_angle(input) - expected).abs() < 1e-12,
                "{input} → {}",
                wrap_angle(input)
            );
        }
    }
}
