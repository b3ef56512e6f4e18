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
mod character_head;
mod cli;
mod editor;
mod editor_app;
mod fidelity;
mod model_stages;
mod render;
mod render_app;
mod render_fur;
mod render_shading;
mod scene_files;
mod shaders;
mod svg_import;
mod timeline;

use std::path::{Path, PathBuf};

/// The crate root (where `assets/` and `tests/` are).
pub fn crate_root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A bundled scene, by file stem (`turtle`, `chair`).
pub fn bundled_scene(stem: &str) -> PathBuf {
    crate_root()
        .join("assets/scenes")
        .join(format!("{stem}.scene.ron"))
}

/// The bundled sample scenes.
pub const BUNDLED_SCENES: [&str; 2] = ["turtle", "chair"];

/// Why this machine cannot render (no GPU adapter), if it cannot; probed once.
pub fn gpu_problem() -> Option<&'static str> {
    static PROBE: std::sync::OnceLock<Option<String>> = std::sync::OnceLock::new();
    PROBE
        .get_or_init(|| relief::render::adapter::probe_adapter().err())
        .as_deref()
}
