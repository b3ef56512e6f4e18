//! A camera showing one model, framed to fit it at every orientation.

use crate::math::DVec2;
use crate::math::framing::Framing;
use crate::math::orientation_space::BoundingSphere;
use crate::model::{ModelBounds, ModelOrientation};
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
}

impl ModelCamera {
    /// Shows `root`, fitted, not panned.
    pub fn new(root: Entity) -> Self {
        Self {
            root,
            zoom: 1.0,
            pan: DVec2::ZERO,
            fit: None,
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
    roots: Query<(&ModelOrientation, Option<&ModelBounds>)>,
) {
    for (entity, view, camera, current) in &cameras {
        let (Ok((orientation, bounds)), Some(size)) =
            (roots.get(view.root), camera.physical_viewport_size())
        else {
            continue;
        };
        let Some(sphere) = view.fit.or(bounds.map(|b| b.0)) else {
            continue;
        };
        let size = DVec2::new(f64::from(size.x), f64::from(size.y));
        let framing = ModelFraming(
            Framing::fit(sphere, orientation.0, size).zoomed_and_panned(view.zoom, view.pan),
        );
        if current != Some(&framing) {
            commands.entity(entity).insert(framing);
        }
    }
}
