//! Every WGSL shader, composed as the renderer composes it (naga_oil links
//! the passes' `#import`s to the shared modules), validated by naga on the
//! CPU: a shader error fails `cargo test` on any
//! machine, with or without a GPU (as bevy_hanabi checks its shaders).

use bevy::render::render_resource::TextureFormat;
use naga_oil::compose::ShaderDefValue;
use naga_oil::compose::{
    ComposableModuleDescriptor, Composer, NagaModuleDescriptor, ShaderLanguage,
};
use relief::render::gpu::{constraint_kind, effect_kind};
use relief::render::pipelines::{CoverKind, PipelineKey};
use relief::render::shader_sources::{
    PASSES, REFERENCE_SPHERE, SHADING_COMMON, SHAPE, SHARED_MODULES, ShaderSource,
};
use relief::view::ViewOutput;

/// A composer that knows the shared modules, as Bevy's does.
fn composer() -> Composer {
    let mut composer = Composer::default();
    for module in SHARED_MODULES {
        let added = composer.add_composable_module(ComposableModuleDescriptor {
            source: module.source,
            file_path: module.path,
            language: ShaderLanguage::Wgsl,
            ..Default::default()
        });
        if let Err(e) = added {
            panic!("{}:\n{}", module.path, e.emit_to_string(&composer));
        }
    }
    composer
}

/// `file` with its imports resolved, as one naga module.
fn composed(composer: &mut Composer, file: ShaderSource) -> naga::Module {
    composed_with(composer, file, &[])
}

/// `file` with the shader defs `defs` set, its imports resolved.
fn composed_with(composer: &mut Composer, file: ShaderSource, defs: &[&str]) -> naga::Module {
    composer
        .make_naga_module(NagaModuleDescriptor {
            source: file.source,
            file_path: file.path,
            shader_defs: defs
                .iter()
                .map(|d| (d.to_string(), ShaderDefValue::Bool(true)))
                .collect(),
            ..Default::default()
        })
        .unwrap_or_else(|e| panic!("{} {defs:?}:\n{}", file.path, e.emit_to_string(composer)))
}

/// Panics with naga's error, naming `what`, unless `module` validates.
fn validate(module: &naga::Module, what: &str) {
    let mut validator = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    );
    if let Err(e) = validator.validate(module) {
        panic!("{what}: {e:?}");
    }
}

/// Texture reads (`textureSampleLevel`) in the body of entry point `name`.
fn texture_reads(module: &naga::Module, name: &str) -> usize {
    let entry = module.entry_points.iter().find(|e| e.name == name);
    let entry = entry.unwrap_or_else(|| panic!("no entry point {name}"));
    entry
        .function
        .expressions
        .iter()
        .filter(|(_, e)| matches!(e, naga::Expression::ImageSample { .. }))
        .count()
}

#[test]
fn every_variant_of_the_shape_pass_composes_validates_and_holds_only_its_own_path() {
    let mut composer = composer();
    for format in [TextureFormat::Rgba8UnormSrgb, TextureFormat::Rgba8Unorm] {
        for output in [
            ViewOutput::Color,
            ViewOutput::Normals { y_down: true },
            ViewOutput::Depth,
        ] {
            let key = PipelineKey {
                format,
                samples: 4,
                output,
            };
            let kinds = CoverKind::all(output);
            // Colour: flat, and every combination of the three flags; a
            // data map: normals from the grid or per fragment.
            assert_eq!(kinds.len(), if output == ViewOutput::Color { 9 } else { 2 });
            for kind in kinds {
                let defs: Vec<&str> = key
                    .shader_defs()
                    .into_iter()
                    .chain(kind.shader_defs())
                    .collect();
                let module = composed_with(&mut composer, SHAPE, &defs);
                validate(&module, &format!("{} {defs:?}", SHAPE.path));
                // A shaded colour cover reads the sphere once (nearest or
                // smooth, not both); a flat one and a data map not at all.
                let reads = usize::from(output == ViewOutput::Color && !kind.flat);
                assert_eq!(texture_reads(&module, "shade_fragment"), reads, "{defs:?}");
            }
        }
    }
}

#[test]
fn every_shader_composes_and_validates_without_a_gpu() {
    let mut composer = composer();
    for pass in PASSES {
        let module = composed(&mut composer, pass);
        validate(&module, pass.path);
        assert!(
            !module.entry_points.is_empty(),
            "{} has no entry point",
            pass.path
        );
    }
}

/// The `u32` constants a module declares, by name (a module composed on
/// its own keeps its names).
fn u32_constants(file: ShaderSource) -> Vec<(String, u32)> {
    let module = composed(&mut composer(), file);
    module
        .constants
        .iter()
        .filter_map(|(_, c)| match module.global_expressions[c.init] {
            naga::Expression::Literal(naga::Literal::U32(v)) => Some((c.name.clone()?, v)),
            _ => None,
        })
        .collect()
}

#[test]
fn effect_and_constraint_kinds_are_numbered_alike_in_rust_and_wgsl() {
    let sphere = u32_constants(REFERENCE_SPHERE);
    let effects = [
        ("EFFECT_SOLID", effect_kind::SOLID),
        ("EFFECT_PHONG", effect_kind::PHONG),
        ("EFFECT_GOOCH", effect_kind::GOOCH),
        ("EFFECT_CEL", effect_kind::CEL),
        ("EFFECT_ENVIRONMENT", effect_kind::ENVIRONMENT),
        ("EFFECT_TEXTURE", effect_kind::TEXTURE),
        ("EFFECT_LAVA", effect_kind::LAVA),
        ("EFFECT_HATCH_OBJECT", effect_kind::HATCH_OBJECT),
        ("EFFECT_HATCH_SCREEN", effect_kind::HATCH_SCREEN),
    ];
    let field = u32_constants(SHADING_COMMON);
    let constraints = [
        ("CONSTRAINT_RIDGE", constraint_kind::RIDGE),
        ("CONSTRAINT_VALLEY", constraint_kind::VALLEY),
        ("CONSTRAINT_BUMP", constraint_kind::BUMP),
        ("CONSTRAINT_DENT", constraint_kind::DENT),
        ("CONSTRAINT_KINDS", constraint_kind::KINDS),
    ];
    for (constants, expected, prefix) in [
        (&sphere, &effects[..], "EFFECT_"),
        (&field, &constraints[..], "CONSTRAINT_"),
    ] {
        let declared: Vec<&(String, u32)> = constants
            .iter()
            .filter(|(n, _)| n.starts_with(prefix))
            .collect();
        assert_eq!(declared.len(), expected.len(), "{declared:?}");
        for (name, value) in expected {
            let wgsl = constants.iter().find(|(n, _)| n == name).map(|(_, v)| *v);
            assert_eq!(wgsl, Some(*value), "{name}");
        }
    }
}

#[test]
fn the_stroke_miter_limit_is_the_same_in_rust_and_wgsl() {
    // The shape pass strokes shapes on the GPU, math/stroke.rs boolean
    // regions on the CPU: both must join their corners alike.
    let module = composed(&mut composer(), SHAPE);
    let limit = module.constants.iter().find_map(|(_, c)| {
        match (c.name.as_deref(), &module.global_expressions[c.init]) {
            (Some("MITER_LIMIT"), naga::Expression::Literal(naga::Literal::F32(v))) => Some(*v),
            _ => None,
        }
    });
    assert_eq!(limit, Some(relief::math::stroke::MITER_LIMIT as f32));
}
