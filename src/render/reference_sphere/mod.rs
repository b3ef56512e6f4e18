//! Reference spheres (paper §4.4): every material's effect rendered on a unit
//! sphere turned to its model's orientation and lit by its light, one layer
//! of a texture array per material. A layer is drawn again only when its
//! material, its model's orientation or light, its size, or (for lava) the
//! scene time changed.
//!
//! **A view's own fill colour.** Every effect is affine in the base colour
//! c: S(c) = S(0) + c·D per channel, D = S(1) − S(0) (Phong's
//! c·(k_a + k_d n·l) + specular, Gooch's cool + α·c to warm + β·c, the
//! environment map's lit c mixed with the sky, textures, lava's crust,
//! object-space hatching's paper). So a shape painted in another colour c′
//! than its material's base c (a key view's `fill`, blended) reads
//! S(c) + (c′ − c)·D: exactly its material lit in c′. D is drawn, in the
//! float layers, as one more layer for each material such a shape uses
//! (the job's `derivative`), only then.
//!
//! A layer's sphere is drawn no larger than it is seen: into the top-left
//! `s`×`s` texels of its layer, `s` the largest on-screen side of the shapes
//! that read it (one texel per pixel, see [`sphere_side`]), at most the
//! scene's `sphere_size`. The shapes read the layer through
//! `uv·s/S` (`S` the array's side), clamped half a texel inside the square.
//!
//! Shader: `shaders/reference_sphere/reference_sphere.wgsl`, composed with
//! the effect table's kinds as shader defs ([`effect_shader_defs`]).

mod draw;
mod environment;
mod material;
mod prepare;

pub use draw::draw_reference_spheres;
pub use material::{effect_shader_defs, gpu_material, texels_per_pixel};
pub use prepare::prepare_reference_spheres;

use super::PrepareSystems;
use super::gpu::{GpuMaterial, GpuSphereJob};
use super::shader_sources::REFERENCE_SPHERE;
use bevy::core_pipeline::schedule::camera_driver;
use bevy::ecs::entity::EntityHashMap;
use bevy::prelude::*;
use bevy::render::render_resource::binding_types::{
    sampler, storage_buffer_read_only, texture_cube,
};
use bevy::render::render_resource::{
    BindGroup, BindGroupLayoutDescriptor, BindGroupLayoutEntries, CachedRenderPipelineId,
    ColorTargetState, ColorWrites, FilterMode, FragmentState, PipelineCache,
    RenderPipelineDescriptor, Sampler, SamplerBindingType, SamplerDescriptor, ShaderStages,
    StorageBuffer, Texture, TextureFormat, TextureSampleType, TextureView, VertexState,
};
use bevy::render::renderer::{RenderDevice, RenderGraph, RenderGraphSystems, RenderQueue};
use bevy::render::{Render, RenderApp, RenderStartup};
use environment::environment_cube_view;

/// Draws the reference spheres: the layers laid out after the shapes'
/// slots and before the shading records that name them, the dirty ones
/// drawn in the render graph before the cameras.
pub struct ReferenceSpherePlugin;

impl Plugin for ReferenceSpherePlugin {
    fn build(&self, app: &mut App) {
        let shader = REFERENCE_SPHERE.add_to(app);
        let Some(render_app) = app.get_sub_app_mut(RenderApp) else {
            return;
        };
        render_app
            .insert_resource(ReferenceSphereShader(shader))
            .add_systems(RenderStartup, init_reference_spheres)
            .add_systems(
                Render,
                prepare_reference_spheres.in_set(PrepareSystems::ReferenceSpheres),
            )
            .add_systems(
                RenderGraph,
                draw_reference_spheres
                    .in_set(RenderGraphSystems::Render)
                    .before(camera_driver),
            );
    }
}

/// The spheres' shader, for their pipeline queued at render start-up.
#[derive(Resource)]
struct ReferenceSphereShader(Handle<Shader>);

/// Makes the [`ReferenceSpheres`]: samplers, the environment map and the
/// pipeline.
fn init_reference_spheres(
    mut commands: Commands,
    shader: Res<ReferenceSphereShader>,
    device: Res<RenderDevice>,
    queue: Res<RenderQueue>,
    cache: Res<PipelineCache>,
) {
    commands.insert_resource(ReferenceSpheres::new(
        &device,
        &queue,
        &cache,
        shader.0.clone(),
    ));
}

/// The sphere textures' format: linear, filterable, renderable.
pub const SPHERE_FORMAT: TextureFormat = TextureFormat::Rgba16Float;

/// The spheres of every material, and what it takes to draw them.
#[derive(Resource)]
pub struct ReferenceSpheres {
    /// The environment map's cube (see [`crate::math::environment`]).
    environment: TextureView,
    texture: Option<Texture>,
    /// All layers, for sampling.
    pub array_view: Option<TextureView>,
    layer_views: Vec<TextureView>,
    /// The array's side `S` (the largest `sphere_size` of the scenes).
    size: u32,
    /// Each layer's drawn side `s` ≤ `S`, by layer.
    layer_sides: Vec<u32>,
    /// Bilinear sampling (smooth effects).
    pub smooth_sampler: Sampler,
    /// Nearest sampling (cel bands stay exact).
    pub nearest_sampler: Sampler,
    /// Layer of each material entity.
    pub layer_of: EntityHashMap<u32>,
    /// Layer of the derivative by the base colour of each material that a
    /// shape painted in a view's own colour uses.
    pub derivative_of: EntityHashMap<u32>,
    materials: StorageBuffer<Vec<GpuMaterial>>,
    jobs: StorageBuffer<Vec<GpuSphereJob>>,
    drawn_jobs: Vec<GpuSphereJob>,
    drawn_materials: Vec<GpuMaterial>,
    /// Layers to draw this frame.
    pub dirty: Vec<u32>,
    bind_group: Option<BindGroup>,
    layout: BindGroupLayoutDescriptor,
    pipeline: CachedRenderPipelineId,
    /// Layers drawn so far (a measure of re-renders).
    pub renders: u64,
}

impl ReferenceSpheres {
    /// Samplers and the pipeline, queued with `shader`.
    pub fn new(
        device: &RenderDevice,
        queue: &RenderQueue,
        cache: &PipelineCache,
        shader: Handle<Shader>,
    ) -> Self {
        let make_sampler = |filter| {
            device.create_sampler(&SamplerDescriptor {
                label: Some("relief_sphere_sampler"),
                mag_filter: filter,
                min_filter: filter,
                ..default()
            })
        };
        let layout = BindGroupLayoutDescriptor::new(
            "relief_sphere_layout",
            &BindGroupLayoutEntries::sequential(
                ShaderStages::VERTEX_FRAGMENT,
                (
                    storage_buffer_read_only::<Vec<GpuSphereJob>>(false),
                    storage_buffer_read_only::<Vec<GpuMaterial>>(false),
                    texture_cube(TextureSampleType::Float { filterable: true }),
                    sampler(SamplerBindingType::Filtering),
                ),
            ),
        );
        let pipeline = cache.queue_render_pipeline(RenderPipelineDescriptor {
            label: Some("relief_reference_sphere".into()),
            layout: vec![layout.clone()],
            vertex: VertexState {
                shader: shader.clone(),
                shader_defs: effect_shader_defs(),
                entry_point: Some("sphere_vertex".into()),
                buffers: Vec::new(),
            },
            fragment: Some(FragmentState {
                shader,
                shader_defs: effect_shader_defs(),
                entry_point: Some("sphere_fragment".into()),
                targets: vec![Some(ColorTargetState {
                    format: SPHERE_FORMAT,
                    blend: None,
                    write_mask: ColorWrites::ALL,
                })],
            }),
            ..default()
        });
        let environment = environment_cube_view(device, queue);
        Self {
            environment,
            texture: None,
            array_view: None,
            layer_views: Vec::new(),
            size: 0,
            layer_sides: Vec::new(),
            smooth_sampler: make_sampler(FilterMode::Linear),
            nearest_sampler: make_sampler(FilterMode::Nearest),
            layer_of: EntityHashMap::default(),
            derivative_of: EntityHashMap::default(),
            materials: StorageBuffer::default(),
            jobs: StorageBuffer::default(),
            drawn_jobs: Vec::new(),
            drawn_materials: Vec::new(),
            dirty: Vec::new(),
            bind_group: None,
            layout,
            pipeline,
            renders: 0,
        }
    }
}

impl ReferenceSpheres {
    /// The side of the sphere drawn in `layer` (0 before it is laid out).
    pub fn layer_side(&self, layer: u32) -> u32 {
        self.layer_sides.get(layer as usize).copied().unwrap_or(0)
    }

    /// How a shape reads `layer`: (`s/S`, the lowest and highest `uv` half a
    /// texel inside the drawn square), so `uv' = clamp(uv, lo, hi)·s/S`.
    pub fn uv_window(&self, layer: u32) -> (f32, f32, f32) {
        let (s, side) = (self.layer_side(layer), self.size);
        if s == 0 || side == 0 {
            return (1.0, 0.0, 1.0);
        }
        let half = 0.5 / s as f32;
        (s as f32 / side as f32, half, 1.0 - half)
    }
}

/// Smallest side a sphere is drawn at, in texels.
pub const MIN_SPHERE_SIDE: u32 = 32;

/// The side to draw a sphere at for shapes at most `need` pixels on their
/// longest on-screen side, now drawn at `current` (0: not yet): `need`
/// rounded up to 16 texels, between [`MIN_SPHERE_SIDE`] and `max`. A sphere
/// grows at once and shrinks only when that saves a quarter of its side,
/// so a turning shape whose size wavers does not redraw it for that.
pub fn sphere_side(need: f64, current: u32, max: u32) -> u32 {
    let min = MIN_SPHERE_SIDE.min(max);
    let need = if need.is_finite() { need.max(0.0) } else { 0.0 };
    let wanted = ((need / 16.0).ceil() as u32)
        .saturating_mul(16)
        .clamp(min, max);
    let keep = current != 0 && current <= max && wanted <= current && 4 * wanted > 3 * current;
    if keep { current } else { wanted }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sphere_is_as_large_as_its_largest_shape_in_steps_of_16_texels() {
        assert_eq!(sphere_side(100.0, 0, 256), 112);
        assert_eq!(sphere_side(112.0, 0, 256), 112);
        assert_eq!(sphere_side(112.5, 0, 256), 128);
        // Within [32, the scene's sphere_size].
        assert_eq!(sphere_side(3.0, 0, 256), MIN_SPHERE_SIDE);
        assert_eq!(sphere_side(0.0, 0, 256), MIN_SPHERE_SIDE);
        assert_eq!(sphere_side(900.0, 0, 256), 256);
        assert_eq!(sphere_side(20.0, 0, 16), 16);
        assert_eq!(sphere_side(f64::NAN, 0, 256), MIN_SPHERE_SIDE);
        assert_eq!(sphere_side(f64::INFINITY, 0, 256), MIN_SPHERE_SIDE);
    }

    #[test]
    fn a_sphere_grows_at_once_and_shrinks_only_by_a_quarter_or_more() {
        // Grows to what is needed.
        assert_eq!(sphere_side(130.0, 128, 256), 144);
        // Wavering below its side keeps it while the saving is under 1/4.
        assert_eq!(sphere_side(120.0, 128, 256), 128);
        assert_eq!(sphere_side(97.0, 128, 256), 128);
        // 96 is three quarters of 128: shrinks.
        assert_eq!(sphere_side(96.0, 128, 256), 96);
        assert_eq!(sphere_side(10.0, 128, 256), 32);
        // A smaller sphere_size than the current side shrinks it at once.
        assert_eq!(sphere_side(200.0, 256, 128), 128);
    }
}
