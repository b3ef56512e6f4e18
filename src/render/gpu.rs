//! GPU-side data layouts (mirrored in the WGSL of each feature folder).

use bevy::math::{Vec2, Vec4};
use bevy::render::mesh::VertexBufferLayout;
use bevy::render::render_resource::{ShaderType, VertexFormat, VertexStepMode};

/// The view's map from model units to clip space:
/// `clip = (R(ρ)·(p·ppu + offset) − center·ppu)·pixel`, ppu = scale / pixel.
#[derive(Clone, Copy, Debug, Default, ShaderType)]
#[repr(C)]
pub struct GpuViewTransform {
    /// Model point at the viewport centre.
    pub center: Vec2,
    /// Clip units per model unit (`2·pixels_per_unit / size`).
    pub scale: Vec2,
    /// Clip units per pixel (`2 / size`).
    pub pixel: Vec2,
    /// The normal map's green: 1 up the image, −1 down it. (What the pass
    /// writes, and whether it encodes sRGB, are shader defs: see
    /// [`super::shape_pass::pipelines::PipelineKey::shader_defs`].)
    pub green: f32,
    /// The roll ρ as (cos ρ, sin ρ).
    pub roll: Vec2,
    /// The viewport's centre in framebuffer pixels (y down): what the roll
    /// turns the image about.
    pub viewport_center: Vec2,
    /// The depth map's range: the model's centre depth `z_c` and `1 / 2R`
    /// (R its bounding radius), so `½ + (z − z_c)/2R` spans [0, 1].
    pub depth_range: Vec2,
}

/// Flag of [`GpuShapeRecord::flags`]: evaluate eq. 1–3 per fragment.
pub const FLAG_PER_PIXEL: u32 = 1;
/// Flag: read the sphere with nearest sampling (cel bands stay exact).
pub const FLAG_NEAREST: u32 = 2;
/// Flag: screen-space hatching over the sphere's tone.
pub const FLAG_SCREEN_HATCH: u32 = 4;
/// Flag: the fill is a view's own colour, not the material's: the sphere
/// plus `tint` times its derivative by the base colour (layer `sphere.w`).
pub const FLAG_TINTED: u32 = 8;

/// One shape as the shading passes see it (`ShapeRecord` in
/// `shading/shading_common.wgsl`).
#[derive(Clone, Copy, Debug, Default, PartialEq, ShaderType)]
#[repr(C)]
pub struct GpuShapeRecord {
    /// Fill colour, linear RGBA.
    pub fill: Vec4,
    /// Stroke colour, linear RGBA.
    pub stroke: Vec4,
    /// The normal-field grid's box: min.xy, max.xy (model units).
    pub bounds: Vec4,
    /// Screen-space hatching: pixel offset xy, density, unused.
    pub hatch: Vec4,
    /// Screen-space hatching ink, linear RGBA.
    pub ink: Vec4,
    /// Fur: strand width in pixels, tip fade.
    pub fur: Vec4,
    /// Depth map: the shape's depth z (larger nearer), its height ρ (half
    /// the shorter side of its box: a sphere's front is z + ρ·n_z), unused, unused.
    pub depth: Vec4,
    /// Where the sphere is in its layer: `s/S` (its drawn side over the
    /// array's), the lowest and highest `uv` half a texel inside it, and
    /// the layer of its derivative by the base colour (−1: none).
    pub sphere: Vec4,
    /// The stroke: half-width (pixels or model units), 1 when in model
    /// units, 1 when the contour is closed, unused.
    pub outline: Vec4,
    /// The fill colour less the material's base colour (linear RGB, and
    /// 0): what the sphere's derivative is scaled by (`FLAG_TINTED`).
    pub tint: Vec4,
    /// First contour sample.
    pub contour_offset: u32,
    /// Contour samples.
    pub contour_count: u32,
    /// First constraint sample.
    pub constraint_offset: u32,
    /// Constraint samples.
    pub constraint_count: u32,
    /// First grid vertex in the field buffer.
    pub field_offset: u32,
    /// Grid cells per side.
    pub field_cells: u32,
    /// Reference-sphere layer; −1: flat colour.
    pub layer: i32,
    /// `FLAG_*` bits (read on the CPU: they pick the shape's cover
    /// pipeline, [`super::shape_pass::pipelines::CoverKind`]).
    pub flags: u32,
}

/// Shading-constraint kinds as the shaders number them, packed with a
/// curve's sample count as `KINDS × count + kind` (`CONSTRAINT_*` in
/// `shading/shading_common.wgsl`; a test checks that both agree).
pub mod constraint_kind {
    /// A crest along an open curve.
    pub const RIDGE: u32 = 0;
    /// A crease along an open curve.
    pub const VALLEY: u32 = 1;
    /// A dome inside a closed curve.
    pub const BUMP: u32 = 2;
    /// A hollow inside a closed curve.
    pub const DENT: u32 = 3;
    /// How many kinds there are: the packing's multiplier.
    pub const KINDS: u32 = 4;
}

/// Effect kinds as the sphere shader numbers them: the kinds of the effect
/// table, which hands them to `reference_sphere/reference_sphere.wgsl` as
/// the shader defs `EFFECT_*` (see [`crate::scene::effect_table`]).
pub use crate::scene::effect_table::kind as effect_kind;

/// A material for the sphere shader. Parameters by kind:
/// Phong a = (ambient, diffuse, specular, shininess); Gooch a = (α, β),
/// b = cool, c = warm; cel `bands`, `colors`, `thresholds`; environment
/// a.x = reflectivity; texture a.x = scale, b = second colour, `pattern`;
/// lava a = (speed, scale); hatching a.x = density, b = ink.
#[derive(Clone, Copy, Debug, Default, PartialEq, ShaderType)]
#[repr(C)]
pub struct GpuMaterial {
    /// Base colour, linear RGBA.
    pub base: Vec4,
    /// Parameters.
    pub a: Vec4,
    /// Parameters.
    pub b: Vec4,
    /// Parameters.
    pub c: Vec4,
    /// One of [`effect_kind`].
    pub kind: u32,
    /// Cel bands.
    pub bands: u32,
    /// Texture pattern: 0 checker, 1 stripes, 2 dots.
    pub pattern: u32,
    /// Alignment.
    pub padding: u32,
    /// Cel tones, darkest first.
    pub colors: [Vec4; 16],
    /// Cel thresholds, four per vector.
    pub thresholds: [Vec4; 4],
}

/// One sphere to draw: its model's view axes, light, time, material.
#[derive(Clone, Copy, Debug, Default, PartialEq, ShaderType)]
#[repr(C)]
pub struct GpuSphereJob {
    /// Screen right in model space.
    pub right: Vec4,
    /// Screen up in model space.
    pub up: Vec4,
    /// Towards the viewer in model space.
    pub back: Vec4,
    /// Towards the light (unit, model space) and intensity.
    pub light: Vec4,
    /// Scene time, seconds.
    pub time: f32,
    /// Index into the material buffer.
    pub material: u32,
    /// 1: draw the effect's derivative by the base colour,
    /// `shade(1) − shade(0)`, instead of the effect (see
    /// [`super::reference_sphere`]).
    pub derivative: u32,
    /// Alignment.
    pub padding: u32,
}

/// One vertex: a model-space point and an offset from it in pixels.
pub type GpuVertex = [f32; 4];

/// The vertex buffer layout of [`GpuVertex`]: position at location 0, offset at 1.
pub fn vertex_layout() -> VertexBufferLayout {
    VertexBufferLayout::from_vertex_formats(
        VertexStepMode::Vertex,
        [VertexFormat::Float32x2, VertexFormat::Float32x2],
    )
}

/// A shape's fur for the strand compute pass (`FurRecord` in `fur/fur.wgsl`).
#[derive(Clone, Copy, Debug, Default, PartialEq, ShaderType)]
#[repr(C)]
pub struct GpuFurRecord {
    /// Lower-left corner of the root lattice (model units).
    pub origin: Vec2,
    /// Lattice cell side (model units).
    pub cell: f32,
    /// Strand length (model units).
    pub length: f32,
    /// Tip sag as a share of the length.
    pub gravity: f32,
    /// Jitter of direction and length.
    pub randomness: f32,
    /// Probability of one more strand in a cell (the density's fraction).
    pub extra: f32,
    /// Alignment.
    pub padding: f32,
    /// Lattice columns.
    pub columns: u32,
    /// Lattice rows.
    pub rows: u32,
    /// Whole strands per cell.
    pub per_cell: u32,
    /// First strand in the strand buffers.
    pub strand_offset: u32,
    /// Strand slots (columns × rows × (per_cell + 1)).
    pub strand_capacity: u32,
    /// Seed.
    pub seed: u32,
    /// The shape's slot in the shape records.
    pub shape: u32,
    /// Alignment.
    pub padding2: u32,
}

/// One fur vertex as the strand pass writes it (`FurVertex` in `fur/fur.wgsl`).
#[derive(Clone, Copy, Debug, Default, PartialEq, ShaderType)]
#[repr(C)]
pub struct GpuFurVertex {
    /// A point on the strand (model units).
    pub position: Vec2,
    /// Pixels across the strand from it.
    pub offset: Vec2,
    /// The propagated normal at the root (xy).
    pub normal: Vec2,
    /// Along the strand (0 root, 1 tip) and across it in pixels.
    pub along_across: Vec2,
}

/// Segments per strand.
pub const FUR_SEGMENTS: u32 = 4;
/// Vertices per strand (two triangles per segment).
pub const FUR_VERTICES_PER_STRAND: u32 = FUR_SEGMENTS * 6;
/// Bytes per fur vertex ([`GpuFurVertex`]).
pub const FUR_VERTEX_BYTES: u64 = std::mem::size_of::<GpuFurVertex>() as u64;

/// The vertex buffer layout of fur strands (written by the compute pass).
pub fn fur_vertex_layout() -> VertexBufferLayout {
    VertexBufferLayout::from_vertex_formats(
        VertexStepMode::Vertex,
        [
            VertexFormat::Float32x2,
            VertexFormat::Float32x2,
            VertexFormat::Float32x2,
            VertexFormat::Float32x2,
        ],
    )
}
