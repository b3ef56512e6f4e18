//! The WGSL of Relief's passes, in the top-level `shaders/` folder laid out
//! as `src/render/` is (`shaders/shape_pass/shape.wgsl` for
//! `render/shape_pass/`, `shaders/normal_field/normal_field.wgsl`, …) and
//! embedded in the binary, so `relief` runs from any directory. The shared
//! modules declare `#define_import_path relief::…` and the passes
//! `#import` what they use from them; Bevy's shader composer (naga_oil)
//! links them. One list serves Bevy, which compiles them on the GPU, and
//! the validation test, which composes them with naga_oil on the CPU.
//!
//! - `relief::shading_common` (`shaders/shading/shading_common.wgsl`): the shape
//!   records, contours, constraint samples and the normal field (eq. 1–3).
//! - `relief::hatching` (`shaders/shading/hatching.wgsl`): the tonal art map.
//! - the shape pass: stencil fans, shaded covers, strokes, fur strands;
//! - the normal-field compute pass: eq. 1–3 at the grid vertices;
//! - the fur compute pass: strands grown on a root lattice inside each shape;
//! - the reference spheres: every effect on a unit sphere, one texture layer
//!   per material;
//! - the straight-alpha pass: premultiplied pixels to straight colour.

use bevy::prelude::*;

/// One WGSL file: its asset path and its source.
#[derive(Clone, Copy, Debug)]
pub struct ShaderSource {
    /// Asset path Bevy knows it by (and error messages name).
    pub path: &'static str,
    /// The WGSL, as written (imports unresolved).
    pub source: &'static str,
}

impl ShaderSource {
    /// Adds the shader to the app's shader assets (a render feature's
    /// plugin adds its own), for the feature's pipelines to compile.
    pub fn add_to(self, app: &mut App) -> Handle<Shader> {
        let mut shaders = app.world_mut().resource_mut::<Assets<Shader>>();
        shaders.add(Shader::from_wgsl(self.source, self.path))
    }
}

/// `relief::shading_common`: the shapes' shading data and the normal field.
pub const SHADING_COMMON: ShaderSource = ShaderSource {
    path: "relief/shading/shading_common.wgsl",
    source: include_str!("../../shaders/shading/shading_common.wgsl"),
};

/// `relief::hatching`: the tonal art map of both hatchings.
pub const HATCHING: ShaderSource = ShaderSource {
    path: "relief/shading/hatching.wgsl",
    source: include_str!("../../shaders/shading/hatching.wgsl"),
};

/// The shape pass: stencil, cover with the normal field and the spheres, strokes.
pub const SHAPE: ShaderSource = ShaderSource {
    path: "relief/shape_pass/shape.wgsl",
    source: include_str!("../../shaders/shape_pass/shape.wgsl"),
};

/// The normal-field compute pass (eq. 1–3 at the grid vertices).
pub const NORMAL_FIELD: ShaderSource = ShaderSource {
    path: "relief/normal_field/normal_field.wgsl",
    source: include_str!("../../shaders/normal_field/normal_field.wgsl"),
};

/// The fur compute pass and its strands' drawing.
pub const FUR: ShaderSource = ShaderSource {
    path: "relief/fur/fur.wgsl",
    source: include_str!("../../shaders/fur/fur.wgsl"),
};

/// The reference spheres, one per material and effect.
pub const REFERENCE_SPHERE: ShaderSource = ShaderSource {
    path: "relief/reference_sphere/reference_sphere.wgsl",
    source: include_str!("../../shaders/reference_sphere/reference_sphere.wgsl"),
};

/// Straight alpha after the shapes, for views on a transparent background.
pub const STRAIGHT_ALPHA: ShaderSource = ShaderSource {
    path: "relief/straight_alpha/straight_alpha.wgsl",
    source: include_str!("../../shaders/straight_alpha/straight_alpha.wgsl"),
};

/// The modules the passes import, each before those that import it.
pub const SHARED_MODULES: [ShaderSource; 2] = [SHADING_COMMON, HATCHING];

/// The passes, each with entry points.
pub const PASSES: [ShaderSource; 5] = [SHAPE, NORMAL_FIELD, FUR, REFERENCE_SPHERE, STRAIGHT_ALPHA];
