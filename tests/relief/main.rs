//! Relief's integration tests, in one binary so that Bevy is linked once.

/// Starts a test that draws on the GPU: on a machine without any adapter
/// (no Vulkan driver, not even Mesa's lavapipe) it says so and returns, so
/// the test reports why instead of failing obscurely — unless
/// `RELIEF_REQUIRE_GPU` is set (`.ci/run` sets it), where a missing adapter
/// fails the test.
macro_rules! require_gpu {
    () => {
        if let Some(reason) = $crate::gpu_problem() {
            assert!(
                std::env::var_os("RELIEF_REQUIRE_GPU").is_none(),
                "no GPU adapter, and RELIEF_REQUIRE_GPU is set: {reason}"
            );
            eprintln!("skipped: this test needs a GPU adapter: {reason}");
            return;
        }
    };
}

mod app;
mod bad_input;
mod bevy_app;
mod character_head;
mod cli;
mod controls;
mod crash_safety;
mod editor;
mod editor_app;
mod editor_turns;
mod editor_variants;
mod export;
mod expressions;
mod farm;
mod fidelity;
mod fuzz;
// The fuzzing harness, shared with `examples/fuzz.rs` (not part of the library).
mod fuzz_harness;
mod game;
mod live;
mod live_app;
mod model_stages;
mod part_turns;
mod per_view_style;
mod physics;
mod portrait;
mod render;
mod render_app;
mod render_fur;
mod render_maps;
mod render_shading;
mod scene_files;
mod shaders;
mod support;
mod svg_import;
mod talker;
mod timeline;
mod turn_round;

pub use support::{BUNDLED_SCENES, bundled_scene, crate_root, gpu_problem};
