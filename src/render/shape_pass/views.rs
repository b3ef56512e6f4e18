//! Per-view resources of the shape pass: the view transform, the bind
//! group of the normal fields and reference spheres, the stencil texture
//! and the pipelines for the view's target.

use super::pipelines::{CoverKind, PipelineKey, STENCIL_FORMAT, ShapePipelineIds, ShapePipelines};
use crate::render::extract::ExtractedModelView;
use crate::render::gpu::{GpuShapeRecord, GpuViewTransform};
use crate::render::reference_sphere::ReferenceSpheres;
use crate::render::shading::ShadingBuffers;
use crate::view::ViewOutput;
use bevy::camera::CameraOutputMode;
use bevy::camera::CompositingSpace;
use bevy::math::Vec2;
use bevy::prelude::*;
use bevy::render::camera::ExtractedCamera;
use bevy::render::render_resource::{
    BindGroup, BindGroupEntries, CachedRenderPipelineId, Extent3d, PipelineCache,
    TextureDescriptor, TextureDimension, TextureUsages, UniformBuffer,
};
use bevy::render::renderer::{RenderDevice, RenderQueue};
use bevy::render::texture::{CachedTexture, TextureCache};
use bevy::render::view::{Msaa, ViewTarget};

/// Per-view resources of the shape pass.
#[derive(Component)]
pub struct ShapeViewResources {
    /// Group 0: view transform, normal fields, reference spheres, samplers.
    pub bind_group: BindGroup,
    /// Group 1: the shapes' shading data.
    pub shared: BindGroup,
    /// The stencil, as many samples as the colour target.
    pub stencil: CachedTexture,
    /// The pipelines for this view's target.
    pub pipelines: ShapePipelineIds,
    /// The cover pipelines of the kinds of shape drawn (queued as a kind
    /// first appears).
    pub covers: Vec<(CoverKind, CachedRenderPipelineId)>,
    /// Where the view can be drawn straight into its camera's target, the
    /// colour that target is cleared to (see [`direct_output`]).
    pub direct: Option<Color>,
}

/// The clear colour of a view the shape pass can draw (resolve, with MSAA)
/// straight into its camera's target, with no copy after it: the view is
/// the whole picture of that target (no viewport, the first camera on it,
/// nothing blended onto it, a clear colour), in the main texture's format,
/// and no pass comes after the shape pass (no straight alpha). `None`:
/// the view is drawn into its main texture and copied to the target.
pub fn direct_output(
    camera: Option<&ExtractedCamera>,
    target: &ViewTarget,
    straight_alpha: bool,
    global_clear: Color,
) -> Option<Color> {
    let camera = camera?;
    let whole = camera.viewport.is_none() && camera.sorted_camera_index_for_target == 0;
    let replaces = matches!(
        camera.output_mode,
        CameraOutputMode::Write {
            blend_state: None,
            ..
        }
    );
    let same_format = target.out_texture_view_format() == Some(target.main_texture_format());
    let linear = matches!(
        camera.compositing_space,
        None | Some(CompositingSpace::Linear)
    );
    if !(whole && replaces && same_format && linear) || straight_alpha {
        return None;
    }
    match camera.clear_color {
        ClearColorConfig::Custom(c) => Some(c),
        ClearColorConfig::Default => Some(global_clear),
        ClearColorConfig::None => None,
    }
}

/// Per view: the transform, the bind group, the stencil texture and the pipelines.
pub fn prepare_shape_views(
    mut commands: Commands,
    views: Query<(
        Entity,
        &ExtractedModelView,
        &ViewTarget,
        &Msaa,
        Option<&ExtractedCamera>,
    )>,
    shading: Res<ShadingBuffers>,
    spheres: Res<ReferenceSpheres>,
    mut pipelines: ResMut<ShapePipelines>,
    pipeline_cache: Res<PipelineCache>,
    global_clear: Res<ClearColor>,
    mut texture_cache: ResMut<TextureCache>,
    device: Res<RenderDevice>,
    queue: Res<RenderQueue>,
) {
    let (Some(fields), Some(sphere_view), Some(shared)) = (
        shading.fields.as_ref(),
        spheres.array_view.as_ref(),
        shading.bind_group.as_ref(),
    ) else {
        return;
    };
    for (entity, view, target, msaa, camera) in &views {
        let mut transform = UniformBuffer::from(view_transform(view, target, camera));
        transform.write_buffer(&device, &queue);
        let Some(transform) = transform.binding() else {
            continue;
        };
        let layout = pipeline_cache.get_bind_group_layout(&pipelines.view_layout);
        let bind_group = device.create_bind_group(
            "relief_shape_view_bind_group",
            &layout,
            &BindGroupEntries::sequential((
                transform,
                fields.as_entire_binding(),
                sphere_view,
                &spheres.smooth_sampler,
                &spheres.nearest_sampler,
            )),
        );
        let stencil = stencil_texture(&mut texture_cache, &device, target, msaa.samples());
        let key = PipelineKey {
            format: target.main_texture_format(),
            samples: msaa.samples(),
            output: view.output,
        };
        let direct = direct_output(camera, target, view.straight_alpha, global_clear.0);
        let covers = cover_pipelines(&mut pipelines, &pipeline_cache, key, &shading.drawn_records);
        commands.entity(entity).insert(ShapeViewResources {
            bind_group,
            shared: shared.clone(),
            stencil,
            pipelines: pipelines.ids(&pipeline_cache, key),
            covers,
            direct,
        });
    }
}

/// The transform of `view` to its camera's viewport (the whole target
/// unless the editor's panels take part of the window).
fn view_transform(
    view: &ExtractedModelView,
    target: &ViewTarget,
    camera: Option<&ExtractedCamera>,
) -> GpuViewTransform {
    let size = target.main_texture().size();
    let viewport = camera
        .and_then(|c| c.physical_viewport_size)
        .unwrap_or(UVec2::new(size.width, size.height));
    let (w, h) = (viewport.x.max(1) as f32, viewport.y.max(1) as f32);
    let origin = camera
        .and_then(|c| c.viewport.as_ref())
        .map_or(Vec2::ZERO, |v| v.physical_position.as_vec2());
    let ppu = view.framing.pixels_per_unit as f32;
    GpuViewTransform {
        center: Vec2::new(view.framing.center.x as f32, view.framing.center.y as f32),
        scale: Vec2::new(2.0 * ppu / w, 2.0 * ppu / h),
        pixel: Vec2::new(2.0 / w, 2.0 / h),
        green: match view.output {
            ViewOutput::Normals { y_down: true } => -1.0,
            _ => 1.0,
        },
        roll: Vec2::new(
            view.framing.roll.cos() as f32,
            view.framing.roll.sin() as f32,
        ),
        viewport_center: origin + 0.5 * Vec2::new(w, h),
        depth_range: Vec2::new(
            view.depth_range.0 as f32,
            (0.5 / view.depth_range.1.max(1e-9)) as f32,
        ),
    }
}

/// The view's stencil texture: the size of its main texture, `samples`
/// samples per pixel.
fn stencil_texture(
    texture_cache: &mut TextureCache,
    device: &RenderDevice,
    target: &ViewTarget,
    samples: u32,
) -> CachedTexture {
    let size = target.main_texture().size();
    texture_cache.get(
        device,
        TextureDescriptor {
            label: Some("relief_shape_stencil"),
            size: Extent3d {
                width: size.width,
                height: size.height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: samples,
            dimension: TextureDimension::D2,
            format: STENCIL_FORMAT,
            usage: TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        },
    )
}

/// The cover pipeline of each kind of shape among `records`, for `key`
/// (queued as a kind first appears), in the order the kinds appear.
fn cover_pipelines(
    pipelines: &mut ShapePipelines,
    cache: &PipelineCache,
    key: PipelineKey,
    records: &[GpuShapeRecord],
) -> Vec<(CoverKind, CachedRenderPipelineId)> {
    let mut covers: Vec<(CoverKind, CachedRenderPipelineId)> = Vec::new();
    for record in records {
        let kind = CoverKind::of(record, key.output);
        if !covers.iter().any(|(k, _)| *k == kind) {
            covers.push((kind, pipelines.cover(cache, key, kind)));
        }
    }
    covers
}
