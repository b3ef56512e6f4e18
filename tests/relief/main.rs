//! Relief's integration tests, in one binary so that Bevy is linked once.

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
