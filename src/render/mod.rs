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
//! each model camera's own render schedule, [`ModelViewGraph`]:
//! [`shape_pass`] clears the view and draws the shapes back to front,
//! stencil-then-cover with MSAA (see [`pipelines`]), shading each fill and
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
//! `#import` the shared modules.

pub mod adapter;
pub mod capture;
pub mod compute_jobs;
pub mod extract;
pub mod frame_diagnostics;
pub mod fur;
pub mod gpu;
pub mod model_image;
pub mod normal_field;
pub mod pipelines;
pub mod prepare;
pub mod reference_sphere;
pub mod shader_sources;
pub mod shading;
pub mod shape_pass;
pub mod shape_views;
pub mod straight_alpha;

use crate::view::ModelCamera;
use bevy::core_pipeline::FullscreenShader;
use bevy::core_pipeline::schedule::camera_driver;
use bevy::core_pipeline::upscaling::upscaling;
use bevy::ecs::schedule::{ScheduleBuildSettings, ScheduleLabel};
use bevy::prelude::*;
use bevy::render::camera::CameraRenderGraph;
use bevy::render::renderer::{RenderGraph, RenderGraphSystems, ViewQuery};
use bevy::render::{ExtractSchedule, Render, RenderApp, RenderStartup, RenderSystems};
use std::collections::HashSet;
use std::sync::{Arc, Mutex};

/// The [`FrameTag`](crate::view::FrameTag)s the shape pass drew completely
/// (every pipeline compiled, every shape on the GPU) and nobody asked about
/// yet; shared by the main and render worlds. A tag whose frame was skipped
/// or drawn without some shape is never in it.
#[derive(Resource, Clone, Default)]
pub struct ShapePassProgress(Arc<Mutex<HashSet<u64>>>);

impl ShapePassProgress {
    /// Records that the frame tagged `tag` was drawn completely.
    pub fn record_complete(&self, tag: u64) {
        if let Ok(mut tags) = self.0.lock() {
            tags.insert(tag);
        }
    }

    /// Whether the frame tagged `tag` was drawn completely.
    pub fn is_complete(&self, tag: u64) -> bool {
        self.0.lock().is_ok_and(|tags| tags.contains(&tag))
    }

    /// Forgets tags up to `tag` (they will not be asked about again).
    pub fn forget_through(&self, tag: u64) {
        if let Ok(mut tags) = self.0.lock() {
            tags.retain(|&t| t > tag);
        }
    }
}

/// MSAA sample counts a camera may ask for: 1 (off) and 4, the two every
/// WebGPU adapter supports for the colour and stencil formats used.
pub const MSAA_SAMPLES: [u32; 2] = [1, 4];

/// The antialiasing component of a camera drawing shapes with `samples`
/// MSAA samples per pixel (one of [`MSAA_SAMPLES`]; anything else is 4).
pub fn antialiasing(samples: u32) -> impl Bundle {
    bevy::render::view::Msaa::from_samples(if MSAA_SAMPLES.contains(&samples) {
        samples
    } else {
        4
    })
}

/// The render schedule of a model camera's view, in place of Bevy's 2D one
/// ([`bevy::core_pipeline::schedule::Core2d`]): the shape pass, the
/// straight-alpha pass, the upscaling copy to the target. A model camera
/// draws nothing but its model, so Bevy's 2D main pass only cleared the
/// view and resolved its MSAA samples, a second time before the shape
/// pass's own resolve: with a software rasteriser that was a whole
/// multisampled frame's work, every frame.
#[derive(ScheduleLabel, Debug, Clone, PartialEq, Eq, Hash, Default)]
pub struct ModelViewGraph;

impl ModelViewGraph {
    /// The schedule, its systems added.
    fn schedule() -> Schedule {
        let mut schedule = Schedule::new(Self);
        schedule.set_build_settings(ScheduleBuildSettings {
            auto_insert_apply_deferred: false,
            ..default()
        });
        schedule.add_systems(
            (
                shape_pass::shape_pass,
                straight_alpha::straight_alpha_pass,
                upscaling.run_if(copies_to_target),
            )
                .chain(),
        );
        schedule
    }
}

/// Whether the view's picture is copied to its camera's target (Bevy's
/// upscaling pass): unless the shape pass drew straight into the target.
fn copies_to_target(view: ViewQuery<Option<&shape_views::ShapeViewResources>>) -> bool {
    view.into_inner().is_none_or(|r| r.direct.is_none())
}

/// The WGSL modules the passes `#import`, held so they stay loaded.
#[derive(Resource)]
pub struct SharedShaderModules(pub Vec<Handle<Shader>>);

/// Draws every [`ModelCamera`](crate::view::ModelCamera)'s model.
pub struct ShapeRenderPlugin;

impl Plugin for ShapeRenderPlugin {
    fn build(&self, app: &mut App) {
        let mut shaders = app.world_mut().resource_mut::<Assets<Shader>>();
        let mut add = |file: shader_sources::ShaderSource| {
            shaders.add(Shader::from_wgsl(file.source, file.path))
        };
        // The shared modules stay loaded (held here) for the passes' imports.
        let modules = shader_sources::SHARED_MODULES.map(&mut add);
        let shape = add(shader_sources::SHAPE);
        let field = add(shader_sources::NORMAL_FIELD);
        let fur = add(shader_sources::FUR);
        let sphere = add(shader_sources::REFERENCE_SPHERE);
        let straight = add(shader_sources::STRAIGHT_ALPHA);
        app.insert_resource(SharedShaderModules(modules.to_vec()));
        // A model camera is a 2D camera drawn by its own schedule.
        app.register_required_components_with::<ModelCamera, CameraRenderGraph>(|| {
            CameraRenderGraph::new(ModelViewGraph)
        });
        let progress = ShapePassProgress::default();
        app.insert_resource(progress.clone());
        let Some(render_app) = app.get_sub_app_mut(RenderApp) else {
            return;
        };
        render_app
            .insert_resource(progress)
            .insert_resource(pipelines::ShapePipelines::new(shape))
            .insert_resource(ShadersToQueue {
                field,
                fur,
                sphere,
                straight,
            })
            .init_resource::<extract::ExtractedShapes>()
            .init_resource::<extract::ExtractedMaterials>()
            .init_resource::<extract::ExtractedRoots>()
            .init_resource::<extract::ExtractedTime>()
            .init_resource::<prepare::GpuShapes>()
            .init_resource::<shading::ShadingBuffers>()
            .init_resource::<fur::FurBuffers>()
            .add_systems(RenderStartup, queue_shading_pipelines)
            .add_systems(
                ExtractSchedule,
                (
                    extract::extract_shapes,
                    extract::extract_model_views,
                    extract::extract_shading_inputs,
                ),
            )
            .add_systems(
                Render,
                (
                    (
                        prepare::prepare_shapes,
                        reference_sphere::prepare_reference_spheres,
                        shading::prepare_shading,
                        fur::prepare_fur,
                    )
                        .chain()
                        .in_set(RenderSystems::PrepareResources),
                    (
                        shape_views::prepare_shape_views,
                        straight_alpha::prepare_straight_alpha_views,
                    )
                        .in_set(RenderSystems::PrepareBindGroups),
                ),
            )
            .add_systems(
                RenderGraph,
                (
                    reference_sphere::draw_reference_spheres,
                    normal_field::evaluate_normal_fields,
                    fur::grow_fur,
                )
                    .in_set(RenderGraphSystems::Render)
                    .before(camera_driver),
            )
            .add_schedule(ModelViewGraph::schedule());
    }
}

/// Shaders whose pipelines need the render device (queued at render start-up).
#[derive(Resource)]
struct ShadersToQueue {
    field: Handle<Shader>,
    fur: Handle<Shader>,
    sphere: Handle<Shader>,
    straight: Handle<Shader>,
}

fn queue_shading_pipelines(
    mut commands: Commands,
    shaders: Res<ShadersToQueue>,
    device: Res<bevy::render::renderer::RenderDevice>,
    queue: Res<bevy::render::renderer::RenderQueue>,
    cache: Res<bevy::render::render_resource::PipelineCache>,
    fullscreen: Res<FullscreenShader>,
) {
    commands.insert_resource(straight_alpha::StraightAlphaPipelines::new(
        fullscreen.clone(),
        shaders.straight.clone(),
    ));
    commands.insert_resource(normal_field::NormalFieldPipeline::new(
        &cache,
        shaders.field.clone(),
    ));
    commands.insert_resource(fur::FurPipeline::new(&cache, shaders.fur.clone()));
    commands.insert_resource(reference_sphere::ReferenceSpheres::new(
        &device,
        &queue,
        &cache,
        shaders.sphere.clone(),
    ));
}
