//! What each model camera's view draws: its framing, draw order, tag and
//! output, copied every frame to its render entity.

use crate::math::framing::Framing;
use crate::model::{DrawOrder, ModelBounds, ModelOrientation};
use crate::view::{FrameTag, ModelCamera, ModelFraming, ViewOutput};
use bevy::prelude::*;
use bevy::render::Extract;
use bevy::render::sync_world::RenderEntity;

/// What a view draws this frame (on the render-world camera entity).
#[derive(Component, Clone, Debug)]
pub struct ExtractedModelView {
    /// Main-world shape entities, back to front.
    pub draw_order: Vec<Entity>,
    /// Model units to pixels.
    pub framing: Framing,
    /// The camera's [`FrameTag`].
    pub tag: u64,
    /// The picture or its normal map.
    pub output: ViewOutput,
    /// Straighten the premultiplied pixels after the shapes.
    pub straight_alpha: bool,
    /// The depth map's range: the depth of the model's bounding sphere's
    /// centre at this orientation, and its radius (model units).
    pub depth_range: (f64, f64),
}

/// Copies each model camera's framing, draw order and tag to its render entity.
pub fn extract_model_views(
    mut commands: Commands,
    cameras: Extract<Query<(RenderEntity, &ModelCamera, &ModelFraming, Option<&FrameTag>)>>,
    roots: Extract<Query<(&DrawOrder, &ModelOrientation, Option<&ModelBounds>)>>,
) {
    for (render_entity, camera, framing, tag) in &cameras {
        let root = roots.get(camera.root).ok();
        let draw_order = root.map_or(Vec::new(), |(o, _, _)| o.0.clone());
        let depth_range = root
            .and_then(|(_, o, b)| b.map(|b| (o.0.basis().depth(b.0.center), b.0.radius)))
            .unwrap_or((0.0, 1.0));
        commands.entity(render_entity).insert(ExtractedModelView {
            draw_order,
            framing: framing.0,
            tag: tag.map_or(0, |t| t.0),
            output: camera.output,
            straight_alpha: camera.straight_alpha,
            depth_range,
        });
    }
}
