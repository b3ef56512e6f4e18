//! A camera showing one model, framed to fit it at every orientation.

use crate::math::DVec2;
use crate::math::framing::Framing;
use crate::math::orientation::Orientation;
use crate::math::orientation_space::BoundingSphere;
use crate::model::{ModelBounds, ModelOrientation, ModelRoll};
use bevy::prelude::*;

/// A 2D camera that draws the model under scene root `root`.
#[derive(Component, Clone, Copy, Debug, PartialEq)]
#[require(Camera2d)]
pub struct ModelCamera {
    /// The scene root ([`crate::model::ReliefScene`]) shown.
    pub root: Entity,
    /// Magnification over the fitted framing (1: the model fits the view).
    pub zoom: f64,
    /// Image offset in pixels (x right, y up).
    pub pan: DVec2,
    /// Fit this sphere instead of the model's bounds: the editor holds its
    /// view still while edits change the model (`None`: follow the model).
    pub fit: Option<BoundingSphere>,
    /// What the camera draws: the shaded picture, or its normal map.
    pub output: ViewOutput,
    /// Write straight (not premultiplied) colour: for a camera drawing on a
    /// transparent background whose image others composite (a sprite in a
    /// game, an RGBA PNG). Costs one full-screen pass.
    pub straight_alpha: bool,
}

/// What a model camera draws.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ViewOutput {
    /// The shaded picture.
    #[default]
    Color,
    /// The normal map: every visible shape's normal field in screen space,
    /// RGB = n·½ + ½ (raw, not sRGB-encoded), alpha = coverage; with
    /// `y_down` the green channel points down the image (DirectX style:
    /// Unreal) instead of up (OpenGL style: Godot 4, Unity, Blender).
    Normals {
        /// Green grows downwards.
        y_down: bool,
    },
    /// The depth map: grey = ½ + (z − z_c)/2R (raw, not sRGB-encoded; white
    /// nearest), alpha = coverage, where z is each visible shape's depth
    /// plus its height ρ·n_z (a sphere of radius ρ about its anchor, ρ half
    /// the shorter side of its box, n the normal field), z_c the depth of
    /// the model's bounding sphere's centre and R its radius.
    Depth,
}

/// Degrees the model turns per pixel dragged (viewer and editor alike).
pub const DEGREES_PER_PIXEL: f64 = 0.4;
/// Zoom factor per wheel line.
pub const ZOOM_PER_LINE: f64 = 1.1;
/// Wheel pixels that count as one line (touchpads scroll in pixels).
pub const PIXELS_PER_LINE: f64 = 40.0;
/// Zoom limits.
pub const ZOOM_RANGE: (f64, f64) = (0.1, 50.0);

/// `o` turned by a drag of `drag` pixels (x right, y down): right turns the
/// model's front to the right (yaw falls), down tips its top towards the
/// viewer (pitch rises, held within ±90°); [`DEGREES_PER_PIXEL`] each.
pub fn orbit(o: Orientation, drag: DVec2) -> Orientation {
    let pitch = (o.pitch + (drag.y * DEGREES_PER_PIXEL).to_radians())
        .clamp(-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2);
    let yaw = o.yaw - (drag.x * DEGREES_PER_PIXEL).to_radians();
    Orientation { pitch, yaw }.normalized()
}

/// Share of the view's shorter half-side inside which a drag turns the
/// model; a drag that starts outside it rolls (the virtual trackball).
pub const TRACKBALL_RADIUS: f64 = 0.9;

/// What a drag does, from where it starts (pixels, y down, in a view of `size`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DragKind {
    /// Inside the ball: pitch and yaw ([`orbit`]).
    Turn,
    /// Outside the ball: roll about the view axis ([`roll_by_drag`]).
    Roll,
}

/// A drag starting at `press` turns inside the ball of radius
/// [`TRACKBALL_RADIUS`]·min(w, h)/2 about the view's centre, rolls outside.
pub fn drag_kind(press: DVec2, size: DVec2) -> DragKind {
    let radius = TRACKBALL_RADIUS * 0.5 * size.x.min(size.y);
    if (press - 0.5 * size).length() <= radius {
        DragKind::Turn
    } else {
        DragKind::Roll
    }
}

/// The roll (radians) after the pointer moved from `from` to `to` (pixels,
/// y down) about the view's centre: the signed angle it swept,
/// counter-clockwise on screen positive, so the picture follows the pointer.
pub fn roll_by_drag(roll: f64, from: DVec2, to: DVec2, size: DVec2) -> f64 {
    let up = |p: DVec2| {
        let d = p - 0.5 * size;
        DVec2::new(d.x, -d.y)
    };
    let (a, b) = (up(from), up(to));
    if a.length_squared() == 0.0 || b.length_squared() == 0.0 {
        return roll;
    }
    crate::math::orientation::wrap_angle(roll + a.perp_dot(b).atan2(a.dot(b)))
}

/// A drag of `drag` pixels (y down) on a picture rolled by `roll`, as the
/// drag on the unrolled picture: turning follows the pointer at any roll.
pub fn unrolled_drag(drag: DVec2, roll: f64) -> DVec2 {
    let up = crate::math::DMat2::from_angle(-roll) * DVec2::new(drag.x, -drag.y);
    DVec2::new(up.x, -up.y)
}

impl ModelCamera {
    /// Zooms by `lines` wheel lines, [`ZOOM_PER_LINE`] each, within
    /// [`ZOOM_RANGE`], about the image centre (the pan scales with the zoom).
    pub fn zoom_by_lines(&mut self, lines: f64) {
        let zoom = (self.zoom * ZOOM_PER_LINE.powf(lines)).clamp(ZOOM_RANGE.0, ZOOM_RANGE.1);
        self.pan *= zoom / self.zoom;
        self.zoom = zoom;
    }

    /// Shows `root`, fitted, not panned.
    pub fn new(root: Entity) -> Self {
        Self {
            root,
            zoom: 1.0,
            pan: DVec2::ZERO,
            fit: None,
            output: ViewOutput::Color,
            straight_alpha: false,
        }
    }
}

/// How the camera maps model units to its viewport this frame (computed).
#[derive(Component, Clone, Copy, Debug, PartialEq)]
pub struct ModelFraming(pub Framing);

/// A number the renderer reports back once it has drawn a frame showing the
/// camera's current state completely (every pipeline ready, every shape
/// uploaded): headless rendering raises it when it changes the state and
/// captures the image once the renderer has caught up.
#[derive(Component, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FrameTag(pub u64);

/// Computes [`ModelFraming`] for every camera whose model is built.
pub fn frame_model_cameras(
    mut commands: Commands,
    cameras: Query<(Entity, &ModelCamera, &Camera, Option<&ModelFraming>)>,
    roots: Query<(&ModelOrientation, Option<&ModelRoll>, Option<&ModelBounds>)>,
) {
    for (entity, view, camera, current) in &cameras {
        let (Ok((orientation, roll, bounds)), Some(size)) =
            (roots.get(view.root), camera.physical_viewport_size())
        else {
            continue;
        };
        let Some(sphere) = view.fit.or(bounds.map(|b| b.0)) else {
            continue;
        };
        let size = DVec2::new(f64::from(size.x), f64::from(size.y));
        let framing = ModelFraming(
            Framing::fit(sphere, orientation.0, size)
                .rolled(roll.map_or(0.0, |r| r.0))
                .zoomed_and_panned(view.zoom, view.pan),
        );
        if current != Some(&framing) {
            commands.entity(entity).insert(framing);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_drag_turns_by_the_pixel_rate_and_pitch_stops_at_the_poles() {
        let o = orbit(Orientation::FRONT, DVec2::new(100.0, 50.0));
        assert!((o.yaw.to_degrees() + 40.0).abs() < 1e-9, "{o:?}");
        assert!((o.pitch.to_degrees() - 20.0).abs() < 1e-9);
        let top = orbit(Orientation::FRONT, DVec2::new(0.0, 1000.0));
        assert!((top.pitch - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn the_trackball_turns_inside_and_rolls_outside() {
        let size = DVec2::new(200.0, 100.0);
        assert_eq!(drag_kind(DVec2::new(100.0, 50.0), size), DragKind::Turn);
        assert_eq!(drag_kind(DVec2::new(140.0, 50.0), size), DragKind::Turn);
        assert_eq!(drag_kind(DVec2::new(190.0, 50.0), size), DragKind::Roll);
        // From right of the centre to above it: a quarter turn counter-clockwise.
        let roll = roll_by_drag(0.0, DVec2::new(190.0, 50.0), DVec2::new(100.0, 5.0), size);
        assert!((roll - std::f64::consts::FRAC_PI_2).abs() < 1e-12, "{roll}");
        // Rolled a quarter turn, dragging up the screen turns as dragging right did.
        let d = unrolled_drag(DVec2::new(0.0, -10.0), std::f64::consts::FRAC_PI_2);
        assert!((d - DVec2::new(10.0, 0.0)).length() < 1e-12, "{d:?}");
    }

    #[test]
    fn zoom_keeps_the_image_centre_and_its_limits() {
        let mut camera = ModelCamera::new(Entity::PLACEHOLDER);
        camera.pan = DVec2::new(10.0, -4.0);
        camera.zoom_by_lines(2.0);
        assert!((camera.zoom - 1.21).abs() < 1e-12);
        assert!((camera.pan - DVec2::new(12.1, -4.84)).length() < 1e-9);
        camera.zoom_by_lines(1e3);
        assert_eq!(camera.zoom, ZOOM_RANGE.1);
        camera.zoom_by_lines(-1e4);
        assert_eq!(camera.zoom, ZOOM_RANGE.0);
    }
}
