//! What the integration tests share: where the crate and its bundled
//! scenes are, whether this machine can render, and temporary folders.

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

/// This test process's folder `relief-PID-NAME` in the system's temporary
/// folder, made if need be and left as it is: the tests of one file may
/// share it, each writing files of its own names.
pub fn temp_folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("relief-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    dir
}

/// An empty folder of the test `name`'s own (emptied if it exists).
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("relief-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    dir
}
