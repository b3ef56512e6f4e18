//! The GPU stage — the only module that imports `bevy::render`.
//!
//! Data flow, each frame: [`extract`] copies from the main world what
//! changed (a shape's posed contour and constraints when its pose changed,
//! its style, materials, roots, the scene time; per camera the framing and
//! draw order) → prepare systems: [`prepare`] rebuilds the vertex buffer of
//! each changed shape, [`reference_sphere`] lists the material spheres to
//! redraw, [`shading`] uploads the shape records and contours and lists the
//! normal-field grids to evaluate, [`fur`] lays out the strands to grow →
//! render graph, before the cameras: spheres drawn, grids evaluated
//! ([`normal_field`]) and strands grown, each only where its inputs changed →
//! each model camera's own render schedule, [`ModelViewGraph`]
//! ([`model_view_graph`]):
//! [`shape_pass`] clears the view and draws the shapes back to front,
//! stencil-then-cover with MSAA (see [`shape_pass::pipelines`]), shading each fill and
//! adding its fur; views on a transparent background then get
//! [`straight_alpha`] (premultiplied pixels to straight colour); Bevy's
//! upscaling copies the picture to the camera's target.
//! [`capture`] reads a rendered image back for the headless renders
//! (`crate::headless`, which assembles the apps), [`frame_diagnostics`]
//! the work counters and GPU timings for benchmarks; [`adapter`] checks for
//! a GPU before anything starts.
//!
//! One folder per feature, as Bevy's own crates have (`bevy_pbr`'s
//! `atmosphere/`) — [`shading`] (the shape records, contours and the
//! shared WGSL modules), [`normal_field`], [`fur`], [`reference_sphere`],
//! [`shape_pass`], [`straight_alpha`] — each binding the WGSL of the same
//! name in the top-level `shaders/` folder (`shaders/fur/fur.wgsl` for
//! [`fur`]); [`shader_sources`] embeds and lists the WGSL, whose passes
//! `#import` the shared modules. Each feature has its plugin, registering
//! its shaders, resources and systems; [`ShapeRenderPlugin`] adds them all.

pub mod adapter;
pub mod capture;
pub mod compute_jobs;
pub mod extract;
pub mod frame_diagnostics;
pub mod fur;
pub mod gpu;
pub mod model_image;
pub mod model_view_graph;
pub mod msaa;
pub mod normal_field;
pub mod overlay_camera;
pub mod prepare;
pub mod reference_sphere;
pub mod shader_sources;
pub mod shading;
pub mod shape_pass;
pub mod straight_alpha;

pub use model_view_graph::ModelViewGraph;
pub use msaa::{MSAA_SAMPLES, antialiasing};
pub use overlay_camera::overlay_camera;
pub use shape_pass::ShapePassProgress;

use bevy::prelude::*;
use bevy::render::{Render, RenderApp, RenderSystems};

/// The prepare systems of the features that read what another's wrote,
/// run in this order in [`RenderSystems::PrepareResources`].
#[derive(SystemSet, Debug, Clone, PartialEq, Eq, Hash)]
pub enum PrepareSystems {
    /// Each shape's draws and slot ([`prepare`]).
    Shapes,
    /// The reference spheres' layers, read by the records ([`reference_sphere`]).
    ReferenceSpheres,
    /// The shape records, contours and grids ([`shading`]), read by the fur.
    Shading,
    /// The strand lattices ([`fur`]).
    Fur,
}

/// Draws every [`ModelCamera`](crate::view::ModelCamera)'s model: adds
/// each render feature's plugin, in this order. [`ModelViewGraphPlugin`]
/// comes first: it adds the model cameras' schedule, to which the shape
/// pass and the straight-alpha pass add their systems. The others follow
/// the data flow (each feature's shaders added in this order; order is
/// otherwise kept by [`PrepareSystems`] and the schedules' sets).
///
/// [`ModelViewGraphPlugin`]: model_view_graph::ModelViewGraphPlugin
pub struct ShapeRenderPlugin;

impl Plugin for ShapeRenderPlugin {
    fn build(&self, app: &mut App) {
        app.add_plugins((
            model_view_graph::ModelViewGraphPlugin,
            extract::ShapeExtractPlugin,
            shading::ShadingPlugin,
            shape_pass::ShapePassPlugin,
            reference_sphere::ReferenceSpherePlugin,
            normal_field::NormalFieldPlugin,
            fur::FurPlugin,
            straight_alpha::StraightAlphaPlugin,
        ));
        let Some(render_app) = app.get_sub_app_mut(RenderApp) else {
            return;
        };
        render_app.configure_sets(
            Render,
            (
                PrepareSystems::Shapes,
                PrepareSystems::ReferenceSpheres,
                PrepareSystems::Shading,
                PrepareSystems::Fur,
            )
                .chain()
                .in_set(RenderSystems::PrepareResources),
        );
    }
}
