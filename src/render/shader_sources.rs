//! The WGSL of Relief's passes, composed from the files in `shaders/`: each
//! pass's file with the shared modules it uses concatenated in front. One
//! list serves Bevy (which compiles them on the GPU) and the validation
//! test (naga, without a GPU).

/// Types and functions the shading passes share.
const SHADING_COMMON: &str = include_str!("../../shaders/shading_common.wgsl");
/// The tonal art map of both hatchings.
const HATCHING: &str = include_str!("../../shaders/hatching.wgsl");

/// A composed shader: its asset path and its source.
pub struct ShaderSource {
    /// Asset path Bevy knows it by (and error messages name).
    pub path: &'static str,
    /// The WGSL, shared modules first.
    pub source: String,
}

/// The shape pass: stencil, cover with the normal field and the spheres, strokes.
pub fn shape_shader() -> ShaderSource {
    ShaderSource {
        path: "relief/shaders/shape.wgsl",
        source: [
            SHADING_COMMON,
            HATCHING,
            include_str!("../../shaders/shape.wgsl"),
        ]
        .concat(),
    }
}

/// The normal-field compute pass (eq. 1–3 at the grid vertices).
pub fn normal_field_shader() -> ShaderSource {
    ShaderSource {
        path: "relief/shaders/normal_field.wgsl",
        source: [
            SHADING_COMMON,
            include_str!("../../shaders/normal_field.wgsl"),
        ]
        .concat(),
    }
}

/// The fur compute pass and its strands' drawing.
pub fn fur_shader() -> ShaderSource {
    ShaderSource {
        path: "relief/shaders/fur.wgsl",
        source: [SHADING_COMMON, include_str!("../../shaders/fur.wgsl")].concat(),
    }
}

/// The reference spheres, one per material and effect.
pub fn reference_sphere_shader() -> ShaderSource {
    ShaderSource {
        path: "relief/shaders/reference_sphere.wgsl",
        source: [
            HATCHING,
            include_str!("../../shaders/reference_sphere.wgsl"),
        ]
        .concat(),
    }
}

/// Every composed shader.
pub fn all_shaders() -> [ShaderSource; 4] {
    [
        shape_shader(),
        normal_field_shader(),
        fur_shader(),
        reference_sphere_shader(),
    ]
}
