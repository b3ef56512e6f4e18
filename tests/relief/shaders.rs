//! Every WGSL shader, composed as the renderer composes it (naga_oil links
//! the passes' `#import`s to the shared modules), validated by naga on the
//! CPU: a shader error fails `cargo test` on any
//! machine, with or without a GPU (as bevy_hanabi checks its shaders).

use bevy::render::render_resource::TextureFormat;
use bevy::shader::ShaderDefVal;
use naga_oil::compose::ShaderDefValue;
use naga_oil::compose::{
    ComposableModuleDescriptor, Composer, NagaModuleDescriptor, ShaderLanguage,
};
use relief::render::gpu::constraint_kind;
use relief::render::reference_sphere::effect_shader_defs;
use relief::render::shader_sources::{
    PASSES, REFERENCE_SPHERE, SHADING_COMMON, SHAPE, SHARED_MODULES, ShaderSource,
};
use relief::render::shape_pass::pipelines::{CoverKind, PipelineKey};
use relief::scene::effect_table::EFFECTS;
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

/// The shader defs the renderer always gives `file`: the effect table's
/// kinds for the reference spheres (the renderer's own function).
fn fixed_defs(file: ShaderSource) -> Vec<(String, ShaderDefValue)> {
    if file.path != REFERENCE_SPHERE.path {
        return Vec::new();
    }
    effect_shader_defs()
        .into_iter()
        .map(|def| match def {
            ShaderDefVal::Bool(name, v) => (name, ShaderDefValue::Bool(v)),
            ShaderDefVal::Int(name, v) => (name, ShaderDefValue::Int(v)),
            ShaderDefVal::UInt(name, v) => (name, ShaderDefValue::UInt(v)),
        })
        .collect()
}

/// `file` with the shader defs `defs` set (and its [`fixed_defs`]), its
/// imports resolved.
fn composed_with(composer: &mut Composer, file: ShaderSource, defs: &[&str]) -> naga::Module {
    composer
        .make_naga_module(NagaModuleDescriptor {
            source: file.source,
            file_path: file.path,
            shader_defs: defs
                .iter()
                .map(|d| (d.to_string(), ShaderDefValue::Bool(true)))
                .chain(fixed_defs(file))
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
            // Colour: flat, every combination of the three flags, and the
            // four without screen hatching tinted (a view's own fill); a
            // data map: normals from the grid or per fragment.
            assert_eq!(
                kinds.len(),
                if output == ViewOutput::Color { 13 } else { 2 }
            );
            for kind in kinds {
                let defs: Vec<&str> = key
                    .shader_defs()
                    .into_iter()
                    .chain(kind.shader_defs())
                    .collect();
                let module = composed_with(&mut composer, SHAPE, &defs);
                validate(&module, &format!("{} {defs:?}", SHAPE.path));
                // A shaded colour cover reads the sphere once (nearest or
                // smooth, not both), twice when tinted (the sphere and its
                // derivative); a flat one and a data map not at all.
                let shaded = output == ViewOutput::Color && !kind.flat;
                let reads = usize::from(shaded) * (1 + usize::from(kind.tinted));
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

/// Every `.wgsl` file below `dir`, as paths relative to `dir` with `/`.
fn wgsl_files(dir: &std::path::Path, prefix: &str, found: &mut Vec<String>) {
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    for entry in entries {
        let path = entry.expect("a directory entry").path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if path.is_dir() {
            wgsl_files(&path, &format!("{prefix}{name}/"), found);
        } else if name.ends_with(".wgsl") {
            found.push(format!("{prefix}{name}"));
        }
    }
}

#[test]
fn every_file_in_shaders_is_embedded_and_validated_and_none_lies_under_src() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut on_disk = Vec::new();
    wgsl_files(&root.join("shaders"), "", &mut on_disk);
    on_disk.sort();
    let mut embedded: Vec<String> = SHARED_MODULES
        .iter()
        .chain(PASSES.iter())
        .map(|s| {
            s.path
                .strip_prefix("relief/")
                .expect("asset paths start relief/")
                .to_string()
        })
        .collect();
    embedded.sort();
    // The lists the validation tests walk are exactly the files in `shaders/`,
    // and each embedded source is that file as it is now.
    assert_eq!(on_disk, embedded);
    for shader in SHARED_MODULES.iter().chain(PASSES.iter()) {
        let file = root
            .join("shaders")
            .join(shader.path.strip_prefix("relief/").unwrap());
        let text = std::fs::read_to_string(&file).unwrap();
        assert_eq!(text, shader.source, "{}", file.display());
    }
    let mut under_src = Vec::new();
    wgsl_files(&root.join("src"), "src/", &mut under_src);
    assert!(under_src.is_empty(), "WGSL under src/: {under_src:?}");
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
fn constraint_kinds_are_numbered_alike_in_rust_and_wgsl() {
    let field = u32_constants(SHADING_COMMON);
    let constraints = [
        ("CONSTRAINT_RIDGE", constraint_kind::RIDGE),
        ("CONSTRAINT_VALLEY", constraint_kind::VALLEY),
        ("CONSTRAINT_BUMP", constraint_kind::BUMP),
        ("CONSTRAINT_DENT", constraint_kind::DENT),
        ("CONSTRAINT_KINDS", constraint_kind::KINDS),
    ];
    let declared: Vec<&(String, u32)> = field
        .iter()
        .filter(|(n, _)| n.starts_with("CONSTRAINT_"))
        .collect();
    assert_eq!(declared.len(), constraints.len(), "{declared:?}");
    for (name, value) in constraints {
        let wgsl = field.iter().find(|(n, _)| n == name).map(|(_, v)| *v);
        assert_eq!(wgsl, Some(value), "{name}");
    }
}

/// The `u32` values of the cases of every `switch` in `block`, nested ones
/// included.
fn switch_cases(block: &naga::Block, found: &mut Vec<u32>) {
    for statement in block.iter() {
        match statement {
            naga::Statement::Switch { cases, .. } => {
                for case in cases {
                    if let naga::SwitchValue::U32(v) = case.value {
                        found.push(v);
                    }
                    switch_cases(&case.body, found);
                }
            }
            naga::Statement::Block(inner) => switch_cases(inner, found),
            naga::Statement::If { accept, reject, .. } => {
                switch_cases(accept, found);
                switch_cases(reject, found);
            }
            naga::Statement::Loop {
                body, continuing, ..
            } => {
                switch_cases(body, found);
                switch_cases(continuing, found);
            }
            _ => {}
        }
    }
}

#[test]
fn every_entry_of_the_effect_table_has_one_case_in_the_sphere_shader() {
    // Composed with the renderer's defs (a `#{EFFECT_…}` the table lacks
    // fails here), the sphere's switch on the kind has exactly one case
    // per entry: none missing, none left over from a removed effect.
    let module = composed(&mut composer(), REFERENCE_SPHERE);
    // The effects are shaded in `shade` (the entry point calls it for the
    // effect, or twice for its derivative by the base colour).
    let shade = module
        .functions
        .iter()
        .find(|(_, f)| f.name.as_deref() == Some("shade"))
        .map(|(_, f)| f);
    let shade = shade.expect("the sphere shader's shade function");
    let mut cases = Vec::new();
    switch_cases(&shade.body, &mut cases);
    cases.sort_unstable();
    let mut kinds: Vec<u32> = EFFECTS.iter().map(|e| e.kind).collect();
    kinds.sort_unstable();
    assert_eq!(cases, kinds, "the switch's cases against the table's kinds");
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
