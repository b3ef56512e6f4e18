//! Laying out the sphere array each frame: a layer per material and per
//! derivative, each sized to the shapes that read it; the layers whose
//! sphere changed listed for drawing.

use super::{ReferenceSpheres, SPHERE_FORMAT, gpu_material, sphere_side, texels_per_pixel};
use crate::math::DVec3;
use crate::render::extract::{
    ExtractedMaterial, ExtractedMaterials, ExtractedModelView, ExtractedRoot, ExtractedRoots,
    ExtractedShapes, ExtractedTime,
};
use crate::render::gpu::{GpuMaterial, GpuSphereJob};
use crate::scene::format::Effect;
use bevy::ecs::entity::EntityHashMap;
use bevy::math::Vec4;
use bevy::prelude::*;
use bevy::render::render_resource::{
    BindGroupEntries, Extent3d, PipelineCache, TextureDescriptor, TextureDimension, TextureUsages,
    TextureViewDescriptor, TextureViewDimension,
};
use bevy::render::renderer::{RenderDevice, RenderQueue};

/// The layers of the sphere array: one per material, in the order of their
/// entities, then one per material whose derivative by the base colour
/// some shape reads (a view's own fill).
struct SphereLayers {
    /// The materials, sorted: material `i` is drawn in layer `i`.
    entities: Vec<Entity>,
    /// The materials (indices into `entities`) with a derivative layer: the
    /// `j`-th drawn in layer `entities.len() + j`.
    tinted: Vec<usize>,
}

impl SphereLayers {
    /// The layers of the extracted materials, and of the derivatives of
    /// those not solid that a tinted shape uses.
    fn of(materials: &ExtractedMaterials, shapes: &ExtractedShapes) -> Self {
        let mut entities: Vec<Entity> = materials.materials.keys().copied().collect();
        entities.sort();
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
        Self { entities, tinted }
    }

    /// Each layer's material and whether it holds the derivative.
    fn list(&self) -> Vec<(usize, bool)> {
        (0..self.entities.len())
            .map(|i| (i, false))
            .chain(self.tinted.iter().map(|&i| (i, true)))
            .collect()
    }

    /// Each layer's side (see [`layer_sides`]); a derivative's is its
    /// material's.
    fn sides(
        &self,
        materials: &ExtractedMaterials,
        shapes: &ExtractedShapes,
        views: &Query<&ExtractedModelView>,
        current: &[u32],
        max: u32,
    ) -> Vec<u32> {
        let detail: Vec<f64> = self
            .entities
            .iter()
            .map(|e| texels_per_pixel(&materials.materials[e].effect))
            .collect();
        let mut sides = layer_sides(&self.entities, &detail, shapes, views, current, max);
        let derivative_sides: Vec<u32> = self.tinted.iter().map(|&i| sides[i]).collect();
        sides.extend(derivative_sides);
        sides
    }

    /// The layer of each material entity.
    fn layer_of(&self) -> EntityHashMap<u32> {
        self.entities
            .iter()
            .enumerate()
            .map(|(i, e)| (*e, i as u32))
            .collect()
    }

    /// The derivative layer of each tinted material entity.
    fn derivative_of(&self) -> EntityHashMap<u32> {
        self.tinted
            .iter()
            .enumerate()
            .map(|(j, &i)| (self.entities[i], (self.entities.len() + j) as u32))
            .collect()
    }
}

/// The array's side `S`: the largest `sphere_size` of the scenes (256
/// without one), within [16, 2048].
fn array_side(roots: &ExtractedRoots) -> u32 {
    roots
        .roots
        .values()
        .map(|r| r.shading.sphere_size)
        .max()
        .unwrap_or(256)
        .clamp(16, 2048)
}

fn vec4(v: DVec3, w: f32) -> Vec4 {
    Vec4::new(v.x as f32, v.y as f32, v.z as f32, w)
}

/// The job drawing material `m` (number `material`, of root `root`) at
/// `seconds`, or its derivative: the model's orientation and light, the
/// time for lava. A solid material's job is constant.
fn sphere_job(
    m: &ExtractedMaterial,
    root: Option<&ExtractedRoot>,
    seconds: f64,
    material: u32,
    derivative: bool,
) -> GpuSphereJob {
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
            material,
            ..default()
        };
    }
    GpuSphereJob {
        right: vec4(basis.right, 0.0),
        up: vec4(basis.up, 0.0),
        back: vec4(basis.back, 0.0),
        light: vec4(light, intensity as f32),
        time: if animated { seconds as f32 } else { 0.0 },
        material,
        derivative: u32::from(derivative),
        padding: 0,
    }
}

/// What the sphere shader reads this frame: every material, and each
/// layer's job and material.
struct SphereInputs {
    /// By material.
    materials: Vec<GpuMaterial>,
    /// By layer.
    jobs: Vec<GpuSphereJob>,
    /// By layer.
    layer_materials: Vec<GpuMaterial>,
}

impl SphereInputs {
    /// The inputs of the layers `list` (see [`SphereLayers::list`]).
    fn of(
        layers: &SphereLayers,
        list: &[(usize, bool)],
        materials: &ExtractedMaterials,
        roots: &ExtractedRoots,
        time: &ExtractedTime,
    ) -> Self {
        let gpu_materials: Vec<GpuMaterial> = layers
            .entities
            .iter()
            .map(|e| gpu_material(&materials.materials[e]))
            .collect();
        let jobs: Vec<GpuSphereJob> = list
            .iter()
            .map(|&(i, derivative)| {
                let m = &materials.materials[&layers.entities[i]];
                let root = roots.roots.get(&m.root);
                sphere_job(m, root, time.seconds, i as u32, derivative)
            })
            .collect();
        let layer_materials = list.iter().map(|&(i, _)| gpu_materials[i]).collect();
        Self {
            materials: gpu_materials,
            jobs,
            layer_materials,
        }
    }
}

impl ReferenceSpheres {
    /// Makes the texture array anew when there is none or its side or
    /// number of layers changed; whether it did (every layer to draw).
    fn ensure_texture(&mut self, device: &RenderDevice, size: u32, layers: u32) -> bool {
        if self.texture.is_some() && self.size == size && self.layer_views.len() as u32 == layers {
            return false;
        }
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
        self.layer_views = (0..layers)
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
        self.array_view = Some(texture.create_view(&TextureViewDescriptor {
            label: Some("relief_reference_spheres"),
            dimension: Some(TextureViewDimension::D2Array),
            ..default()
        }));
        self.texture = Some(texture);
        self.size = size;
        true
    }

    /// Lists as dirty every layer (with `all`) or those whose side, job or
    /// material differs from the drawn one.
    fn mark_dirty(&mut self, all: bool, sides: &[u32], inputs: &SphereInputs) {
        for layer in 0..inputs.jobs.len() {
            let changed = all
                || self.layer_sides.get(layer) != sides.get(layer)
                || self.drawn_jobs.get(layer) != Some(&inputs.jobs[layer])
                || self.drawn_materials.get(layer) != Some(&inputs.layer_materials[layer]);
            if changed && !self.dirty.contains(&(layer as u32)) {
                self.dirty.push(layer as u32);
            }
        }
    }

    /// Writes the materials and jobs and binds them with the environment
    /// map for the sphere pipeline.
    fn upload(
        &mut self,
        inputs: SphereInputs,
        device: &RenderDevice,
        queue: &RenderQueue,
        pipeline_cache: &PipelineCache,
    ) {
        self.materials.set(inputs.materials);
        self.materials.write_buffer(device, queue);
        self.jobs.set(inputs.jobs.clone());
        self.jobs.write_buffer(device, queue);
        self.drawn_jobs = inputs.jobs;
        self.drawn_materials = inputs.layer_materials;
        let (Some(jobs), Some(materials)) = (self.jobs.binding(), self.materials.binding()) else {
            return;
        };
        let layout = pipeline_cache.get_bind_group_layout(&self.layout);
        self.bind_group = Some(device.create_bind_group(
            "relief_sphere_bind_group",
            &layout,
            &BindGroupEntries::sequential((
                jobs,
                materials,
                &self.environment,
                &self.smooth_sampler,
            )),
        ));
    }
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
    let size = array_side(&roots);
    let layers = SphereLayers::of(&materials, &shapes);
    let list = layers.list();
    let sides = layers.sides(&materials, &shapes, &views, &spheres.layer_sides, size);
    let resized = sides != spheres.layer_sides;
    let anything =
        materials.changed || roots.changed || time.changed || resized || spheres.texture.is_none();
    if !anything {
        return;
    }
    materials.changed = false;
    roots.changed = false;
    time.changed = false;
    spheres.layer_of = layers.layer_of();
    spheres.derivative_of = layers.derivative_of();
    let all_dirty = spheres.ensure_texture(&device, size, (list.len() as u32).max(1));
    let inputs = SphereInputs::of(&layers, &list, &materials, &roots, &time);
    spheres.mark_dirty(all_dirty, &sides, &inputs);
    spheres.layer_sides = sides;
    if inputs.materials.is_empty() {
        return;
    }
    spheres.upload(inputs, &device, &queue, &pipeline_cache);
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
