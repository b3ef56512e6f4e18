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

mod material;

pub use material::{effect_shader_defs, gpu_material, texels_per_pixel};

use super::extract::{
    ExtractedMaterials, ExtractedModelView, ExtractedRoots, ExtractedShapes, ExtractedTime,
};
use super::gpu::{GpuMaterial, GpuSphereJob};
use crate::math::DVec3;
use crate::math::environment::{CUBE_FACE_SIZE, environment_cube};
use crate::scene::format::Effect;
use bevy::ecs::entity::EntityHashMap;
use bevy::math::Vec4;
use bevy::prelude::*;
use bevy::render::diagnostic::RecordDiagnostics;
use bevy::render::render_resource::binding_types::{
    sampler, storage_buffer_read_only, texture_cube,
};
use bevy::render::render_resource::{
    BindGroup, BindGroupEntries, BindGroupLayoutDescriptor, BindGroupLayoutEntries,
    CachedRenderPipelineId, ColorTargetState, ColorWrites, Extent3d, FilterMode, FragmentState,
    LoadOp, Operations, PipelineCache, RenderPassColorAttachment, RenderPassDescriptor,
    RenderPipelineDescriptor, Sampler, SamplerBindingType, SamplerDescriptor, ShaderStages,
    StorageBuffer, StoreOp, Texture, TextureDataOrder, TextureDescriptor, TextureDimension,
    TextureFormat, TextureSampleType, TextureUsages, TextureView, TextureViewDescriptor,
    TextureViewDimension, VertexState,
};
use bevy::render::renderer::{RenderContext, RenderDevice, RenderQueue};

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

/// Bakes the procedural environment into a cube texture (sRGB texels).
fn environment_cube_view(device: &RenderDevice, queue: &RenderQueue) -> TextureView {
    let encode = crate::scene::color::linear_to_srgb;
    let bytes: Vec<u8> = environment_cube()
        .iter()
        .flat_map(|c| [encode(c.x), encode(c.y), encode(c.z), 255])
        .collect();
    let texture = device.create_texture_with_data(
        queue,
        &TextureDescriptor {
            label: Some("relief_environment_map"),
            size: Extent3d {
                width: CUBE_FACE_SIZE,
                height: CUBE_FACE_SIZE,
                depth_or_array_layers: 6,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: TextureDimension::D2,
            format: TextureFormat::Rgba8UnormSrgb,
            usage: TextureUsages::TEXTURE_BINDING | TextureUsages::COPY_DST,
            view_formats: &[],
        },
        TextureDataOrder::LayerMajor,
        &bytes,
    );
    texture.create_view(&TextureViewDescriptor {
        label: Some("relief_environment_map"),
        dimension: Some(TextureViewDimension::Cube),
        ..default()
    })
}

fn vec4(v: DVec3, w: f32) -> Vec4 {
    Vec4::new(v.x as f32, v.y as f32, v.z as f32, w)
}

/// Lays out the layers, sizes each to the shapes that read it, rebuilds the
/// texture when the number of layers or the array's side changed, and lists
/// the layers whose sphere changed.
pub fn prepare_reference_spheres(
    mut spheres: ResMut<ReferenceSpheres>,
    mut materials: ResMut<ExtractedMaterials>,
    mut roots: ResMut<ExtractedRoots>,
    mut time: ResMut<ExtractedTime>,
    shapes: Res<ExtractedShapes>,
    views: Query<&ExtractedModelView>,
    device: Res<RenderDevice>,
    queue: Res<RenderQueue>,
    pipeline_cache: Res<PipelineCache>,
) {
    let spheres = &mut *spheres;
    let size = roots
        .roots
        .values()
        .map(|r| r.shading.sphere_size)
        .max()
        .unwrap_or(256)
        .clamp(16, 2048);
    let mut entities: Vec<Entity> = materials.materials.keys().copied().collect();
    entities.sort();
    let detail: Vec<f64> = entities
        .iter()
        .map(|e| texels_per_pixel(&materials.materials[e].effect))
        .collect();
    // The materials whose derivative some shape reads (a view's own fill).
    let read_tinted: std::collections::HashSet<Entity> = shapes
        .shapes
        .values()
        .filter(|s| s.tint.is_some())
        .map(|s| s.material)
        .collect();
    let tinted: Vec<usize> = (0..entities.len())
        .filter(|&i| {
            read_tinted.contains(&entities[i])
                && !materials.materials[&entities[i]].effect.is_solid()
        })
        .collect();
    // Each layer's material and whether it holds the derivative.
    let layer_list: Vec<(usize, bool)> = (0..entities.len())
        .map(|i| (i, false))
        .chain(tinted.iter().map(|&i| (i, true)))
        .collect();
    let mut sides = layer_sides(
        &entities,
        &detail,
        &shapes,
        &views,
        &spheres.layer_sides,
        size,
    );
    let derivative_sides: Vec<u32> = tinted.iter().map(|&i| sides[i]).collect();
    sides.extend(derivative_sides);
    let resized = sides != spheres.layer_sides;
    let anything =
        materials.changed || roots.changed || time.changed || resized || spheres.texture.is_none();
    if !anything {
        return;
    }
    materials.changed = false;
    roots.changed = false;
    time.changed = false;
    spheres.layer_of = entities
        .iter()
        .enumerate()
        .map(|(i, e)| (*e, i as u32))
        .collect();
    spheres.derivative_of = tinted
        .iter()
        .enumerate()
        .map(|(j, &i)| (entities[i], (entities.len() + j) as u32))
        .collect();
    let layers = (layer_list.len() as u32).max(1);
    let mut all_dirty = false;
    if spheres.texture.is_none()
        || spheres.size != size
        || spheres.layer_views.len() as u32 != layers
    {
        let texture = device.create_texture(&TextureDescriptor {
            label: Some("relief_reference_spheres"),
            size: Extent3d {
                width: size,
                height: size,
                depth_or_array_layers: layers,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: TextureDimension::D2,
            format: SPHERE_FORMAT,
            usage: TextureUsages::RENDER_ATTACHMENT | TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        });
        spheres.layer_views = (0..layers)
            .map(|layer| {
                texture.create_view(&TextureViewDescriptor {
                    label: Some("relief_reference_sphere_layer"),
                    dimension: Some(TextureViewDimension::D2),
                    base_array_layer: layer,
                    array_layer_count: Some(1),
                    ..default()
                })
            })
            .collect();
        spheres.array_view = Some(texture.create_view(&TextureViewDescriptor {
            label: Some("relief_reference_spheres"),
            dimension: Some(TextureViewDimension::D2Array),
            ..default()
        }));
        spheres.texture = Some(texture);
        spheres.size = size;
        all_dirty = true;
    }
    let gpu_materials: Vec<GpuMaterial> = entities
        .iter()
        .map(|e| gpu_material(&materials.materials[e]))
        .collect();
    let jobs: Vec<GpuSphereJob> = layer_list
        .iter()
        .map(|&(i, derivative)| {
            let m = &materials.materials[&entities[i]];
            let root = roots.roots.get(&m.root);
            let orientation = root.map_or(crate::math::orientation::Orientation::FRONT, |r| {
                r.orientation
            });
            let basis = orientation.normalized().basis();
            let (direction, intensity) = root.map_or(((-0.4, 0.6, 1.0), 1.0), |r| {
                (r.light.direction, r.light.intensity)
            });
            let light = DVec3::new(direction.0, direction.1, direction.2).normalize_or(DVec3::Z);
            let animated = matches!(m.effect, Effect::Lava { .. });
            if m.effect.is_solid() {
                // No shape reads a solid material's sphere: keep its job
                // constant so that turning the model never redraws it.
                return GpuSphereJob {
                    material: i as u32,
                    ..default()
                };
            }
            GpuSphereJob {
                right: vec4(basis.right, 0.0),
                up: vec4(basis.up, 0.0),
                back: vec4(basis.back, 0.0),
                light: vec4(light, intensity as f32),
                time: if animated { time.seconds as f32 } else { 0.0 },
                material: i as u32,
                derivative: u32::from(derivative),
                padding: 0,
            }
        })
        .collect();
    let layer_materials: Vec<GpuMaterial> =
        layer_list.iter().map(|&(i, _)| gpu_materials[i]).collect();
    for layer in 0..layer_list.len() {
        let changed = all_dirty
            || spheres.layer_sides.get(layer) != sides.get(layer)
            || spheres.drawn_jobs.get(layer) != Some(&jobs[layer])
            || spheres.drawn_materials.get(layer) != Some(&layer_materials[layer]);
        if changed && !spheres.dirty.contains(&(layer as u32)) {
            spheres.dirty.push(layer as u32);
        }
    }
    spheres.layer_sides = sides;
    if gpu_materials.is_empty() {
        return;
    }
    spheres.materials.set(gpu_materials);
    spheres.materials.write_buffer(&device, &queue);
    spheres.jobs.set(jobs.clone());
    spheres.jobs.write_buffer(&device, &queue);
    spheres.drawn_jobs = jobs;
    spheres.drawn_materials = layer_materials;
    let (Some(jobs), Some(materials)) = (spheres.jobs.binding(), spheres.materials.binding())
    else {
        return;
    };
    let layout = pipeline_cache.get_bind_group_layout(&spheres.layout);
    spheres.bind_group = Some(device.create_bind_group(
        "relief_sphere_bind_group",
        &layout,
        &BindGroupEntries::sequential((
            jobs,
            materials,
            &spheres.environment,
            &spheres.smooth_sampler,
        )),
    ));
}

/// Each material's sphere side, in the order of `entities` (its layers):
/// [`sphere_side`] of the longest on-screen side of the filled shapes that
/// use it, at the largest zoom of any view, times `detail` (texels per
/// pixel, by layer).
fn layer_sides(
    entities: &[Entity],
    detail: &[f64],
    shapes: &ExtractedShapes,
    views: &Query<&ExtractedModelView>,
    current: &[u32],
    max: u32,
) -> Vec<u32> {
    let ppu = views
        .iter()
        .map(|v| v.framing.pixels_per_unit)
        .fold(0.0, f64::max);
    let mut need: EntityHashMap<f64> = EntityHashMap::default();
    for shape in shapes.shapes.values() {
        if shape.style.fill.is_none() {
            continue;
        }
        let (lo, hi) = shape.bounds;
        let side = (hi - lo).max_element() * ppu;
        let entry = need.entry(shape.material).or_default();
        *entry = entry.max(side);
    }
    entities
        .iter()
        .enumerate()
        .map(|(layer, e)| {
            let now = current.get(layer).copied().unwrap_or(0);
            let need = need.get(e).copied().unwrap_or(0.0) * detail[layer];
            sphere_side(need, now, max)
        })
        .collect()
}

/// Draws the dirty layers (before the cameras, in the render graph).
pub fn draw_reference_spheres(
    mut spheres: ResMut<ReferenceSpheres>,
    pipeline_cache: Res<PipelineCache>,
    mut ctx: RenderContext,
) {
    if spheres.dirty.is_empty() {
        return;
    }
    let (Some(pipeline), Some(bind_group)) = (
        pipeline_cache.get_render_pipeline(spheres.pipeline),
        spheres.bind_group.as_ref(),
    ) else {
        return;
    };
    let diagnostics = ctx.diagnostic_recorder();
    let diagnostics = diagnostics.as_deref();
    let encoder = ctx.command_encoder();
    let span = diagnostics.time_span(encoder, "relief_reference_spheres");
    for &layer in &spheres.dirty {
        let Some(view) = spheres.layer_views.get(layer as usize) else {
            continue;
        };
        let mut pass = encoder.begin_render_pass(&RenderPassDescriptor {
            label: Some("relief_reference_sphere"),
            color_attachments: &[Some(RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target: None,
                ops: Operations {
                    load: LoadOp::Clear(Default::default()),
                    store: StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        let side = spheres.layer_side(layer).max(1) as f32;
        pass.set_viewport(0.0, 0.0, side, side, 0.0, 1.0);
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, bind_group, &[]);
        pass.draw(0..3, layer..layer + 1);
    }
    span.end(encoder);
    let drawn = spheres.dirty.len() as u64;
    spheres.renders += drawn;
    spheres.dirty.clear();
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
