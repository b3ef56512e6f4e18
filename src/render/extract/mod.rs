//! Copying what the shape pass draws from the main world, only when it changed.
//!
//! Each frame the extract systems copy every shape's style (colours, stroke
//! width, fill rule: a few bytes) and its posed contour only when
//! [`ShapePose`](crate::model::ShapePose) changed or the shape is new
//! ([`shapes`], [`style`]); materials, roots and the scene time only when
//! they differ ([`shading_inputs`]); per view the framing and the draw
//! order, one entity per visible shape ([`model_views`]).

pub mod model_views;
pub mod shading_inputs;
pub mod shapes;
pub mod style;

pub use model_views::{ExtractedModelView, extract_model_views};
pub use shading_inputs::{
    ExtractedMaterial, ExtractedMaterials, ExtractedRoot, ExtractedRoots, ExtractedTime,
    extract_shading_inputs,
};
pub use shapes::{ExtractedShape, ExtractedShapes, extract_shapes};
pub use style::{OPEN_CURVE_WIDTH, ShapeStyle, linear};

use bevy::prelude::*;
use bevy::render::{ExtractSchedule, RenderApp};

/// Extracts the shapes, the model views and the shading inputs every
/// render feature reads.
pub struct ShapeExtractPlugin;

impl Plugin for ShapeExtractPlugin {
    fn build(&self, app: &mut App) {
        let Some(render_app) = app.get_sub_app_mut(RenderApp) else {
            return;
        };
        render_app
            .init_resource::<ExtractedShapes>()
            .init_resource::<ExtractedMaterials>()
            .init_resource::<ExtractedRoots>()
            .init_resource::<ExtractedTime>()
            .add_systems(
                ExtractSchedule,
                (extract_shapes, extract_model_views, extract_shading_inputs),
            );
    }
}
