//! Every WGSL shader, composed as the renderer composes it, parsed and
//! validated by naga on the CPU: a shader error fails `cargo test` on any
//! machine, with or without a GPU (as bevy_hanabi checks its shaders).

use relief::render::shader_sources::all_shaders;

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
