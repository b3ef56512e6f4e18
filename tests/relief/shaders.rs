//! Every WGSL shader, composed as the renderer composes it, parsed and
//! validated by naga on the CPU: a shader error fails `cargo test` on any
//! machine, with or without a GPU (as bevy_hanabi checks its shaders).

use relief::render::gpu::{constraint_kind, effect_kind};
use relief::render::shader_sources::{all_shaders, normal_field_shader, reference_sphere_shader};

#[test]
fn every_shader_parses_and_validates_without_a_gpu() {
    for shader in all_shaders() {
        let module = naga::front::wgsl::parse_str(&shader.source)
            .unwrap_or_else(|e| panic!("{}:\n{}", shader.path, e.emit_to_string(&shader.source)));
        let mut validator = naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::default(),
        );
        if let Err(e) = validator.validate(&module) {
            panic!("{}:\n{}", shader.path, e.emit_to_string(&shader.source));
        }
        assert!(
            !module.entry_points.is_empty(),
            "{} has no entry point",
            shader.path
        );
    }
}

/// The `u32` constants a composed shader declares, by name.
fn u32_constants(source: &str) -> Vec<(String, u32)> {
    let module = naga::front::wgsl::parse_str(source).unwrap();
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
    let sphere = u32_constants(&reference_sphere_shader().source);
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
    let field = u32_constants(&normal_field_shader().source);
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
